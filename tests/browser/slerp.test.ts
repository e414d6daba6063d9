// <quatlab-slerp> in a real Chromium: the body's orientation is the core's slerp (short and
// long way, and the edge cases), the slider, the keys and dragging drive it, the animation
// stops when nobody can see it, compare mode's plot is straight for slerp, bad attributes
// are reported inline.
import fc from 'fast-check';
import { userEvent } from 'vitest/browser';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { Quaternion, nlerp, slerp, traceSlerp } from '../../web/src/index.js';
import '../../web/src/elements.js';
// Counts WebGL contexts from the start: the shared renderer must make exactly one.
import { webglContexts as contexts, frames, alertText, elementTests, mount } from './page.js';
import type { QuatlabSlerp } from '../../web/src/elements.js';

const errors = elementTests();

afterEach(() => {
  vi.restoreAllMocks();
});

function widget(attributes: Record<string, string> = {}, before?: HTMLElement): Promise<QuatlabSlerp> {
  if (before) document.body.append(before);
  return mount<QuatlabSlerp>('quatlab-slerp', attributes, (el) => el.trace);
}

const shadow = (el: Element) => el.shadowRoot!;
const $ = <T extends Element = HTMLElement>(el: Element, selector: string) => shadow(el).querySelector(selector) as T;
const noteText = (el: Element) => $(el, 'p.note').textContent ?? '';
const formulaText = (el: Element) => $(el, '.formula').textContent ?? '';
const lostDigitsNote = (el: Element) =>
  [...shadow(el).querySelectorAll('.formula [data-term="note"]')].find((p) => p.textContent!.includes('digits')) ?? null;

/** Sum of the view's pixels: changes when what it shows changes. */
function pixels(el: Element): number {
  const canvas = $<HTMLCanvasElement>(el, 'canvas');
  const data = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
  let sum = 0;
  for (let i = 0; i < data.length; i += 7) sum += data[i] * ((i % 13) + 1);
  return sum;
}

/** Expects the body drawn at `u` to be exactly the core's slerp. */
function expectSlerp(el: QuatlabSlerp, from: Quaternion, to: Quaternion, u: number, shortest: boolean) {
  el.u = u;
  const expected = slerp(from, to, u, { shortest });
  const shown = el.current;
  expect(shown.toArray('wxyz'), `body at u = ${u}, ${shortest ? 'shortest' : 'long'} path`).toEqual(expected.toArray('wxyz'));
  expect(el.trace, 'the formula panel shows the core trace').toEqual(traceSlerp(from, to, u, { shortest }));
}

const sampleU = [0, 0.1, 0.25, 0.5, 0.73, 0.999, 1];

describe('<quatlab-slerp> orientation', () => {
  it('the body is at the core’s slerp(q₁, q₂, u), both ways round; the formula shows the trace', async () => {
    const from = Quaternion.fromAxisAngle([1, 0, 0], 30, 'deg');
    const to = Quaternion.fromWXYZ(-0.5, 0, 0, -0.8660254037844386); // 120° about z, written with w < 0
    const el = await widget({ from: '0.9659258262890683 0.25881904510252074 0 0', to: '-0.5 0 0 -0.8660254037844386' });
    expect(from.equals(el.from, 1e-15)).toBe(true);
    for (const u of sampleU) expectSlerp(el, el.from, to, u, true);
    el.setAttribute('path', 'long');
    expect(($(el, 'input[name="shortest"]') as HTMLInputElement).checked).toBe(false);
    for (const u of sampleU) expectSlerp(el, el.from, to, u, false);
    // The long way is really another path: halfway, the two differ as rotations.
    el.u = 0.5;
    expect(el.current.sameRotation(slerp(el.from, to, 0.5), 1e-6), 'long and short differ at u = ½').toBe(false);
    // The dot product's sign is shown, and what it means.
    expect($(el, '.dot-sign').textContent).toContain('< 0');
    expect(formulaText(el)).toContain('long way');
    const text = $(el, '[data-term="result"]').textContent!;
    expect(text).toContain(el.trace!.result.w.toFixed(4).replace(/0+$/, ''));
  });

  it('matches the core for random pairs and u', async () => {
    const el = await widget();
    const c = fc.double({ min: -1, max: 1, noNaN: true });
    await fc.assert(
      fc.asyncProperty(fc.tuple(c, c, c, c), fc.tuple(c, c, c, c), fc.double({ min: 0, max: 1, noNaN: true }), fc.boolean(), async (a, b, u, shortest) => {
        fc.pre(Math.hypot(...a) > 0.1 && Math.hypot(...b) > 0.1);
        el.setAttribute('from', a.join(' '));
        el.setAttribute('to', b.join(' '));
        el.setAttribute('path', shortest ? 'shortest' : 'long');
        expect(alertText(el)).toBe('');
        // (equals, not toEqual: an attribute cannot carry −0)
        expect(el.from.equals(Quaternion.fromWXYZ(...a)) && el.to.equals(Quaternion.fromWXYZ(...b)), 'attributes read').toBe(true);
        expectSlerp(el, el.from, el.to, u, shortest);
      }),
      { numRuns: 30 },
    );
  });

  it('reads axis–angle, Euler and quaternion notations', async () => {
    const el = await widget({ from: 'axis 0 0 2 angle 90deg', to: 'euler 90deg 0 45deg ZYX extrinsic' });
    expect(el.from.equals(Quaternion.fromAxisAngle([0, 0, 1], 90, 'deg'), 1e-15)).toBe(true);
    expect(el.to.equals(Quaternion.fromEuler([Math.PI / 2, 0, Math.PI / 4], 'ZYX', 'extrinsic'), 1e-15)).toBe(true);
    el.setAttribute('to', 'euler π/2, 0, 0');
    expect(el.to.equals(Quaternion.fromEuler([Math.PI / 2, 0, 0]), 1e-15)).toBe(true);
    el.setAttribute('to', '0.5 + 0.5i + 0.5j + 0.5k');
    expect(el.to.toArray('wxyz')).toEqual([0.5, 0.5, 0.5, 0.5]);
    expect(alertText(el)).toBe('');
  });

  it('q₁ = q₂: no turn, the nlerp fallback is used and explained', async () => {
    const el = await widget({ from: 'axis 0 1 0 angle 40deg', to: 'axis 0 1 0 angle 40deg' });
    for (const u of sampleU) {
      el.u = u;
      expect(el.current.equals(el.from, 1e-15), `u = ${u}`).toBe(true);
    }
    expect(el.trace!.method).toBe('nlerp-fallback');
    expect(formulaText(el)).toMatch(/replaces the division by nlerp/);
    expect(alertText(el)).toBe('');
  });

  it('q₁ = −q₂: the same rotation the short way; a full turn the long way; nlerp’s gap is explained', async () => {
    const el = await widget({ from: '0.8 0.6 0 0', to: '-0.8 -0.6 0 0', compare: 'nlerp' });
    for (const u of sampleU) {
      el.u = u;
      expect(el.current.sameRotation(el.from), `short way, u = ${u}`).toBe(true);
    }
    expect(el.trace!.negated).toBe(true);
    expect(el.trace!.method).toBe('nlerp-fallback');
    el.setAttribute('path', 'long');
    for (const u of sampleU) expectSlerp(el, el.from, el.to, u, false);
    expect(el.trace!.method).toBe('antipodal');
    el.u = 0.5;
    expect(el.current.sameRotation(el.from, 1e-6), 'halfway round a full turn').toBe(false);
    expect(formulaText(el)).toMatch(/every great circle/);
    expect($(el, '.plot-note').textContent).toMatch(/undefined at u = ½/);
    expect(alertText(el)).toBe('');
  });

  it('at q₁·q₂ = 0 (a half turn from 1) neither q₂ nor −q₂ is "the nearer": both are 90° away, and the readout says = 0', async () => {
    const el = await widget({ from: '1 0 0 0', to: '0 0 1 0' });
    expect(el.trace!.dot, "the core's q₁·q₂").toBe(0);
    const aside = $(el, '.formula [data-term="dot"] .aside').textContent;
    expect(aside).toBe('q₁·q₂ = 0: q₂ and −q₂ are equally near (90° each on the sphere); slerp keeps q₂.');
    expect(formulaText(el)).not.toContain('nearer of q₂ and −q₂');
    const sign = $(el, '.dot-sign');
    expect(sign.textContent).toMatch(/^q₁·q₂ = 0\b/);
    expect(sign.textContent).not.toContain('≥');
    expect(sign.dataset.sign).toBe('zero');
    // Within the exercise's tolerance (|q₁·q₂| < 1e-9) it is still 0; just outside it is not.
    el.setAttribute('to', `${5e-10} 0 1 0`);
    expect(el.trace!.dot).toBeGreaterThan(0);
    expect($(el, '.formula [data-term="dot"] .aside').textContent).toContain('equally near');
    expect($(el, '.dot-sign').textContent).toMatch(/^q₁·q₂ = 0:/);
    el.setAttribute('to', `${-5e-10} 0 1 0`);
    expect(el.trace!.negated, 'the core still takes −q₂ for a dot below 0').toBe(true);
    expect($(el, '.formula [data-term="dot"] .aside').textContent).toContain('equally near (90° each on the sphere); slerp takes −q₂.');
    el.setAttribute('to', `${1e-6} 0 1 0`);
    expect($(el, '.formula [data-term="dot"] .aside').textContent).toContain('nearer of q₂ and −q₂');
    expect($(el, '.dot-sign').textContent).toContain('≥ 0');
  });

  it('near-antipodal inputs follow the core both ways, with a note on lost digits the long way', async () => {
    const to = Quaternion.fromWXYZ(-0.8, -0.6, 1e-4, 0).normalize();
    const el = await widget({ from: '0.8 0.6 0 0', to: to.toArray('wxyz').join(' ') });
    for (const u of sampleU) expectSlerp(el, el.from, el.to, u, true);
    el.setAttribute('path', 'long');
    for (const u of sampleU) expectSlerp(el, el.from, el.to, u, false);
    expect(el.trace!.method).toBe('slerp');
    // q₁·q₂ = −(1 − 5·10⁻⁹) is not −1 (that would be q₂ = −q₁): it is shown with the digits that say so.
    expect($(el, '.formula [data-term="dot"] annotation').textContent).toMatch(/^q_1\\cdot q_2 = -0\.9999999950 < 0/);
    // sin ω ≈ 10⁻⁴: halfway the weights are ≈ 2·10⁴, and about 4 digits go; the ends are exact.
    el.u = 0.5;
    expect(formulaText(el)).toMatch(/about 4 of the 16 digits are lost/);
    for (const u of [0, 1]) {
      el.u = u;
      expect(lostDigitsNote(el), `u = ${u} is an end, returned exactly`).toBeNull();
    }
  });

  it('says digits are lost only where the weights are large: not for nearby orientations, and from 10 on the long way', async () => {
    // Orientations 0.01°–0.1° apart: sin ω < 10⁻³, yet the weights are ≈ 1 − u and u.
    for (const degrees of [0.01, 0.05, 0.1]) {
      const el = await widget({ from: '1 0 0 0', to: `axis 1 2 2 angle ${degrees}deg` });
      for (const u of sampleU) {
        el.u = u;
        expect(el.trace!.method, `${degrees}° apart is plain slerp`).toBe('slerp');
        expect(el.trace!.sinOmega, `${degrees}° apart: sin ω is small`).toBeLessThan(1e-3);
        expect(lostDigitsNote(el), `${degrees}° apart, u = ${u}: nothing is lost`).toBeNull();
      }
    }
    // The long way from 1 to θ about z: ω = θ/2, and at u = ½ both weights are 1/(2 cos(ω/2)),
    // so |w₁| + |w₂| = 1/cos(θ/4) crosses 10 between θ = 336° (9.57) and 338° (10.4).
    for (const [degrees, noted] of [[336, false], [338, true]] as const) {
      const el = await widget({ from: '1 0 0 0', to: `axis 0 0 1 angle ${degrees}deg`, path: 'long', u: '0.5' });
      const growth = 1 / Math.cos((degrees * Math.PI) / 720);
      expect(Math.abs(el.trace!.weightFrom) + Math.abs(el.trace!.weightTo)).toBeCloseTo(growth, 9);
      expect(lostDigitsNote(el) !== null, `${degrees}° the long way: |w₁| + |w₂| = ${growth.toFixed(2)}`).toBe(noted);
      if (noted) expect(lostDigitsNote(el)!.textContent).toContain('about 1 of the 16 digits is lost');
    }
  });

  it('non-unit inputs are normalized, with a visible note', async () => {
    const el = await widget({ from: '2 0 0 0', to: '0 0 0 3', u: '0.5' });
    expect(noteText(el)).toMatch(/Not unit: ‖from‖ = 2, ‖to‖ = 3/);
    expect(el.current.isUnit(1e-12)).toBe(true);
    expect(el.current.equals(slerp(Quaternion.identity(), Quaternion.fromWXYZ(0, 0, 0, 1), 0.5), 1e-15)).toBe(true);
    // Four typed digits of √2/2: unit up to rounding, said gently.
    el.setAttribute('to', '0.7071 0 0.7071 0');
    expect(noteText(el)).toMatch(/^Not unit: ‖from‖ = 2, ‖to‖ = 0\.99999/);
    el.setAttribute('from', '1 0 0 0');
    expect(noteText(el)).toMatch(/^Unit up to the rounding of the digits given \(‖to‖ = 0\.99999/);
    el.setAttribute('to', '0 0 0 1');
    expect(noteText(el)).toBe('');
  });
});

describe('<quatlab-slerp> controls', () => {
  it('the slider and its keys drive u and fire quatlab-change; programmatic changes fire nothing', async () => {
    const el = await widget({ to: 'axis 0 0 1 angle 120deg' });
    const changes: CustomEvent[] = [];
    document.body.addEventListener('quatlab-change', (e) => changes.push(e as CustomEvent));
    const before = pixels(el);
    const slider = $<HTMLInputElement>(el, 'input[name="u"]');
    slider.value = '0.4';
    slider.dispatchEvent(new Event('input', { bubbles: true }));
    expect(el.u).toBe(0.4);
    expect(changes).toHaveLength(1);
    expect(changes[0].bubbles && changes[0].composed).toBe(true);
    expect(changes[0].detail.current.equals(slerp(el.from, el.to, 0.4), 1e-15)).toBe(true);
    await frames(3);
    expect(pixels(el), 'the view was redrawn').not.toBe(before);
    slider.focus();
    await userEvent.keyboard('{ArrowRight}');
    expect(el.u).toBeCloseTo(0.41, 12);
    await userEvent.keyboard('{End}');
    expect(el.u).toBe(1);
    expect(el.current.equals(slerp(el.from, el.to, 1), 1e-15)).toBe(true);
    await userEvent.keyboard('{Home}');
    expect(el.u).toBe(0);
    expect(changes.length).toBeGreaterThanOrEqual(4);
    const n = changes.length;
    el.u = 0.7;
    el.setAttribute('path', 'long');
    expect(changes, 'no event for programmatic changes').toHaveLength(n);
    expect($(el, '.u-value').textContent).toBe('0.70');
  });

  it('is keyboard operable: Play with Enter, Space on the view, every control labelled', async () => {
    const el = await widget({ duration: '20s' });
    const play = $<HTMLButtonElement>(el, 'button.play');
    play.focus();
    await userEvent.keyboard('{Enter}');
    expect(el.playing).toBe(true);
    expect(play.getAttribute('aria-pressed')).toBe('true');
    await expect.poll(() => el.u).toBeGreaterThan(0);
    $<HTMLCanvasElement>(el, 'canvas').focus();
    await userEvent.keyboard(' ');
    expect(el.playing).toBe(false);
    const u = el.u;
    await frames(5);
    expect(el.u, 'paused').toBe(u);
    for (const input of shadow(el).querySelectorAll('input, select, button')) {
      const labelled = input.closest('label') || input.getAttribute('aria-label') || input.textContent?.trim() || shadow(el).querySelector(`label[for="${input.id}"]`);
      expect(labelled, `${input.getAttribute('name') ?? input.className} is labelled`).toBeTruthy();
    }
  });

  it('plays to the end and stops; with loop it turns back', async () => {
    const el = await widget({ duration: '0.3s' });
    el.play();
    await expect.poll(() => el.playing).toBe(false);
    expect(el.u).toBe(1);
    expect(el.current.equals(slerp(el.from, el.to, 1), 1e-15)).toBe(true);
    el.play();
    expect(el.u, 'not looping: again from 0').toBe(0);
    el.pause();
    el.u = 1;
    el.setAttribute('loop', '');
    el.play();
    // Looping from the end: down to 0, then up again.
    const seen: number[] = [1];
    const turnedUp = () => {
      const low = seen.indexOf(Math.min(...seen));
      return seen[low] < 0.2 && seen.slice(low).some((u) => u > seen[low] + 0.1);
    };
    await expect
      .poll(async () => {
        await frames(1);
        seen.push(el.u);
        return turnedUp();
      }, { interval: 10 })
      .toBe(true);
    expect(seen.slice(0, 3).every((u, i) => i === 0 || u <= seen[i - 1]), 'went down first').toBe(true);
    expect(el.playing, 'still playing after bouncing').toBe(true);
    el.pause();
  });

  it('the animation stops while hidden, off-screen or in a hidden tab, and resumes', async () => {
    const el = await widget({ duration: '30s', loop: '' });
    el.play();
    await expect.poll(() => el.animating).toBe(true);
    // Hidden element.
    el.hidden = true;
    await expect.poll(() => el.animating).toBe(false);
    let u = el.u;
    await frames(5);
    expect(el.u, 'no frames while hidden').toBe(u);
    expect(el.playing, 'still wanted').toBe(true);
    el.hidden = false;
    await expect.poll(() => el.u).toBeGreaterThan(u);
    // Off-screen: pushed below the viewport.
    const spacer = document.createElement('div');
    spacer.style.height = '5000px';
    el.before(spacer);
    window.scrollTo(0, 0);
    await expect.poll(() => el.animating).toBe(false);
    u = el.u;
    await frames(5);
    expect(el.u, 'no frames off-screen').toBe(u);
    el.scrollIntoView();
    await expect.poll(() => el.animating).toBe(true);
    // Hidden tab.
    Object.defineProperty(document, 'hidden', { configurable: true, get: () => true });
    document.dispatchEvent(new Event('visibilitychange'));
    expect(el.animating).toBe(false);
    u = el.u;
    await frames(5);
    expect(el.u, 'no frames in a hidden tab').toBe(u);
    delete (document as { hidden?: boolean }).hidden;
    document.dispatchEvent(new Event('visibilitychange'));
    expect(el.animating).toBe(true);
    el.pause();
    expect(el.animating).toBe(false);
    spacer.remove();
  });

  it('does not autoplay when the user prefers reduced motion, and says so', async () => {
    const real = window.matchMedia.bind(window);
    vi.spyOn(window, 'matchMedia').mockImplementation((query: string) =>
      query.includes('prefers-reduced-motion') ? ({ matches: true, media: query } as MediaQueryList) : real(query),
    );
    const el = await widget({ autoplay: '' });
    await frames(5);
    expect(el.playing).toBe(false);
    expect(el.u).toBe(0);
    expect(noteText(el)).toMatch(/reduced motion/);
    vi.restoreAllMocks();
    const other = await widget({ autoplay: '', duration: '30s' });
    expect(other.playing, 'autoplay otherwise').toBe(true);
    other.pause();
  });

  it('speed scales the animation; removing and re-adding the element keeps it working', async () => {
    const el = await widget({ duration: '30s' });
    const speed = $<HTMLSelectElement>(el, 'select[name="speed"]');
    speed.value = '2';
    speed.dispatchEvent(new Event('change', { bubbles: true }));
    el.u = 0.5;
    el.remove();
    document.body.append(el);
    await frames(3);
    expectSlerp(el, el.from, el.to, 0.25, true);
    el.play();
    await expect.poll(() => el.u).toBeGreaterThan(0.25);
    el.pause();
    expect(el.animating).toBe(false);
  });

  it('dragging (arcball) or the arrow keys turn an end orientation', async () => {
    const el = await widget({ u: '0.5' });
    const changes: CustomEvent[] = [];
    el.addEventListener('quatlab-change', (e) => changes.push(e as CustomEvent));
    const radio = $<HTMLInputElement>(el, 'input[name="drag"][value="to"]');
    radio.click();
    const canvas = $<HTMLCanvasElement>(el, 'canvas');
    const r = canvas.getBoundingClientRect();
    const to = el.to;
    const at = (dx: number) => ({ pointerId: 7, bubbles: true, clientX: r.left + r.width / 2 + dx, clientY: r.top + r.height / 2 });
    canvas.dispatchEvent(new PointerEvent('pointerdown', at(0)));
    canvas.dispatchEvent(new PointerEvent('pointermove', at(40)));
    canvas.dispatchEvent(new PointerEvent('pointerup', at(40)));
    expect(el.to.sameRotation(to, 1e-6), 'q₂ turned').toBe(false);
    expect(el.from.equals(Quaternion.identity())).toBe(true);
    expect(changes.length).toBeGreaterThan(0);
    expect(el.current.equals(slerp(el.from, el.to, 0.5), 1e-15)).toBe(true);
    $<HTMLInputElement>(el, 'input[name="drag"][value="from"]').click();
    canvas.focus();
    await userEvent.keyboard('{ArrowLeft}');
    expect(el.from.sameRotation(Quaternion.identity(), 1e-6), 'q₁ turned by the keys').toBe(false);
    expect(el.current.equals(slerp(el.from, el.to, 0.5), 1e-15)).toBe(true);
  });
});

describe('<quatlab-slerp> compare mode', () => {
  /** The plot's points in SVG units. */
  function curve(el: Element, which: 'slerp' | 'nlerp'): [number, number][] {
    const d = $(el, `.plot path.${which}`).getAttribute('d')!;
    return [...d.matchAll(/[ML]([\d.]+) ([\d.]+)/g)].map((m) => [Number(m[1]), Number(m[2])]);
  }

  /** Largest distance of a point from the line through the first and last. */
  function bend(points: [number, number][]): number {
    const [[x0, y0], [x1, y1]] = [points[0], points[points.length - 1]];
    const length = Math.hypot(x1 - x0, y1 - y0);
    return Math.max(...points.map(([x, y]) => Math.abs((x1 - x0) * (y0 - y) - (x0 - x) * (y1 - y0)) / length));
  }

  it('the angle against u is a straight line for slerp and a curve for nlerp', async () => {
    const el = await widget({ from: '1 0 0 0', to: '0 0 1 0', compare: 'nlerp' });
    expect($(el, '.plot').hidden).toBe(false);
    const s = curve(el, 'slerp');
    const n = curve(el, 'nlerp');
    expect(s.length).toBeGreaterThan(20);
    expect(bend(s), 'slerp: linear within 0.05 SVG units').toBeLessThan(0.05);
    expect(bend(n), 'nlerp: visibly curved (about 7° off the line at most, for a half turn)').toBeGreaterThan(3);
    expect($(el, '.plot svg').textContent).toContain('180°');
    // The nlerp body is drawn where the core's nlerp is.
    el.u = 0.3;
    expect(nlerp(el.from, el.to, 0.3).sameRotation(slerp(el.from, el.to, 0.3), 1e-3)).toBe(false);
    // The long way turns 2ω > 180°.
    el.setAttribute('to', '-0.5 0 0 -0.8660254037844386');
    el.setAttribute('path', 'long');
    expect($(el, '.plot svg').textContent).toContain('240°');
    expect(bend(curve(el, 'slerp'))).toBeLessThan(0.05);
    el.removeAttribute('compare');
    expect($(el, '.plot').hidden).toBe(true);
  });

  it('the compare toggle turns it on and fires quatlab-change', async () => {
    const el = await widget();
    const changes: CustomEvent[] = [];
    el.addEventListener('quatlab-change', (e) => changes.push(e as CustomEvent));
    $<HTMLInputElement>(el, 'input[name="compare"]').click();
    expect($(el, '.plot').hidden).toBe(false);
    expect(changes.map((c) => c.detail.compare)).toEqual([true]);
    $<HTMLInputElement>(el, 'input[name="shortest"]').click();
    expect(el.path).toBe('long');
    expect(changes.map((c) => c.detail.path)).toEqual(['shortest', 'long']);
  });
});

describe('<quatlab-slerp> errors and the page', () => {
  it('bad attributes show an inline alert naming attribute and value, and keep the last good state', async () => {
    const el = await widget({ from: '1 0 0 0', to: 'axis 0 0 1 angle 90deg', u: '0.25' });
    const good = { current: el.current, trace: el.trace, from: el.from, to: el.to };
    const bad: [string, string][] = [
      ['from', 'a b c'],
      ['from', '0 0 0 0'],
      ['to', 'axis 0 0 0 angle 90deg'],
      ['to', 'euler 1 2'],
      ['to', 'axis 1 0 0'],
      ['u', '1.5'],
      ['u', 'half'],
      ['duration', 'fast'],
      ['duration', '0s'],
      ['path', 'sideways'],
      ['compare', 'glerp'],
    ];
    for (const [name, value] of bad) {
      el.setAttribute(name, value);
      expect(alertText(el), `${name}="${value}"`).toContain(`${name}="${value}"`);
      expect(el.current.equals(good.current), 'last good orientation kept').toBe(true);
      expect(el.trace, 'last good trace kept').toEqual(good.trace);
      el.removeAttribute(name);
      if (name === 'from' || name === 'to' || name === 'u') el.setAttribute(name, { from: '1 0 0 0', to: 'axis 0 0 1 angle 90deg', u: '0.25' }[name]);
    }
    expect(alertText(el)).toBe('');
    expect(() => (el.u = 2)).toThrow(/closed interval/);
  });

  it('reflects from and to properties to attributes', async () => {
    const el = await widget();
    el.to = Quaternion.fromWXYZ(0, 1, 0, 0);
    expect(el.getAttribute('to')).toBe('0 1 0 0');
    el.from = 'axis 0 1 0 angle 1';
    expect(el.from.equals(Quaternion.fromAxisAngle([0, 1, 0], 1), 1e-15)).toBe(true);
    el.path = 'long';
    expect(el.getAttribute('path')).toBe('long');
  });

  it('slerp and rotation widgets on one page share one WebGL context and render', async () => {
    const els = Array.from({ length: 12 }, (_, i) => {
      const el = document.createElement(i % 3 ? 'quatlab-slerp' : 'quatlab-rotation');
      document.body.append(el);
      return el;
    });
    await expect.poll(() => els.every((e) => ('trace' in e ? e.trace : e.derivation))).toBeTruthy();
    els[1].scrollIntoView();
    await frames(4);
    expect(contexts, 'WebGL contexts created').toEqual(['webgl2']);
    expect(pixels(els[1]), 'a visible slerp widget drew something').toBeGreaterThan(0);
  });
});
