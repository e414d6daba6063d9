// <quatlab-rotation> in a real Chromium: the steps match the core, controls and keys work,
// many widgets share one WebGL context, bad attributes are reported inline.
import fc from 'fast-check';
import { userEvent } from 'vitest/browser';
import { describe, expect, it, vi } from 'vitest';
import { Quaternion, deriveRotation } from '../../web/src/index.js';
import '../../web/src/elements.js';
// Counts WebGL contexts from the start: the shared renderer must make exactly one.
import { webglContexts as contexts, frames, alertText, elementTests, mount } from './page.js';
import type { QuatlabRotation } from '../../web/src/elements.js';
import { Numbers } from '../../web/src/elements/shared/tex.js';

const STEP_IDS = ['axis', 'half-angle', 'q', 'p', 'conjugate', 'norm-squared', 'inverse', 'qp', 'qpq-inverse', 'result', 'matrix-check'];

elementTests();
const warnings = vi.spyOn(console, 'warn');

const widget = (attributes: Record<string, string> = {}) => mount<QuatlabRotation>('quatlab-rotation', attributes, (el) => el.derivation);

const shadow = (el: Element) => el.shadowRoot!;
const steps = (el: Element) => [...shadow(el).querySelectorAll<HTMLElement>('[data-step]')];

/** Sum of the view's pixels: changes when what it shows changes. */
function pixels(el: Element): number {
  const canvas = shadow(el).querySelector('canvas')!;
  const data = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
  let sum = 0;
  for (let i = 0; i < data.length; i += 7) sum += data[i] * ((i % 13) + 1);
  return sum;
}

/** The centroid of the view's pixels of a theme colour, relative to the canvas centre (where the origin is). */
function centroid(el: Element, name: string, fewest = 50): [number, number] {
  const canvas = shadow(el).querySelector('canvas')!;
  const { data, width, height } = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height);
  const probe = document.createElement('canvas').getContext('2d')!;
  probe.fillStyle = getComputedStyle(el).getPropertyValue(name).trim();
  probe.fillRect(0, 0, 1, 1);
  const c = probe.getImageData(0, 0, 1, 1).data;
  let [n, x, y] = [0, 0, 0];
  for (let i = 0; i < data.length; i += 4) {
    if (data[i + 3] > 200 && Math.abs(data[i] - c[0]) + Math.abs(data[i + 1] - c[1]) + Math.abs(data[i + 2] - c[2]) < 40) {
      n++;
      x += ((i / 4) % width) - width / 2;
      y += Math.floor(i / 4 / width) - height / 2;
    }
  }
  expect(n, `${name} pixels`).toBeGreaterThan(fewest);
  return [x / n, y / n];
}

describe('<quatlab-rotation>', () => {
  it('shows every step of the derivation with data-step ids, from the core', async () => {
    const el = await widget({ axis: '0 0 1', angle: '90deg', vector: '1 0 0' });
    expect(steps(el).map((s) => s.dataset.step)).toEqual(STEP_IDS);
    const result = el.derivation!.result;
    expect(Math.abs(result[0]) + Math.abs(result[1] - 1) + Math.abs(result[2])).toBeLessThan(1e-15);
    const text = steps(el).find((s) => s.dataset.step === 'result')!.querySelector('.result')!.textContent!;
    expect(text.replace(/\s+/g, '')).toContain('(0,1,0)');
    // MathML is kept for screen readers.
    expect(shadow(el).querySelectorAll('math').length).toBeGreaterThan(10);
  });

  it('its numbers match the core for random inputs', async () => {
    const el = await widget();
    const n = new Numbers(4, 'hamilton');
    const num = fc.integer({ min: -30, max: 30 }).map((k) => k / 10);
    await fc.assert(
      fc.asyncProperty(fc.tuple(num, num, num).filter((a) => a.some((c) => c !== 0)), fc.integer({ min: -360, max: 360 }), fc.tuple(num, num, num), async (axis, degrees, v) => {
        el.setAttribute('axis', axis.join(' '));
        el.setAttribute('angle', `${degrees}deg`);
        el.setAttribute('vector', v.join(' '));
        const expected = deriveRotation({ axis, angle: degrees, unit: 'deg' }, v);
        expect(el.derivation).toEqual(expected);
        const shown = steps(el).find((s) => s.dataset.step === 'result')!.querySelector('.result')!.textContent!.replace(/\s+/g, '');
        for (const c of expected.result) expect(shown, `result shows ${n.num(c)}`).toContain(n.num(c));
        const q = steps(el).find((s) => s.dataset.step === 'q')!.textContent!;
        expect(q).toContain(n.num(expected.q.w));
      }),
      { numRuns: 15 },
    );
  });

  it('a quaternion attribute takes over; non-unit q still rotates without scaling, and q p q* is shown on request', async () => {
    const el = await widget({ quaternion: '2 0 0 2', vector: '1 0 0', compare: 'conjugate' });
    expect(steps(el).map((s) => s.dataset.step)).toEqual([...STEP_IDS.slice(2), 'qpq-conjugate']);
    const r = el.derivation!.result;
    expect(Math.hypot(...r)).toBeCloseTo(1, 12);
    const scaled = steps(el).find((s) => s.dataset.step === 'qpq-conjugate')!;
    expect(scaled.textContent).toContain('‖q‖² = 8');
    // The real part of q p q* is shown (0, from the core), not an ellipsis.
    const scaledStep = el.derivation!.steps.find((s) => s.id === 'qpq-conjugate')!;
    expect(scaledStep.id === 'qpq-conjugate' && Math.abs(scaledStep.product.w)).toBeLessThan(1e-12);
    const scaledResult = scaled.querySelector('.result annotation')!.textContent!;
    expect(scaledResult).not.toContain('ldots');
    expect(scaledResult.replace(/\s+/g, '')).toMatch(/^q\\,p\\,q\^\*=\\left\(0,\\\(/);
    expect(scaled.querySelector('.result')!.textContent).not.toContain('…');
    expect(el.quaternion!.equals(Quaternion.fromWXYZ(2, 0, 0, 2))).toBe(true);
  });

  it('editing a control updates the steps, the view and fires quatlab-change', async () => {
    const el = await widget({ axis: '0 0 1', angle: '90deg', vector: '1 0 0' });
    const before = pixels(el);
    const changes: CustomEvent[] = [];
    document.body.addEventListener('quatlab-change', (e) => changes.push(e as CustomEvent));
    const angle = shadow(el).querySelector<HTMLInputElement>('input[name="angle-number"]')!;
    angle.value = '180';
    angle.dispatchEvent(new Event('input', { bubbles: true }));
    expect(changes).toHaveLength(1);
    const r = changes[0].detail.result as number[];
    expect(Math.abs(r[0] + 1) + Math.abs(r[1]) + Math.abs(r[2]), 'rotated by 180°').toBeLessThan(1e-12);
    expect(changes[0].composed && changes[0].bubbles).toBe(true);
    await new Promise((resolve) => setTimeout(resolve, 900)); // the animation of r
    await frames();
    expect(pixels(el), 'the view was redrawn').not.toBe(before);
    // A programmatic change fires nothing.
    el.setAttribute('angle', '45deg');
    expect(changes).toHaveLength(1);
  });

  it('is keyboard operable: arrow keys orbit the view, Enter selects a step', async () => {
    const el = await widget();
    const canvas = shadow(el).querySelector('canvas')!;
    canvas.focus();
    const before = pixels(el);
    await userEvent.keyboard('{ArrowLeft}{ArrowLeft}{ArrowUp}');
    await frames();
    expect(pixels(el), 'the camera moved').not.toBe(before);
    const button = steps(el).find((s) => s.dataset.step === 'result')!.querySelector('button')!;
    button.focus();
    await userEvent.keyboard('{Enter}');
    expect(button.getAttribute('aria-pressed')).toBe('true');
    expect(canvas.getAttribute('aria-label'), 'the view described in words').toBe(
      '3D view: v = (1, 0, 0) turned 90° about (0, 0, 1) to r = (0, 1, 0). Arrow keys turn the view.',
    );
    // Every control has a label.
    for (const input of shadow(el).querySelectorAll('input, select')) {
      const labelled = input.closest('label') || input.getAttribute('aria-label') || shadow(el).querySelector(`label[for="${input.id}"]`);
      expect(labelled, `${input.getAttribute('name')} is labelled`).toBeTruthy();
    }
  });

  it('bad attributes show an inline alert naming attribute and value, and keep the last good state', async () => {
    const el = await widget({ axis: '0 0 1', angle: '90deg', vector: '1 0 0' });
    const good = el.derivation;
    for (const [name, value] of [['axis', 'a b'], ['axis', '0 0 0'], ['angle', 'fast'], ['vector', '1 2'], ['quaternion', '0 0 0 0'], ['precision', '99']]) {
      el.setAttribute(name, value);
      expect(alertText(el), `${name}="${value}"`).toContain(`${name}="${value}"`);
      expect(el.derivation, 'last good state kept').toEqual(good);
      el.removeAttribute(name);
      if (name === 'axis' || name === 'angle' || name === 'vector') el.setAttribute(name, { axis: '0 0 1', angle: '90deg', vector: '1 0 0' }[name]);
    }
    expect(alertText(el)).toBe('');
  });

  it('says gently when a typed quaternion is unit up to its digits, and when a bare angle is radians', async () => {
    const el = await widget({ quaternion: '0.7071 0 0 0.7071', vector: '1 0 0' });
    const q = steps(el).find((s) => s.dataset.step === 'q')!;
    expect(q.querySelector('.note')!.textContent).toMatch(/^Unit up to the rounding of the digits given \(‖q‖ = 0\.99999/);
    el.removeAttribute('quaternion');
    el.setAttribute('angle', '90');
    expect(alertText(el)).toContain('angle="90": read as 90 rad');
    expect(el.derivation!.steps.find((s) => s.id === 'half-angle')).toMatchObject({ angle: 90 });
    el.setAttribute('angle', '90deg');
    expect(alertText(el)).toBe('');
  });

  it('the notes say what is true: θ/2 for the part of v perpendicular to n, q p has a real part, a non-unit q is ‖q‖ times (cos θ/2, sin θ/2 · n)', async () => {
    const note = (el: Element, id: string) => steps(el).find((s) => s.dataset.step === id)!.querySelector('.note')!.textContent!;
    const tex = (el: Element, id: string, part: string) =>
      steps(el).find((s) => s.dataset.step === id)!.querySelector(`.${part} annotation`)!.textContent!;
    // v = (1, 0, 1) has a part along n = z: q p = (−sin 45° · n·v, …) is not a pure quaternion.
    const el = await widget({ axis: '0 0 1', angle: '90deg', vector: '1 0 1' });
    expect(note(el, 'half-angle')).toContain('each turn the part of v perpendicular to n by θ/2');
    expect(note(el, 'half-angle')).not.toMatch(/so each turns by half/);
    const qp = el.derivation!.steps.find((s) => s.id === 'qp')!;
    expect(qp.id === 'qp' && qp.product.w, 'the core: real part of q p = −sin(θ/2) n·v').toBeCloseTo(-Math.SQRT1_2, 15);
    expect(note(el, 'qp')).toContain('q p is not a pure quaternion: its real part is −sin(θ/2) n·v = −0.7071 · 1 = −0.7071.');
    // v ⊥ n: the real part is 0 here, and the note says that is not the rule.
    el.setAttribute('vector', '1 0 0');
    expect(note(el, 'qp')).toContain('−sin(θ/2) n·v = −0.7071 · 0 = 0, is 0 here; in general q p is not a pure quaternion');
    // A typed q = 2 + 2k is not unit: the formula that holds has ‖q‖ in front.
    el.setAttribute('quaternion', '2 0 0 2');
    el.setAttribute('vector', '1 0 1');
    expect(tex(el, 'q', 'formula')).toMatch(/^q = \\lVert q \\rVert\\,\\left\(\\cos/);
    expect(note(el, 'q')).toMatch(/^Not a unit quaternion, so not \(cos θ\/2, sin θ\/2 · n\) itself but ‖q‖ = 2\.8284 times it\. It is used as typed/);
    expect(note(el, 'qp')).toContain('its real part is −(x, y, z)·v = −(0, 0, 2)·(1, 0, 1) = −2 (with q = ‖q‖ (cos θ/2, sin θ/2 · n), −‖q‖ sin(θ/2) n·v).');
    // A unit q is (cos θ/2, sin θ/2 · n) itself.
    el.setAttribute('quaternion', `${Math.SQRT1_2} 0 0 ${Math.SQRT1_2}`);
    expect(tex(el, 'q', 'formula')).toMatch(/^q = \\left\(\\cos/);
    expect(note(el, 'q')).toBe('A unit quaternion.');
  });

  it('an alert about a control goes when the control is filled again', async () => {
    const el = await widget({ axis: '0 0 1', angle: '90deg', vector: '1 0 0' });
    const number = shadow(el).querySelector<HTMLInputElement>('input[name="angle-number"]')!;
    number.value = '';
    number.dispatchEvent(new Event('input', { bubbles: true }));
    expect(alertText(el)).toContain('angle: empty, or not a number');
    for (const kind of ['quaternion', 'axis-angle']) {
      const radio = shadow(el).querySelector<HTMLInputElement>(`input[name="kind"][value="${kind}"]`)!;
      radio.checked = true;
      radio.dispatchEvent(new Event('input', { bubbles: true }));
    }
    expect(number.value).toBe('90');
    expect(alertText(el)).toBe('');
  });

  it('reflects properties to attributes', async () => {
    const el = await widget();
    el.axis = '1 0 0';
    expect(el.getAttribute('axis')).toBe('1 0 0');
    el.quaternion = Quaternion.fromWXYZ(1, 0, 0, 0);
    expect(el.getAttribute('quaternion')).toBe('1 0 0 0');
    el.precision = 2;
    expect(steps(el).find((s) => s.dataset.step === 'q')!.textContent).toContain('1');
  });

  it('compose mode: q = q₁ q₂ applies q₂ first, and the other order differs', async () => {
    // q₁ = 90° about z (applied second), q₂ = 90° about x (applied first), v = y.
    const el = await widget({ mode: 'compose', axis: '0 0 1', angle: '90deg', axis2: '1 0 0', angle2: '90deg', vector: '0 1 0' });
    const ids = steps(el).map((s) => s.dataset.step);
    // The convention is said where the subscripts are: beside the inputs, and in their legends.
    const form = shadow(el).querySelector<HTMLElement>('form')!;
    const legends = () => [...form.querySelectorAll('fieldset')].filter((f) => !f.hidden).map((f) => f.querySelector('legend')!.innerText);
    expect(form.innerText).toContain('q = q₁ q₂: q₂ is applied first, then q₁ (r = q₁ (q₂ p q₂⁻¹) q₁⁻¹).');
    expect(legends()).toEqual(expect.arrayContaining(['Axis n₁ of q₁ (applied second)', 'Angle θ₁ of q₁', 'Axis n₂ of q₂ (applied first)', 'Angle θ₂ of q₂']));
    expect(ids.slice(0, 2)).toEqual(['compose-factors', 'compose']);
    expect(steps(el)[0].querySelector('.note')!.textContent).toMatch(/^q = q₁ q₂: q₂ is applied first, then q₁\./);
    expect(ids.at(-1)).toBe('compose-check');
    expect(ids).toContain('qpq-inverse');
    const q1 = Quaternion.fromAxisAngle([0, 0, 1], 90, 'deg');
    const q2 = Quaternion.fromAxisAngle([1, 0, 0], 90, 'deg');
    expect(el.quaternion!.equals(q1.mul(q2), 1e-15), 'the derivation runs with q₁ q₂').toBe(true);
    // y → (x by 90°) → z → (z by 90°) → z: q₂ first. q₂ q₁ would give y → −x → −x.
    const r = el.derivation!.result;
    expect(Math.abs(r[0]) + Math.abs(r[1]) + Math.abs(r[2] - 1)).toBeLessThan(1e-12);
    const check = steps(el).find((s) => s.dataset.step === 'compose-check')!;
    expect(check.querySelector('.result')!.textContent!.replace(/\s+/g, '')).toContain('(−1,0,0)'); // KaTeX writes a true minus sign
    expect(check.textContent).toContain('do not commute');
    // The second factor's controls appear only in compose mode, and drive q₂.
    const angle2 = shadow(el).querySelector<HTMLInputElement>('input[name="angle2-number"]')!;
    expect(angle2.closest('fieldset')!.hidden).toBe(false);
    angle2.value = '180';
    angle2.dispatchEvent(new Event('input', { bubbles: true }));
    expect(el.quaternion!.equals(q1.mul(Quaternion.fromAxisAngle([1, 0, 0], 180, 'deg')), 1e-15)).toBe(true);
    el.setAttribute('mode', 'rotate');
    expect(steps(el).map((s) => s.dataset.step)).toEqual(STEP_IDS);
    expect(angle2.closest('fieldset')!.hidden).toBe(true);
    expect(form.innerText, 'no subscripts without a second rotation').not.toMatch(/q₁|q₂/);
    expect(legends()).toContain('Axis n');
    el.setAttribute('mode', 'both');
    expect(alertText(el)).toContain('mode="both"');
  });

  it('draws v and r where they are: a half turn puts them on opposite sides of the origin', async () => {
    const el = await widget({ axis: '0 0 1', angle: '180deg', vector: '1 0 0' });
    await frames(3);
    const { width } = shadow(el).querySelector('canvas')!;
    const v = centroid(el, '--quatlab-v-color');
    const r = centroid(el, '--quatlab-r-color');
    expect(Math.hypot(...v), 'v points away from the origin').toBeGreaterThan(width * 0.05);
    expect(Math.hypot(...r), 'r points away from the origin').toBeGreaterThan(width * 0.05);
    expect(v[0] * r[0] + v[1] * r[1], 'r = −v: opposite directions on screen').toBeLessThan(0);
  });

  it('sweeps the way the angle was given: 243° about z goes round the long way, −117° the short way, to the same r', async () => {
    const long = await widget({ axis: '0 0 1', angle: '243deg', vector: '1 0 0' });
    const short = await widget({ axis: '0 0 1', angle: '-117deg', vector: '1 0 0' });
    for (const el of [long, short]) el.scrollIntoView();
    await frames(30); // past the sweep's animation
    for (const el of [long, short]) shadow(el).querySelector('canvas')!.scrollIntoView();
    await expect.poll(() => long.derivation!.result.every((c, i) => Math.abs(c - short.derivation!.result[i]) < 1e-12)).toBe(true);
    // The arc in its own colour: what differs between the two is the arc drawn.
    // (A thin dashed line: fewer pixels of its exact colour than an arrow has.)
    const [a, b] = [centroid(long, '--quatlab-sweep-color', 8), centroid(short, '--quatlab-sweep-color', 8)];
    const { width } = shadow(long).querySelector('canvas')!;
    expect(Math.hypot(a[0] - b[0], a[1] - b[1]), 'the two arcs lie in different places').toBeGreaterThan(width * 0.015); // 0 when both go the short way
  });

  it('30 widgets on a page share one WebGL context and render', async () => {
    const els = Array.from({ length: 30 }, (_, i) => {
      const el = document.createElement('quatlab-rotation');
      el.setAttribute('angle', `${i * 12}deg`);
      document.body.append(el);
      return el;
    });
    await expect.poll(() => els.every((e) => e.derivation)).toBe(true);
    for (const el of els.slice(0, 2)) el.scrollIntoView();
    await frames(3);
    expect(contexts, 'WebGL contexts created').toEqual(['webgl2']);
    expect(warnings.mock.calls.flat().join(' ')).not.toMatch(/too many active WebGL contexts/i);
    expect(pixels(els[1]), 'a visible widget drew something').toBeGreaterThan(0);
  });
});

describe('<quatlab-rotation mode="half-angle">', () => {
  it('shows split, left-half, right-half and result with the values of the core', async () => {
    const el = await widget({ mode: 'half-angle', axis: '0 0 2', angle: '90deg', vector: '1 0 1' });
    expect(steps(el).map((s) => s.dataset.step)).toEqual(['q', 'split', 'left-half', 'right-half', 'result']);
    const expected = deriveRotation({ axis: [0, 0, 2], angle: 90, unit: 'deg' }, [1, 0, 1], { halfAngle: true });
    expect(el.derivation, 'the derivation is the core trace with the half-angle steps').toEqual(expected);
    const text = (id: string) => steps(el).find((s) => s.dataset.step === id)!.querySelector('.result')!.textContent!.replace(/\s+/g, '');
    expect(text('split'), 'v∥ and v⊥').toContain('(0,0,1)');
    expect(text('split')).toContain('(1,0,0)');
    // q p = −0.7071 + 0.7071i + 0.7071j + 0.7071k: v∥ has left the pure quaternions.
    expect(text('left-half')).toContain('-0.7071+0.7071i+0.7071j+0.7071k');
    expect(text('right-half'), 'r = j + k').toContain('=j+k');
    expect(alertText(el)).toBe('');
  });

  it('for a non-unit q the products are labelled q̂ p and (q̂ p) q̂⁻¹, with q̂ = q/‖q‖ given', async () => {
    // q = 2 + 2k, v = (1, 0, 1): the trace's left half is q̂ p = (1 + k)/√2 · p, not q p (twice ‖q‖ = 2√2 larger).
    const el = await widget({ mode: 'half-angle', quaternion: '2 0 0 2', vector: '1 0 1' });
    const part = (id: string, name: string) => steps(el).find((s) => s.dataset.step === id)!.querySelector(`.${name}`)!;
    const tex = (id: string, name: string) => part(id, name).querySelector('annotation')?.textContent ?? part(id, name).textContent!;
    expect(tex('left-half', 'result').replace(/\s+/g, '')).toMatch(/^\\hatq\\,p=/);
    expect(tex('left-half', 'formula').match(/\\hat q\\,\(0/g), 'both parts are q̂ (0, v∥) and q̂ (0, v⊥)').toHaveLength(2);
    expect(tex('right-half', 'result').replace(/\s+/g, '')).toMatch(/^\(\\hatq\\,p\)\\,\\hatq\^\{-1\}=/);
    expect(tex('split', 'substituted').replace(/\s+/g, '')).toContain('\\hatq=q/\\lVertq\\rVert&=0.7071+0.7071k');
    expect(part('split', 'note').textContent).toContain('the products below use the unit quaternion q̂ = q/‖q‖');
    expect(part('left-half', 'note').textContent).toContain('q p itself is ‖q‖ times this');
    expect(steps(el).find((s) => s.dataset.step === 'left-half')!.textContent).toContain('First product: q̂ p');
    // A unit q is its own q̂: plain q, no hat.
    el.setAttribute('quaternion', '0.7071067811865476 0 0 0.7071067811865476');
    expect(tex('left-half', 'result').replace(/\s+/g, '')).toMatch(/^q\\,p=/);
    expect(tex('split', 'substituted')).not.toContain('hat q');
    expect(alertText(el)).toBe('');
  });

  it('draws r, the sweep and the second half turn each in its own colour, as the legend says', async () => {
    const el = await widget({ mode: 'half-angle', axis: '0 0 1', angle: '120deg', vector: '1 0 1' });
    await frames(30); // past the sweep's animation
    const style = getComputedStyle(el);
    const colour = (name: string) => style.getPropertyValue(name).trim();
    expect(new Set(['--quatlab-r-color', '--quatlab-sweep-color', '--quatlab-second-half-color'].map(colour)).size, 'three colours').toBe(3);
    const swatch = (key: string) => getComputedStyle(shadow(el).querySelector(`[data-key="${key}"] .swatch`)!);
    const probe = document.createElement('div');
    document.body.append(probe);
    const rgb = (name: string) => ((probe.style.color = colour(name)), getComputedStyle(probe).color);
    expect(swatch('secondHalf').backgroundColor, 'the legend of the second half').toBe(rgb('--quatlab-second-half-color'));
    expect(swatch('r').backgroundColor).toBe(rgb('--quatlab-r-color'));
    expect(swatch('arc').backgroundImage, 'the sweep, dashed in its colour').toContain(rgb('--quatlab-sweep-color'));
    // Each is drawn (the centroid helper counts the view's pixels of the colour).
    centroid(el, '--quatlab-r-color');
    centroid(el, '--quatlab-second-half-color', 8); // thin lines: fewer pixels of their exact colour than an arrow
    centroid(el, '--quatlab-sweep-color', 8);
  });

  it('the split step shows n and n·v, not a stray θ', async () => {
    const el = await widget({ mode: 'half-angle', axis: '1 1 1', angle: '120deg', vector: '1 0 0' });
    const split = steps(el).find((s) => s.dataset.step === 'split')!;
    expect(split.querySelector('.substituted annotation')!.textContent).not.toContain('theta');
    expect(split.textContent).not.toContain('2.0944');
  });

  it('the default mode has no half-angle steps; the half-angle note switches to the mode', async () => {
    const el = await widget();
    expect(steps(el).some((s) => s.dataset.step === 'split')).toBe(false);
    const before = pixels(el);
    shadow(el).querySelector<HTMLButtonElement>('[data-step="half-angle"] [data-mode-link]')!.click();
    expect(el.getAttribute('mode')).toBe('half-angle');
    expect(steps(el).map((s) => s.dataset.step)).toContain('left-half');
    await frames(3);
    expect(pixels(el), 'the view draws v∥, v⊥ and the half turns').not.toBe(before);
  });

  it('the matrix step says what the columns are and draws them when selected', async () => {
    const el = await widget({ axis: '1 1 0', angle: '60deg', vector: '0 0 1' });
    const step = steps(el).find((s) => s.dataset.step === 'matrix-check')!;
    expect(step.querySelector('.note')!.textContent).toContain('q x̂ q⁻¹, q ŷ q⁻¹, q ẑ q⁻¹ (x̂, ŷ, ẑ the unit vectors along x, y, z)');
    expect(step.querySelector('.note')!.textContent).toContain('transpose');
    // In words for students: no exponent for the rounding, no storage order of programs.
    expect(step.querySelector('.note')!.textContent).toMatch(/^It agrees with q p q⁻¹ (exactly|\(up to rounding\))\. Its columns/);
    expect(step.querySelector('.note')!.textContent).not.toMatch(/\de-\d|column-major|WebGL|three\.js/);
    const legend = shadow(el).querySelector<HTMLElement>('[data-key="columns"]')!;
    expect(legend.hidden).toBe(true);
    const before = pixels(el);
    step.querySelector<HTMLButtonElement>('.step-title')!.click();
    await frames(3);
    expect(legend.hidden, 'the legend names the columns').toBe(false);
    expect(pixels(el), 'the columns are drawn').not.toBe(before);
    const m = el.derivation!.steps.find((s) => s.id === 'matrix-check');
    const q = el.quaternion!;
    if (m?.id !== 'matrix-check') throw new Error('no matrix step');
    // The columns the view draws are the core's q eᵢ q⁻¹.
    [[1, 0, 0], [0, 1, 0], [0, 0, 1]].forEach((e, i) => {
      const turned = q.rotate(e as [number, number, number]);
      turned.forEach((c, k) => expect(Math.abs(m.matrix[4 * i + k] - c)).toBeLessThan(1e-15));
    });
  });

  it('reports a bad mode inline', async () => {
    const el = await widget({ mode: 'halfangle' });
    expect(alertText(el)).toMatch(/mode="halfangle".*half-angle/);
  });
});

describe('<quatlab-rotation>: what students type and see', () => {
  const box = (el: Element, name: string) => shadow(el).querySelector<HTMLInputElement>(`input[name="${name}"]`)!;
  const type = (el: Element, name: string, text: string) => {
    box(el, name).value = text;
    box(el, name).dispatchEvent(new Event('input', { bubbles: true }));
  };
  const axisGiven = (el: QuatlabRotation) => {
    const s = el.derivation!.steps.find((x) => x.id === 'axis');
    return s?.id === 'axis' ? s.given : undefined;
  };

  it('the number boxes are text boxes read by the core: 0,5 is 0.5, √2/2 is 0.7071, abc is said and changes nothing', async () => {
    const el = await widget({ axis: '0 0 1', angle: '90deg', vector: '1 0 0' });
    for (const name of ['axis-x', 'v-x', 'angle-number', 'q-w', 'axis2-x', 'angle2-number']) {
      expect(box(el, name).type, name).toBe('text');
      expect(box(el, name).inputMode, name).toBe('decimal');
    }
    type(el, 'axis-x', '0,5');
    expect(alertText(el)).toBe('');
    expect(axisGiven(el), 'read as 0.5, not 5').toEqual([0.5, 0, 1]);
    type(el, 'v-x', '√2/2');
    expect(el.derivation!.vector[0]).toBeCloseTo(0.7071, 4);
    expect(alertText(el)).toBe('');
    const good = el.derivation;
    type(el, 'v-y', 'abc');
    expect(alertText(el)).toBe('vector y: “abc” is not something I can read. Use numbers, π, √, sin, cos, tan, ° or rad, and i, j, k in a quaternion.');
    expect(el.derivation, 'the last good state is kept').toEqual(good);
    type(el, 'v-y', '0');
    expect(alertText(el)).toBe('');
    // The arrow keys still step the boxes, by 0.1.
    box(el, 'axis-z').focus();
    await userEvent.keyboard('{ArrowUp}{ArrowUp}');
    expect(box(el, 'axis-z').value).toBe('1.2');
    expect(axisGiven(el)).toEqual([0.5, 0, 1.2]);
    await userEvent.keyboard('{ArrowDown}');
    expect(box(el, 'axis-z').value).toBe('1.1');
    // An angle as typed: π/2 in radians.
    const unit = shadow(el).querySelector<HTMLSelectElement>('select[name="angle-unit"]')!;
    unit.value = 'rad';
    unit.dispatchEvent(new Event('input', { bubbles: true }));
    type(el, 'angle-number', 'π/2');
    expect(el.derivation!.steps.find((s) => s.id === 'half-angle')).toMatchObject({ angle: Math.PI / 2 });
    // … or with its own unit, and unreadable text said, the angle kept.
    type(el, 'angle-number', '60°');
    expect(el.derivation!.steps.find((s) => s.id === 'half-angle')).toMatchObject({ angle: Math.PI / 3 });
    type(el, 'angle-number', 'fast');
    expect(alertText(el)).toMatch(/^angle: “fast” /);
    type(el, 'angle-number', '1+');
    expect(alertText(el)).toBe('angle, "1+": Looks unfinished after \'+\'.');
    expect(el.derivation!.steps.find((s) => s.id === 'half-angle')).toMatchObject({ angle: Math.PI / 3 });
  });

  it('switching the angle to rad keeps the angle, shows it rounded, and the slider steps in round numbers', async () => {
    const el = await widget({ axis: '0 0 1', angle: '-90deg', vector: '1 0 0' });
    const slider = box(el, 'angle-slider');
    expect(slider.getAttribute('aria-valuetext')).toBe('−90°');
    const unit = shadow(el).querySelector<HTMLSelectElement>('select[name="angle-unit"]')!;
    unit.value = 'rad';
    unit.dispatchEvent(new Event('input', { bubbles: true }));
    expect(box(el, 'angle-number').value).toBe('-1.5708');
    expect(el.derivation!.steps.find((s) => s.id === 'half-angle'), 'the angle is unchanged').toMatchObject({ angle: -Math.PI / 2 });
    expect(slider.value, 'the slider at the grid point nearest −π/2').toBe('-1.57');
    expect(slider.getAttribute('aria-valuetext')).toBe('−1.5708 rad');
    expect(shadow(el).querySelector('.print-summary')!.textContent, 'the print line in the unit chosen').toBe('Rotate v = (1, 0, 0) by θ = −1.5708 rad about the axis (0, 0, 1).');
    slider.focus();
    await userEvent.keyboard('{ArrowRight}{ArrowRight}{ArrowRight}{ArrowRight}{ArrowRight}');
    expect(box(el, 'angle-number').value).toBe('-1.52');
    expect(el.derivation!.steps.find((s) => s.id === 'half-angle')).toMatchObject({ angle: -1.52 });
    expect(slider.getAttribute('aria-valuetext')).toBe('−1.52 rad');
    // The box steps as the slider does: a hundredth of a radian.
    box(el, 'angle-number').focus();
    await userEvent.keyboard('{ArrowUp}');
    expect(box(el, 'angle-number').value).toBe('-1.51');
    expect(el.derivation!.steps.find((s) => s.id === 'half-angle')).toMatchObject({ angle: -1.51 });
    await userEvent.keyboard('{ArrowDown}');
    unit.value = 'deg';
    unit.dispatchEvent(new Event('input', { bubbles: true }));
    expect(box(el, 'angle-number').value, 'at most 4 decimals').toBe('-87.0896');
    expect(el.derivation!.steps.find((s) => s.id === 'half-angle')).toMatchObject({ angle: -1.52 });
  });

  it('"Why half?" has a way back to all steps, by keyboard, with focus where it was', async () => {
    const el = await widget({ axis: '0 0 1', angle: '90deg', vector: '1 0 0' });
    const back = shadow(el).querySelector<HTMLButtonElement>('[data-mode-back]')!;
    expect(back.closest<HTMLElement>('.mode-back')!.hidden, 'no way back where there is nothing to go back from').toBe(true);
    const link = shadow(el).querySelector<HTMLButtonElement>('[data-step="half-angle"] [data-mode-link]')!;
    link.focus();
    await userEvent.keyboard('{Enter}');
    expect(el.getAttribute('mode')).toBe('half-angle');
    expect(back.closest<HTMLElement>('.mode-back')!.hidden).toBe(false);
    expect(back.textContent).toBe('Back to all steps');
    expect(shadow(el).activeElement, 'focus on the way back').toBe(back);
    await userEvent.keyboard('{Enter}');
    expect(el.hasAttribute('mode')).toBe(false);
    expect(steps(el).map((s) => s.dataset.step)).toEqual(STEP_IDS);
    expect(back.closest<HTMLElement>('.mode-back')!.hidden).toBe(true);
    expect(shadow(el).activeElement, 'focus back on the link').toBe(shadow(el).querySelector('[data-step="half-angle"] [data-mode-link]'));
    // A lecturer's mode="half-angle" has no way back (there was none before).
    el.setAttribute('mode', 'half-angle');
    expect(back.closest<HTMLElement>('.mode-back')!.hidden).toBe(true);
  });

  it('the half-angle note says what q p is here: pure when n·v = 0, else its real part', async () => {
    const note = (el: Element) => steps(el).find((s) => s.dataset.step === 'left-half')!.querySelector('.note')!.textContent!;
    const el = await widget({ mode: 'half-angle', axis: '0 0 1', angle: '90deg', vector: '1 0 0' });
    expect(note(el)).toContain('Here n·v = 0 (v ⊥ n), so v∥ = 0 and q p stays a pure quaternion; in general its real part is −sin(θ/2) n·v.');
    expect(note(el)).not.toContain('not a vector yet');
    el.setAttribute('vector', '1 0 1');
    expect(note(el)).toContain('q p has the real part −sin(θ/2) n·v = −0.7071 (n·v = 1), so after one product the result is not a vector yet.');
  });

  it('a quaternion is on one row unless long, and its MathML text has no second "="', async () => {
    const mathText = (li: Element, part: string) => li.querySelector(`.${part} semantics > :first-child`)!.textContent!;
    const tex = (li: Element, part: string) => li.querySelector(`.${part} annotation`)!.textContent!;
    const el = await widget({ axis: '0 0 1', angle: '90deg', vector: '1 0 0' });
    const q = () => steps(el).find((s) => s.dataset.step === 'q')!;
    expect(tex(q(), 'substituted'), 'q = 0.7071 + 0.7071k on one row').not.toContain('\\\\');
    expect(mathText(q(), 'substituted').replace(/\s+/g, '')).toBe('q=0.7071+0.7071k');
    // Four long terms: two rows, the second without an "=".
    el.setAttribute('axis', '1 1 1');
    expect(tex(q(), 'substituted')).toContain('\\\\');
    expect(tex(q(), 'substituted')).not.toContain('phantom');
    expect(mathText(q(), 'substituted').replace(/\s+/g, '')).toBe('q=0.7071+0.4082i+0.4082j+0.4082k');
    el.setAttribute('mode', 'half-angle');
    el.setAttribute('vector', '1 0 1');
    for (const id of ['left-half', 'right-half']) {
      const text = mathText(steps(el).find((s) => s.dataset.step === id)!, 'substituted');
      expect(text, id).not.toMatch(/=\s*\+/);
      expect(text.match(/=/g), `${id}: one "=" for each of the two products`).toHaveLength(2);
    }
  });

  it('states the given values in one line for print (hidden on screen), following the state', async () => {
    const el = await widget({ axis: '0 0 1', angle: '90deg', vector: '1 0 0' });
    const summary = shadow(el).querySelector<HTMLElement>('.print-summary')!;
    expect(summary.textContent).toBe('Rotate v = (1, 0, 0) by θ = 90° about the axis (0, 0, 1).');
    expect(getComputedStyle(summary).display, 'not on screen').toBe('none');
    // The print rule shows it.
    const printRules = shadow(el).adoptedStyleSheets.flatMap((sheet) => [...sheet.cssRules])
      .filter((r): r is CSSMediaRule => r instanceof CSSMediaRule && r.conditionText === 'print')
      .flatMap((r) => [...r.cssRules] as CSSStyleRule[]);
    expect(printRules.find((r) => r.selectorText === '.print-summary')?.style.display).toBe('block');
    type(el, 'v-y', '2');
    expect(summary.textContent).toBe('Rotate v = (1, 2, 0) by θ = 90° about the axis (0, 0, 1).');
    el.setAttribute('angle', '-1.5rad');
    expect(summary.textContent).toBe('Rotate v = (1, 2, 0) by θ = −1.5 rad about the axis (0, 0, 1).');
    el.setAttribute('vector', '1 0 0');
    el.setAttribute('quaternion', '0.7071 0 0 -0.7071');
    expect(summary.textContent).toBe('Rotate v = (1, 0, 0) by q = 0.7071 − 0.7071k.');
    el.removeAttribute('quaternion');
    el.setAttribute('angle', '90deg');
    el.setAttribute('mode', 'compose');
    expect(summary.textContent).toBe('Rotate v = (1, 0, 0) by q = q₁ q₂: first by θ₂ = 90° about the axis (1, 0, 0), then by θ₁ = 90° about the axis (0, 0, 1).');
  });
});
