// The steps `split`, `left-half` and `right-half` of the half-angle derivation (the core's
// `deriveRotation(q, v, { halfAngle: true })`): v = v∥ + v⊥ through q p and (q p) q⁻¹
// separately, which shows why q holds θ/2.
import type { RotationStep } from '../../index.js';
import type { StepContent } from './steps.js';
import type { Numbers } from './tex.js';

type HalfStep = Extract<RotationStep, { id: 'split' | 'left-half' | 'right-half' }>;

const V = '\\mathbf v';
/** Aligned rows, one formula each, so that each fits a narrow column. */
export const rows = (...lines: string[]) => `\\begin{aligned} ${lines.join('\\\\ ')} \\end{aligned}`;

/**
 * `left &= q` as aligned rows, a quaternion with all four terms split after its i term
 * (w + xi, then + yj + zk), so that a narrow column (320 px) shows it without scrolling.
 */
export function quatRows(left: string, q: { w: number; x: number; y: number; z: number }, n: Numbers): string[] {
  if (n.notation !== 'hamilton') return [`${left} &= ${n.quat(q)}`];
  const first = n.quat({ w: q.w, x: q.x, y: 0, z: 0 });
  const second = n.quat({ w: 0, x: 0, y: q.y, z: q.z });
  if (first === '0' || second === '0') return [`${left} &= ${n.quat(q)}`];
  return [`${left} &= ${first}`, `&\\phantom{=}\\ ${second.startsWith('-') ? `- ${second.slice(1)}` : `+ ${second}`}`];
}

/** The content of the `split`, `left-half` and `right-half` steps. */
export function halfAngleContent(step: HalfStep, n: Numbers): StepContent {
  switch (step.id) {
    case 'split':
      return {
        id: step.id,
        title: 'Split v along the axis',
        formula: rows(`${V} &= ${V}_\\parallel + ${V}_\\perp`, `${V}_\\parallel &= (\\hat n\\cdot${V})\\,\\hat n`),
        substituted: rows(`\\hat n &= ${n.vec(step.axis)}`, `\\hat n\\cdot${V} &= ${n.num(step.dot)}`, `\\theta &= ${n.num(step.angle)}\\ \\text{rad}`),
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
        substituted: rows(...quatRows(`q\\,(0, ${V}_\\parallel)`, step.parallel, n), ...quatRows(`q\\,(0, ${V}_\\perp)`, step.perpendicular, n)),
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
          ...quatRows(`q\\,(0, ${V}_\\parallel)\\,q^{-1}`, step.parallel, n),
          ...quatRows(`q\\,(0, ${V}_\\perp)\\,q^{-1}`, step.perpendicular, n),
        ),
        result: `(q\\,p)\\,q^{-1} = ${n.quat(step.product)}`,
        note:
          `q⁻¹ turns v⊥ by θ/2 again (θ in all) and brings v∥ back, unchanged. ` +
          'That is why q = (cos θ/2, sin θ/2 · n) holds half the angle: it acts twice.',
      };
  }
}
