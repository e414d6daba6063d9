// What a student reads in <quatlab-exercise> for the typos students make: plain words (no
// column numbers, no reason codes), the place selected, and never counted as an attempt.
import { userEvent } from 'vitest/browser';
import { describe, expect, it } from 'vitest';
import { PARSE_REASONS } from '../../web/src/index.js';
import '../../web/src/elements.js';
import type { QuatlabExercise } from '../../web/src/elements.js';
import { elementTests } from './page.js';

elementTests();

async function widget(type: string, seed: string, level?: string): Promise<QuatlabExercise> {
  const el = document.createElement('quatlab-exercise');
  el.setAttribute('type', type);
  el.setAttribute('seed', seed);
  if (level) el.setAttribute('level', level);
  document.body.append(el);
  await expect.poll(() => el.exercise).toBeTruthy();
  return el;
}

const shadow = (el: Element) => el.shadowRoot!;
const feedback = (el: Element) => shadow(el).querySelector('.feedback')!.textContent ?? '';

describe('typos in <quatlab-exercise>', () => {
  const cases: [type: string, typed: string, says: string | RegExp][] = [
    ['rotate-vector', '', 'Type an answer first.'],
    ['rotate-vector', '(0, 1,, 0)', 'Two commas in a row: a number is missing between them.'],
    ['rotate-vector', '(1, 2, 3,)', 'A number is missing after the last comma: add it, or delete the comma.'],
    ['rotate-vector', '0.7071 +', "Looks unfinished after '+'."],
    ['rotate-vector', '0.5 0.5 0.5 0.5', 'A vector has three numbers: this looks like a quaternion.'],
    ['rotate-vector', '1 2', 'This has 2 numbers, and 3 are needed.'],
    ['axis-angle-to-quaternion', '(0.7071 + 0.7071j)(0.7071 - 0.7071k)', 'Products are not worked out here: multiply them out and type the result.'],
    ['axis-angle-to-quaternion', '(1 - j)/(1 + k)', 'Dividing by something with i, j or k is not worked out here: work out the quotient and type the result.'],
    ['axis-angle-to-quaternion', 'q = 0.7071 - 0.7071j', 'Write only the value, without “q =” in front.'],
    ['axis-angle-to-quaternion', '0.7071 - 0.7071J', 'Write i, j and k in lower case: j, not J.'],
    ['axis-angle-to-quaternion', '0.7071 - 0.7071jj', 'Two of i, j, k in a row: write one after each number (0.5j, not 0.5jj).'],
    ['axis-angle-to-quaternion', 'cos(45°', "A '(' is not closed: add ')'."],
  ];
  for (const [type, typed, says] of cases) {
    it(`${type}: ${JSON.stringify(typed)}`, async () => {
      const el = await widget(type, '0');
      const input = shadow(el).querySelector('input')!;
      if (typed) await userEvent.type(input, typed);
      await userEvent.click(shadow(el).querySelector<HTMLButtonElement>('button[part="check"]')!);
      const text = feedback(el);
      expect(text).toMatch(/^Could not read .+: /);
      const message = text.replace(/^Could not read [^:]+: /, '').replace(/ \(Not counted as an attempt\.\)$/, '');
      if (typeof says === 'string') expect(message).toBe(says);
      else expect(message).toMatch(says);
      expect(text, 'no column numbers').not.toMatch(/column|position/i);
      for (const reason of PARSE_REASONS.filter((r) => r.includes('-'))) expect(text, 'no reason code').not.toContain(reason);
      expect(text).toContain('Not counted as an attempt');
      expect(shadow(el).activeElement, 'the input has the focus').toBe(input);
    });
  }

  it('reads a right answer in factored form, with no false word about invisible characters', async () => {
    const el = await widget('axis-angle-to-quaternion', '11', '2'); // 60° about (−1, 0, −1)
    const input = shadow(el).querySelector('input')!;
    await userEvent.type(input, '√3/2 + (-√2/4 i - √2/4 k)');
    expect(shadow(el).querySelector('.preview')!.textContent).toBe('Read as 0.866 − 0.3536i − 0.3536k');
    await userEvent.keyboard('{Enter}');
    expect(feedback(el)).toMatch(/^Right/);
    await userEvent.clear(input);
    await userEvent.type(input, 'cos(30°) + sin(30°)(-i - k)/√2');
    await userEvent.keyboard('{Enter}');
    expect(feedback(el)).toMatch(/^Right/);
    expect(feedback(el)).not.toMatch(/invisible|norm/);
  });

  it('reads an en dash typed by a word processor as a minus', async () => {
    const el = await widget('axis-angle-to-quaternion', '0'); // −90° about y: 0.7071 − 0.7071j
    await userEvent.type(shadow(el).querySelector('input')!, '√2/2 \u2013 √2/2 j');
    expect(shadow(el).querySelector('.preview')!.textContent).toBe('Read as 0.7071 − 0.7071j');
    await userEvent.keyboard('{Enter}');
    expect(feedback(el)).toMatch(/^Right/);
  });
});
