// The labels q₁ and q₂ of the slerp's view: each put next to its end of the path on the
// screen, clear of the other, the path, its dots and the axes; and the probe the tests measure
// them with (shared/test-hook.ts).
import * as THREE from 'three';
import { type Box, type Disc, type Segment, fromScreen, layoutLabels, leaderSegment, pixelsPerUnit, screenSegments, showLeader, spriteTextBox, toScreen } from '../shared/label-layout.js';
import type { Axes, Path } from '../shared/scene.js';

/** What the labels are laid out among: the slerp's scene, as far as they need it. */
export interface LabelledScene {
  labels: [THREE.Sprite, THREE.Sprite];
  leaders: [THREE.Line, THREE.Line];
  world: Axes;
  axis: Path;
  dots: THREE.Mesh[];
  nlerpDots: THREE.Mesh[];
}

/** Where the labels are on the screen, for the tests (CSS pixels). Not public API. */
export interface SlerpProbes {
  /** The labels' and the dots' boxes, the axes' letters and lines, the leaders, as drawn now; undefined without a view. */
  readonly labelBoxes: { labels: Box[]; dots: Disc[]; axisLabels: Box[]; lines: Segment[]; leaders: (Segment | undefined)[] } | undefined;
}

/** The slerp view's end labels, laid out before a render when the camera, the canvas or the path changed. */
export class SlerpLabels {
  /**
   * @param canvas - the 3D view.
   * @param scene - the objects drawn (undefined without a view).
   * @param camera - the stage's camera (two getters, not one returning both: a frame allocates nothing).
   */
  constructor(
    readonly canvas: HTMLCanvasElement,
    readonly scene: () => LabelledScene | undefined,
    readonly camera: () => THREE.PerspectiveCamera | undefined,
  ) {}

  /** The path was drawn again through `points`: the labels are laid out again. */
  pathChanged(points: readonly (readonly number[])[]): void {
    this.#pathPoints = points.map((p) => new THREE.Vector3(p[0], p[1], p[2]));
    this.#labelsFor.version = -1;
  }

  // The path's samples (for the labels to keep clear of), and what the labels were last laid out for.
  #pathPoints: THREE.Vector3[] = [];
  readonly #labelsFor = { camera: new THREE.Matrix4(), projection: new THREE.Matrix4(), width: 0, height: 0, version: -1 };

  /**
   * Puts the labels q₁ and q₂ next to the ends of the path on the screen, clear of each other,
   * of the path's dots and of the path: outward from the path's centre, nearer when free.
   * Only when the camera, the canvas or the ends changed (a frame of the animation allocates nothing).
   */
  layout(): void {
    const scene = this.scene();
    const camera = this.camera();
    const canvas = this.canvas;
    if (!scene || !camera || !canvas.clientWidth || !canvas.clientHeight) return;
    const last = this.#labelsFor;
    if (last.version === 0 && last.camera.equals(camera.matrixWorld) && last.projection.equals(camera.projectionMatrix) && last.width === canvas.clientWidth && last.height === canvas.clientHeight) return;
    last.camera.copy(camera.matrixWorld);
    last.projection.copy(camera.projectionMatrix);
    last.width = canvas.clientWidth;
    last.height = canvas.clientHeight;
    last.version = 0;
    const ends = [scene.dots[0].position, scene.dots[scene.dots.length - 1].position];
    const anchors = ends.map((p) => toScreen(p, camera, canvas));
    const sizes = scene.labels.map((label, i) => {
      const k = pixelsPerUnit(ends[i], camera, canvas);
      return { w: 0.5 * label.scale.x * k, h: 0.75 * label.scale.y * k };
    });
    const obstacles: Disc[] = [];
    let cx = 0;
    let cy = 0;
    for (const dot of [...scene.dots, ...scene.nlerpDots]) {
      if (!dot.visible) continue;
      const p = toScreen(dot.position, camera, canvas);
      const radius = (dot.geometry as THREE.SphereGeometry).parameters.radius;
      obstacles.push({ x: p.x, y: p.y, r: radius * pixelsPerUnit(dot.position, camera, canvas) });
    }
    for (const point of this.#pathPoints) {
      const p = toScreen(point, camera, canvas);
      obstacles.push({ x: p.x, y: p.y, r: 2 });
      cx += p.x / this.#pathPoints.length;
      cy += p.y / this.#pathPoints.length;
    }
    const { letters, lines } = this.#axesOnScreen();
    const anchorRadii = ends.map((p) => (scene.dots[0].geometry as THREE.SphereGeometry).parameters.radius * pixelsPerUnit(p, camera, canvas));
    const places = layoutLabels(anchors, sizes, obstacles, { x: cx, y: cy }, { w: canvas.clientWidth, h: canvas.clientHeight }, { lines, fixed: letters, anchorRadii });
    scene.labels.forEach((label, i) => {
      fromScreen(places[i], anchors[i].z, camera, canvas, label.position);
      label.updateMatrixWorld();
      showLeader(scene.leaders[i], places[i], anchors[i].z, camera, canvas);
    });
  }

  /** The world axes' letters (boxes) and lines, and the rotation axis, on the canvas (CSS pixels). */
  #axesOnScreen(): { letters: Box[]; lines: Segment[] } {
    const scene = this.scene();
    const camera = this.camera();
    if (!scene || !camera) return { letters: [], lines: [] };
    scene.world.object.updateMatrixWorld();
    const letters: Box[] = [];
    const lines: Segment[] = [];
    for (const child of scene.world.object.children) {
      if (child instanceof THREE.Sprite) letters.push(spriteTextBox(child, camera, this.canvas));
      else if (child instanceof THREE.Line) lines.push(...screenSegments(child, camera, this.canvas));
    }
    lines.push(...screenSegments(scene.axis.object, camera, this.canvas));
    return { letters, lines };
  }

  /**
   * The labels' and the dots' boxes on the canvas as drawn now (CSS pixels): for tests that
   * check the labels are clear of each other and of the dots. Undefined without a 3D view.
   */
  #labelBoxes(): SlerpProbes['labelBoxes'] {
    const scene = this.scene();
    const camera = this.camera();
    if (!scene || !camera) return undefined;
    camera.updateMatrixWorld();
    this.layout();
    const canvas = this.canvas;
    const dots = [...scene.dots, ...scene.nlerpDots].filter((d) => d.visible).map((d) => {
      const p = toScreen(d.position, camera, canvas);
      return { x: p.x, y: p.y, r: (d.geometry as THREE.SphereGeometry).parameters.radius * pixelsPerUnit(d.position, camera, canvas) };
    });
    const { letters, lines } = this.#axesOnScreen();
    const leaders = scene.leaders.map((l) => (l.visible ? leaderSegment(l, camera, canvas) : undefined));
    return { labels: scene.labels.map((l) => spriteTextBox(l, camera, canvas)), dots, axisLabels: letters, lines, leaders };
  }

  /** The probe of the tests (see {@link SlerpProbes}). */
  readonly probes: SlerpProbes = ((labels: SlerpLabels): SlerpProbes => ({
    get labelBoxes() {
      return labels.#labelBoxes();
    },
  }))(this);
}
