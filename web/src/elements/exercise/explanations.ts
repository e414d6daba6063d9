// What a checked answer is told beyond right or wrong: the mistakes that fit each wrong part
// (with the size of a not-unit or length-changed answer), a line for a wrong part none explains,
// and the remarks.
import { type CheckResult, type Exercise, Quaternion } from '../../index.js';
import { explainPart } from '../../core/exercise.js';
import { rotationDerivation, unmatchedWords } from './solution.js';

/**
 * Every mistake that fits each wrong part (each in its own words, its code in `data-code`),
 * a line for a wrong part that none explains, then the remarks: one list each, the part
 * named where the exercise has several.
 */
export function explanations(ex: Exercise, r: CheckResult): HTMLElement[] {
  const name = (id: string) => ex.parts.find((p) => p.id === id)?.name ?? id;
  const many = ex.parts.length > 1;
  const list = (className: string, items: [string, string, string?][]) => {
    const ul = document.createElement('ul');
    ul.className = className;
    for (const [part, text, code] of items) {
      const li = document.createElement('li');
      li.textContent = `${many ? `${name(part)}: ` : ''}${text}`;
      // The code is for scripts and styles (and the quatlab-answer event), not for students.
      if (code) li.dataset.code = code;
      ul.append(li);
    }
    return ul;
  };
  // Every wrong part gets a line: its mistakes, or (none recognized, and not right for the
  // student's own earlier answers) what it is not and where to look.
  const mistakes = r.parts.flatMap((p): [string, string, string?][] => {
    if (p.correct) return [];
    // Two mistakes that give the same answer here are said once (data-code names both).
    if (p.diagnoses.length) return explainPart(ex, p).map((g): [string, string, string] => [p.part, `${g.message}${measured(ex, g.codes[0], p.parsed)}`, g.codes.join(' ')]);
    return p.remarks.some((m) => m.code === 'follow-through') ? [] : [[p.part, unmatchedWords(ex, p.part)]];
  });
  const remarks = r.parts.flatMap((p) => p.remarks.map((m): [string, string, string] => [p.part, m.message, m.code]));
  return [...(mistakes.length ? [list('diagnoses', mistakes)] : []), ...(remarks.length ? [list('remarks', remarks)] : [])];
}

/** The size of a not-unit or length-changed answer, from the core: " (yours has norm 1.414.)" */
function measured(ex: Exercise, code: string, parsed: readonly number[]): string {
  const round = (x: number) => String(Math.round(x * 1000) / 1000);
  if (code === 'not-unit' && parsed.length === 4) return ` (Yours has norm ${round(Quaternion.fromWXYZ(parsed[0], parsed[1], parsed[2], parsed[3]).norm())}.)`;
  if (code === 'length-changed' && parsed.length === 3) {
    const result = rotationDerivation(ex).steps.find((s) => s.id === 'result');
    const before = result?.id === 'result' ? `; ‖v‖ = ${round(result.lengthBefore)}` : '';
    return ` (Yours has length ${round(Quaternion.fromWXYZ(0, parsed[0], parsed[1], parsed[2]).norm())}${before}.)`;
  }
  return '';
}
