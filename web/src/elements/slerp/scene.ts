// What the slerp's 3D view holds: the body at q(u), the nlerp body, the ghosts of the two
// ends, the path of the body's tip with its dots at equal steps of u, the fixed axis of the
// turn, the world axes and the end labels; built once per view, drawn again when the ends,
// the path or compare change.
import * as THREE from 'three';
import type { Quaternion, SlerpTrace } from '../../index.js';
import { BODY_TIP, Body, type BodyColors } from '../shared/body.js';
import { leaderLine } from '../shared/label-layout.js';
import { Axes, Path, readPalette, textSprite } from '../shared/scene.js';

/** Samples of the path of the body's tip. */
const PATH_SAMPLES = 96;
/** u = 0, 0.1, …, 1: equal steps of u, equal steps of angle for slerp only. */
const DOTS = 11;

/** The objects of the slerp's view. */
export interface SlerpScene {
  body: Body;
  nlerpBody: Body;
  ghosts: [Body, Body];
  labels: [THREE.Sprite, THREE.Sprite];
  /** The labels' leader lines, shown when a label had to go a little away from its end. */
  leaders: [THREE.Line, THREE.Line];
  /** The world axes: their lines and letters x, y, z the labels keep clear of. */
  world: Axes;
  path: Path;
  axis: Path;
  dots: THREE.Mesh[];
  nlerpDots: THREE.Mesh[];
}

/** The theme's palette, the body's and the nlerp body's colours. */
export interface SlerpColors {
  palette: ReturnType<typeof readPalette>;
  body: BodyColors;
  nlerp: BodyColors;
  nlerpColor: string;
}

/** The colours of the view, from the theme's custom properties on `host`. */
export function slerpColors(host: HTMLElement): SlerpColors {
  const palette = readPalette(host);
  const style = getComputedStyle(host);
  const bodyColor = style.getPropertyValue('--quatlab-body-color').trim() || '#888888';
  const nlerpColor = style.getPropertyValue('--quatlab-nlerp-color').trim() || '#c2185b';
  return {
    palette,
    body: { body: bodyColor, x: palette.x, y: palette.y, z: palette.z },
    nlerp: { body: nlerpColor, x: nlerpColor, y: nlerpColor, z: nlerpColor },
    nlerpColor,
  };
}

/** Builds the view's objects and adds them to `target`. */
export function buildSlerpScene(target: THREE.Scene, colors: SlerpColors): SlerpScene {
  const { palette, body, nlerp: nlerpColors, nlerpColor } = colors;
  // World axes in one muted colour, so that the coloured axes are the body's.
  const world = new Axes({ ...palette, x: palette.axis, y: palette.axis, z: palette.axis });
  const sphere = new THREE.Mesh(
    new THREE.SphereGeometry(BODY_TIP, 48, 24),
    new THREE.MeshBasicMaterial({ color: new THREE.Color(palette.axis), transparent: true, opacity: 0.07, depthWrite: false }),
  );
  sphere.renderOrder = 1;
  const dot = (color: string, radius: number) => new THREE.Mesh(new THREE.SphereGeometry(radius, 12, 8), new THREE.MeshBasicMaterial({ color: new THREE.Color(color) }));
  const scene: SlerpScene = {
    body: new Body(body),
    nlerpBody: new Body(nlerpColors, 'outline'),
    ghosts: [new Body(body, 'ghost'), new Body(body, 'ghost')],
    labels: [textSprite('q₁', palette.label), textSprite('q₂', palette.label)],
    leaders: [leaderLine(palette.label), leaderLine(palette.label)],
    world,
    path: new Path(palette.arc),
    axis: new Path(palette.axis, true),
    dots: Array.from({ length: DOTS }, () => dot(palette.arc, 0.04)),
    nlerpDots: Array.from({ length: DOTS }, () => dot(nlerpColor, 0.028)),
  };
  target.add(
    world.object,
    scene.body.object,
    scene.nlerpBody.object,
    ...scene.ghosts.map((g) => g.object),
    ...scene.labels,
    ...scene.leaders,
    scene.path.object,
    scene.axis.object,
    ...scene.dots,
    ...scene.nlerpDots,
    sphere,
  );
  return scene;
}

/**
 * Draws what depends on the ends, the path and compare: the ghosts at the ends, the tip's path
 * and its dots (slerp's, and nlerp's where `nlerpAt` gives one), the fixed axis `half` of the turn.
 * @returns the path's points (for the labels to keep clear of).
 */
export function drawPath(
  scene: SlerpScene,
  body: BodyColors,
  trace: SlerpTrace,
  slerpAt: (u: number) => Quaternion,
  nlerpAt: (u: number) => Quaternion | null,
  half: { axis: readonly number[]; angle: number },
): [number, number, number][] {
  scene.body.setColors(body);
  for (const ghost of scene.ghosts) ghost.setColors(body);
  const ends = [trace.fromUnit, trace.toUnit];
  scene.ghosts.forEach((g, i) => g.setQuaternion(ends[i].w, ends[i].x, ends[i].y, ends[i].z));
  const tip: [number, number, number] = [BODY_TIP, 0, 0];
  const points = Array.from({ length: PATH_SAMPLES + 1 }, (_, i) => slerpAt(i / PATH_SAMPLES).rotate(tip));
  scene.path.set(points);
  scene.dots.forEach((d, i) => d.position.fromArray(slerpAt(i / (DOTS - 1)).rotate(tip)));
  scene.nlerpDots.forEach((d, i) => {
    const q = nlerpAt(i / (DOTS - 1));
    d.visible = q !== null;
    if (q) d.position.fromArray(q.rotate(tip));
  });
  scene.axis.object.visible = half.angle > 1e-9;
  const n = half.axis.map((c) => 1.6 * c) as [number, number, number];
  scene.axis.set([[-n[0], -n[1], -n[2]], n]);
  return points;
}
