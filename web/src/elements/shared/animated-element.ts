// What the elements that play an animation (slerp, hypersphere) share: the Play/Pause
// button and Space on a 3D view, the slider of how far along it is, the `playing` and
// `animating` properties.
import type { Declarations } from './declared-attributes.js';
import { ViewElement } from './view-element.js';

/**
 * An element with a 3D view and an animation started by the template's `.play` button and
 * positioned by its one range input.
 */
export abstract class AnimatedElement<Events extends Record<string, unknown> = Record<string, never>, A extends Declarations = Declarations> extends ViewElement<Events, A> {
  readonly #play: HTMLButtonElement;
  /** The main 3D view (the template's first canvas: the base's stage draws on it). */
  protected readonly canvas: HTMLCanvasElement;
  /** How far along the animation is; a user moving it pauses the animation. */
  protected readonly slider: HTMLInputElement;
  /** The slider's value as text (the template's one `output`). */
  protected readonly sliderValue: HTMLOutputElement;

  constructor(template: string, sheet: CSSStyleSheet) {
    super(template, sheet);
    this.#play = this.$('.play');
    this.slider = this.$('input[type="range"]');
    this.sliderValue = this.$('output');
    this.canvas = this.$('canvas');
    this.#play.addEventListener('click', () => (this.playing ? this.pause() : this.play()));
    // Capture on the shadow root runs before the stage's own key handler on the canvas.
    this.root.addEventListener('keydown', (e) => {
      const event = e as KeyboardEvent;
      if (event.key !== ' ' || !(event.target instanceof HTMLCanvasElement)) return;
      event.preventDefault();
      if (this.playing) this.pause();
      else this.play();
    }, { capture: true });
    this.slider.addEventListener('input', () => {
      this.pause();
      this.slid();
    });
  }

  /** The user moved the slider (the animation is paused by then). */
  protected abstract slid(): void;

  /** Whether the animation is on (it waits while the element is off-screen or the tab hidden). */
  get playing(): boolean {
    return this.frames.wanted;
  }

  set playing(on: boolean) {
    if (on) this.play();
    else this.pause();
  }

  /** Whether animation frames are being computed right now. */
  get animating(): boolean {
    return this.frames.running;
  }

  /** Starts the animation (an element first sets where it starts from). */
  play(): void {
    this.frames.wanted = true;
    this.showPlaying();
  }

  /** Stops the animation where it is. */
  pause(): void {
    this.stopFrames();
  }

  /** Stops asking for frames (pausing, or at the end of the animation) and shows it on the button. */
  protected stopFrames(): void {
    this.frames.wanted = false;
    this.showPlaying();
  }

  /** Shows on the button whether the animation is on. */
  protected showPlaying(): void {
    const on = this.frames.wanted;
    this.#play.setAttribute('aria-pressed', String(on));
    this.#play.textContent = on ? '❚❚ Pause' : '▶ Play';
  }
}
