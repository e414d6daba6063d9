// The Euler exercises through the TypeScript API: the prompt and the given sequence, the
// words of the three Euler mistakes and of the two remarks, and the worked solution's steps
// that the diagnoses point at. (The rates over 1,000 seeds are crate/tests/exercise_rates.rs.)
import katex from 'katex';
import { beforeAll, describe, expect, it } from 'vitest';
import { solutionSteps } from '../../web/src/elements/exercise/solution.js';
import { type EulerOrder, Quaternion, checkAnswer, generateExercise, init } from '../../web/src/index.js';
import { eulerSequence } from '../../web/src/core/exercise-euler.js';

beforeAll(() => init());

const qText = (q: readonly number[]) => `${q[0]} + ${q[1]}i + ${q[2]}j + ${q[3]}k`;
const degrees = (a: readonly number[]) => a.map((x) => `${(x * 180) / Math.PI}°`);

describe('euler-to-quaternion', () => {
  it('the prompt shows the sequence and the angles; the solution is fromEuler; the frame mistake is named and worded', () => {
    const ex = generateExercise('euler-to-quaternion', { seed: 4, level: 2 });
    const { order, frame } = eulerSequence(ex.given[0].values);
    const angles = ex.given[1].values.slice(0, 3) as [number, number, number];
    expect(ex.prompt.tex).toContain(`\\text{${frame} }`);
    expect(Quaternion.fromWXYZ(...(ex.parts[0].solution as [number, number, number, number])).sameRotation(Quaternion.fromEuler(angles, order, frame))).toBe(true);
    const other = Quaternion.fromEuler(angles, order, frame === 'intrinsic' ? 'extrinsic' : 'intrinsic');
    const r = checkAnswer(ex, qText(other.toArray('wxyz')));
    expect(r.correct).toBe(false);
    expect(r.diagnosis?.code).toBe('intrinsic-for-extrinsic');
    expect(r.diagnosis?.message).toMatch(/intrinsic x-y′-z″\(a, b, c\) is extrinsic Z-Y-X\(c, b, a\)/);
    expect(solutionSteps(ex).map((s) => s.id)).toEqual(['order', 'angles', 'frame', 'half-angles', 'q']);
    expect(solutionSteps(ex).map((s) => s.id)).toContain(r.diagnosis!.step);
  });
});

describe('quaternion-to-euler', () => {
  /** The first seed of a level whose problem satisfies `wanted`. */
  const find = (level: number, wanted: (order: EulerOrder, b: number) => boolean) => {
    for (let seed = 0; seed < 500; seed++) {
      const ex = generateExercise('quaternion-to-euler', { seed, level });
      if (wanted(eulerSequence(ex.given[0].values).order, ex.parts[1].solution[1])) return ex;
    }
    throw new Error('no such problem in 500 seeds');
  };

  it('at gimbal lock any split of the sum is right, with the remark that says why', () => {
    const ex = find(3, (order, b) => order[0] !== order[2] && Math.abs(Math.abs(b) - 90) < 1e-9);
    const { order, frame } = eulerSequence(ex.given[0].values);
    const s = ex.parts.map((p) => p.solution[0]);
    const q = Quaternion.fromWXYZ(...(ex.given[1].values as [number, number, number, number]));
    const shift = Math.PI / 6;
    const split = [[s[0] + shift, s[1], s[2] + shift], [s[0] + shift, s[1], s[2] - shift]].find((a) => Quaternion.fromEuler(a as [number, number, number], order, frame).sameRotation(q, 1e-9))!;
    const r = checkAnswer(ex, degrees(split));
    expect(r.correct).toBe(true);
    expect(r.remarks.map((m) => m.code)).toContain('gimbal-lock');
    expect(r.remarks[0].message).toMatch(/only the sum or the difference of the first and third angles is determined/);
  });

  it('the angles in x, y, z order are named angle-order on the wrong parts', () => {
    const ex = find(1, (order) => order !== 'XYZ');
    const { order } = eulerSequence(ex.given[0].values);
    const s = ex.parts.map((p) => p.solution[0]);
    const xyz = [0, 0, 0];
    [...order].forEach((axis, k) => (xyz['XYZ'.indexOf(axis)] = s[k]));
    const r = checkAnswer(ex, degrees(xyz));
    expect(r.correct).toBe(false);
    for (const p of r.parts.filter((p) => !p.correct)) expect(p.diagnoses.map((d) => d.code)).toContain('angle-order');
    expect(r.parts.find((p) => !p.correct)!.diagnoses[0].message).toMatch(/x, y, z order, as three\.js's Euler\(x, y, z, order\)/);
  });
});

describe('the TeX of both types', () => {
  it('every prompt and worked solution of 40 seeds × 3 levels renders in KaTeX', () => {
    for (const type of ['euler-to-quaternion', 'quaternion-to-euler'] as const) {
      for (let seed = 0; seed < 40; seed++) {
        for (const level of [1, 2, 3]) {
          const ex = generateExercise(type, { seed, level });
          for (const tex of [ex.prompt.tex, ...solutionSteps(ex).map((s) => s.tex)]) expect(() => katex.renderToString(tex, { throwOnError: true }), tex).not.toThrow();
        }
      }
    }
  });
});
