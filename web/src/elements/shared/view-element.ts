// The base of the elements with a 3D view (rotation, slerp, hypersphere): the stage on the
// template's canvas, and the frame loop that draws only while the element is on screen in a
// visible tab (the off-screen stop). Elements with no view (the exercise) build on
// QuatlabElement alone and watch no viewport.
import { FrameLoop } from './frame-loop.js';
import type { Declarations } from './declared-attributes.js';
import { QuatlabElement } from './quatlab-element.js';
import { Refusals } from './refusals.js';
import { webglAvailable } from './renderer.js';
import { Stage } from './scene.js';

/**
 * An element with a 3D view. Its template holds a `canvas`, a `.no-webgl` note, a `.layout`
 * root and a `.refused` note besides the base's `[role="alert"]`; {@link makeStage} (in the
 * element's set-up) builds the stage, the disconnect disposes it.
 */
export abstract class ViewElement<Events extends Record<string, unknown> = Record<string, never>, A extends Declarations = Declarations> extends QuatlabElement<Events, A> {
  /** The 3D view, while connected (none without WebGL). */
  protected stage: Stage | undefined;
  /** Animation frames, drawn only while wanted, on screen and in a visible tab; calls {@link tick}. */
  protected readonly frames: FrameLoop;
  /** The attributes refused with no good value before them: what is derived from them is not shown (refusals.ts). */
  protected readonly refusals: Refusals;

  constructor(template: string, sheet: CSSStyleSheet) {
    super(template, sheet);
    this.frames = new FrameLoop(this, (ms) => this.tick(ms), (onScreen) => this.onScreenChange(onScreen));
    this.refusals = new Refusals(this.$('.layout'), this.$('.refused'));
  }

  protected override attributeAccepted(name: string): void {
    this.refusals.accept(name);
  }

  protected override attributeRefused(name: string): void {
    this.refusals.refuse(name);
  }

  override connectedCallback(): void {
    this.frames.connect();
    super.connectedCallback();
    // The shared WebGL context is made now, while the core's .wasm compiles (off the main
    // thread), rather than after it, in the set-up.
    webglAvailable();
  }

  override disconnectedCallback(): void {
    this.frames.disconnect();
    this.stage?.dispose();
    this.stage = undefined;
    super.disconnectedCallback();
  }

  /** One animation frame, `ms` after the last one. */
  protected tick(_ms: number): void {}

  /** The host entered or left the viewport: the stage draws only while on screen. */
  protected onScreenChange(onScreen: boolean): void {
    if (!this.stage) return;
    this.stage.visible = onScreen;
    if (onScreen) this.stage.render();
  }

  /** Whether the host is in the viewport now (before the first report of the frame loop too). */
  protected isOnScreen(): boolean {
    const r = this.getBoundingClientRect();
    return this.frames.onScreen || (r.bottom > 0 && r.top < innerHeight && r.width > 0);
  }

  /** Makes the 3D view on the template's canvas, or shows the no-WebGL note instead. */
  protected makeStage(): Stage | undefined {
    const canvas = this.$<HTMLCanvasElement>('canvas');
    if (!webglAvailable()) {
      this.$('.no-webgl').hidden = false;
      canvas.hidden = true;
      return undefined;
    }
    this.stage = new Stage(canvas);
    this.stage.visible = this.isOnScreen();
    return this.stage;
  }
}
