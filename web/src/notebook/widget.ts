/**
 * quatlab's anywidget module (JupyterLab, Notebook 7, VS Code, Colab, MyST's `{anywidget}`):
 * `render({ model, el })` mounts one quatlab element into `el` and returns the clean-up that
 * removes it (its scene, its frame loop and its view of the one shared WebGL context go with
 * it, as when an element leaves a page). Importing it registers the elements; a second copy
 * (a reloaded notebook, another widget class) finds them registered and keeps the first
 * definitions, so every widget draws through one renderer and one WebGL context.
 *
 * The model (the Python widget's traits, or a MyST directive's JSON):
 * - `_tag`: the element, e.g. `"quatlab-rotation"`;
 * - `_attributes`: `{ key: attribute }`, the keys holding attributes (default: the element's
 *   attributes under their own names, or `storage_key` for `storage-key`, `from_` for `from`);
 *   each value is a string, or null (or false) for an absent attribute;
 * - `_properties`: `{ key: property }`, the element's properties to report back, read from
 *   the element after each change: one named as an attribute into that attribute's key, as
 *   its text (`"w x y z"`), the others as JSON (a Quaternion as `[w, x, y, z]`);
 * - `_events`: the element's events, sent to Python as `{ event, detail }` messages;
 * - `_methods`: the element's methods that Python may call (`{ method, args }` messages).
 *
 * @packageDocumentation
 */
import '../elements.js';
import { ELEMENT_TAGS } from '../elements/registry.js';
import { attributeText, jsonValue } from './json-value.js';

/** The part of anywidget's model this module uses (the MyST front-end offers the same). */
export interface WidgetModel {
  get(name: string): unknown;
  set(name: string, value: unknown): void;
  on(event: string, callback: () => void): void;
  off(event: string, callback: () => void): void;
  save_changes(): void;
  send?(content: unknown): void;
}

/** Mounted widgets, for the tests (that a deleted cell left none behind), of every copy of this module. */
const STATE_KEY = Symbol.for('quatlab.notebook');
const mounted = new Set<HTMLElement>();
const state = ((globalThis as Record<symbol, unknown>)[STATE_KEY] ??= { mounted, live: () => mounted.size }) as { mounted: Set<HTMLElement> };
const live = state.mounted;

/** A `{ key: name }` object as a map (anything else: empty). */
const names = (value: unknown): Map<string, string> =>
  new Map(value && typeof value === 'object' ? Object.entries(value).filter((e): e is [string, string] => typeof e[1] === 'string') : []);
const list = (value: unknown): string[] => (Array.isArray(value) ? value.filter((v): v is string => typeof v === 'string') : []);

/** How often the reported properties are read while the element animates. */
const ANIMATION_SYNC_MS = 250;
/** How many of those reads wait for the element to set itself up (5 s). */
const STARTUP_TICKS = 20;

function render({ model, el }: { model: WidgetModel; el: HTMLElement }): () => void {
  const tag = model.get('_tag');
  if (typeof tag !== 'string' || !customElements.get(tag)) {
    el.textContent = `quatlab: no element ${JSON.stringify(tag)}; this version has ${ELEMENT_TAGS.join(', ')}.`;
    el.setAttribute('role', 'alert');
    return () => el.replaceChildren();
  }
  const element = document.createElement(tag);
  const declared = names(model.get('_attributes'));
  const attributes = declared.size ? declared : keysOf(model, tag);
  const attributeKey = new Map([...attributes].map(([key, attribute]) => [attribute, key]));
  const properties = names(model.get('_properties'));
  const events = list(model.get('_events'));
  const methods = list(model.get('_methods'));

  const apply = (key: string, attribute: string) => {
    const value = model.get(key);
    if (value === null || value === undefined || value === false) element.removeAttribute(attribute);
    else element.setAttribute(attribute, value === true ? '' : String(value));
  };
  for (const [key, attribute] of attributes) apply(key, attribute);

  // The model's properties, read back from the element (a change from here is not sent back
  // to the element: only Python's own changes set attributes).
  let reporting = false;
  const sent = new Map<string, string>();
  const report = () => {
    if (!properties.size) return;
    let changed = false;
    reporting = true;
    try {
      for (const [propertyKey, name] of properties) {
        let raw: unknown;
        try {
          raw = (element as unknown as Record<string, unknown>)[name];
        } catch {
          continue; // a getter that cannot answer yet (the core not loaded)
        }
        // A property named as an attribute (rotation's quaternion, slerp's u) lands in that
        // attribute's trait, written as the attribute would be; the others as JSON.
        const key = attributeKey.get(name);
        const value = key ? attributeText(raw) : jsonValue(raw);
        if (value === undefined) continue;
        const text = JSON.stringify(value);
        if (sent.get(name) === text) continue;
        sent.set(name, text);
        model.set(key ?? propertyKey, value);
        changed = true;
      }
      if (changed) tryModel(() => model.save_changes());
    } finally {
      reporting = false;
    }
  };

  const listeners: [string, () => void][] = [...attributes].map(([key, attribute]) => [
    `change:${key}`,
    () => {
      if (reporting) return;
      apply(key, attribute);
      requestAnimationFrame(report);
    },
  ]);
  for (const [event, listener] of listeners) model.on(event, listener);

  const onEvent = (event: Event) => {
    const detail = jsonValue((event as CustomEvent).detail);
    tryModel(() => model.send?.({ event: event.type, detail }));
    report();
  };
  for (const name of events) element.addEventListener(name, onEvent);

  const onMessage = (content: unknown) => {
    const { method, args } = (content ?? {}) as { method?: unknown; args?: unknown };
    if (typeof method !== 'string' || !methods.includes(method)) return; // only the element's declared methods
    const fn = (element as unknown as Record<string, unknown>)[method];
    if (typeof fn !== 'function') return;
    try {
      (fn as (...a: unknown[]) => unknown).apply(element, Array.isArray(args) ? args : []);
    } catch (error) {
      // The element shows bad input in its own alert; a throw here is not the user's to see twice.
      console.warn(`quatlab: ${tag}.${method}() failed:`, error);
    }
    requestAnimationFrame(report);
  };
  model.on('msg:custom', onMessage as () => void);

  el.replaceChildren(element);
  live.add(element);
  // The first reports while the core loads and the element sets itself up (its properties
  // are undefined until then); after that, a few a second only while it animates (a slerp
  // playing) and once when it stops, none while it is still.
  let ticks = 0;
  let wasAnimating = false;
  const timer = setInterval(() => {
    const animating = (element as unknown as { animating?: unknown }).animating === true;
    if (animating || wasAnimating || ++ticks <= STARTUP_TICKS) report();
    wasAnimating = animating;
  }, ANIMATION_SYNC_MS);

  return () => {
    clearInterval(timer);
    for (const [event, listener] of listeners) tryModel(() => model.off(event, listener));
    tryModel(() => model.off('msg:custom', onMessage as () => void));
    for (const name of events) element.removeEventListener(name, onEvent);
    element.remove(); // disconnectedCallback disposes the scene and stops the frame loop
    live.delete(element);
  };
}

/**
 * Without `_attributes` (a MyST page's JSON): the element's observed attributes, each under
 * the first of its names the model has (`storage-key`, `storage_key`; `from`, `from_`).
 */
function keysOf(model: WidgetModel, tag: string): Map<string, string> {
  const observed = (customElements.get(tag) as unknown as { observedAttributes?: unknown } | undefined)?.observedAttributes;
  const keys = new Map<string, string>();
  for (const attribute of list(observed)) {
    const snake = attribute.replace(/-/g, '_');
    const key = [attribute, snake, `${snake}_`].find((k) => model.get(k) !== undefined);
    if (key) keys.set(key, attribute);
  }
  return keys;
}

/**
 * Calls a model method that a front-end may not have: MyST's model throws from `off`,
 * `save_changes` and `send` (it has no kernel to talk to).
 */
function tryModel(call: () => void): void {
  try {
    call();
  } catch {
    // nothing to sync with
  }
}

export default { render };
export { render };
