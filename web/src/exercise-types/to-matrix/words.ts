// The to-matrix exercise type: what the core says of it (the element part: ./solution.ts).
import type { TypeWords } from '../words.js';

export const toMatrixWords: TypeWords = {
  prompt: () => 'Write the 3×3 rotation matrix M of q (so that M v = q v q⁻¹), row by row.',
  parts: {
    matrix: { label: 'M', name: 'the 3×3 rotation matrix M', yours: 'Your matrix' },
  },
  mistakes: {
    'full-angle': 'Your matrix turns by 2θ, twice the turn of q: it is the matrix of q². The components of q already hold the half angle (s = cos θ/2): put them into the matrix as they are, or, from the angle, turn by θ = 2·arccos(s), not by twice that.',
  },
};
