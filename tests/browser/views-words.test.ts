// What students read in the rotation, slerp and hypersphere views: plain words for inputs that
// define no rotation, one notation for r = q p q⁻¹, angles said both as given and as the
// shortest turn, angles to at most one decimal, the same u in the readout and the formula.
import { describe, expect, it } from 'vitest';
import '../../web/src/elements.js';
import { alertText, elementTests, mount } from './page.js';
import type { QuatlabRotation, QuatlabSlerp } from '../../web/src/elements.js';

elementTests();

const rotation = (attributes: Record<string, string> = {}) => mount<QuatlabRotation>('quatlab-rotation', attributes, (el) => el.derivation);
const slerpWidget = (attributes: Record<string, string> = {}) => mount<QuatlabSlerp>('quatlab-slerp', attributes, (el) => el.trace);
const $ = <T extends Element = HTMLElement>(el: Element, selector: string) => el.shadowRoot!.querySelector(selector) as T;

/** Plain words: no core vocabulary, no codes. */
function expectPlain(text: string, what: string) {
  expect(text, what).not.toMatch(/normalize|ZERO_|NOT_|needs a non-zero quaternion|got 0/);
}

describe('zero inputs are said in plain words', () => {
  it('rotation: q = 0 and the axis (0, 0, 0), as attributes and typed', async () => {
    const el = await rotation();
    el.setAttribute('quaternion', '0 0 0 0');
    expect(alertText(el)).toContain('quaternion="0 0 0 0"');
    expect(alertText(el)).toContain('a rotation quaternion cannot be zero');
    expectPlain(alertText(el), 'zero q');
    el.removeAttribute('quaternion');
    expect(alertText(el)).toBe('');
    el.setAttribute('axis', '0 0 0');
    expect(alertText(el)).toContain('The axis (0, 0, 0) has no direction: give an axis with at least one non-zero component');
    expectPlain(alertText(el), 'zero axis');
    el.removeAttribute('axis');
    // Typed into the form.
    for (const c of ['x', 'y', 'z']) {
      const field = $<HTMLInputElement>(el, `input[name="axis-${c}"]`);
      field.value = '0';
      field.dispatchEvent(new Event('input', { bubbles: true }));
    }
    expect(alertText(el)).toContain('has no direction');
    expectPlain(alertText(el), 'zero axis typed');
  });

  it('slerp: q₁ = 0 and a zero axis', async () => {
    const el = await slerpWidget();
    el.setAttribute('from', '0 0 0 0');
    expect(alertText(el)).toContain('from="0 0 0 0"');
    expect(alertText(el)).toContain('a rotation quaternion cannot be zero');
    expectPlain(alertText(el), 'zero q₁');
    el.removeAttribute('from');
    el.setAttribute('to', 'axis 0 0 0 angle 90deg');
    expect(alertText(el)).toContain('has no direction');
    expectPlain(alertText(el), 'zero axis');
  });
});
