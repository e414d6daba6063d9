// The steps `split`, `left-half` and `right-half` of the half-angle derivation (the core's
// `deriveRotation(q, v, { halfAngle: true })`): v = v∥ + v⊥ through q p and (q p) q⁻¹
// separately, which shows why q holds θ/2.
import type { RotationStep } from '../../index.js';
import { type StepContent, quatRows, rows } from './step-content.js';
import type { Numbers } from '../../core/format.js';

type HalfStep = Extract<RotationStep, { id: 'split' | 'left-half' | 'right-half' }>;

const V = '\\mathbf v';

/**
 * What the note of `left-half` says about the real part of q p, from the trace's values:
 * −sin(θ/2) n·v, which is 0 when v ⊥ n (n·v = 0) or sin(θ/2) = 0, and only then.
 */
function leftHalfReal(step: Extract<HalfStep, { id: 'left-half' }>, dot: number, n: Numbers, q: string): string {
  const general = 'in general its real part is −sin(θ/2) n·v';
  if (n.num(dot) === '0') return `Here n·v = 0 (v ⊥ n), so v∥ = 0 and ${q} p stays a pure quaternion; ${general}.`;
  const real = n.num(step.product.w);
  if (real === '0') return `Here sin(θ/2) = 0, so ${q} p stays a pure quaternion; ${general}.`;
  return (
    `${q} moves v∥ out of the pure quaternions: ${q} p has the real part −sin(θ/2) n·v = ${n.numText(step.product.w)} ` +
    '(n·v = ' + n.numText(dot) + '), so after one product the result is not a vector yet.'
  );
}

/** What the half-angle steps take from `split`: n·v, and whether q was normalized. */
export interface SplitFacts {
  dot: number;
  normalized: boolean;
}

/**
 * The content of the `split`, `left-half` and `right-half` steps. For a non-unit q the
 * products are of q̂ = q/‖q‖ (the trace's values), and are labelled so: q p itself is
 * ‖q‖ times larger.
 */
export function halfAngleContent(step: HalfStep, n: Numbers, split: SplitFacts): StepContent {
  // The quaternion the products use, in TeX and in words.
  const [Q, q] = split.normalized ? ['\\hat q', 'q̂'] : ['q', 'q'];
  switch (step.id) {
    case 'split':
      return {
        id: step.id,
        title: 'Split v along the axis',
        formula: rows(`${V} &= ${V}_\\parallel + ${V}_\\perp`, `${V}_\\parallel &= (\\hat n\\cdot${V})\\,\\hat n`),
        substituted: rows(
          ...(step.normalized ? quatRows('\\hat q = q/\\lVert q\\rVert', step.unit, n) : []),
          `\\hat n &= ${n.vec(step.axis)}`,
          `\\hat n\\cdot${V} &= ${n.num(step.dot)}`,
        ),
        result: rows(`${V}_\\parallel &= ${n.vec(step.parallel)}`, `${V}_\\perp &= ${n.vec(step.perpendicular)}`),
        note:
          (step.normalized
            ? 'q is not unit: the products below use the unit quaternion q̂ = q/‖q‖ = (cos θ/2, sin θ/2 · n), ' +
              'and q̂ p q̂⁻¹ = q p q⁻¹ (the factors ‖q‖ and 1/‖q‖ cancel). '
            : '') + 'The two parts go through q p q⁻¹ differently: only v⊥ is turned.',
      };
    case 'left-half':
      return {
        id: step.id,
        title: `First product: ${q} p, part by part`,
        formula: rows(
          `${Q}\\,(0, ${V}_\\parallel) &= \\left(-\\sin\\tfrac{\\theta}{2}\\,\\hat n\\cdot${V},\\ \\cos\\tfrac{\\theta}{2}\\,${V}_\\parallel\\right)`,
          `${Q}\\,(0, ${V}_\\perp) &= \\left(0,\\ ${V}_\\perp \\text{ turned by } \\tfrac{\\theta}{2}\\right)`,
        ),
        substituted: rows(...quatRows(`${Q}\\,(0, ${V}_\\parallel)`, step.parallel, n), ...quatRows(`${Q}\\,(0, ${V}_\\perp)`, step.perpendicular, n)),
        result: `${Q}\\,p = ${n.quat(step.product)}`,
        note:
          `${q} turns v⊥ by θ/2 = ${n.numText(step.turn)} rad about n. ${leftHalfReal(step, split.dot, n, q)}` +
          (split.normalized ? ' (q p itself is ‖q‖ times this.)' : ''),
      };
    case 'right-half':
      return {
        id: step.id,
        title: `Second product: (${q} p) ${q}⁻¹, part by part`,
        formula: rows(
          `${Q}\\,(0, ${V}_\\parallel)\\,${Q}^{-1} &= (0,\\ ${V}_\\parallel)`,
          `${Q}\\,(0, ${V}_\\perp)\\,${Q}^{-1} &= \\left(0,\\ ${V}_\\perp \\text{ turned by } \\theta\\right)`,
        ),
        substituted: rows(
          ...quatRows(`${Q}\\,(0, ${V}_\\parallel)\\,${Q}^{-1}`, step.parallel, n),
          ...quatRows(`${Q}\\,(0, ${V}_\\perp)\\,${Q}^{-1}`, step.perpendicular, n),
        ),
        result: `(${Q}\\,p)\\,${Q}^{-1} = ${n.quat(step.product)}`,
        note:
          `${q}⁻¹ turns v⊥ by θ/2 again (θ in all) and brings v∥ back, unchanged. ` +
          `That is why ${q} = (cos θ/2, sin θ/2 · n) holds half the angle: it acts twice.`,
      };
  }
}
