/**
 * The iframe embed page (embed.html): `embed.html?widget=rotation&axis=0+0+1&angle=90deg`
 * shows one element whose whole state is in the URL. Each query parameter that the
 * element observes becomes an attribute, set with setAttribute (never parsed as HTML); the
 * element validates the values itself and reports bad ones inline.
 *
 * @packageDocumentation
 */
// Imported from the bundle (not from share.ts) so that the page loads ./quatlab-embed.js,
// which registers the elements, and has no second copy of the helper.
import { loadElement, mountEmbed } from './embed.js';
import { elementByWidget } from './elements/registry.js';

// The page's few styles as a constructed sheet, not a <style> element: CSP lets those in
// without style-src 'unsafe-inline'.
const sheet = new CSSStyleSheet();
sheet.replaceSync('html { color-scheme: light dark; } body { margin: 0; } main > * { border: 0; border-radius: 0; }');
document.adoptedStyleSheets = [...document.adoptedStyleSheets, sheet];

// The embed in parts defines an element once its part is loaded (the one file has them all).
const tag = elementByWidget(new URLSearchParams(location.search).get('widget') ?? 'rotation')?.tag;
const defined = tag ? loadElement(tag) : Promise.resolve();
const container = document.querySelector('main') ?? document.body;
defined.then(
  () => mountEmbed(location.search, container),
  (error: unknown) => {
    // A part of the embed in parts missing: said on the page and in the console.
    console.error(error);
    const message = document.createElement('p');
    message.setAttribute('role', 'alert');
    message.textContent = error instanceof Error ? error.message : String(error);
    container.replaceChildren(message);
  },
);
