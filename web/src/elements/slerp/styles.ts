// Styles of <quatlab-slerp> (the theme's custom properties come from shared/theme.ts).
import { constructedSheet } from '../shared/sheet.js';
import { bodyColorsCss } from '../shared/theme.js';

const css = `
${bodyColorsCss('nlerp-color')}
.layout {
  display: grid;
  gap: 0.6rem 1.25rem;
  padding: 0.9rem;
  grid-template-columns: minmax(0, 1fr);
  grid-template-areas: 'controls' 'options' 'alert' 'note' 'view' 'plot' 'formula';
}
@container (min-width: 760px) {
  .layout {
    grid-template-columns: minmax(0, 1fr) minmax(0, 1fr);
    grid-template-areas: 'controls controls' 'options options' 'alert alert' 'note note' 'view formula' 'plot formula';
    grid-template-rows: auto auto auto auto auto 1fr;
  }
}
/* hide="formula": no formula column, so the view (and the plot) take the width. */
.layout:has(> .formula[data-quatlab-hidden]) {
  grid-template-columns: minmax(0, 1fr);
  grid-template-areas: 'controls' 'options' 'alert' 'note' 'view' 'plot';
  grid-template-rows: none;
}
.controls { grid-area: controls; display: flex; align-items: center; gap: 0.6rem; flex-wrap: wrap; }
.options { grid-area: options; display: flex; flex-wrap: wrap; gap: 0.35rem 1.1rem; align-items: center; color: var(--quatlab-fg); }
.alert { grid-area: alert; }
.note { grid-area: note; margin: 0; color: var(--quatlab-muted); font-size: 0.9rem; }
.note:empty { display: none; }
.view { grid-area: view; margin: 0; min-width: 0; }
.plot { grid-area: plot; margin: 0; min-width: 0; }
.plot[hidden] { display: none; }
.formula { grid-area: formula; min-width: 0; }
.play { min-width: 6.2rem; font-weight: 600; }
.play[aria-pressed='true'] { background: var(--quatlab-accent); color: var(--quatlab-bg); border-color: var(--quatlab-accent); }
.u-label { font-family: 'KaTeX_Math', 'Times New Roman', serif; font-style: italic; font-size: 1.1rem; }
input[type='range'] { flex: 1 1 10rem; min-width: 8rem; accent-color: var(--quatlab-accent); }
.u-value { font-variant-numeric: tabular-nums; min-width: 3.2rem; color: var(--quatlab-fg); }
@media print {
  /* On paper: u and q₁·q₂ stay (as text), the switches go; the formula shows whole. */
  .layout .options > label, .layout .options > fieldset { display: none; }
  .formula .row, .formula .general { overflow: visible; break-inside: avoid; }
  .options .dot-sign, .options .dot-sign[data-sign='negative'] { color: var(--quatlab-fg); }
}
@media print {
  /* Stacked: the formula gets the page's width (side by side it would run off the paper). */
  .layout {
    grid-template-columns: minmax(0, 1fr);
    grid-template-areas: 'controls' 'options' 'alert' 'note' 'view' 'plot' 'formula';
    grid-template-rows: none;
  }
}
.options label { display: inline-flex; align-items: center; gap: 0.3rem; }
.dot-sign { color: var(--quatlab-muted); font-size: 0.9rem; font-variant-numeric: tabular-nums; }
.dot-sign[data-sign='negative'] { color: var(--quatlab-nlerp-color); }
/* Copy link / Copy embed code: last in the options row, set apart and quieter than Play. */
.options > .share { margin-left: auto; font-size: 0.85rem; }
.options > .share button { background: transparent; color: var(--quatlab-muted); padding: 0.15rem 0.5rem; }
.options > .share button:hover { color: var(--quatlab-fg); }
fieldset.drag { border: 0; margin: 0; padding: 0; display: inline-flex; flex-wrap: wrap; gap: 0.1rem 0.7rem; align-items: center; }
fieldset.drag legend { float: left; padding: 0 0.4rem 0 0; color: var(--quatlab-muted); }
.swatch { height: 0.55rem; }
.swatch.body { background: var(--quatlab-body-color); }
.swatch.ghost { background: var(--quatlab-body-color); opacity: 0.35; }
.swatch.slerp { background: var(--quatlab-arc-color); height: 0.3rem; }
.swatch.nlerp { background: var(--quatlab-nlerp-color); height: 0.3rem; }
.swatch.axis { height: 0.3rem; background: repeating-linear-gradient(90deg, var(--quatlab-axis-color) 0 3px, transparent 3px 5px); }
.hint { margin: 0.2rem 0 0; }
.plot svg { display: block; width: 100%; max-width: 26rem; height: auto; background: var(--quatlab-panel); border-radius: 8px; }
.plot .axes { fill: none; stroke: var(--quatlab-muted); stroke-width: 1; }
.plot .grid { fill: none; stroke: var(--quatlab-border); stroke-width: 1; }
.plot .slerp { fill: none; stroke: var(--quatlab-arc-color); stroke-width: 2.5; }
.plot .nlerp { fill: none; stroke: var(--quatlab-nlerp-color); stroke-width: 2; stroke-dasharray: 5 3; }
.plot .zero { fill: none; stroke: var(--quatlab-arc-color); stroke-width: 2; }
.plot .difference { fill: none; stroke: var(--quatlab-nlerp-color); stroke-width: 2; }
.plot .difference-fill { fill: var(--quatlab-nlerp-color); fill-opacity: 0.15; stroke: none; }
.plot .axis-title { fill: var(--quatlab-muted); font: 10px var(--quatlab-font); }
.plot .marker { stroke: var(--quatlab-fg); stroke-width: 1; stroke-dasharray: 2 2; }
.plot text { fill: var(--quatlab-muted); font: 11px var(--quatlab-font); }
.plot .label { font-style: italic; font-size: 12px; }
.plot figcaption { margin-top: 0.3rem; }
.plot-note, .plot-difference { margin: 0.3rem 0 0; color: var(--quatlab-fg); }
.plot-difference:empty { display: none; }
.formula { display: grid; gap: 0.15rem; align-content: start; }
.formula .row { margin: 0; overflow-x: auto; overflow-y: hidden; padding: 0.15rem 0; }
.formula .general { overflow-x: auto; overflow-y: hidden; color: var(--quatlab-muted); }
.formula .general .katex-display { margin: 0.2rem 0 0.4rem; text-align: left; }
.formula .general .katex-display > .katex { text-align: left; }
.formula .aside { color: var(--quatlab-muted); font-size: 0.88rem; }
.formula .explain, .plot-note:not(:empty) {
  border-left: 3px solid var(--quatlab-accent);
  padding: 0.3rem 0.6rem;
  background: var(--quatlab-panel);
  border-radius: 0 6px 6px 0;
  font-size: 0.9rem;
  overflow-wrap: anywhere;
}
@container (max-width: 420px) {
  .layout { padding: 0.6rem; }
  .formula .aside { display: block; }
  .formula .general { font-size: 0.8rem; }
  fieldset.drag legend { float: none; }
}
`;

/** The element's sheet, made once per page. */
export const slerpCss = constructedSheet(css);
