// The KaTeX fonts are subset at build time to web/scripts/katex-glyphs.mjs (by
// web/scripts/katex-fonts.mjs). Safe only if every character KaTeX draws for quatlab's TeX is
// in the subset of the font it is drawn with: this renders a broad sample of every writer's
// TeX (rotation derivations in every mode and notation, composition, every exercise type's
// prompt and worked solution over seeds and levels, slerp formulas at the special cases),
// finds each character's font as a browser would (katex-font-of.ts), and reads each subset
// font's character map (harfbuzz, katex-fonts.mjs).
import { readFileSync, readdirSync } from 'node:fs';
import { beforeAll, describe, expect, it, vi } from 'vitest';
import { charactersByFont, fontFile } from './katex-font-of.js';
import { KATEX_FONTS } from '../../web/scripts/katex-glyphs.mjs';
import { fontCharacters, originalFont, subsetFont, subsetKatexFonts } from '../../web/scripts/katex-fonts.mjs';
import { EXERCISE_TYPES, type ExerciseType, Quaternion, deriveRotation, generateExercise, init, traceSlerp } from '../../web/src/index.js';
import { Numbers } from '../../web/src/core/format.js';
import { stepContent } from '../../web/src/elements/shared/steps.js';
import { compose, composeAfter, composeBefore } from '../../web/src/elements/rotation/compose.js';
import { EXERCISE_WORDS, solutionSteps } from '../../web/src/elements/exercise/solution.js';
import { formulaHtml } from '../../web/src/elements/slerp/formula.js';

// Every TeX string handed to tex() (the slerp formula calls it itself), with its display mode.
const rendered = vi.hoisted(() => [] as { source: string; display: boolean }[]);
vi.mock('../../web/src/elements/shared/tex.js', async (importOriginal) => ({
  ...(await importOriginal<object>()),
  tex: (source: string, display = false) => (rendered.push({ source, display }), ''),
}));

// The fonts as the build writes them (the step is skipped when they are up to date).
beforeAll(async () => {
  await subsetKatexFonts();
  await init();
});

/** mulberry32: a fixed sample on every run. */
function random(seed: number): () => number {
  return () => {
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
const next = random(22);
const between = (a: number, b: number) => a + (b - a) * next();
const v3 = (): [number, number, number] => [between(-3, 3), between(-3, 3), between(-3, 3)];

/** What the rotation element and the rotate-vector solution render of one derivation. */
function renderDerivation(d: ReturnType<typeof deriveRotation>, n: Numbers) {
  for (const step of d.steps) {
    const c = stepContent(step, d, n);
    for (const [source, display] of [[c.formula, true], [c.substituted, true], [c.result, false]] as const) if (source) rendered.push({ source, display });
  }
}

/** Every TeX the elements can render, sampled. */
function sampleTex(): { source: string; display: boolean }[] {
  rendered.length = 0;
  const numbers = [new Numbers(0, 'hamilton'), new Numbers(4, 'scalar-vector'), new Numbers(10, 'hamilton'), new Numbers(4, 'hamilton')];
  const angles = [0, Math.PI / 2, Math.PI, 2 * Math.PI, -Math.PI / 3, 1e-9, ...Array.from({ length: 3 }, () => between(-7, 7))];
  const rotations = [
    ...angles.map((angle) => ({ axis: v3(), angle })),
    { axis: [0, 0, 1] as [number, number, number], angle: Math.PI / 2 },
    Quaternion.fromWXYZ(2, 0, 0, 2), Quaternion.fromWXYZ(-1, 0, 0, 0), Quaternion.fromWXYZ(1e-7, 3, -4, 1e6),
    ...Array.from({ length: 3 }, () => Quaternion.fromWXYZ(between(-2, 2), between(-2, 2), between(-2, 2), between(-2, 2))),
  ];
  const vectors: [number, number, number][] = [v3(), [0, 0, 0], [1e-8, -2e5, 3]];
  rotations.forEach((rotation, i) => {
    vectors.forEach((vector, j) => {
      // Each rotation and vector in turn with each precision and notation.
      const n = numbers[(i + j) % numbers.length];
      for (const halfAngle of [false, true]) renderDerivation(deriveRotation(rotation, vector, { halfAngle }), n);
      const q1 = rotation instanceof Quaternion ? rotation : Quaternion.fromAxisAngle(rotation.axis, rotation.angle);
      const c = compose(q1, Quaternion.fromAxisAngle(v3(), between(-4, 4)), vector);
      for (const s of [...composeBefore(c, n), composeAfter(c, n, 10 ** -n.precision / 2)]) {
        for (const [source, display] of [[s.formula, true], [s.substituted, true], [s.result, false]] as const) if (source) rendered.push({ source, display });
      }
    });
  });
  for (const type of EXERCISE_TYPES as readonly ExerciseType[]) {
    for (let seed = 0; seed < 12; seed++) {
      for (const level of [1, 2, 3]) {
        for (const mode of type === 'rotate-vector' ? (['final', 'steps'] as const) : (['final'] as const)) {
          const ex = generateExercise(type, { seed, level, mode });
          rendered.push({ source: ex.prompt.tex, display: true });
          const derivation = EXERCISE_WORDS[ex.type].derivation;
          if (derivation) renderDerivation(derivation(ex), new Numbers(4, 'hamilton'));
          else for (const s of solutionSteps(ex)) rendered.push({ source: s.tex, display: true });
        }
      }
    }
  }
  const ends = [
    [Quaternion.fromWXYZ(1, 0, 0, 0), Quaternion.fromWXYZ(-0.5, 0.5, 0.5, 0.5)],
    [Quaternion.fromWXYZ(1, 0, 0, 0), Quaternion.fromWXYZ(0, 1, 0, 0)], // q₁·q₂ = 0: equal arcs
    [Quaternion.fromWXYZ(1, 0, 0, 0), Quaternion.fromWXYZ(-1, 0, 0, 0)], // q₂ = −q₁
    [Quaternion.fromWXYZ(1, 0, 0, 0), Quaternion.fromWXYZ(1, 1e-6, 0, 0)], // a dot that rounds to 1
    [Quaternion.fromWXYZ(0.3, 0.1, -0.9, 0.2), Quaternion.fromWXYZ(0.3, 0.1, -0.9, 0.2)], // the same ends
    ...Array.from({ length: 4 }, () => [Quaternion.fromWXYZ(between(-1, 1), between(-1, 1), between(-1, 1), between(-1, 1)), Quaternion.fromWXYZ(between(-1, 1), between(-1, 1), between(-1, 1), between(-1, 1))]),
  ];
  for (const [from, to] of ends) {
    for (const u of [0, 0.3, 0.5, 1, 1e-9]) {
      for (const shortest of [true, false]) formulaHtml(traceSlerp(from, to, u, { shortest }), new Numbers(4, 'hamilton'));
    }
  }
  return [...new Map(rendered.map((r) => [`${r.display} ${r.source}`, r])).values()];
}

// U+200B: KaTeX puts a zero-width space in every vlist (a Safari fix); it draws nothing, and
// no KaTeX font has it, so it is not a glyph to keep.
const DRAWS_NOTHING = new Set(['\u200b']);
const hex = (ch: string) => `U+${ch.codePointAt(0)!.toString(16).toUpperCase().padStart(4, '0')} ${ch}`;

describe('the subset KaTeX fonts', () => {
  /** font file -> the characters drawn with it, over the whole sample. */
  let used: Map<string, Set<string>>;
  let samples = 0;
  beforeAll(() => {
    used = new Map();
    const sample = sampleTex();
    samples = sample.length;
    for (const { source, display } of sample) {
      for (const [font, chars] of charactersByFont(source, display)) {
        const all = used.get(font) ?? new Set<string>();
        for (const ch of chars) all.add(ch);
        used.set(font, all);
      }
    }
  });

  it('the sample is broad: thousands of formulas, drawn in the text, italic, bold and sized fonts', () => {
    expect(samples).toBeGreaterThan(2000);
    for (const font of ['Main-Regular', 'Math-Italic', 'Main-Bold', 'Size1-Regular']) expect(used.get(font)?.size ?? 0, font).toBeGreaterThan(0);
  });

  it('every font the TeX is drawn with is one the elements inline', () => {
    expect(KATEX_FONTS).toEqual(expect.arrayContaining([...used.keys()]));
  });

  it('every character drawn is in the subset of the font it is drawn with', async () => {
    const missing: string[] = [];
    for (const [font, chars] of used) {
      if (!KATEX_FONTS.includes(font)) continue; // the test above
      const subset = await fontCharacters(readFileSync(subsetFont(font)));
      const original = await fontCharacters(readFileSync(originalFont(font)));
      for (const ch of chars) {
        if (DRAWS_NOTHING.has(ch) || subset.has(ch.codePointAt(0)!)) continue;
        missing.push(`${font}: ${hex(ch)}${original.has(ch.codePointAt(0)!) ? '' : ' (not in KaTeX\'s font either)'}`);
      }
    }
    expect(missing, 'add them to web/scripts/katex-glyphs.mjs').toEqual([]);
  });
});

describe('the KaTeX fonts outside KaTeX', () => {
  // Some elements style their own labels with a KaTeX font (the rotation legend's "r = q p q⁻¹",
  // the u, t and angle labels): that text is not KaTeX's and not in the sample, so such a font
  // must keep every character KaTeX's font has.
  it('a font the elements\' own styles name keeps every character of KaTeX\'s font', async () => {
    const styled = new Set<string>();
    for (const f of readdirSync(new URL('../../web/src/elements', import.meta.url), { recursive: true, encoding: 'utf8' }).filter((f) => f.endsWith('.ts'))) {
      const text = readFileSync(new URL(`../../web/src/elements/${f}`, import.meta.url), 'utf8');
      for (const [, body] of text.matchAll(/\{([^{}]*font-family:\s*['"]?KaTeX_[^{}]*)\}/g)) {
        const family = /font-family:\s*['"]?(KaTeX_\w+)/.exec(body)![1];
        const file = fontFile(family, /font-weight:\s*(bold|700)/.exec(body)?.[1], /font-style:\s*italic/.test(body) ? 'italic' : 'normal');
        expect(file, `${f}: ${family}`).toBeDefined();
        styled.add(file!);
      }
    }
    expect([...styled]).toEqual(['Math-Italic']);
    for (const font of styled) {
      const subset = await fontCharacters(readFileSync(subsetFont(font)));
      const dropped = [...(await fontCharacters(readFileSync(originalFont(font))))].filter((c) => !subset.has(c));
      expect(dropped.map((c) => hex(String.fromCodePoint(c))), font).toEqual([]);
    }
  });
});

describe('what reaches KaTeX', () => {
  // The sample above covers the callers of tex(); a new one must be added to it.
  const files = (dir: string): string[] => readdirSync(new URL(`../../${dir}`, import.meta.url), { recursive: true, encoding: 'utf8' }).filter((f) => f.endsWith('.ts')).map((f) => `${dir}/${f}`);
  it('only tex.ts calls KaTeX, and only the rotation steps, the exercise element and the slerp formula call tex()', () => {
    const sources = files('web/src').filter((f) => !f.startsWith('web/src/generated')).map((f) => [f, readFileSync(new URL(`../../${f}`, import.meta.url), 'utf8')] as const);
    expect(sources.filter(([, text]) => /from 'katex'|katex\.render/.test(text)).map(([f]) => f)).toEqual(['web/src/elements/shared/tex.ts']);
    expect(sources.filter(([, text]) => /\btex\(/.test(text.replace(/^\s*(\/\/|\*).*$/gm, ''))).map(([f]) => f).sort()).toEqual([
      'web/src/elements/exercise/exercise-element.ts',
      'web/src/elements/shared/steps.ts',
      'web/src/elements/shared/tex.ts',
      'web/src/elements/slerp/formula.ts',
    ]);
  });
});
