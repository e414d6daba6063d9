// The plot of the jump demonstration: the three Euler angles against u along the slerp path
// through the lock (above; broken where an angle jumps), and q's four components against u
// (below; smooth). Plain SVG from samples computed by lock.ts.
import { toDegrees } from '../../index.js';
import type { JumpSamples } from './lock.js';

const NS = 'http://www.w3.org/2000/svg';
export const PLOT_BOX = { width: 300, height: 250 };
const LEFT = 44;
const WIDTH = 244;
const ANGLES = { top: 12, height: 100 };
const COMPONENTS = { top: 136, height: 84 };
/** A step larger than this between samples is drawn as a break (a jump), not a line. */
const JUMP = Math.PI / 4;

function el<K extends keyof SVGElementTagNameMap>(name: K, attributes: Record<string, string | number>, text?: string): SVGElementTagNameMap[K] {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attributes)) e.setAttribute(k, String(v));
  if (text !== undefined) e.textContent = text;
  return e;
}

const x = (u: number) => LEFT + u * WIDTH;

/** The path through (u, value) points, broken where `broken(k)` says the step into sample k jumps. */
function pathData(u: number[], y: (k: number) => number, broken: (k: number) => boolean): string {
  return u.map((v, k) => `${k === 0 || broken(k) ? 'M' : 'L'}${x(v).toFixed(1)},${y(k).toFixed(1)}`).join(' ');
}

/** Draws the demonstration's plot into `svg` (replacing what was there). */
export function drawJumpPlot(svg: SVGSVGElement, samples: JumpSamples, letters: readonly string[]): void {
  svg.replaceChildren();
  svg.setAttribute('viewBox', `0 0 ${PLOT_BOX.width} ${PLOT_BOX.height}`);
  const angleY = (deg: number) => ANGLES.top + ((180 - deg) / 360) * ANGLES.height;
  const compY = (v: number) => COMPONENTS.top + ((1 - v) / 2) * COMPONENTS.height;
  for (const [top, height, ticks] of [[ANGLES.top, ANGLES.height, [['180°', 180], ['0°', 0], ['−180°', -180]]], [COMPONENTS.top, COMPONENTS.height, [['1', 1], ['0', 0], ['−1', -1]]]] as const) {
    svg.append(el('rect', { x: LEFT, y: top, width: WIDTH, height, class: 'frame' }));
    for (const [label, value] of ticks) {
      const y = top === ANGLES.top ? angleY(value) : compY(value);
      svg.append(el('line', { x1: LEFT, x2: LEFT + WIDTH, y1: y, y2: y, class: 'grid' }), el('text', { x: LEFT - 4, y: y + 3.5, class: 'tick', 'text-anchor': 'end' }, label));
    }
  }
  svg.append(el('line', { x1: x(0.5), x2: x(0.5), y1: ANGLES.top, y2: COMPONENTS.top + COMPONENTS.height, class: 'lock-line' }));
  svg.append(el('text', { x: x(0.5) + 3, y: ANGLES.top + 10, class: 'tick' }, 'lock'));
  const degrees = samples.angles.map((a) => a.map((r) => toDegrees(r)));
  for (let j = 0; j < 3; j++) {
    const jumps = (k: number) => Math.abs(samples.angles[k][j] - samples.angles[k - 1][j]) > JUMP;
    svg.append(el('path', { d: pathData(samples.u, (k) => angleY(degrees[k][j]), jumps), class: `curve angle a${j} axis-${letters[j].toLowerCase()}` }));
  }
  ['w', 'x', 'y', 'z'].forEach((name, j) => {
    svg.append(el('path', { d: pathData(samples.u, (k) => compY(samples.quaternion[k][j]), () => false), class: `curve component c-${name}` }));
  });
  const bottom = COMPONENTS.top + COMPONENTS.height;
  svg.append(
    el('text', { x: LEFT, y: bottom + 14, class: 'tick' }, 'u = 0'),
    el('text', { x: LEFT + WIDTH, y: bottom + 14, class: 'tick', 'text-anchor': 'end' }, 'u = 1'),
    el('text', { x: LEFT + 4, y: ANGLES.top + ANGLES.height - 4, class: 'panel-title' }, `angles ${letters.map((l, k) => `${l.toLowerCase()}${['', '′', '″'][k]}`).join(', ')}`),
    el('text', { x: LEFT + 4, y: COMPONENTS.top + COMPONENTS.height - 4, class: 'panel-title' }, 'q: w, x, y, z'),
  );
}

/** The demonstration in words (the plot's text alternative). */
export function jumpWords(samples: JumpSamples): string {
  const jump = Math.round(toDegrees(samples.largestAngleStep));
  return `Along slerp from 10° before the lock to 10° after it, about the lost axis: an Euler angle jumps by up to ${jump}° between two neighbouring samples (1/${samples.u.length - 1} of the way apart), ` +
    `while no component of q changes by more than ${samples.largestQuaternionStep.toFixed(3)}.`;
}
