// The embed in parts (web/src/embed-parts.ts) defines each element when the page first has
// one, so that a page fetches only the parts its elements use: a page with one rotation loads
// neither the exercises' code nor their wasm module. The page is watched until every element
// is defined; an element created by a script and not yet in the page is defined once it is
// put there, or at once by loadElement().
import { QuatError, init } from '../index.js';
import { ELEMENT_REGISTRY, type ElementTag } from './registry.js';

type Definitions = [ElementTag, CustomElementConstructor][];

// Each tag's module, and the elements it needs defined with it: a set's exercises are
// <quatlab-exercise> children that the set talks to as soon as it has them.
const LOADERS = {
  'quatlab-rotation': async () => [['quatlab-rotation', (await import('./rotation/rotation-element.js')).QuatlabRotation]],
  'quatlab-slerp': async () => [['quatlab-slerp', (await import('./slerp/slerp-element.js')).QuatlabSlerp]],
  'quatlab-exercise': async () => [['quatlab-exercise', (await import('./exercise/exercise-element.js')).QuatlabExercise]],
  'quatlab-exercise-set': async () => {
    const [exercise, set] = await Promise.all([import('./exercise/exercise-element.js'), import('./exercise-set/exercise-set-element.js')]);
    return [['quatlab-exercise', exercise.QuatlabExercise], ['quatlab-exercise-set', set.QuatlabExerciseSet]];
  },
  'quatlab-hypersphere': async () => [['quatlab-hypersphere', (await import('./hypersphere/hypersphere-element.js')).QuatlabHypersphere]],
  'quatlab-euler': async () => [['quatlab-euler', (await import('./euler/euler-element.js')).QuatlabEuler]],
} satisfies { [Tag in ElementTag]: () => Promise<Definitions> };

const loading = new Map<string, Promise<void>>();

/**
 * Defines the element `tag` (and those it needs), loading its part of the bundle first;
 * resolves once it is defined. A part that cannot be fetched (a file of the folder missing)
 * rejects, with the folder's name in the message; a tag that is not quatlab's rejects with a
 * QuatError `INVALID_ARGUMENT` naming it.
 */
export function loadElement(tag: ElementTag | (string & {})): Promise<void> {
  let done = loading.get(tag);
  if (!done) {
    const load = Object.hasOwn(LOADERS, tag) ? (LOADERS[tag as ElementTag] as () => Promise<Definitions>) : undefined;
    if (!load) return Promise.reject(new QuatError('INVALID_ARGUMENT', `not a quatlab element tag: ${typeof tag === 'string' ? JSON.stringify(tag) : `a ${typeof tag}`}`));
    // The wasm modules the element will ask for, fetched beside its code rather than after it
    // (the element's own init() gets the same load, and shows its failure inline).
    init({ exercises: tag === 'quatlab-exercise' || tag === 'quatlab-exercise-set' }).catch(() => undefined);
    done = load().then(
      (definitions) => {
        // A page may load quatlab twice (two bundles, a course page and a widget): keep the first.
        for (const [name, element] of definitions) if (!customElements.get(name)) customElements.define(name, element);
      },
      (error: unknown) => {
        loading.delete(tag); // a later call tries again
        throw new Error(`quatlab could not load the part that defines <${tag}>: keep every file of the embed's folder beside quatlab-embed.js (${String(error)})`);
      },
    );
    loading.set(tag, done);
  }
  return done;
}

/** Defines every element (loading every part); resolves once all are defined. */
export function loadElements(): Promise<void> {
  return Promise.all(ELEMENT_REGISTRY.map(({ tag }) => loadElement(tag))).then(() => undefined);
}

/** Watches the document and defines each element when it first appears in it. */
export function defineOnUse(): void {
  const waiting = new Map(ELEMENT_REGISTRY.map(({ tag }) => [tag, document.getElementsByTagName(tag)]));
  const observer = new MutationObserver(() => look());
  const look = () => {
    for (const [tag, found] of waiting) {
      if (found.length === 0) continue;
      waiting.delete(tag);
      loadElement(tag).catch((error: unknown) => console.error(error));
    }
    if (waiting.size === 0) observer.disconnect();
  };
  observer.observe(document, { childList: true, subtree: true });
  look();
}
