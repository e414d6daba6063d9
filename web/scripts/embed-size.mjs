// @ts-check
// What the one-file embed is made of: min+gzip bytes of dist/quatlab-embed.js split into
// ours / three.js / KaTeX / KaTeX fonts / wasm, read from its source map (the .wasm files are
// gzipped before they are base64-encoded: web/scripts/build-elements.mjs).
//   node web/scripts/embed-size.mjs [bundle.js]
// Each output byte belongs to the source of the mapping segment it falls in; inlined data
// URLs (the .wasm, the fonts) are counted by their MIME type. A group's gzip size is that of
// its bytes concatenated, so the parts add up to a little more than the whole.
import fs from 'node:fs';
import zlib from 'node:zlib';

const file = process.argv[2] ?? new URL('../../dist/quatlab-embed.js', import.meta.url).pathname;
const code = fs.readFileSync(file, 'utf8');
/** @type {{ mappings: string, sources: string[] }} the source map fields read here */
const map = JSON.parse(fs.readFileSync(`${file}.map`, 'utf8'));

const B64 = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/';
/**
 * Decodes one line of source-map segments: [generated column, source index] pairs.
 * @param {string} line
 * @param {{ column: number, source: number }} state the running column and source index
 * @returns {[column: number, source: number][]} source -1 for a segment with no source
 */
function segments(line, state) {
  /** @type {[number, number][]} */
  const out = [];
  for (const segment of line.split(',').filter(Boolean)) {
    /** @type {number[]} */
    const fields = [];
    let value = 0;
    let shift = 0;
    for (const ch of segment) {
      const digit = B64.indexOf(ch);
      value += (digit & 31) << shift;
      if (digit & 32) {
        shift += 5;
      } else {
        fields.push(value & 1 ? -(value >>> 1) : value >>> 1);
        value = 0;
        shift = 0;
      }
    }
    state.column += fields[0];
    if (fields.length > 1) state.source += fields[1];
    out.push([state.column, fields.length > 1 ? state.source : -1]);
  }
  return out;
}

/** @param {string | undefined} source */
const group = (source) =>
  source === undefined ? 'unmapped'
  : source.includes('node_modules/three/') ? 'three.js'
  : source.includes('node_modules/katex/') ? 'KaTeX'
  : source.includes('.wasm?gzip-base64') ? 'wasm (gzipped, base64)'
  : 'ours';

/** @type {Record<string, string[]>} group → its pieces of the bundle */
const parts = {};
/** @param {string} name @param {string} text */
const add = (name, text) => ((parts[name] ??= []).push(text));
const lines = code.split('\n');
const mappingLines = map.mappings.split(';');
const state = { column: 0, source: 0 };
// A segment runs on to the next one, across lines: the lines of a multi-line template
// literal (three.js's shader chunks, once minified) have no segments of their own.
let current = 'unmapped';
lines.forEach((line, i) => {
  state.column = 0;
  const segs = segments(mappingLines[i] ?? '', state);
  if (segs.length === 0) return add(current, `${line}\n`);
  if (segs[0][0] > 0) add(current, line.slice(0, segs[0][0]));
  segs.forEach(([column, source], k) => {
    const end = k + 1 < segs.length ? segs[k + 1][0] : line.length;
    current = group(source < 0 ? undefined : map.sources[source]);
    add(current, line.slice(column, end) + (k + 1 < segs.length ? '' : '\n'));
  });
});

// Pull the inlined data URLs out of whichever group holds them.
const DATA = /data:([\w/+.-]+);base64,[A-Za-z0-9+/=]+/g;
for (const [name, texts] of Object.entries(parts)) {
  parts[name] = texts.map((t) =>
    t.replace(DATA, (url, mime) => {
      add(mime.includes('wasm') ? 'wasm (base64)' : mime.includes('font') ? 'KaTeX fonts (base64)' : `data ${mime}`, url);
      return '';
    }),
  );
}

/** @param {number} n bytes */
const kb = (n) => `${(n / 1024).toFixed(1)} KB`;
const total = Buffer.byteLength(code);
console.log(`${file}: ${kb(total)} min, ${kb(zlib.gzipSync(code, { level: 9 }).length)} min+gzip`);
const rows = Object.entries(parts)
  .map(([name, texts]) => {
    const text = texts.join('');
    return { name, raw: Buffer.byteLength(text), gzip: zlib.gzipSync(text, { level: 9 }).length };
  })
  .filter((r) => r.raw > 0)
  .sort((a, b) => b.gzip - a.gzip);
for (const r of rows) console.log(`  ${r.name.padEnd(28)} ${kb(r.raw).padStart(10)} min ${kb(r.gzip).padStart(10)} gzip`);
