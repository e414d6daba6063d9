// The slerp exercise type: what the core says of it (the element part: ./solution.ts).
import type { TypeWords } from '../words.js';

export const slerpWords: TypeWords = {
  prompt: () => 'Compute slerp(q₁, q₂, u), on the shortest path.',
  quaternion: { label: '\\operatorname{slerp}', name: 'the interpolated quaternion', yours: 'Your quaternion' },
  mistakes: {
    'full-angle': 'Your answer doubles ω: ω = arccos(q₁·q₂) is already the angle on the sphere, half the turn between the two orientations. Use it as it is in sin((1−u)ω)/sin ω and sin(uω)/sin ω.',
    'opposite-sense': 'Your quaternion turns the other way: it is the conjugate of the right value, the inverse rotation. The weights multiply q₁ and q₂ as they are: keep the signs of their vector parts.',
    'not-unit': 'Your quaternion is not a unit quaternion: its norm is not 1, but slerp between unit quaternions stays on the unit sphere. Check the two weights and their sum.',
  },
};
