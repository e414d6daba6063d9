// TeX on screen: KaTeX rendering inside shadow roots (the TeX itself is written by core/format.ts).
import katex from 'katex';
// The stylesheet as text (`?raw`: its font URLs untouched); the fonts: katex-fonts.ts.
import katexCss from 'katex/dist/katex.min.css?raw';
import { FONTS } from './katex-fonts.js';
import { constructedSheet } from './sheet.js';

const katexSheet = constructedSheet(katexCss.replace(/@font-face\s*\{[^}]*\}/g, ''));
let fontsAdded = false;

// KaTeX's HTML places the parts of a formula with style="…" attributes, which a
// Content-Security-Policy without style-src 'unsafe-inline' refuses (and the formula falls
// apart). tex() turns each distinct one into a rule of this constructed sheet, which CSP
// allows, keyed by a data attribute; !important keeps an inline style's precedence.
const placementStyles = constructedSheet('');
const placements = new Map<string, string>();
const INLINE_STYLE = / style="([^"]*)"/g;

/** `html` with each style attribute replaced by a data-katex-style key of a rule. */
function withoutInlineStyles(html: string): string {
  return html.replace(INLINE_STYLE, (_, style: string) => {
    let key = placements.get(style);
    if (key === undefined) {
      key = String(placements.size);
      placements.set(style, key);
      const declarations = style.split(';').filter((d) => d.trim()).map((d) => `${d} !important`).join('; ');
      placementStyles().insertRule(`[data-katex-style="${key}"] { ${declarations} }`, placementStyles().cssRules.length);
    }
    return ` data-katex-style="${key}"`;
  });
}

/**
 * Gives a shadow root KaTeX's styles. Fonts declared inside a shadow root are ignored by
 * browsers, so the fonts are added to the document once, through the FontFace API (with
 * the family, style and weight KaTeX's own @font-face rules give them).
 */
export function adoptMathStyles(root: ShadowRoot): void {
  if (!fontsAdded) {
    fontsAdded = true;
    for (const rule of katexCss.match(/@font-face\s*\{[^}]*\}/g) ?? []) {
      const file = /fonts\/(KaTeX_[\w-]+)\.woff2/.exec(rule)?.[1];
      const family = /font-family:\s*([\w-]+)/.exec(rule)?.[1];
      if (!file || !family || !FONTS[file]) continue;
      const face = new FontFace(family, `url(${FONTS[file]}) format("woff2")`, {
        style: /font-style:\s*italic/.test(rule) ? 'italic' : 'normal',
        weight: /font-weight:\s*(700|bold)/.test(rule) ? '700' : '400',
        display: 'block',
      });
      document.fonts.add(face);
    }
  }
  root.adoptedStyleSheets = [...root.adoptedStyleSheets, katexSheet(), placementStyles()];
}

/**
 * TeX → HTML with MathML for screen readers, with no style attributes (for a shadow root that
 * {@link adoptMathStyles} gave the rules they became). Only TeX built here from numbers is
 * ever rendered, never text from attributes or students.
 */
export function tex(source: string, display = false): string {
  return withoutInlineStyles(katex.renderToString(source, { output: 'htmlAndMathml', displayMode: display, throwOnError: false, strict: false }));
}

// The numbers' writers moved to core/format.ts; importers from before the move take them here.
export { ExactNumbers, type Notation, Numbers } from '../../core/format.js';

/**
 * Whether a norm that is not 1 is 1 up to the rounding of typed digits (0.7071 for √2/2
 * gives 0.99999): such inputs are named gently, not as "not unit".
 */
export function unitUpToRounding(norm: number): boolean {
  return Math.abs(norm - 1) < 1e-3;
}
