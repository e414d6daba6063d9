// The inverse exercise type: what the core says of it (the element part: ./solution.ts).
import type { TypeWords } from '../words.js';

export const inverseWords: TypeWords = {
  prompt: () => 'For q, find the conjugate q*, the norm ‖q‖ and the inverse q⁻¹.',
  parts: {
    conjugate: { label: 'q^*', name: 'the conjugate q*' },
    norm: { label: '\\lVert q \\rVert', name: 'the norm ‖q‖' },
    inverse: { label: 'q^{-1}', name: 'the inverse q⁻¹' },
  },
  forms: {
    'sign-of-conjugate unconjugated': 'Your inverse is q/‖q‖²: q divided by its squared norm without conjugating it first. The inverse is q⁻¹ = q*/‖q‖²: negate the i, j, k parts, then divide.',
    'sign-of-conjugate all-negated': 'Your inverse is −q/‖q‖²: every sign of q flipped before dividing, the real part too. The inverse is q⁻¹ = q*/‖q‖², and q* = (s, −v) keeps the real part.',
    'sign-of-conjugate scalar-negated': 'Your inverse is (−s, v)/‖q‖²: the real part negated instead of the i, j, k parts. The inverse is q⁻¹ = q*/‖q‖² with q* = (s, −v).',
  },
};
