// Each element walked with the keyboard alone: Tab reaches every control in document order
// (one stop per radio group), each with a visible focus ring, and leaves the element at the
// end, as Shift+Tab does at the start (no trap); the keys each element documents work.
import { userEvent } from 'vitest/browser';
import { afterEach, beforeAll, describe, expect, it, vi } from 'vitest';
import { init } from '../../web/src/index.js';
import '../../web/src/elements.js';
import { canvasPixels, frames } from './helpers.js';

const errors = vi.spyOn(console, 'error');

beforeAll(() => init());
afterEach(() => {
  document.body.replaceChildren();
  expect(errors, 'no console errors').not.toHaveBeenCalled();
});

const ELEMENTS: [string, Record<string, string>, (el: HTMLElement) => unknown][] = [
  ['quatlab-rotation', { axis: '0 0 1', angle: '90deg', vector: '1 0 0' }, (el) => (el as HTMLElement & { derivation?: unknown }).derivation],
  ['quatlab-rotation', { mode: 'compose', quaternion: '2 0 0 2', vector: '1 0 1', compare: 'conjugate' }, (el) => (el as HTMLElement & { derivation?: unknown }).derivation],
  ['quatlab-slerp', { from: '1 0 0 0', to: 'axis 0 0 1 angle 120deg', u: '0.5', compare: 'nlerp' }, (el) => (el as HTMLElement & { trace?: unknown }).trace],
  ['quatlab-exercise', { type: 'multiply', seed: '7' }, (el) => (el as HTMLElement & { exercise?: unknown }).exercise],
  ['quatlab-exercise', { type: 'rotate-vector', seed: '5', mode: 'steps' }, (el) => (el as HTMLElement & { exercise?: unknown }).exercise],
];

/** The element between two page buttons, started. */
async function mount(tag: string, attributes: Record<string, string>, started: (el: HTMLElement) => unknown): Promise<HTMLElement> {
  const before = Object.assign(document.createElement('button'), { textContent: 'before' });
  const after = Object.assign(document.createElement('button'), { textContent: 'after' });
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attributes)) el.setAttribute(k, v);
  document.body.append(before, el, after);
  await expect.poll(() => started(el)).toBeDefined();
  await frames();
  return el;
}

/** The focused element, inside shadow roots. */
function focused(): Element | null {
  let a = document.activeElement;
  while (a?.shadowRoot?.activeElement) a = a.shadowRoot.activeElement;
  return a;
}

const describeControl = (e: Element) =>
  `${e.localName}${e.getAttribute('name') ? `[name=${e.getAttribute('name')}]` : ''}${e.className ? `.${String(e.className).split(' ')[0]}` : ''} "${(e.getAttribute('aria-label') ?? e.textContent ?? '').trim().slice(0, 30)}"`;

const CONTROLS = 'input, select, textarea, button, a[href], [tabindex]:not([tabindex="-1"])';

/** A region that scrolls and holds no control: browsers make it a tab stop, so that keys scroll it. */
function scroller(e: HTMLElement): boolean {
  const s = getComputedStyle(e);
  const scrolls = (/auto|scroll/.test(s.overflowX) && e.scrollWidth > e.clientWidth) || (/auto|scroll/.test(s.overflowY) && e.scrollHeight > e.clientHeight);
  return scrolls && !e.querySelector(CONTROLS);
}

/** The controls Tab should stop at, in document order: visible, enabled, one per radio group, and scrolling regions. */
function tabStops(el: HTMLElement): Element[] {
  const all = [...el.shadowRoot!.querySelectorAll<HTMLElement>('*')]
    .filter((e) => e.matches(CONTROLS) || scroller(e))
    .filter((e) => e.getClientRects().length > 0 && !(e as HTMLInputElement).disabled && getComputedStyle(e).visibility !== 'hidden');
  return all.filter((e) => {
    const radio = e as HTMLInputElement;
    if (radio.type !== 'radio') return true;
    const group = all.filter((o) => (o as HTMLInputElement).type === 'radio' && (o as HTMLInputElement).name === radio.name) as HTMLInputElement[];
    return radio === (group.find((o) => o.checked) ?? group[0]);
  });
}

/** Whether the focused control shows a focus ring: an outline of 2 px or more (or a box shadow). */
function ringShown(e: Element): boolean {
  const s = getComputedStyle(e);
  return (s.outlineStyle !== 'none' && parseFloat(s.outlineWidth) >= 2) || s.boxShadow !== 'none';
}

const described = (tag: string, attributes: Record<string, string>) =>
  `<${tag} ${Object.entries(attributes).map(([k, v]) => `${k}="${v}"`).join(' ')}>`;

describe('the keyboard walk', () => {
  for (const [tag, attributes, started] of ELEMENTS) {
    it(`${described(tag, attributes)}: Tab reaches every control in order, each with a focus ring, and leaves; Shift+Tab too`, async () => {
      const el = await mount(tag, attributes, started);
      const expected = tabStops(el);
      expect(expected.length, 'the element has controls').toBeGreaterThan(3);
      const [before, after] = document.querySelectorAll('body > button');
      (before as HTMLElement).focus();
      const reached: Element[] = [];
      for (let presses = 0; presses <= expected.length + 1; presses++) {
        await userEvent.tab();
        const now = focused();
        if (now === after) break;
        expect(now && el.shadowRoot!.contains(now), `Tab ${presses + 1} stays in the element until its last control`).toBe(true);
        expect(ringShown(now!), `${describeControl(now!)} shows a focus ring`).toBe(true);
        reached.push(now!);
      }
      expect(reached.map(describeControl), 'the controls Tab reached, in order').toEqual(expected.map(describeControl));
      expect(focused(), 'Tab after the last control leaves the element').toBe(after);
      await userEvent.tab({ shift: true });
      expect(focused(), 'Shift+Tab comes back to the last control').toBe(expected.at(-1));
      (expected[0] as HTMLElement).focus();
      await userEvent.tab({ shift: true });
      expect(focused(), 'Shift+Tab from the first control leaves the element').toBe(before);
    });
  }

  for (const tag of ['quatlab-rotation', 'quatlab-slerp']) {
    it(`${tag}: the focused 3D view turns with the arrow keys and zooms with + and −`, async () => {
      const [, attributes, started] = ELEMENTS.find(([t]) => t === tag)!;
      const el = await mount(tag, attributes, started);
      const canvas = el.shadowRoot!.querySelector('canvas')!;
      canvas.focus();
      for (const key of ['{ArrowLeft}', '{ArrowUp}', '+', '-']) {
        const shown = canvasPixels(canvas);
        await userEvent.keyboard(key);
        await expect.poll(() => canvasPixels(canvas), { message: `${tag}: ${key} changes the view` }).not.toBe(shown);
      }
      expect(focused(), 'the view keeps the focus').toBe(canvas);
    });
  }

  it('quatlab-slerp: Space on the view plays and pauses, the slider moves u with the arrow keys and Home/End', async () => {
    const [, attributes, started] = ELEMENTS.find(([t]) => t === 'quatlab-slerp')!;
    const el = (await mount('quatlab-slerp', { ...attributes, loop: '' }, started)) as HTMLElement & { u: number };
    const play = el.shadowRoot!.querySelector('button.play')!;
    el.shadowRoot!.querySelector('canvas')!.focus();
    await userEvent.keyboard(' ');
    expect(play.getAttribute('aria-pressed'), 'Space plays').toBe('true');
    const u = el.u;
    await expect.poll(() => el.u, { message: 'u moves while playing' }).not.toBe(u);
    await userEvent.keyboard(' ');
    expect(play.getAttribute('aria-pressed'), 'Space pauses (the loop never ends by itself)').toBe('false');
    const paused = el.u;
    await frames(4);
    expect(el.u, 'u stays where it was paused').toBe(paused);
    el.shadowRoot!.querySelector<HTMLInputElement>('input[name="u"]')!.focus();
    await userEvent.keyboard('{Home}');
    expect(el.u, 'Home: u = 0').toBe(0);
    await userEvent.keyboard('{ArrowRight}');
    expect(el.u, 'ArrowRight: one step of the slider').toBeCloseTo(0.01, 9);
    await userEvent.keyboard('{End}');
    expect(el.u, 'End: u = 1').toBe(1);
  });

  it('quatlab-exercise: an answer typed and Enter is checked, and the verdict is announced', async () => {
    const [, attributes, started] = ELEMENTS.find(([t]) => t === 'quatlab-exercise')!;
    const el = (await mount('quatlab-exercise', attributes, started)) as HTMLElement & { exercise: { parts: { solution: number[] }[] } };
    const input = el.shadowRoot!.querySelector<HTMLInputElement>('.part input')!;
    input.focus();
    const [w, x, y, z] = el.exercise.parts[0].solution;
    await userEvent.keyboard(`${w} + ${x}i + ${y}j + ${z}k{Enter}`);
    const feedback = el.shadowRoot!.querySelector('.feedback')!;
    await expect.poll(() => feedback.textContent, { message: 'the verdict' }).toMatch(/^Right/);
    expect(feedback.getAttribute('role'), 'the verdict is a status (a polite live region)').toBe('status');
  });

  it('a formula wider than its box is a tab stop in every browser (tabindex 0), and is none once it fits', async () => {
    const [tag, attributes, started] = ELEMENTS[1]; // compose, with the widest formulas
    const box = document.createElement('div');
    box.style.width = '240px';
    document.body.append(box);
    const el = document.createElement(tag);
    for (const [k, v] of Object.entries(attributes)) el.setAttribute(k, v);
    box.append(el);
    await expect.poll(() => started(el)).toBeDefined();
    const stops = () => [...el.shadowRoot!.querySelectorAll<HTMLElement>('[data-scroll-stop]')];
    await expect.poll(() => stops().length, { message: 'overflowing formulas at 240 px' }).toBeGreaterThan(0);
    for (const region of stops()) {
      expect(region.tabIndex, 'a tab stop').toBe(0);
      expect(region.scrollWidth, 'it overflows').toBeGreaterThan(region.clientWidth);
    }
    const narrowed = stops();
    box.style.width = '4000px';
    await expect.poll(() => narrowed.filter((r) => r.hasAttribute('tabindex')).length, { message: 'no tab stop once they fit' }).toBe(0);
  });
});
