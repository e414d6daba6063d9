// @ts-check
// The course kit: one zip for a lecturer with no build tools, offered on the docs site's
// Get started page (web/site/vite.config.mjs puts it in dist-site/). It holds the embed
// bundle as a classic script (a page opened from disk may not load a module), the module
// bundle with embed.html for iframes, the embed in parts (dist/embed-parts/), a complete template page, that page as a ready SCORM
// 1.2 package for an LMS, and a plain-text how-to.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { zipSync } from 'fflate';
import { BRIDGE_FILE, EMBED_FILE, buildScormPackage } from '../../dist/scorm/package.js';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');

/** The kit's file name on the site. */
export const KIT_NAME = 'quatlab-course-kit.zip';
/** The template page as a SCORM package, inside the kit. */
export const KIT_SCORM_NAME = 'course-page-scorm.zip';

const PROGRESS_MARK = /^( *)<!-- quatlab:progress [^>]*-->\n/m;

/** The template page, with the progress snippet the course page prints (web/site/progress.js) inlined. */
export function templatePage() {
  const page = fs.readFileSync(path.join(root, 'web/kit/course-page.html'), 'utf8');
  const snippet = fs.readFileSync(path.join(root, 'web/site/progress.js'), 'utf8');
  if (!PROGRESS_MARK.test(page)) throw new Error('web/kit/course-page.html has no <!-- quatlab:progress … --> line');
  return page.replace(PROGRESS_MARK, (_, indent) =>
    `${indent}<script>\n${snippet.trimEnd().split('\n').map((l) => (l ? `${indent}  ${l}` : l)).join('\n')}\n${indent}</script>\n`);
}

/** The kit's files, by name inside the zip (built files from dist/: run the build first). */
export function courseKitFiles() {
  /** @type {Record<string, Uint8Array>} */
  const files = {};
  for (const name of ['quatlab-embed-classic.js', 'quatlab-embed.js', 'embed.html', 'embed-page.js']) {
    const file = path.join(root, 'dist', name);
    if (!fs.existsSync(file)) throw new Error(`the course kit needs dist/${name}: build the elements first (npm run build)`);
    files[name] = fs.readFileSync(file);
  }
  // The embed in parts, for a lighter page on a server: the folder as built, without source maps.
  const parts = path.join(root, 'dist/embed-parts');
  if (!fs.existsSync(path.join(parts, 'quatlab-embed.js'))) throw new Error('the course kit needs dist/embed-parts/: build the elements first (npm run build)');
  for (const name of fs.readdirSync(parts).filter((f) => !f.endsWith('.map'))) files[`embed-parts/${name}`] = fs.readFileSync(path.join(parts, name));
  files['course-page.html'] = new TextEncoder().encode(templatePage());
  files[KIT_SCORM_NAME] = templateScormZip(files['quatlab-embed-classic.js']);
  // CRLF, so that Notepad on an older Windows shows the lines too.
  files['HOW-TO.txt'] = new TextEncoder().encode(fs.readFileSync(path.join(root, 'web/kit/HOW-TO.txt'), 'utf8').replace(/\r?\n/g, '\r\n'));
  return files;
}

/**
 * The template page as a SCORM 1.2 package (the version every LMS imports), made as
 * `quatlab scorm course-page.html` makes it: the page loads the classic bundle beside it,
 * so only the bridge is added.
 * @param {Uint8Array} bundle dist/quatlab-embed-classic.js
 */
export function templateScormZip(bundle) {
  const bridge = path.join(root, 'dist', BRIDGE_FILE);
  if (!fs.existsSync(bridge)) throw new Error(`the course kit needs dist/${BRIDGE_FILE}: build the elements first (npm run build)`);
  return buildScormPackage({ page: templatePage(), files: { [EMBED_FILE]: bundle, [BRIDGE_FILE]: fs.readFileSync(bridge) }, version: '1.2', launch: 'course-page.html' });
}

/** The zip, in a folder `quatlab-course-kit/`, with a fixed date so that a rebuild gives the same bytes. */
export function courseKitZip() {
  const folder = KIT_NAME.replace(/\.zip$/, '');
  const entries = Object.fromEntries(Object.entries(courseKitFiles()).map(([name, bytes]) => [`${folder}/${name}`, bytes]));
  return zipSync(entries, { level: 9, mtime: new Date('2026-01-01T00:00:00Z') });
}
