// Attribute text is data, never markup: every observed attribute of every element, set to a
// value that would run script if it were parsed as HTML, is read (and reported inline where
// it is bad) as text only. One test, run over every element and every attribute.
import { describe, expect, it } from 'vitest';
import type { QuatlabEuler, QuatlabExercise, QuatlabHypersphere, QuatlabRotation, QuatlabSlerp } from '../../web/src/elements.js';
import { ELEMENT_TAGS, type ElementTag } from '../../web/src/elements/registry.js';
import { alertText, elementTests, frames, mount, readyOrRefused } from './page.js';
import type { QuatlabExerciseSet } from '../../web/src/elements.js';

elementTests();

const MARKUP = '<img src=x onerror="window.hacked=1">';

// Each element (tsc fails on a registered tag without one): the attributes of a good state,
// what shows it has set up, and an attribute it parses.
const ELEMENTS: Record<ElementTag, { attributes: Record<string, string>; ready: (el: HTMLElement) => unknown; parsed: string }> = {
  'quatlab-exercise-set': { attributes: { types: 'multiply inverse', seed: '3' }, ready: (el) => (el as QuatlabExerciseSet).result, parsed: 'types' },
  'quatlab-rotation': { attributes: { axis: '0 0 1', angle: '90deg', vector: '1 0 0' }, ready: (el) => (el as QuatlabRotation).derivation, parsed: 'axis' },
  'quatlab-slerp': { attributes: { from: '1 0 0 0', to: 'axis 0 0 1 angle 90deg' }, ready: (el) => (el as QuatlabSlerp).trace, parsed: 'from' },
  'quatlab-exercise': { attributes: { type: 'multiply', seed: '3' }, ready: (el) => (el as QuatlabExercise).exercise, parsed: 'type' },
  'quatlab-hypersphere': { attributes: { mode: 'left', by: 'axis 0 0 1 angle 90deg' }, ready: (el) => (el as QuatlabHypersphere).points, parsed: 'by' },
  'quatlab-euler': { attributes: { order: 'ZYX', angles: '10deg 20deg 30deg' }, ready: (el) => (el as QuatlabEuler).snippets, parsed: 'angles' },
};

describe('never inserts attribute text as HTML', () => {
  for (const tag of ELEMENT_TAGS) {
    const { attributes, ready } = ELEMENTS[tag];
    const observed = () => (customElements.get(tag) as unknown as { observedAttributes: readonly string[] }).observedAttributes;

    it(`<${tag}>: each observed attribute, given markup when mounted and when changed, stays text`, async () => {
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
    for (const tag of ELEMENT_TAGS) {
      const { attributes, ready, parsed: name } = ELEMENTS[tag];
      const el = await mount(tag, { ...attributes, [name]: MARKUP }, readyOrRefused(ready));
      expect(alertText(el), `<${tag} ${name}>`).toContain(`${name}="${MARKUP}"`);
    }
  });
});
