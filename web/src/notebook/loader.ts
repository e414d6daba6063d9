/**
 * The anywidget module the Python widgets send (their `_esm`): small, because anywidget
 * evaluates a widget's module once per widget. It asks Python, once per page, for the full
 * module (quatlab-widget.js: the elements, three.js, KaTeX, the core) and evaluates that
 * once, so thirty widgets cost one copy, and every widget renders through it.
 *
 * @packageDocumentation
 */
import type { WidgetModel } from './widget.js';

type Render = (props: { model: WidgetModel; el: HTMLElement }) => () => void;

const KEY = Symbol.for('quatlab.notebook.module');
const shared = globalThis as unknown as Record<symbol, Promise<Render> | undefined>;

/** The full module, asked of the kernel through `model` (Python answers `{ module }`). */
function load(model: WidgetModel): Promise<Render> {
  return new Promise<string>((resolve, reject) => {
    const onMessage = (content: unknown) => {
      const source = (content as { module?: unknown } | null)?.module;
      if (typeof source !== 'string') return;
      model.off('msg:custom', onMessage as () => void);
      resolve(source);
    };
    model.on('msg:custom', onMessage as () => void);
    if (!model.send) reject(new Error('quatlab: this front-end cannot ask the kernel for the widget module'));
    else model.send({ request: 'module' });
  }).then(async (source) => {
    const url = URL.createObjectURL(new Blob([source], { type: 'text/javascript' }));
    try {
      return ((await import(/* @vite-ignore */ url)) as { default: { render: Render } }).default.render;
    } finally {
      URL.revokeObjectURL(url);
    }
  });
}

async function render({ model, el }: { model: WidgetModel; el: HTMLElement }): Promise<() => void> {
  let module = shared[KEY];
  if (!module) {
    module = shared[KEY] = load(model);
    module.catch(() => (shared[KEY] = undefined)); // the next widget asks again
  }
  return (await module)({ model, el });
}

export default { render };
