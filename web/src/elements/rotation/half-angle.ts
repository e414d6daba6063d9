// The half-angle derivation (mode="half-angle"): v = v∥ + v⊥ through q p and (q p) q⁻¹
// separately, from the core's `split`, `left-half` and `right-half` steps, and what the 3D
// view adds for it: v∥, v⊥ and the two half turns of v⊥. Also the matrix columns, the
// turned basis vectors q eₓ q⁻¹, q e_y q⁻¹, q e_z q⁻¹ drawn for the `matrix-check` step.
import * as THREE from 'three';
import { Quaternion, type RotationDerivation, type RotationStep } from '../../index.js';
import type { Numbers } from '../shared/tex.js';
import { Arrow, type Palette, Path, textSprite } from '../shared/scene.js';
import type { StepContent } from './steps.js';

type V3 = [number, number, number];
type HalfStep = Extract<RotationStep, { id: 'split' | 'left-half' | 'right-half' }>;

/** The steps the half-angle mode shows, in order. */
export const HALF_ANGLE_STEPS: readonly string[] = ['q', 'split', 'left-half', 'right-half', 'result'];

const V = '\\mathbf v';
/** Aligned rows, one formula each, so that each fits a narrow column. */
const rows = (...lines: string[]) => `\\begin{aligned} ${lines.join('\\\\ ')} \\end{aligned}`;
const vectorOf = (q: { x: number; y: number; z: number }): V3 => [q.x, q.y, q.z];

/** The content of the `split`, `left-half` and `right-half` steps. */
export function halfAngleContent(step: HalfStep, n: Numbers): StepContent {
  switch (step.id) {
    case 'split':
      return {
        id: step.id,
        title: 'Split v along the axis',
        formula: rows(`${V} &= ${V}_\\parallel + ${V}_\\perp`, `${V}_\\parallel &= (\\hat n\\cdot${V})\\,\\hat n`),
        substituted: rows(`\\hat n &= ${n.vec(step.axis)},\\quad \\hat n\\cdot${V} = ${n.num(step.dot)}`, `\\theta &= ${n.num(step.angle)}\\ \\text{rad}`),
        result: rows(`${V}_\\parallel &= ${n.vec(step.parallel)}`, `${V}_\\perp &= ${n.vec(step.perpendicular)}`),
        note:
          (step.normalized ? 'q is not unit: it is normalized here (q p q⁻¹ is the same for q/‖q‖). ' : '') +
          'The two parts go through q p q⁻¹ differently: only v⊥ is turned.',
      };
    case 'left-half':
      return {
        id: step.id,
        title: 'First product: q p, part by part',
        formula: rows(
          `q\\,(0, ${V}_\\parallel) &= \\left(-\\sin\\tfrac{\\theta}{2}\\,\\hat n\\cdot${V},\\ \\cos\\tfrac{\\theta}{2}\\,${V}_\\parallel\\right)`,
          `q\\,(0, ${V}_\\perp) &= \\left(0,\\ ${V}_\\perp \\text{ turned by } \\tfrac{\\theta}{2}\\right)`,
        ),
        substituted: rows(`q\\,(0, ${V}_\\parallel) &= ${n.quat(step.parallel)}`, `q\\,(0, ${V}_\\perp) &= ${n.quat(step.perpendicular)}`),
        result: `q\\,p = ${n.quat(step.product)}`,
        note:
          `q turns v⊥ by θ/2 = ${n.num(step.turn).replace('-', '−')} rad about n, and moves v∥ out of the pure quaternions: ` +
          'q p has the real part −sin(θ/2) n·v, so after one product the result is not a vector yet.',
      };
    case 'right-half':
      return {
        id: step.id,
        title: 'Second product: (q p) q⁻¹, part by part',
        formula: rows(
          `q\\,(0, ${V}_\\parallel)\\,q^{-1} &= (0,\\ ${V}_\\parallel)`,
          `q\\,(0, ${V}_\\perp)\\,q^{-1} &= \\left(0,\\ ${V}_\\perp \\text{ turned by } \\theta\\right)`,
        ),
        substituted: rows(
          `q\\,(0, ${V}_\\parallel)\\,q^{-1} &= ${n.quat(step.parallel)}`,
          `q\\,(0, ${V}_\\perp)\\,q^{-1} &= ${n.quat(step.perpendicular)}`,
        ),
        result: `(q\\,p)\\,q^{-1} = ${n.quat(step.product)}`,
        note:
          `q⁻¹ turns v⊥ by θ/2 again (θ in all) and brings v∥ back, unchanged. ` +
          'That is why q = (cos θ/2, sin θ/2 · n) holds half the angle: it acts twice.',
      };
  }
}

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
    secondHalf: new Path(palette.r),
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

/** The columns of M: the turned basis vectors q eₓ q⁻¹, q e_y q⁻¹, q e_z q⁻¹, labelled "col 1"… */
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
