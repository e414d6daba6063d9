// The colours of the rotation's view, light and dark: the sweep of v and the half-angle mode's
// second half turn each have their own, legible on the background (contrast ≥ 3:1, for lines,
// as r's is), and apart from every other colour of the view, r's orange included (CIELAB ΔE ≥ 15) with normal colour
// vision and under simulated protanopia, deuteranopia and tritanopia (Machado et al. 2009,
// severity 1). Read from the theme's CSS, so that a changed colour is checked.
import { describe, expect, it } from 'vitest';
import { themeCss } from '../../web/src/elements/shared/theme.js';

type RGB = [number, number, number];
const hex = (h: string): RGB => [1, 3, 5].map((i) => parseInt(h.slice(i, i + 2), 16) / 255) as RGB;
const linear = (c: number) => (c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4);
const luminance = (c: RGB) => { const [r, g, b] = c.map(linear); return 0.2126 * r + 0.7152 * g + 0.0722 * b; };
const contrast = (a: RGB, b: RGB) => {
  const [hi, lo] = [luminance(a), luminance(b)].sort((x, y) => y - x);
  return (hi + 0.05) / (lo + 0.05);
};
const SIMULATIONS: Record<string, number[][] | undefined> = {
  normal: undefined,
  protanopia: [[0.152286, 1.052583, -0.204868], [0.114503, 0.786281, 0.099216], [-0.003882, -0.048116, 1.051998]],
  deuteranopia: [[0.367322, 0.860646, -0.227968], [0.280085, 0.672501, 0.047413], [-0.01182, 0.04294, 0.968881]],
  tritanopia: [[1.255528, -0.076749, -0.178779], [-0.078411, 0.930809, 0.147602], [0.004733, 0.691367, 0.3039]],
};
function lab([r, g, b]: RGB): RGB {
  const f = (t: number) => (t > 0.008856 ? Math.cbrt(t) : 7.787 * t + 16 / 116);
  const [x, y, z] = [(0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047, 0.2126 * r + 0.7152 * g + 0.0722 * b, (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883];
  return [116 * f(y) - 16, 500 * (f(x) - f(y)), 200 * (f(y) - f(z))];
}
function seen(c: RGB, m: number[][] | undefined): RGB {
  const l = c.map(linear) as RGB;
  return m ? (m.map((row) => Math.max(0, row[0] * l[0] + row[1] * l[1] + row[2] * l[2])) as RGB) : l;
}
const deltaE = (a: RGB, b: RGB, m: number[][] | undefined) => Math.hypot(...lab(seen(a, m)).map((c, i) => c - lab(seen(b, m))[i]));

/** The custom properties of the first `:host { … }` block after `after` in the theme. */
function colours(after: string): Record<string, RGB> {
  const start = themeCss.indexOf(after);
  const block = themeCss.slice(start, themeCss.indexOf('}', start));
  return Object.fromEntries([...block.matchAll(/--quatlab-([\w-]+):\s*(#[0-9a-f]{6});/g)].map((m) => [m[1], hex(m[2])]));
}

const SCHEMES = { light: colours(':host {'), dark: colours('@media (prefers-color-scheme: dark)') };
const DRAWN = ['x-color', 'y-color', 'z-color', 'v-color', 'r-color', 'axis-color', 'scaled-color', 'mid-color', 'sweep-color', 'second-half-color'];
// The two new colours, each against every colour drawn (r included); r against the others is older.
const OWN = ['sweep-color', 'second-half-color'];

describe("the rotation view's colours", () => {
  for (const [scheme, c] of Object.entries(SCHEMES)) {
    it(`${scheme}: r, the sweep and the second half turn are legible and apart from every other colour, in every vision`, () => {
      for (const name of DRAWN) expect(c[name], `${scheme} --quatlab-${name}`).toBeDefined();
      for (const name of [...OWN, 'r-color']) expect(contrast(c[name], c.bg), `${scheme}: ${name} on the background`).toBeGreaterThanOrEqual(3);
      for (const name of OWN) {
        for (const other of DRAWN.filter((o) => o !== name)) {
          for (const [vision, m] of Object.entries(SIMULATIONS)) {
            expect(deltaE(c[name], c[other], m), `${scheme}, ${vision}: ${name} vs ${other}`).toBeGreaterThanOrEqual(15);
          }
        }
      }
    });
  }
});
