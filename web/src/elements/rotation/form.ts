// The rotation's form: its boxes (axis, angle with slider and unit, quaternion, the second
// rotation of compose mode, vector, compare), read as students write numbers after each edit,
// and filled from the element's state. The element owns the state and the derivation; the
// form changes the state and asks the element to update.
import { Quaternion, parseAngle, parseNumber, toDegrees, type RotationDerivation } from '../../index.js';
import { toRadians } from '../../core/quaternion.js';
import { degreesText, shortest, shortestText } from '../../core/format.js';
import { messageOf } from '../shared/quatlab-element.js';
import type { Refusals } from '../shared/refusals.js';

export type V3 = [number, number, number];

export type AngleUnit = 'deg' | 'rad';

/** The last good values; bad input never replaces them. The rotation is `q` when one is given, else axis and angle. */
export interface RotationState {
  axis: V3;
  angle: { radians: number; unit: AngleUnit };
  q: Quaternion | undefined;
  vector: V3;
  compose: boolean;
  halfAngle: boolean;
  axis2: V3;
  angle2: number;
}

/** What the form needs of its element. */
export interface RotationFormHost {
  readonly refusals: Refusals;
  /** The element's last derivation (undefined before the first). */
  derivation(): RotationDerivation | undefined;
  /** Recomputes and redraws from the state. */
  update(options: { animate: boolean; user?: boolean; keepForm?: boolean }): void;
  /** The angle's unit changed: what shows the angle in words follows. */
  unitChanged(): void;
  setError(key: string, message: string | undefined): void;
  clearErrors(prefix: string): void;
  attribute(name: string): string | null;
}

/** Why a box's text could not be read, in students' words, naming the box and (unless the message does) the text. */
function unreadable(box: string, raw: string, error: unknown): string {
  const message = messageOf(error, raw);
  return message.includes(raw.trim()) ? `${box}: ${message}` : `${box}, "${raw}": ${message}`;
}

/** A number for a box: at most `decimals` decimals, no float noise (−0 is 0); core/format.ts's shortest. */
export const shownNumber = shortest;


/** The form's boxes of each value attribute. */
const BOXES: Record<string, readonly string[]> = {
  axis: ['axis-x', 'axis-y', 'axis-z'],
  angle: ['angle-number'],
  vector: ['v-x', 'v-y', 'v-z'],
  quaternion: ['q-w', 'q-x', 'q-y', 'q-z'],
  axis2: ['axis2-x', 'axis2-y', 'axis2-z'],
  angle2: ['angle2-number'],
};


/** The form of `<quatlab-rotation>`, bound to its element's state. */
export class RotationForm {
  constructor(readonly form: HTMLFormElement, readonly state: RotationState, readonly host: RotationFormHost) {}

  /** Reads the form after a user edit; bad fields are reported and change nothing. */
  readonly onInput = (event: Event) => {
    const target = event.target as HTMLInputElement;
    if (target.name === 'kind') return this.#kindChosen(target.value);
    if (target.name === 'angle-unit') return this.#unitChosen(target.value as AngleUnit);
    // keepForm: the box holds the state; refilling the form from the attribute undid the click.
    if (target.name === 'compare') return this.host.update({ animate: false, user: true, keepForm: true });
    this.#readBox(target.name);
    this.host.update({ animate: target.name !== 'angle-slider', user: true, keepForm: true });
  };

  #field(name: string): HTMLInputElement {
    return this.form.elements.namedItem(name) as HTMLInputElement;
  }

  /**
   * The numbers of the boxes `names`, each read as students write numbers (the core's
   * parseNumber: 0,5, √2/2, π/4); what cannot be read is said in their words under
   * `form:what`, and undefined returned (the last good value stays).
   */
  #numbers(names: readonly string[], what: string): number[] | undefined {
    this.host.setError(`form:${what}`, undefined);
    const values: number[] = [];
    for (const name of names) {
      const raw = this.#field(name).value;
      const where = names.length > 1 ? `${what} ${name.split('-')[1]}` : what;
      if (!raw.trim()) {
        this.host.setError(`form:${what}`, `${where}: empty, or not a number: type a number`);
        return undefined;
      }
      try {
        values.push(parseNumber(raw));
      } catch (error) {
        this.host.setError(`form:${what}`, unreadable(where, raw, error));
        return undefined;
      }
    }
    return values;
  }

  /** An angle box: a number in the unit chosen, or with its own (π/2, 90°, 1.2 rad), read by the core's parseAngle. */
  #angleBox(name: string, what: string): number | undefined {
    const raw = this.#field(name).value;
    this.host.setError(`form:${what}`, undefined);
    if (!raw.trim()) return void this.host.setError(`form:${what}`, `${what}: empty, or not a number: type a number`);
    try {
      return parseAngle(raw, this.state.angle.unit).radians;
    } catch (error) {
      return void this.host.setError(`form:${what}`, unreadable(what, raw, error));
    }
  }

  /** Puts a value read into the state (`apply` may refuse it, as the core does a zero axis); the user's value stands where the page's was refused. */
  #attempt(what: string, apply: () => void): void {
    try {
      apply();
      this.host.refusals.replace(what);
    } catch (error) {
      this.host.setError(`form:${what}`, `${what}: ${messageOf(error)}`);
    }
  }

  /** The rotation given as axis and angle, or as a quaternion: the same rotation, in the other boxes. */
  #kindChosen(kind: string): void {
    const d = this.host.derivation();
    if (kind === 'quaternion' && d) this.state.q = Quaternion.fromWXYZ(d.q.w, d.q.x, d.q.y, d.q.z);
    // Axis and angle chosen instead: a refused quaternion attribute no longer decides.
    if (kind === 'axis-angle') this.host.refusals.replace('quaternion');
    if (kind === 'axis-angle' && this.state.q) {
      const { axis, angle } = this.state.q.toAxisAngle();
      this.state.axis = axis;
      this.state.angle = { radians: angle, unit: this.state.angle.unit };
      this.state.q = undefined;
    }
    this.host.update({ animate: false, user: true });
  }

  /** The same angle (the state is in radians, unchanged), shown in the other unit. */
  #unitChosen(unit: AngleUnit): void {
    this.state.angle = { ...this.state.angle, unit };
    this.host.clearErrors('form:angle');
    this.fillAngle();
    this.fillAngleOther();
    this.host.unitChanged();
  }

  /** Reads the value box `name` (or the boxes it is one of) into the state. */
  #readBox(name: string): void {
    const group = Object.entries(BOXES).find(([, names]) => names.includes(name))?.[0];
    if (group === 'axis' || group === 'axis2') {
      const axis = this.#numbers(BOXES[group], group) as V3 | undefined;
      if (axis) this.#attempt(group, () => {
        Quaternion.fromAxisAngle(axis, 0);
        this.state[group] = axis;
      });
    } else if (name === 'angle2-number') {
      const radians = this.#angleBox(name, 'angle2');
      if (radians !== undefined) this.#attempt('angle2', () => {
        toDegrees(radians); // shown in degrees too
        this.state.angle2 = radians;
      });
    } else if (name === 'angle-slider') {
      // The slider's value is on its grid (whole degrees, or hundredths of a radian): the box shows it as such.
      const value = Number(this.#field('angle-slider').value);
      this.#field('angle-number').value = shortest(value);
      this.#attempt('angle', () => {
        this.host.setError('form:angle', undefined);
        this.state.angle = { radians: toRadians(value, this.state.angle.unit), unit: this.state.angle.unit };
      });
    } else if (name === 'angle-number') {
      const radians = this.#angleBox(name, 'angle');
      if (radians !== undefined) this.#attempt('angle', () => {
        const degrees = toDegrees(radians);
        this.state.angle = { radians, unit: this.state.angle.unit };
        this.#field('angle-slider').value = String(this.state.angle.unit === 'deg' ? degrees : radians);
      });
    } else if (group === 'quaternion') {
      const c = this.#numbers(BOXES.quaternion, 'quaternion');
      if (c) this.#attempt('quaternion', () => {
        const q = Quaternion.fromWXYZ(c[0], c[1], c[2], c[3]);
        q.normalize();
        this.state.q = q;
      });
    } else if (group === 'vector') {
      const v = this.#numbers(BOXES.vector, 'vector') as V3 | undefined;
      if (v) {
        this.state.vector = v;
        this.host.refusals.replace('vector');
      }
    }
  }

  /** ArrowUp / ArrowDown in a number box: one step up or down (as the slider steps, in the angle boxes). */
  readonly onKeyDown = (event: KeyboardEvent) => {
    const box = event.target as HTMLInputElement;
    if ((event.key !== 'ArrowUp' && event.key !== 'ArrowDown') || !box.classList?.contains('number')) return;
    event.preventDefault();
    let value: number;
    try {
      value = parseNumber(box.value);
    } catch {
      return; // unreadable: the alert already says why; the key changes nothing
    }
    const step = Number(box.dataset.increment ?? 1) * (event.key === 'ArrowUp' ? 1 : -1);
    box.value = shortest(value + step, 6);
    box.dispatchEvent(new Event('input', { bubbles: true }));
  };

  compare(): boolean {
    const box = this.form.elements.namedItem('compare') as HTMLInputElement;
    return box.checked;
  }

  /** Puts the state into the controls (after attribute changes and on start). */
  fill(): void {
    const f = this.form.elements;
    const set = (name: string, value: number | string) => {
      (f.namedItem(name) as HTMLInputElement).value = typeof value === 'number' ? shortest(value, 6) : value;
    };
    // A refused quaternion attribute: its boxes, empty, are where the user can give one.
    const kind = this.state.q || this.host.refusals.blocks('quaternion') ? 'quaternion' : 'axis-angle';
    (f.namedItem('kind') as RadioNodeList).value = kind;
    for (const fs of this.form.querySelectorAll<HTMLFieldSetElement>('[data-for]')) fs.hidden = fs.dataset.for !== kind;
    if (this.state.q) {
      this.state.q.toArray('wxyz').forEach((c, i) => set(`q-${'wxyz'[i]}`, c));
    } else {
      this.state.axis.forEach((c, i) => set(`axis-${'xyz'[i]}`, c));
      this.fillAngle();
    }
    this.state.vector.forEach((c, i) => set(`v-${'xyz'[i]}`, c));
    for (const el of this.form.querySelectorAll<HTMLElement>('[data-mode]')) el.hidden = !this.state.compose;
    this.state.axis2.forEach((c, i) => set(`axis2-${'xyz'[i]}`, c));
    set('angle2-number', shortest(this.state.angle.unit === 'deg' ? toDegrees(this.state.angle2) : this.state.angle2));
    set('angle2-unit', this.state.angle.unit === 'deg' ? '°' : 'rad');
    const compare = f.namedItem('compare') as HTMLInputElement;
    compare.checked = this.host.attribute('compare') === 'conjugate' || this.host.attribute('compare') === '';
    // The boxes of a refused attribute stay empty: a default there would look like the page's value.
    for (const [name, boxes] of Object.entries(BOXES)) if (this.host.refusals.blocks(name)) for (const box of boxes) set(box, '');
  }

  /**
   * The angle's box, slider and unit from the state, in its unit: the box at most 4 decimals;
   * the slider's grid whole degrees or hundredths of a radian (from −6.28 to 6.28, so that its
   * steps are round numbers), its value the grid point nearest the angle.
   */
  fillAngle(): void {
    const f = this.form.elements;
    const { radians, unit } = this.state.angle;
    const shown = unit === 'deg' ? toDegrees(radians) : radians;
    const slider = f.namedItem('angle-slider') as HTMLInputElement;
    slider.min = unit === 'deg' ? '-360' : '-6.28';
    slider.max = unit === 'deg' ? '360' : '6.28';
    slider.step = unit === 'deg' ? '1' : '0.01';
    slider.value = String(shown);
    (f.namedItem('angle-unit') as HTMLSelectElement).value = unit;
    const box = f.namedItem('angle-number') as HTMLInputElement;
    box.value = shortest(shown);
    // The arrow keys in the angle boxes step as the slider does.
    box.dataset.increment = slider.step;
    (f.namedItem('angle2-number') as HTMLInputElement).dataset.increment = slider.step;
    if (this.state.compose) (f.namedItem('angle2-number') as HTMLInputElement).value = shortest(unit === 'deg' ? toDegrees(this.state.angle2) : this.state.angle2);
    (f.namedItem('angle2-unit') as HTMLOutputElement).value = unit === 'deg' ? '°' : 'rad';
  }

  fillAngleOther(): void {
    const out = this.form.elements.namedItem('angle-other') as HTMLOutputElement;
    const { radians, unit } = this.state.angle;
    // Both units, always: the trigonometry takes radians, people think in degrees.
    out.value = this.host.refusals.blocks('angle') ? '' : unit === 'deg' ? `= ${shortestText(radians)} rad` : `= ${degreesText(toDegrees(radians))}°`;
    // The slider says the angle (the state's, with its unit), not its grid point.
    const slider = this.form.elements.namedItem('angle-slider') as HTMLInputElement;
    slider.setAttribute('aria-valuetext', unit === 'deg' ? `${degreesText(toDegrees(radians))}°` : `${shortestText(radians)} rad`);
  }
}
