// Exercises through the TS API: generation is reproducible, every type's own solution is
// right in the notations students write, the classic mistakes get their codes and words,
// unreadable answers are parse errors with a position, and bad arguments are typed errors.
import { beforeAll, describe, expect, it } from 'vitest';
import { thrown } from './thrown.js';
import { textModule } from '../../web/src/core/wasm.js';
import { explainPart, numberTex } from '../../web/src/core/exercise.js';
import {
  EXERCISE_TYPES,
  QuatError,
  Quaternion,
  checkAnswer,
  explain,
  generateExercise,
  init,
  previewAnswer,
  randomSeed,
  type Exercise,
  type ExercisePart,
  type MistakeCode,
} from '../../web/src/index.js';

beforeAll(async () => {
  await init();
});

/** A value written in one of the notations of its part. */
function write(part: ExercisePart, v: number[], style = 0): string {
  switch (part.answer) {
    case 'quaternion': {
      const [w, x, y, z] = v;
      if (style % 3 === 1) return `(${w}, [${x}, ${y}, ${z}])`;
      if (style % 3 === 2) return part.order === 'xyzw' ? `[${x}, ${y}, ${z}, ${w}]` : `[${w}, ${x}, ${y}, ${z}]`;
      return `${w} + ${x}i + ${y}j + ${z}k`;
    }
    case 'vector':
    case 'axis':
      return `(${v.join(', ')})`;
    case 'number':
      return String(v[0]);
    case 'angle':
      return style % 2 ? `${v[1]}°` : `${v[0]} rad`;
    case 'matrix':
      return [0, 1, 2].map((r) => v.slice(3 * r, 3 * r + 3).join(' ')).join('; ');
  }
}

function solution(ex: Exercise, style = 0): string[] {
  return ex.parts.map((p) => write(p, p.solution, style));
}

describe('generateExercise', () => {
  it('gives the same problem for the same seed, and shows the seed', () => {
    for (const type of EXERCISE_TYPES) {
      const a = generateExercise(type, { seed: 7, level: 2 });
      const b = generateExercise(type, { seed: 7, level: 2 });
      expect(a, type).toEqual(b);
      expect(a.seed).toBe(7);
      expect(a.type).toBe(type);
      expect(a.prompt.text.length, 'a question in words').toBeGreaterThan(10);
      expect(a.prompt.tex.length, 'the given values as TeX').toBeGreaterThan(3);
      for (const p of a.parts) expect(p.format.length, `${type} ${p.id}: how to write it`).toBeGreaterThan(3);
    }
    const random = generateExercise('multiply');
    expect(Number.isInteger(random.seed) && random.seed >= 0 && random.seed <= 0xffffffff, 'a random seed, kept').toBe(true);
    expect(generateExercise('multiply', { seed: random.seed })).toEqual(random);
  });

  it('pins a problem: rotate-vector seed 7 level 1', () => {
    const ex = generateExercise('rotate-vector', { seed: 7, level: 1 });
    expect(ex.given.map((g) => g.values)).toEqual([[0, -1, 0], [-Math.PI / 2, -90, 0], [2, -1, -2]]);
    expect(ex.prompt.tex).toBe('\\mathbf a = \\left(0,\\ -1,\\ 0\\right),\\quad \\theta = -90^\\circ,\\quad \\mathbf v = \\left(2,\\ -1,\\ -2\\right)');
  });

  it('writes nice numbers exactly in the prompt', () => {
    const ex = generateExercise('multiply', { seed: 1, level: 3 });
    expect(ex.prompt.tex, 'unit quaternions with √2/2, √3/2 or ½').toMatch(/\\sqrt\{[23]\}|\\tfrac\{1\}\{2\}/);
    const inRadians = generateExercise('axis-angle-to-quaternion', { seed: 3, level: 3 });
    expect(inRadians.prompt.tex, 'level 3 gives the angle in radians').toMatch(/\\pi/);
    // Axes (1, 2, 2)/3 give ninths in the matrices of the worked solutions.
    expect([5 / 9, -1 / 9, Math.sqrt(3) / 9, Math.sqrt(2) / 18].map(numberTex)).toEqual(['\\tfrac{5}{9}', '-\\tfrac{1}{9}', '\\tfrac{\\sqrt{3}}{9}', '\\tfrac{\\sqrt{2}}{18}']);
  });

  it('rejects bad arguments with typed errors', () => {
    expect(thrown(() => generateExercise('rotate' as never, { seed: 1 })).code).toBe('INVALID_ARGUMENT');
    expect(thrown(() => generateExercise('slerp', { level: 4 })).code).toBe('OUT_OF_RANGE');
    expect(thrown(() => generateExercise('slerp', { level: 1.5 })).code).toBe('OUT_OF_RANGE');
    expect(thrown(() => generateExercise('slerp', { seed: -1 })).code).toBe('INVALID_ARGUMENT');
    expect(thrown(() => generateExercise('slerp', { seed: 2 ** 32 })).code).toBe('INVALID_ARGUMENT');
    expect(thrown(() => generateExercise('slerp', { mode: 'steps' })).message).toMatch(/mode/);
  });
});

describe('checkAnswer', () => {
  it("accepts every type's own solution in each notation, for many seeds", () => {
    for (const type of EXERCISE_TYPES) {
      for (const level of [1, 2, 3]) {
        for (let seed = 0; seed < 30; seed++) {
          const ex = generateExercise(type, { seed, level });
          const r = checkAnswer(ex, solution(ex, seed));
          expect(r.correct && r.score === 1 && r.diagnosis === undefined, `${type} level ${level} seed ${seed}: ${JSON.stringify(r)}`).toBe(true);
        }
      }
    }
  });

  it('reads √2/2, sqrt(2)/2, 1/√2, fractions and lists in the stated order', () => {
    // rotate-vector needs a seed with a 90° turn about z: find one.
    let ex: Exercise | undefined;
    for (let seed = 0; !ex; seed++) {
      const e = generateExercise('axis-angle-to-quaternion', { seed, level: 1 });
      if (e.given[0].values.join() === '0,0,1' && e.given[1].values[1] === 90) ex = e;
    }
    for (const text of ['√2/2 + √2/2k', 'sqrt(2)/2 + sqrt(2)/2 k', '1/√2 + 1/√2 k', '(√2/2, [0, 0, √2/2])', '[0.7071, 0, 0, 0.7071]', '-√2/2 - √2/2 k']) {
      expect(checkAnswer(ex, text).correct, text).toBe(true);
    }
    expect(checkAnswer(ex, '[0, 0, √2/2, √2/2]').diagnosis?.code, 'w last where w comes first').toBe('component-order');
  });

  it('names each classic mistake with its code, words and step', () => {
    const cases: [string, Record<string, unknown>, (ex: Exercise) => string[], MistakeCode, MistakeCode[]][] = [
      // 90° about z, v = x: full angle turns by 180°, reversed order by −90°; v ⊥ z, so
      // q p q gives v back: "missing inverse" and "unchanged" both fit, the first leads.
      ['rotate-vector', { level: 1 }, () => ['(-1, 0, 0)'], 'full-angle', ['full-angle']],
      // −90° instead of 90°: the opposite sense leads, q⁻¹ p q (the same vector) second.
      ['rotate-vector', { level: 1 }, () => ['(0, -1, 0)'], 'opposite-sense', ['opposite-sense', 'reversed-order']],
      ['rotate-vector', { level: 1 }, () => ['(1, 0, 0)'], 'missing-inverse', ['missing-inverse', 'unchanged']],
    ];
    let found: Exercise | undefined;
    for (let seed = 0; !found; seed++) {
      const e = generateExercise('rotate-vector', { seed, level: 1 });
      if (e.given[0].values.join() === '0,0,1' && e.given[1].values[1] === 90 && e.given[2].values.join() === '1,0,0') found = e;
    }
    for (const [, , answer, code, all] of cases) {
      const r = checkAnswer(found, answer(found));
      expect(r.correct).toBe(false);
      expect(r.diagnosis?.code, answer(found)[0]).toBe(code);
      expect(r.diagnoses.map((d) => d.code)).toEqual(all);
      expect(r.diagnosis, 'diagnosis is diagnoses[0]').toEqual(r.diagnoses[0]);
      expect(r.parts[0].diagnoses).toEqual(r.diagnoses);
      expect(r.diagnosis?.message.startsWith(explain(code, found)), 'its own words first').toBe(true);
      // Every other mistake that fits is named, unless it shares the first one's explanation.
      const shared = explainPart(found, r.parts[0])[0].codes;
      for (const other of all.slice(1).filter((c) => !shared.includes(c))) expect(r.diagnosis?.message, 'names every mistake that fits').toContain(explain(other, found));
      for (const other of shared.slice(1)) expect(r.diagnosis?.message, 'said once').not.toContain(explain(other, found));
      expect(r.diagnosis?.step, 'points at a step').toMatch(/half-angle|qp|result/);
    }
    // inverse of q = w + xi (level 1): every part's mistake.
    const inv = generateExercise('inverse', { seed: 4, level: 1 });
    const q = Quaternion.fromWXYZ(...(inv.given[0].values as [number, number, number, number]));
    const n2 = q.normSquared();
    const c = q.conjugate();
    const r = checkAnswer(inv, [write(inv.parts[0], [-q.w, -q.x, -q.y, -q.z]), String(n2), write(inv.parts[2], [c.w, c.x, c.y, c.z])]);
    expect(r.parts.map((p) => p.diagnosis?.code)).toEqual(['sign-of-conjugate', 'norm-squared-for-norm', 'conjugate-for-inverse']);
    expect(r.score).toBe(0);
    const half = checkAnswer(inv, [write(inv.parts[0], [c.w, c.x, c.y, c.z]), String(Math.sqrt(n2)), '0']);
    expect(half.score, 'two of three parts right').toBeCloseTo(2 / 3);
    expect(half.correct).toBe(false);
    // q handed back for q* and for q⁻¹.
    const same = checkAnswer(inv, [write(inv.parts[0], [q.w, q.x, q.y, q.z]), String(Math.sqrt(n2)), write(inv.parts[2], [q.w, q.x, q.y, q.z])]);
    expect(same.parts.map((p) => p.diagnosis?.code)).toEqual(['unchanged', undefined, 'unchanged']);
  });

  it('treats −q as right for rotations and wrong for products', () => {
    const compose = generateExercise('compose', { seed: 2, level: 1 });
    const minus = compose.parts[0].solution.map((x) => -x);
    expect(checkAnswer(compose, write(compose.parts[0], minus)).correct).toBe(true);
    const multiply = generateExercise('multiply', { seed: 2, level: 1 });
    const negated = multiply.parts[0].solution.map((x) => -x);
    expect(checkAnswer(multiply, write(multiply.parts[0], negated)).correct).toBe(false);
  });

  it('returns a parse error with its position, not a verdict', () => {
    const ex = generateExercise('rotate-vector', { seed: 1, level: 1 });
    const r = checkAnswer(ex, '(1, 2');
    expect(r.parseError?.position).toBe(5);
    expect(r.parseError?.part).toBe(0);
    expect(r.parseError?.message).toMatch(/column 6/);
    expect(r.parts).toEqual([]);
    const steps = generateExercise('rotate-vector', { seed: 1, level: 1, mode: 'steps' });
    expect(checkAnswer(steps, [write(steps.parts[0], steps.parts[0].solution), '1 2 x']).parseError?.part, 'the second answer').toBe(1);
  });

  it('rejects what is not an exercise or not text', () => {
    const ex = generateExercise('slerp', { seed: 1 });
    expect(thrown(() => checkAnswer({} as Exercise, '1')).code).toBe('INVALID_ARGUMENT');
    expect(thrown(() => checkAnswer(ex, 5 as unknown as string)).code).toBe('INVALID_ARGUMENT');
    expect(thrown(() => previewAnswer(ex, '1', 3)).code).toBe('INVALID_ARGUMENT');
    const inverse = generateExercise('inverse', { seed: 1 });
    expect(thrown(() => checkAnswer(inverse, ['1', '2', '3', 'extra'])).message).toMatch(/3 part\(s\), got 4 answers/);
  });
});

describe('previewAnswer', () => {
  it('shows how an answer was read, or where it failed', () => {
    const q = generateExercise('axis-angle-to-quaternion', { seed: 1, level: 1 });
    expect(previewAnswer(q, '√2/2 + √2/2 k')).toEqual({ ok: true, values: [Math.SQRT1_2, 0, 0, Math.SQRT1_2], text: '0.7071 + 0.7071k' });
    const bad = previewAnswer(q, '1 + 2q');
    expect(bad.ok).toBe(false);
    expect(!bad.ok && bad.position).toBe(5);
    const angle = generateExercise('quaternion-to-axis-angle', { seed: 1, level: 1 });
    const read = previewAnswer(angle, '90', 0);
    expect(read.ok && read.text, 'a bare number is radians, and the preview says so').toMatch(/no unit: read as radians/);
    expect(previewAnswer(angle, '1.4142', 0), 'degrees to two decimals').toMatchObject({ ok: true, text: '1.4142 rad = 81.03° (no unit: read as radians)' });
    expect(previewAnswer(angle, '2π/3', 0), 'π says radians: no note').toMatchObject({ ok: true, text: '2.0944 rad = 120°' });
    const degrees = previewAnswer(angle, '90°', 0);
    expect(degrees.ok && degrees.values[0]).toBeCloseTo(Math.PI / 2, 12);
    const m = generateExercise('to-matrix', { seed: 1, level: 1 });
    const rows = previewAnswer(m, '1 0 0; 0 1 0; 0 0 1');
    expect(rows.ok && rows.text).toBe('1  0  0 ; 0  1  0 ; 0  0  1');
  });

  it('writes signs as a student reads them: U+2212, no "+ -", no "1i", no ASCII minus', () => {
    const q = generateExercise('axis-angle-to-quaternion', { seed: 1, level: 1 });
    const text = (ex: Exercise, t: string, part = 0) => {
      const p = previewAnswer(ex, t, part);
      return p.ok ? p.text : p.message;
    };
    expect(text(q, '-1 + 2i - 6j + 2k')).toBe('−1 + 2i − 6j + 2k');
    expect(text(q, '2 - i + 2j - 6k')).toBe('2 − i + 2j − 6k');
    expect(text(q, '-i - 0.5k')).toBe('−i − 0.5k');
    const rv = generateExercise('rotate-vector', { seed: 3, level: 1 });
    expect(text(rv, '(-2, -1, -2)')).toBe('(−2, −1, −2)');
    const angle = generateExercise('quaternion-to-axis-angle', { seed: 1, level: 1 });
    expect(text(angle, '-90°')).toBe('−90° = −1.5708 rad');
    const m = generateExercise('to-matrix', { seed: 1, level: 1 });
    expect(text(m, '0 -1 0; 1 0 0; 0 0 1')).toBe('0  −1  0 ; 1  0  0 ; 0  0  1');
    const samples: [Exercise, string][] = [
      [q, '-0.3827 - 0.9239k'], [q, '1 - i - j - k'], [q, '(-1, [-1, 1, -1])'], [q, '-1, -1, -1, -1'],
      [rv, '(-1, 0, -1)'], [angle, '-2π/3'], [angle, '-60'], [m, '-1 0 0; 0 -1 0; 0 0 1'],
    ];
    for (const [ex, t] of samples) {
      const shown = text(ex, t);
      expect(shown, t).not.toMatch(/\+ -|- -|\+ −|− −|-\d/);
      expect(shown, t).not.toMatch(/(^|[^\d.])1[ijk]/);
    }
  });
});

/** The first seed whose problem `wanted` accepts. */
function find(type: Exercise['type'], level: number, wanted: (ex: Exercise) => boolean, mode: 'final' | 'steps' = 'final'): Exercise {
  for (let seed = 0; seed < 10_000; seed++) {
    const ex = generateExercise(type, { seed, level, mode });
    if (wanted(ex)) return ex;
  }
  throw new Error(`no ${type} problem of that kind`);
}

describe('diagnoses and remarks', () => {
  it('follows through: a wrong part right for the own earlier answer earns half its credit', () => {
    // q = 1 + i: ‖q‖ given as 2 (the square), and q⁻¹ = q*/2² computed from it.
    const ex = find('inverse', 1, (e) => e.given[0].values.join() === '1,1,0,0');
    const r = checkAnswer(ex, ['1 - i', '2', '(1 - i)/4']);
    expect(r.parts.map((p) => p.credit)).toEqual([1, 0, 0.5]);
    expect(r.score).toBeCloseTo(1.5 / 3, 12);
    expect(r.correct).toBe(false);
    const follow = r.parts[2].remarks[0];
    expect(follow.code).toBe('follow-through');
    expect(follow.parts).toEqual(['norm']);
    expect(follow.message).toMatch(/the norm ‖q‖/);
    expect(r.remarks).toEqual([follow]);
  });

  it('says −q is the same rotation when it accepts it', () => {
    const ex = generateExercise('compose', { seed: 2, level: 1 });
    const r = checkAnswer(ex, write(ex.parts[0], ex.parts[0].solution.map((x) => -x)));
    expect(r.correct).toBe(true);
    expect(r.remarks.map((m) => m.code)).toEqual(['negated']);
    expect(r.remarks[0].message).toMatch(/q and −q are the two quaternions of every rotation/);
    expect(checkAnswer(ex, solution(ex)).remarks).toEqual([]);
  });

  it('accepts both arcs where q₁·q₂ = 0, and says so', () => {
    const ex = find('slerp', 2, (e) => {
      const [a, b] = [e.given[0].values, e.given[1].values];
      return Math.abs(a.reduce((s, x, k) => s + x * b[k], 0)) < 1e-9;
    });
    const q = (k: number) => Quaternion.fromWXYZ(...(ex.given[k].values as [number, number, number, number]));
    const u = ex.given[2].values[0];
    for (const negate of [1, -1]) {
      // slerp toward q₂ or −q₂, with the seed's own formula (no shortest-path flip)
      const a = q(0).toArray('wxyz');
      const b = q(1).toArray('wxyz').map((x) => negate * x);
      const omega = Math.acos(Math.max(-1, Math.min(1, a.reduce((s, x, k) => s + x * b[k], 0))));
      const value = a.map((x, k) => (x * Math.sin((1 - u) * omega) + b[k] * Math.sin(u * omega)) / Math.sin(omega));
      const r = checkAnswer(ex, write(ex.parts[0], value));
      expect(r.correct, `toward ${negate > 0 ? '' : '−'}q₂`).toBe(true);
      expect(r.remarks.map((m) => m.code)).toContain('equal-arcs');
    }
  });

  it('names the convention a reversed order, a transpose or a reversed cross product amounts to', () => {
    expect(explain('reversed-order', { type: 'rotate-vector' })).toMatch(/passive/);
    expect(explain('reversed-order', { type: 'compose' })).toMatch(/q = q₁q₂: q₂ is applied first, then q₁/);
    expect(explain('transpose')).toMatch(/transposed matrix.*passive/);
    expect(explain('cross-sign')).toMatch(/JPL/);
    expect(explain('full-angle', { type: 'slerp' }), 'slerp has its own words').toMatch(/ω = arccos\(q₁·q₂\) is already/);
    expect(explain('full-angle', { type: 'slerp' })).not.toMatch(/q p q⁻¹/);
  });

  it('states the compose convention in the prompt and checks q₁q₂', () => {
    const ex = generateExercise('compose', { seed: 3, level: 3 });
    expect(ex.prompt.text).toMatch(/q₂ is applied first, then q₁.*q = q₁q₂/);
    const [q1, q2] = [0, 1].map((k) => Quaternion.fromWXYZ(...(ex.given[k].values as [number, number, number, number])));
    const right = q1.mul(q2).toArray('wxyz');
    expect(checkAnswer(ex, write(ex.parts[0], right)).correct).toBe(true);
    const reversed = checkAnswer(ex, write(ex.parts[0], q2.mul(q1).toArray('wxyz')));
    expect(reversed.diagnosis?.code).toBe('reversed-order');
  });
});

describe('the student\'s reports (issue 14)', () => {
  const codes = (r: ReturnType<typeof checkAnswer>, k = 0) => r.parts[k].diagnoses.map((d) => d.code);

  it('names the other sense and a quaternion that is not unit (axis-angle-to-quaternion seed 0: −90° about y)', () => {
    const ex = generateExercise('axis-angle-to-quaternion', { seed: 0, level: 1 });
    expect(ex.given[0].values).toEqual([0, 1, 0]);
    expect(ex.given[1].values[1]).toBe(-90);
    const other = checkAnswer(ex, '0.7071 + 0.7071j');
    expect(other.correct).toBe(false);
    expect(other.diagnosis?.code).toBe('opposite-sense');
    expect(other.diagnosis?.step).toBe('half-angle');
    expect(other.diagnosis?.message).toMatch(/turns the other way: it is the rotation by \+90° where −90° was asked/);
    const big = checkAnswer(ex, '1.4142 - 1.4142j');
    expect(big.correct).toBe(false);
    expect(codes(big)).toEqual(['not-unit']);
    expect(big.diagnosis?.message).toMatch(/not a unit quaternion/);
    expect(codes(checkAnswer(ex, '0.7 - 0.7j')), 'rounded too far: not a wrong norm').toEqual(['rounded-too-far']);
  });

  it('names the order first for q₂q₁ in multiply (seed 1), once', () => {
    const ex = generateExercise('multiply', { seed: 1, level: 1 });
    const [q1, q2] = [0, 1].map((k) => Quaternion.fromWXYZ(...(ex.given[k].values as [number, number, number, number])));
    expect(q1.toArray('wxyz')).toEqual([1, 2, 0, 0]);
    expect(q2.toArray('wxyz')).toEqual([-2, 2, 2, -2]);
    const r = checkAnswer(ex, write(ex.parts[0], q2.mul(q1).toArray('wxyz')));
    expect(codes(r)).toEqual(['reversed-order']);
    expect(r.diagnosis?.message).toMatch(/^Your answer is q₂q₁: quaternion products do not commute/);
    expect(r.diagnosis?.message, 'the cross product named as the same thing').toMatch(/v′ × v instead of v × v′/);
  });

  it('names a rotated vector of another length, and the inverse rotation in compose and slerp', () => {
    const rv = generateExercise('rotate-vector', { seed: 7, level: 1 });
    expect(codes(checkAnswer(rv, '(4, -2, -4)'))).toEqual(['length-changed']);
    for (const type of ['compose', 'slerp'] as const) {
      let named = 0;
      for (let seed = 0; seed < 20; seed++) {
        const ex = generateExercise(type, { seed, level: 2 });
        const [w, x, y, z] = ex.parts[0].solution;
        const r = checkAnswer(ex, write(ex.parts[0], [w, -x, -y, -z]));
        if (r.correct) continue; // a half turn: q* = −q
        expect(codes(r), `${type} seed ${seed}`).toContain('opposite-sense');
        named++;
      }
      expect(named, type).toBeGreaterThan(10);
    }
  });

  it('explains each wrong part of inverse: the norm ‖q‖² and the inverse q*/‖q‖', () => {
    const ex = find('inverse', 2, (e) => e.given[0].values.join() === '1,1,1,0');
    const r = checkAnswer(ex, ['1 - i - j', '3', '(1 - i - j)/√3']);
    expect(r.parts.map((p) => p.correct)).toEqual([true, false, false]);
    expect(codes(r, 1)).toEqual(['norm-squared-for-norm']);
    expect(codes(r, 2)).toEqual(['norm-for-norm-squared']);
    expect(r.parts[1].diagnosis?.message).toMatch(/^Your answer is ‖q‖², the squared norm/);
    expect(r.diagnoses.map((d) => d.code)).toEqual(['norm-squared-for-norm', 'norm-for-norm-squared']);
  });

  it('puts no codes in any message, and starts each with what the answer is', () => {
    const all: MistakeCode[] = [];
    for (const type of EXERCISE_TYPES) {
      for (let seed = 0; seed < 30; seed++) {
        const ex = generateExercise(type, { seed, level: 1 + (seed % 3) });
        // Answers near the solution, scaled and conjugated: whatever the checker names.
        for (const f of [(v: number[]) => v.map((x) => 2 * x), (v: number[]) => v.map((x, k) => (k ? -x : x)), (v: number[]) => [...v].reverse()]) {
          const r = checkAnswer(ex, ex.parts.map((p) => write(p, f(p.solution))));
          for (const d of r.diagnoses) {
            expect(d.message, `${type} seed ${seed} ${d.code}`).not.toMatch(/[a-z]+-[a-z]+:/);
            all.push(d.code);
          }
        }
      }
    }
    expect(new Set(all).size, 'many codes seen').toBeGreaterThan(8);
    for (const type of EXERCISE_TYPES) {
      for (const code of ['not-unit', 'opposite-sense', 'reversed-order', 'norm-squared-for-norm', 'norm-for-norm-squared', 'cross-sign'] as MistakeCode[]) {
        expect(explain(code, { type }), `${type} ${code}`).toMatch(/^Your /);
      }
    }
    expect(explain('norm-for-norm-squared')).not.toMatch(/source/);
  });
});

describe('forged and revived exercises (issue 11.3)', () => {
  const codeOf = (f: () => unknown) => thrown(f).code;

  it('refuses a forged exercise with INVALID_ARGUMENT naming the field, and the core still works', () => {
    const forged = { type: 5, seed: 1, level: 1, mode: 'final', parts: [] } as unknown as Exercise;
    const e = thrown(() => checkAnswer(forged, []));
    expect(e.code).toBe('INVALID_ARGUMENT');
    expect(e.message).toMatch(/exercise\.type/);
    const p = thrown(() => previewAnswer({ parts: [{ answer: 7 }] } as unknown as Exercise, '1'));
    expect(p.code).toBe('INVALID_ARGUMENT');
    expect(p.message).toMatch(/exercise\.type/);
    const big = thrown(() => checkAnswer({ type: { length: 1e8 }, seed: 1, level: 1, mode: 'final', parts: [] } as unknown as Exercise, '1'));
    expect(big.message).toMatch(/exercise\.type must be one of .*got an object/);
    for (const [field, patch] of [
      ['seed', { seed: 1.5 }],
      ['seed', { seed: -1 }],
      ['seed', { seed: 2n }],
      ['level', { level: 4 }],
      ['level', { level: '1' }],
      ['mode', { mode: 'steps' }],
      ['mode', { mode: Symbol('final') }],
    ] as const) {
      const ex = { ...generateExercise('slerp', { seed: 1 }), ...patch } as unknown as Exercise;
      const err = thrown(() => checkAnswer(ex, '1'));
      expect([err.code, err.message.includes(`exercise.${field}`)], `${field}: ${err.message}`).toEqual(['INVALID_ARGUMENT', true]);
    }
    const ex = generateExercise('rotate-vector', { seed: 7, level: 1 });
    expect(checkAnswer(ex, solution(ex)).correct, 'the core still checks').toBe(true);
  });

  it('does not grow the text module\'s memory for a type that claims a length of 1e8', () => {
    const memory = () => textModule.get().memory.buffer.byteLength;
    const before = memory();
    const forged = { type: { length: 1e8 }, seed: 1, level: 1, mode: 'final', parts: [] } as unknown as Exercise;
    for (let k = 0; k < 50; k++) expect(thrown(() => checkAnswer(forged, '1')).code).toBe('INVALID_ARGUMENT');
    for (let k = 0; k < 50; k++) expect(thrown(() => previewAnswer(forged, '1')).code).toBe('INVALID_ARGUMENT');
    expect(memory(), 'nothing reached wasm').toBe(before);
  });

  it('checks a JSON-revived exercise as the real one, and never against solutions it carries', () => {
    const ex = generateExercise('multiply', { seed: 9, level: 2 });
    const revived = JSON.parse(JSON.stringify(ex)) as Exercise;
    expect(checkAnswer(revived, solution(ex))).toEqual(checkAnswer(ex, solution(ex)));
    const forged = { ...revived, parts: revived.parts.map((p) => ({ ...p, solution: [9, 9, 9, 9], answer: 'number' as const })) };
    expect(checkAnswer(forged, '9 + 9i + 9j + 9k').correct, 'a forged solution is not the solution').toBe(false);
    expect(checkAnswer(forged, solution(ex)).correct).toBe(true);
    expect(previewAnswer(forged, '1 + i').ok, 'read as the real part (a quaternion), not as the forged kind').toBe(true);
  });
});

describe('argument types of the exercise functions (issue 11.4)', () => {
  const cyclic: Record<string, unknown> = Object.create(null) as Record<string, unknown>;
  cyclic.self = cyclic;
  const bad = [null, 2n, Symbol('x'), Object.create(null), cyclic];

  it('throws INVALID_ARGUMENT naming the argument, never a TypeError', () => {
    const ex = generateExercise('slerp', { seed: 1 });
    for (const value of bad) {
      const what = typeof value === 'symbol' ? 'a Symbol' : typeof value;
      const calls: [string, () => unknown][] = [
        ['exercise type', () => generateExercise(value as never)],
        ['seed', () => generateExercise('multiply', { seed: value as never })],
        ['level', () => generateExercise('multiply', { level: value as never })],
        ['mode', () => generateExercise('multiply', { mode: value as never })],
        ['exercise', () => checkAnswer(value as never, '1')],
        ['the answer', () => checkAnswer(ex, value as never)],
        ['exercise', () => previewAnswer(value as never, '1')],
        ['the answer', () => previewAnswer(ex, value as never)],
        ['part', () => previewAnswer(ex, '1', value as never)],
        ['the mistake code', () => explain(value as never)],
        ['exercise', () => explain('full-angle', value as never)],
      ];
      // Any object is options (its missing fields take their defaults).
      if (typeof value !== 'object' || value === null) calls.push(['options', () => generateExercise('multiply', value as never)]);
      for (const [name, call] of calls) {
        const e = thrown(call);
        expect(e, `${name} = ${what}`).toBeInstanceOf(QuatError);
        expect([e.code, e.message.includes(name)], `${name} = ${what}: ${e.message}`).toEqual(['INVALID_ARGUMENT', true]);
      }
    }
    for (const [name, call] of [
      ['exercise type', () => generateExercise(undefined as never)],
      ['exercise', () => checkAnswer(undefined as never, '1')],
      ['the answer', () => checkAnswer(ex, undefined as never)],
      ['the answer', () => previewAnswer(ex, undefined as never)],
      ['the mistake code', () => explain(undefined as never)],
    ] as [string, () => unknown][]) {
      const e = thrown(call);
      expect([e.code, e.message.includes(name)], `${name} = undefined: ${e.message}`).toEqual(['INVALID_ARGUMENT', true]);
    }
    expect(thrown(() => explain('no-such-code' as MistakeCode)).code).toBe('INVALID_ARGUMENT');
    expect(thrown(() => generateExercise('multiply', { level: 7 })).code, 'a number out of range').toBe('OUT_OF_RANGE');
    expect(Number.isInteger(randomSeed())).toBe(true);
  });
});

describe('the exercises page', () => {
  it('documents every mistake code, every remark code and the fields of a verdict', async () => {
    const { readFileSync } = await import('node:fs');
    const page = readFileSync(new URL('../../web/site/exercises.html', import.meta.url), 'utf8');
    const codes: MistakeCode[] = [
      'full-angle', 'half-angle', 'degrees-as-radians', 'unnormalized-axis', 'reversed-order', 'conjugate-for-inverse',
      'component-order', 'cross-sign', 'sin-cos-swapped', 'missing-cross', 'dot-sign', 'sign-of-conjugate',
      'norm-squared-for-norm', 'norm-for-norm-squared', 'transpose', 'lerp-for-slerp', 'long-way', 'swapped-weights',
      'opposite-sense', 'unchanged', 'missing-inverse', 'componentwise-product', 'degrees-in-weights',
      'unnormalized-quaternion', 'added-instead-of-multiplied', 'norm-without-scalar', 'componentwise-reciprocal',
      'not-unit', 'length-changed', 'rounded-too-far',
    ];
    for (const code of codes) {
      expect(explain(code).length, `${code} has words`).toBeGreaterThan(20);
      expect(page, `${code} on the page`).toContain(`<code>${code}</code>`);
    }
    for (const field of ['negated', 'equal-arcs', 'follow-through', 'outside-range', 'normalized', 'read-back', 'diagnoses', 'remarks', 'parts[k].credit']) expect(page).toContain(`<code>${field}</code>`);
  });
});

describe("the reviewer's student (opposite turns, bare angles, ranges, ambiguous answers)", () => {
  const q4 = (v: readonly number[]) => Quaternion.fromWXYZ(v[0], v[1], v[2], v[3]);
  const qText = (q: Quaternion) => `${q.w} + ${q.x}i + ${q.y}j + ${q.z}k`;
  const vText = (v: readonly number[]) => `(${v.join(', ')})`;

  it('rotate-vector seed 7 in steps: q* p and the opposite v′ are the other sense, with follow-through', () => {
    const ex = generateExercise('rotate-vector', { seed: 7, level: 1, mode: 'steps' });
    const axis = ex.given.find((g) => g.name === 'axis')!.values as [number, number, number];
    const q = Quaternion.fromAxisAngle(axis, ex.given.find((g) => g.name === 'angle')!.values[0]);
    const p = Quaternion.fromScalarVector(0, ex.given.find((g) => g.name === 'v')!.values as [number, number, number]);
    const qp = q.conjugate().mul(p);
    const opposite = qp.mul(q); // (q* p)(q*)⁻¹ for a unit q
    const r = checkAnswer(ex, [qText(qp), vText([opposite.x, opposite.y, opposite.z])]);
    expect(r.parts[0].diagnoses.map((d) => [d.code, d.step])).toContainEqual(['opposite-sense', 'half-angle']);
    expect(r.parts[0].diagnoses.find((d) => d.code === 'opposite-sense')!.message).toMatch(/^Your q p is q\* p: q built for the other sense, by −θ instead of θ/);
    expect(r.parts[1].diagnoses.map((d) => d.code).slice(0, 2)).toEqual(['opposite-sense', 'reversed-order']);
    const [first, ...rest] = explainPart(ex, r.parts[1]);
    expect(first.codes).toEqual(['opposite-sense', 'reversed-order']);
    expect(first.message).toBe('Your v′ is turned the other way: by −θ instead of θ (the same as q⁻¹ p q, the frame turned instead of the vector). Check the sign of sin θ/2 in q, and keep q on the left: q p q⁻¹.');
    expect(rest.map((g) => g.message).join(' '), 'said once').not.toMatch(/passive/);
    expect(r.parts[1].credit, 'consistent with their own q p and their own q*').toBe(0.5);
    expect(r.parts[1].remarks.map((m) => m.code)).toEqual(['follow-through']);
    // The v′ of the opposite turn alone: no half credit, and the same one explanation.
    const alone = checkAnswer(ex, [qText(q.mul(p)), vText([opposite.x, opposite.y, opposite.z])]);
    expect(alone.parts[1].credit).toBe(0);
    expect(alone.parts[1].diagnosis!.message).toMatch(/^Your v′ is turned the other way: by −θ instead of θ/);
  });

  it('rotate-vector seed 7 level 2 (v ⊥ axis): p q and q* p are the same answer, said once', () => {
    const ex = generateExercise('rotate-vector', { seed: 7, level: 2, mode: 'steps' });
    const axis = ex.given.find((g) => g.name === 'axis')!.values as [number, number, number];
    const v = ex.given.find((g) => g.name === 'v')!.values as [number, number, number];
    expect(axis[0] * v[0] + axis[1] * v[1] + axis[2] * v[2], 'v ⊥ axis').toBe(0);
    const q = Quaternion.fromAxisAngle(axis, ex.given.find((g) => g.name === 'angle')!.values[0]);
    const qp = q.conjugate().mul(Quaternion.fromScalarVector(0, v));
    const r = checkAnswer(ex, [qText(qp), '(0, 0, 0)']);
    expect(r.parts[0].diagnoses.map((d) => d.code)).toEqual(['cross-sign', 'opposite-sense']);
    const groups = explainPart(ex, r.parts[0]);
    expect(groups.map((g) => g.codes)).toEqual([['cross-sign', 'opposite-sense']]);
    expect(groups[0].message).toMatch(/^Here p q and q\* p are the same quaternion \(v is perpendicular to the axis\), so this answer fits either slip/);
    expect(r.parts[0].diagnosis!.message).not.toMatch(/also fits/);
  });

  it('says no composition (q₁q₂) in any rotate-vector explanation', () => {
    // Every code the rotate-vector checker can give (crate/src/exercise/generate.rs, check.rs).
    const codes = 'full-angle degrees-as-radians unnormalized-axis reversed-order conjugate-for-inverse component-order cross-sign opposite-sense unchanged missing-inverse not-unit length-changed'.split(' ') as MistakeCode[];
    for (const code of codes) {
      for (const part of ['qp', 'result']) expect(explain(code, { type: 'rotate-vector' }, { part }), code).not.toMatch(/q₁|q₂/);
    }
  });

  it('quaternion-to-axis-angle seed 9: a bare 60 is an angle with no unit, and 300° about −n is right with a remark', () => {
    const ex = generateExercise('quaternion-to-axis-angle', { seed: 9, level: 2 });
    const [theta, n] = [ex.parts[0].solution[1], ex.parts[1].solution];
    expect(theta).toBeCloseTo(60, 9);
    const bare = checkAnswer(ex, ['60', vText(n)]);
    expect(bare.parts[0].diagnosis?.code).toBe('degrees-as-radians');
    expect(bare.parts[0].diagnosis?.message).toBe('Your angle has no unit, so it is read as radians: 60 means 60 rad (3437.75°). Write 60° (or π/3).');
    expect(bare.parts[0].diagnosis?.message).not.toMatch(/sin|cos/);
    const wide = checkAnswer(ex, ['300°', vText(n.map((x) => -x))]);
    expect(wide.correct).toBe(true);
    expect(wide.remarks.map((m) => [m.code, m.message])).toEqual([
      ['outside-range', 'The same rotation: 300° about −n is 60° about n. The question asks for an angle from 0° to 180°: write 60° about n.'],
    ]);
    const over = checkAnswer(ex, ['420°', vText(n)]);
    expect(over.correct && over.remarks[0]?.message).toBe('The same rotation: 420° about n is 60° about n. The question asks for an angle from 0° to 180°: write 60°.');
    expect(checkAnswer(ex, ['60°', vText(n)]).remarks, 'in range: no remark').toEqual([]);
  });

  it('compose seed 3 (a half turn q₂): q₂q₁ that is also q₁*q₂* is said once, with why', () => {
    const ex = generateExercise('compose', { seed: 3, level: 2 });
    expect(ex.given.find((g) => g.name === 'angle2')!.values[1]).toBe(180);
    const r = checkAnswer(ex, '-√2/2 i - √2/2 j');
    expect(r.parts[0].diagnoses.map((d) => d.code)).toEqual(['reversed-order', 'opposite-sense']);
    const groups = explainPart(ex, r.parts[0]);
    expect(groups).toHaveLength(1);
    // The coincidence that holds: q₂q₁ is a half turn, so it is q₁*q₂* (not (q₁q₂)*).
    expect(groups[0].message).toMatch(/^Here q₂q₁ is the same rotation as q₁\*q₂\*: your q₂q₁ is a half turn \(its real part is 0\)/);
    expect(groups[0].message).toMatch(/So this answer fits either slip: /);
    expect(r.diagnosis!.message, 'no second explanation').not.toMatch(/also fits/);
  });
});
