// The live formula panel of <quatlab-slerp>: the slerp formula with the values of
// one evaluation, all read from the core's trace. Only TeX built here from numbers and
// fixed text is rendered (never attribute text).
import { type SlerpTrace, toDegrees } from '../../index.js';
import { type Numbers, degreesTex, degreesText, significantText } from '../../core/format.js';
import { tex } from '../shared/tex.js';

/** The panel's HTML for a trace. Rows carry `data-term` (q1, q2, dot, negated, omega, sin, weights, result, note). */
export function formulaHtml(t: SlerpTrace, n: Numbers): string {
  const rows: string[] = [];
  const num = (x: number) => (x !== 0 && Math.abs(x) < 0.5 * 10 ** -n.precision ? n.small(x) : n.num(x));
  const row = (term: string, source: string, aside = '') =>
    rows.push(`<p class="row" data-term="${term}">${tex(source)}${aside ? ` <span class="aside">${aside}</span>` : ''}</p>`);
  const note = (text: string) => rows.push(`<p class="row explain" data-term="note">${text}</p>`);
  const q2 = t.negated ? '(-q_2)' : 'q_2';

  rows.push(
    `<div class="general">${tex(
      '\\operatorname{slerp}(q_1, q_2, u) = q_1\\,\\frac{\\sin((1-u)\\,\\omega)}{\\sin\\omega} + q_2\\,\\frac{\\sin(u\\,\\omega)}{\\sin\\omega}',
      true,
    )}</div>`,
  );
  row('q1', `q_1 = ${n.quat(t.fromUnit)}`);
  row('q2', `q_2 = ${n.quat(t.toUnit)}`);
  const equal = t.equalArcs; // the core's rule, the same as the exercise's equal-arcs remark
  const sign = equal ? '' : t.dot < 0 ? '< 0' : t.dot > 0 ? '> 0' : '';
  const dotAside = equal
    ? `q₁·q₂ = 0: q₂ and −q₂ are equally near (${degreesText(toDegrees(t.omega))}° each on the sphere); slerp ${t.negated ? 'takes −q₂' : 'keeps q₂'}.`
    : t.dot >= 0
      ? 'not negative: q₂ is already the nearer of q₂ and −q₂.'
      : t.shortest
        ? 'negative: −q₂ is the same rotation as q₂ and nearer to q₁, so the short way uses −q₂.'
        : 'negative: without negating q₂ the formula turns the long way round.';
  // A dot that rounds to ±1 without being ±1 gets the digits that tell it from ±1 (q₂ = −q₁ is another case).
  const gap = 1 - Math.abs(t.dot);
  const dot = equal ? '0' : gap > 0 && n.num(Math.abs(t.dot)) === '1' ? t.dot.toFixed(Math.ceil(-Math.log10(gap)) + 1) : num(t.dot);
  row('dot', `q_1\\cdot q_2 = ${dot} ${sign}`, dotAside);
  if (t.negated) row('negated', `q_2 \\to -q_2 = ${n.quat(t.toUsed)}`);
  row(
    'omega',
    `\\omega = \\arccos(q_1\\cdot ${q2}) = ${num(t.omega)}\\ \\text{rad} = ${degreesTex(toDegrees(t.omega))}^\\circ`,
    `the body turns by 2ω = ${degreesText(toDegrees(2 * t.omega))}° in all.`,
  );
  row('sin', `\\sin\\omega = ${num(t.sinOmega)}`);
  const u = uText(t.u);
  if (t.method === 'slerp') {
    row(
      'weights',
      `w_1 = \\frac{\\sin((1-${u})\\,\\omega)}{\\sin\\omega} = ${num(t.weightFrom)},\\quad w_2 = \\frac{\\sin(${u}\\,\\omega)}{\\sin\\omega} = ${num(t.weightTo)}`,
    );
    row('result', `q(${u}) = w_1\\,q_1 + w_2\\,${q2} = ${n.quat(t.result)}`);
    // w₁q₁ + w₂q₂ is unit, so its rounding errors grow by |w₁| + |w₂| (as checked against
    // 50-digit arithmetic). Near ω = 0 the weights are about 1 − u and u and nothing is lost;
    // only near ω = π (the long way) do they grow like 1/sin ω. Said from one whole digit on.
    const growth = Math.abs(t.weightFrom) + Math.abs(t.weightTo);
    if (growth >= 10) {
      const digits = Math.round(Math.log10(growth));
      note(
        `ω is close to π (q₂ ≈ −q₁ on the long way): sin ω is small, both weights are large (|w₁| + |w₂| = ${significantText(growth, 3)}) ` +
          `and nearly cancel, so about ${digits} of the 16 digits ${digits === 1 ? 'is' : 'are'} lost.`,
      );
    }
  } else if (t.method === 'nlerp-fallback') {
    row('weights', `w_1 = 1-u = ${num(t.weightFrom)},\\quad w_2 = u = ${num(t.weightTo)}`);
    row('result', `q(${u}) = \\frac{w_1\\,q_1 + w_2\\,${q2}}{\\lVert w_1\\,q_1 + w_2\\,${q2}\\rVert} = ${n.quat(t.result)}`);
    note(
      'ω ≈ 0: q₁ and q₂ are (almost) the same orientation, so sin ω ≈ 0 and the formula divides one tiny number by another: ' +
        '0/0 at ω = 0, and arccos(q₁·q₂) is already 0 below ω ≈ 10⁻⁸, where q₁·q₂ rounds to 1. The core replaces the division by nlerp, normalize((1−u) q₁ + u q₂), ' +
        'which differs from slerp by less than ω³ there (ω < 10⁻⁶): nothing a double can show.',
    );
  } else {
    row('weights', `\\sin\\omega = 0:\\ \\text{no weights}`);
    row('result', `q(${u}) = q_1\\,(\\cos ${u}\\pi + k\\,\\sin ${u}\\pi) = ${n.quat(t.result)}`);
    note(
      'ω = π: q₂ = −q₁, taken the long way. sin ω = 0, and every great circle through q₁ reaches −q₁, so the formula has ' +
        'no single answer. The core picks one: a full turn (360°) about q₁’s body z axis. (q₂ and −q₂ = q₁ are the same ' +
        'rotation: the body ends where it started.)',
    );
  }
  return rows.join('');
}

/**
 * u as the widget shows it, in the formula and the readout alike: two decimals on the
 * slider's 0.01 grid ("0.50"), up to four off it ("0.4917"), trailing zeros dropped there.
 */
export function uText(u: number): string {
  const s = u.toFixed(4);
  return s.endsWith('00') ? s.slice(0, -2) : s.replace(/0+$/, '');
}
