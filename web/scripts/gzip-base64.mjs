// @ts-check
// The Vite plugin of the embeds' .wasm (build-elements.mjs, and build-notebook.mjs for the
// notebook widget, which inlines the same modules).
import fs from 'node:fs';
import zlib from 'node:zlib';

// `import x from './a.wasm?gzip-base64'` (web/src/embed-wasm-files.ts): the file gzipped and
// base64-encoded, as a string. gzip -9: the page inflates it once (DecompressionStream).
const GZIP_BASE64 = '?gzip-base64';
/** @type {import('vite').Plugin} */
export const gzipBase64 = {
  name: 'quatlab-gzip-base64',
  enforce: 'pre',
  async resolveId(source, importer) {
    if (!source.endsWith(GZIP_BASE64)) return null;
    const resolved = await this.resolve(source.slice(0, -GZIP_BASE64.length), importer, { skipSelf: true });
    return resolved && `${resolved.id}${GZIP_BASE64}`;
  },
  load(id) {
    if (!id.endsWith(GZIP_BASE64)) return null;
    const file = id.slice(0, -GZIP_BASE64.length);
    this.addWatchFile(file);
    return `export default ${JSON.stringify(zlib.gzipSync(fs.readFileSync(file), { level: 9 }).toString('base64'))};`;
  },
};

