// @ts-check
// The built files the "Build a widget" page (builder.html) fetches, from its own site:
// custom-elements.json (its form: every attribute's name, description and default) and the
// classic embed bundle and the SCORM bridge (what its SCORM zip holds, the bytes that
// `npx quatlab scorm` packs). Served from dist/ by `npm start`, copied into
// dist-site/builder-files/ by the site build: run the elements build first.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');

/** The folder of dist-site/ that holds them (builder.ts fetches `./builder-files/<name>`). */
export const BUILDER_FILES_DIR = 'builder-files';
export const BUILDER_FILES = ['custom-elements.json', 'quatlab-embed-classic.js', 'quatlab-scorm-bridge.js'];

/** @param {string} name */
function distFile(name) {
  const file = path.join(root, 'dist', name);
  if (!fs.existsSync(file)) throw new Error(`the builder page needs dist/${name}: build the elements first (npm run build)`);
  return fs.readFileSync(file);
}

/** @returns {import('vite').Plugin} */
export function builderFiles() {
  return {
    name: 'quatlab-builder-files',
    configureServer(server) {
      server.middlewares.use(`/${BUILDER_FILES_DIR}/`, (req, res, next) => {
        const name = (req.url ?? '').replace(/^\//, '').replace(/[?#].*$/, '');
        if (!BUILDER_FILES.includes(name)) return next();
        res.setHeader('content-type', name.endsWith('.json') ? 'application/json' : 'text/javascript; charset=utf-8');
        res.end(distFile(name));
      });
    },
    generateBundle() {
      for (const name of BUILDER_FILES) this.emitFile({ type: 'asset', fileName: `${BUILDER_FILES_DIR}/${name}`, source: distFile(name) });
    },
  };
}
