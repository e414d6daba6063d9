// @ts-check
// The README's size table: min+gzip (gzip -9) of what a user downloads, built from dist/.
//   node web/scripts/sizes.mjs        (after `npm run build`)
// core:     dist/index.js bundled and minified by Vite as an app would, + the core .wasm (a
//           browser loads the SIMD build where supported, else the scalar one) + the text .wasm + the exercise .wasm;
// elements: dist/elements.js minified with three.js, KaTeX and the core left out (it
//           inlines KaTeX's CSS and the fonts the derivations use, shown separately);
// embed:    dist/quatlab-embed.js as shipped (see web/scripts/embed-size.mjs for its split);
// gl-matrix 3.4.3 (quat + vec3, tree-shaken; and the whole library) for comparison.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const DATA = /data:([\w/+.-]+);base64,[A-Za-z0-9+/=]+/g;
/** @param {string | Buffer} buf */
const gz = (buf) => zlib.gzipSync(buf, { level: 9 }).length;
/** @param {number} n bytes */
const kb = (n) => `${(n / 1024).toFixed(1)} KB`;
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'quatlab-sizes-'));

/**
 * Minified JS of `entry` (with `external` left out) and the assets it emits.
 * @param {string} name
 * @param {string} source the entry module's code
 * @param {string[]} [external]
 */
async function bundle(name, source, external = []) {
  const dir = path.join(tmp, name);
  fs.mkdirSync(dir, { recursive: true });
  const entry = path.join(dir, 'entry.js');
  fs.writeFileSync(entry, source);
  await build({
    root, configFile: false, logLevel: 'silent', publicDir: false,
    build: {
      outDir: path.join(dir, 'out'), emptyOutDir: true, minify: true, assetsInlineLimit: 0,
      lib: { entry, formats: ['es'], fileName: () => 'out.js' },
      rollupOptions: { external: (id) => external.some((e) => id === e || id.startsWith(`${e}/`) || id.endsWith(e)) },
    },
  });
  const files = fs.readdirSync(path.join(dir, 'out'), { recursive: true, encoding: 'utf8' }).map((f) => path.join(dir, 'out', f)).filter((f) => fs.statSync(f).isFile());
  // Vite's library mode inlines every asset; an app build emits the .wasm as a file, so the
  // inlined data URLs are left out here and the .wasm is counted on its own.
  const js = Buffer.concat(files.filter((f) => f.endsWith('.js')).map((f) => fs.readFileSync(f)));
  const text = js.toString('utf8');
  const inlined = [...text.matchAll(DATA)].map((m) => m[0]);
  return { js: Buffer.from(text.replace(DATA, 'data:')), inlined: inlined.join(''), files };
}

/** @param {string} f a path under dist/ */
const dist = (f) => path.join(root, 'dist', f);
const core = await bundle('core', `export * from ${JSON.stringify(dist('index.js'))};`);
const simd = fs.readFileSync(dist('generated/quatlab_simd_bg.wasm'));
const scalar = fs.readFileSync(dist('generated/quatlab_bg.wasm'));
// The text module (parsers) and the exercise module are .wasm files that init() loads beside the core.
const text = fs.existsSync(dist('generated/quatlab_text_bg.wasm')) ? fs.readFileSync(dist('generated/quatlab_text_bg.wasm')) : undefined;
const exercise = fs.existsSync(dist('generated/quatlab_exercise_bg.wasm')) ? fs.readFileSync(dist('generated/quatlab_exercise_bg.wasm')) : undefined;
const elements = await bundle('elements', `import ${JSON.stringify(dist('elements.js'))};`, ['three', 'katex', './index.js']);
const inlined = elements.inlined;
const katexCss = fs.readFileSync(path.join(root, 'node_modules/katex/dist/katex.min.css'), 'utf8').replace(/url\([^)]*\)/g, '');
const embed = fs.readFileSync(dist('quatlab-embed.js'));
const glQuat = await bundle('gl-matrix', `export { quat, vec3 } from ${JSON.stringify(path.join(root, 'node_modules/gl-matrix/esm/index.js'))};`);
const glAll = fs.readFileSync(path.join(root, 'node_modules/gl-matrix/gl-matrix-min.js'));

/** @typedef {[what: string, bytes: number, scalarBytes?: number]} Row */
/** @type {Row[]} */
const rows = [
  ['core entry: JS (bundled, minified)', gz(core.js)],
  ['core entry: .wasm (SIMD build; scalar build)', gz(simd), gz(scalar)],
  ...(/** @type {Row[]} */ (text ? [['core entry: text .wasm (parsers, derivations)', gz(text)]] : [])),
  ...(/** @type {Row[]} */ (exercise ? [['core entry: exercise .wasm (generation, checking)', gz(exercise)]] : [])),
  ['core entry total (JS + SIMD .wasm' + (text ? ' + text .wasm' : '') + (exercise ? ' + exercise .wasm)' : ')'), gz(core.js) + gz(simd) + (text ? gz(text) : 0) + (exercise ? gz(exercise) : 0)],
  ['elements.js without three.js, KaTeX, core', gz(elements.js) + gz(inlined)],
  ['… of which ours (JS, styles)', gz(elements.js)],
  ['… of which KaTeX fonts inlined (base64)', gz(inlined)],
  ['… of which KaTeX CSS (approx.)', gz(katexCss)],
  ['quatlab-embed.js total (all inside)', gz(embed)],
  ['gl-matrix 3.4.3: quat + vec3 (tree-shaken)', gz(glQuat.js)],
  ['gl-matrix 3.4.3: whole library (gl-matrix-min.js)', gz(glAll)],
];
console.log('| what | min+gzip |\n| --- | ---: |');
for (const [name, a, b] of rows) console.log(`| ${name} | ${kb(a)}${b ? ` (${kb(b)})` : ''} |`);
fs.rmSync(tmp, { recursive: true, force: true });
