// The `hide` attribute of every element: each token takes its part out of the page (not
// rendered, not reached by Tab, out of the accessibility tree), the rest keeps working, an
// unknown token is named inline, and the attribute is read again whenever it changes, on the
// embed page (embed.html?hide=…) and in what Copy link copies too.
import { userEvent } from 'vitest/browser';
import { describe, expect, it, vi } from 'vitest';
import type { QuatlabEuler, QuatlabExercise, QuatlabExerciseSet, QuatlabHypersphere, QuatlabRotation, QuatlabSlerp } from '../../web/src/elements.js';
import type { ElementTag } from '../../web/src/elements/registry.js';
import { mountEmbed } from '../../web/src/elements/shared/share.js';
import { canvasPixels } from './helpers.js';
import { alertText, elementTests, frames, mount } from './page.js';

elementTests();

type Ready = (el: HTMLElement) => unknown;
// One per registered element: tsc fails on a registered tag without one.
const ELEMENTS: Record<ElementTag, { attributes: Record<string, string>; ready: Ready; tokens: string[] }> = {
  'quatlab-exercise': { attributes: { type: 'multiply', seed: '3' }, ready: (el) => (el as QuatlabExercise).exercise, tokens: ['solution', 'hints', 'new', 'share'] },
  'quatlab-rotation': { attributes: { axis: '0 0 1', angle: '90deg', vector: '1 0 0' }, ready: (el) => (el as QuatlabRotation).derivation, tokens: ['inputs', 'steps', 'legend', 'share'] },
  'quatlab-slerp': { attributes: { from: '1 0 0 0', to: 'axis 0 0 1 angle 90deg', u: '0.5' }, ready: (el) => (el as QuatlabSlerp).trace, tokens: ['inputs', 'formula', 'legend', 'share'] },
  'quatlab-hypersphere': { attributes: { from: '1 0 0 0', to: 'axis 0 0 1 angle 90deg', u: '0.5' }, ready: (el) => (el as QuatlabHypersphere).points, tokens: ['inputs', 'readout', 'legend', 'share'] },
  'quatlab-exercise-set': { attributes: { types: 'multiply inverse', seed: '3' }, ready: (el) => (el as QuatlabExerciseSet).result, tokens: ['progress', 'score', 'share'] },
  'quatlab-euler': { attributes: { order: 'ZYX', angles: '10deg 20deg 30deg' }, ready: (el) => (el as QuatlabEuler).snippets, tokens: ['inputs', 'readouts', 'demonstration', 'snippets', 'share'] },
};

/** What each token hides, as the element declares it. */
const hideable = (tag: string) => (customElements.get(tag) as unknown as { hideable: Record<string, string> }).hideable;
/** The parts a token hides, in the shadow DOM. */
const partsOf = (el: HTMLElement, token: string) => [...el.shadowRoot!.querySelectorAll<HTMLElement>(hideable(el.localName)[token])];
const rendered = (e: Element) => e.getClientRects().length > 0;
const CONTROLS = 'input, select, textarea, button, a[href], [tabindex]:not([tabindex="-1"])';
/** The controls inside what a token hides (the parts themselves included). */
const controlsOf = (el: HTMLElement, token: string) => partsOf(el, token).flatMap((p) => [...(p.matches(CONTROLS) ? [p] : []), ...p.querySelectorAll(CONTROLS)]);

function focused(): Element | null {
  let a = document.activeElement;
  while (a?.shadowRoot?.activeElement) a = a.shadowRoot.activeElement;
  return a;
}

/** Every control of `el` that Tab stops at, walking from a button before it to one after it. */
async function tabWalk(el: HTMLElement): Promise<Element[]> {
  const before = Object.assign(document.createElement('button'), { textContent: 'before' });
  const after = Object.assign(document.createElement('button'), { textContent: 'after' });
  el.before(before);
  el.after(after);
  before.focus();
  const reached: Element[] = [];
  for (let i = 0; i < 60; i++) {
    await userEvent.tab();
    const now = focused();
    if (!now || now === after) break;
    reached.push(now);
  }
  before.remove();
  after.remove();
  return reached;
}

describe('hide: every token of every element', () => {
  for (const [tag, { attributes, ready, tokens }] of Object.entries(ELEMENTS)) {
    it(`<${tag}> hides ${tokens.join(', ')}: not rendered, not reached by Tab; the other parts stay`, async () => {
      expect(Object.keys(hideable(tag)).sort(), 'the tokens the element declares').toEqual([...tokens].sort());
      // Without hide, each token's part is shown, and its controls are reached by Tab.
      const plain = await mount(tag, attributes, ready);
      const reachedPlain = await tabWalk(plain);
      for (const token of tokens) {
        expect(partsOf(plain, token).some(rendered), `${token}: shown without hide`).toBe(true);
        const controls = controlsOf(plain, token);
        if (controls.length) expect(controls.some((c) => reachedPlain.includes(c)), `${token}: Tab reaches its controls without hide`).toBe(true);
      }
      plain.remove();
      for (const token of tokens) {
        const el = await mount(tag, { ...attributes, hide: token }, ready);
        expect(alertText(el), `hide="${token}": no alert`).toBe('');
        expect(partsOf(el, token).length, `${token}: the element has the parts`).toBeGreaterThan(0);
        expect(partsOf(el, token).filter(rendered), `hide="${token}": nothing of it rendered`).toEqual([]);
        const reached = await tabWalk(el);
        expect(reached.length, `hide="${token}": Tab still reaches the other controls`).toBeGreaterThan(0);
        expect(reached.filter((c) => controlsOf(el, token).includes(c)), `hide="${token}": Tab reaches none of its controls`).toEqual([]);
        for (const other of tokens.filter((t) => t !== token)) {
          expect(partsOf(el, other).some(rendered), `hide="${token}": ${other} still shown`).toBe(true);
        }
        el.remove();
      }
    });
  }

  it('tokens are case-insensitive and separated by any whitespace; all of them at once', async () => {
    const el = await mount('quatlab-exercise', { ...ELEMENTS['quatlab-exercise'].attributes, hide: '  SOLUTION\tHints\n new  share ' }, ELEMENTS['quatlab-exercise'].ready);
    expect(alertText(el)).toBe('');
    for (const token of ELEMENTS['quatlab-exercise'].tokens) expect(partsOf(el, token).filter(rendered), token).toEqual([]);
    const reached = await tabWalk(el);
    expect(reached.map((c) => c.textContent || c.localName), 'only the answer field and Check').toEqual(['input', 'Check']);
  });

  it('an unknown token is named in the alert with the valid ones, and the known tokens still apply', async () => {
    for (const [tag, { attributes, ready, tokens }] of Object.entries(ELEMENTS)) {
      const el = await mount(tag, { ...attributes, hide: 'share Buttons' }, ready);
      const alert = alertText(el);
      expect(alert, tag).toContain('hide="share Buttons"');
      expect(alert, `${tag}: names the unknown token`).toContain('"buttons" is not a part of this element that can be hidden');
      expect(alert, `${tag}: lists the valid tokens`).toContain(`it can hide ${tokens.slice(0, -1).join(', ')} and ${tokens.at(-1)}`);
      expect(partsOf(el, 'share').filter(rendered), `${tag}: share is still hidden`).toEqual([]);
      expect(ready(el), `${tag}: still works`).toBeDefined();
      el.setAttribute('hide', 'share');
      expect(alertText(el), `${tag}: the alert goes with the bad token`).toBe('');
    }
  });

  it('the singular and the plural of a token are the same token: hide="solutions hint" hides the solution and the hints', async () => {
    const { attributes, ready } = ELEMENTS['quatlab-exercise'];
    const el = await mount('quatlab-exercise', { ...attributes, hide: 'solutions hint' }, ready);
    expect(alertText(el), 'no alert').toBe('');
    for (const token of ['solution', 'hints']) expect(partsOf(el, token).filter(rendered), `${token}: hidden`).toEqual([]);
    for (const token of ['new', 'share']) expect(partsOf(el, token).some(rendered), `${token}: still shown`).toBe(true);
    // Every token of every element, the other way round (input for inputs, legends for legend, …).
    for (const [tag, { attributes: a, ready: r, tokens }] of Object.entries(ELEMENTS)) {
      const other = (t: string) => (t.endsWith('s') ? t.slice(0, -1) : `${t}s`);
      const each = await mount(tag, { ...a, hide: tokens.map(other).join(' ') }, r);
      expect(alertText(each), `${tag} hide="${tokens.map(other).join(' ')}": no alert`).toBe('');
      for (const token of tokens) expect(partsOf(each, token).filter(rendered), `${tag}: ${other(token)} hides ${token}`).toEqual([]);
      each.remove();
    }
  });

  it('a misspelt token still alerts, and fails closed: hide="solutoin" hides the solution and the hints', async () => {
    const { attributes, ready } = ELEMENTS['quatlab-exercise'];
    const el = await mount('quatlab-exercise', { ...attributes, hide: 'solutoin' }, ready);
    expect(alertText(el)).toContain('"solutoin" is not a part of this element that can be hidden');
    expect(alertText(el)).toContain('until that is corrected, the solution and the hints are hidden too');
    for (const token of ['solution', 'hints']) expect(partsOf(el, token).filter(rendered), token).toEqual([]);
    for (const token of ['new', 'share']) expect(partsOf(el, token).some(rendered), `${token}: still shown`).toBe(true);
    el.setAttribute('hide', 'share');
    expect(partsOf(el, 'solution').some(rendered), 'corrected: the solution is back').toBe(true);
  });

  it("the exercise's own problems do not clear the hide alert, nor it theirs", async () => {
    const el = await mount('quatlab-exercise', { type: 'multiply', seed: '3', hide: 'answers' }, ELEMENTS['quatlab-exercise'].ready);
    el.setAttribute('level', '9');
    expect(alertText(el)).toContain('level="9"');
    expect(alertText(el)).toContain('"answers" is not a part');
    el.setAttribute('level', '1');
    expect(alertText(el)).toContain('"answers" is not a part');
    el.removeAttribute('hide');
    expect(alertText(el)).toBe('');
  });
});

/** Each element's tokens joined by `separator`. */
const joined = (tokens: string[], separator: string) => tokens.join(separator);
// Commas, no-break and ideographic spaces, and invisible ones: zero-width space, word joiner, BOM, soft hyphen.
const SEPARATORS = [',', ', ', ' ,', '\u00a0', '\u3000', '\u2003', '\u200b', '\u2060', '\ufeff', '\u00ad', ',\u200b'];

describe('hide: separators and fail-closed (issue 19)', () => {
  it('commas and every Unicode space or invisible separator separate tokens, for every element', async () => {
    for (const [tag, { attributes, ready, tokens }] of Object.entries(ELEMENTS)) {
      const el = await mount(tag, attributes, ready);
      for (const separator of SEPARATORS) {
        const value = joined(tokens, separator);
        el.setAttribute('hide', value);
        expect(alertText(el), `${tag} hide=${JSON.stringify(value)}: no alert`).toBe('');
        for (const token of tokens) expect(partsOf(el, token).filter(rendered), `${tag} ${JSON.stringify(value)}: ${token} hidden`).toEqual([]);
      }
      el.remove();
    }
  });

  it('a look-alike letter (Cyrillic о in sоlution) is named with its code point, and the solution and hints are hidden', async () => {
    const { attributes, ready } = ELEMENTS['quatlab-exercise'];
    const el = await mount('quatlab-exercise', { ...attributes, hide: 's\u043elution' }, ready);
    expect(alertText(el)).toContain('"s\u043elution" (\u043e is U+043E) is not a part');
    for (const token of ['solution', 'hints']) expect(partsOf(el, token).filter(rendered), token).toEqual([]);
  });

  it('every element: a token that names no part alerts, and hides what gives answers away (exercise: solution, hints; rotation: steps)', async () => {
    const revealing: Record<ElementTag, string[]> = { 'quatlab-exercise': ['solution', 'hints'], 'quatlab-rotation': ['steps'], 'quatlab-slerp': [], 'quatlab-hypersphere': [], 'quatlab-exercise-set': [], 'quatlab-euler': [] };
    for (const [tag, { attributes, ready, tokens }] of Object.entries(ELEMENTS)) {
      const el = await mount(tag, { ...attributes, hide: 'share\u200bnope' }, ready);
      expect(alertText(el), tag).toContain('"nope" is not a part of this element that can be hidden');
      for (const token of ['share', ...revealing[tag as ElementTag]]) expect(partsOf(el, token).filter(rendered), `${tag}: ${token} hidden`).toEqual([]);
      for (const token of tokens.filter((t) => t !== 'share' && !revealing[tag as ElementTag].includes(t))) {
        expect(partsOf(el, token).some(rendered), `${tag}: ${token} still shown`).toBe(true);
      }
      expect(ready(el), `${tag}: still works`).toBeDefined();
      el.remove();
    }
  });

  it('embed.html links: commas, a zero-width space and a misspelt token hide the solution and hints; a typo in a rotation link hides its steps', async () => {
    for (const hide of ['solution,hints', 'solution%E2%80%8Bhints', 'solutoin', 's%D0%BElution']) {
      const main = document.createElement('main');
      document.body.append(main);
      const el = mountEmbed(`?widget=exercise&type=multiply&seed=3&hide=${hide}`, main) as QuatlabExercise;
      await expect.poll(() => el.exercise).toBeDefined();
      await frames();
      expect(partsOf(el, 'solution').filter(rendered), `hide=${hide}: solution`).toEqual([]);
      expect(partsOf(el, 'hints').filter(rendered), `hide=${hide}: hints`).toEqual([]);
      main.remove();
    }
    const main = document.createElement('main');
    document.body.append(main);
    const rotation = mountEmbed('?widget=rotation&axis=0+0+1&angle=90deg&hide=stpes', main) as QuatlabRotation;
    await expect.poll(() => rotation.derivation).toBeDefined();
    await frames();
    expect(partsOf(rotation, 'steps').filter(rendered)).toEqual([]);
    expect(alertText(rotation)).toContain('"stpes" is not a part');
    main.remove();
  });
});

describe('hide at run time', () => {
  it('changing the attribute re-applies it; removing it shows everything', async () => {
    const { attributes, ready } = ELEMENTS['quatlab-rotation'];
    const el = await mount('quatlab-rotation', attributes, ready);
    expect(partsOf(el, 'steps').every(rendered)).toBe(true);
    el.setAttribute('hide', 'steps share');
    expect(partsOf(el, 'steps').some(rendered)).toBe(false);
    expect(partsOf(el, 'share').some(rendered)).toBe(false);
    expect(partsOf(el, 'inputs').some(rendered)).toBe(true);
    el.setAttribute('hide', 'inputs');
    expect(partsOf(el, 'steps').some(rendered), 'steps back').toBe(true);
    expect(partsOf(el, 'share').some(rendered), 'share back').toBe(true);
    expect(partsOf(el, 'inputs').some(rendered)).toBe(false);
    el.removeAttribute('hide');
    for (const token of ELEMENTS['quatlab-rotation'].tokens) expect(partsOf(el, token).some(rendered), token).toBe(true);
  });

  it("what the element's own code shows stays hidden: the rotation's quaternion fields, and they come back as they were", async () => {
    const el = await mount('quatlab-rotation', { quaternion: '0.7071 0 0 0.7071', hide: 'inputs' }, ELEMENTS['quatlab-rotation'].ready);
    const fields = el.shadowRoot!.querySelector<HTMLElement>('fieldset.quaternion')!;
    expect(fields.hidden, 'the element shows the quaternion fields').toBe(false);
    expect(rendered(fields), '… but hide wins').toBe(false);
    el.removeAttribute('hide');
    expect(rendered(fields), 'shown again').toBe(true);
    expect(rendered(el.shadowRoot!.querySelector('fieldset.axis-angle')!), 'the axis fields stay as the element left them').toBe(false);
  });
});

describe('hide: the rest still works', () => {
  const rightAnswer = (el: QuatlabExercise) => {
    const [w, x, y, z] = el.exercise!.parts[0].solution;
    return `${w} + ${x}i + ${y}j + ${z}k`;
  };

  it('<quatlab-exercise hide="solution">: Check checks; a right answer shows no solution and does not point to one', async () => {
    const el = await mount<QuatlabExercise>('quatlab-exercise', { type: 'multiply', seed: '3', hide: 'solution' }, (e) => (e as QuatlabExercise).exercise);
    const $ = <T extends HTMLElement = HTMLElement>(s: string) => el.shadowRoot!.querySelector<T>(s)!;
    const wrong = el.submit('1 + 2i + 3j + 4k');
    expect(wrong.correct).toBe(false);
    expect($('.feedback').textContent).not.toMatch(/solution/i);
    $<HTMLInputElement>('.parts input').value = rightAnswer(el);
    $('button.primary').click(); // the Check button, as a student would
    expect($('.feedback').textContent).toBe('Right, after 2 attempts.');
    expect($('.feedback').className).toContain('right');
    expect(rendered($('.solution')), 'no worked solution').toBe(false);
    expect($('.steps').children.length, 'not even rendered').toBe(0);
    // Hints still there.
    $('button.hint').click();
    expect($('.hints').children.length).toBe(1);
    // The lecturer lifts it: the solution can be shown again.
    el.removeAttribute('hide');
    $('button.show').click();
    expect(rendered($('.solution'))).toBe(true);
    expect($('.steps').children.length).toBeGreaterThan(0);
    // … and hiding it again closes it.
    el.setAttribute('hide', 'solution');
    expect(rendered($('.solution'))).toBe(false);
    expect($('.steps').children.length).toBe(0);
  });

  it('without hide, a right answer still says the solution is below and shows it', async () => {
    const el = await mount<QuatlabExercise>('quatlab-exercise', { type: 'multiply', seed: '3' }, (e) => (e as QuatlabExercise).exercise);
    expect(el.submit(rightAnswer(el)).correct).toBe(true);
    expect(el.shadowRoot!.querySelector('.feedback')!.textContent).toBe('Right. The worked solution is below.');
    expect(rendered(el.shadowRoot!.querySelector('.solution')!)).toBe(true);
  });

  it('<quatlab-rotation hide="inputs">: a fixed demonstration with its derivation and a 3D view that turns', async () => {
    const el = await mount<QuatlabRotation>('quatlab-rotation', { axis: '1 0 0', angle: '60deg', vector: '0 1 0', hide: 'inputs' }, (e) => (e as QuatlabRotation).derivation);
    const steps = [...el.shadowRoot!.querySelectorAll<HTMLElement>('.steps > li')];
    expect(steps.length).toBeGreaterThan(3);
    expect(steps.every(rendered)).toBe(true);
    expect(el.derivation!.result[2]).toBeCloseTo(Math.sin(Math.PI / 3), 4);
    const canvas = el.shadowRoot!.querySelector('canvas')!;
    expect(rendered(canvas)).toBe(true);
    await expect.poll(() => canvasPixels(canvas), { message: 'the view is drawn' }).toBeGreaterThan(0);
    expect(el.shadowRoot!.querySelectorAll('.inputs input').length, 'the inputs exist').toBeGreaterThan(5);
    expect([...el.shadowRoot!.querySelectorAll('.inputs input')].filter(rendered), 'none shown').toEqual([]);
    canvas.focus();
    const shown = canvasPixels(canvas);
    await userEvent.keyboard('{ArrowLeft}');
    await expect.poll(() => canvasPixels(canvas), { message: 'the arrow keys still turn the view' }).not.toBe(shown);
    // The attributes still set the demonstration.
    el.setAttribute('angle', '90deg');
    expect(el.derivation!.result[2]).toBeCloseTo(1, 4);
  });

  it('<quatlab-slerp hide="inputs formula">: still plays', async () => {
    const el = await mount<QuatlabSlerp>('quatlab-slerp', { from: '1 0 0 0', to: 'axis 0 0 1 angle 90deg', hide: 'inputs formula', duration: '300ms' }, (e) => (e as QuatlabSlerp).trace);
    const play = el.shadowRoot!.querySelector<HTMLButtonElement>('.play')!;
    expect(rendered(play), 'Play stays').toBe(true);
    play.click();
    await expect.poll(() => el.u).toBeGreaterThan(0.2);
    el.pause();
  });
});

describe('hide in links', () => {
  it('embed.html?hide=… hides as the attribute does', async () => {
    const main = document.createElement('main');
    document.body.append(main);
    const el = mountEmbed('?widget=exercise&type=multiply&seed=3&hide=solution+hints', main) as QuatlabExercise;
    expect(el.getAttribute('hide')).toBe('solution hints');
    await expect.poll(() => el.exercise).toBeDefined();
    await frames();
    expect(partsOf(el, 'solution').filter(rendered)).toEqual([]);
    expect(partsOf(el, 'hints').filter(rendered)).toEqual([]);
    expect(partsOf(el, 'new').some(rendered)).toBe(true);
  });

  it('Copy link and Copy embed code carry hide', async () => {
    const meta = Object.assign(document.createElement('meta'), { name: 'quatlab-embed-page', content: 'https://example.org/embed.html' });
    document.head.append(meta);
    try {
      for (const [tag, { attributes, ready }] of Object.entries(ELEMENTS)) {
        const el = await mount(tag, { ...attributes, hide: tag === 'quatlab-exercise' ? 'solution hints' : 'inputs' }, ready);
        for (const label of ['Copy link', 'Copy embed code']) {
          let text = '';
          const spy = vi.spyOn(navigator.clipboard, 'writeText').mockImplementation(async (value) => { text = value; });
          [...el.shadowRoot!.querySelectorAll('button')].find((b) => b.textContent === label)!.click();
          await expect.poll(() => text, { message: `${tag}: ${label}` }).not.toBe('');
          spy.mockRestore();
          const src = label === 'Copy link' ? text : new DOMParser().parseFromString(text, 'text/html').querySelector('iframe')!.getAttribute('src')!;
          expect(new URL(src).searchParams.get('hide'), `${tag}: ${label}`).toBe(el.getAttribute('hide'));
        }
        el.remove();
      }
    } finally {
      meta.remove();
    }
  });
});
