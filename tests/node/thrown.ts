// The error a call throws, for tests that look at its code, message and position.
import { expect } from 'vitest';
import { QuatError } from '../../web/src/index.js';

/** The error `f` throws (failing the test if it throws none or not a QuatError). */
export function thrown(f: () => unknown): QuatError {
  try {
    f();
  } catch (e) {
    expect(e, 'a QuatError').toBeInstanceOf(QuatError);
    return e as QuatError;
  }
  throw new Error('expected a QuatError, nothing was thrown');
}

/** What calling f gave: 'ok', a QuatError's code, or the other error's class. */
export function outcome(f: () => unknown): string {
  try {
    f();
    return 'ok';
  } catch (e) {
    return e instanceof QuatError ? e.code : (e as Error).constructor.name;
  }
}
