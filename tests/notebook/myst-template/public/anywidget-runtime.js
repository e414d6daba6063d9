// Mounts each {anywidget} node of the page as MyST's theme does (@myst-theme/anywidget's
// AnyWidgetRenderer): its model is @myst-theme/anywidget's own MystAnyModel (models.js,
// copied beside this file by the test), the widget renders into a <div> in a shadow root.
import { MystAnyModel } from './myst-anywidget-models.js';

for (const host of document.querySelectorAll('[data-anywidget]')) {
  const node = JSON.parse(host.getAttribute('data-anywidget'));
  import(node.esm).then(async (mod) => {
    const widget = mod.default;
    const model = new MystAnyModel(node.model);
    await widget.initialize?.({ model });
    host.className = 'myst-anywidget';
    const root = host.shadowRoot ?? host.attachShadow({ mode: 'open' });
    const el = document.createElement('div');
    el.className = 'myst-anywidget';
    el.style.position = 'relative';
    root.replaceChildren(el);
    await widget.render?.({ model, el });
  }).catch((error) => console.error('anywidget failed:', error));
}
