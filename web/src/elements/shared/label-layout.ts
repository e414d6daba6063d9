// Labels in a 3D view laid out on the screen, so that they neither cover each other nor the
// dots and lines they name: each label is put near its anchor, preferably outward (away from
// the centre of what is drawn), at the first place that is free. Screen coordinates are CSS
// pixels of the canvas, y down.
import * as THREE from 'three';

export interface Point {
  x: number;
  y: number;
}

/** A rectangle by its centre and size. */
export interface Box extends Point {
  w: number;
  h: number;
}

/** Something a label must not cover: a disc. */
export interface Disc extends Point {
  r: number;
}

/** Whether two boxes overlap (with `margin` pixels between them counted as overlap). */
export function boxesOverlap(a: Box, b: Box, margin = 0): boolean {
  return Math.abs(a.x - b.x) < (a.w + b.w) / 2 + margin && Math.abs(a.y - b.y) < (a.h + b.h) / 2 + margin;
}

/** Whether a box and a disc overlap (with `margin` pixels counted as overlap). */
export function boxCoversDisc(b: Box, d: Disc, margin = 0): boolean {
  const dx = Math.max(Math.abs(d.x - b.x) - b.w / 2, 0);
  const dy = Math.max(Math.abs(d.y - b.y) - b.h / 2, 0);
  return dx * dx + dy * dy < (d.r + margin) ** 2;
}

const DIRECTIONS = 24;
const RINGS = [1, 1.4, 1.9, 2.5, 3.2, 4];

/**
 * Where to put each label (their centres), one after the other: around its anchor, at
 * distances from just clear of it outwards, the free place nearest the anchor and nearest
 * the outward direction; a later label also keeps clear of the earlier ones. Where nothing is
 * free the place that covers least is taken.
 * @param anchors - the points the labels name.
 * @param sizes - each label's width and height.
 * @param obstacles - dots and line samples no label may cover.
 * @param centre - the centre of what is drawn: labels go away from it.
 * @param bounds - the canvas size: labels stay inside.
 * @param gap - pixels kept free around each label.
 */
export function layoutLabels(anchors: readonly Point[], sizes: readonly { w: number; h: number }[], obstacles: readonly Disc[], centre: Point, bounds: { w: number; h: number }, gap = 3): Point[] {
  const placed: Box[] = [];
  anchors.forEach((anchor, i) => {
    const { w, h } = sizes[i];
    let ox = anchor.x - centre.x;
    let oy = anchor.y - centre.y;
    let length = Math.hypot(ox, oy);
    if (length < 1) {
      ox = anchor.x - bounds.w / 2;
      oy = anchor.y - bounds.h / 2;
      length = Math.hypot(ox, oy);
    }
    if (length < 1) [ox, oy, length] = [0, -1, 1];
    const outward = Math.atan2(oy, ox);
    const near = Math.hypot(w, h) / 2 + gap;
    let best: { box: Box; score: number } | undefined;
    for (const ring of RINGS) {
      for (let k = 0; k < DIRECTIONS; k++) {
        const turn = (((k + 1) >> 1) * (k % 2 ? 1 : -1) * 2 * Math.PI) / DIRECTIONS; // 0, +15°, −15°, +30°, …
        const angle = outward + turn;
        const box = { x: anchor.x + near * ring * Math.cos(angle), y: anchor.y + near * ring * Math.sin(angle), w, h };
        let covered = 0;
        for (const d of obstacles) if (boxCoversDisc(box, d, gap)) covered += 1;
        for (const b of placed) if (boxesOverlap(box, b, gap)) covered += 10;
        const outside = Math.max(0, w / 2 - box.x) + Math.max(0, box.x + w / 2 - bounds.w) + Math.max(0, h / 2 - box.y) + Math.max(0, box.y + h / 2 - bounds.h);
        const score = covered * 1000 + outside * 100 + ring * 10 + Math.abs(turn);
        if (!best || score < best.score) best = { box, score };
      }
      if (best && best.score < 1000) break; // free at this distance: no farther
    }
    placed.push(best!.box);
  });
  return placed.map(({ x, y }) => ({ x, y }));
}

const v = new THREE.Vector3();

/** A world point on the canvas, in CSS pixels (y down), and its depth (NDC z). */
export function toScreen(p: THREE.Vector3, camera: THREE.Camera, canvas: { clientWidth: number; clientHeight: number }): Point & { z: number } {
  v.copy(p).project(camera);
  return { x: ((v.x + 1) / 2) * canvas.clientWidth, y: ((1 - v.y) / 2) * canvas.clientHeight, z: v.z };
}

/** The world point at a canvas point (CSS pixels) and depth (NDC z). */
export function fromScreen(p: Point, z: number, camera: THREE.Camera, canvas: { clientWidth: number; clientHeight: number }, out: THREE.Vector3): THREE.Vector3 {
  return out.set((p.x / canvas.clientWidth) * 2 - 1, 1 - (p.y / canvas.clientHeight) * 2, z).unproject(camera);
}

/** Pixels per world unit at a world point (for a perspective camera). */
export function pixelsPerUnit(p: THREE.Vector3, camera: THREE.PerspectiveCamera, canvas: { clientHeight: number }): number {
  const depth = v.copy(p).applyMatrix4(camera.matrixWorldInverse).z;
  return canvas.clientHeight / (2 * Math.max(1e-6, -depth) * Math.tan(THREE.MathUtils.degToRad(camera.fov) / 2));
}

/**
 * The box the letters of a {@link textSprite} cover on screen: about half its width and
 * three quarters of its height (the text is centred in a 2:1 canvas).
 */
export function spriteTextBox(sprite: THREE.Sprite, camera: THREE.PerspectiveCamera, canvas: { clientWidth: number; clientHeight: number }): Box {
  const world = sprite.getWorldPosition(new THREE.Vector3());
  const scale = pixelsPerUnit(world, camera, canvas);
  const { x, y } = toScreen(world, camera, canvas);
  return { x, y, w: 0.5 * sprite.scale.x * scale, h: 0.75 * sprite.scale.y * scale };
}
