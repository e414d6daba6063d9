// The labels of the S³ view (1, i, j, k, q₁, q₂, q or m, −q₁, −q₂): each put next to its point
// on the screen, clear of the other labels, the points and the drawn curves; and the probes the
// tests measure them with (shared/test-hook.ts).
import * as THREE from 'three';
import { type Box, type Disc, type Segment, fromScreen, layoutLabels, leaderSegment, pixelsPerUnit, screenSegments, showLeader, spriteTextBox, toScreen } from '../shared/label-layout.js';
import type { Curve } from './curves.js';

/** What the labels are laid out among: the hypersphere's scene, as far as they need it. */
export interface LabelledScene {
  circles: Curve[];
  short: Curve;
  long: Curve;
  marks: THREE.Object3D[];
  basis: THREE.Mesh[];
  leaders: Map<THREE.Object3D, THREE.Line>;
}

/** Where the labels are on the screen, for the tests (CSS pixels). Not public API. */
export interface HypersphereProbes {
  /** The shown labels' and the points' boxes as drawn now; undefined without a view. */
  readonly labelBoxes: { labels: Box[]; dots: Disc[]; names: string[] } | undefined;
  /** The leader lines shown now, with the label each leads to. */
  readonly labelLeaders: { label: Box; leader: Segment }[];
  /** The drawn great circles and arcs, which the labels keep off. */
  readonly curveSegments: Segment[];
}

/** A number for each object, for cache keys (a replaced buffer attribute gets a new one). */
const objectIds = new WeakMap<object, number>();
let lastObjectId = 0;
function objectId(o: object): number {
  const known = objectIds.get(o);
  if (known !== undefined) return known;
  objectIds.set(o, ++lastObjectId);
  return lastObjectId;
}

/** The S³ view's labels, laid out before each render. */
export class HypersphereLabels {
  /** The curves' segments on the canvas, and what they were projected for. */
  #curves: { key: string; segments: Segment[] } | undefined;

  /**
   * @param canvas - the S³ view.
   * @param scene - the objects drawn (undefined without a view).
   * @param camera - the stage's camera (undefined without a view).
   */
  constructor(
    readonly canvas: HTMLCanvasElement,
    readonly scene: () => LabelledScene | undefined,
    readonly camera: () => THREE.PerspectiveCamera | undefined,
  ) {}

  /** The scene and the camera, when there is a view. */
  view(): { scene: LabelledScene; camera: THREE.PerspectiveCamera } | undefined {
    const scene = this.scene();
    const camera = this.camera();
    return scene && camera ? { scene, camera } : undefined;
  }

  /** The marks and points drawn now, each with its label shown (q or m for the moving point). */
  #labelled(scene: LabelledScene): { mark: THREE.Mesh; label: THREE.Sprite }[] {
    return [...scene.marks, ...scene.basis]
      .filter((mark) => mark.visible)
      .map((mark) => ({ mark: mark as THREE.Mesh, label: mark.children.find((c) => c.visible) as THREE.Sprite }))
      .filter(({ label }) => label !== undefined);
  }

  /**
   * Puts each label next to its point on the screen, away from 1 (the origin), clear of the
   * other labels and of the points (1 and q₁ are often at the same place).
   */
  layout(): void {
    const view = this.view();
    const canvas = this.canvas;
    if (!view || !canvas.clientWidth || !canvas.clientHeight) return;
    const { scene, camera } = view;
    const items = this.#labelled(scene);
    const world = new THREE.Vector3();
    const anchors = items.map(({ mark }) => toScreen(mark.getWorldPosition(world), camera, canvas));
    const sizes = items.map(({ mark, label }) => {
      const k = pixelsPerUnit(mark.getWorldPosition(world), camera, canvas);
      return { w: 0.5 * label.scale.x * k, h: 0.75 * label.scale.y * k };
    });
    const dots = items.map(({ mark }, i) => ({ ...anchors[i], r: (mark.geometry as THREE.SphereGeometry).parameters.radius * pixelsPerUnit(mark.getWorldPosition(world), camera, canvas) }));
    const lines = this.#curveSegments(scene, camera);
    const places = layoutLabels(anchors, sizes, dots, toScreen(world.set(0, 0, 0), camera, canvas), { w: canvas.clientWidth, h: canvas.clientHeight }, { lines, anchorRadii: dots.map((d) => d.r) });
    for (const line of scene.leaders.values()) line.visible = false;
    items.forEach(({ mark, label }, i) => {
      mark.worldToLocal(fromScreen(places[i], anchors[i].z, camera, canvas, label.position));
      label.updateMatrixWorld();
      const line = scene.leaders.get(mark);
      if (line) showLeader(line, places[i], anchors[i].z, camera, canvas);
    });
  }

  /**
   * The drawn great circles and arcs (not the sphere's wire lines), as segments on the S³ view's canvas.
   * Projected again only when the camera, the canvas or a curve changed: in slerp mode the
   * curves stand still while the point moves, and projecting them is half of a layout's cost.
   */
  #curveSegments(scene: LabelledScene, camera: THREE.PerspectiveCamera): Segment[] {
    const lines = [...scene.circles, scene.short, scene.long].map((curve) => curve.object);
    const key = [
      ...camera.matrixWorld.elements,
      ...camera.projectionMatrix.elements,
      this.canvas.clientWidth,
      this.canvas.clientHeight,
      ...lines.flatMap((line) => {
        const position = line.geometry.getAttribute('position') as THREE.BufferAttribute | undefined;
        return [line.visible ? 1 : 0, position ? objectId(position) : 0, position?.version ?? 0, line.geometry.drawRange.start, line.geometry.drawRange.count, ...line.matrixWorld.elements];
      }),
    ].join();
    if (this.#curves?.key !== key) this.#curves = { key, segments: lines.flatMap((line) => screenSegments(line, camera, this.canvas)) };
    return this.#curves.segments;
  }

  /** The probes of the tests (see {@link HypersphereProbes}). */
  readonly probes: HypersphereProbes = ((labels: HypersphereLabels): HypersphereProbes => ({
    get labelLeaders() {
      const view = labels.view();
      if (!view) return [];
      const { scene, camera } = view;
      return labels.#labelled(scene).flatMap(({ mark, label }) => {
        const line = scene.leaders.get(mark);
        return line?.visible ? [{ label: spriteTextBox(label, camera, labels.canvas), leader: leaderSegment(line, camera, labels.canvas) }] : [];
      });
    },
    get curveSegments() {
      const view = labels.view();
      if (!view) return [];
      view.camera.updateMatrixWorld();
      return labels.#curveSegments(view.scene, view.camera);
    },
    get labelBoxes() {
      const view = labels.view();
      if (!view) return undefined;
      const { scene, camera } = view;
      camera.updateMatrixWorld();
      scene.marks.forEach((m) => m.updateMatrixWorld());
      scene.basis.forEach((m) => m.updateMatrixWorld());
      labels.layout();
      const canvas = labels.canvas;
      const world = new THREE.Vector3();
      const items = labels.#labelled(scene);
      return {
        labels: items.map(({ label }) => spriteTextBox(label, camera, canvas)),
        names: items.map(({ label }) => label.name),
        dots: items.map(({ mark }) => {
          const p = toScreen(mark.getWorldPosition(world), camera, canvas);
          return { x: p.x, y: p.y, r: (mark.geometry as THREE.SphereGeometry).parameters.radius * pixelsPerUnit(world, camera, canvas) };
        }),
      };
    },
  }))(this);
}
