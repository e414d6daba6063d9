import {
  Quaternion,
  deriveRotation,
  toDegrees,
  type RotationDerivation,
  type RotationStepId,
  type Vec3,
} from '../../index.js';
import { describe } from '../../core/args.js';
import { quaternionText, shortestText, vectorText } from '../../core/format.js';
import { type Given, degreesText, turnWords } from '../shared/angles.js';
import { messageOf } from '../shared/quatlab-element.js';
import { ViewElement } from '../shared/view-element.js';
import { Arrow, Axes, Path, describeView, prefersReducedMotion, readPalette } from '../shared/scene.js';
import { Numbers } from '../shared/tex.js';
import { type ComposeStepId, type Composition, compose, composeAfter, composeBefore } from './compose.js';
import { renderStep, renderSteps } from '../shared/steps.js';
import { HALF_ANGLE_STEPS, drawHalfAngle, halfAngleObjects, linkHalfAngleMode } from './half-angle.js';
import { ROTATION_ATTRIBUTES, type RotationAttribute } from './attributes.js';
import type { Reflected } from '../shared/declared-attributes.js';
import { type RotationState, type V3, RotationForm, shownNumber } from './form.js';
import { rotationCss } from './styles.js';
import { TEMPLATE } from './template.js';


/** Detail of the `quatlab-change` event. */
export interface RotationChangeDetail {
  quaternion: Quaternion;
  vector: V3;
  result: V3;
}

const ANIMATION_MS = 700;
const ARC_SAMPLES = 48;

type ViewKey = 'v' | 'r' | 'axis' | 'arc' | 'scaled' | 'mid' | 'axis2' | keyof ReturnType<typeof halfAngleObjects>;

// Which parts of the 3D view each step is about.
const STEP_TARGETS: Record<RotationStepId | ComposeStepId, readonly ViewKey[]> = {
  'compose-factors': ['axis', 'axis2'],
  compose: ['axis', 'axis2'],
  'compose-check': ['v', 'mid', 'r', 'arc'],
  axis: ['axis'],
  'half-angle': ['axis', 'arc'],
  q: ['axis', 'arc'],
  p: ['v'],
  conjugate: ['axis'],
  'norm-squared': ['axis'],
  inverse: ['axis'],
  qp: ['v', 'axis'],
  'qpq-inverse': ['r', 'arc'],
  split: ['v', 'axis', 'parallel', 'perpendicular'],
  'left-half': ['axis', 'parallel', 'perpendicular', 'halfway', 'firstHalf'],
  'right-half': ['axis', 'parallel', 'halfway', 'r', 'firstHalf', 'secondHalf'],
  result: ['r'],
  'matrix-check': ['r', 'columns'],
  'qpq-conjugate': ['scaled', 'r'],
};

/**
 * `<quatlab-rotation>`: how a vector is rotated by r = q p q⁻¹, step by step, with a 3D view.
 *
 * @event quatlab-change - on user changes only; detail `{ quaternion, vector, result }`.
 *
 * @csspart layout - the grid of the whole widget.
 * @csspart inputs - the form with the axis, angle, vector (or quaternion) controls.
 * @csspart print-summary - the given values in one line ("Rotate v = (1, 0, 0) by θ = 90° about the axis (0, 0, 1)."), shown only in print, where the form is not.
 * @csspart view - the figure holding the 3D view and its legend.
 * @csspart canvas - the 3D view.
 * @csspart legend - the colour key of the 3D view.
 * @csspart derivation - the section with the steps of r = q p q⁻¹.
 * @csspart steps - the ordered list of steps.
 * @csspart step - one step (each also carries `data-step` with the core's step id).
 *
 * @cssproperty --quatlab-x-color - the x axis in the 3D view.
 * @cssproperty --quatlab-y-color - the y axis.
 * @cssproperty --quatlab-z-color - the z axis.
 * @cssproperty --quatlab-v-color - the vector v.
 * @cssproperty --quatlab-r-color - the result r = q p q⁻¹ (p = (0, v)), drawn as a vector.
 * @cssproperty --quatlab-axis-color - the rotation axis n.
 * @cssproperty --quatlab-sweep-color - the arc that v sweeps.
 * @cssproperty --quatlab-second-half-color - half-angle mode: the second half turn of v⊥ (by q⁻¹).
 * @cssproperty --quatlab-scaled-color - q p q* (compare mode).
 * @cssproperty --quatlab-mid-color - the intermediate vector and the axis of q₂ (compose mode).
 */
export class QuatlabRotation extends ViewElement<{ 'quatlab-change': RotationChangeDetail }, typeof ROTATION_ATTRIBUTES> {
  static override readonly attributes = ROTATION_ATTRIBUTES;

  readonly #inputs: RotationForm;
  readonly #steps: HTMLOListElement;
  readonly #canvas: HTMLCanvasElement;
  #objects: ({ v: Arrow; r: Arrow; scaled: Arrow; mid: Arrow; axis: Path; axis2: Path; arc: Path } & ReturnType<typeof halfAngleObjects>) | undefined;

  // The last good state; bad input never replaces it (the form reads into it too).
  readonly #state: RotationState = {
    axis: [0, 0, 1],
    angle: { radians: Math.PI / 2, unit: 'deg' },
    q: undefined,
    vector: [1, 0, 0],
    compose: false,
    halfAngle: false,
    axis2: [1, 0, 0],
    angle2: Math.PI / 2,
  };
  /** The mode attribute before the "Why half?" link switched to half-angle (undefined: not switched so). */
  #modeBefore: string | null | undefined;
  #derivation: RotationDerivation | undefined;
  #composition: Composition | undefined;
  #selected: RotationStepId | undefined;
  // The sweep of r being animated: the point at t in [0, 1], and the time into it.
  #animation: { along: (t: number) => V3; result: V3; ms: number } | undefined;
  #shownResult: V3 | undefined;

  constructor() {
    super(TEMPLATE, rotationCss());
    const form = this.$<HTMLFormElement>('form');
    this.#steps = this.$('.steps');
    this.#canvas = this.$('canvas');
    this.#inputs = new RotationForm(form, this.#state, {
      refusals: this.refusals,
      derivation: () => this.#derivation,
      update: (options) => this.#update(options),
      unitChanged: () => this.#derivation && this.#fillPrintSummary(this.#derivation),
      setError: (key, message) => this.setError(key, message),
      clearErrors: (prefix) => this.clearErrors(prefix),
      attribute: (name) => this.getAttribute(name),
    });
    form.addEventListener('input', this.#inputs.onInput);
    form.addEventListener('keydown', this.#inputs.onKeyDown);
    form.addEventListener('submit', (e) => e.preventDefault());
    this.#steps.addEventListener('click', this.#onStepClick);
    this.$('[data-mode-back]').addEventListener('click', this.#backToAllSteps);
    form.append(this.shareControls(() => ({ attributes: this.#shareAttributes() })));
  }

  /** The current state, user edits included, as the attributes it is shared as (the others as written). */
  #shareAttributes(): Partial<Record<RotationAttribute, string | null>> {
    const n = (x: number) => String(Number(x.toPrecision(12)));
    const list = (v: readonly number[]) => v.map(n).join(' ');
    const { q, angle: { radians, unit }, compose, halfAngle } = this.#state;
    return {
      axis: q ? null : list(this.#state.axis),
      angle: q ? null : unit === 'deg' ? `${n(toDegrees(radians))}deg` : `${n(radians)}rad`,
      quaternion: q ? list(q.toArray('wxyz')) : null,
      vector: list(this.#state.vector),
      mode: halfAngle ? 'half-angle' : compose ? 'compose' : null,
      axis2: compose ? list(this.#state.axis2) : null,
      angle2: compose ? `${n(toDegrees(this.#state.angle2))}deg` : null,
      compare: this.#inputs.compare() ? 'conjugate' : null,
    };
  }

  /** An attribute read: its value goes into the state (which the form edits too). */
  protected override attributeAccepted(name: RotationAttribute): void {
    super.attributeAccepted(name);
    const state = this.#state;
    if (name === 'axis' || name === 'axis2' || name === 'vector') state[name] = this.attr(name);
    else if (name === 'angle') state.angle = { radians: this.attr('angle').radians, unit: this.attr('angle').unit };
    else if (name === 'angle2') state.angle2 = this.attr('angle2').radians;
    else if (name === 'quaternion') state.q = this.attr('quaternion');
    else if (name === 'mode') {
      state.compose = this.attr('mode') === 'compose';
      state.halfAngle = this.attr('mode') === 'half-angle';
      if (!state.halfAngle) this.#modeBefore = undefined;
    }
  }

  protected setUp(): void {
    this.#setupStage();
    this.#update({ animate: false });
  }

  protected override tearDown(): void {
    this.#animation = undefined;
    this.#objects = undefined;
  }

  protected attributeChanged(name: RotationAttribute): void {
    this.#update({ animate: name !== 'layout' }); // shows the alert, and the layout
  }

  /**
   * The core's trace of the last computation, r = q p q⁻¹ (read-only; undefined until the core
   * is loaded, and while a value attribute it needs is refused with no good value before it).
   */
  get derivation(): RotationDerivation | undefined {
    return this.refusals.shown ? this.#derivation : undefined;
  }

  /** The rotation as a `Quaternion` (undefined when `derivation` is); setting it sets the `quaternion` attribute. */
  get quaternion(): Quaternion | undefined {
    const d = this.derivation;
    if (!d) return undefined;
    const { w, x, y, z } = d.q;
    return Quaternion.fromWXYZ(w, x, y, z);
  }

  set quaternion(q: Quaternion) {
    let text: string;
    try {
      const c = Quaternion.components('quaternion', q);
      text = `${c.w} ${c.x} ${c.y} ${c.z}`;
    } catch {
      // Not a quaternion (null, a string): the attribute's own reading says so in the alert.
      text = describe(q);
    }
    this.setAttribute('quaternion', text);
  }

  /** The "Back to all steps" button: the mode the "Why half?" link left, and focus where the link was. */
  #backToAllSteps = () => {
    const before = this.#modeBefore;
    this.#modeBefore = undefined;
    if (before === null || before === undefined) this.removeAttribute('mode');
    else this.setAttribute('mode', before);
    this.#steps.querySelector<HTMLElement>('[data-mode-link]')?.focus();
  };

  #onStepClick = (event: Event) => {
    const mode = (event.target as HTMLElement).closest<HTMLElement>('[data-mode-link]')?.dataset.modeLink;
    if (mode) {
      // The way back is offered, and focus goes to it (the link itself is gone with its step).
      this.#modeBefore = this.getAttribute('mode');
      this.setAttribute('mode', mode);
      this.$<HTMLButtonElement>('[data-mode-back]').focus();
      return;
    }
    const button = (event.target as Element).closest('button.step-title');
    const id = button?.closest('li')?.dataset.step as RotationStepId | undefined;
    if (!id) return;
    this.#selected = this.#selected === id ? undefined : id;
    this.#showSelection();
  };

  #showSelection(): void {
    for (const li of this.#steps.querySelectorAll('li')) {
      const on = li.dataset.step === this.#selected;
      li.classList.toggle('selected', on);
      li.querySelector('button')?.setAttribute('aria-pressed', String(on));
    }
    if (!this.#objects) return;
    const targets = this.#selected ? STEP_TARGETS[this.#selected] : undefined;
    for (const [key, object] of Object.entries(this.#objects)) {
      object.setDimmed(targets !== undefined && !targets.includes(key as 'v'));
    }
    // The matrix columns are shown only with their step.
    this.#objects.columns.object.visible = this.#selected === 'matrix-check';
    this.$('[data-key="columns"]').hidden = this.#selected !== 'matrix-check';
    this.stage?.render();
  }

  #setupStage(): void {
    const stage = this.makeStage();
    if (!stage) return;
    const palette = readPalette(this);
    const objects = {
      axis: new Path(palette.axis, true),
      axis2: new Path(palette.mid, true),
      arc: new Path(palette.sweep, true),
      mid: new Arrow(palette.mid, 0.028),
      v: new Arrow(palette.v, undefined, 'v'),
      r: new Arrow(palette.r, undefined, 'r'),
      scaled: new Arrow(palette.scaled, 0.025),
      ...halfAngleObjects(palette),
    };
    stage.scene.add(new Axes(palette).object, ...Object.values(objects).map((o) => o.object));
    stage.prepare(); // the shaders compile while the steps are typeset
    this.#objects = objects;
  }

  /** Recomputes everything from the state through the core, and redraws. */
  #update({ animate, user = false, keepForm = false }: { animate: boolean; user?: boolean; keepForm?: boolean }): void {
    if (!this.ready) return;
    // The attributes the state is computed from now: a refused one (with no good value before) hides the rest.
    const needed = ['vector', 'quaternion', ...(this.#state.q ? [] : ['axis', 'angle']), ...(this.#state.compose ? ['axis2', 'angle2'] : [])];
    const shown = this.refusals.apply(needed, 'Type the value in its boxes to see the derivation.');
    let derivation: RotationDerivation;
    let composition: Composition | undefined;
    try {
      const rotation = this.#state.q ?? { axis: this.#state.axis, angle: this.#state.angle.radians };
      if (this.#state.compose) {
        const q1 = rotation instanceof Quaternion ? rotation : Quaternion.fromAxisAngle(rotation.axis, rotation.angle);
        composition = compose(q1, Quaternion.fromAxisAngle(this.#state.axis2, this.#state.angle2), this.#state.vector);
        derivation = deriveRotation(composition.q, this.#state.vector);
      } else {
        derivation = deriveRotation(rotation, this.#state.vector, { halfAngle: this.#state.halfAngle });
      }
      this.setError('compute', undefined);
    } catch (error) {
      this.setError('compute', messageOf(error));
      return;
    }
    this.#derivation = derivation;
    // The controls are about to show the state: what was wrong in them is gone.
    if (!keepForm) this.clearErrors('form:');
    if (!keepForm) this.#inputs.fill();
    this.#inputs.fillAngleOther();
    const compare = this.#inputs.compare();
    const numbers = new Numbers(this.attr('precision'), this.attr('notation'));
    const steps = this.#state.halfAngle
      ? renderSteps(derivation, numbers, (id) => HALF_ANGLE_STEPS.includes(id))
      : renderSteps(derivation, numbers, (id) => id !== 'qpq-conjugate' || compare);
    linkHalfAngleMode(steps);
    if (composition) {
      const tolerance = 10 ** -numbers.precision / 2;
      steps.unshift(...composeBefore(composition, numbers).map((c) => renderStep(c)));
      steps.push(renderStep(composeAfter(composition, numbers, tolerance)));
    }
    this.#steps.replaceChildren(...steps);
    this.#composition = composition;
    const legend = (key: string) => this.$(`[data-key="${key}"]`);
    legend('scaled').hidden = !compare;
    legend('mid').hidden = legend('axis2').hidden = !composition;
    legend('parallel').hidden = legend('perpendicular').hidden = legend('secondHalf').hidden = !this.#state.halfAngle;
    legend('r').querySelector('.math')!.textContent = composition ? 'r = q p q⁻¹, q = q₁ q₂' : 'r = q p q⁻¹';
    legend('axis').lastElementChild!.textContent = composition ? 'n₁' : 'n';
    this.$('.layout').setAttribute('data-layout', this.attr('layout'));
    this.$('.mode-back').hidden = !(this.#state.halfAngle && this.#modeBefore !== undefined);
    this.#fillPrintSummary(derivation);
    this.#showSelection();
    this.#draw(derivation, animate);
    if (user && shown) {
      const { w, x, y, z } = derivation.q;
      this.emit('quatlab-change', { quaternion: Quaternion.fromWXYZ(w, x, y, z), vector: [...derivation.vector], result: [...derivation.result] });
    }
  }

  /**
   * What is given, in one line, for print (where the form is not printed): "Rotate v = (1, 0, 0)
   * by θ = 90° about the axis (0, 0, 1).", by q = … when a quaternion is given, and q₂ then q₁
   * in compose mode. From the state (as given, before normalizing) and the core's q.
   */
  #fillPrintSummary(d: RotationDerivation): void {
    const vec = (v: readonly number[]) => vectorText(v, shownNumber);
    const angle = (radians: number) => (this.#state.angle.unit === 'deg' ? `${degreesText(toDegrees(radians))}°` : `${shortestText(radians)} rad`);
    const quat = (q: Quaternion) => quaternionText(q.toArray('wxyz'), shownNumber);
    const sub = this.#state.compose ? '₁' : '';
    const first = this.#state.q ? `q${sub} = ${quat(this.#state.q)}` : `θ${sub} = ${angle(this.#state.angle.radians)} about the axis ${vec(this.#state.axis)}`;
    const text = this.#state.compose
      ? `Rotate v = ${vec(d.vector)} by q = q₁ q₂: first by θ₂ = ${angle(this.#state.angle2)} about the axis ${vec(this.#state.axis2)}, then by ${first}.`
      : `Rotate v = ${vec(d.vector)} by ${first}.`;
    this.$('.print-summary').textContent = text;
  }

  /** Points the 3D objects at the new values; animates r from v along the sweep. */
  #draw(d: RotationDerivation, animate: boolean): void {
    const objects = this.#objects;
    const stage = this.stage;
    if (!objects || !stage) return;
    const palette = readPalette(this);
    objects.v.setColor(palette.v);
    objects.r.setColor(palette.r);
    // The turn from v to r as legs about fixed axes: one for q, or q₂ then q₁ when composing.
    const c = this.#composition;
    // Each leg also keeps the angle and axis it was given as (toAxisAngle gives the shortest form).
    const turn = (q: Quaternion, from: V3, given?: Given) => ({ ...q.toAxisAngle(), from, given });
    const axisStep = d.steps.find((s) => s.id === 'axis');
    const main: Given | undefined = this.#state.q ? undefined : { angle: this.#state.angle.radians, axis: c ? this.#state.axis : axisStep?.id === 'axis' ? axisStep.unit : this.#state.axis };
    const legs = c
      ? [turn(c.q2, d.vector, { angle: this.#state.angle2, axis: this.#state.axis2 }), turn(c.q1, c.middle, main)]
      : [turn(Quaternion.fromWXYZ(d.q.w, d.q.x, d.q.y, d.q.z), d.vector, main)];
    const line = (a: readonly number[]): V3[] => [[-1.6 * a[0], -1.6 * a[1], -1.6 * a[2]], [1.6 * a[0], 1.6 * a[1], 1.6 * a[2]]];
    objects.axis.set(line(legs[legs.length - 1].axis));
    objects.axis2.set(line(legs[0].axis));
    objects.axis2.object.visible = objects.mid.object.visible = c !== undefined;
    objects.mid.set(c ? c.middle : [0, 0, 0]);
    // A point along the legs, t in [0, 1], each rotated by the core: the way the angle was
    // given (243° the long way round, as the steps say), else the short way.
    const along = (t: number): V3 => {
      const i = Math.min(legs.length - 1, Math.floor(t * legs.length));
      const { from } = legs[i];
      const { axis, angle } = legs[i].given ?? legs[i];
      return Quaternion.fromAxisAngle([axis[0], axis[1], axis[2]], angle * (t * legs.length - i)).rotate(from);
    };
    const samples = ARC_SAMPLES * legs.length;
    objects.arc.set(Array.from({ length: samples + 1 }, (_, i) => along(i / samples)));
    objects.v.set(d.vector);
    drawHalfAngle(objects, d);
    const matrix = d.steps.find((s) => s.id === 'matrix-check');
    if (matrix?.id === 'matrix-check') objects.columns.set(matrix.matrix);
    // What the view shows, in words, for screen readers (the canvas is an image to them).
    const n = (v: readonly number[]) => vectorText(v, (c) => shownNumber(c, 3));
    const turns = legs.map((l) => turnWords(l, l.given, n)).join(', then ');
    describeView(this.#canvas, `3D view: v = ${n(d.vector)} turned ${turns} to r = ${n(d.result)}. Arrow keys turn the view.`);
    const scaled = d.steps.find((s) => s.id === 'qpq-conjugate');
    objects.scaled.set(scaled && scaled.id === 'qpq-conjugate' ? scaled.vector : [0, 0, 0]);
    objects.scaled.object.visible &&= this.#inputs.compare();
    const extent = Math.max(1.2, Math.hypot(...d.vector), Math.hypot(...d.result));
    stage.camera.position.setLength(Math.max(stage.camera.position.length(), 4 * extent));
    const changed = !this.#shownResult || this.#shownResult.some((c, i) => Math.abs(c - d.result[i]) > 1e-9);
    this.#shownResult = [...d.result];
    if (!animate || !changed || prefersReducedMotion()) {
      this.#finishAnimation(d.result);
      return;
    }
    this.#animation = { along, result: [...d.result], ms: 0 };
    this.frames.wanted = true;
  }

  /** One frame of the sweep of r from v. */
  protected override tick(ms: number): void {
    const a = this.#animation;
    if (!a) return void (this.frames.wanted = false);
    a.ms += ms;
    const t = Math.min(1, a.ms / ANIMATION_MS);
    if (t === 1) return this.#finishAnimation(a.result);
    this.#objects?.r.set(a.along(t * t * (3 - 2 * t)));
    this.stage?.render();
  }

  /** Off-screen, a sweep in progress ends: the final state is what is drawn when it is back. */
  protected override onScreenChange(onScreen: boolean): void {
    if (!onScreen && this.#animation) this.#finishAnimation(this.#animation.result);
    super.onScreenChange(onScreen);
  }

  #finishAnimation(result: V3): void {
    this.#animation = undefined;
    this.frames.wanted = false;
    this.#objects?.r.set(result);
    this.stage?.render();
  }
}

// The reflected properties (axis, angle, vector: as written; notation, precision: their
// values), defined by the base from the declarations; this merges their types into the class.
export interface QuatlabRotation extends Reflected<typeof ROTATION_ATTRIBUTES> {}
