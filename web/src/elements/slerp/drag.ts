// Turning an end orientation of the slerp by hand: a drag on the 3D view (Shoemake's arcball)
// or the arrow keys on it, while the "drag" option names an end; with "view" the stage's own
// controls orbit the camera instead.
import * as THREE from 'three';

/** What a drag on the 3D view turns: the camera, or one end of the path. */
export type Drag = 'view' | 'from' | 'to';

/** The turn of one arrow key press; Shift turns three times as far. */
const KEY_TURN = THREE.MathUtils.degToRad(5);

/** The arcball and the arrow keys of the slerp's view, turning the end that {@link mode} names. */
export class EndDrag {
  /** What a drag turns now (the form's "drag" option). */
  mode: Drag = 'view';
  readonly #arcball = { pointer: -1, from: new THREE.Vector3(), to: new THREE.Vector3() };

  /**
   * @param canvas - the 3D view.
   * @param root - the shadow root (its keydown, in the capture phase, runs before the stage's own key handler).
   * @param camera - the stage's camera (undefined without a 3D view: nothing turns).
   * @param turn - turns the end by `angle` about the world `axis`.
   */
  constructor(
    readonly canvas: HTMLCanvasElement,
    root: ShadowRoot,
    readonly camera: () => THREE.Camera | undefined,
    readonly turn: (end: 'from' | 'to', axis: THREE.Vector3, angle: number) => void,
  ) {
    root.addEventListener('keydown', (e) => this.#onKeyTurn(e as KeyboardEvent), { capture: true });
    canvas.addEventListener('pointerdown', this.#onPointerDown);
    canvas.addEventListener('pointermove', this.#onPointerMove);
    canvas.addEventListener('pointerup', this.#onPointerUp);
    canvas.addEventListener('pointercancel', this.#onPointerUp);
  }

  /** The end being turned, or undefined while the camera orbits (or there is no view). */
  #end(): 'from' | 'to' | undefined {
    return this.mode === 'view' || !this.camera() ? undefined : this.mode;
  }

  /** Arrow keys on the view turn the end being dragged (Space plays: the element's). */
  #onKeyTurn = (event: KeyboardEvent) => {
    if (event.target !== this.canvas) return;
    const end = this.#end();
    if (!end) return; // the stage orbits
    const turns: Record<string, [number, number]> = { ArrowLeft: [0, -1], ArrowRight: [0, 1], ArrowUp: [-1, 0], ArrowDown: [1, 0] };
    const t = turns[event.key];
    if (!t) return;
    event.preventDefault();
    event.stopPropagation();
    // About the camera's right axis (up/down) or its up axis (left/right), as a drag would.
    const axis = new THREE.Vector3(t[1] ? 0 : 1, t[1] ? 1 : 0, 0).applyQuaternion(this.camera()!.quaternion);
    this.turn(end, axis, (t[0] + t[1]) * KEY_TURN * (event.shiftKey ? 3 : 1));
  };

  /** A point on the arcball (Shoemake): the canvas as a unit sphere, in world coordinates. */
  #arcballPoint(event: PointerEvent, out: THREE.Vector3): THREE.Vector3 {
    const rect = this.canvas.getBoundingClientRect();
    const r = Math.min(rect.width, rect.height) / 2 || 1;
    const x = (event.clientX - rect.left - rect.width / 2) / r;
    const y = -(event.clientY - rect.top - rect.height / 2) / r;
    const d = x * x + y * y;
    out.set(x, y, d < 1 ? Math.sqrt(1 - d) : 0).normalize();
    return out.applyQuaternion(this.camera()!.quaternion);
  }

  #onPointerDown = (event: PointerEvent) => {
    if (!this.#end()) return;
    this.#arcball.pointer = event.pointerId;
    try {
      this.canvas.setPointerCapture(event.pointerId); // keep the drag when the pointer leaves the canvas
    } catch {
      // not an active pointer (a synthetic event): the drag still works inside the canvas
    }
    this.#arcballPoint(event, this.#arcball.from);
  };

  #onPointerMove = (event: PointerEvent) => {
    const a = this.#arcball;
    if (event.pointerId !== a.pointer || !this.camera()) return;
    this.#arcballPoint(event, a.to);
    const angle = a.from.angleTo(a.to);
    if (angle < 1e-6) return;
    const axis = new THREE.Vector3().crossVectors(a.from, a.to);
    a.from.copy(a.to);
    if (axis.lengthSq() < 1e-18) return;
    this.turn(this.mode === 'from' ? 'from' : 'to', axis, angle);
  };

  #onPointerUp = (event: PointerEvent) => {
    if (event.pointerId === this.#arcball.pointer) this.#arcball.pointer = -1;
  };
}
