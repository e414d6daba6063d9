// The gimbal of <quatlab-euler>: three nested rings, each turning about its own axis in the
// order of the (intrinsic reading of the) sequence, the body inside the innermost, and each
// ring's axis drawn through its pivots and labelled (x, y′, z″). A ring lies in the plane of
// its own axis and the next ring's axis (where that ring's pivots sit), so at zero the three
// planes are perpendicular and at lock two axes are seen to coincide.
import * as THREE from 'three';
import type { EulerFrame, EulerOrder } from '../../index.js';
import { Body } from '../shared/body.js';
import { Path, readPalette, textSprite } from '../shared/scene.js';
import { intrinsicReading } from './lock.js';

type V3 = [number, number, number];
const UNIT: Record<string, V3> = { X: [1, 0, 0], Y: [0, 1, 0], Z: [0, 0, 1] };
/** The radii of the outer, middle and inner ring. */
export const RING_RADII = [1.75, 1.45, 1.15] as const;
const TUBE = 0.045;
const PRIMES = ['', '′', '″'];

export interface Ring {
  /** The group that turns (its children: the ring, its axis, its label, and the next ring). */
  readonly pivot: THREE.Group;
  readonly mesh: THREE.Mesh;
  readonly axisLine: Path;
  readonly material: THREE.MeshLambertMaterial;
  label: THREE.Sprite;
  /** The axis letter ('X', 'Y', 'Z') it turns about, in its parent's frame. */
  axis: string;
}

export interface GimbalScene {
  readonly root: THREE.Group;
  readonly rings: [Ring, Ring, Ring];
  readonly body: Body;
  /** Where the rings' order was last laid out (a new order re-lays the rings). */
  layout: string;
}

/** The colour of an axis letter. */
function axisColor(axis: string, host: Element): string {
  const p = readPalette(host);
  return axis === 'X' ? p.x : axis === 'Y' ? p.y : p.z;
}

/** Builds the rings and the body (their axes set by {@link layOut}). */
export function buildGimbal(host: Element): GimbalScene {
  const root = new THREE.Group();
  const style = getComputedStyle(host);
  const bodyColor = style.getPropertyValue('--quatlab-body-color').trim() || '#6b7385';
  const p = readPalette(host);
  let parent: THREE.Object3D = root;
  const rings = RING_RADII.map((radius, k) => {
    const pivot = new THREE.Group();
    const material = new THREE.MeshLambertMaterial({ color: p.axis, transparent: true, opacity: 0.85 });
    const mesh = new THREE.Mesh(new THREE.TorusGeometry(radius, TUBE, 12, 96), material);
    mesh.userData.ring = k;
    const axisLine = new Path(p.axis, true);
    const label = textSprite('', p.axis);
    pivot.add(mesh, axisLine.object, label);
    parent.add(pivot);
    parent = pivot;
    return { pivot, mesh, axisLine, material, label, axis: 'X' } as Ring;
  }) as [Ring, Ring, Ring];
  const body = new Body({ body: bodyColor, x: p.x, y: p.y, z: p.z });
  body.object.scale.setScalar(0.8);
  rings[2].pivot.add(body.object);
  return { root, rings, body, layout: '' };
}

/** The rotation taking the torus's own plane (xy, axis z) to the plane of `a` and `b`. */
function planeOf(a: V3, b: V3): THREE.Quaternion {
  const normal = new THREE.Vector3(...a).cross(new THREE.Vector3(...b)).normalize();
  const q = new THREE.Quaternion().setFromUnitVectors(new THREE.Vector3(0, 0, 1), normal);
  return q;
}

/** Lays the rings out for the sequence: each ring's axis, plane, line and label. */
export function layOut(scene: GimbalScene, host: Element, order: EulerOrder, frame: EulerFrame): void {
  const key = `${order} ${frame}`;
  if (scene.layout === key) return;
  scene.layout = key;
  const letters = [...intrinsicReading(order, frame, [0, 0, 0]).order];
  scene.rings.forEach((ring, k) => {
    ring.axis = letters[k];
    const own = UNIT[letters[k]];
    // The next ring's pivots are on its axis; the innermost's plane holds the axis none of them uses (or the outer one's, repeated).
    const next = k < 2 ? UNIT[letters[k + 1]] : UNIT['XYZ'.replace(letters[2], '').replace(letters[1], '')[0] ?? letters[0]];
    ring.mesh.quaternion.copy(planeOf(own, next));
    const r = RING_RADII[k] + 0.35;
    ring.axisLine.set([[-r * own[0], -r * own[1], -r * own[2]], [r * own[0], r * own[1], r * own[2]]]);
    const color = axisColor(letters[k], host);
    ring.axisLine.setColor(color);
    ring.material.color.set(color);
    const old = ring.label;
    ring.label = textSprite(`${letters[k].toLowerCase()}${PRIMES[k]}`, color, 0.3);
    const at = r + 0.18;
    ring.label.position.set(at * own[0], at * own[1], at * own[2]);
    ring.pivot.remove(old);
    old.material.map?.dispose();
    old.material.dispose();
    ring.pivot.add(ring.label);
  });
}

const scratch = new THREE.Vector3();

/** Turns each ring by its angle of the intrinsic reading; the locked pair drawn brighter. */
export function pose(scene: GimbalScene, order: EulerOrder, frame: EulerFrame, angles: readonly number[], locked: boolean): void {
  const i = intrinsicReading(order, frame, angles);
  scene.rings.forEach((ring, k) => {
    ring.pivot.quaternion.setFromAxisAngle(scratch.set(...UNIT[ring.axis]), i.angles[k]);
    // At lock the outer and inner rings' axes coincide: both stand out, the middle one fades.
    ring.material.opacity = locked && k === 1 ? 0.35 : 0.85;
    ring.material.emissive?.setScalar(locked && k !== 1 ? 0.25 : 0);
  });
}

/** Which ring (0 outer … 2 inner) a ray hits first, if any. */
export function ringAt(scene: GimbalScene, raycaster: THREE.Raycaster): number | undefined {
  const hit = raycaster.intersectObjects(scene.rings.map((r) => r.mesh), false)[0];
  return hit ? (hit.object.userData.ring as number) : undefined;
}
