// Connect and disconnect: each element appended, removed and appended again, in one tick and
// across ticks, sets up once per connection. It works again afterwards, holds one 3D view (no
// second scene left registered with the shared renderer), the page has one WebGL context,
// and once the elements are gone no animation frame is pending.
import { beforeAll, describe, expect, it } from 'vitest';
import { init } from '../../web/src/index.js';
import '../../web/src/elements.js';
import type { QuatlabEuler, QuatlabExercise, QuatlabExerciseSet, QuatlabHypersphere, QuatlabRotation, QuatlabSlerp } from '../../web/src/elements.js';
import type { ElementTag } from '../../web/src/elements/registry.js';
import { viewCount } from '../../web/src/elements/shared/renderer.js';
import { webglContexts as contexts, frames, elementTests } from './page.js';

// Animation frames asked for and not yet run or cancelled.
const pendingFrames = new Set<number>();
const raf = window.requestAnimationFrame.bind(window);
const caf = window.cancelAnimationFrame.bind(window);
window.requestAnimationFrame = (callback) => {
  const id = raf((now) => {
    pendingFrames.delete(id);
    callback(now);
  });
  pendingFrames.add(id);
  return id;
};
window.cancelAnimationFrame = (id) => {
  pendingFrames.delete(id);
  caf(id);
};

elementTests();
beforeAll(() => init());

/** Lets every pending set-up run (the core is loaded: its promise settles in microtasks). */
async function settle(): Promise<void> {
  await init();
  await frames(3);
}

const nodes = (el: Element) => el.shadowRoot!.querySelectorAll('*').length;
const canvases = (el: Element) => el.shadowRoot!.querySelectorAll('canvas').length;

interface Case {
  attributes: Record<string, string>;
  /** Whether it has a 3D view (a scene registered with the shared renderer). */
  view: boolean;
  /** How many views (canvases) it has when it has any; default 1. */
  views?: number;
  /** Something the element computed, read after set-up. */
  computed(el: HTMLElement): unknown;
  /** Changes an attribute and returns what it computes then, to show it still works. */
  change(el: HTMLElement): Promise<unknown>;
  /** Puts the element in a state that a fresh one reaches too (the slerp plays). */
  still?(el: HTMLElement): void;
}

// One case per registered element: tsc fails on a registered tag without one.
const CASES: Record<ElementTag, Case> = {
  'quatlab-rotation': {
    attributes: { axis: '0 0 1', angle: '90deg', vector: '1 0 0' },
    view: true,
    computed: (el) => (el as QuatlabRotation).derivation?.result.map((c) => Math.round(c * 1e9) / 1e9 + 0),
    change: async (el) => {
      el.setAttribute('angle', '180deg');
      return (el as QuatlabRotation).derivation?.result.map((c) => Math.round(c * 1e9) / 1e9 + 0);
    },
  },
  'quatlab-slerp': {
    // Playing, looping: the frame loop must stop when the element leaves, and run again.
    attributes: { from: '1 0 0 0', to: 'axis 0 0 1 angle 90deg', autoplay: '', loop: '' },
    view: true,
    computed: (el) => (el as QuatlabSlerp).trace !== undefined && (el as QuatlabSlerp).animating,
    change: async (el) => {
      el.setAttribute('u', '1');
      return Math.round((el as QuatlabSlerp).current.z * 1e6) / 1e6;
    },
    still: (el) => {
      (el as QuatlabSlerp).pause();
      (el as QuatlabSlerp).u = 0.5;
      void (el as QuatlabSlerp).trace; // renders the formula of this u now
    },
  },
  'quatlab-hypersphere': {
    // Two views: S³ and the body.
    attributes: { mode: 'double-cover', angle: '90deg' },
    view: true,
    views: 2,
    computed: (el) => (el as QuatlabHypersphere).points !== undefined,
    change: async (el) => {
      el.setAttribute('angle', '180deg');
      return (el as QuatlabHypersphere).points?.current?.map((c) => Math.round(c * 1e9) / 1e9 + 0);
    },
  },
  'quatlab-euler': {
    attributes: { order: 'ZYX', frame: 'extrinsic', angles: '10deg 20deg 30deg' },
    view: true,
    computed: (el) => (el as QuatlabEuler).snippets?.glam,
    change: async (el) => {
      el.setAttribute('angles', '0 90deg 0');
      return (el as QuatlabEuler).locked;
    },
  },
  'quatlab-exercise': {
    attributes: { type: 'multiply', seed: '3' },
    view: false,
    computed: (el) => (el as QuatlabExercise).exercise?.seed,
    change: async (el) => {
      el.setAttribute('seed', '4');
      return (el as QuatlabExercise).exercise?.seed;
    },
  },
  'quatlab-exercise-set': {
    attributes: { types: 'multiply inverse', seed: '3' },
    view: false,
    computed: (el) => (el as QuatlabExerciseSet).result?.exercises[0].seed,
    change: async (el) => {
      el.setAttribute('seed', '4');
      return (el as QuatlabExerciseSet).result?.exercises[0].seed;
    },
  },
};

const views = (c: Case) => (c.view ? (c.views ?? 1) : 0);

function make(tag: keyof typeof CASES): HTMLElement {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(CASES[tag].attributes)) el.setAttribute(k, v);
  return el;
}

describe('mounting, removing and re-adding', () => {
  for (const [tag, c] of Object.entries(CASES) as [keyof typeof CASES, Case][]) {
    it(`<${tag}>: 40 cycles in one tick and 10 across ticks set up once per connection and leak nothing`, async () => {
      const viewsBefore = viewCount();
      const el = make(tag);
      for (let i = 0; i < 40; i++) {
        document.body.append(el);
        el.remove();
        document.body.append(el);
      }
      await settle();
      expect(c.computed(el), 'set up after the same-tick cycles').toBeTruthy();
      expect(viewCount() - viewsBefore, 'one 3D view registered (no second scene)').toBe(views(c));
      for (let i = 0; i < 10; i++) {
        el.remove();
        await frames(1);
        document.body.append(el);
        el.remove();
        document.body.append(el);
        await settle();
        expect(viewCount() - viewsBefore, `one 3D view after cycle ${i + 1} across ticks`).toBe(views(c));
      }
      expect(canvases(el), 'one canvas').toBe(views(c));

      // The same DOM as an element mounted once.
      const fresh = make(tag);
      document.body.append(fresh);
      await settle();
      c.still?.(el);
      c.still?.(fresh);
      expect(nodes(el), 'as many shadow DOM nodes as a fresh element').toBe(nodes(fresh));
      expect(viewCount() - viewsBefore, 'one 3D view each').toBe(2 * views(c));

      // It still works: the same change computes the same in both.
      expect(await c.change(el), 'the cycled element computes a change').toEqual(await c.change(fresh));

      el.remove();
      fresh.remove();
      await frames(3);
      for (const e of [el, fresh]) expect((e as { animating?: boolean }).animating ?? false, 'no frame loop running once removed').toBe(false);
      expect(viewCount() - viewsBefore, 'no 3D view left once removed').toBe(0);
      expect(pendingFrames.size, 'no animation frame pending once removed').toBe(0);
      expect(contexts.length, 'at most one WebGL context for the page').toBeLessThanOrEqual(1);
    });
  }
});
