// An angle's notation can say its unit: π (like an inverse function) is radians whatever the
// default, so the exercise preview gives no "no unit" note for π/3, and an angle box in
// degrees reads π/2 as a right angle, not as π/2 degrees.
import { beforeAll, describe, expect, it } from 'vitest';
import { generateExercise, init, parseAngle, previewAnswer } from '../../web/src/index.js';

beforeAll(() => init());

describe('an angle written with π', () => {
  it('is radians whatever the default unit (a bare number still takes the default)', () => {
    for (const text of ['π/3', 'pi/3', '2π/6']) {
      const angle = parseAngle(text, 'deg');
      expect(angle.radians, `${text} with degrees by default`).toBeCloseTo(Math.PI / 3, 15);
      expect(angle.unit).toBe('rad');
      expect(angle.unitWritten, `${text}: the notation says radians`).toBe(true);
    }
    expect(parseAngle('60', 'deg')).toMatchObject({ unit: 'deg', unitWritten: false });
    expect(parseAngle('1.0472', 'rad')).toMatchObject({ unit: 'rad', unitWritten: false });
  });

  it('gets no "no unit" note in the exercise preview; a bare number still does', () => {
    const exercise = generateExercise('quaternion-to-axis-angle', { seed: 1 });
    const part = exercise.parts.findIndex((p) => p.answer === 'angle');
    expect(part, 'the exercise has an angle part').toBeGreaterThanOrEqual(0);
    for (const text of ['π/3', '2acos(0.5)']) {
      const preview = previewAnswer(exercise, text, part);
      expect(preview.ok && preview.text, text).toBe(text === 'π/3' ? '1.0472 rad = 60°' : '2.0944 rad = 120°');
    }
    const bare = previewAnswer(exercise, '1.0472', part);
    expect(bare.ok && bare.text).toBe('1.0472 rad = 60° (no unit: read as radians)');
  });
});
