// What the elements say for a computation that cannot be done (shared/student-messages.ts
// studentComputeMessage, through messageOf): plain words for the core's real errors, while
// the core's own messages stay precise.
import { beforeAll, describe, expect, it } from 'vitest';
import { thrown } from './thrown.js';
import { studentComputeMessage } from '../../web/src/elements/shared/student-messages.js';
import { Quaternion, QuatError, init } from '../../web/src/index.js';

beforeAll(() => init());

describe('studentComputeMessage', () => {
  it('says a zero quaternion, a zero axis and a number too large in plain words', () => {
    const cases: [() => unknown, string, RegExp][] = [
      [() => Quaternion.fromWXYZ(0, 0, 0, 0).normalize(), 'ZERO_QUATERNION', /^q = 0 is not a rotation: a rotation quaternion cannot be zero\. Give one with at least one non-zero component\.$/],
      [() => Quaternion.fromWXYZ(0, 0, 0, 0).inverse(), 'ZERO_QUATERNION', /cannot be zero/],
      [() => Quaternion.fromAxisAngle([0, 0, 0], 1), 'ZERO_AXIS', /^The axis \(0, 0, 0\) has no direction: give an axis with at least one non-zero component\.$/],
      [() => Quaternion.fromWXYZ(1e200, 0, 0, 0).mul(Quaternion.fromWXYZ(1e200, 0, 0, 0)), 'NOT_FINITE', /too large to compute with/],
    ];
    for (const [f, code, words] of cases) {
      const error = thrown(f) as QuatError;
      expect(error.code).toBe(code);
      const said = studentComputeMessage(error.code)!;
      expect(said).toMatch(words);
      expect(said, 'no core vocabulary').not.toMatch(/normalize|needs a non-zero|got|ZERO_|NOT_/);
      expect(error.message, 'the core keeps its precise message').not.toBe(said);
    }
  });

  it('has no words for the other codes (their messages are used as they are)', () => {
    for (const code of ['OUT_OF_RANGE', 'INVALID_ARGUMENT', 'PARSE', 'NOT_A_ROTATION', 'toString']) expect(studentComputeMessage(code)).toBeUndefined();
  });
});
