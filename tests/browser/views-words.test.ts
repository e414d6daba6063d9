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

/** Sets `name="value"`: the alert says each of `says`, in plain words; then removes it again. */
function saysPlainly(el: HTMLElement, name: string, value: string, ...says: string[]) {
  el.setAttribute(name, value);
  for (const words of says) expect(alertText(el), `${name}="${value}"`).toContain(words);
  expectPlain(alertText(el), `${name}="${value}"`);
  el.removeAttribute(name);
}

describe('zero inputs are said in plain words', () => {
  it('rotation: q = 0 and the axis (0, 0, 0), as attributes and typed', async () => {
    const el = await rotation();
    saysPlainly(el, 'quaternion', '0 0 0 0', 'quaternion="0 0 0 0"', 'a rotation quaternion cannot be zero');
    expect(alertText(el)).toBe('');
    saysPlainly(el, 'axis', '0 0 0', 'The axis (0, 0, 0) has no direction: give an axis with at least one non-zero component');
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
    saysPlainly(el, 'from', '0 0 0 0', 'from="0 0 0 0"', 'a rotation quaternion cannot be zero');
    saysPlainly(el, 'to', 'axis 0 0 0 angle 90deg', 'has no direction');
  });
});

const steps = (el: Element) => el.shadowRoot!.querySelector('.steps')!.textContent ?? '';
const view = (el: Element) => $(el, 'canvas').getAttribute('aria-label') ?? '';

describe('one notation, plain words, short angles', () => {
  it('rotation: the legend, the steps and the view say q p q⁻¹ with p = (0, v); the squared norm needs no source', async () => {
    const el = await rotation({ axis: '0 0 1', angle: '90deg' });
    const legend = $(el, '.legend').textContent!;
    expect(legend).toContain('r = q p q⁻¹');
    expect(legend).toContain('p = (0, v)');
    expect(legend).not.toMatch(/q v q/);
    expect($(el, '.derivation').getAttribute('aria-label')).toBe('derivation of r = q p q⁻¹');
    const text = steps(el);
    expect(text).toContain('q q* is the squared norm ‖q‖², not the norm; some texts call it the magnitude.');
    expect(text).not.toMatch(/source|JPL|raw formula/i);
    el.setAttribute('mode', 'compose');
    expect($(el, '.legend').textContent).toContain('r = q p q⁻¹, q = q₁ q₂');
    expect($(el, '.legend').textContent).not.toMatch(/q₂ v q₂⁻¹/);
  });

  it('rotation at 243°: the view says the angle given and the same turn the short way', async () => {
    const el = await rotation({ axis: '0 0 1', angle: '243deg', vector: '1 0 0' });
    expect(view(el)).toContain('turned 243° about (0, 0, 1), the same as 117° about (0, 0, −1) to r =');
    // The description is updated at most every so often: wait for it.
    el.setAttribute('angle', '90deg');
    await expect.poll(() => view(el)).toContain('turned 90° about (0, 0, 1) to r =');
    expect(view(el)).not.toContain('the same as');
    el.setAttribute('angle', '-90deg');
    await expect.poll(() => view(el)).toContain('turned −90° about (0, 0, 1), the same as 90° about (0, 0, −1)');
  });

  it('angles are shown to at most one decimal in the steps, the angle field and the view', async () => {
    // 161.70170…°: four decimals were "161.7017°".
    const el = await rotation({ axis: '1 2 3', angle: '2.8222rad', vector: '1 0 0' });
    const halfStep = el.shadowRoot!.querySelector('[data-step="half-angle"] .substituted')!.textContent!;
    expect(halfStep).toContain('161.7');
    expect(halfStep).not.toContain('161.70');
    expect($<HTMLOutputElement>(el, 'output[name="angle-other"]').value).toBe('= 161.7°');
    expect(view(el)).toMatch(/turned 161\.7° about/);
    expect(view(el)).not.toMatch(/\d\.\d\d°/);
  });

  it('slerp: the long way is said without "the raw formula"; ω and 2ω to one decimal', async () => {
    const el = await slerpWidget({ from: '1 0 0 0', to: '-0.5 0 0 -0.8660254037844386', path: 'long', u: '0.5' });
    const formula = $(el, '.formula').textContent!;
    expect(formula).toContain('negative: without negating q₂ the formula turns the long way round.');
    expect(formula).not.toMatch(/raw|source/i);
    expect(formula).toContain('2ω = 240° in all');
    // The long way is 240° about −z (the short way, to −q₂, is 120° about z): half way 120° about −z.
    expect(view(el)).toContain('turned 120° about (0, 0, −1) from q₁');
    el.setAttribute('u', '0.9');
    await expect.poll(() => view(el)).toContain('turned 216° about (0, 0, −1), the same as 144° about (0, 0, 1) from q₁');
  });

  it('slerp: while playing, the u readout and the formula show the same u at every moment', async () => {
    const el = await slerpWidget({ duration: '1.5s' });
    const seen = new Set<string>();
    el.play();
    await new Promise<void>((resolve) => {
      const check = () => {
        const readout = $(el, '.u-value').textContent!;
        const formula = el.shadowRoot!.querySelector('.formula [data-term="result"] annotation')!.textContent!;
        const u = /q\(([\d.]+)\)/.exec(formula)![1];
        expect(u, `formula q(${u}) with the readout ${readout}`).toBe(readout);
        seen.add(readout);
        if (el.playing) requestAnimationFrame(check);
        else resolve();
      };
      requestAnimationFrame(check);
    });
    expect(seen.size, 'several moments were seen').toBeGreaterThan(4);
    expect($(el, '.u-value').textContent).toBe('1.00');
    // Off the 0.01 grid both show the same four decimals.
    el.u = 0.4917;
    expect($(el, '.u-value').textContent).toBe('0.4917');
    expect(el.shadowRoot!.querySelector('.formula [data-term="result"] annotation')!.textContent).toContain('q(0.4917)');
  });

  it('hypersphere: θ to at most one decimal in the double-cover readout', async () => {
    const el = await mount<HTMLElement & { angle: number }>('quatlab-hypersphere', { mode: 'double-cover', angle: '400.123456deg' }, (e) => (e as unknown as { points: unknown }).points);
    const readout = $(el, '.readout').textContent!;
    expect(readout).toContain('θ = 400.1°');
    expect(readout).toContain('θ − 360° = 40.1°');
  });
});

describe('narrow: 320 px', () => {
  it('the half-angle mode’s steps fit without scrolling sideways', async () => {
    const box = document.createElement('div');
    box.style.width = '320px';
    document.body.append(box);
    const el = document.createElement('quatlab-rotation') as QuatlabRotation;
    for (const [k, v] of Object.entries({ mode: 'half-angle', axis: '1 2 3', angle: '161.7deg', vector: '1 0 1' })) el.setAttribute(k, v);
    box.append(el);
    await expect.poll(() => el.derivation).toBeDefined();
    await document.fonts.ready;
    const blocks = [...el.shadowRoot!.querySelectorAll<HTMLElement>('[data-step="q"] > div, [data-step="split"] > div, [data-step="left-half"] > div, [data-step="right-half"] > div')];
    expect(blocks.length).toBe(12);
    const wide = blocks.filter((b) => b.scrollWidth > b.clientWidth + 1).map((b) => `${b.closest('li')!.dataset.step} .${b.className}: ${b.scrollWidth} > ${b.clientWidth}`);
    expect(wide).toEqual([]);
  });
});
