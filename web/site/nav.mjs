// @ts-check
// The site's navigation: one list, put at the top of every page by vite.config.mjs.
export const NAV = [
  ['index.html', 'Home'],
  ['start.html', 'Get started'],
  ['hypersphere.html', 'S³, the hypersphere'],
  ['rotation.html', 'Rotation'],
  ['half-angle.html', 'Why the half angle'],
  ['slerp.html', 'Slerp'],
  ['exercises.html', 'Exercises'],
  ['course.html', 'A course page'],
  ['conventions.html', 'Conventions & corrections to the notes'],
  ['reference.html', 'API reference'],
  ['api.html', 'The API, live'],
  ['accessibility.html', 'Accessibility'],
];

/** @param {string} s */
const escapeHtml = (s) => s.replace(/&/g, '&amp;').replace(/</g, '&lt;');

/**
 * The nav bar, with the current page marked for assistive technology.
 * @param {string} current the page's file name, as in NAV
 * @returns {string}
 */
export function navHtml(current) {
  const links = NAV.map(([href, title]) =>
    `<li><a href="./${href}"${href === current ? ' aria-current="page"' : ''}>${escapeHtml(title)}</a></li>`).join('');
  return `<nav class="site-nav" aria-label="site"><a class="site-name" href="./index.html">quatlab</a><ul>${links}</ul></nav>`;
}
