// The multiply exercise type: what the core says of it (the element part: ./solution.ts).
import type { TypeWords } from '../words.js';

export const multiplyWords: TypeWords = {
  prompt: () => 'Compute the Hamilton product q₁q₂.',
  parts: {
    product: { label: 'q_1 q_2', name: 'the product q₁q₂' },
  },
  mistakes: {
    'reversed-order': 'Your answer is q₂q₁: quaternion products do not commute, and q₁q₂ ≠ q₂q₁. Keep q₁ on the left: s and v come from q₁, s′ and v′ from q₂ (the other order is the same as taking v′ × v instead of v × v′ in the vector part; nothing else changes).',
  },
};
