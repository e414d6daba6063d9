/**
 * The one-file embed for course pages: `<script type="module" src="quatlab-embed.js">`
 * registers every element, with three.js, KaTeX, the core and its .wasm (inlined) inside.
 * Nothing is loaded from the network.
 *
 * @packageDocumentation
 */
export * from './elements.js';
export * from './index.js';
