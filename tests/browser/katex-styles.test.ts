// tex() hands out KaTeX's HTML with no style="…" attributes (which a Content-Security-Policy
// without style-src 'unsafe-inline' refuses): each became a rule of a constructed sheet that
// adoptMathStyles() gives a shadow root. The formulas must be laid out exactly as KaTeX's
// own inline-styled output is.
import katex from 'katex';
import { afterEach, describe, expect, it } from 'vitest';
import { adoptMathStyles, tex } from '../../web/src/elements/shared/tex.js';

afterEach(() => document.body.replaceChildren());

// TeX of the kinds the elements write: fractions, roots, sub- and superscripts, accents,
// matrices, big delimiters, spacing.
const SOURCES = [
  String.raw`\hat n = \frac{\mathbf a}{\lVert \mathbf a \rVert} = \frac{(0,\ 0,\ 1)}{1}`,
  String.raw`q = \left(\cos\frac{\theta}{2},\ \sin\frac{\theta}{2}\,\hat n\right),\quad \lVert q \rVert^2 = s^2 + x^2 + y^2 + z^2`,
  String.raw`\operatorname{slerp}(q_1, q_2; u) = \frac{\sin((1-u)\,\omega)}{\sin\omega}\,q_1 + \frac{\sin(u\,\omega)}{\sin\omega}\,q_2,\quad \omega = \arccos(q_1 \cdot q_2)`,
  String.raw`M = \begin{bmatrix} 1 - 2(y^2 + z^2) & 2(xy - wz) \\ 2(xy + wz) & 1 - 2(x^2 + z^2) \end{bmatrix},\quad \sqrt{\tfrac{1}{2}} = 0.7071`,
];

/** A shadow root with KaTeX's styles, showing `html`. */
function shown(html: string): ShadowRoot {
  const host = document.createElement('div');
  host.style.width = '900px';
  document.body.append(host);
  const root = host.attachShadow({ mode: 'open' });
  adoptMathStyles(root);
  root.innerHTML = html;
  return root;
}

/** Where every part of the formula is, relative to the formula. */
function layout(root: ShadowRoot): number[][] {
  const all = [...root.querySelectorAll('.katex-html, .katex-html *')];
  const origin = all[0].getBoundingClientRect();
  return all.map((e) => {
    const r = e.getBoundingClientRect();
    return [r.left - origin.left, r.top - origin.top, r.width, r.height].map((v) => Math.round(v * 100) / 100);
  });
}

describe('tex()', () => {
  for (const [i, source] of SOURCES.entries()) {
    it(`formula ${i + 1}: no style attribute, and the same layout as KaTeX's inline styles give`, async () => {
      await document.fonts.ready;
      const html = tex(source, true);
      expect(html, 'KaTeX placed something (the test means something)').toContain('vlist');
      const ours = shown(html);
      expect(ours.querySelectorAll('[style]'), 'no style attributes').toHaveLength(0);
      const katexOwn = shown(katex.renderToString(source, { output: 'htmlAndMathml', displayMode: true, throwOnError: false, strict: false }));
      expect(katexOwn.querySelectorAll('[style]').length, "KaTeX's own output has style attributes").toBeGreaterThan(0);
      await document.fonts.ready;
      expect(layout(ours)).toEqual(layout(katexOwn));
    });
  }

  it('gives the same text the same rules (a formula redrawn adds none)', () => {
    const root = shown(tex(SOURCES[2], true));
    const sheet = root.adoptedStyleSheets.at(-1)!;
    const rules = sheet.cssRules.length;
    tex(SOURCES[2], true);
    expect(sheet.cssRules.length).toBe(rules);
  });
});
