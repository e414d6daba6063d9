// A value attribute that cannot be read, with no good value from the page before it, shows
// the alert and nothing derived: no steps, no view, no readout, rather than the default
// values as if the page had written them. A bad value that replaces a good one keeps that
// one; the user's own value (a box, the slider, a drag) replaces a refused one.
import { describe, expect, it } from 'vitest';
import { Quaternion } from '../../web/src/index.js';
import '../../web/src/elements.js';
import type { QuatlabHypersphere, QuatlabRotation, QuatlabSlerp } from '../../web/src/elements.js';
import { alertText, elementTests, frames } from './page.js';

elementTests();

const $ = <T extends HTMLElement = HTMLElement>(el: Element, selector: string) => el.shadowRoot!.querySelector<T>(selector)!;
const displayed = (el: Element, selector: string) => getComputedStyle($(el, selector)).display !== 'none';

/** Mounts an element and waits until it has read its attributes (its alert speaks, or it computed). */
async function mount<E extends HTMLElement>(tag: string, attributes: Record<string, string>, computed: (el: E) => unknown): Promise<E> {
  const el = document.createElement(tag) as E;
  for (const [k, v] of Object.entries(attributes)) el.setAttribute(k, v);
  document.body.append(el);
  await expect.poll(() => alertText(el) !== '' || computed(el) !== undefined).toBe(true);
  await frames();
  return el;
}

function type(el: Element, name: string, value: string) {
  const box = $<HTMLInputElement>(el, `[name="${name}"]`);
  box.value = value;
  box.dispatchEvent(new Event('input', { bubbles: true }));
}

function expectNothingDerived(el: Element, attribute: string, derived: string[]) {
  expect($(el, '.refused').hidden, 'the sentence that says why').toBe(false);
  expect($(el, '.refused').textContent).toContain(`the page's ${attribute}="…" could not be read`);
  for (const part of derived) expect(displayed(el, part), `${part} is not shown`).toBe(false);
}

describe('<quatlab-rotation> with a refused value attribute', () => {
  it('angle="45Â°" alone: the alert, no derivation, no view, an empty angle box; typing an angle shows it', async () => {
    const el = await mount<QuatlabRotation>('quatlab-rotation', { axis: '0 0 1', angle: '45Â°', vector: '1 0 0' }, (e) => e.derivation);
    expect(alertText(el)).toContain('angle="45Â°"');
    expect(el.derivation, 'no derivation of a default 90°').toBeUndefined();
    expectNothingDerived(el, 'angle', ['.derivation', '.view', '.print-summary']);
    expect($<HTMLInputElement>(el, '[name="angle-number"]').value, 'no 90 in the box').toBe('');
    expect($<HTMLInputElement>(el, '[name="axis-z"]').value, 'the good values stay').toBe('1');
    type(el, 'angle-number', '45');
    expect(el.derivation?.steps.find((s) => s.id === 'half-angle')).toMatchObject({ angle: Math.PI / 4 });
    expect($(el, '.refused').hidden).toBe(true);
    expect(displayed(el, '.derivation') && displayed(el, '.view'), 'steps and view are back').toBe(true);
  });

  it('a refused value that replaces a good one from the page keeps that one, and says so in the alert', async () => {
    const el = await mount<QuatlabRotation>('quatlab-rotation', { axis: '0 0 1', angle: '60deg', vector: '1 0 0' }, (e) => e.derivation);
    const good = el.derivation;
    el.setAttribute('angle', '45Â°');
    expect(alertText(el)).toContain('angle="45Â°"');
    expect(el.derivation, 'the last good value from the page').toEqual(good);
    expect($(el, '.refused').hidden).toBe(true);
    // Removed, the default is the page's choice.
    el.removeAttribute('angle');
    expect(el.derivation?.steps.find((s) => s.id === 'half-angle')).toMatchObject({ angle: Math.PI / 2 });
    expect(alertText(el)).toBe('');
  });

  it('a refused quaternion hides the derivation and offers its empty boxes; axis2 counts only in compose mode', async () => {
    const el = await mount<QuatlabRotation>('quatlab-rotation', { quaternion: '1 0 0 0 0', vector: '1 0 0' }, (e) => e.derivation);
    expect(el.derivation).toBeUndefined();
    expect(el.quaternion).toBeUndefined();
    expectNothingDerived(el, 'quaternion', ['.derivation', '.view']);
    expect($<HTMLInputElement>(el, 'input[name="kind"][value="quaternion"]').checked, 'the quaternion boxes are shown').toBe(true);
    for (const c of 'wxyz') expect($<HTMLInputElement>(el, `[name="q-${c}"]`).value).toBe('');
    for (const [c, v] of [['w', '0'], ['x', '0'], ['y', '0'], ['z', '1']]) type(el, `q-${c}`, v);
    expect(el.derivation?.q).toEqual({ w: 0, x: 0, y: 0, z: 1 });

    const compose = await mount<QuatlabRotation>('quatlab-rotation', { axis: '0 0 1', angle: '90deg', axis2: '0 0 0' }, (e) => e.derivation);
    expect(compose.derivation, 'axis2 is not used outside compose mode').toBeDefined();
    compose.setAttribute('mode', 'compose');
    expect(compose.derivation, 'in compose mode it is').toBeUndefined();
    expectNothingDerived(compose, 'axis2', ['.derivation', '.view']);
  });
});

describe('<quatlab-slerp> with a refused value attribute', () => {
  it('to="axis 0 0 1 angle 45Â°": no trace, no formula, no view; a good page value is kept when replaced', async () => {
    const el = await mount<QuatlabSlerp>('quatlab-slerp', { from: '1 0 0 0', to: 'axis 0 0 1 angle 45Â°', u: '0.5' }, (e) => e.trace);
    expect(alertText(el)).toContain('to="axis 0 0 1 angle 45Â°"');
    expect(el.trace, 'no trace to the default q₂').toBeUndefined();
    expectNothingDerived(el, 'to', ['.formula', '.view', '.dot-sign']);
    el.setAttribute('to', 'axis 0 0 1 angle 45deg');
    expect(el.trace?.toUnit.w).toBeCloseTo(Math.cos(Math.PI / 8), 15);
    expect($(el, '.refused').hidden).toBe(true);
    el.setAttribute('to', 'axis 0 0 1 angle 45Â°');
    expect(el.trace?.toUnit.w, 'the last good q₂ from the page').toBeCloseTo(Math.cos(Math.PI / 8), 15);
  });

  it('u="½x" refused: the slider gives u', async () => {
    const el = await mount<QuatlabSlerp>('quatlab-slerp', { u: '½x' }, (e) => e.trace);
    expect(el.trace).toBeUndefined();
    expectNothingDerived(el, 'u', ['.formula', '.view']);
    const slider = $<HTMLInputElement>(el, 'input[type="range"]');
    slider.value = '0.3';
    slider.dispatchEvent(new Event('input', { bubbles: true }));
    expect(el.trace?.u).toBe(0.3);
    expect(displayed(el, '.view')).toBe(true);
  });
});

describe('<quatlab-hypersphere> with a refused value attribute', () => {
  it('angle="900deg" in double-cover mode: no points, no view, no readout; the slider gives θ', async () => {
    const el = await mount<QuatlabHypersphere>('quatlab-hypersphere', { mode: 'double-cover', angle: '900deg' }, (e) => e.points);
    expect(alertText(el)).toContain('angle="900deg"');
    expect(el.points).toBeUndefined();
    expectNothingDerived(el, 'angle', ['.view', '.readout']);
    const slider = $<HTMLInputElement>(el, 'input[type="range"]');
    slider.value = '400';
    slider.dispatchEvent(new Event('input', { bubbles: true }));
    expect(el.points).toBeDefined();
    expect(el.quaternion.equals(Quaternion.fromAxisAngle([0, 0, 1], 400, 'deg'), 1e-12)).toBe(true);
  });

  it('a refused by matters in left mode only; a refused mode hides the view', async () => {
    const el = await mount<QuatlabHypersphere>('quatlab-hypersphere', { by: 'axis 1 0 0 angle 9Â°' }, (e) => e.points);
    expect(el.points, 'slerp mode does not use by').toBeDefined();
    el.setAttribute('mode', 'left');
    expect(el.points).toBeUndefined();
    expectNothingDerived(el, 'by', ['.view']);
    const mode = await mount<QuatlabHypersphere>('quatlab-hypersphere', { mode: 'dubble-cover' }, (e) => e.points);
    expect(mode.points).toBeUndefined();
    expectNothingDerived(mode, 'mode', ['.view', '.readout']);
  });
});
