// What `hide` leaves takes the room: a rotation without its steps, or a slerp without its
// formula, shows its view the full width of a wide widget, not a half column beside nothing.
import { describe, expect, it } from 'vitest';
import type { QuatlabHypersphere, QuatlabRotation, QuatlabSlerp } from '../../web/src/elements.js';
import { elementTests, frames, mount } from './page.js';

elementTests();

const width = (el: Element, selector: string) => el.shadowRoot!.querySelector(selector)!.getBoundingClientRect().width;

async function wide<E extends HTMLElement>(tag: string, attributes: Record<string, string>, ready: (el: E) => unknown): Promise<E> {
  const el = await mount<E>(tag, attributes, ready);
  el.style.width = '1000px';
  await frames(3);
  return el;
}

describe('hide gives the view the room of what it hides', () => {
  it('<quatlab-rotation hide="steps legend inputs">: the view is the width of the widget (any layout)', async () => {
    for (const layout of ['auto', 'wide']) {
      const el = await wide<QuatlabRotation>('quatlab-rotation', { hide: 'steps legend inputs', layout }, (e) => e.derivation);
      const layoutWidth = width(el, '.layout');
      expect(width(el, '.view'), `layout="${layout}": the view takes the width`).toBeGreaterThan(0.9 * layoutWidth);
      el.removeAttribute('hide');
      await frames();
      expect(width(el, '.view'), `layout="${layout}": with the steps, a column beside them`).toBeLessThan(0.6 * layoutWidth);
      el.remove();
    }
  });

  it('<quatlab-slerp hide="formula">: the view and the plot take the width', async () => {
    const el = await wide<QuatlabSlerp>('quatlab-slerp', { hide: 'formula legend inputs', compare: 'nlerp' }, (e) => e.trace);
    const layoutWidth = width(el, '.layout');
    expect(width(el, '.view')).toBeGreaterThan(0.9 * layoutWidth);
    expect(width(el, '.plot')).toBeGreaterThan(0.9 * layoutWidth);
    el.removeAttribute('hide');
    await frames();
    expect(width(el, '.view'), 'with the formula, a column beside it').toBeLessThan(0.6 * layoutWidth);
  });

  it('<quatlab-hypersphere hide="readout legend inputs">: the view is full width already', async () => {
    const el = await wide<QuatlabHypersphere>('quatlab-hypersphere', { hide: 'readout legend inputs' }, (e) => e.points);
    expect(width(el, '.view')).toBeGreaterThan(0.9 * width(el, '.layout'));
  });
});
