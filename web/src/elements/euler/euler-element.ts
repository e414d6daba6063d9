import * as THREE from 'three';
import { type EulerFrame, type EulerOrder, QuatError, Quaternion, slerp, toDegrees } from '../../index.js';
import { fixedText } from '../../core/format.js';
import { ViewElement } from '../shared/view-element.js';
import { messageOf } from '../shared/quatlab-element.js';
import { describeView, prefersReducedMotion } from '../shared/scene.js';
import { defineProbes, testHook } from '../shared/test-hook.js';
import { EULER_ATTRIBUTES, EULER_FRAMES, EULER_ORDERS, type EulerAttribute } from './attributes.js';
import { type JumpSamples, LOCK_WINDOW, jumpDemonstration, lockDistance, nearestLock } from './lock.js';
import { drawJumpPlot, jumpWords } from './plot.js';
import {
  type AngleDisplay, type ComponentDisplay, LIBRARY_PRESETS, type LibraryPreset, angleText, axisAngleText, librarySentences, lockWords,
  matrixRows, quaternionText, readingsText, viewWords,
} from './readouts.js';
import { type GimbalScene, buildGimbal, layOut, pose, ringAt } from './scene.js';
import { type EulerSnippets, SNIPPET_LIBRARIES, eulerSnippets } from './snippets.js';
import { eulerCss } from './styles.js';

type V3 = [number, number, number];
export type { EulerSnippets } from './snippets.js';

/** Detail of the `quatlab-change` event. */
export interface EulerChangeDetail {
  order: EulerOrder;
  frame: EulerFrame;
  /** Radians, in the order of the sequence. */
  angles: [number, number, number];
  quaternion: Quaternion;
  locked: boolean;
}

/** The probes the tests read (not public API: shared/test-hook.ts). */
export interface EulerProbes {
  /** The samples of the jump demonstration now plotted. */
  readonly jumpSamples: JumpSamples | undefined;
}

const SNIPPET_NAMES = { three: 'three.js', glMatrix: 'gl-matrix', glam: 'glam (Rust)', scipy: 'SciPy (Python)' };
/** Degrees per pixel of a drag along a ring. */
const DRAG_DEGREES_PER_PIXEL = 0.5;
const TURN_MS = 3000;
/** The attributes the view, the readouts and the snippets are computed from (a refused one hides them: shared/refusals.ts). */
const SHOWN_FROM: readonly EulerAttribute[] = ['order', 'frame', 'angles', 'quaternion'];

const option = (value: string, text = value) => `<option value="${value}">${text}</option>`;
const TEMPLATE = `
<div class="layout" part="layout">
  <div class="controls" part="controls">
    <label>order <select class="order" aria-label="axis sequence">${EULER_ORDERS.map((o) => option(o)).join('')}</select></label>
    <label>frame <select class="frame" aria-label="frame">${EULER_FRAMES.map((f) => option(f)).join('')}</select></label>
    <label>angles in <select class="unit" aria-label="angle unit">${option('deg', 'degrees')}${option('rad', 'radians')}</select></label>
  </div>
  <p class="alert" role="alert" part="alert"></p>
  <p class="refused" hidden></p>
  <p class="lock-note" part="lock-note" role="status" hidden></p>
  <figure class="view" part="view">
    <canvas tabindex="0" part="canvas" role="img"></canvas>
    <p class="no-webgl" hidden>The 3D view needs WebGL, which this browser does not offer. The readouts give the same values.</p>
    <figcaption class="hint">Drag a ring to turn its angle (drag elsewhere to orbit), or use its slider. On the focused view, 1, 2, 3 pick the outer, middle, inner ring, ← → turn it (Shift: 10°), Esc lets go (then the arrows orbit). <span class="ring-status" role="status"></span></figcaption>
  </figure>
  <div class="side">
    <div class="angles" part="inputs">${[0, 1, 2].map((k) => `
      <label for="angle${k}"></label><input type="range" id="angle${k}" min="-180" max="180" step="0.5" data-angle="${k}" /><output for="angle${k}"></output>`).join('')}
    </div>
    <section class="readouts" part="readouts" aria-label="readouts">
      <div class="row"><span>q</span><output class="q"></output>
        <label class="muted">show <select class="components" aria-label="component order">${option('wxyz', 'w x y z')}${option('xyzw', 'x y z w')}</select></label>
        <label class="muted">as in <select class="preset" aria-label="library">${option('', '…')}${Object.entries(LIBRARY_PRESETS).map(([k, p]) => option(k, p.name)).join('')}</select></label>
      </div>
      <p class="preset-words muted"></p>
      <div class="row"><span>matrix</span><table class="matrix"><tbody></tbody></table></div>
      <p>axis–angle: <output class="axis-angle"></output></p>
      <p class="readings"></p>
      <ul class="libraries"></ul>
    </section>
  </div>
  <section class="demo" part="demonstration" aria-label="gimbal lock demonstration">
    <h3>Gimbal lock: the jump</h3>
    <div class="buttons"><button type="button" class="to-lock">Go to gimbal lock</button><button type="button" class="turn">Turn ±10° about the lost axis</button></div>
    <svg class="plot" role="img" part="plot"></svg>
    <p class="jump-words muted"></p>
  </section>
  <section class="snippets" part="snippets" aria-label="copy as code">
    <h3>Copy as code</h3>${SNIPPET_LIBRARIES.map((lib) => `
    <div class="snippet"><div class="head"><strong>${SNIPPET_NAMES[lib]}</strong><button type="button" data-copy="${lib}">Copy</button><span class="copied muted" role="status"></span></div><pre><code data-snippet="${lib}"></code></pre></div>`).join('')}
  </section>
</div>`;

/**
 * `<quatlab-euler>`: Euler angles as three nested gimbal rings, each turning about its own axis
 * in the order of the sequence, with the body inside; gimbal lock, shown and explained; q,
 * the matrix and axis–angle; both readings of the same letters; and the same rotation as code
 * for three.js, gl-matrix, glam and SciPy (each snippet is run by a test).
 *
 * Changing the order or the frame keeps the rotation and reads its angles back in the new
 * sequence (the angles change, the body does not).
 *
 * @event quatlab-change - on user changes only (a ring, a slider, the order, the frame, the demonstration); detail `{ order, frame, angles, quaternion, locked }`.
 *
 * @csspart layout - the grid of the whole widget.
 * @csspart controls - the order, frame and unit choices and the share buttons.
 * @csspart lock-note - the note shown at gimbal lock.
 * @csspart view - the figure with the 3D view.
 * @csspart canvas - the 3D view of the rings and the body.
 * @csspart inputs - the three angle sliders.
 * @csspart readouts - q, the matrix, axis–angle, the two readings and the libraries' sentences.
 * @csspart demonstration - the jump demonstration and its plot.
 * @csspart plot - the plot of the angles and of q along the turn through the lock.
 * @csspart snippets - the code to copy.
 *
 * @cssproperty --quatlab-body-color - the body.
 * @cssproperty --quatlab-lock-color - the lock note's bar and the lock line of the plot.
 * @cssproperty --quatlab-x-color - the x axis, its ring and its curves (likewise --quatlab-y-color, --quatlab-z-color).
 * @cssproperty --quatlab-axis-color - the rings before they are coloured.
 */
export class QuatlabEuler extends ViewElement<{ 'quatlab-change': EulerChangeDetail }, typeof EULER_ATTRIBUTES> {
  static override readonly attributes = EULER_ATTRIBUTES;

  #order: EulerOrder = 'XYZ';
  #frame: EulerFrame = 'intrinsic';
  #angles: V3 = [0, 0, 0];
  #q = Quaternion.identity();
  #unit: AngleDisplay = 'deg';
  #components: ComponentDisplay = 'wxyz';
  #gimbal: GimbalScene | undefined;
  #samples: JumpSamples | undefined;
  /** The turn through the lock being played: its ends and how far along. */
  #turn: { from: Quaternion; to: Quaternion; u: number } | undefined;
  #drag: { ring: number; x: number } | undefined;
  /** The ring the arrow keys turn (picked with 1, 2, 3 or a press on it), if any. */
  #ring: number | undefined;
  readonly #canvas: HTMLCanvasElement;
  readonly #sliders: HTMLInputElement[];

  constructor() {
    super(TEMPLATE, eulerCss());
    this.#canvas = this.$<HTMLCanvasElement>('canvas');
    this.#sliders = [...this.root.querySelectorAll<HTMLInputElement>('input[data-angle]')];
    this.$('.controls').append(this.shareControls(() => ({ attributes: this.#shareAttributes(), height: 1200 })));
    this.#listen();
  }

  // ---- attributes (declared in attributes.ts; the base reads them) ----

  protected setUp(): void {
    this.#makeGimbal();
    this.#show();
  }

  protected attributeChanged(): void {
    this.#show();
  }

  /** An attribute read: its value goes into the state (which the user edits too). */
  protected override attributeAccepted(name: EulerAttribute): void {
    super.attributeAccepted(name);
    if (name === 'order') this.#setSequence(this.attr('order'), this.#frame);
    else if (name === 'frame') this.#setSequence(this.#order, this.attr('frame'));
    else if (name === 'angles') this.#setAngles(this.attr('angles'));
    else if (name === 'quaternion') {
      const q = this.attr('quaternion'); // absent: the angles decide
      if (q) this.#setQuaternion(q);
    }
  }

  /** The current state (user edits included), as the attributes it is shared as. */
  #shareAttributes(): Partial<Record<EulerAttribute, string | null>> {
    return { order: this.#order, frame: this.#frame, angles: this.#angles.map((a) => `${Number(toDegrees(a).toFixed(6))}deg`).join(' '), quaternion: null };
  }

  // ---- public API ----

  /** The axis sequence now (the user's choice included); setting it sets the `order` attribute (the rotation stays, its angles are read back). */
  get order(): EulerOrder {
    return this.#order;
  }

  set order(order: EulerOrder) {
    this.setAttribute('order', order);
  }

  /** `intrinsic` or `extrinsic` now (the user's choice included); setting it sets the `frame` attribute (the rotation stays). */
  get frame(): EulerFrame {
    return this.#frame;
  }

  set frame(frame: EulerFrame) {
    this.setAttribute('frame', frame);
  }

  /** The three angles, radians, in the order of the sequence (a copy); setting them turns the rings (no event). */
  get angles(): [number, number, number] {
    return [...this.#angles];
  }

  set angles(angles: readonly number[]) {
    if (!Array.isArray(angles) || angles.length !== 3 || !angles.every((a) => typeof a === 'number' && Number.isFinite(a))) {
      throw new QuatError('INVALID_ARGUMENT', 'angles must be an array of three finite numbers (radians, in the order of the sequence)');
    }
    for (const a of angles) toDegrees(a); // NOT_FINITE past ~3e306 rad, before anything changes: the sliders show degrees
    this.#setAngles([angles[0], angles[1], angles[2]]);
    this.#show();
  }

  /** The orientation (unit); setting it reads the angles back in the order and frame (no event). */
  get quaternion(): Quaternion {
    return this.#q;
  }

  set quaternion(q: Quaternion) {
    if (!(q instanceof Quaternion)) throw new QuatError('INVALID_ARGUMENT', 'quaternion must be a Quaternion');
    this.#setQuaternion(q.normalize());
    this.#show();
  }

  /** Whether the middle angle is within 1° of gimbal lock (±90° Tait–Bryan, 0° or 180° proper Euler), read-only. */
  get locked(): boolean {
    return lockDistance(this.#q, this.#order, this.#frame) <= LOCK_WINDOW;
  }

  /** `{ three, glMatrix, glam, scipy }`: code that builds this rotation in each library, ending with the quaternion in `q`, read-only; undefined until the core has loaded, or while a refused attribute shows nothing. */
  get snippets(): EulerSnippets | undefined {
    if (!this.ready || !this.refusals.shown) return undefined;
    return eulerSnippets(this.#order, this.#frame, this.#angles);
  }

  /** The tests' probes (not public API). @internal */
  [testHook](): EulerProbes {
    const element = this;
    return { get jumpSamples() { return element.#samples; } };
  }

  // ---- state ----

  #setAngles(angles: V3): void {
    this.#q = Quaternion.fromEuler(angles, this.#order, this.#frame); // throws NOT_FINITE before anything changes
    this.#angles = angles;
  }

  #setQuaternion(q: Quaternion): void {
    this.#angles = q.toEuler(this.#order, this.#frame);
    this.#q = q;
  }

  /** A new order or frame: the same rotation, its angles read back in the new sequence (at set-up the angles are read after it). */
  #setSequence(order: EulerOrder, frame: EulerFrame): void {
    if (order === this.#order && frame === this.#frame) return; // the same sequence: the angles as they are
    this.#order = order;
    this.#frame = frame;
    this.#angles = this.#q.toEuler(order, frame);
  }

  #changed(): void {
    this.#show();
    this.emit('quatlab-change', { order: this.#order, frame: this.#frame, angles: this.angles, quaternion: this.#q, locked: this.locked });
  }

  // ---- user input ----

  #listen(): void {
    const select = (cls: string) => this.$<HTMLSelectElement>(`select.${cls}`);
    select('order').addEventListener('change', (e) => this.#userSequence((e.target as HTMLSelectElement).value as EulerOrder, this.#frame));
    select('frame').addEventListener('change', (e) => this.#userSequence(this.#order, (e.target as HTMLSelectElement).value as EulerFrame));
    select('unit').addEventListener('change', (e) => ((this.#unit = (e.target as HTMLSelectElement).value as AngleDisplay), this.#show()));
    select('components').addEventListener('change', (e) => ((this.#components = (e.target as HTMLSelectElement).value as ComponentDisplay), this.#show()));
    select('preset').addEventListener('change', (e) => {
      const preset = LIBRARY_PRESETS[(e.target as HTMLSelectElement).value as LibraryPreset];
      if (preset) this.#components = preset.order;
      this.#show();
    });
    for (const slider of this.#sliders) {
      slider.addEventListener('input', () => {
        const k = Number(slider.dataset.angle);
        const angles = [...this.#angles] as V3;
        angles[k] = (slider.valueAsNumber * Math.PI) / 180;
        this.#user(() => this.#setAngles(angles), 'angles');
      });
    }
    this.$('.to-lock').addEventListener('click', () => {
      const [a, b, c] = this.#angles;
      this.#user(() => this.#setAngles([a, nearestLock(this.#order, b), c]), 'angles');
    });
    this.$('.turn').addEventListener('click', () => this.#playTurn());
    this.root.addEventListener('click', (e) => {
      const lib = (e.target as HTMLElement).dataset?.copy as keyof EulerSnippets | undefined;
      if (lib) void this.#copy(lib, e.target as HTMLElement);
    });
    // Capture: decided before the orbit controls see the press (a press on a ring turns it, not the camera).
    this.#canvas.addEventListener('pointerdown', (e) => this.#pointerDown(e), { capture: true });
    this.#canvas.addEventListener('pointermove', (e) => this.#pointerMove(e));
    const end = () => {
      if (this.#drag && this.stage) this.stage.controls.enabled = true;
      this.#drag = undefined;
    };
    this.#canvas.addEventListener('pointerup', end);
    // Capture on the shadow root: before the stage's own arrow keys (which orbit the camera).
    this.root.addEventListener('keydown', (e) => this.#key(e as KeyboardEvent), { capture: true });
    this.#canvas.addEventListener('pointercancel', end);
  }

  /** A user's change of the angles: the refused attribute no longer decides, and the change is told. */
  #user(change: () => void, attribute: string): void {
    try {
      change();
      this.refusals.replace(attribute);
      this.setError('compute', undefined);
    } catch (error) {
      this.setError('compute', messageOf(error));
    }
    this.#changed();
  }

  #userSequence(order: EulerOrder, frame: EulerFrame): void {
    this.#setSequence(order, frame);
    this.#changed();
  }

  #pointerDown(event: PointerEvent): void {
    const stage = this.stage;
    const gimbal = this.#gimbal;
    if (!stage || !gimbal) return;
    const r = this.#canvas.getBoundingClientRect();
    const pointer = new THREE.Vector2(((event.clientX - r.left) / r.width) * 2 - 1, -((event.clientY - r.top) / r.height) * 2 + 1);
    const raycaster = new THREE.Raycaster();
    raycaster.setFromCamera(pointer, stage.camera);
    const ring = ringAt(gimbal, raycaster);
    if (ring === undefined) return;
    stage.controls.enabled = false; // this press turns the ring; the camera stays
    this.#drag = { ring, x: event.clientX };
    this.#pick(ring);
    this.#canvas.setPointerCapture?.(event.pointerId);
  }

  #pointerMove(event: PointerEvent): void {
    const drag = this.#drag;
    if (!drag) return;
    const delta = ((event.clientX - drag.x) * DRAG_DEGREES_PER_PIXEL * Math.PI) / 180;
    drag.x = event.clientX;
    this.#turnRing(drag.ring, delta);
  }

  /** Turns ring `ring` (0 outer … 2 inner) by `delta` radians. */
  #turnRing(ring: number, delta: number): void {
    // The rings are the intrinsic reading: an extrinsic sequence's first angle is the inner ring's.
    const k = this.#frame === 'intrinsic' ? ring : 2 - ring;
    const angles = [...this.#angles] as V3;
    angles[k] += delta;
    this.#user(() => this.#setAngles(angles), 'angles');
  }

  #pick(ring: number | undefined): void {
    this.#ring = ring;
    const names = ['outer', 'middle', 'inner'];
    this.$('.ring-status').textContent = ring === undefined ? '' : `The ${names[ring]} ring is picked: ← → turn it.`;
  }

  /** 1, 2, 3 pick a ring, ← → turn it, Esc lets go (the stage's arrow keys orbit again). */
  #key(event: KeyboardEvent): void {
    if (event.target !== this.#canvas) return;
    if (event.key === '1' || event.key === '2' || event.key === '3') return this.#pick(Number(event.key) - 1);
    if (event.key === 'Escape') return this.#pick(undefined);
    if (this.#ring === undefined || (event.key !== 'ArrowLeft' && event.key !== 'ArrowRight')) return;
    event.preventDefault();
    event.stopPropagation(); // the camera stays
    const step = ((event.shiftKey ? 10 : 1) * Math.PI) / 180;
    this.#turnRing(this.#ring, event.key === 'ArrowRight' ? step : -step);
  }

  async #copy(lib: keyof EulerSnippets, button: HTMLElement): Promise<void> {
    const status = button.parentElement!.querySelector('.copied')!;
    try {
      await navigator.clipboard.writeText(this.snippets?.[lib] ?? '');
      status.textContent = 'Copied.';
    } catch {
      const code = this.$(`code[data-snippet="${lib}"]`);
      getSelection()?.selectAllChildren(code);
      status.textContent = 'The clipboard is not available here: the code is selected, copy it with Ctrl+C.';
    }
  }

  /** Plays the turn through the lock (under reduced motion: shows its end at once). */
  #playTurn(): void {
    const demo = jumpDemonstration(this.#order, this.#frame, this.#angles);
    this.#turn = { from: demo.from, to: demo.to, u: 0 };
    if (prefersReducedMotion()) {
      this.#turn.u = 1;
      this.#stepTurn(0);
      this.$('.jump-words').textContent += ' (Reduced motion: the turn is shown at its end, not played.)';
      return;
    }
    this.frames.wanted = true;
  }

  protected override tick(ms: number): void {
    this.#stepTurn(ms);
  }

  #stepTurn(ms: number): void {
    const turn = this.#turn;
    if (!turn) return void (this.frames.wanted = false);
    turn.u = Math.min(1, turn.u + ms / TURN_MS);
    const q = slerp(turn.from, turn.to, turn.u);
    this.#user(() => this.#setQuaternion(q), 'angles');
    if (turn.u >= 1) {
      this.#turn = undefined;
      this.frames.wanted = false;
    }
  }

  // ---- drawing ----

  #makeGimbal(): void {
    const stage = this.makeStage();
    if (!stage) return;
    this.#gimbal = buildGimbal(this);
    stage.scene.add(this.#gimbal.root);
    stage.camera.position.set(4.6, 3.4, 2.8);
    stage.controls.update();
  }

  protected override tearDown(): void {
    this.frames.wanted = false;
    this.#gimbal = undefined;
    this.#turn = undefined;
  }

  /** Shows the state: the rings, the sliders, the readouts, the lock note, the plot, the snippets. */
  #show(): void {
    if (!this.ready) return;
    if (!this.refusals.apply(SHOWN_FROM)) return;
    const [order, frame, angles, q, locked, unit] = [this.#order, this.#frame, this.#angles, this.#q, this.locked, this.#unit];
    this.$<HTMLSelectElement>('select.order').value = order;
    this.$<HTMLSelectElement>('select.frame').value = frame;
    if (this.#gimbal) {
      layOut(this.#gimbal, this, order, frame);
      pose(this.#gimbal, order, frame, angles, locked);
      this.stage?.render();
    }
    this.#sliders.forEach((slider, k) => {
      const degrees = toDegrees(angles[k]);
      slider.valueAsNumber = Math.atan2(Math.sin(angles[k]), Math.cos(angles[k])) * (180 / Math.PI);
      const label = this.$(`label[for="angle${k}"]`);
      label.textContent = frame === 'intrinsic' ? `${order[k].toLowerCase()}${['', '′', '″'][k]}` : order[k];
      slider.setAttribute('aria-label', `angle ${k + 1} of ${frame} ${order}, about ${label.textContent}, in degrees`);
      (slider.nextElementSibling as HTMLOutputElement).value = unit === 'deg' ? `${Number(degrees.toFixed(1))}°` : angleText(angles[k], 'rad');
    });
    this.#showReadouts(q, order, frame, angles, unit);
    const note = this.$('.lock-note');
    note.hidden = !locked;
    note.textContent = locked ? lockWords(order, frame) : '';
    this.#samples = jumpDemonstration(order, frame, angles);
    const svg = this.$<SVGSVGElement>('svg.plot');
    drawJumpPlot(svg, this.#samples, [...order]);
    const words = jumpWords(this.#samples);
    svg.setAttribute('aria-label', words);
    this.$('.jump-words').textContent = words;
    const snippets = eulerSnippets(order, frame, angles);
    for (const lib of SNIPPET_LIBRARIES) this.$(`code[data-snippet="${lib}"]`).textContent = snippets[lib];
    describeView(this.#canvas, viewWords(order, frame, angles, q, locked));
  }

  #showReadouts(q: Quaternion, order: EulerOrder, frame: EulerFrame, angles: V3, unit: AngleDisplay): void {
    this.$<HTMLSelectElement>('select.components').value = this.#components;
    this.$<HTMLOutputElement>('output.q').value = quaternionText(q, this.#components);
    const preset = LIBRARY_PRESETS[this.$<HTMLSelectElement>('select.preset').value as LibraryPreset];
    this.$('.preset-words').textContent = preset?.words ?? '';
    const body = this.$('.matrix tbody');
    body.replaceChildren(...matrixRows(q).map((row) => {
      const tr = document.createElement('tr');
      for (const v of row) tr.append(Object.assign(document.createElement('td'), { textContent: fixedText(Math.abs(v) < 5e-5 ? 0 : v, 4) }));
      return tr;
    }));
    this.$<HTMLOutputElement>('output.axis-angle').value = axisAngleText(q, unit);
    this.$('.readings').textContent = `The same rotation: ${readingsText(order, frame, angles, unit)}.`;
    this.$('.libraries').replaceChildren(...librarySentences(order, frame).map((s) => Object.assign(document.createElement('li'), { textContent: s })));
  }
}

defineProbes<EulerProbes>(QuatlabEuler, ['jumpSamples']);
export interface QuatlabEuler extends EulerProbes {}
