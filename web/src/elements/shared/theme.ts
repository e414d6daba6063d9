// The look every quatlab element shares: colours as CSS custom properties (override them
// on the element or any ancestor), light and dark following prefers-color-scheme.
import { constructedSheet } from './sheet.js';

/** The widget's own colours (print sets them anew): light, dark (prefers-color-scheme) and print. */
const CHROME = {
  light: { bg: '#ffffff', fg: '#1b1d24', muted: '#5b6070', border: '#d9dce5', panel: '#f5f6fa', accent: '#3657d6', error: '#b3261e', 'error-bg': '#fdecea', focus: '#3657d6' },
  dark: { bg: '#1a1c23', fg: '#e8eaf0', muted: '#a3a9b8', border: '#363a48', panel: '#22252e', accent: '#8ea6ff', error: '#ffb4ab', 'error-bg': '#3b1d1b', focus: '#8ea6ff' },
  print: { bg: '#ffffff', fg: '#000000', muted: '#3d414c', border: '#b9bdc9', panel: '#ffffff', accent: '#1f3fb8', error: '#9c1f18', 'error-bg': '#ffffff', focus: '#1f3fb8' },
};

/**
 * The 3D views' colours, light and dark. The rotation's sweep of v and the half-angle mode's
 * second half turn: each its own colour, far in lightness from the mid-tone hues around them
 * (r's orange, v⊥'s teal, v's purple), so that they stay apart under red–green and
 * blue–yellow colour blindness too (tests/node/theme-colours.test.ts).
 */
const SCENE = {
  light: { 'x-color': '#d1453b', 'y-color': '#2e9e4f', 'z-color': '#3a6fd8', 'v-color': '#7b4fd6', 'r-color': '#c26100', 'axis-color': '#5b6070', 'arc-color': '#c26100', 'scaled-color': '#c2185b', 'mid-color': '#0f8a80', 'sweep-color': '#5c3d00', 'second-half-color': '#182a78' },
  dark: { 'x-color': '#ff7b72', 'y-color': '#56d37a', 'z-color': '#79a6ff', 'v-color': '#b69cff', 'r-color': '#ffa94d', 'axis-color': '#a3a9b8', 'arc-color': '#ffa94d', 'scaled-color': '#f48fb1', 'mid-color': '#4fd1c5', 'sweep-color': '#ffe94d', 'second-half-color': '#3366ff' },
};

/** The custom properties of a palette, one a line. */
const declare = (colours: Readonly<Record<string, string>>, indent: string) => Object.entries(colours).map(([name, value]) => `${indent}--quatlab-${name}: ${value};`).join('\n');

export const themeCss = `
:host {
${declare(CHROME.light, '  ')}
${declare(SCENE.light, '  ')}
  --quatlab-radius: 10px;
  --quatlab-font: system-ui, -apple-system, 'Segoe UI', sans-serif;
  display: block;
  color: var(--quatlab-fg);
  background: var(--quatlab-bg);
  font: 15px/1.45 var(--quatlab-font);
  border: 1px solid var(--quatlab-border);
  border-radius: var(--quatlab-radius);
  container-type: inline-size;
}
@media (prefers-color-scheme: dark) {
  :host {
${declare(CHROME.dark, '    ')}
${declare(SCENE.dark, '    ')}
  }
}
:host([hidden]) { display: none; }
/* What the hide attribute hides (set by the base element; wins over the element's own hidden = false). */
[data-quatlab-hidden] { display: none !important; }
*, *::before, *::after { box-sizing: border-box; }
:focus-visible { outline: 2px solid var(--quatlab-focus); outline-offset: 2px; }
/* A 3D view: its canvas (dragged to orbit), the text shown without WebGL, the legend. */
canvas {
  display: block;
  width: 100%;
  aspect-ratio: 4 / 3;
  background: var(--quatlab-panel);
  border-radius: 8px;
  touch-action: none;
  cursor: grab;
}
canvas:active { cursor: grabbing; }
.no-webgl { padding: 1rem; background: var(--quatlab-panel); border-radius: 8px; margin: 0; }
figcaption { font-size: 0.85rem; color: var(--quatlab-muted); }
.legend { list-style: none; display: flex; flex-wrap: wrap; gap: 0.25rem 0.9rem; padding: 0; margin: 0.4rem 0 0.2rem; }
.legend li { display: inline-flex; align-items: center; gap: 0.35rem; color: var(--quatlab-fg); }
.legend li[hidden] { display: none; }
.swatch { width: 0.9rem; height: 0.3rem; border-radius: 2px; display: inline-block; }
.alert:empty { display: none; }
/* A value attribute refused with no good value before it (shared/refusals.ts): nothing derived is shown. */
[data-refused] :is(.view, .derivation, .formula, .plot, .readout, .print-summary, .dot-sign) { display: none !important; }
.refused { grid-column: 1 / -1; margin: 0; padding: 0.5rem 0.75rem; border-radius: 6px; background: var(--quatlab-panel); }
.refused[hidden] { display: none; }
.alert {
  margin: 0;
  padding: 0.5rem 0.75rem;
  border-radius: 6px;
  color: var(--quatlab-error);
  background: var(--quatlab-error-bg);
  overflow-wrap: anywhere;
}
input, select, button { font: inherit; color: inherit; }
input[type='number'], input[type='text'], select {
  background: var(--quatlab-bg);
  border: 1px solid var(--quatlab-border);
  border-radius: 6px;
  padding: 0.2rem 0.35rem;
  min-width: 0;
}
button {
  background: var(--quatlab-panel);
  border: 1px solid var(--quatlab-border);
  border-radius: 6px;
  padding: 0.25rem 0.6rem;
  cursor: pointer;
}
.sr-only {
  position: absolute; width: 1px; height: 1px; overflow: hidden; clip-path: inset(50%); white-space: nowrap;
}
/*
 * Printed (or saved as PDF): what is read stays, what is clicked goes. Dark text on white in
 * either scheme; the 3D views keep the still the renderer draws on beforeprint, with their
 * colours (and, in dark mode, their dark panel, which the lines are drawn for).
 */
@media print {
  :host {
${declare(CHROME.print, '    ')}
    color: var(--quatlab-fg);
    background: var(--quatlab-bg);
    font-size: 12pt;
  }
  button:not(.step-title), select, input[type='range'], input[type='checkbox'], input[type='radio'], .share, .hint, .share-text { display: none !important; }
  canvas {
    width: 100%;
    max-width: 13cm;
    margin: 0 auto;
    cursor: auto;
    border: 1px solid var(--quatlab-border);
    background: #f5f6fa;
    print-color-adjust: exact;
    -webkit-print-color-adjust: exact;
  }
  .swatch { print-color-adjust: exact; -webkit-print-color-adjust: exact; }
  figure, .legend, .steps li, .given, .part, .alert, .feedback { break-inside: avoid; }
  /* A block that scrolls on screen would be cut on paper: let it show whole. */
  .formula, .substituted, .result, .tex, .given { overflow: visible !important; }
  /* A formula wider than its column wraps between its terms (KaTeX's bases), as inline math does. */
  :host .katex-display > .katex, :host .katex-display > .katex > .katex-html { white-space: normal; }
}
@media print and (prefers-color-scheme: dark) {
  canvas { background: #22252e; }
}
`;

/** The shared theme as a constructed sheet (one per page, adopted by every element). */
export const themeSheet = constructedSheet(themeCss);

/**
 * The light and dark colours of the body and of its pink counterpart (`--quatlab-${other}`:
 * slerp's nlerp body, the hypersphere's antipodes).
 */
export function bodyColorsCss(other: string): string {
  return `:host {
  --quatlab-body-color: #6b7385;
  --quatlab-${other}: #c2185b;
}
@media (prefers-color-scheme: dark) {
  :host {
    --quatlab-body-color: #c3c9d6;
    --quatlab-${other}: #f48fb1;
  }
}`;
}
