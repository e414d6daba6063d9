// The axis-angle-to-quaternion exercise type: what the core says of it (the element part: ./solution.ts).
import { signedText } from '../../core/format.js';
import type { TypeWords } from '../words.js';

export const axisAngleToQuaternionWords: TypeWords = {
  prompt: () => 'Write the unit quaternion q of the rotation by θ about the axis a.',
  mistakes: {
    'opposite-sense': 'Your quaternion turns the other way: it is the rotation by −θ, the conjugate q* = (cos θ/2, −sin θ/2 · n). Keep the sign of the angle: a negative angle makes sin θ/2 negative, and the vector part then points along −n.',
  },
  special(code, exercise) {
    if (code !== 'opposite-sense') return undefined;
    // With the exercise's own angle, when it is given: "+90° where −90° was asked".
    const angle = Array.isArray(exercise.given) ? exercise.given.find((g) => g?.name === 'angle')?.values : undefined;
    const degrees = Array.isArray(angle) ? angle[1] : undefined;
    if (typeof degrees !== 'number' || !Number.isFinite(degrees) || degrees === 0) return undefined;
    const signed = (d: number) => `${signedText(d)}°`;
    return `Your quaternion turns the other way: it is the rotation by ${signed(-degrees)} where ${signed(degrees)} was asked, the conjugate q* = (cos θ/2, −sin θ/2 · n). Keep the sign of θ when you halve it: here θ/2 = ${signed(degrees / 2)}, and sin θ/2 has that sign.`;
  },
};
