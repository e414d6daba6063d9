// Compose mode of <quatlab-rotation>: two rotations q₁ and q₂ made into one, q = q₁ q₂,
// and the check that q₁ q₂ applies q₂ first. Every value comes from the core.
import { type HamiltonTerms, Quaternion, deriveProduct } from '../../index.js';
import type { Numbers } from '../../core/format.js';
import { type StepContent, productContent } from '../shared/steps.js';

type V3 = [number, number, number];

/** The stable ids of the compose blocks (around the derivation of q = q₁ q₂). */
export type ComposeStepId = 'compose-factors' | 'compose' | 'compose-check';

/** A composition and what it does to v, both ways round. */
export interface Composition {
  /** Applied second. */
  q1: Quaternion;
  /** Applied first. */
  q2: Quaternion;
  /** q₁ q₂ with its terms. */
  product: HamiltonTerms;
  q: Quaternion;
  vector: V3;
  /** q₂ v q₂⁻¹: v after the first rotation. */
  middle: V3;
  /** q₁ (q₂ v q₂⁻¹) q₁⁻¹: one rotation after the other. */
  stepwise: V3;
  /** (q₂ q₁) v (q₂ q₁)⁻¹: the other order, for contrast. */
  reversed: V3;
}

/** Composes q₁ and q₂ through the core. */
export function compose(q1: Quaternion, q2: Quaternion, vector: V3): Composition {
  const product = deriveProduct(q1, q2);
  const { w, x, y, z } = product.product;
  const middle = q2.rotate(vector);
  return {
    q1,
    q2,
    product,
    q: Quaternion.fromWXYZ(w, x, y, z),
    vector,
    middle,
    stepwise: q1.rotate(middle),
    reversed: q2.mul(q1).rotate(vector),
  };
}

/** The blocks shown before the derivation of q p q⁻¹ (which then runs with q = q₁ q₂). */
export function composeBefore(c: Composition, n: Numbers): StepContent[] {
  return [
    {
      id: 'compose-factors',
      title: 'The two rotations',
      formula: `q_k = \\left(\\cos\\tfrac{\\theta_k}{2},\\ \\sin\\tfrac{\\theta_k}{2}\\,\\hat n_k\\right)`,
      substituted: `q_1 = ${n.quat(c.q1)},\\qquad q_2 = ${n.quat(c.q2)}`,
      result: `q = q_1\\,q_2`,
      note: 'q = q₁ q₂: q₂ is applied first, then q₁. The right-hand factor acts first: q₂ turns v, then q₁ turns the result.',
    },
    {
      id: 'compose',
      title: 'Compose: q = q₁ q₂',
      ...productContent(c.product, n, 'q_1', 'q_2', 'Here (s, v) is q₁ and (s′, v′) is q₂.'),
    },
  ];
}

/** The block after the derivation: q₂ first, then q₁, gives the same r; q₂ q₁ does not. */
export function composeAfter(c: Composition, n: Numbers, tolerance: number): StepContent {
  const differs = c.reversed.some((r, i) => Math.abs(r - c.stepwise[i]) > tolerance);
  return {
    id: 'compose-check',
    title: 'Check: q₂ first, then q₁',
    formula: `q_1\\left(q_2\\,\\mathbf v\\,q_2^{-1}\\right)q_1^{-1} = (q_1 q_2)\\,\\mathbf v\\,(q_1 q_2)^{-1}`,
    substituted: `q_2\\,\\mathbf v\\,q_2^{-1} = ${n.vec(c.middle)},\\qquad q_1\\,${n.vec(c.middle)}\\,q_1^{-1} = ${n.vec(c.stepwise)}`,
    result: `(q_2 q_1)\\,\\mathbf v\\,(q_2 q_1)^{-1} = ${n.vec(c.reversed)}`,
    note: differs
      ? 'One rotation after the other agrees with q₁ q₂. The other order, q₂ q₁, takes v elsewhere: quaternion products do not commute.'
      : 'One rotation after the other agrees with q₁ q₂. Here q₂ q₁ happens to give the same vector (for example when the axes are parallel); in general it does not.',
  };
}
