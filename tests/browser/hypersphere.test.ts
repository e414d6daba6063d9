// <quatlab-hypersphere> in a real Chromium: every mode renders, the projected points are the
// core's stereographic projection of slerp(from, to, u) (and of its antipodes), the double
// cover reaches q = −1 at 360°, the animation plays, pauses and stops off-screen, bad
// attributes are reported inline, and a page with every element has one WebGL context.
import { userEvent } from 'vitest/browser';
import { afterEach, beforeAll, describe, expect, it, vi } from 'vitest';
import { Quaternion, init, slerp, stereographic } from '../../web/src/index.js';
import '../../web/src/elements.js';
import { mountEmbed } from '../../web/src/elements.js';
import { ELEMENT_TAGS } from '../../web/src/elements/registry.js';
import type { HypersphereChangeDetail, QuatlabHypersphere } from '../../web/src/elements.js';

// Count WebGL contexts from the start: the shared renderer must make exactly one.
const contexts: string[] = [];
const getContext = HTMLCanvasElement.prototype.getContext;
HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, kind: string, ...rest: unknown[]) {
  if (kind.startsWith('webgl')) contexts.push(kind);
  return (getContext as (...a: unknown[]) => unknown).call(this, kind, ...rest);
} as typeof getContext;

const errors = vi.spyOn(console, 'error');

beforeAll(() => init());
afterEach(() => {
  document.body.replaceChildren();
  expect(errors, 'no console errors').not.toHaveBeenCalled();
});

const frames = (n = 2) => new Promise<void>((resolve) => {
  const tick = (left: number) => (left === 0 ? resolve() : requestAnimationFrame(() => tick(left - 1)));
  tick(n);
});

async function widget(attributes: Record<string, string> = {}, before?: HTMLElement): Promise<QuatlabHypersphere> {
  const el = document.createElement('quatlab-hypersphere');
  for (const [k, v] of Object.entries(attributes)) el.setAttribute(k, v);
  if (before) document.body.append(before);
  document.body.append(el);
  await expect.poll(() => el.points).toBeDefined();
  await frames(3);
  return el;
}

const $ = <T extends Element = HTMLElement>(el: Element, selector: string) => el.shadowRoot!.querySelector(selector) as T;
const alertText = (el: Element) => $(el, '[role="alert"]').textContent ?? '';
const readout = (el: Element) => $(el, '.readout').textContent ?? '';

/** How many pixels of a canvas are drawn (not transparent), and a checksum of them. */
function pixels(el: Element, selector = 'canvas.s3'): { drawn: number; sum: number } {
  const canvas = $<HTMLCanvasElement>(el, selector);
  const data = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
  let drawn = 0;
  let sum = 0;
  for (let i = 3; i < data.length; i += 4) {
    if (data[i] > 0) drawn++;
    sum += data[i - 3] * ((i % 13) + 1);
  }
  return { drawn, sum };
}

function expectNear(actual: readonly number[] | null | undefined, expected: readonly number[], what: string) {
  expect(actual, what).not.toBeNull();
  for (let i = 0; i < 3; i++) expect(Math.abs(actual![i] - expected[i]), `${what}: [${actual}] vs [${expected}]`).toBeLessThanOrEqual(1e-9);
}

describe('<quatlab-hypersphere>', () => {
  it('slerp mode: current is the projection of slerp(from, to, u) as u changes; antipodes are −from, −to', async () => {
    const from = Quaternion.fromAxisAngle([1, 0, 0], 60, 'deg');
    const to = Quaternion.fromAxisAngle([0, 1, 1], 150, 'deg');
    const el = await widget({ from: 'axis 1 0 0 angle 60deg', to: 'axis 0 1 1 angle 150deg' });
    expect(pixels(el).drawn, 'the S³ view is drawn').toBeGreaterThan(1000);
    expect(pixels(el, 'canvas.body-view').drawn, 'the body is drawn').toBeGreaterThan(500);
    const before = pixels(el).sum;
    for (const u of [0, 0.1, 0.37, 0.5, 0.9, 1]) {
      el.u = u;
      expectNear(el.points!.current, stereographic(slerp(from, to, u)), `current at u = ${u}`);
      expect(el.quaternion.equals(slerp(from, to, u), 1e-12), 'quaternion is slerp(from, to, u)').toBe(true);
    }
    await frames(3);
    expect(pixels(el).sum, 'the view moves with u').not.toBe(before);
    const p = el.points!;
    expectNear(p.from, stereographic(from), 'from');
    expectNear(p.to, stereographic(to), 'to');
    expectNear(p.fromAntipode, stereographic(from.scale(-1)), '−from');
    expectNear(p.toAntipode, stereographic(to.scale(-1)), '−to');
    // A point and its antipode: p and −p/|p|² (inversion through the unit sphere, reflected).
    const [x, y, z] = p.from!;
    const r2 = x * x + y * y + z * z;
    expectNear(p.fromAntipode, [-x / r2, -y / r2, -z / r2], 'the antipode is −p/|p|²');
    expect(readout(el)).toContain('u = 1.00');
    expect($(el, 'canvas.s3').getAttribute('aria-label'), 'described for screen readers').toMatch(/q₁ at \(.*\), q₂ at \(.*\).*same rotations/);
    expect(alertText(el)).toBe('');
  });

  it('a non-unit by is normalized, and the note says so', async () => {
    const el = await widget({ mode: 'right', by: '0 0 0 2', u: '1' });
    expect($(el, '.note').textContent).toContain('Not unit: ‖by‖ = 2; normalized first');
    expectNear(el.points!.current, [0, 0, 1], 'm = k projects to k');
  });

  it('a non-unit end is normalized, and the note says so', async () => {
    const el = await widget({ from: '2 0 0 0', to: '0 0 0 3' });
    expect($(el, '.note').textContent).toMatch(/Not unit: ‖from‖ = 2, ‖to‖ = 3; normalized first/);
    el.u = 0.5;
    expectNear(el.points!.current, stereographic(slerp(Quaternion.identity(), Quaternion.fromWXYZ(0, 0, 0, 1), 0.5)), 'current');
  });

  it('left and right modes move the sphere and the circles by m = slerp(1, by, u)', async () => {
    for (const mode of ['left', 'right']) {
      const el = await widget({ mode, by: 'axis 1 0 0 angle 120deg', u: '0' });
      const by = Quaternion.fromAxisAngle([1, 0, 0], 120, 'deg');
      const start = pixels(el);
      expect(start.drawn, `${mode}: drawn`).toBeGreaterThan(1000);
      el.u = 0.7;
      await frames(3);
      expect(pixels(el).sum, `${mode}: the sphere moved`).not.toBe(start.sum);
      expectNear(el.points!.current, stereographic(slerp(Quaternion.identity(), by, 0.7)), `${mode}: where 1 went`);
      expect($(el, '.caption').textContent).toContain('4D rotation');
      expect($(el, '.canvases').dataset.body, 'no body view').toBe('off');
      el.remove();
    }
  });

  it('left and right captions say where the two multiplications agree and differ, and the legend says m·1 or 1·m', async () => {
    // The claims, checked: with m = (cos α, sin α n), m p and p m agree on the 1–n plane and
    // turn the plane ⊥ n opposite ways; q p q⁻¹ fixes 1 and n and turns ⊥ n by 2α.
    const alpha = 0.7;
    const n = [0, 0.6, 0.8];
    const m = Quaternion.fromScalarVector(Math.cos(alpha), n.map((c) => c * Math.sin(alpha)) as [number, number, number]);
    const pure = (v: number[]) => Quaternion.fromScalarVector(0, v as [number, number, number]);
    for (const p of [Quaternion.identity(), pure(n)]) expect(m.mul(p).equals(p.mul(m), 1e-15), `on the 1–n plane: ${p}`).toBe(true);
    const u = pure([1, 0, 0]);
    const [left, right] = [m.mul(u), u.mul(m)];
    expect(left.w === 0 && right.w === 0 && Math.abs(left.dot(right) - Math.cos(2 * alpha)) < 1e-15, 'opposite turns ⊥ n').toBe(true);
    const el = await widget({ mode: 'right', by: 'axis 1 0 0 angle 120deg', u: '0.5' });
    const caption = $(el, '.caption').textContent!;
    expect(caption).toContain('On the plane of 1 and n it agrees with m p');
    expect(caption).toContain('on the plane of the pure quaternions ⊥ n it turns by α the other way (a right-isoclinic rotation)');
    expect(caption).toContain('which is why it fixes 1 and n');
    expect(caption).not.toContain('turning the other way. q p q⁻¹');
    expect($(el, '[data-key="current"] .math').textContent).toBe('m = 1·m, where 1 goes');
    el.setAttribute('mode', 'left');
    expect($(el, '.caption').textContent).toContain('(a left-isoclinic rotation)');
    expect($(el, '[data-key="current"] .math').textContent).toBe('m = m·1, where 1 goes');
    el.setAttribute('mode', 'double-cover');
    expect($(el, '.caption').textContent).toContain('because the signs cancel in (−q) p (−q)⁻¹ = (−q) p (−q⁻¹) = q p q⁻¹');
    expect($(el, '[data-key="current"] .math').textContent).toBe('q');
  });

  it('double cover: q = −1 at 360° (at infinity), the same orientation as θ − 360° past it', async () => {
    const el = await widget({ mode: 'double-cover', axis: '0 0 1', angle: '360deg' });
    expect(readout(el)).toMatch(/θ = 360° · q = −1, at infinity/);
    expect(el.points!.current, 'q = −1 is at infinity').toBeNull();
    expect(el.quaternion.equals(Quaternion.fromWXYZ(-1, 0, 0, 0), 1e-12)).toBe(true);
    expect(pixels(el).drawn).toBeGreaterThan(1000);
    el.setAttribute('angle', '400deg');
    expect(readout(el)).toContain('the same orientation as θ − 360° = 40°');
    const q = Quaternion.fromAxisAngle([0, 0, 1], 400, 'deg');
    expectNear(el.points!.current, stereographic(q), 'current at 400°');
    expect(q.sameRotation(Quaternion.fromAxisAngle([0, 0, 1], 40, 'deg')), 'same rotation as 40°').toBe(true);
    el.angle = Math.PI; // 180°: q = k, on the unit sphere
    expectNear(el.points!.current, [0, 0, 1], 'θ = 180° projects to n');
    expect(el.u).toBeCloseTo(0.25, 12);
  });

  it('plays to the end and pauses; Space on the view toggles; the slider is a user change', async () => {
    const el = await widget({ u: '0.9' });
    const events: HypersphereChangeDetail[] = [];
    el.addEventListener('quatlab-change', (e) => events.push((e as CustomEvent<HypersphereChangeDetail>).detail));
    el.play();
    expect(el.playing).toBe(true);
    await expect.poll(() => el.u).toBe(1);
    expect(el.playing, 'stops at the end').toBe(false);
    expect(events, 'no event for the animation').toEqual([]);
    $<HTMLCanvasElement>(el, 'canvas.s3').focus();
    await userEvent.keyboard(' ');
    expect(el.playing, 'Space plays').toBe(true);
    await userEvent.keyboard(' ');
    expect(el.playing, 'Space pauses').toBe(false);
    const slider = $<HTMLInputElement>(el, 'input[type="range"]');
    slider.value = '0.25';
    slider.dispatchEvent(new Event('input', { bubbles: true }));
    expect(el.u).toBe(0.25);
    expect(events).toHaveLength(1);
    expectNear(events[0].points.current, el.points!.current!, 'event detail');
  });

  it('stops while off-screen', async () => {
    const spacer = document.createElement('div');
    spacer.style.height = '3000px';
    const el = await widget({}, spacer);
    el.play();
    await frames(5);
    expect(el.playing, 'wanted').toBe(true);
    expect(el.animating, 'but no frames off-screen').toBe(false);
    expect(el.u).toBe(0);
    el.scrollIntoView();
    await expect.poll(() => el.animating).toBe(true);
    el.pause();
  });

  it('reports bad attributes inline and keeps working', async () => {
    const el = document.createElement('quatlab-hypersphere');
    for (const [k, v] of Object.entries({ mode: 'spin', from: 'axis 0 0 0 angle 1', u: '2' })) el.setAttribute(k, v);
    document.body.append(el);
    await expect.poll(() => alertText(el)).not.toBe('');
    expect(el.points, 'a refused mode, ends and u: nothing shown').toBeUndefined();
    const text = alertText(el);
    expect(text).toContain('mode="spin"');
    expect(text).toContain('from="axis 0 0 0 angle 1"');
    expect(text).toContain('u="2"');
    el.setAttribute('mode', 'double-cover');
    el.setAttribute('angle', '900deg');
    expect(alertText(el)).toContain('angle="900deg": θ must be from 0 to 720°');
    expect(() => (el.u = 3)).toThrow(/OUT_OF_RANGE|closed interval/);
    el.setAttribute('angle', '90deg');
    expect(readout(el)).toContain('θ = 90°');
  });

  it('a phone (375 px) gets a layout of its own: the S³ view full width and square, the sphere larger, the labels sized for it', async () => {
    // How big a unit is on the screen (from 1 to the farthest of i, j, k), and the labels' height against it.
    const measure = (el: QuatlabHypersphere) => {
      const { dots, labels, names } = el.labelBoxes!;
      const at = (name: string) => dots[names.indexOf(name)];
      const unit = Math.max(...['i', 'j', 'k'].map((n) => Math.hypot(at(n).x - at('1').x, at(n).y - at('1').y)));
      return { unit, label: Math.max(...labels.map((l) => l.h)) / unit };
    };
    const holder = document.createElement('div');
    holder.style.width = '375px';
    const el = await widget({ from: 'axis 1 0 0 angle 60deg', to: 'axis 0 1 1 angle 150deg', u: '0.4' }, holder);
    holder.append(el);
    await frames(4);
    const canvas = $<HTMLCanvasElement>(el, 'canvas.s3').getBoundingClientRect();
    const inner = el.getBoundingClientRect().width;
    expect(canvas.width, 'the S³ view takes the width').toBeGreaterThan(0.9 * inner - 30);
    expect(Math.abs(canvas.height - canvas.width), 'and is square').toBeLessThan(2);
    const phone = measure(el);
    expect(phone.unit, 'a unit of S³ is large enough to tell the marks apart').toBeGreaterThan(60);
    expect(phone.label, 'labels small next to the sphere').toBeLessThan(0.3);
    // A q far out (θ = 400°: −5.67 along n) is drawn at the edge of this view, with its label, not beyond it.
    el.setAttribute('mode', 'double-cover');
    el.setAttribute('angle', '400deg');
    await frames(3);
    const { dots, labels, names } = el.labelBoxes!;
    const q = names.indexOf('q');
    expect(q, 'q is labelled').toBeGreaterThanOrEqual(0);
    const box = $<HTMLCanvasElement>(el, 'canvas.s3').getBoundingClientRect();
    for (const [what, p, half] of [['the mark', dots[q], dots[q].r], ['the label', labels[q], labels[q].h / 2]] as const) {
      expect(p.y + half, `${what} of q inside the view`).toBeLessThanOrEqual(box.height);
      expect(p.y - half, `${what} of q inside the view`).toBeGreaterThanOrEqual(0);
    }
    el.setAttribute('mode', 'slerp');
    // Wider again: the wide view (4:3, the camera farther back).
    holder.style.width = '1000px';
    await expect.poll(() => Math.round($<HTMLCanvasElement>(el, 'canvas.s3').getBoundingClientRect().height / $<HTMLCanvasElement>(el, 'canvas.s3').getBoundingClientRect().width * 100)).toBe(75);
    await frames(4);
    expect(measure(el).label, 'the wide view keeps its label size').toBeGreaterThan(0.33);
  });

  it('mode reflects to its attribute', async () => {
    const el = await widget({ mode: 'left' });
    el.mode = 'double-cover';
    expect(el.getAttribute('mode')).toBe('double-cover');
    expect($(el, '.t-label').textContent, 'the slider is θ').toBe('θ');
  });

  it('a page with every element has one WebGL context', async () => {
    const before = contexts.length;
    for (const tag of ELEMENT_TAGS) {
      document.body.append(document.createElement(tag));
    }
    const el = document.querySelector('quatlab-hypersphere')!;
    await expect.poll(() => el.points).toBeDefined();
    await frames(3);
    expect(contexts.length - before, 'no new context beyond the shared one').toBeLessThanOrEqual(1);
    expect(contexts.length, 'one in all').toBe(1);
  });
});

describe('<quatlab-hypersphere> in embed.html', () => {
  it('mounts from an embed link (widget=hypersphere) with the state the link carries', async () => {
    const container = document.createElement('div');
    document.body.append(container);
    const el = mountEmbed('?widget=hypersphere&mode=double-cover&axis=1+0+0&angle=540deg', container) as QuatlabHypersphere;
    expect(el?.localName).toBe('quatlab-hypersphere');
    await expect.poll(() => el.points).toBeDefined();
    expectNear(el.points!.current, [-1, 0, 0], 'θ = 540° about x projects to −n');
    expect(readout(el)).toContain('θ = 540°');
  });
});
