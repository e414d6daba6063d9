// The S³ view in words: the readout under it (per frame while playing) and what the two
// canvases show, for screen readers.
import type { Quaternion } from '../../index.js';
import { Numbers, degreesText } from '../../core/format.js';
import type { HypersphereMode, HyperspherePoints } from './modes.js';

type V3 = [number, number, number];

const READOUT = new Numbers(4, 'hamilton');
const DESCRIPTION = new Numbers(3, 'hamilton');

/**
 * The readout: u (or θ), q or m, and where it is projected.
 * @param projected - the projection of q, or undefined where q is −1 (at infinity).
 */
export function readoutWords(mode: HypersphereMode, q: Quaternion, degrees: number, u: number, projected: ArrayLike<number> | undefined): string {
  const n = READOUT;
  const quat = n.quatText(q);
  const infinite = projected === undefined;
  const where = infinite ? 'at infinity' : `projected to ${n.vecText([projected[0], projected[1], projected[2]])}`;
  switch (mode) {
    case 'slerp':
      return `u = ${u.toFixed(2)} · q = slerp(q₁, q₂, u) = ${quat}, ${where}`;
    case 'left':
    case 'right':
      return `u = ${u.toFixed(2)} · m = ${quat}: p ↦ ${mode === 'left' ? 'm p' : 'p m'} takes 1 to m, ${where}`;
    case 'double-cover': {
      const past = degrees > 360 + 1e-9 ? ` · the same orientation as θ − 360° = ${degreesText(degrees - 360)}°, with −q` : '';
      const at = infinite ? ', at infinity: the body is back where it started, but q is not 1' : `, ${where}`;
      return `θ = ${degreesText(degrees)}° · q = ${infinite ? '−1' : quat}${at}${past}`;
    }
  }
}

/** What the S³ view shows (double cover: its readout, `readout`). */
export function viewWords(mode: HypersphereMode, p: HyperspherePoints, u: number, readout: string): string {
  const n = DESCRIPTION;
  const at = (v: V3 | null) => (v ? n.vecText(v) : 'infinity');
  const base = 'Unit quaternions (S³) projected from −1: 1 at the origin, the pure unit quaternions on the unit sphere, −1 at infinity.';
  const text: Record<HypersphereMode, string> = {
    slerp: `${base} q₁ at ${at(p.from)}, q₂ at ${at(p.to)}, q = slerp(q₁, q₂, ${u.toFixed(2)}) at ${at(p.current)} on their great circle; −q₁ at ${at(p.fromAntipode)} and −q₂ at ${at(p.toAntipode)} are the same rotations.`,
    left: `${base} Every point p moved to m p, m at ${at(p.current)}: the sphere and the circles through 1 and i, j, k move with it.`,
    right: `${base} Every point p moved to p m, m at ${at(p.current)}: the sphere and the circles through 1 and i, j, k move with it.`,
    'double-cover': `${base} ${readout}.`,
  };
  return text[mode];
}

/** What the body's view shows. */
export function bodyWords(q: Quaternion): string {
  return `The body in the orientation q = ${DESCRIPTION.quatText(q)}.`;
}
