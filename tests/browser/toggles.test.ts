// Every checkbox and toggle button of every element, as a student uses them: by mouse (on the
// box, and on its label) and by keyboard (Space; Enter too for buttons). Each use flips the
// state, the state stays flipped after the element has redrawn, and the element acts on it.
import { userEvent } from 'vitest/browser';
import { describe, expect, it } from 'vitest';
import '../../web/src/elements.js';
import { elementTests, frames, mount } from './page.js';

elementTests();

/** The elements, each with what shows that it has started. */
const ELEMENTS: [string, Record<string, string>, (el: HTMLElement) => unknown][] = [
  ['quatlab-rotation', { axis: '0 0 1', angle: '90deg', vector: '1 0 0' }, (el) => (el as HTMLElement & { derivation?: unknown }).derivation],
  ['quatlab-rotation', { mode: 'compose', quaternion: '2 0 0 2', vector: '1 0 1' }, (el) => (el as HTMLElement & { derivation?: unknown }).derivation],
  ['quatlab-slerp', { from: '1 0 0 0', to: 'axis 0 0 1 angle 120deg', u: '0.5' }, (el) => (el as HTMLElement & { trace?: unknown }).trace],
  ['quatlab-exercise', { type: 'rotate-vector', seed: '7' }, (el) => (el as HTMLElement & { exercise?: unknown }).exercise],
];

const visible = (e: Element) => (e as HTMLElement).offsetParent !== null;

/** What each toggle does, where the element shows it (checked: the toggle's new state). */
function effect(el: HTMLElement, name: string, checked: boolean): void {
  const root = el.shadowRoot!;
  if (el.localName === 'quatlab-rotation' && name === 'compare') {
    expect(root.querySelector('[data-step="qpq-conjugate"]') !== null, 'the q p q* step is shown iff compare is on').toBe(checked);
  }
  if (el.localName === 'quatlab-slerp' && name === 'shortest') {
    expect((el as HTMLElement & { path: string }).path, 'the path follows the box').toBe(checked ? 'shortest' : 'long');
  }
  if (el.localName === 'quatlab-slerp' && name === 'compare') {
    expect(root.querySelector<HTMLElement>('.plot')!.hidden, 'the plot is shown iff compare is on').toBe(!checked);
  }
}

const described = (tag: string, attributes: Record<string, string>) =>
  `<${tag} ${Object.entries(attributes).map(([k, v]) => `${k}="${v}"`).join(' ')}>`;

describe('every checkbox, by mouse and keyboard', () => {
  // The exercise has none.
  for (const [tag, attributes, started] of ELEMENTS.filter(([tag]) => tag !== 'quatlab-exercise')) {
    it(described(tag, attributes), async () => {
      const el = await mount(tag, attributes, started);
      const boxes = [...el.shadowRoot!.querySelectorAll<HTMLInputElement>('input[type="checkbox"]')].filter(visible);
      expect(boxes.length, 'the element has checkboxes').toBeGreaterThan(0);
      for (const box of boxes) {
        const label = box.closest('label')!;
        expect(label, `${box.name} has a label around it`).not.toBeNull();
        const uses: [string, () => Promise<void>][] = [
          ['a click on the box', () => userEvent.click(box)],
          ['a click on its label', () => userEvent.click(label, { position: { x: label.offsetWidth - 4, y: label.offsetHeight / 2 } })],
          ['Space', async () => {
            box.focus();
            await userEvent.keyboard(' ');
          }],
        ];
        for (const [what, use] of uses) {
          const before = box.checked;
          await use();
          await frames();
          expect(box.checked, `${tag} ${box.name}: ${what} flips it, and it stays flipped`).toBe(!before);
          effect(el, box.name, box.checked);
        }
      }
    });
  }
});

describe('every toggle button, by mouse and keyboard', () => {
  for (const [tag, attributes, started] of ELEMENTS) {
    it(`${described(tag, attributes)}: aria-pressed and aria-expanded follow each press`, async () => {
      const el = await mount(tag, attributes, started);
      const buttons = [...el.shadowRoot!.querySelectorAll<HTMLButtonElement>('button[aria-pressed], button[aria-expanded]')].filter(visible);
      expect(buttons.length, 'the element has toggle buttons').toBeGreaterThan(0);
      // Step titles are many and alike: the first and the last stand for them.
      const steps = buttons.filter((b) => b.classList.contains('step-title'));
      for (const button of buttons.filter((b) => !b.classList.contains('step-title') || b === steps[0] || b === steps.at(-1))) {
        const state = () => button.getAttribute('aria-pressed') ?? button.getAttribute('aria-expanded');
        const uses: [string, () => Promise<void>][] = [
          ['a click', () => userEvent.click(button)],
          ['Enter', async () => {
            button.focus();
            await userEvent.keyboard('{Enter}');
          }],
          ['Space', async () => {
            button.focus();
            await userEvent.keyboard(' ');
          }],
        ];
        for (const [what, use] of uses) {
          const before = state();
          await use();
          await frames();
          expect(state(), `${tag} "${button.textContent}": ${what} toggles it`).toBe(before === 'true' ? 'false' : 'true');
        }
      }
    });
  }
});
