// The two Euler exercise types, euler-to-quaternion and quaternion-to-euler: what the core
// says of them (the element part: ./solution.ts).
import type { TypeWords } from '../words.js';

export const eulerToQuaternionWords: TypeWords = {
  prompt: () => 'Write the unit quaternion q of the Euler angles a, b, c in the sequence given (a about its first axis, b about its second, c about its third).',
  mistakes: {
    'full-angle': 'Your quaternion is built from the full angles: each turn is (cos θ/2, sin θ/2 · axis), with half of its angle. Halve each of the three angles before taking cos and sin.',
    'degrees-as-radians': 'Your answer put the degrees into sin and cos as if they were radians: convert each angle, θ° · π/180, first.',
  },
};

export const quaternionToEulerWords: TypeWords = {
  prompt: () => 'Find the Euler angles a, b, c of q in the sequence given, in its order (a about its first axis, b about its second, c about its third), with units.',
  parts: {
    // The Euler angles a, b, c, in the order of the sequence.
    ...Object.fromEntries(['first', 'second', 'third'].map((nth, k) => [`angle${k + 1}`, { label: 'abc'[k], name: `the ${nth} angle ${'abc'[k]}` }])),
  },
  mistakes: {
    'degrees-as-radians': 'Your angles have no unit, so they are read as radians, but their numbers are the degrees: write the unit (30°), or give radians (π/6).',
  },
};
