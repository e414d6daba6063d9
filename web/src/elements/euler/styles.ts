// Styles of <quatlab-euler> (the theme's custom properties come from shared/theme.ts).
import { constructedSheet } from '../shared/sheet.js';
import { bodyColorsCss } from '../shared/theme.js';

const css = `
${bodyColorsCss('lock-color')}
.layout { display: grid; gap: 0.7rem; padding: 0.9rem; grid-template-columns: minmax(0, 1fr); }
@container (min-width: 760px) {
  .layout { grid-template-columns: minmax(0, 1fr) minmax(0, 1fr); }
  .controls, .alert, .refused, .lock-note, .snippets { grid-column: 1 / -1; }
}
/* A refused attribute shows nothing derived (the theme hides the view and the plot). */
[data-refused] :is(.side, .demo, .snippets) { display: none !important; }
.controls { display: flex; flex-wrap: wrap; gap: 0.4rem 0.9rem; align-items: center; }
.controls label { display: inline-flex; gap: 0.3rem; align-items: center; color: var(--quatlab-muted); }
.controls > .share { margin-left: auto; font-size: 0.85rem; }
.controls > .share button { background: transparent; color: var(--quatlab-muted); padding: 0.15rem 0.5rem; }
.angles { display: grid; grid-template-columns: auto minmax(0, 1fr) auto; gap: 0.2rem 0.5rem; align-items: center; margin: 0; }
.angles label { font-family: 'KaTeX_Math', 'Times New Roman', serif; font-style: italic; }
.angles input[type='range'] { width: 100%; min-width: 0; accent-color: var(--quatlab-accent); }
.angles output { font-variant-numeric: tabular-nums; min-width: 4.5rem; text-align: right; }
.lock-note { margin: 0; padding: 0.5rem 0.7rem; border-left: 4px solid var(--quatlab-lock-color); background: var(--quatlab-panel); border-radius: 4px; }
.lock-note[hidden] { display: none; }
.view { margin: 0; min-width: 0; }
.view canvas { aspect-ratio: 1 / 1; }
.readouts { min-width: 0; display: grid; gap: 0.35rem; align-content: start; font-size: 0.92rem; }
.readouts p { margin: 0; }
.readouts .row { display: flex; flex-wrap: wrap; gap: 0.3rem 0.6rem; align-items: center; }
.readouts output { font-variant-numeric: tabular-nums; overflow-wrap: anywhere; }
.matrix { border-collapse: collapse; font-variant-numeric: tabular-nums; }
.matrix td { padding: 0 0.45rem; text-align: right; border-left: 1px solid var(--quatlab-border); }
.matrix td:first-child { border-left: 0; }
.muted { color: var(--quatlab-muted); }
.libraries { margin: 0; padding-left: 1.1rem; color: var(--quatlab-muted); }
.libraries li { overflow-wrap: anywhere; }
.demo { min-width: 0; display: grid; gap: 0.4rem; align-content: start; }
.demo h3, .snippets h3 { margin: 0; font-size: 1rem; }
.demo .buttons { display: flex; flex-wrap: wrap; gap: 0.4rem; }
.plot { width: 100%; max-width: 420px; height: auto; }
.plot .frame { fill: none; stroke: var(--quatlab-border); }
.plot .grid { stroke: var(--quatlab-border); stroke-dasharray: 2 3; }
.plot .tick, .plot .panel-title { font-size: 9px; fill: var(--quatlab-muted); }
.plot .lock-line { stroke: var(--quatlab-lock-color); stroke-dasharray: 4 3; }
.plot .curve { fill: none; stroke-width: 1.8; }
.plot .axis-x { stroke: var(--quatlab-x-color); }
.plot .axis-y { stroke: var(--quatlab-y-color); }
.plot .axis-z { stroke: var(--quatlab-z-color); }
.plot .a2 { stroke-dasharray: 5 3; }
.plot .c-w { stroke: var(--quatlab-fg); }
.plot .c-x { stroke: var(--quatlab-x-color); }
.plot .c-y { stroke: var(--quatlab-y-color); }
.plot .c-z { stroke: var(--quatlab-z-color); }
@media print {
  /* On paper: the rings beside the angles and the readouts; the code to copy and the
     demonstration (which is played) stay on screen. */
  .layout { grid-template-columns: minmax(0, 1fr) minmax(0, 1fr); }
  .controls, .alert, .refused, .lock-note { grid-column: 1 / -1; }
  .view canvas { max-width: 8cm; }
  .snippets, .demo { display: none; }
}
.snippets { min-width: 0; display: grid; gap: 0.4rem; }
.snippets .snippet { min-width: 0; }
.snippets .head { display: flex; gap: 0.5rem; align-items: center; }
.snippets pre { margin: 0.2rem 0 0; padding: 0.5rem; background: var(--quatlab-panel); border-radius: 6px; overflow-x: auto; font-size: 0.8rem; white-space: pre-wrap; overflow-wrap: anywhere; }
`;

/** The element's sheet, made once per page. */
export const eulerCss = constructedSheet(css);
