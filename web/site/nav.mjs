// @ts-check
// The site's navigation: one list, put at the top of every page by vite.config.mjs. An
// element's page and its name come from the element registry (web/src/elements/registry.ts);
// here is only where it goes in the list, and a registered element placed nowhere here goes
// after the last element page placed (so a new element needs no edit of this file).
import { ELEMENT_REGISTRY } from '../src/elements/registry.js';

/**
 * An element's page as the registry names it.
 * @param {string} widget
 * @returns {[string, string]}
 */
function elementPage(widget) {
  const record = ELEMENT_REGISTRY.find((e) => e.widget === widget);
  if (!record) throw new Error(`web/site/nav.mjs: no element "${widget}" in web/src/elements/registry.ts`);
  return [record.page, record.navTitle];
}

/** @type {[string, string][]} */
const PLACED = [
  ['index.html', 'Home'],
  ['start.html', 'Get started'],
  elementPage('hypersphere'),
  elementPage('rotation'),
  ['half-angle.html', 'Why the half angle'],
  elementPage('slerp'),
  elementPage('euler'),
  elementPage('exercise'),
  elementPage('exercise-set'),
  ['course.html', 'A course page'],
  ['builder.html', 'Build a widget'],
  ['lms.html', 'Into an LMS (SCORM)'],
  ['conventions.html', 'Conventions & corrections to the notes'],
  ['reference.html', 'API reference'],
  ['api.html', 'The API, live'],
  ['accessibility.html', 'Accessibility'],
];

/** @type {Set<string>} */
const elementPages = new Set(ELEMENT_REGISTRY.map((e) => e.page));
const lastElement = PLACED.map(([href]) => elementPages.has(href)).lastIndexOf(true);
/** @type {[string, string][]} the registered elements placed nowhere above, in registry order */
const unplaced = ELEMENT_REGISTRY.filter((e) => !PLACED.some(([href]) => href === e.page)).map((e) => [e.page, e.navTitle]);

/** @type {[string, string][]} The navigation, in order. */
export const NAV = [...PLACED.slice(0, lastElement + 1), ...unplaced, ...PLACED.slice(lastElement + 1)];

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
