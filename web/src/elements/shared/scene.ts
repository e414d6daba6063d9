// Building blocks of the 3D views: a camera with orbit controls (mouse, touch, keyboard),
// coordinate axes with labels, thick arrows and arcs, coloured from CSS custom properties.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { type View, addView, prepareView, removeView, requestRender } from './renderer.js';

/** The colours of a view, read from the host's CSS custom properties. */
export interface Palette {
  x: string;
  y: string;
  z: string;
  v: string;
  r: string;
  axis: string;
  arc: string;
  scaled: string;
  /** The intermediate vector of a composition. */
  mid: string;
  /** The rotation's sweep of v, and the half-angle mode's second half turn. */
  sweep: string;
  secondHalf: string;
  label: string;
}

const PALETTE_PROPERTIES: Record<keyof Palette, string> = {
  x: '--quatlab-x-color',
  y: '--quatlab-y-color',
  z: '--quatlab-z-color',
  v: '--quatlab-v-color',
  r: '--quatlab-r-color',
  axis: '--quatlab-axis-color',
  arc: '--quatlab-arc-color',
  scaled: '--quatlab-scaled-color',
  mid: '--quatlab-mid-color',
  sweep: '--quatlab-sweep-color',
  secondHalf: '--quatlab-second-half-color',
  label: '--quatlab-fg',
};

/** Reads the palette from the element's computed style (theme and dark mode apply). */
export function readPalette(host: Element): Palette {
  const style = getComputedStyle(host);
  const read = (name: string) => style.getPropertyValue(name).trim() || '#888888';
  return Object.fromEntries(Object.entries(PALETTE_PROPERTIES).map(([k, p]) => [k, read(p)])) as unknown as Palette;
}

const DESCRIBE_MS = 1000;
const described = new WeakMap<HTMLCanvasElement, { at: number; timer: ReturnType<typeof setTimeout> | undefined }>();

/**
 * Sets a 3D view's text description (its canvas's aria-label) at most once a second, so
 * that a screen reader is not flooded while the view animates; the last text always lands.
 */
export function describeView(canvas: HTMLCanvasElement, text: string): void {
  let state = described.get(canvas);
  if (!state) described.set(canvas, (state = { at: -Infinity, timer: undefined }));
  clearTimeout(state.timer);
  const set = () => {
    state.at = performance.now();
    canvas.setAttribute('aria-label', text);
  };
  const wait = state.at + DESCRIBE_MS - performance.now();
  if (wait <= 0) set();
  else state.timer = setTimeout(set, wait);
}

/** A view with a camera looking at the origin and orbit controls on its canvas. */
export class Stage implements View {
  readonly scene = new THREE.Scene();
  readonly camera = new THREE.PerspectiveCamera(40, 1, 0.1, 100);
  readonly controls: OrbitControls;
  visible = false;
  readonly #spherical = new THREE.Spherical();
  readonly #offset = new THREE.Vector3();

  constructor(readonly canvas: HTMLCanvasElement) {
    // z up, as in mathematics texts; looking from the (+x, +y, +z) octant.
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(4.2, 3.0, 2.6);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.enablePan = false;
    this.controls.minDistance = 2;
    this.controls.maxDistance = 20;
    this.controls.addEventListener('change', () => this.render());
    canvas.addEventListener('keydown', this.#onKey);
    this.scene.add(new THREE.AmbientLight(0xffffff, 2.2));
    const light = new THREE.DirectionalLight(0xffffff, 1.6);
    light.position.set(3, 2, 5);
    this.scene.add(light);
    addView(this);
  }

  /** Starts compiling the scene's shaders now (renderer.ts, prepareView): once it is built. */
  prepare(): void {
    prepareView(this);
  }

  /** Redraws once, in the next frame, if visible (else when it becomes visible). */
  render(): void {
    requestRender(this);
  }

  /** Arrow keys orbit, + and − zoom: the keyboard equivalent of dragging and wheeling. */
  #onKey = (event: KeyboardEvent) => {
    const step = THREE.MathUtils.degToRad(event.shiftKey ? 15 : 5);
    const turn: Record<string, [number, number, number]> = {
      ArrowLeft: [-step, 0, 1],
      ArrowRight: [step, 0, 1],
      ArrowUp: [0, -step, 1],
      ArrowDown: [0, step, 1],
      '+': [0, 0, 0.9],
      '=': [0, 0, 0.9],
      '-': [0, 0, 1.1],
    };
    const t = turn[event.key];
    if (!t) return;
    event.preventDefault();
    // Spherical coordinates about z (the camera's up): theta around, phi from the pole.
    const offset = this.#offset.copy(this.camera.position).sub(this.controls.target);
    offset.set(offset.x, offset.z, -offset.y); // z-up (x, y, z) → three's y-up (x, z, −y)
    const s = this.#spherical.setFromVector3(offset);
    s.theta += t[0];
    s.phi = THREE.MathUtils.clamp(s.phi + t[1], 0.05, Math.PI - 0.05);
    s.radius = THREE.MathUtils.clamp(s.radius * t[2], this.controls.minDistance, this.controls.maxDistance);
    offset.setFromSpherical(s);
    this.camera.position.set(offset.x, -offset.z, offset.y).add(this.controls.target); // and back
    this.controls.update();
    this.render();
  };

  dispose(): void {
    this.canvas.removeEventListener('keydown', this.#onKey);
    this.controls.dispose();
    removeView(this);
    this.scene.traverse((o) => {
      const mesh = o as THREE.Mesh;
      mesh.geometry?.dispose();
      const material = mesh.material as THREE.Material | THREE.Material[] | undefined;
      for (const m of Array.isArray(material) ? material : material ? [material] : []) {
        (m as THREE.MeshBasicMaterial).map?.dispose();
        m.dispose();
      }
    });
  }
}

/** Something in the scene that a derivation step can point at. */
export interface Highlightable {
  readonly object: THREE.Object3D;
  setDimmed(dimmed: boolean): void;
}

function material(color: string): THREE.MeshBasicMaterial {
  return new THREE.MeshBasicMaterial({ color: new THREE.Color(color), transparent: true });
}

const Y = new THREE.Vector3(0, 1, 0);

/**
 * A thick arrow from the origin: a cylinder shaft and a cone head, and a `label` at its tip
 * when given (so that arrows differ by more than colour).
 */
export class Arrow implements Highlightable {
  readonly object = new THREE.Group();
  readonly #shaft: THREE.Mesh;
  readonly #head: THREE.Mesh;
  readonly #material: THREE.MeshBasicMaterial;
  readonly #direction = new THREE.Vector3();
  #sprite: THREE.Sprite | undefined;

  constructor(color: string, readonly radius = 0.035, readonly label?: string) {
    this.#material = material(color);
    this.#shaft = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, 1, 16), this.#material);
    this.#head = new THREE.Mesh(new THREE.ConeGeometry(radius * 3, 1, 20), this.#material);
    this.object.add(this.#shaft, this.#head);
    this.#labelIn(color);
  }

  #labelColor = '';

  /** Draws the label in `color` (again only when the colour changed: it is a texture). */
  #labelIn(color: string): void {
    if (this.label === undefined || color === this.#labelColor) return;
    this.#labelColor = color;
    const old = this.#sprite;
    this.#sprite = textSprite(this.label, color, 0.3);
    if (old) {
      this.#sprite.position.copy(old.position);
      this.object.remove(old);
      old.material.map?.dispose();
      old.material.dispose();
    }
    this.object.add(this.#sprite);
  }

  /** Points the arrow at `v` (hidden for a zero vector). */
  set(v: readonly [number, number, number]): void {
    const d = this.#direction.set(v[0], v[1], v[2]);
    const length = d.length();
    this.object.visible = length > 1e-9;
    if (!this.object.visible) return;
    const head = Math.min(0.25, length * 0.4);
    this.#shaft.scale.set(1, length - head, 1);
    this.#shaft.position.set(0, (length - head) / 2, 0);
    this.#head.scale.set(1, head, 1);
    this.#head.position.set(0, length - head / 2, 0);
    this.#sprite?.position.set(0, length + 0.16, 0);
    this.object.quaternion.setFromUnitVectors(Y, d.divideScalar(length));
  }

  setColor(color: string): void {
    this.#material.color.set(color);
    this.#labelIn(color);
  }

  setDimmed(dimmed: boolean): void {
    this.#material.opacity = dimmed ? 0.2 : 1;
  }
}

/** A polyline through points (the arc a vector sweeps, a rotation axis). */
export class Path implements Highlightable {
  readonly object: THREE.Line;
  readonly #material: THREE.LineDashedMaterial;

  constructor(color: string, dashed = false) {
    this.#material = new THREE.LineDashedMaterial({
      color: new THREE.Color(color),
      dashSize: dashed ? 0.08 : 1000,
      gapSize: dashed ? 0.06 : 0,
      transparent: true,
    });
    this.object = new THREE.Line(new THREE.BufferGeometry(), this.#material);
  }

  set(points: readonly (readonly [number, number, number])[]): void {
    this.object.geometry.setFromPoints(points.map((p) => new THREE.Vector3(p[0], p[1], p[2])));
    this.object.computeLineDistances();
  }

  setColor(color: string): void {
    this.#material.color.set(color);
  }

  setDimmed(dimmed: boolean): void {
    this.#material.opacity = dimmed ? 0.2 : 1;
  }
}

/** A text label that always faces the camera (drawn on a small canvas texture). */
export function textSprite(text: string, color: string, size = 0.3): THREE.Sprite {
  const canvas = document.createElement('canvas');
  canvas.width = 128;
  canvas.height = 64;
  const context = canvas.getContext('2d');
  if (context) {
    context.font = 'italic 46px Georgia, "Times New Roman", serif';
    context.fillStyle = color;
    context.textAlign = 'center';
    context.textBaseline = 'middle';
    context.fillText(text, 64, 34);
  }
  const map = new THREE.CanvasTexture(canvas);
  map.colorSpace = THREE.SRGBColorSpace; // else the letters are drawn lighter than their colour
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map, transparent: true, depthTest: false }));
  sprite.scale.set(size * 2, size, 1);
  sprite.renderOrder = 2;
  return sprite;
}

/** Coordinate axes x, y, z from −1.3 to 1.5, with letters at the positive ends. */
export class Axes {
  readonly object = new THREE.Group();

  constructor(palette: Palette) {
    const axes: [string, string, [number, number, number]][] = [
      ['x', palette.x, [1, 0, 0]],
      ['y', palette.y, [0, 1, 0]],
      ['z', palette.z, [0, 0, 1]],
    ];
    for (const [name, color, [a, b, c]] of axes) {
      const line = new Path(color);
      line.set([[-1.3 * a, -1.3 * b, -1.3 * c], [1.5 * a, 1.5 * b, 1.5 * c]]);
      const letter = textSprite(name, color, 0.28);
      letter.position.set(1.68 * a, 1.68 * b, 1.68 * c);
      this.object.add(line.object, letter);
    }
  }
}

/** Whether the user asked for less motion. */
export function prefersReducedMotion(): boolean {
  return typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;
}
