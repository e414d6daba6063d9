// Issue 19, item 2: options are read as own properties only. Another library's bug that
// writes Object.prototype.<name> (for each name used as an option, or as a field read from
// an argument object, anywhere in the API) changes nothing quatlab does.
import { afterEach, describe, expect, it } from 'vitest';
import {
  Quaternion,
  buildInfo,
  checkAnswer,
  deriveRotation,
  explain,
  generateExercise,
  init,
  interpolateInto,
  nlerp,
  previewAnswer,
  slerp,
  traceSlerp,
} from '../../web/src/index.js';

/** Every name read from an options or argument object in the public API. */
const OPTION_NAMES = ['wasm', 'simd', 'text', 'textWasm', 'shortest', 'halfAngle', 'axis', 'angle', 'unit', 'frame', 'seed', 'level', 'mode', 'type', 'given', 'part', 'parsed'];
/** Values another library might leave there: each flips some option if it is read. */
const POLLUTANTS: unknown[] = [false, true, 'deg', 'steps', 3, 2, 0, 'multiply', [0, 0, 1], 'qp', [1, 60, 2], new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0])];

const proto = Object.prototype as Record<string, unknown>;
const polluted: string[] = [];
function pollute(name: string, value: unknown): void {
  proto[name] = value; // as a buggy merge would: a plain, enumerable write
  polluted.push(name);
}
afterEach(() => {
  for (const name of polluted.splice(0)) delete proto[name];
});

// Two quaternions more than 90° apart: the short way (the default) negates the second one.
const a = () => Quaternion.fromAxisAngle([0, 0, 1], 0.2);
const b = () => Quaternion.fromAxisAngle([0, 0, 1], 4);

/** What the API gives for a fixed set of calls (as JSON, to compare). */
function outcomes(): string {
  const attempt = (f: () => unknown) => {
    try {
      return f();
    } catch (e) {
      return `throws ${(e as Error).message}`;
    }
  };
  const revived = JSON.parse(JSON.stringify({ type: 'multiply', seed: 7, level: 1, mode: 'final' })) as Parameters<typeof checkAnswer>[0];
  return JSON.stringify({
    slerp: attempt(() => slerp(a(), b(), 0.3)),
    nlerp: attempt(() => nlerp(a(), b(), 0.3)),
    traceSlerp: attempt(() => traceSlerp(a(), b(), 0.3).negated),
    interpolateInto: attempt(() => Array.from(interpolateInto(new Float64Array(4), 'slerp', a(), b(), 0.3))),
    deriveAxisAngle: attempt(() => deriveRotation({ axis: [0, 0, 1], angle: 1 }, [1, 0, 0]).result),
    deriveSteps: attempt(() => deriveRotation(a(), [1, 0, 0]).steps.map((s) => s.id)),
    generateFixed: attempt(() => generateExercise('rotate-vector', { seed: 7 })),
    generateDefaults: attempt(() => {
      const e = generateExercise('multiply');
      return [e.level, e.mode];
    }),
    check: attempt(() => checkAnswer(revived, '1').correct),
    preview: attempt(() => previewAnswer(revived, '1 + i')),
    explainBare: attempt(() => explain('opposite-sense')),
    explainTyped: attempt(() => explain('opposite-sense', { type: 'rotate-vector' }, {})),
    explainAngle: attempt(() => explain('degrees-as-radians', { type: 'quaternion-to-axis-angle' }, {})),
    explainNotAnExercise: attempt(() => explain('opposite-sense', {} as never)),
  });
}

describe('a polluted Object.prototype', () => {
  it('init() loads what it would load anyway: the text module, the SIMD build, the files next to it', async () => {
    pollute('text', false);
    pollute('simd', false);
    pollute('textWasm', new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0, 9, 9]));
    pollute('wasm', new Uint8Array([1, 2, 3]));
    await init();
    expect(buildInfo()).toEqual({ initialized: true, simd: true, text: true, exercises: true });
  });

  it('changes no result of any function, for each option name and each value', () => {
    const clean = outcomes();
    const changed: string[] = [];
    for (const name of OPTION_NAMES) {
      for (const value of POLLUTANTS) {
        pollute(name, value);
        try {
          if (outcomes() !== clean) changed.push(`${name} = ${JSON.stringify(value)}`);
        } finally {
          delete proto[name];
        }
      }
    }
    expect(changed).toEqual([]);
    expect(outcomes(), 'and the clean-up left nothing behind').toBe(clean);
  });
});
