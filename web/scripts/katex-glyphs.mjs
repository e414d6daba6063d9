// @ts-check
// The characters kept in the KaTeX fonts the elements inline (web/src/elements/shared/tex.ts),
// subset at build time by web/scripts/katex-fonts.mjs. quatlab renders only TeX it writes
// itself (core/format.ts, core/exercise-*.ts, the step writers in elements/shared/, the exercise
// types' solution.ts, the slerp formula), never an author's or a student's, so the fonts need
// only what those writers can emit. The set is generous on purpose: a missing glyph is a
// visible defect, a few hundred bytes are not. tests/node/katex-glyphs.test.ts renders a broad
// sample of every writer's TeX and fails if KaTeX puts a character in a font whose subset
// lacks it. Each font keeps the characters of this set that it has; the rest are dropped.
// Math-Italic must keep all it has (ASCII letters and digits, Greek): the elements also style
// their own labels with it (the rotation legend, the u, t and angle labels), which the test
// checks too.

/** The fonts inlined: KaTeX's file names (katex/dist/fonts/KaTeX_<name>.woff2). */
export const KATEX_FONTS = ['Main-Regular', 'Main-Bold', 'Math-Italic', 'Size1-Regular', 'Size2-Regular', 'Size3-Regular', 'Size4-Regular'];

/** Code points first to last, as a string. */
const range = (/** @type {number} */ first, /** @type {number} */ last) => String.fromCodePoint(...Array.from({ length: last - first + 1 }, (_, i) => first + i));

/** @typedef {[characters: string, why: string]} GlyphGroup */
/** @type {GlyphGroup[]} */
export const GLYPH_GROUPS = [
  [range(0x20, 0x7e), 'printable ASCII: digits, letters (variables, \\text words, \\sin, \\cos), + - = ( ) [ ] { } | / , . : ; < > … (the Size fonts hold the sized ( ) [ ] { } / \\ |)'],
  ['\u00a0', 'no-break space: KaTeX\'s ~ and the spaces of \\text'],
  ['°±·×÷¬', 'Latin-1 signs: degrees, \\pm, a middle dot typed in \\text, \\times (cross products), \\div, \\neg'],
  ['\u0131\u0237\ue131\ue237', 'dotless ı and ȷ (and KaTeX\'s private italic ones): KaTeX puts accents (\\hat, \\vec) on i and j without their dot'],
  ['ˆˇˉ˘˙˚˜\u0302\u0303\u20d7', 'accents: \\hat n (the unit axis), \\check, \\bar, \\breve, \\dot, \\tilde; the wide \\hat, \\tilde (Size fonts); \\vec\'s arrow'],
  [range(0x391, 0x3a9) + range(0x3b1, 0x3c9) + 'ϑϕϖϱϵ', 'all Greek: capitals (Main-Regular), small letters (Math-Italic: \\theta, \\omega, \\pi, \\phi, \\psi, \\alpha …) and KaTeX\'s variants (\\phi is ϕ, \\epsilon ϵ)'],
  [range(0x2002, 0x200a) + '–—‘’“”', 'the spaces of \\quad, \\, and \\ , dashes and quotes in \\text'],
  ['‖', '\\lVert, \\rVert, \\| : the norms ‖q‖, ‖v‖ of every derivation'],
  ['′″‴', 'primes: q\', v\' and the intrinsic axes y′, z″ of Euler sequences'],
  ['…⋯⋮⋱', '\\ldots, \\cdots, \\vdots, \\ddots (matrices)'],
  ['←→↑↓↔↦⇐⇒⇑⇓⇔⟵⟶⟹⟼', 'arrows: \\to (q₂ → −q₂), \\Rightarrow, \\mapsto, \\leftrightarrow, their long forms; ↑ ↓ ⇑ ⇓ are sized by Size1'],
  ['−∓∗∘∙√∝∞∠∣∥∧∨∩∪∫∬∮∼≃≅≈≠≡≤≥≪≫⊂⊃⊆⊇⊕⊖⊗⊘⊙⊥⋅⋆∈∉∋∀∃∂∇∅∑∏∐⨀⨁⨂⨄⨆⋀⋁⋂⋃', 'operators and relations: − (every minus), ⋅ (\\cdot), ∘ (^\\circ, degrees), ∗ (q*), √, ∥ and ⊥ (v∥, v⊥), ≈, ≠, ≤, ≥, ⊗, and the big operators (Size1, Size2)'],
  ['⌈⌉⌊⌋⟨⟩', 'ceilings, floors and angle brackets (sized by the Size fonts)'],
  [range(0x239b, 0x23ad) + '⎷⏐', 'pieces of \\left( \\right) and brackets taller than Size4 (Size4), of a tall root, and of a tall | or ‖ (Size1)'],
  ['\ue000\ue001' + range(0xe150, 0xe154), 'KaTeX\'s private pieces of tall parentheses and braces (Size4)'],
];

/**
 * Fonts that keep fewer characters than the groups give: bold is drawn only by `\mathbf`,
 * which quatlab's TeX puts on single letters (𝐯, 𝐚, 𝐚₁: core/exercise-format.ts, the step
 * writers); its subscripts and primes are in Main-Regular. 17 KB of bold → 4 KB.
 * @type {Record<string, GlyphGroup>}
 */
export const FONT_ONLY = {
  'Main-Bold': [range(0x41, 0x5a) + range(0x61, 0x7a) + range(0x30, 0x39), 'Latin letters and digits, the only characters \\mathbf is given'],
};

/**
 * The text handed to the subsetter for a font: every character of {@link GLYPH_GROUPS}, or the
 * font's own set of {@link FONT_ONLY}.
 * @param {string} [font] a KaTeX font file name (Main-Bold); none: the groups' characters
 */
export function glyphText(font) {
  const only = font === undefined ? undefined : FONT_ONLY[font];
  return only ? only[0] : GLYPH_GROUPS.map(([characters]) => characters).join('');
}
