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

/** A line piece on the screen that a label should not lie across (a sample of a drawn curve). */
export interface Segment {
  a: Point;
  b: Point;
}

/**
 * Whether the segment crosses the box grown by `margin` on each side (Liang–Barsky: the
 * part of the segment inside the box's x and y ranges is not empty).
 */
export function boxCrossesSegment(box: Box, s: Segment, margin = 0): boolean {
  const x0 = box.x - box.w / 2 - margin;
  const x1 = box.x + box.w / 2 + margin;
  const y0 = box.y - box.h / 2 - margin;
  const y1 = box.y + box.h / 2 + margin;
  const dx = s.b.x - s.a.x;
  const dy = s.b.y - s.a.y;
  let t0 = 0;
  let t1 = 1;
  for (const [p, q] of [[-dx, s.a.x - x0], [dx, x1 - s.a.x], [-dy, s.a.y - y0], [dy, y1 - s.a.y]]) {
    if (p === 0) {
      if (q < 0) return false;
    } else {
      const t = q / p;
      if (p < 0) t0 = Math.max(t0, t);
      else t1 = Math.min(t1, t);
      if (t0 > t1) return false;
    }
  }
  return true;
}

/** Where a label goes: its centre, and the leader line drawn from its point to it when it could not go right next to it. */
export interface Placement extends Point {
  leader?: Segment;
}

const DIRECTIONS = 24;
/** Distances tried right next to the anchor (in units of just clear of it)… */
const RINGS = [1, 1.4, 1.9];
/** … and farther out, with a leader line, when nothing near is clear of everything. */
const LEADER_RINGS = [2.5, 3.2, 4, 4.8];

/** The leader from just outside the anchor's dot to just outside the label's box, along the line between their centres. */
function leaderTo(anchor: Point, dot: number, box: Box): Segment {
  const dx = box.x - anchor.x;
  const dy = box.y - anchor.y;
  const length = Math.hypot(dx, dy) || 1;
  // Where the line between the centres leaves the box (grown by 2 pixels), from its centre.
  const tx = dx === 0 ? Infinity : (box.w / 2 + 2) / Math.abs(dx);
  const ty = dy === 0 ? Infinity : (box.h / 2 + 2) / Math.abs(dy);
  const inBox = Math.min(tx, ty, 1);
  const start = Math.min(dot + 2, length);
  return {
    a: { x: anchor.x + (dx * start) / length, y: anchor.y + (dy * start) / length },
    b: { x: box.x - dx * inBox, y: box.y - dy * inBox },
  };
}

/**
 * Where to put each label (their centres), one after the other: around its anchor, at
 * distances from just clear of it outwards, the free place nearest the anchor and nearest
 * the outward direction. Free means covering no dot, no earlier label, no leader line and
 * no sample of a curve (`lines`), and not being nearer another dot than its own. Where nothing near is free, a place a little farther out
 * that is free is taken, with a short leader line from the point to the label (its leader
 * must cross no label and no other dot either); where nothing is free at all, the place that
 * covers least is taken (labels and dots count more than lines).
 * @param anchors - the points the labels name.
 * @param sizes - each label's width and height.
 * @param obstacles - dots no label may cover (the anchors' own dots among them).
 * @param centre - the centre of what is drawn: labels go away from it.
 * @param bounds - the canvas size: labels stay inside.
 * @param more.gap - pixels kept free around each label (3).
 * @param more.lines - curves drawn, as screen segments, that labels should not lie across.
 * @param more.anchorRadii - each anchor's dot radius (where its leader starts); 0 if not given.
 * @param more.fixed - labels that stay where they are (e.g. the axes' letters): kept clear of as the placed ones.
 */
export function layoutLabels(
  anchors: readonly Point[],
  sizes: readonly { w: number; h: number }[],
  obstacles: readonly Disc[],
  centre: Point,
  bounds: { w: number; h: number },
  more: { gap?: number; lines?: readonly Segment[]; anchorRadii?: readonly number[]; fixed?: readonly Box[] } = {},
): Placement[] {
  const { gap = 3, lines = [], anchorRadii = [], fixed = [] } = more;
  const placed: Box[] = [...fixed];
  // Each line piece with its bounding box (grown by the pixel the crossing test keeps).
  const boxed = lines.map((l) => ({ l, x0: Math.min(l.a.x, l.b.x) - 1, x1: Math.max(l.a.x, l.b.x) + 1, y0: Math.min(l.a.y, l.b.y) - 1, y1: Math.max(l.a.y, l.b.y) + 1 }));
  const leaders: Segment[] = [];
  const result: Placement[] = [];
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
    const dot = anchorRadii[i] ?? 0;
    // Only the line pieces within reach of this anchor can be in the way.
    const reach = near * LEADER_RINGS.at(-1)! + Math.hypot(w, h);
    const nearLines = [...boxed, ...leaders.map((l) => ({ l, x0: -Infinity, x1: Infinity, y0: -Infinity, y1: Infinity }))].filter(
      (b) => b.x0 < anchor.x + reach && b.x1 > anchor.x - reach && b.y0 < anchor.y + reach && b.y1 > anchor.y - reach,
    );
    let best: { box: Box; score: number; leader?: Segment } | undefined;
    for (const [ring, withLeader] of [...RINGS.map((r) => [r, false] as const), ...LEADER_RINGS.map((r) => [r, true] as const)]) {
      for (let k = 0; k < DIRECTIONS; k++) {
        // Free in this ring and inside the canvas (ring · 10 + a turn under π): the rest turn farther from outward.
        if (best && best.score < ring * 10 + 4) break;
        const turn = (((k + 1) >> 1) * (k % 2 ? 1 : -1) * 2 * Math.PI) / DIRECTIONS; // 0, +15°, −15°, +30°, …
        const angle = outward + turn;
        const box = { x: anchor.x + near * ring * Math.cos(angle), y: anchor.y + near * ring * Math.sin(angle), w, h };
        const leader = withLeader ? leaderTo(anchor, dot, box) : undefined;
        let hard = 0;
        let soft = 0;
        const own = Math.hypot(box.x - anchor.x, box.y - anchor.y);
        for (const d of obstacles) {
          const elsewhere = Math.hypot(d.x - anchor.x, d.y - anchor.y) > d.r + 1;
          // Without a leader, a label not clearly nearer its own point than another would seem to name that one.
          if (!leader && elsewhere && Math.hypot(box.x - d.x, box.y - d.y) < 1.3 * own) soft += 1;
          if (boxCoversDisc(box, d, gap)) hard += 1;
          // The leader may start at its own dot, not run across another.
          else if (leader && elsewhere && segmentNearDisc(leader, d)) hard += 1;
        }
        for (const b of placed) if (boxesOverlap(box, b, gap) || (leader && boxCrossesSegment(b, leader, 1))) hard += 10;
        const outside = Math.max(0, w / 2 - box.x) + Math.max(0, box.x + w / 2 - bounds.w) + Math.max(0, h / 2 - box.y) + Math.max(0, box.y + h / 2 - bounds.h);
        let score = hard * 100_000 + soft * 1000 + outside * 100 + ring * 10 + Math.abs(turn);
        // The lines only add: counted until this place is no better than the best so far.
        const [bx0, bx1, by0, by1] = [box.x - w / 2, box.x + w / 2, box.y - h / 2, box.y + h / 2];
        for (const b of nearLines) {
          if (best && score >= best.score) break;
          if (b.x1 > bx0 && b.x0 < bx1 && b.y1 > by0 && b.y0 < by1 && boxCrossesSegment(box, b.l, 1)) score += 1000;
        }
        if (!best || score < best.score) best = { box, score, leader };
      }
      if (best && best.score < 1000) break; // free at this distance: no farther
    }
    placed.push(best!.box);
    if (best!.leader) leaders.push(best!.leader);
    result.push({ x: best!.box.x, y: best!.box.y, ...(best!.leader ? { leader: best!.leader } : {}) });
  });
  return result;
}

/** Whether a segment passes within a disc (its radius and a pixel). */
function segmentNearDisc(s: Segment, d: Disc): boolean {
  const dx = s.b.x - s.a.x;
  const dy = s.b.y - s.a.y;
  const t = Math.max(0, Math.min(1, ((d.x - s.a.x) * dx + (d.y - s.a.y) * dy) / (dx * dx + dy * dy || 1)));
  return Math.hypot(s.a.x + t * dx - d.x, s.a.y + t * dy - d.y) < d.r + 1;
}

const v = new THREE.Vector3();
const w = new THREE.Vector3();

/**
 * A drawn line on the canvas as segments (CSS pixels): a `LineSegments`' pairs, a `Line`'s
 * consecutive points, within its draw range; pieces with an end behind the camera are left out.
 */
export function screenSegments(line: THREE.Line, camera: THREE.Camera, canvas: { clientWidth: number; clientHeight: number }): Segment[] {
  const geometry = line.geometry;
  const position = geometry.getAttribute('position') as THREE.BufferAttribute | undefined;
  if (!position || !line.visible) return [];
  const pairs = (line as THREE.LineSegments).isLineSegments === true;
  const start = geometry.drawRange.start;
  const end = Math.min(start + geometry.drawRange.count, position.count);
  const out: Segment[] = [];
  for (let k = start; k + 1 < end; k += pairs ? 2 : 1) {
    const a = toScreen(v.fromBufferAttribute(position, k).applyMatrix4(line.matrixWorld), camera, canvas);
    const b = toScreen(w.fromBufferAttribute(position, k + 1).applyMatrix4(line.matrixWorld), camera, canvas);
    if (Math.abs(a.z) <= 1 && Math.abs(b.z) <= 1) out.push({ a: { x: a.x, y: a.y }, b: { x: b.x, y: b.y } });
  }
  return out;
}

/** A leader line object: two points, drawn over the scene in `color`, hidden until used. */
export function leaderLine(color: string): THREE.Line {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(6), 3));
  const line = new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: new THREE.Color(color), transparent: true, opacity: 0.8, depthTest: false }));
  line.frustumCulled = false;
  line.visible = false;
  return line;
}

/** Shows `line` along the placement's leader (at the anchor's depth), or hides it when there is none. */
export function showLeader(line: THREE.Line, place: Placement, z: number, camera: THREE.Camera, canvas: { clientWidth: number; clientHeight: number }): void {
  line.visible = place.leader !== undefined;
  if (!place.leader) return;
  const position = line.geometry.getAttribute('position') as THREE.BufferAttribute;
  for (const [k, end] of [place.leader.a, place.leader.b].entries()) {
    fromScreen(end, z, camera, canvas, v);
    position.setXYZ(k, v.x, v.y, v.z);
  }
  position.needsUpdate = true;
}

/** A leader line's ends on the canvas (CSS pixels). */
export function leaderSegment(line: THREE.Line, camera: THREE.Camera, canvas: { clientWidth: number; clientHeight: number }): Segment {
  const position = line.geometry.getAttribute('position') as THREE.BufferAttribute;
  const [a, b] = [0, 1].map((k) => toScreen(v.fromBufferAttribute(position, k), camera, canvas));
  return { a: { x: a.x, y: a.y }, b: { x: b.x, y: b.y } };
}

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
