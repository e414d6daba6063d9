// @ts-check
// The docs site: `npm start` serves it (vite web/site), `npm run build` builds every page
// into dist-site/ as static files. Each page gets the shared head lines and the site navigation, and the markers
// <!-- reference:api -->, <!-- reference:element quatlab-… --> and <!-- reference:elements --> are replaced by the
// reference generated from the TSDoc (web/scripts/reference.mjs).
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';
import { KIT_NAME, courseKitZip } from '../scripts/course-kit.mjs';
import { fillReferences } from '../scripts/reference.mjs';
import { builderFiles } from './builder-files.mjs';
import { navHtml } from './nav.mjs';

const site = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(site, '../..');
// Every page in web/site/, so that a page someone adds is built without editing this file.
const pages = fs.readdirSync(site).filter((f) => f.endsWith('.html'));

// The head lines every page shares, written here once (a page keeps its title and scripts).
// Copy link / Copy embed code point at the site's own embed page.
const HEAD_START = [
  '<meta name="quatlab-embed-page" content="./embed.html" />',
  '<meta charset="utf-8" />',
  '<meta name="viewport" content="width=device-width, initial-scale=1" />',
];
const AFTER_TITLE = ['<link rel="icon" href="data:," />', '<link rel="stylesheet" href="./site.css" />'];
/** @param {string[]} tags */
const headLines = (tags) => tags.map((tag) => `\n    ${tag}`).join('');

/**
 * Fills the references and the shared head; regenerated in the dev server after a source change.
 * @returns {import('vite').Plugin}
 */
function sitePages() {
  /** @type {Map<string, string>} page source → filled page */
  const cache = new Map();
  return {
    name: 'quatlab-site-pages',
    configureServer(server) {
      server.watcher.on('change', (file) => {
        if (file.startsWith(path.join(root, 'web/src'))) cache.clear();
      });
    },
    transformIndexHtml: {
      order: 'pre',
      handler(html, ctx) {
        const page = path.basename(ctx.filename);
        let out = cache.get(html);
        if (out === undefined) {
          out = fillReferences(html);
          cache.set(html, out);
        }
        // A code sample may scroll sideways: keyboard users scroll it once it can take focus.
        // (Signatures wrap instead, so they are no tab stops.)
        out = out.replace(/<pre(?![^>]*(?:tabindex|class="signature"))/g, '<pre tabindex="0"');
        // The embed page is the widget alone, inside someone else's page.
        if (page === 'embed.html') return out;
        return out
          .replace(/<head>/, `<head>${headLines(HEAD_START)}`)
          .replace(/<\/title>/, `</title>${headLines(AFTER_TITLE)}`)
          .replace(/<body([^>]*)>/, (m) => `${m}\n${navHtml(page)}`);
      },
    },
  };
}

/**
 * The course kit (web/scripts/course-kit.mjs), offered on Get started: built with the site, served by `npm start`.
 * @returns {import('vite').Plugin}
 */
function courseKit() {
  return {
    name: 'quatlab-course-kit',
    configureServer(server) {
      server.middlewares.use(`/${KIT_NAME}`, (_req, res) => {
        res.setHeader('content-type', 'application/zip');
        res.end(courseKitZip());
      });
    },
    generateBundle() {
      this.emitFile({ type: 'asset', fileName: KIT_NAME, source: courseKitZip() });
    },
  };
}

export default defineConfig({
  root: site,
  // Relative asset URLs: the built site works from any folder (a GitHub Pages project site).
  base: './',
  publicDir: false,
  plugins: [sitePages(), courseKit(), builderFiles()],
  server: { fs: { allow: [root] } },
  build: {
    outDir: path.join(root, 'dist-site'),
    emptyOutDir: true,
    // The pages carry three.js, KaTeX and the .wasm on purpose; their size is reported elsewhere.
    chunkSizeWarningLimit: 4096,
    rollupOptions: {
      checks: { pluginTimings: false },
      input: Object.fromEntries(pages.map((p) => [p.replace(/\.html$/, ''), path.join(site, p)])),
    },
  },
});
