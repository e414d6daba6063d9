// What assistive technology gets, and what motion and print do: formulas as MathML with the
// HTML copy hidden, live regions only for results and alerts, each 3D view described in words
// at most once a second, the rotation's sweep skipped under prefers-reduced-motion, and every
// view drawn for print, also one never scrolled into sight.
import { afterEach, beforeAll, describe, expect, it, vi } from 'vitest';
import { init } from '../../web/src/index.js';
import '../../web/src/elements.js';
import { canvasPixels, frames } from './helpers.js';
import * as THREE from 'three';
import { Arrow, describeView } from '../../web/src/elements/shared/scene.js';

const errors = vi.spyOn(console, 'error');

beforeAll(() => init());
afterEach(() => {
  vi.useRealTimers();
  vi.restoreAllMocks();
  document.body.replaceChildren();
  expect(errors, 'no console errors').not.toHaveBeenCalled();
});

type Started = HTMLElement & { derivation?: unknown; trace?: unknown; exercise?: unknown; submit?(a: string): unknown };
const started = (el: Started) => el.derivation ?? el.trace ?? el.exercise ?? (el.shadowRoot?.querySelector('[role="alert"]')?.textContent || undefined);

async function mount(html: string): Promise<Started[]> {
  document.body.insertAdjacentHTML('beforeend', html);
  const els = [...document.querySelectorAll<Started>('quatlab-rotation, quatlab-slerp, quatlab-exercise')];
  for (const el of els) await expect.poll(() => started(el)).toBeDefined();
  await frames();
  return els;
}

const ALL = `
<quatlab-rotation axis="0 0 1" angle="90deg" vector="1 0 0" compare="conjugate"></quatlab-rotation>
<quatlab-rotation mode="compose" axis="0 0 0"></quatlab-rotation>
<quatlab-slerp from="1 0 0 0" to="axis 0 0 1 angle 120deg" u="0.5" compare="nlerp"></quatlab-slerp>
<quatlab-exercise type="multiply" seed="7"></quatlab-exercise>`;

describe('for assistive technology', () => {
  it('every formula is MathML, with KaTeX’s HTML copy hidden from it', async () => {
    const els = await mount(ALL);
    (els[3].submit!)('1');
    els[3].shadowRoot!.querySelector<HTMLButtonElement>('button.show')!.click();
    for (const el of els) {
      const formulas = [...el.shadowRoot!.querySelectorAll('.katex')];
      const failed = !!el.shadowRoot!.querySelector('[role="alert"]')!.textContent;
      expect(formulas.length > 0 || failed, `${el.localName} shows formulas (or its error)`).toBe(true);
      for (const f of formulas) {
        expect(f.querySelector('.katex-mathml > math'), `${el.localName}: a formula has MathML`).not.toBeNull();
        expect(f.querySelector('.katex-html')?.getAttribute('aria-hidden'), `${el.localName}: its HTML copy is hidden`).toBe('true');
      }
    }
  });

  it('the only live regions are the results and the alerts', async () => {
    const els = await mount(ALL);
    const live = '[aria-live]:not([aria-live="off"]), [role="status"], [role="alert"], [role="log"], [role="timer"], [role="marquee"], output:not([aria-live="off"])';
    for (const el of els) {
      const regions = [...el.shadowRoot!.querySelectorAll(live)].map((e) => `${e.localName}.${e.className} ${e.getAttribute('role')}`);
      // The alert, the verdict of a check, and the outcome of Copy link / Copy embed code.
      const expected = ['p.alert alert', 'span.share-status status', ...(el.localName === 'quatlab-exercise' ? ['p.feedback status'] : [])];
      expect(regions.sort(), `${el.localName}: its live regions`).toEqual(expected.sort());
    }
  });

  it('a 3D view’s description changes at most once a second, and the last one always lands', () => {
    vi.useFakeTimers({ toFake: ['setTimeout', 'clearTimeout', 'performance'] });
    const canvas = document.createElement('canvas');
    const labels: string[] = [];
    const say = (text: string) => {
      describeView(canvas, text);
      labels.push(canvas.getAttribute('aria-label') ?? '');
    };
    say('u = 0.00');
    for (let i = 1; i <= 30; i++) {
      vi.advanceTimersByTime(100); // a frame of an animation every 100 ms, for 3 s
      say(`u = ${(i / 30).toFixed(2)}`);
    }
    const changes = labels.filter((l, i) => l !== labels[i - 1]);
    expect(changes, 'one description a second: at 0 s, then at 1, 2 and 3 s the text of that moment').toEqual(['u = 0.00', 'u = 0.30', 'u = 0.63', 'u = 0.97']);
    say('paused at 1.00');
    expect(canvas.getAttribute('aria-label'), 'not yet').toBe('u = 0.97');
    vi.advanceTimersByTime(1000);
    expect(canvas.getAttribute('aria-label'), 'the last text lands within a second').toBe('paused at 1.00');
  });

  it('the slerp view says where the body is', async () => {
    const [el] = await mount('<quatlab-slerp from="1 0 0 0" to="axis 0 0 1 angle 120deg" u="0.5"></quatlab-slerp>');
    expect(el.shadowRoot!.querySelector('canvas')!.getAttribute('aria-label')).toBe(
      '3D view: the body at slerp(q₁, q₂, u) for u = 0.50, turned 60° about (0, 0, 1) from q₁; ghosts at q₁ and q₂, and the path of its x axis tip. Arrow keys turn the view, Space plays.',
    );
  });
});

describe('motion and print', () => {
  it('under prefers-reduced-motion the rotation shows r at once, with no sweep', async () => {
    const real = window.matchMedia.bind(window);
    vi.spyOn(window, 'matchMedia').mockImplementation((query: string) =>
      query.includes('prefers-reduced-motion') ? ({ matches: true, media: query, addEventListener() {}, removeEventListener() {} } as unknown as MediaQueryList) : real(query));
    const [el] = await mount('<quatlab-rotation axis="0 0 1" angle="90deg" vector="1 0 0"></quatlab-rotation>');
    const raf = vi.spyOn(window, 'requestAnimationFrame');
    el.setAttribute('angle', '30deg');
    const sweeps = raf.mock.calls.length;
    expect(sweeps, 'at most the one frame that draws the new state').toBeLessThanOrEqual(1);
  });

  it('a view never scrolled into sight is drawn for print', async () => {
    const [el] = await mount('<div style="height: 300vh"></div><quatlab-rotation axis="0 0 1" angle="90deg" vector="1 0 0"></quatlab-rotation>');
    const canvas = el.shadowRoot!.querySelector('canvas')!;
    expect(canvasPixels(canvas), 'off-screen, the view is not drawn').toBe(0);
    dispatchEvent(new Event('beforeprint'));
    expect(canvasPixels(canvas), 'before printing, it is').toBeGreaterThan(0);
  });
});

describe('colour is not the only cue', () => {
  it('an arrow with a label carries it at its tip, redrawn when its colour changes', () => {
    const arrow = new Arrow('#7b4fd6', undefined, 'v');
    arrow.set([0, 0, 2]);
    const sprites = () => arrow.object.children.filter((c): c is THREE.Sprite => c instanceof THREE.Sprite);
    expect(sprites(), 'one label').toHaveLength(1);
    const tip = sprites()[0].getWorldPosition(new THREE.Vector3());
    expect(tip.z, 'just past the tip of an arrow of length 2').toBeGreaterThan(2);
    const before = sprites()[0];
    arrow.setColor('#7b4fd6');
    expect(sprites()[0], 'the same colour keeps the label').toBe(before);
    arrow.setColor('#b69cff');
    expect(sprites(), 'a new colour replaces the label, not adds one').toHaveLength(1);
    expect(sprites()[0]).not.toBe(before);
    expect(new Arrow('#000000').object.children.some((c) => c instanceof THREE.Sprite), 'no label unless asked').toBe(false);
  });
});
