// Issue 18, sections 2 and 3: the words of the feedback are true of the student's answer and
// blame the part where the mistake is; a wrong rotation no mistake explains is read back.
import { beforeAll, describe, expect, it } from 'vitest';
import { explainPart } from '../../web/src/core/exercise.js';
import { solutionSteps } from '../../web/src/elements/exercise/solution.js';
import { Quaternion, checkAnswer, explain, generateExercise, init } from '../../web/src/index.js';

beforeAll(async () => {
  await init();
});

const qText = (q: readonly number[]) => `${q[0]} + ${q[1]}i + ${q[2]}j + ${q[3]}k`;
const vText = (v: readonly number[]) => `(${v.join(', ')})`;

describe('merged and form-specific words', () => {
  it('compose seed 2 level 2: q₂q₁ is a half turn, so it is q₁*q₂*, and the words say so', () => {
    const ex = generateExercise('compose', { seed: 2, level: 2 });
    const r = checkAnswer(ex, '0.7071j + 0.7071k');
    expect(r.parts[0].diagnoses.map((d) => [d.code, d.form])).toEqual([
      ['reversed-order', undefined],
      ['opposite-sense', 'both'],
    ]);
    const groups = explainPart(ex, r.parts[0]);
    expect(groups).toHaveLength(1);
    expect(groups[0].message).toMatch(/^Here q₂q₁ is the same rotation as q₁\*q₂\*: your q₂q₁ is a half turn \(its real part is 0\)/);
    expect(groups[0].message).not.toMatch(/inverse rotation/);
    // The claim holds: q₂q₁ and q₁*q₂* are the same rotation here, (q₁q₂)* is not.
    const q = (n: string) => Quaternion.fromAxisAngle(ex.given.find((g) => g.name === `axis${n}`)!.values as [number, number, number], ex.given.find((g) => g.name === `angle${n}`)!.values[0]);
    const [q1, q2] = [q('1'), q('2')];
    const same = (a: Quaternion, b: Quaternion) => Math.abs(Math.abs(a.dot(b)) - 1) < 1e-9;
    expect(same(q2.mul(q1), q1.conjugate().mul(q2.conjugate()))).toBe(true);
    expect(same(q2.mul(q1), q1.mul(q2).conjugate())).toBe(false);
  });

  it('compose: one factor with the opposite or the full angle is named for that factor', () => {
    const ex = generateExercise('compose', { seed: 0, level: 2 });
    const q = (n: string, k = 1) => Quaternion.fromAxisAngle(ex.given.find((g) => g.name === `axis${n}`)!.values as [number, number, number], k * ex.given.find((g) => g.name === `angle${n}`)!.values[0]);
    const one = checkAnswer(ex, qText(q('1').mul(q('2').conjugate()).toArray('wxyz')));
    expect(one.diagnosis?.message).toMatch(/^Your quaternion is q₁q₂\*: q₂ taken with the opposite angle/);
    const full = checkAnswer(ex, qText(q('1', 2).mul(q('2')).toArray('wxyz')));
    expect(full.diagnoses.map((d) => [d.code, d.form])).toContainEqual(['full-angle', 'q1']);
    expect(full.diagnoses.find((d) => d.code === 'full-angle')!.message).toMatch(/^Your quaternion is q₁′q₂ with q₁′ built from the full angle θ₁/);
  });

  it('inverse: q/‖q‖², −q/‖q‖² and (−s, v)/‖q‖² are named in the inverse, not as the conjugate', () => {
    const ex = generateExercise('inverse', { seed: 13, level: 3 });
    expect(ex.given[0].values).toEqual([-1, 3, 3, 3]);
    const r = checkAnswer(ex, ['-1 - 3i - 3j - 3k', '√28', '(-1 + 3i + 3j + 3k)/28']);
    expect(r.parts[0].correct).toBe(true);
    expect(r.parts[2].diagnosis?.message).toMatch(/^Your inverse is q\/‖q‖²: q divided by its squared norm without conjugating it first/);
    expect(r.parts[2].diagnosis?.step).toBe('inverse');
    const all = checkAnswer(ex, ['-1 - 3i - 3j - 3k', '√28', '(1 - 3i - 3j - 3k)/28']);
    expect(all.parts[2].diagnosis?.message).toMatch(/^Your inverse is −q\/‖q‖²: every sign of q flipped/);
    const scalar = checkAnswer(ex, ['-1 - 3i - 3j - 3k', '√28', '(1 + 3i + 3j + 3k)/28']);
    expect(scalar.parts[2].diagnosis?.message).toMatch(/^Your inverse is \(−s, v\)\/‖q‖²: the real part negated instead/);
  });

  it('inverse seed 13 level 3: /27 is wrong, two decimals are rounded too far, with the number', () => {
    const ex = generateExercise('inverse', { seed: 13, level: 3 });
    expect(checkAnswer(ex, ['-1 - 3i - 3j - 3k', '√28', '(-1-3i-3j-3k)/27']).parts[2].correct).toBe(false);
    const r = checkAnswer(ex, ['-1 - 3i - 3j - 3k', '√28', '-0.04 - 0.11i - 0.11j - 0.11k']);
    expect(r.parts[2].diagnosis?.code).toBe('rounded-too-far');
    // The number rounded furthest: −0.04 for −1/28 = −0.0357 (−0.11 for −0.1071 is nearer).
    expect(r.parts[2].diagnosis?.message).toBe('Your answer is right but for the rounding: your −0.04 is −0.0357 rounded too far. Keep three significant figures, or write the exact value (√2/2, 1/3).');
    // 0.7 for √2/2 (axis-angle-to-quaternion seed 0: −90° about y).
    const aa = generateExercise('axis-angle-to-quaternion', { seed: 0, level: 1 });
    expect(checkAnswer(aa, '0.7 - 0.7j').diagnosis?.message).toMatch(/^Your answer is right but for the rounding: your (−)?0\.7 is (−)?√2\/2 = (−)?0\.7071 rounded too far/);
  });

  it('the full-angle words say that only v⊥ turns, by θ/2 in each product', () => {
    const words = explain('full-angle');
    expect(words).not.toMatch(/each factor turns v by θ\/2/);
    expect(words).toMatch(/perpendicular to n turns by θ\/2 in q p and by θ\/2 again in \(q p\) q⁻¹/);
  });

  it('to-matrix with the full angle: the matrix of q²', () => {
    const ex = generateExercise('to-matrix', { seed: 0, level: 1 });
    const [w, x, y, z] = ex.given[0].values;
    const q = Quaternion.fromWXYZ(w, x, y, z);
    const m = q.mul(q).toMatrix4(); // column-major 4×4
    const rows = [0, 1, 2].map((r) => [0, 1, 2].map((c) => m[c * 4 + r]).join(' ')).join('; ');
    const r = checkAnswer(ex, rows);
    expect(r.diagnoses.map((d) => d.code)).toContain('full-angle');
    expect(r.diagnoses.find((d) => d.code === 'full-angle')!.message).toMatch(/^Your matrix turns by 2θ, twice the turn of q: it is the matrix of q²/);
  });
});

describe('the part that must change', () => {
  it('quaternion-to-axis-angle: 60° about −n blames the axis; −60° about n the angle', () => {
    const ex = generateExercise('quaternion-to-axis-angle', { seed: 9, level: 2 });
    const [theta, n] = [ex.parts[0].solution[1], ex.parts[1].solution];
    const axis = checkAnswer(ex, [`${theta}°`, vText(n.map((c) => -c))]);
    expect(axis.parts.map((p) => p.correct)).toEqual([true, false]);
    expect(axis.parts[1].diagnosis?.message).toMatch(/^Your axis points the other way: it is −n/);
    expect(axis.parts[1].diagnosis?.message).not.toMatch(/Flip the sign of one of them/);
    const angle = checkAnswer(ex, [`${-theta}°`, vText(n)]);
    expect(angle.parts.map((p) => p.correct)).toEqual([false, true]);
    expect(angle.parts[0].diagnosis?.message).toMatch(/^Your angle has the wrong sign/);
  });

  it('slerp seed 0 level 2 (q₁·q₂ = 0): the equal-arcs remark only on a right answer', () => {
    const ex = generateExercise('slerp', { seed: 0, level: 2 });
    expect(checkAnswer(ex, '1').remarks.map((m) => m.code)).not.toContain('equal-arcs');
    expect(checkAnswer(ex, qText(ex.parts[0].solution)).remarks.map((m) => m.code)).toEqual(['equal-arcs']);
  });

  it('slerp seed 1 level 3: ω = arccos(q₁·(−q₂)) after the negation', () => {
    const ex = generateExercise('slerp', { seed: 1, level: 3 });
    const omega = solutionSteps(ex).find((s) => s.id === 'omega')!;
    expect(omega.tex).toMatch(/^\\omega = \\arccos\(q_1\\cdot\(-q_2\)\) = 60\^\\circ/);
  });
});

describe('rotate-vector steps: the same rotation written otherwise', () => {
  it('accepts (−q) p (seed 1, level 1) and (q/‖q‖) p (seed 1, level 3), and says why', () => {
    const ex = generateExercise('rotate-vector', { seed: 1, level: 1, mode: 'steps' });
    const r = checkAnswer(ex, [qText(ex.parts[0].solution.map((c) => -c)), vText(ex.parts[1].solution)]);
    expect(r.correct).toBe(true);
    expect(r.parts[0].remarks.map((m) => m.message)).toEqual([
      'Your q p is (−q) p: −q is the same rotation as q (a turn by θ ± 360°, as −90° for 270°, gives −q), and the signs cancel in (−q) p (−q)⁻¹, so it is right too. For v′, multiply on the right by (−q)⁻¹ = −q⁻¹.',
    ]);
    const three = generateExercise('rotate-vector', { seed: 1, level: 3, mode: 'steps' });
    const norm = Math.hypot(...three.given[0].values);
    const unit = checkAnswer(three, [qText(three.parts[0].solution.map((c) => c / norm)), vText(three.parts[1].solution)]);
    expect(unit.correct).toBe(true);
    expect(unit.parts[0].remarks.map((m) => m.code)).toEqual(['normalized']);
    expect(unit.parts[0].remarks[0].message).toMatch(/^Your q p is \(q\/‖q‖\) p: q\/‖q‖ is the same rotation as q, since ‖q‖ cancels in q p q⁻¹/);
  });
});

describe('read-back of a wrong rotation no mistake explains', () => {
  it('says which rotation a quaternion is, why a matrix is none, and how a vector was turned', () => {
    const aa = generateExercise('axis-angle-to-quaternion', { seed: 0, level: 1 });
    const q = checkAnswer(aa, '0.5 - 0.8660254k');
    expect(q.diagnoses).toEqual([]);
    expect(q.remarks.map((m) => [m.code, m.message])).toEqual([['read-back', 'Your q is the rotation by 120° about −z.']]);
    const big = checkAnswer(aa, '1 - 1.7320508k');
    expect(big.remarks.find((m) => m.code === 'read-back')?.message).toBe('Your q has norm 2, so it is no rotation quaternion; divided by its norm it is the rotation by 120° about −z.');
    const tm = generateExercise('to-matrix', { seed: 0, level: 1 });
    expect(checkAnswer(tm, '2 0 0; 0 1 0; 0 0 1').remarks[0]?.message).toBe("Your matrix is not a rotation: its columns are not unit vectors (a rotation's columns are the turned x, y, z axes, each of length 1).");
    expect(checkAnswer(tm, '-1 0 0; 0 1 0; 0 0 1').remarks[0]?.message).toBe('Your matrix is not a rotation: its determinant is −1, so it mirrors as well as turns.');
    const rv = generateExercise('rotate-vector', { seed: 7, level: 1 });
    const axis = rv.given.find((g) => g.name === 'axis')!.values as [number, number, number];
    const v = rv.given.find((g) => g.name === 'v')!.values as [number, number, number];
    const turned = Quaternion.fromAxisAngle(axis, Math.PI / 4).rotate(v);
    const r = checkAnswer(rv, vText(turned));
    expect(r.remarks.map((m) => m.code)).toEqual(['read-back']);
    expect(r.remarks[0].message).toMatch(/^Your v′ is v turned by 45° about the axis [−]?[xyz]\.$/);
    // quaternion-to-axis-angle: an angle and axis no mistake explains, as the quaternion they give.
    const qa = generateExercise('quaternion-to-axis-angle', { seed: 0, level: 1 });
    const pair = checkAnswer(qa, ['45°', '(0, 0, 1)']);
    expect(pair.remarks.map((m) => m.message)).toEqual(['Your angle and axis are the turn whose unit quaternion is 0.9239 + 0.3827k (cos θ/2 + sin θ/2 · n, taken with w ≥ 0): compare it with q/‖q‖, or with −q/‖q‖ (the same rotation).']);
  });
});

describe('words true where w < 0', () => {
  it('quaternion-to-axis-angle seed 9 level 2 (w < 0): the axis words do not send the student to q’s own vector part', () => {
    const ex = generateExercise('quaternion-to-axis-angle', { seed: 9, level: 2 });
    expect(ex.given[0].values[0], 'w < 0: −n is along the vector part of q as given').toBeLessThan(0);
    const n = ex.parts[1].solution;
    const message = checkAnswer(ex, ['60°', vText(n.map((c) => -c))]).parts[1].diagnosis!.message;
    expect(message).not.toMatch(/n is the vector part of q divided/);
    expect(message).toMatch(/Take the axis from the quaternion with w ≥ 0 \(q, or −q if w < 0: the same rotation\)/);
  });
});
