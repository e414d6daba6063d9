// The plot of compare mode, two panels over one u axis. Above: the angle the body has turned
// from q₁, against u; slerp turns at constant angular speed (a straight line), nlerp does
// not (a curve, but close to the line). Below: the difference nlerp − slerp in degrees on its
// own scale, so that it shows even when it is a degree or two. The angles come in already
// computed (the core's angleTo, in degrees); this only draws them.
import { degreesText } from '../../core/format.js';

const NS = 'http://www.w3.org/2000/svg';

// The panels inside the 260 × 232 viewBox.
export const PLOT_BOX = { width: 260, height: 232 };
const LEFT = 46;
const WIDTH = 202;
const TOP = 10; // the angle panel
const HEIGHT = 96;
const D_TOP = 124; // the difference panel
const D_HEIGHT = 72;
const BOTTOM = D_TOP + D_HEIGHT;

function el<K extends keyof SVGElementTagNameMap>(name: K, attributes: Record<string, string | number>, text?: string): SVGElementTagNameMap[K] {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attributes)) e.setAttribute(k, String(v));
  if (text !== undefined) e.textContent = text;
  return e;
}

/** One curve: values (degrees) at equally spaced u from 0 to 1; `null` where undefined. */
export type Samples = readonly (number | null)[];

/** Where nlerp is farthest ahead of slerp and farthest behind (degrees, positive when ahead), and at which u. */
export interface Extremes {
  ahead: { by: number; u: number };
  behind: { by: number; u: number };
}

/** The largest positive and negative differences of the samples (0 at u = 0 when none). */
export function extremes(difference: Samples): Extremes {
  const out: Extremes = { ahead: { by: 0, u: 0 }, behind: { by: 0, u: 0 } };
  difference.forEach((d, i) => {
    if (d === null) return;
    const u = i / (difference.length - 1);
    if (d > out.ahead.by) out.ahead = { by: d, u };
    if (-d > out.behind.by) out.behind = { by: -d, u };
  });
  return out;
}

/** The differences nlerp − slerp, sample by sample (null where nlerp is undefined). */
export function differences(slerp: Samples, nlerp: Samples): (number | null)[] {
  return nlerp.map((n, i) => (n === null || slerp[i] === null ? null : n - (slerp[i] as number)));
}

/** The difference in words: how far nlerp falls behind and runs ahead, in the order it does. */
export function differenceWords(e: Extremes): string {
  const small = 0.05;
  if (e.ahead.by < small && e.behind.by < small) {
    return 'nlerp and slerp differ by less than 0.05° here: q₁ and q₂ are so close that nlerp is nearly slerp.';
  }
  const at = (u: number) => `u ≈ ${u.toFixed(2)}`;
  const behind = `falls behind slerp by up to ${degreesText(e.behind.by)}° (at ${at(e.behind.u)})`;
  const ahead = `runs ahead by up to ${degreesText(e.ahead.by)}° (at ${at(e.ahead.u)})`;
  const parts = e.behind.by < small ? [ahead] : e.ahead.by < small ? [behind] : e.behind.u <= e.ahead.u ? [behind, `then ${ahead}`] : [ahead, `then ${behind.replace('slerp ', '')}`];
  return `nlerp ${parts.join(', ')}: its angular speed is not constant, slerp’s is.`;
}

export class AnglePlot {
  readonly svg: SVGSVGElement;
  readonly #slerp: SVGPathElement;
  readonly #nlerp: SVGPathElement;
  readonly #difference: SVGPathElement;
  readonly #differenceFill: SVGPathElement;
  readonly #marker: SVGLineElement;
  readonly #top: SVGTextElement;
  readonly #dTop: SVGTextElement;
  readonly #dBottom: SVGTextElement;
  /** The difference panel's scale: ± this many degrees at its top and bottom edges. */
  scale = 1;

  constructor() {
    this.svg = el('svg', { viewBox: `0 0 ${PLOT_BOX.width} ${PLOT_BOX.height}`, role: 'img', 'aria-label': 'angle turned from q₁ against u, for slerp and nlerp, and their difference' });
    const tick = (x: number, y: number, text: string, anchor = 'end') => el('text', { class: 'tick', x, y, 'text-anchor': anchor }, text);
    const title = (y: number, text: string) => el('text', { class: 'axis-title', transform: `translate(9 ${y}) rotate(-90)`, 'text-anchor': 'middle' }, text);
    // The angle panel.
    const axes = el('path', { class: 'axes', d: `M${LEFT} ${TOP}V${TOP + HEIGHT}H${LEFT + WIDTH}` });
    this.#top = tick(LEFT - 4, TOP + 4, '');
    const zero = tick(LEFT - 4, TOP + HEIGHT + 4, '0°');
    const grid = el('path', { class: 'grid', d: `M${LEFT} ${TOP}H${LEFT + WIDTH}M${LEFT + WIDTH / 2} ${TOP}V${TOP + HEIGHT}` });
    this.#nlerp = el('path', { class: 'nlerp', d: '' });
    this.#slerp = el('path', { class: 'slerp', d: '' });
    // The difference panel: its zero line is slerp itself.
    const mid = D_TOP + D_HEIGHT / 2;
    const dAxes = el('path', { class: 'axes', d: `M${LEFT} ${D_TOP}V${BOTTOM}` });
    const dZero = el('path', { class: 'zero', d: `M${LEFT} ${mid}H${LEFT + WIDTH}` });
    const dGrid = el('path', { class: 'grid', d: `M${LEFT} ${D_TOP}H${LEFT + WIDTH}M${LEFT} ${BOTTOM}H${LEFT + WIDTH}M${LEFT + WIDTH / 2} ${D_TOP}V${BOTTOM}` });
    this.#dTop = tick(LEFT - 4, D_TOP + 4, '');
    this.#dBottom = tick(LEFT - 4, BOTTOM + 3, '');
    const dMid = tick(LEFT - 4, mid + 4, '0');
    this.#differenceFill = el('path', { class: 'difference-fill', d: '' });
    this.#difference = el('path', { class: 'difference', d: '' });
    const u0 = tick(LEFT, BOTTOM + 14, '0', 'middle');
    const u1 = tick(LEFT + WIDTH, BOTTOM + 14, '1', 'middle');
    const uLabel = el('text', { class: 'label', x: LEFT + WIDTH / 2, y: BOTTOM + 27, 'text-anchor': 'middle' }, 'u');
    this.#marker = el('line', { class: 'marker', x1: LEFT, x2: LEFT, y1: TOP, y2: BOTTOM });
    this.svg.append(
      grid, axes, this.#top, zero, title(TOP + HEIGHT / 2, 'angle turned'), this.#nlerp, this.#slerp,
      dGrid, dAxes, dZero, this.#dTop, dMid, this.#dBottom, title(mid, 'nlerp − slerp'), this.#differenceFill, this.#difference,
      u0, u1, uLabel, this.#marker,
    );
  }

  /**
   * Draws the curves (degrees at equally spaced u). The angle panel runs from 0 to the largest
   * angle (at least 1°); the difference panel from −s to s, s a little above the largest
   * difference (at least 0.01°), so that the difference fills it whatever its size.
   */
  set(slerp: Samples, nlerp: Samples): void {
    const max = Math.max(1, ...slerp.map((a) => a ?? 0), ...nlerp.map((a) => a ?? 0));
    this.#top.textContent = `${degreesText(max)}°`;
    const difference = differences(slerp, nlerp);
    const e = extremes(difference);
    this.scale = niceScale(Math.max(e.ahead.by, e.behind.by));
    this.#dTop.textContent = `+${degreesText(this.scale)}°`;
    this.#dBottom.textContent = `−${degreesText(this.scale)}°`;
    const x = (i: number, n: number) => LEFT + (WIDTH * i) / (n - 1);
    const d = (samples: Samples, y: (a: number) => number) => {
      let path = '';
      let pen = false;
      samples.forEach((a, i) => {
        if (a === null) {
          pen = false; // a gap where the curve is undefined
          return;
        }
        path += `${pen ? 'L' : 'M'}${x(i, samples.length).toFixed(2)} ${y(a).toFixed(2)}`;
        pen = true;
      });
      return path;
    };
    const angleY = (a: number) => TOP + HEIGHT - (HEIGHT * a) / max;
    this.#slerp.setAttribute('d', d(slerp, angleY));
    this.#nlerp.setAttribute('d', d(nlerp, angleY));
    const mid = D_TOP + D_HEIGHT / 2;
    const differenceY = (a: number) => mid - (D_HEIGHT / 2) * (a / this.scale);
    const line = d(difference, differenceY);
    this.#difference.setAttribute('d', line);
    // The area between the difference and 0, when the curve has no gap.
    const ok = difference.every((a) => a !== null) && difference.length > 1;
    this.#differenceFill.setAttribute('d', ok ? `${line}L${x(difference.length - 1, difference.length).toFixed(2)} ${mid}L${LEFT} ${mid}Z` : '');
    this.svg.setAttribute('aria-label', `angle turned from q₁ against u, for slerp (a straight line) and nlerp; below, nlerp − slerp on a scale of ±${degreesText(this.scale)}°. ${differenceWords(e)}`);
  }

  /** Moves the marker to u (through the SVG DOM: no strings made per frame). */
  setU(u: number): void {
    const x = LEFT + WIDTH * u;
    this.#marker.x1.baseVal.value = x;
    this.#marker.x2.baseVal.value = x;
  }
}

/** The smallest of 0.01, 0.015, 0.02, 0.03, 0.04, 0.05, 0.075, 0.1, … degrees that is at least `m` (×1.05, for a margin). */
function niceScale(m: number): number {
  const target = Math.max(0.01, m * 1.05);
  let step = 0.01;
  for (;;) {
    for (const k of [1, 1.5, 2, 3, 4, 5, 7.5]) if (k * step >= target - 1e-12) return Number((k * step).toPrecision(3));
    step *= 10;
  }
}
