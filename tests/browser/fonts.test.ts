// The elements ship only some of KaTeX's fonts (inlined, web/src/elements/shared/tex.ts):
// every font family the rendered math asks for must be one of them, or it would fall back
// to a system font, and each must load. Renders each element in the modes with the most math.
import { afterEach, beforeAll, expect, it } from 'vitest';
import { EXERCISE_TYPES, init } from '../../web/src/index.js';
import '../../web/src/elements.js';

beforeAll(() => init());
afterEach(() => document.body.replaceChildren());

/** The first family of every element's computed font inside KaTeX output, in every shadow root. */
function katexFamilies(): Set<string> {
  const families = new Set<string>();
  for (const host of document.body.querySelectorAll('*')) {
    for (const span of host.shadowRoot?.querySelectorAll('.katex-html *') ?? []) {
      if (!span.textContent?.trim() || span.children.length) continue; // the leaves hold the glyphs
      const first = getComputedStyle(span).fontFamily.split(',')[0].trim().replace(/["']/g, '');
      if (first.startsWith('KaTeX')) families.add(first);
    }
  }
  return families;
}

it('every KaTeX font the elements use is one they ship', async () => {
  document.body.innerHTML = [
    '<quatlab-rotation mode="compose" axis="1 1 0" angle="60deg" axis2="0 0 1" angle2="45deg" vector="1 2 3" compare="conjugate"></quatlab-rotation>',
    '<quatlab-rotation quaternion="2 0 0 2" notation="scalar-vector" compare="conjugate"></quatlab-rotation>',
    '<quatlab-slerp from="1 0 0 0" to="-0.5 0.5 0.5 0.5" compare="nlerp" u="0.3"></quatlab-slerp>',
    ...EXERCISE_TYPES.flatMap((type) => [1, 3].map((level) => `<quatlab-exercise type="${type}" seed="3" level="${level}"></quatlab-exercise>`)),
  ].join('');
  await expect.poll(() => [...document.querySelectorAll('quatlab-exercise')].every((e) => (e as unknown as { exercise?: unknown }).exercise)).toBe(true);
  for (const el of document.querySelectorAll('quatlab-exercise')) {
    el.shadowRoot!.querySelector<HTMLButtonElement>('button[part="solution-button"]')!.click();
  }
  await expect.poll(() => document.querySelector('quatlab-rotation')?.shadowRoot?.querySelectorAll('.katex').length ?? 0).toBeGreaterThan(10);
  const shipped = new Set([...document.fonts].map((f) => f.family.replace(/["']/g, '')));
  const used = katexFamilies();
  expect(used.size, 'math was rendered').toBeGreaterThan(2);
  for (const family of used) expect(shipped, `${family} is shipped`).toContain(family);
  // And each face used loads: the fonts are subset at build time (web/scripts/katex-fonts.mjs),
  // and a font the browser cannot read would leave its text in a fallback font.
  await document.fonts.ready;
  const faces = [...document.fonts].filter((f) => used.has(f.family.replace(/["']/g, '')));
  expect(faces.filter((f) => f.status !== 'loaded').map((f) => `${f.family} ${f.weight} ${f.style}: ${f.status}`)).toEqual([]);
  expect(faces.length, 'a face of each family used').toBeGreaterThanOrEqual(used.size);
});
