// The docs site: every JavaScript sample on it prints what its `// →` comments say (run in
// Node against the built dist/, as the README's example is), every TSDoc @example that the
// generated reference shows runs, and the site's structure holds (every page in the
// navigation and built into dist-site/, every reference marker filled).
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { describe, expect, it } from 'vitest';
import { apiReference, elementsManifest, renderElementHtml } from '../../web/scripts/reference.mjs';
import { NAV } from '../../web/site/nav.mjs';
import { ELEMENT_REGISTRY } from '../../web/src/elements/registry.js';

const root = fileURLToPath(new URL('../../', import.meta.url));
const siteDir = join(root, 'web/site');
const pages = readdirSync(siteDir).filter((f) => f.endsWith('.html')).sort();
const dist = pathToFileURL(join(root, 'dist/index.js')).href;
let manifest: ReturnType<typeof elementsManifest> | undefined;
/** The elements manifest, built once for the tests that read it. */
const siteManifest = () => (manifest ??= elementsManifest());
const unescape = (s: string) => s.replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&quot;/g, '"').replace(/&amp;/g, '&');

interface Sample { page: string; lang: string; attrs: string; code: string }
const samples: Sample[] = pages.flatMap((page) =>
  [...readFileSync(join(siteDir, page), 'utf8').matchAll(/<pre><code([^>]*)>([\s\S]*?)<\/code><\/pre>/g)].map((m) => ({
    page,
    lang: /class="language-(\w+)"/.exec(m[1])?.[1] ?? 'html',
    attrs: m[1],
    code: unescape(m[2]),
  })),
);

function runModule(code: string): string[] {
  const file = join(mkdtempSync(join(tmpdir(), 'quatlab-site-')), 'sample.mjs');
  writeFileSync(file, code);
  return execFileSync(process.execPath, [file], { encoding: 'utf8' }).trimEnd().split('\n');
}

describe('site code samples', () => {
  it('are html, js or sh, and the site has some of each', () => {
    expect(samples.filter((s) => !['html', 'js', 'sh'].includes(s.lang)).map((s) => `${s.page}: ${s.lang}`)).toEqual([]);
    for (const lang of ['html', 'js', 'sh']) expect(samples.some((s) => s.lang === lang), `a ${lang} sample`).toBe(true);
  });

  // The bundler sample and the install command are built and run by the packaging tests.
  const nodeSamples = samples.filter((s) => s.lang === 'js' && !s.attrs.includes('data-sample="bundler"'));
  it.each(nodeSamples.map((s) => [`${s.page} #${nodeSamples.filter((x) => x.page === s.page).indexOf(s) + 1}`, s] as const))('%s prints what it says', (_, s) => {
    const expected = [...s.code.matchAll(/\/\/ → (.*)$/gm)].map((m) => m[1]);
    expect(expected.length, 'the sample states its output').toBeGreaterThan(0);
    expect(s.code, 'the sample imports quatlab').toContain("from 'quatlab'");
    expect(runModule(s.code.replace("from 'quatlab'", `from '${dist}'`))).toEqual(expected);
  });

  it('the shell samples are the install command and the SCORM command that the packaging tests run', () => {
    const commands = samples.filter((x) => x.lang === 'sh').map((s) => `${s.page}: ${s.code.trim()}`);
    expect(commands.filter((c) => c !== 'start.html: npm install quatlab' && c !== 'lms.html: npx quatlab scorm quiz.html --out quiz.zip')).toEqual([]);
  });

  it('the script tags in the html samples load a file that the package ships', () => {
    const shipped = new Set(['quatlab-embed.js', 'quatlab-embed-classic.js']);
    for (const s of samples.filter((x) => x.lang === 'html')) {
      for (const m of s.code.matchAll(/<script[^>]*src="([^"]+)"/g)) {
        expect(shipped.has(m[1]) && existsSync(join(root, 'dist', m[1])), `${s.page}: <script src="${m[1]}"> is dist/${m[1]}`).toBe(true);
      }
    }
  });
});

describe('the README', () => {
  // The README's html and sh blocks are the site's (which the tests render and run), apart
  // from the wheel's install, which tests/notebook runs (the wheel into a fresh venv).
  const readme = readFileSync(join(root, 'README.md'), 'utf8');
  const runElsewhere = (code: string) => code.includes('npm start') || code.startsWith('pip install dist/python/quatlab-');
  it.each([...readme.matchAll(/```(html|sh)\n([\s\S]*?)```/g)].filter((m) => !runElsewhere(m[2])).map((m) => [m[1], m[2]]))(
    'its %s block is a sample on the site',
    (lang, code) => {
      expect(samples.filter((s) => s.lang === lang).map((s) => s.code.trim()), `README ${lang} block`).toContain(code.trim());
    },
  );
});

describe('the generated reference', () => {
  const api = apiReference();
  const examples = api.flatMap((item) => [item, ...item.members].flatMap((x) => x.tags.filter((t: { name: string }) => t.name === 'example').map((t: { text: string }) => ({ where: x.name, text: t.text }))));

  it('lists every export of the built core', async () => {
    const exported = Object.keys(await import(dist)).sort();
    const documented = api.map((i: { name: string }) => i.name);
    expect(exported.filter((n) => !documented.includes(n)), 'exports missing from the reference').toEqual([]);
  });

  // `expr // value` lines are checked (value read as JavaScript); other lines just run.
  it.each(examples.map((e: { where: string; text: string }) => [e.where, e.text]))('the @example of %s runs and shows what it says', (_, text) => {
    const lines = text.trim().split('\n');
    const body = lines
      .map((line: string) => {
        const m = /^(.*?);?\s*\/\/\s*(.+)$/.exec(line);
        return m && !/^\s*(const|let|import|try|catch|\}|\{)/.test(m[1]) ? `check(${JSON.stringify(line)}, () => (${m[1]}), () => (${m[2]}));` : line;
      })
      .filter((line: string) => !/^\s*import\s/.test(line))
      .join('\n');
    const program = `import * as quatlab from '${dist}';
import assert from 'node:assert/strict';
const { ${api.filter((i: { kind: string }) => ['function', 'class', 'const'].includes(i.kind)).map((i: { name: string }) => i.name).join(', ')} } = quatlab;
await quatlab.init();
function check(line, actual, expected) { assert.deepStrictEqual(actual(), expected(), line); }
${body}
console.log('ok');`;
    expect(runModule(program).at(-1)).toBe('ok');
  });
});

describe('the conventions page', () => {
  const page = readFileSync(join(siteDir, 'conventions.html'), 'utf8');
  const section = (id: string) => new RegExp(`<section aria-labelledby="${id}">([\\s\\S]*?)</section>`).exec(page)?.[1] ?? '';

  it("says what the notes' matrix gives for a non-unit q, with the core's numbers", async () => {
    const { init, Quaternion } = await import(dist);
    await init();
    const q = Quaternion.fromWXYZ(0, 0, 0, 2);
    const { w: s, x, y, z } = q;
    // The notes' diagonal, 1 − 2(y² + z²) …, is not ‖q‖² times the rotation's (from the core).
    const source = [1 - 2 * (y * y + z * z), 1 - 2 * (x * x + z * z), 1 - 2 * (x * x + y * y)];
    const m = q.toMatrix4();
    const scaled = [m[0], m[5], m[10]].map((c: number) => c * q.normSquared());
    const diag = (v: number[]) => `diag(${v.map((c) => String(c).replace('-', '−')).join(', ')})`;
    const text = section('matrix').replace(/\s+/g, ' ');
    expect(text, 'the source matrix of (0, 0, 0, 2)').toContain(`gives ${diag(source)}`);
    expect(text, '‖q‖² R from the core').toContain(`‖q‖² R = ${diag(scaled)}`);
    expect(source, 'the two differ').not.toEqual(scaled);
    expect(text).not.toMatch(/also scales/);
  });

  it("says what the notes' matrix is for any q, ‖q‖² R + (1 − ‖q‖²) I, and that holds for the core's R", async () => {
    const { init, Quaternion } = await import(dist);
    await init();
    const text = section('matrix').replace(/\s+/g, ' ');
    expect(text).toContain('the matrix is <strong>‖q‖² R + (1 − ‖q‖²) I</strong>, where R is the rotation of q/‖q‖');
    expect(text, 'the old claim, false for a real q').not.toMatch(/not a rotation, and not a scaled one/);
    expect(text).toContain('q = 2 gives I');
    // The notes' matrix, row by row, from the components of q as given (not normalized).
    const notes = ({ w: s, x, y, z }: { w: number; x: number; y: number; z: number }) => [
      [1 - 2 * (y * y + z * z), 2 * x * y - 2 * s * z, 2 * s * y + 2 * x * z],
      [2 * x * y + 2 * s * z, 1 - 2 * (x * x + z * z), -2 * s * x + 2 * y * z],
      [-2 * s * y + 2 * x * z, 2 * s * x + 2 * y * z, 1 - 2 * (x * x + y * y)],
    ];
    const cases = [[2, 0, 0, 0], [0, 0, 0, 2], [2, 0, 0, 2], [0.5, -1, 2, 0.25], [-3, 0.1, 0, 7], [0.3, 0.4, 0, 0]];
    for (let i = 0; i < 200; i++) cases.push([0, 0, 0, 0].map(() => (Math.random() - 0.5) * 6));
    for (const [w, x, y, z] of cases) {
      const q = Quaternion.fromWXYZ(w, x, y, z);
      const n2 = q.normSquared();
      const m = q.toMatrix4(); // R, column-major: row r, column c is m[4c + r]
      const given = notes(q);
      for (let r = 0; r < 3; r++) {
        for (let c = 0; c < 3; c++) {
          const claimed = n2 * m[4 * c + r] + (r === c ? 1 - n2 : 0);
          expect(Math.abs(given[r][c] - claimed), `q = ${q}, row ${r + 1}, column ${c + 1}`).toBeLessThan(1e-12 * (1 + n2));
        }
      }
    }
    expect(notes(Quaternion.fromWXYZ(2, 0, 0, 0)), 'q = 2 gives I').toEqual([[1, 0, 0], [0, 1, 0], [0, 0, 1]]);
  });

  it("names the notes in its own words, and the navigation does too", () => {
    expect(page).toContain('<h1>Conventions, and corrections to the quaternion notes</h1>');
    expect(page).not.toMatch(/source document|the source's/);
    expect(page.replace(/\s+/g, ' ')).toContain('quaternion notes, one page for computer graphics');
    const label = NAV.find((entry: string[]) => entry[0] === 'conventions.html')![1];
    expect(label).toBe('Conventions & corrections to the notes');
    for (const [file, title] of NAV) expect(title, `${file} in the navigation`).not.toMatch(/source/i);
  });

  it("corrects the notes' words for what quaternions are", () => {
    expect(section('dimensions')).toMatch(/four-dimensional/);
    expect(section('real-vector')).toMatch(/v is a real 3-vector/);
    expect(section('three-sphere')).toMatch(/3-sphere S³ in ℝ⁴/);
  });

  it('states the one order convention of q₁ and q₂', () => {
    expect(section('conventions').replace(/\s+/g, ' ')).toContain('<strong>q = q₁ q₂: q₂ is applied first, then q₁</strong> (r = q₁ (q₂ v q₂⁻¹) q₁⁻¹)');
  });
});

describe('site pages', () => {
  it('state the order convention beside every composition widget and exercise', () => {
    const checked = new Set<string>();
    for (const page of pages) {
      const html = readFileSync(join(siteDir, page), 'utf8');
      for (const [, body] of html.matchAll(/<section[^>]*>([\s\S]*?)<\/section>/g)) {
        if (!/<quatlab-(rotation|exercise)[^>]*(mode|type)="compose"/.test(body)) continue;
        checked.add(page);
        const heading = /<h2[^>]*>(.*?)<\/h2>/.exec(body)?.[1];
        expect(body.replace(/\s+/g, ' '), `${page}, "${heading}"`).toContain('q = q₁ q₂: q₂ is applied first, then q₁ (r = q₁ (q₂ v q₂⁻¹) q₁⁻¹)');
      }
    }
    expect([...checked].sort(), 'the pages with a composition').toEqual(['course.html', 'exercises.html', 'rotation.html']);
  });
});

describe("the students' half-angle page", () => {
  const page = readFileSync(join(siteDir, 'half-angle.html'), 'utf8');
  const main = page.slice(page.indexOf('<body>'));

  it('shows no code: no API call, no markup written out, no code sample (the Rotation page has them)', () => {
    expect(main).not.toMatch(/<code|<pre|deriveRotation|&lt;|halfAngle/);
    expect(main).not.toMatch(/column-major|three\.js|WebGL/);
    expect(main, 'the widgets are still there').toMatch(/<quatlab-rotation mode="half-angle"/);
    const rotation = readFileSync(join(siteDir, 'rotation.html'), 'utf8');
    expect(rotation, 'the markup is on the Rotation page, where the link points').toContain('<h2 id="half-angle">');
    expect(rotation).toContain('&lt;quatlab-rotation mode="half-angle"');
    expect(main).toContain('href="./rotation.html#half-angle"');
  });
});

describe('site structure', () => {
  const navPages = NAV.map((entry: string[]) => entry[0]);

  it("the package's embed page is built from the site's, loading the built script", () => {
    // One source, web/site/embed.html: the site loads its script from source (Vite builds .ts).
    const site = readFileSync(join(siteDir, 'embed.html'), 'utf8');
    const shipped = readFileSync(join(root, 'dist/embed.html'), 'utf8');
    expect(site.replace('./embed-page.ts', './embed-page.js')).toBe(shipped);
  });

  it("every registered element's page is in the navigation, under the registry's name", () => {
    for (const { tag, page, navTitle } of ELEMENT_REGISTRY) expect(NAV.find((entry: string[]) => entry[0] === page)?.[1], tag).toBe(navTitle);
  });

  it('every page is in the navigation (but the embed page), and every link there is a page', () => {
    expect(pages.filter((p) => p !== 'embed.html' && !navPages.includes(p)), 'pages not in web/site/nav.mjs').toEqual([]);
    expect(navPages.filter((p: string) => !pages.includes(p)), 'navigation links to missing pages').toEqual([]);
  });

  // Building the manifest compiles the elements with TypeScript: seconds on a busy machine.
  // Builds a TypeScript program of every element: seconds on a busy machine.
  it('every reference marker names a registered element', () => {
    const tags = siteManifest().modules.map((m: { declarations: { tagName: string }[] }) => m.declarations[0].tagName);
    for (const page of pages) {
      for (const m of readFileSync(join(siteDir, page), 'utf8').matchAll(/<!--\s*reference:element\s+([a-z-]+)\s*-->/g)) {
        expect(tags, `${page} refers to ${m[1]}`).toContain(m[1]);
      }
    }
  });

  // The words of a TSDoc list that are not names ("and the shared theme's properties") become a note.
  it.each(['quatlab-rotation', 'quatlab-slerp', 'quatlab-exercise'])('the %s reference notes read as a sentence (no "also and")', (tag) => {
    const notes = [...renderElementHtml(tag, siteManifest()).matchAll(/<p class="reference-note">([^<]*)<\/p>/g)].map((m) => m[1]);
    for (const note of notes) expect(note, `${tag}: ${note}`).toMatch(/^[A-Z][\w ]+: also (?!and |or )/);
    // Each property by name (the shared theme's too), none left to a note.
    if (tag === 'quatlab-slerp') expect(notes.filter((n) => n.startsWith('CSS custom properties'))).toEqual([]);
  });

  it.runIf(existsSync(join(root, 'dist-site/index.html')))('npm run build built every page into dist-site/, with the navigation and the references filled in', () => {
    for (const page of pages) {
      const html = readFileSync(join(root, 'dist-site', page), 'utf8');
      expect(html, `${page}: no reference marker left`).not.toMatch(/<!--\s*reference:/);
      if (page !== 'embed.html') expect(html, `${page}: site navigation`).toContain('<nav class="site-nav"');
      for (const m of html.matchAll(/<(?:script|link)[^>]*(?:src|href)="(\.?\/assets\/[^"]+)"/g)) {
        expect(existsSync(join(root, 'dist-site', m[1])), `${page}: ${m[1]} was emitted`).toBe(true);
      }
    }
    const reference = readFileSync(join(root, 'dist-site/reference.html'), 'utf8');
    expect(reference).toContain('id="Quaternion"');
    expect(reference).toContain('data-element="quatlab-rotation"');
  });
});
