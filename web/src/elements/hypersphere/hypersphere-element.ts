import * as THREE from 'three';
import { QuatError, Quaternion, interpolateInto, parseAngle, parseVector, stereographic, toDegrees } from '../../index.js';
import { stereographicInto } from '../../core/stereographic.js';
import { AnimatedElement } from '../shared/animated-element.js';
import { FOUR_PI, HYPERSPHERE_ATTRIBUTES, type HypersphereAttribute } from './attributes.js';
import type { Reflected } from '../shared/declared-attributes.js';
import { messageOf } from '../shared/quatlab-element.js';
import { Stage } from '../shared/scene.js';
import { type HypersphereProbes, HypersphereLabels } from './labels.js';
import { defineProbes, testHook } from '../shared/test-hook.js';
import { type Side, projectMoved } from './curves.js';
import { bodyWords, readoutWords, viewWords } from './words.js';
import type { HypersphereMode, HyperspherePoints } from './modes.js';
import { setDoubleCoverCircle, setSlerpCircle } from './circles.js';
import { type HypersphereScene, buildScene, sceneColors } from './scene.js';
import { hypersphereCss } from './styles.js';
import { TEMPLATE } from './template.js';

type V3 = [number, number, number];


export type { HypersphereMode, HyperspherePoints } from './modes.js';

/** Detail of the `quatlab-change` event. */
export interface HypersphereChangeDetail {
  mode: HypersphereMode;
  /** The current quaternion (see {@link QuatlabHypersphere.quaternion}). */
  quaternion: Quaternion;
  points: HyperspherePoints;
}

/** The value attributes each mode shows (a refused one hides the view: shared/refusals.ts); the mode decides which. */
const NEEDED: Record<HypersphereMode, readonly string[]> = {
  slerp: ['mode', 'from', 'to', 'u'],
  left: ['mode', 'by', 'u'],
  right: ['mode', 'by', 'u'],
  'double-cover': ['mode', 'axis', 'angle'],
};

const DURATION_MS = { slerp: 4000, left: 4000, right: 4000, 'double-cover': 8000 };
const INFINITY_TOLERANCE = 1e-12;
const EDGE = 3; // about how far from the origin the S³ view reaches at its default zoom
const VIEW_DISTANCE = 8.5; // the camera's: the lines run out to the projection's far points
/**
 * A phone's S³ view (narrower than this, CSS px; square there, as the styles make it): the
 * camera nearer, so that the sphere and the marks are not crowded into the middle, and the
 * labels smaller, sized for that view.
 */
const PHONE = { width: 450, distance: 6, labels: 0.7, edge: 1.9 };

const CAPTIONS: Record<HypersphereMode, string> = {
  slerp:
    'Unit quaternions live on the 3-sphere S³ in ℝ⁴, shown here projected from −1: 1 is the origin, the unit sphere holds ' +
    'the pure quaternions (i, j, k marked), −1 is at infinity; the lines along x, y, z are the great circles through 1 and ' +
    'i, j, k. slerp moves q along the great circle through q₁ and q₂ (solid: the way it takes; dashed: the rest of the ' +
    'circle). −q₁ and −q₂ are the same rotations as q₁ and q₂: each rotation is on S³ twice.',
  left:
    'Multiplying every point p of S³ on the left, p ↦ m p, with m = (cos α, sin α · n) going from 1 to the given unit ' +
    'quaternion: a rotation of ℝ⁴ (a 4D rotation) that turns two perpendicular planes by the same angle α, the plane of 1 ' +
    'and n (1 goes to m) and the plane of the pure quaternions ⊥ n (a left-isoclinic rotation). It moves every point, 1 ' +
    'included, and turns the great circles 1–i, 1–j, 1–k into other great circles.',
  right:
    'Multiplying every point p of S³ on the right, p ↦ p m, with m = (cos α, sin α · n) going from 1 to the given unit ' +
    'quaternion: another 4D rotation. On the plane of 1 and n it agrees with m p (1 goes to 1·m = m·1 = m, n to n m = m n); on the plane of the ' +
    'pure quaternions ⊥ n it turns by α the other way (a right-isoclinic rotation). So q p q⁻¹, a left multiplication by q ' +
    'and a right one by q⁻¹, undoes its turn on the 1–n plane, which is why it fixes 1 and n, and doubles it on the plane ' +
    '⊥ n: the rotation of 3D space by θ = 2α about n.',
  'double-cover':
    'As θ goes from 0 to 720°, q = (cos θ/2, sin θ/2 · n) goes once around a great circle of S³ (projected: the line along ' +
    'n): through n at 180°, −1 (at infinity) at 360°, −n at 540° and back to 1. The body turns twice meanwhile: −q is the ' +
    'same rotation as q, because the signs cancel in (−q) p (−q)⁻¹ = (−q) p (−q⁻¹) = q p q⁻¹, so each orientation is ' +
    'reached by two quaternions.',
};

/**
 * `<quatlab-hypersphere>`: where unit quaternions live. The 3-sphere S³ in ℝ⁴, drawn by
 * stereographic projection from −1 (the core's `stereographic`), with slerp on it, left and
 * right multiplication as 4D rotations, and the double cover of the rotations.
 *
 * Orientations (`from`, `to`, `by`) are written as for `<quatlab-slerp>`: `"w x y z"`,
 * `"w + xi + yj + zk"`, `"axis 0 0 1 angle 90deg"` or `"euler 90deg 0 45deg"`; a non-unit
 * quaternion is normalized first (a note says so).
 *
 * @event quatlab-change - on user changes only (the slider); detail `{ mode, quaternion, points }`.
 *
 * @csspart layout - the grid of the whole widget.
 * @csspart controls - the row with Play, the slider and the share buttons.
 * @csspart play-button - the Play / Pause button.
 * @csspart slider - the u (or θ) slider.
 * @csspart readout - the current values in words (θ, q, projected point).
 * @csspart note - notes (an input normalized, reduced motion).
 * @csspart view - the figure with the two views and the legend.
 * @csspart canvas - the view of projected S³.
 * @csspart body-canvas - the view of the body in the orientation q (slerp and double-cover modes).
 * @csspart legend - the colour key.
 * @csspart caption - what the mode shows, in words.
 *
 * @cssproperty --quatlab-body-color - the body.
 * @cssproperty --quatlab-antipode-color - the antipodes −q₁, −q₂.
 * @cssproperty --quatlab-v-color - q₁ and q₂.
 * @cssproperty --quatlab-r-color - the current q.
 * @cssproperty --quatlab-arc-color - the great circle of slerp.
 * @cssproperty --quatlab-axis-color - the sphere and the great circles through 1.
 */
export class QuatlabHypersphere extends AnimatedElement<{ 'quatlab-change': HypersphereChangeDetail }, typeof HYPERSPHERE_ATTRIBUTES> {
  static override readonly attributes = HYPERSPHERE_ATTRIBUTES;

  readonly #readout: HTMLElement;
  readonly #note: HTMLElement;
  readonly #bodyCanvas: HTMLCanvasElement;
  /** The body's view beside the S³ view (the base owns the S³ stage). */
  #bodyStage: Stage | undefined;
  #scene: HypersphereScene | undefined;
  readonly #labels: HypersphereLabels;

  // The last good state; bad input never replaces it.
  #mode: HypersphereMode = 'slerp';
  readonly #slerpEnds = { from: Quaternion.identity(), to: Quaternion.identity() };
  #by = Quaternion.identity();
  /** ‖by‖ as written, when it was not unit. */
  #byNorm: number | undefined;
  #axis: V3 = [0, 0, 1];
  #u = 0;
  #angle = 0;
  #current = Quaternion.identity();
  readonly #point = new Float64Array(3);
  /** The current q as computed (w, x, y, z), before it is known to differ from the last. */
  readonly #computed = new Float64Array(4);
  /** Whether the view is laid out for a phone (undefined: not yet measured). */
  #phone: boolean | undefined;
  #resize: ResizeObserver | undefined;

  constructor() {
    super(TEMPLATE, hypersphereCss());
    this.#readout = this.$('.readout');
    this.#note = this.$('.note');
    this.#bodyCanvas = this.$('canvas.body-view');
    this.#labels = new HypersphereLabels(this.canvas, () => this.#scene, () => this.stage?.camera);
    this.$('.controls').append(this.shareControls(() => ({ attributes: this.#shareAttributes(), height: 1000 })));
  }

  protected setUp(): void {
    this.#setupStages();
    this.#phone = undefined;
    this.#resize = new ResizeObserver(() => this.#fitToWidth());
    this.#resize.observe(this.canvas);
    this.#fitToWidth();
    this.#rebuild();
  }

  protected override tearDown(): void {
    this.#resize?.disconnect();
    this.#resize = undefined;
    this.#bodyStage?.dispose();
    this.#bodyStage = undefined;
    this.#scene = undefined;
  }

  protected attributeChanged(name: HypersphereAttribute): void {
    if (name === 'u' || name === 'angle') this.#show();
    else this.#rebuild();
  }

  protected override onScreenChange(onScreen: boolean): void {
    super.onScreenChange(onScreen);
    if (!this.#bodyStage) return;
    this.#bodyStage.visible = onScreen;
    if (onScreen) this.#bodyStage.render();
  }

  // ---- public API ----

  /** How far along, in [0, 1] (in double-cover mode θ / 720°); setting it moves the view, no event. */
  get u(): number {
    return this.#mode === 'double-cover' ? this.#angle / FOUR_PI : this.#u;
  }

  set u(value: number) {
    if (!(typeof value === 'number' && value >= 0 && value <= 1)) {
      throw new QuatError('OUT_OF_RANGE', `u must be a number in the closed interval [0, 1], got ${String(value)}`);
    }
    if (this.#mode === 'double-cover') this.#angle = value * FOUR_PI;
    else this.#u = value;
    this.#show();
  }

  /** Double-cover mode: θ in radians, 0 to 4π; setting it moves the view, no event. */
  get angle(): number {
    return this.#angle;
  }

  set angle(value: number) {
    if (!(typeof value === 'number' && value >= 0 && value <= FOUR_PI)) {
      throw new QuatError('OUT_OF_RANGE', `angle must be a number of radians from 0 to 4π (720°), got ${String(value)}`);
    }
    this.#angle = value;
    this.#show();
  }

  /** The current q (read-only): slerp(from, to, u), m(u) = slerp(1, by, u), or (cos θ/2, sin θ/2 · n). */
  get quaternion(): Quaternion {
    return this.#current;
  }

  /** The tests' probes of the labels (not public API: shared/test-hook.ts). @internal */
  [testHook](): HypersphereProbes {
    return this.#labels.probes;
  }

  /**
   * `{ from, to, current, fromAntipode, toAntipode }` projected `[x, y, z]` (null at infinity, where
   * the point is −1 up to 1e-12), read-only; undefined until the core has loaded. In left and right
   * modes `from` is 1 and `to` is `by`, both moved; in double-cover mode both are 1 (the start and
   * the end of the 720° turn).
   */
  get points(): HyperspherePoints | undefined {
    if (!this.ready || !this.refusals.shown) return undefined;
    const [from, to] = this.#ends();
    const at = (q: Quaternion): V3 | null => {
      if (q.equals(MINUS_ONE, INFINITY_TOLERANCE)) return null;
      return stereographic(q);
    };
    return { from: at(from), to: at(to), current: at(this.#current), fromAntipode: at(from.scale(-1)), toAntipode: at(to.scale(-1)) };
  }

  /** Starts the animation (from the start if at the end). */
  override play(): void {
    if (this.u >= 1) this.#setT(0);
    super.play();
  }

  override pause(): void {
    super.pause();
    this.#describe();
  }

  // ---- state ----

  /** The two end points the view marks: q₁ and q₂, or 1 and m moved (left, right), or 1 and q(θ). */
  #ends(): [Quaternion, Quaternion] {
    switch (this.#mode) {
      case 'slerp':
        return [this.#slerpEnds.from.normalize(), this.#slerpEnds.to.normalize()];
      case 'left':
      case 'right':
        return [this.#current, this.#mode === 'left' ? this.#current.mul(this.#by) : this.#by.mul(this.#current)];
      case 'double-cover':
        return [Quaternion.identity(), Quaternion.identity()];
    }
  }

  #setT(t: number): void {
    if (this.#mode === 'double-cover') this.#angle = t * FOUR_PI;
    else this.#u = t;
  }

  /** An attribute read: its value goes into the state (which the slider moves too). */
  protected override attributeAccepted(name: HypersphereAttribute): void {
    super.attributeAccepted(name);
    if (name === 'mode') this.#mode = this.attr('mode');
    else if (name === 'from' || name === 'to') this.#slerpEnds[name] = this.attr(name);
    else if (name === 'u') this.#u = this.attr('u');
    else if (name === 'axis') this.#axis = this.attr('axis');
    else if (name === 'angle') this.#angle = this.attr('angle');
    else if (name === 'by') {
      const by = this.attr('by');
      this.#byNorm = by.isUnit() ? undefined : by.norm();
      this.#by = by.normalize();
    }
  }

  /** What the slider moves, as the attributes it is shared as (the others as written). */
  #shareAttributes(): Partial<Record<HypersphereAttribute, string | null>> {
    const dc = this.#mode === 'double-cover';
    return {
      u: dc ? null : String(this.#u),
      angle: dc ? `${Number(toDegrees(this.#angle).toFixed(6))}deg` : null,
    };
  }

  // ---- user input ----

  protected slid(): void {
    const v = this.slider.valueAsNumber;
    this.refusals.replace(this.#mode === 'double-cover' ? 'angle' : 'u');
    this.#setT(this.#mode === 'double-cover' ? v / 720 : v);
    this.#show();
    this.#describe();
    const points = this.points;
    if (points) this.emit('quatlab-change', { mode: this.#mode, quaternion: this.#current, points });
  }

  protected override tick(ms: number): void {
    const t = Math.min(1, this.u + ms / DURATION_MS[this.#mode]);
    this.#setT(t);
    if (t >= 1) {
      this.stopFrames();
    }
    this.#show();
    if (t >= 1) this.#describe();
  }

  // ---- drawing ----

  #setupStages(): void {
    const s3 = this.makeStage();
    if (!s3) {
      this.#bodyCanvas.hidden = true;
      return;
    }
    const scene = buildScene(sceneColors(this));
    const bodyStage = new Stage(this.#bodyCanvas);
    bodyStage.camera.position.setLength(4.2);
    s3.camera.position.setLength(VIEW_DISTANCE);
    s3.scene.add(scene.sphere.object, ...scene.circles.map((c) => c.object), scene.short.object, scene.long.object, ...scene.marks, ...scene.basis, ...scene.leaders.values());
    // The labels are laid out on the screen just before each draw: the points and the camera move.
    s3.scene.onBeforeRender = () => this.#labels.layout();
    bodyStage.scene.add(scene.body.object);
    bodyStage.visible = s3.visible;
    s3.prepare(); // the shaders compile while the rest is set up
    bodyStage.prepare();
    this.#bodyStage = bodyStage;
    this.#scene = scene;
  }

  /** The phone's view or the wider one, when the S³ view's width crosses {@link PHONE}'s (not every resize: a zoom stays). */
  #fitToWidth(): void {
    const scene = this.#scene;
    const stage = this.stage;
    const width = this.canvas.clientWidth;
    if (!scene || !stage || !width) return;
    const phone = width < PHONE.width;
    if (phone === this.#phone) return;
    this.#phone = phone;
    stage.camera.position.setLength(phone ? PHONE.distance : VIEW_DISTANCE);
    stage.controls.update();
    this.#show(); // the mark of a q far out goes to this view's edge
    const k = phone ? PHONE.labels : 1;
    for (const mark of [...scene.marks, ...scene.basis]) {
      for (const child of mark.children) {
        if (!(child instanceof THREE.Sprite)) continue;
        const size = (child.userData.size ??= child.scale.y) as number;
        child.scale.set(2 * size * k, size * k, 1);
      }
    }
    stage.render();
  }

  /** Recomputes what does not depend on u: the great circle of slerp, the notes, the legend. */
  #rebuild(): void {
    if (!this.ready) return;
    this.refusals.apply(NEEDED[this.#mode]);
    const mode = this.#mode;
    const notes: string[] = [];
    if (mode === 'slerp') {
      const off = ([['from', this.#slerpEnds.from], ['to', this.#slerpEnds.to]] as const).filter(([, q]) => !q.isUnit());
      if (off.length) notes.push(`Not unit: ${off.map(([n, q]) => `‖${n}‖ = ${Number(q.norm().toPrecision(8))}`).join(', ')}; normalized first (the rotation is the same).`);
    }
    if ((mode === 'left' || mode === 'right') && this.#byNorm !== undefined) {
      notes.push(`Not unit: ‖by‖ = ${Number(this.#byNorm.toPrecision(8))}; normalized first (multiplying by it would scale S³ off itself).`);
    }
    if (mode === 'double-cover' && this.hasAttribute('u')) notes.push('In double-cover mode the angle attribute sets θ; u is not used.');
    this.#note.textContent = notes.join(' ');
    const legend = (key: string) => this.$(`[data-key="${key}"]`);
    for (const key of ['ends', 'antipode', 'short', 'long']) legend(key).hidden = mode !== 'slerp';
    // Where 1 goes: m·1 = m on the left, 1·m = m on the right.
    const current = { left: 'm = m·1, where 1 goes', right: 'm = 1·m, where 1 goes' } as Partial<Record<HypersphereMode, string>>;
    legend('current').querySelector('.math')!.textContent = current[mode] ?? 'q';
    this.$('.caption').textContent = CAPTIONS[mode];
    this.$('.canvases').dataset.body = mode === 'left' || mode === 'right' ? 'off' : 'on';
    const dc = mode === 'double-cover';
    this.slider.max = dc ? '720' : '1';
    this.slider.step = dc ? '1' : '0.01';
    this.slider.setAttribute('aria-label', dc ? 'θ, the angle turned, in degrees' : mode === 'slerp' ? 'u, the fraction of the way from q₁ to q₂' : 'u, how far m has gone from 1 to the given quaternion');
    this.$('.t-label').textContent = dc ? 'θ' : 'u';
    const scene = this.#scene;
    if (scene) {
      scene.short.object.visible = scene.long.object.visible = mode === 'slerp' || dc;
      if (mode === 'slerp') setSlerpCircle(scene, this.#slerpEnds.from, this.#slerpEnds.to);
      if (dc) setDoubleCoverCircle(scene, this.#axis);
      for (const mark of scene.marks.slice(0, 2).concat(scene.marks.slice(3))) mark.visible = mode === 'slerp';
    }
    this.#show();
    this.#describe();
  }

  /** Shows the current parameter: q, the moved sphere and circles, the marks, the body, the readout. */
  #show(): void {
    if (!this.ready) return;
    this.refusals.apply(NEEDED[this.#mode]);
    const mode = this.#mode;
    const r = this.#computed;
    try {
      if (mode === 'slerp') interpolateInto(r, 'slerp', this.#slerpEnds.from, this.#slerpEnds.to, this.#u);
      else if (mode === 'double-cover') r.set(Quaternion.fromAxisAngle(this.#axis, this.#angle).toArray('wxyz'));
      else interpolateInto(r, 'slerp', IDENTITY, this.#by, this.#u);
      this.setError('compute', undefined);
    } catch (error) {
      this.setError('compute', messageOf(error));
      return;
    }
    const q = r[0] === this.#current.w && r[1] === this.#current.x && r[2] === this.#current.y && r[3] === this.#current.z
      ? this.#current
      : new Quaternion(r[0], r[1], r[2], r[3]);
    this.#current = q;
    const scene = this.#scene;
    if (scene) {
      const side: Side = mode === 'left' ? 'left' : mode === 'right' ? 'right' : 'none';
      // The sphere, the circles 1–i, 1–j, 1–k and the points 1, i, j, k move only in left and right modes.
      if (side !== 'none' || scene.moved) {
        const m = side === 'none' ? IDENTITY : q;
        scene.sphere.update(m, side);
        for (const circle of scene.circles) circle.update(m, side);
        scene.basis.forEach((mesh, i) => this.#place(mesh, m, side, BASIS[i]));
        scene.moved = side !== 'none';
      }
      this.#placeCurrent(scene.marks[2], q);
      scene.currentLabels.m.visible = !(scene.currentLabels.q.visible = mode !== 'left' && mode !== 'right');
      if (mode === 'slerp') {
        const [a, b] = [this.#slerpEnds.from.normalize(), this.#slerpEnds.to.normalize()];
        this.#place(scene.marks[0], IDENTITY, 'none', [a.w, a.x, a.y, a.z]);
        this.#place(scene.marks[1], IDENTITY, 'none', [b.w, b.x, b.y, b.z]);
        this.#place(scene.marks[3], IDENTITY, 'none', [-a.w, -a.x, -a.y, -a.z]);
        this.#place(scene.marks[4], IDENTITY, 'none', [-b.w, -b.x, -b.y, -b.z]);
      }
      scene.body.setQuaternion(q.w, q.x, q.y, q.z);
      this.stage?.render();
      this.#bodyStage?.render();
    }
    const dc = mode === 'double-cover';
    const degrees = toDegrees(this.#angle);
    this.slider.valueAsNumber = dc ? degrees : this.#u;
    this.sliderValue.value = dc ? `${degrees.toFixed(0)}°` : this.#u.toFixed(2);
    this.#showReadout(q, degrees);
  }

  /** Puts a marker at the projection of (w, x, y, z) moved by m; hidden at infinity. */
  #place(mesh: THREE.Object3D, m: Quaternion, side: Side, [w, x, y, z]: number[]): void {
    const p = this.#point;
    mesh.visible = projectMoved(m, side, w, x, y, z, p, 0);
    if (mesh.visible) mesh.position.set(p[0], p[1], p[2]);
  }

  /** Puts the mark of q at its projection; one farther out than the view reaches is drawn at the view's edge, in its direction. */
  #placeCurrent(mesh: THREE.Object3D, q: Quaternion): void {
    const r = this.#point;
    mesh.visible = !q.equals(MINUS_ONE, INFINITY_TOLERANCE) && stereographicInto(q.w, q.x, q.y, q.z, r, 0);
    if (!mesh.visible) return;
    const length = Math.hypot(r[0], r[1], r[2]);
    const edge = this.#phone ? PHONE.edge : EDGE; // the phone's nearer camera sees less far out
    const k = length > edge ? edge / length : 1;
    mesh.position.set(r[0] * k, r[1] * k, r[2] * k);
  }

  #readoutText = '';

  #showReadout(q: Quaternion, degrees: number): void {
    const r = this.#point;
    const infinite = q.equals(MINUS_ONE, INFINITY_TOLERANCE) || !stereographicInto(q.w, q.x, q.y, q.z, r, 0);
    const text = readoutWords(this.#mode, q, degrees, this.#u, infinite ? undefined : r);
    if (text !== this.#readoutText) this.#readout.textContent = this.#readoutText = text;
  }

  /** The view in words, for screen readers (the canvases are images to them); not per frame. */
  #describe(): void {
    const p = this.points;
    if (!p) return; // not loaded, or nothing shown (a refused attribute)
    this.canvas.setAttribute('aria-label', viewWords(this.#mode, p, this.#u, this.#readoutText));
    this.#bodyCanvas.setAttribute('aria-label', bodyWords(this.#current));
  }
}

// The probes, as the tests read them (el.labelBoxes), through the one test hook: not public API.
// The interface below merges their types into the class (an empty body: only what it extends).
defineProbes<HypersphereProbes>(QuatlabHypersphere, ['labelBoxes', 'labelLeaders', 'curveSegments']);
// The reflected `mode` (its value), defined by the base from the declarations, likewise.
export interface QuatlabHypersphere extends HypersphereProbes, Reflected<typeof HYPERSPHERE_ATTRIBUTES> {}

const IDENTITY = Quaternion.identity();
const BASIS = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
const MINUS_ONE = new Quaternion(-1, 0, 0, 0);
