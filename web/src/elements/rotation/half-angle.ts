// What mode="half-angle" adds to <quatlab-rotation> (its steps' contents are in
// shared/half-angle-steps.ts): the link to it from the half-angle note, and in the 3D view
// v∥, v⊥ and the two half turns of v⊥. Also the matrix columns, the turned basis vectors
// q x̂ q⁻¹, q ŷ q⁻¹, q ẑ q⁻¹ drawn for the `matrix-check` step.
import * as THREE from 'three';
import { Quaternion, type RotationDerivation } from '../../index.js';
import { Arrow, type Palette, Path, textSprite } from '../shared/scene.js';

type V3 = [number, number, number];

/** The steps the half-angle mode shows, in order. */
export const HALF_ANGLE_STEPS: readonly string[] = ['q', 'split', 'left-half', 'right-half', 'result'];

const vectorOf = (q: { x: number; y: number; z: number }): V3 => [q.x, q.y, q.z];

/** Adds to the `half-angle` step's note a button that switches to mode="half-angle" (`data-mode-link`). */
export function linkHalfAngleMode(steps: readonly HTMLLIElement[]): void {
  const note = steps.find((li) => li.dataset.step === 'half-angle');
  if (!note) return;
  const link = document.createElement('button');
  link.type = 'button';
  link.className = 'mode-link';
  link.dataset.modeLink = 'half-angle';
  link.textContent = 'Why half? See it product by product';
  note.append(link);
}

/** The 3D objects of the half-angle mode and of the matrix columns. */
export function halfAngleObjects(palette: Palette) {
  return {
    parallel: new Arrow(palette.scaled, 0.03),
    perpendicular: new Arrow(palette.mid, 0.03),
    halfway: new Arrow(palette.mid, 0.022),
    firstHalf: new Path(palette.mid),
    secondHalf: new Path(palette.secondHalf),
    columns: new Columns(palette),
  };
}

type HalfAngleObjects = ReturnType<typeof halfAngleObjects>;

const SAMPLES = 32;

/** Points the half-angle objects at the derivation's values (hidden without its steps). */
export function drawHalfAngle(objects: HalfAngleObjects, d: RotationDerivation): void {
  const split = d.steps.find((s) => s.id === 'split');
  const left = d.steps.find((s) => s.id === 'left-half');
  const shown = split?.id === 'split' && left?.id === 'left-half';
  for (const key of ['parallel', 'perpendicular', 'halfway', 'firstHalf', 'secondHalf'] as const) objects[key].object.visible = shown;
  if (!shown) return;
  objects.parallel.set(split.parallel);
  objects.perpendicular.set(split.perpendicular);
  objects.halfway.set(vectorOf(left.perpendicular));
  // The turns of v⊥ about n, from the tip of the v⊥ arrow through the tip of the halfway one.
  const at = (t: number): V3 => Quaternion.fromAxisAngle(split.axis, left.turn * t).rotate(split.perpendicular);
  objects.firstHalf.set(Array.from({ length: SAMPLES + 1 }, (_, i) => at(i / SAMPLES)));
  objects.secondHalf.set(Array.from({ length: SAMPLES + 1 }, (_, i) => at(1 + i / SAMPLES)));
}

/** The columns of M: the turned basis vectors q x̂ q⁻¹, q ŷ q⁻¹, q ẑ q⁻¹, labelled "col 1"… */
export class Columns {
  readonly object = new THREE.Group();
  readonly #arrows: Arrow[];
  readonly #labels: THREE.Sprite[];

  constructor(palette: Palette) {
    const colors = [palette.x, palette.y, palette.z];
    this.#arrows = colors.map((c) => new Arrow(c, 0.025));
    this.#labels = ['col 1', 'col 2', 'col 3'].map((t, i) => textSprite(t, colors[i], 0.22));
    this.object.add(...this.#arrows.map((a) => a.object), ...this.#labels);
    this.object.visible = false;
  }

  /** Points the arrows at the first three columns of the column-major 4×4 matrix. */
  set(matrix: readonly number[]): void {
    this.#arrows.forEach((arrow, i) => {
      const column: V3 = [matrix[4 * i], matrix[4 * i + 1], matrix[4 * i + 2]];
      arrow.set(column);
      this.#labels[i].position.set(column[0] * 1.25, column[1] * 1.25, column[2] * 1.25);
    });
  }

  setDimmed(dimmed: boolean): void {
    for (const a of this.#arrows) a.setDimmed(dimmed);
  }
}
