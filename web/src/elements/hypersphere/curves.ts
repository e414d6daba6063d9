// Curves and points of S³ drawn by stereographic projection from −1, moved by a unit
// quaternion m on the left (p ↦ m p) or the right (p ↦ p m). The per-frame path projects
// through the core's stereographicInto, which writes into a given array: a frame allocates nothing.
import * as THREE from 'three';
import type { Quaternion } from '../../index.js';
import { stereographicInto } from '../../core/stereographic.js';

/** How a curve's points are moved before projecting: not at all, m p or p m. */
export type Side = 'none' | 'left' | 'right';

/** Points farther out than this are not drawn: near −1 the projection runs off to infinity. */
const FAR = 6;

/** Where a point is projected before it is known to be near enough to draw (a frame allocates nothing). */
const PROJECTED = new Float64Array(3);

/**
 * Multiplies (w, x, y, z) by m on `side` and projects it; writes the point into `out` at `i`.
 * @returns false where the point is −1 or projects beyond {@link FAR}.
 */
export function projectMoved(m: Quaternion, side: Side, w: number, x: number, y: number, z: number, out: Float32Array | Float64Array, i: number): boolean {
  const p = PROJECTED;
  if (!stereographicInto(w, x, y, z, p, 0, side === 'none' ? undefined : m, side === 'none' ? undefined : side)) return false;
  if (!(Math.abs(p[0]) < FAR && Math.abs(p[1]) < FAR && Math.abs(p[2]) < FAR)) return false;
  out[i] = p[0];
  out[i + 1] = p[1];
  out[i + 2] = p[2];
  return true;
}

/**
 * A curve on S³ given by sample quaternions, drawn as line segments between consecutive
 * projected samples (a segment is left out where an end runs off towards −1).
 */
export class Curve {
  readonly object: THREE.LineSegments;
  readonly #material: THREE.LineDashedMaterial | THREE.LineBasicMaterial;
  #samples = new Float64Array(0);
  #breaks = new Uint8Array(0);
  readonly #point = new Float64Array(6);

  /** @param capacity - the most samples the curve will hold. */
  constructor(color: string, readonly capacity: number, dashed = false) {
    this.#material = dashed
      ? new THREE.LineDashedMaterial({ color: new THREE.Color(color), dashSize: 0.08, gapSize: 0.06, transparent: true })
      : new THREE.LineBasicMaterial({ color: new THREE.Color(color), transparent: true });
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(capacity * 6), 3));
    geometry.setDrawRange(0, 0);
    // The curve moves every frame within the drawn region: no per-frame bounding sphere.
    geometry.boundingSphere = new THREE.Sphere(new THREE.Vector3(), FAR * 2);
    this.object = new THREE.LineSegments(geometry, this.#material);
    this.object.frustumCulled = false;
  }

  /**
   * Sets the samples: quaternions in display order (w, x, y, z) one after another; a
   * `breaks[k] = 1` leaves out the segment from sample k to k + 1 (separate pieces).
   */
  setSamples(samples: Float64Array, breaks = new Uint8Array(samples.length / 4)): void {
    this.#samples = samples.slice(0, this.capacity * 4);
    this.#breaks = breaks;
  }

  /** Moves and projects the samples and redraws the segments. */
  update(m: Quaternion, side: Side): void {
    const s = this.#samples;
    const p = this.#point;
    const attribute = this.object.geometry.getAttribute('position') as THREE.BufferAttribute;
    const out = attribute.array as Float32Array;
    const count = s.length / 4;
    let n = 0;
    let previous = count > 0 && projectMoved(m, side, s[0], s[1], s[2], s[3], p, 0);
    for (let k = 1; k < count; k++) {
      const ok = projectMoved(m, side, s[4 * k], s[4 * k + 1], s[4 * k + 2], s[4 * k + 3], p, 3);
      if (ok && previous && !this.#breaks[k - 1]) {
        for (let j = 0; j < 6; j++) out[n * 6 + j] = p[j];
        n++;
      }
      p[0] = p[3];
      p[1] = p[4];
      p[2] = p[5];
      previous = ok;
    }
    this.object.geometry.setDrawRange(0, n * 2);
    attribute.needsUpdate = true;
    if (this.#material instanceof THREE.LineDashedMaterial) this.object.computeLineDistances();
  }

  setColor(color: string): void {
    this.#material.color.set(color);
  }
}
