// Hostile attribute values: every attribute of every element, and every embed.html parameter,
// has a length limit with an inline alert; the parsers of the elements' own syntax (slerp's
// duration and orientations) take time linear in the text's length. Linearity is tested by
// size, not by a clock: 1e6 characters, which the old patterns would have taken hours over,
// must come back (with a PARSE error) within the generous timeouts below.
import { beforeAll, describe, expect, it } from 'vitest';
import { Quaternion, init } from '../../web/src/index.js';
import '../../web/src/elements.js';
import type { QuatlabEuler, QuatlabExercise, QuatlabHypersphere, QuatlabRotation, QuatlabSlerp } from '../../web/src/elements.js';
import { MAX_ATTRIBUTE_LENGTH } from '../../web/src/elements/shared/attributes.js';
import { mountEmbed } from '../../web/src/elements/shared/share.js';
import { parseOrientation } from '../../web/src/elements/shared/orientation.js';
import { parseDuration } from '../../web/src/elements/slerp/slerp-element.js';
import { thrown } from '../node/thrown.js';
import { ELEMENT_TAGS, type ElementTag } from '../../web/src/elements/registry.js';
import type { Declarations } from '../../web/src/elements/shared/declared-attributes.js';
import { elementTests } from './page.js';
import type { QuatlabExerciseSet } from '../../web/src/elements.js';

elementTests();
beforeAll(() => init());

const MILLION = 1_000_000;
const alertOf = (el: Element) => el.shadowRoot!.querySelector('[role="alert"]')!.textContent ?? '';

describe("the elements' own parsers are linear", () => {
  it('parseDuration reads what it read before', () => {
    expect([parseDuration('4s'), parseDuration(' 2500ms '), parseDuration('1.5 s'), parseDuration('.5'), parseDuration('3')]).toEqual([4000, 2500, 1500, 500, 3000]);
    for (const bad of ['', 's', '1..5s', '4 m', '-1s', '1e3ms']) expect(thrown(() => parseDuration(bad)).code, `"${bad}"`).toBe('PARSE');
  });

  it('parseDuration refuses 1e6 digits and 1e6 spaces, a bounded amount of work', () => {
    expect(thrown(() => parseDuration('1'.repeat(MILLION) + 'x')).code).toBe('PARSE');
    expect(thrown(() => parseDuration('1' + ' '.repeat(MILLION) + '2s')).code).toBe('PARSE');
    expect(thrown(() => parseDuration('.'.repeat(MILLION))).code).toBe('PARSE');
  });

  it('parseOrientation reads axis–angle and Euler angles as before', () => {
    const q = parseOrientation('  axis 0 0 1   angle  90deg ');
    expect(q.sameRotation(Quaternion.fromAxisAngle([0, 0, 1], 90, 'deg'))).toBe(true);
    const e = parseOrientation('EULER 90deg, 0, 0 ZYX extrinsic');
    expect(e.sameRotation(Quaternion.fromEuler([Math.PI / 2, 0, 0], 'ZYX', 'extrinsic'))).toBe(true);
    expect(thrown(() => parseOrientation('axis 0 0 1 angle')).code).toBe('PARSE');
  });

  it('parseOrientation refuses 1e6-character texts built to make lazy groups backtrack', () => {
    for (const text of [
      `axis${' '.repeat(MILLION)}x`,
      `axis 1 angle 2${' '.repeat(MILLION)}x`,
      `euler 1${' '.repeat(MILLION)}x`,
      `axis ${'1 '.repeat(MILLION / 2)}angle`,
    ]) {
      expect(thrown(() => parseOrientation(text)).code, `${text.slice(0, 16)}… (${text.length} characters)`).toBe('PARSE');
    }
  });
});

// Per element: a good state, what it computed, and whether a bad value keeps the last good
// state (rotation, slerp) or, as any bad value there, shows the default problem (exercise).
const ELEMENTS: Record<ElementTag, { attributes: Record<string, string>; ready: (el: Element) => unknown; keeps: boolean }> = {
  'quatlab-exercise-set': { attributes: { types: 'multiply inverse', seed: '3' }, ready: (el: Element) => (el as QuatlabExerciseSet).result, keeps: true },
  'quatlab-rotation': { attributes: { axis: '0 0 1', angle: '90deg', vector: '1 0 0' }, ready: (el: Element) => (el as QuatlabRotation).derivation, keeps: true },
  'quatlab-slerp': { attributes: { from: '1 0 0 0', to: 'axis 0 0 1 angle 90deg', u: '0.5' }, ready: (el: Element) => (el as QuatlabSlerp).trace, keeps: true },
  'quatlab-exercise': { attributes: { type: 'multiply', seed: '3' }, ready: (el: Element) => (el as QuatlabExercise).exercise, keeps: false },
  'quatlab-hypersphere': { attributes: { from: '1 0 0 0', to: 'axis 0 0 1 angle 90deg', u: '0.5' }, ready: (el: Element) => (el as QuatlabHypersphere).points, keeps: true },
  'quatlab-euler': { attributes: { order: 'ZYX', frame: 'extrinsic', angles: '10deg 20deg 30deg' }, ready: (el: Element) => (el as QuatlabEuler).snippets, keeps: true },
};

describe('a length limit on every attribute', () => {
  for (const tag of ELEMENT_TAGS) {
    const { attributes, ready, keeps } = ELEMENTS[tag];
    it(`<${tag}>: each attribute 1e6 characters long gets an inline alert, and the element keeps its state`, async () => {
      const el = document.createElement(tag);
      for (const [k, v] of Object.entries(attributes)) el.setAttribute(k, v);
      document.body.append(el);
      await expect.poll(() => ready(el)).toBeDefined();
      const observed = (customElements.get(tag) as unknown as { observedAttributes: readonly string[] }).observedAttributes;
      for (const name of observed) {
        const before = JSON.stringify(ready(el));
        const was = el.getAttribute(name);
        el.setAttribute(name, '1'.repeat(MILLION));
        const alert = alertOf(el);
        expect(alert, `${name}: the alert says the value is too long`).toContain(`${name}="1111`);
        expect(alert, `${name}: … and by how much`).toContain(`too long (${MILLION} characters; at most ${MAX_ATTRIBUTE_LENGTH})`);
        expect(alert.length, `${name}: the alert does not repeat the value`).toBeLessThan(400);
        if (keeps) expect(JSON.stringify(ready(el)), `${name}: the state stays`).toBe(before);
        else expect(ready(el), `${name}: it still shows a problem`).toBeDefined();
        if (was === null) el.removeAttribute(name);
        else el.setAttribute(name, was);
        expect(alertOf(el), `${name}: the alert goes with the value`).toBe('');
        expect(JSON.stringify(ready(el)), `${name}: the state is back`).toBe(before);
      }
    });
  }

  it('a value at the limit is read as usual', async () => {
    const el = document.createElement('quatlab-rotation');
    el.setAttribute('vector', `0 1 ${'0'.repeat(MAX_ATTRIBUTE_LENGTH - 4)}`);
    document.body.append(el);
    await expect.poll(() => el.derivation).toBeDefined();
    expect(alertOf(el)).toBe('');
    expect(el.derivation!.vector).toEqual([0, 1, 0]);
  });
});

describe('embed.html: a length limit on every parameter', () => {
  it('a 1e6-digit duration in the link is not passed on, and an alert says so; the widget works', async () => {
    const main = document.createElement('main');
    document.body.append(main);
    const el = mountEmbed(`?widget=slerp&u=0.25&duration=${'9'.repeat(MILLION)}`, main) as QuatlabSlerp;
    expect(el.hasAttribute('duration'), 'the long value is not set').toBe(false);
    expect(el.getAttribute('u')).toBe('0.25');
    const alert = main.querySelector(':scope > [role="alert"]');
    expect(alert?.textContent, 'the page says which parameter was too long').toContain(`duration="9999`);
    expect(alert?.textContent).toContain(`too long (${MILLION} characters; at most ${MAX_ATTRIBUTE_LENGTH})`);
    await expect.poll(() => el.trace).toBeDefined();
    expect(el.u).toBe(0.25);
  });

  it('a link with short values shows no such alert', () => {
    const main = document.createElement('main');
    document.body.append(main);
    mountEmbed('?widget=rotation&axis=0+0+1', main);
    expect(main.querySelector(':scope > [role="alert"]')).toBeNull();
  });
});

describe('the declared attributes', () => {
  const declarations = (tag: string) => (customElements.get(tag) as unknown as { attributes: Declarations }).attributes;
  for (const tag of ELEMENT_TAGS) {
    it(`<${tag}>: observes what it declares, reflects the properties it declares, and says so in the alert`, async () => {
      const declared = declarations(tag);
      const observed = (customElements.get(tag) as unknown as { observedAttributes: readonly string[] }).observedAttributes;
      expect([...observed].sort(), 'observed: the declared attributes and hide').toEqual([...new Set([...Object.keys(declared), 'hide'])].sort());
      const { attributes, ready } = ELEMENTS[tag];
      const el = document.createElement(tag) as unknown as HTMLElement & Record<string, unknown>;
      for (const [k, v] of Object.entries(attributes)) el.setAttribute(k, v);
      document.body.append(el);
      await expect.poll(() => ready(el)).toBeDefined();
      for (const [name, d] of Object.entries(declared)) {
        if (!d.property) continue;
        const was = el.getAttribute(name);
        const text = was ?? String(d.default);
        el[name] = text;
        expect(el.getAttribute(name), `${name}: setting the property sets the attribute`).toBe(text);
        if (d.property === 'text') expect(el[name], `${name}: the property is the attribute as written`).toBe(text);
        else expect(el[name], `${name}: the property is the value read`).toEqual(d.read(text));
        if (was === null) el.removeAttribute(name);
      }
      // A declared attribute that cannot be read is named in the alert, and goes with the value.
      const name = Object.keys(declared).find((n) => n !== 'hide' && thrownBy(declared[n].read, 'x y z w v'))!;
      el.setAttribute(name, 'x y z w v');
      expect(alertOf(el)).toContain(`${name}="x y z w v": `);
      el.removeAttribute(name);
      expect(alertOf(el)).toBe('');
    });
  }
});

/** Whether `read` refuses `text`. */
function thrownBy(read: (text: string) => unknown, text: string): boolean {
  try {
    read(text);
    return false;
  } catch {
    return true;
  }
}
