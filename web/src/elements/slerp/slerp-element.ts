import * as THREE from 'three';
import { QuatError, Quaternion, type SlerpTrace, interpolateInto, nlerp, slerp, toDegrees, traceSlerp } from '../../index.js';
import { AnimatedElement } from '../shared/animated-element.js';
import { SLERP_ATTRIBUTES, type SlerpAttribute } from './attributes.js';
import { messageOf } from '../shared/quatlab-element.js';
import { describeView, prefersReducedMotion } from '../shared/scene.js';
import { Numbers, shortest, vectorText } from '../../core/format.js';
import { formulaHtml, uText } from './formula.js';
import { turnWords } from '../shared/angles.js';
import { type SlerpProbes, SlerpLabels } from './labels.js';
import { defineProbes, testHook } from '../shared/test-hook.js';
import { AnglePlot, type Samples, differenceWords, differences, extremes } from './plot.js';
import { type Drag, EndDrag } from './drag.js';
import { type SlerpScene, buildSlerpScene, drawPath, slerpColors } from './scene.js';
import { dotSignWords, normalizedWords } from './words.js';
import { slerpCss } from './styles.js';
import { TEMPLATE } from './template.js';

/** Detail of the `quatlab-change` event. */
export interface SlerpChangeDetail {
  u: number;
  /** The orientation shown, slerp(from, to, u). */
  current: Quaternion;
  from: Quaternion;
  to: Quaternion;
  path: 'shortest' | 'long';
  compare: boolean;
}

/** The value attributes what is shown is computed from (a refused one hides it: shared/refusals.ts). */
const NEEDED = ['from', 'to', 'u'] as const;

const PLOT_SAMPLES = 81;
const FORMULA_MS = 100; // the KaTeX panel is redrawn at most this often while playing
// The embed iframe's height: the widget stacked at 400–700 px wide (measured), with and
// without compare mode's plot (with its difference panel and words: up to 1570 px at 700 px wide).
const EMBED_HEIGHT = { plain: 1050, compare: 1600 };

/**
 * `<quatlab-slerp>`: spherical linear interpolation between two orientations, animated in a
 * 3D view, with the formula's values live (all from the core's `traceSlerp`).
 *
 * Orientations (`from`, `to`) are written as
 * - a quaternion, `"w x y z"` (display order; `"0.7071 0 0.7071 0"`), `"w + xi + yj + zk"`
 *   or `"(s, [x, y, z])"`: it need not be unit (it is normalized, and a note says so);
 * - axis and angle: `"axis 0 0 1 angle 90deg"` (an angle without a unit is in radians);
 * - Euler angles: `"euler 90deg 0 45deg"`, optionally followed by the order (`XYZ` default,
 *   … `ZYZ`) and `intrinsic` (default, as three.js) or `extrinsic`; no spaces inside an angle.
 *
 * @event quatlab-change - on user changes only (slider, path and compare toggles, dragging an
 *   end orientation); not for programmatic changes or animation frames. Detail
 *   `{ u, current, from, to, path, compare }`.
 *
 * @csspart layout - the grid of the whole widget.
 * @csspart controls - the row with the play button, the u slider and its value.
 * @csspart play-button - "▶ Play" / "❚❚ Pause" (`aria-pressed` says which).
 * @csspart slider - the range input for u.
 * @csspart options - the form with loop, speed, shortest path, compare and what dragging turns.
 * @csspart dot-sign - q₁·q₂ and its sign, next to the shortest-path box it decides about.
 * @csspart note - what was done to the inputs (normalized, autoplay off for reduced motion).
 * @csspart view - the figure holding the 3D view and its legend.
 * @csspart canvas - the 3D view.
 * @csspart legend - the colour key of the 3D view.
 * @csspart plot - the plot of compare mode: the angle turned against u, and nlerp − slerp below it.
 * @csspart plot-difference - the difference nlerp − slerp in words (how far behind and ahead, and where).
 * @csspart formula - the slerp formula with the current values.
 * @csspart share - the "Copy link" / "Copy embed code" buttons (at the end of the options row): the
 *   link opens embed.html with the current state (ends, u, path, compare, duration, loop, autoplay).
 * @cssproperty --quatlab-body-color - the body, and its ghosts at q₁ and q₂.
 * @cssproperty --quatlab-arc-color - slerp: the path of the x axis tip and its plot line.
 * @cssproperty --quatlab-nlerp-color - nlerp in compare mode, and a negative q₁·q₂.
 * @cssproperty --quatlab-axis-color - the dashed axis n that the body turns about from q₁ to q₂.
 * @cssproperty --quatlab-x-color - the body's x axis.
 * @cssproperty --quatlab-y-color - the body's y axis.
 * @cssproperty --quatlab-z-color - the body's z axis.
 */
export class QuatlabSlerp extends AnimatedElement<{ 'quatlab-change': SlerpChangeDetail }, typeof SLERP_ATTRIBUTES> {
  static override readonly attributes = SLERP_ATTRIBUTES;

  readonly #form: HTMLFormElement;
  readonly #note: HTMLElement;
  readonly #formula: HTMLElement;
  readonly #plotFigure: HTMLElement;
  readonly #plot = new AnglePlot();
  readonly #labels: SlerpLabels;
  #scene: SlerpScene | undefined;

  // The last good state; bad input never replaces it.
  readonly #ends = { from: Quaternion.identity(), to: Quaternion.identity() };
  #u = 0;
  // The interpolation options, one object for the life of the element: a frame allocates nothing.
  readonly #path = { shortest: true };
  #compare = false;
  #durationMs = SLERP_ATTRIBUTES.duration.default;
  #direction = 1;
  #speed = 1;
  #trace: SlerpTrace | undefined;
  readonly #drag: EndDrag;
  #formulaAt = 0;
  #formulaStale = false;
  // The attribute text each end was last read from (null: the default), or undefined once a
  // drag has turned it, so that Copy link keeps the author's notation where it still holds.
  readonly #endText: Record<'from' | 'to', string | null | undefined> = { from: null, to: null };
  #durationText: string | null = null; // likewise: the last duration attribute that read
  // The current orientations (w, x, y, z) of slerp and nlerp, written each frame without allocating.
  readonly #current = new Float64Array([1, 0, 0, 0]);
  readonly #nlerpCurrent = new Float64Array(4);

  constructor() {
    super(TEMPLATE, slerpCss());
    this.#form = this.$('form');
    this.#note = this.$('p.note');
    this.#formula = this.$('.formula');
    this.#plotFigure = this.$('.plot');
    this.#plotFigure.prepend(this.#plot.svg);
    this.#form.addEventListener('change', this.#onOption);
    this.#form.addEventListener('submit', (e) => e.preventDefault());
    this.#labels = new SlerpLabels(this.canvas, () => this.#scene, () => this.stage?.camera);
    this.#drag = new EndDrag(this.canvas, this.root, () => this.stage?.camera, (end, axis, angle) => this.#turnEnd(end, axis, angle));
    this.#form.append(this.shareControls(() => ({ attributes: this.#shareAttributes(), height: EMBED_HEIGHT[this.#compare ? 'compare' : 'plain'] })));
  }

  /** The current state, user changes included, as the attributes it is shared as (the others as written). */
  #shareAttributes(): Partial<Record<SlerpAttribute, string | null>> {
    // Before the core has loaded nothing has been read or changed: the attributes are the state.
    if (!this.ready) return {};
    // String(x) is the shortest text that reads back as the same double: the copy shows the same q(u).
    const end = (name: 'from' | 'to', q: Quaternion) => {
      const text = this.#endText[name];
      return text !== undefined ? text : `${q.w} ${q.x} ${q.y} ${q.z}`;
    };
    return {
      from: end('from', this.#ends.from),
      to: end('to', this.#ends.to),
      u: String(this.#u),
      path: this.#path.shortest ? null : 'long',
      compare: this.#compare ? 'nlerp' : null,
      duration: this.#durationText,
      loop: this.#loopOn() ? '' : null,
      autoplay: this.hasAttribute('autoplay') ? '' : null,
    };
  }

  /** An attribute read: its value goes into the state (which the user's changes edit too). */
  protected override attributeAccepted(name: SlerpAttribute): void {
    super.attributeAccepted(name);
    const text = this.getAttribute(name);
    if (name === 'from' || name === 'to') {
      this.#ends[name] = this.attr(name);
      this.#endText[name] = text;
    } else if (name === 'u') this.#u = this.attr('u');
    else if (name === 'duration') {
      this.#durationMs = this.attr('duration');
      this.#durationText = text;
    } else if (name === 'path') this.#field('shortest').checked = this.#path.shortest = this.attr('path') === 'shortest';
    else if (name === 'compare') this.#field('compare').checked = this.#compare = this.attr('compare');
    else if (name === 'loop') this.#field('loop').checked = this.attr('loop');
  }

  protected setUp(): void {
    this.#setupStage();
    this.#rebuild();
    if (this.hasAttribute('autoplay')) {
      if (prefersReducedMotion()) this.#setNote('reduced-motion', 'Autoplay is off because your system asks for reduced motion; press Play to run the animation.');
      else this.play();
    }
  }

  protected override tearDown(): void {
    this.#scene = undefined;
  }

  protected attributeChanged(name: SlerpAttribute): void {
    if (name === 'autoplay') return;
    if (name === 'u') this.#show(true);
    else this.#rebuild();
  }

  // ---- public API ----

  /** The interpolation parameter in [0, 1] (setting it moves the body; no event). */
  get u(): number {
    return this.#u;
  }

  set u(value: number) {
    if (!(typeof value === 'number' && value >= 0 && value <= 1)) {
      throw new QuatError('OUT_OF_RANGE', `u must be a number in the closed interval [0, 1], got ${String(value)}`);
    }
    this.#u = value;
    this.#show(true);
  }

  /** The orientation shown, slerp(from, to, u), as a `Quaternion` (read-only; read from the drawn body when there is one). */
  get current(): Quaternion {
    const q = this.#scene?.body.object.quaternion;
    if (q) return Quaternion.fromWXYZ(q.w, q.x, q.y, q.z);
    const c = this.#current;
    return Quaternion.fromWXYZ(c[0], c[1], c[2], c[3]);
  }

  /**
   * The core's trace of slerp at the current state (undefined until the core is loaded, and
   * while `from`, `to` or `u` is refused with no good value from the page before it).
   */
  get trace(): SlerpTrace | undefined {
    if (!this.refusals.shown) return undefined;
    if (this.#formulaStale) this.#renderFormula();
    return this.#trace;
  }

  /** The start orientation q₁ as given (a `Quaternion`, not normalized); setting it (a `Quaternion` or text) sets the `from` attribute. */
  get from(): Quaternion {
    return this.#ends.from;
  }

  set from(q: Quaternion | string) {
    this.setAttribute('from', typeof q === 'string' ? q : `${q.w} ${q.x} ${q.y} ${q.z}`);
  }

  /** The end orientation q₂ as given (a `Quaternion`, not normalized); setting it (a `Quaternion` or text) sets the `to` attribute. */
  get to(): Quaternion {
    return this.#ends.to;
  }

  set to(q: Quaternion | string) {
    this.setAttribute('to', typeof q === 'string' ? q : `${q.w} ${q.x} ${q.y} ${q.z}`);
  }

  /** The path taken, `"shortest"` or `"long"` (the shortest-path box included); setting it sets the `path` attribute. */
  get path(): 'shortest' | 'long' {
    return this.#path.shortest ? 'shortest' : 'long';
  }

  set path(v: 'shortest' | 'long') {
    this.setAttribute('path', v);
  }

  /**
   * Starts the animation. At the end, and not looping, it starts again from u = 0; looping,
   * it runs back and forth (from the end: backwards first).
   */
  override play(): void {
    if (!this.frames.wanted && !this.#loopOn() && this.#u >= 1) {
      this.#u = 0;
      this.#direction = 1;
    }
    if (!this.#loopOn()) this.#direction = 1;
    else if (this.#u >= 1) this.#direction = -1; // looping from the end: back first
    else if (this.#u <= 0) this.#direction = 1;
    super.play();
  }

  /** Stops the animation where it is. */
  override pause(): void {
    super.pause();
    if (this.#formulaStale) this.#renderFormula();
  }

  // ---- attributes ----

  #field(name: string): HTMLInputElement {
    return this.#form.elements.namedItem(name) as HTMLInputElement;
  }

  #loopOn(): boolean {
    return this.#field('loop').checked;
  }

  #notes = new Map<string, string>();

  #setNote(key: string, text: string | undefined): void {
    if (text === undefined) this.#notes.delete(key);
    else this.#notes.set(key, text);
    this.#note.textContent = [...this.#notes.values()].join(' ');
  }

  // ---- user input ----

  protected slid(): void {
    this.#u = this.slider.valueAsNumber;
    this.refusals.replace('u');
    this.#show(true);
    this.#changed();
  }

  #onOption = (event: Event) => {
    const target = event.target as HTMLInputElement;
    switch (target.name) {
      case 'shortest':
        this.#path.shortest = target.checked;
        this.#rebuild();
        this.#changed();
        break;
      case 'compare':
        this.#compare = target.checked;
        this.#rebuild();
        this.#changed();
        break;
      case 'speed':
        this.#speed = Number(target.value) || 1;
        break;
      case 'drag':
        this.#drag.mode = target.value as Drag;
        if (this.stage) this.stage.controls.enabled = this.#drag.mode === 'view';
        this.canvas.style.cursor = this.#drag.mode === 'view' ? '' : 'move';
        break;
    }
  };

  /** Turns the dragged end orientation by `angle` about the world `axis` (through the core). */
  #turnEnd(end: 'from' | 'to', axis: THREE.Vector3, angle: number): void {
    const turn = Quaternion.fromAxisAngle([axis.x, axis.y, axis.z], angle);
    if (end === 'from') this.#ends.from = turn.mul(this.#ends.from.normalize());
    else this.#ends.to = turn.mul(this.#ends.to.normalize());
    this.#endText[end] = undefined;
    this.refusals.replace(end);
    this.#rebuild();
    this.#changed();
  }

  #changed(): void {
    this.emit('quatlab-change', { u: this.#u, current: this.current, from: this.#ends.from, to: this.#ends.to, path: this.path, compare: this.#compare });
  }

  // ---- drawing ----

  #setupStage(): void {
    const stage = this.makeStage();
    if (!stage) return;
    const scene = buildSlerpScene(stage.scene, slerpColors(this));
    stage.controls.enabled = this.#drag.mode === 'view';
    stage.camera.position.setLength(4.6); // closer than the default: the body is the subject
    // The labels are laid out on the screen just before each draw (the camera may have moved).
    stage.scene.onBeforeRender = () => this.#labels.layout();
    stage.prepare(); // the shaders compile while the steps are typeset
    this.#scene = scene;
  }

  /** Recomputes what depends on the ends, the path and compare (not on u), then shows u. */
  #rebuild(): void {
    if (!this.ready) return;
    this.refusals.apply(NEEDED);
    const from = this.#ends.from;
    const to = this.#ends.to;
    const options = this.#path;
    let trace: SlerpTrace;
    try {
      trace = traceSlerp(from, to, this.#u, options);
      this.setError('compute', undefined);
    } catch (error) {
      this.setError('compute', messageOf(error));
      return;
    }
    // The dot product's sign, next to the toggle it decides about.
    const dotSign = this.$('.dot-sign');
    dotSign.dataset.sign = trace.equalArcs ? 'zero' : trace.dot < 0 ? 'negative' : 'positive';
    dotSign.textContent = dotSignWords(trace);
    this.#setNote('normalized', normalizedWords(trace, from, to));
    this.$('[data-key="nlerp"]').hidden = !this.#compare;
    this.#plotFigure.hidden = !this.#compare;

    // Samples of u for the plot and the path, through the core.
    const at = (i: number, n: number) => (i === n - 1 ? 1 : i / (n - 1));
    const q1 = Quaternion.fromWXYZ(trace.fromUnit.w, trace.fromUnit.x, trace.fromUnit.y, trace.fromUnit.z);
    const nlerpAt = (u: number): Quaternion | null => {
      try {
        return nlerp(from, to, u, options);
      } catch (error) {
        if (error instanceof QuatError && error.code === 'ZERO_QUATERNION') return null; // the line passes through 0
        throw error;
      }
    };
    // The fixed axis n of the turn q(u) q₁⁻¹ (at u = ½ it is at most a half turn, so defined
    // even on the long way round); none when q₁ and q₂ are the same rotation.
    const half = slerp(from, to, 0.5, options).mul(q1.conjugate()).toAxisAngle();
    this.#pathAxis = half.angle > 1e-9 ? half.axis : undefined;
    let nlerpGap = false;
    if (this.#compare) {
      const slerpAngles = travelled(Array.from({ length: PLOT_SAMPLES }, (_, i) => slerp(from, to, at(i, PLOT_SAMPLES), options)), q1);
      const nlerpAngles = travelled(
        Array.from({ length: PLOT_SAMPLES }, (_, i) => {
          const q = nlerpAt(at(i, PLOT_SAMPLES));
          nlerpGap ||= q === null;
          return q;
        }),
        q1,
      );
      this.#plot.set(slerpAngles, nlerpAngles);
      this.$('.plot-difference').textContent = differenceWords(extremes(differences(slerpAngles, nlerpAngles)));
    }
    nlerpGap ||= this.#compare && nlerpAt(0.5) === null;
    (this.#plotFigure.querySelector('.plot-note') as HTMLElement).textContent = nlerpGap
      ? 'nlerp is undefined at u = ½ here: (1 − u) q₁ + u q₂ = ½ (q₁ − q₁) = 0 has no direction, and the nlerp body jumps from q₁ to −q₁.'
      : '';

    if (this.#scene) this.#labels.pathChanged(drawPath(this.#scene, slerpColors(this).body, trace, (u) => slerp(from, to, u, options), this.#compare ? nlerpAt : () => null, half));
    this.#show(true);
  }

  /** The tests' probes of the labels (not public API: shared/test-hook.ts). @internal */
  [testHook](): SlerpProbes {
    return this.#labels.probes;
  }

  /** Shows u: the body, the nlerp body, the slider, the plot marker; the formula now or soon. */
  #show(formulaNow: boolean): void {
    if (!this.ready) return;
    this.refusals.apply(NEEDED);
    const u = this.#u;
    const c = this.#current;
    try {
      interpolateInto(c, 'slerp', this.#ends.from, this.#ends.to, u, this.#path);
    } catch {
      // c keeps the last orientation shown; the formula, rendered from the trace, says why
    }
    const scene = this.#scene;
    if (scene) {
      scene.body.setQuaternion(c[0], c[1], c[2], c[3]);
      const nb = scene.nlerpBody.object;
      const n = this.#nlerpCurrent;
      try {
        nb.visible = this.#compare && interpolateInto(n, 'nlerp', this.#ends.from, this.#ends.to, u, this.#path) === n;
      } catch {
        nb.visible = false; // the line passes through 0 (q₂ = −q₁ the long way, at u = ½)
      }
      if (nb.visible) scene.nlerpBody.setQuaternion(n[0], n[1], n[2], n[3]);
      this.stage?.render();
    }
    this.slider.valueAsNumber = u;
    if (this.#compare) this.#plot.setU(u);
    this.#formulaStale = true;
    const now = performance.now();
    // While playing, the formula and the u readout are one snapshot, at most every FORMULA_MS,
    // at u on the slider's 0.01 grid: both show the same u, and the formula's values are at it.
    if (formulaNow) this.#renderFormula(u);
    else if (now - this.#formulaAt >= FORMULA_MS) this.#renderFormula(Math.round(u * 100) / 100);
  }

  /**
   * The KaTeX panel from the core's trace at `u` (the current u, or while playing the current
   * u on the 0.01 grid), with the u readout and the view's description at the same u
   * (allocates: at most every FORMULA_MS while playing).
   */
  #renderFormula(u = this.#u): void {
    this.#formulaStale = u !== this.#u; // a snapshot on the grid: `trace` and pause() still give the exact u
    this.#formulaAt = performance.now();
    let trace: SlerpTrace;
    try {
      trace = this.#trace = traceSlerp(this.#ends.from, this.#ends.to, u, this.#path);
    } catch (error) {
      this.setError('compute', messageOf(error));
      return;
    }
    this.#formula.innerHTML = formulaHtml(trace, new Numbers(4, 'hamilton'));
    const shownU = uText(trace.u);
    if (this.sliderValue.value !== shownU) this.sliderValue.value = shownU;
    // The turn from q₁ as slerp travels it (2ω in all, about the path's axis n) and, past a
    // half turn, the same turn the short way (the core's toAxisAngle).
    const q = Quaternion.fromWXYZ(trace.result.w, trace.result.x, trace.result.y, trace.result.z);
    const q1 = Quaternion.fromWXYZ(trace.fromUnit.w, trace.fromUnit.x, trace.fromUnit.y, trace.fromUnit.z);
    const vector = (v: readonly number[]) => vectorText(v, (c) => shortest(c, 3));
    const travelled = this.#pathAxis ? { angle: 2 * trace.omega * trace.u, axis: this.#pathAxis } : undefined;
    const turned = turnWords(q.mul(q1.conjugate()).toAxisAngle(), travelled, vector);
    describeView(this.canvas, `3D view: the body at slerp(q₁, q₂, u) for u = ${shownU}, turned ${turned} from q₁; ghosts at q₁ and q₂, and the path of its x axis tip. Arrow keys turn the view, Space plays.`);
  }

  /** The fixed axis n of the turns q(u) q₁⁻¹ (the core's, at u = ½); none when q₁ and q₂ are the same rotation. */
  #pathAxis: [number, number, number] | undefined;

  /** One animation frame: advance u (back and forth when looping) and show it. */
  protected override tick(ms: number): void {
    let u = this.#u + (this.#direction * this.#speed * ms) / this.#durationMs;
    // Only the end it is moving towards counts (u = 0 at the start of a forward run is not an end).
    if (this.#direction > 0 ? u >= 1 : u <= 0) {
      const end = this.#direction > 0 ? 1 : 0;
      if (this.#loopOn()) {
        u = 2 * end - u; // bounce
        this.#direction = -this.#direction;
      } else {
        u = end;
        this.stopFrames();
      }
    }
    this.#u = Math.min(1, Math.max(0, u));
    this.#show(!this.frames.wanted);
  }
}

// The probes, as the tests read them (el.labelBoxes), through the one test hook: not public API.
// The interface below merges their types into the class (an empty body: only what it extends).
defineProbes<SlerpProbes>(QuatlabSlerp, ['labelBoxes']);
export interface QuatlabSlerp extends SlerpProbes {}

/**
 * The angle the body has turned from q₁ (degrees, 0 to 720° … in practice 0 to 360°) at each
 * orientation of a path that leaves q₁ in one direction: the core's angleTo, which is at most
 * 180°, unfolded past the half turn (past it, the turn is 360° − angleTo, and of the two the
 * one nearer the path's trend is taken). `null` stays `null` (a gap in the path).
 */
function travelled(path: readonly (Quaternion | null)[], q1: Quaternion): Samples {
  const out: (number | null)[] = [];
  let last: number | undefined;
  let step = 0;
  for (const q of path) {
    if (!q) {
      out.push(null);
      continue;
    }
    const a = toDegrees(q1.angleTo(q));
    let t = a;
    if (last !== undefined) {
      const expected = last + step;
      t = Math.abs(360 - a - expected) < Math.abs(a - expected) ? 360 - a : a;
      step = t - last;
    }
    last = t;
    out.push(t);
  }
  return out;
}

/** Reads a duration (the `duration` attribute's reader, kept here under its old name). */
export { duration as parseDuration } from '../shared/attribute-readers.js';
