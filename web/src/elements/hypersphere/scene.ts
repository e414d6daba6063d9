// What the S³ view and the body view of <quatlab-hypersphere> hold: the curves, the marks with
// their labels and leader lines, the points 1, i, j, k and the body, built once per view.
import * as THREE from 'three';
import { Body, type BodyColors } from '../shared/body.js';
import { leaderLine } from '../shared/label-layout.js';
import { readPalette, textSprite } from '../shared/scene.js';
import { CIRCLE_SAMPLES, SPHERE_LINES, setFixedCurves } from './circles.js';
import { Curve } from './curves.js';

/** What the S³ view and the body view hold. */
export interface HypersphereScene {
  sphere: Curve;
  /** The great circles 1–i, 1–j, 1–k. */
  circles: Curve[];
  short: Curve;
  long: Curve;
  /** q₁, q₂, q, −q₁, −q₂. */
  marks: THREE.Object3D[];
  /** The moving point's labels: q (slerp, double cover) and m (left and right modes), one shown. */
  currentLabels: { q: THREE.Sprite; m: THREE.Sprite };
  /** 1, i, j, k. */
  basis: THREE.Mesh[];
  /** Each mark's and basis point's leader line, shown when its label had to go a little away from it. */
  leaders: Map<THREE.Object3D, THREE.Line>;
  body: Body;
  /** Whether the sphere and circles were last drawn moved (or not drawn yet). */
  moved: boolean;
}

/** The theme's palette, the body's colours and the antipodes' colour. */
export interface SceneColors {
  palette: ReturnType<typeof readPalette>;
  body: BodyColors;
  antipode: string;
}

/** The colours of the view, from the theme's custom properties on `host`. */
export function sceneColors(host: HTMLElement): SceneColors {
  const palette = readPalette(host);
  const style = getComputedStyle(host);
  const read = (name: string, fallback: string) => style.getPropertyValue(name).trim() || fallback;
  return {
    palette,
    body: { body: read('--quatlab-body-color', '#888888'), x: palette.x, y: palette.y, z: palette.z },
    antipode: read('--quatlab-antipode-color', '#c2185b'),
  };
}

/** The objects of both views, the fixed curves sampled (the element adds them to its stages). */
export function buildScene(colors: SceneColors): HypersphereScene {
  const { palette, body, antipode } = colors;
  const dot = (color: string, radius: number) =>
    new THREE.Mesh(new THREE.SphereGeometry(radius, 14, 10), new THREE.MeshBasicMaterial({ color: new THREE.Color(color) }));
  const ring = (color: string) => {
    const mesh = new THREE.Mesh(new THREE.SphereGeometry(0.075, 12, 8), new THREE.MeshBasicMaterial({ color: new THREE.Color(color), wireframe: true }));
    return mesh;
  };
  // Marks: q₁, q₂, q, −q₁, −q₂, each with its label.
  const marks: THREE.Object3D[] = [dot(palette.v, 0.06), dot(palette.v, 0.06), dot(palette.r, 0.075), ring(antipode), ring(antipode)];
  const labels = ['q₁', 'q₂', 'q', '−q₁', '−q₂'].map((name, i) => {
    const label = textSprite(name, i >= 3 ? antipode : palette.label, 0.42);
    label.name = name;
    label.position.set(0.3, 0, 0.2);
    marks[i].add(label);
    return label;
  });
  // In left and right modes the moving point is m (the legend's name): a second label.
  const m = textSprite('m', palette.label, 0.42);
  m.name = 'm';
  m.position.copy(labels[2].position);
  marks[2].add(m);
  // 1, i, j, k: moved with the sphere in left and right modes.
  const basis = ['1', 'i', 'j', 'k'].map((name) => {
    const mesh = dot(palette.axis, 0.045);
    const label = textSprite(name, palette.label, 0.36);
    label.name = name;
    label.position.set(0.22, 0, 0.16);
    mesh.add(label);
    return mesh;
  });
  // A leader line for each labelled point, in its label's colour (drawn only when needed).
  const leaders = new Map<THREE.Object3D, THREE.Line>(
    [...marks, ...basis].map((mark, i) => [mark, leaderLine(i === 3 || i === 4 ? antipode : palette.label)]),
  );
  const scene: HypersphereScene = {
    sphere: new Curve(palette.axis, SPHERE_LINES * 2 * CIRCLE_SAMPLES),
    circles: [palette.x, palette.y, palette.z].map((c) => new Curve(c, CIRCLE_SAMPLES)),
    short: new Curve(palette.arc, CIRCLE_SAMPLES),
    long: new Curve(palette.arc, 3 * CIRCLE_SAMPLES, true),
    marks,
    currentLabels: { q: labels[2], m },
    basis,
    leaders,
    body: new Body(body),
    moved: true,
  };
  (scene.sphere.object.material as THREE.LineBasicMaterial).opacity = 0.45;
  setFixedCurves(scene);
  return scene;
}
