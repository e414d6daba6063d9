/**
 * The embed in parts, for a served course page: `<script type="module"
 * src="embed-parts/quatlab-embed.js">` with the folder dist/embed-parts/ beside the page.
 * The same elements and API as the one-file quatlab-embed.js, but each element's code, the
 * wasm modules and the KaTeX fonts are files of their own, fetched when the page first has an
 * element that uses them (elements/define-on-use.ts). Nothing is loaded from another origin.
 *
 * The element classes are not exported (they load later): `await loadElement(tag)` or
 * `customElements.whenDefined(tag)`, then `customElements.get(tag)`.
 *
 * @packageDocumentation
 */
export * from './index.js';
export { embedUrl, embedCode, embedPageUrl, mountEmbed, type EmbedCodeOptions } from './elements/shared/share.js';
export { loadElement, loadElements } from './elements/define-on-use.js';
import { defineOnUse } from './elements/define-on-use.js';

defineOnUse();
