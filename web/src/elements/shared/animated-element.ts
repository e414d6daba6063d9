// What the elements that play an animation (slerp, hypersphere) share: the Play/Pause
// button and the `playing` and `animating` properties.
import { QuatlabElement } from './quatlab-element.js';

/** An element with a 3D view and an animation started by the template's `.play` button. */
export abstract class AnimatedElement<Events extends Record<string, unknown> = Record<string, never>> extends QuatlabElement<Events> {
  readonly #play: HTMLButtonElement;

  constructor(template: string, sheet: CSSStyleSheet) {
    super(template, sheet, true);
    this.#play = this.$('.play');
    this.#play.addEventListener('click', () => (this.playing ? this.pause() : this.play()));
  }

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
