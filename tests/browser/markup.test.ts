// Attribute text is data, never markup: every observed attribute of every element, set to a
// value that would run script if it were parsed as HTML, is read (and reported inline where
// it is bad) as text only. One test, run over every element and every attribute.
import { describe, expect, it } from 'vitest';
import type { QuatlabExercise, QuatlabHypersphere, QuatlabRotation, QuatlabSlerp } from '../../web/src/elements.js';
import { alertText, elementTests, frames, mount, readyOrRefused } from './page.js';

elementTests();

const MARKUP = '<img src=x onerror="window.hacked=1">';

// Each element, the attributes of a good state, and what shows it has set up.
const ELEMENTS: [string, Record<string, string>, (el: HTMLElement) => unknown][] = [
  ['quatlab-rotation', { axis: '0 0 1', angle: '90deg', vector: '1 0 0' }, (el) => (el as QuatlabRotation).derivation],
  ['quatlab-slerp', { from: '1 0 0 0', to: 'axis 0 0 1 angle 90deg' }, (el) => (el as QuatlabSlerp).trace],
  ['quatlab-exercise', { type: 'multiply', seed: '3' }, (el) => (el as QuatlabExercise).exercise],
  ['quatlab-hypersphere', { mode: 'left', by: 'axis 0 0 1 angle 90deg' }, (el) => (el as QuatlabHypersphere).points],
];

describe('never inserts attribute text as HTML', () => {
  for (const [tag, attributes, ready] of ELEMENTS) {
    const observed = () => (customElements.get(tag) as unknown as { observedAttributes: readonly string[] }).observedAttributes;

    it(`<${tag}>: each observed attribute, given markup when mounted and when changed, stays text`, { timeout: 60_000 }, async () => {
      expect(observed().length, 'the element observes attributes').toBeGreaterThan(0);
      for (const name of observed()) {
        // On mount (read by the set-up) …
        const el = await mount(tag, { ...attributes, [name]: MARKUP }, readyOrRefused(ready));
        // … and changed afterwards (read by attributeChangedCallback).
        const other = await mount(tag, attributes, ready);
        other.setAttribute(name, MARKUP);
        await frames();
        for (const e of [el, other]) {
          const alert = alertText(e);
          expect(e.shadowRoot!.querySelector('img'), `${name}: no <img> in the shadow DOM`).toBeNull();
          // Where the value is refused, the alert quotes it as text.
          if (alert.includes(`${name}="`)) expect(alert, `${name}: quoted as written`).toContain(`${name}="${MARKUP}`);
        }
        expect(document.querySelector('img'), `${name}: no <img> in the page`).toBeNull();
        expect((window as { hacked?: number }).hacked, `${name}: no script ran`).toBeUndefined();
        document.body.replaceChildren();
      }
    });
  }

  it('the value is quoted in the alert of a parsed attribute of each element', async () => {
    for (const [tag, attributes, ready, name] of [...ELEMENTS.map((e, i) => [...e, ['axis', 'from', 'type', 'by'][i]] as const)]) {
      const el = await mount(tag, { ...attributes, [name]: MARKUP }, readyOrRefused(ready));
      expect(alertText(el), `<${tag} ${name}>`).toContain(`${name}="${MARKUP}"`);
    }
  });
});
