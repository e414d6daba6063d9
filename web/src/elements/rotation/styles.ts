// Styles of <quatlab-rotation> (the theme's custom properties come from shared/theme.ts).
import { constructedSheet } from '../shared/sheet.js';

const css = `
.layout {
  display: grid;
  gap: 0.75rem 1.25rem;
  padding: 0.9rem;
  grid-template-columns: minmax(0, 1fr);
  grid-template-areas: 'inputs' 'alert' 'view' 'derivation';
}
@container (min-width: 760px) {
  .layout:not([data-layout='stacked']) {
    grid-template-columns: minmax(0, 5fr) minmax(0, 6fr);
    grid-template-areas: 'inputs inputs' 'alert alert' 'view derivation';
  }
  .layout:not([data-layout='stacked']) .view { position: sticky; top: 0.5rem; align-self: start; }
}
.layout[data-layout='wide'] {
  grid-template-columns: minmax(0, 5fr) minmax(0, 6fr);
  grid-template-areas: 'inputs inputs' 'alert alert' 'view derivation';
}
/* hide="steps": no derivation column, so the view takes the width (whatever the layout). */
.layout:has(> .derivation[data-quatlab-hidden]) {
  grid-template-columns: minmax(0, 1fr);
  grid-template-areas: 'inputs' 'alert' 'view';
}
.inputs { grid-area: inputs; display: flex; flex-wrap: wrap; gap: 0.5rem 1rem; align-items: flex-end; margin: 0; }
.alert { grid-area: alert; }
.view { grid-area: view; margin: 0; min-width: 0; }
.derivation { grid-area: derivation; min-width: 0; }
fieldset {
  border: 1px solid var(--quatlab-border);
  border-radius: 8px;
  margin: 0;
  padding: 0.3rem 0.6rem 0.5rem;
  display: flex;
  flex-wrap: wrap;
  gap: 0.4rem 0.6rem;
  align-items: center;
}
fieldset[hidden] { display: none; }
legend { color: var(--quatlab-muted); font-size: 0.85rem; padding: 0 0.25rem; }
fieldset label { display: inline-flex; align-items: center; gap: 0.25rem; color: var(--quatlab-muted); }
input.number { width: 5rem; color: var(--quatlab-fg); }
.print-summary { display: none; }
.mode-back { margin: 0 0 0.5rem; }
.mode-back[hidden] { display: none; }
.angle input[type='range'] { width: 9rem; accent-color: var(--quatlab-accent); }
.kind label { color: var(--quatlab-fg); }
.convention { flex-basis: 100%; margin: 0; }
.compare { display: inline-flex; gap: 0.35rem; align-items: center; padding-bottom: 0.5rem; }
.muted, output { color: var(--quatlab-muted); font-size: 0.9rem; }
.math { font-family: 'KaTeX_Math', 'Times New Roman', serif; font-style: italic; }
.swatch.v { background: var(--quatlab-v-color); }
.swatch.r { background: var(--quatlab-r-color); }
.swatch.axis { background: repeating-linear-gradient(90deg, var(--quatlab-axis-color) 0 3px, transparent 3px 5px); }
.swatch.arc { background: repeating-linear-gradient(90deg, var(--quatlab-sweep-color) 0 3px, transparent 3px 5px); }
.swatch.second-half { background: var(--quatlab-second-half-color); }
.swatch.scaled { background: var(--quatlab-scaled-color); }
.swatch.mid { background: var(--quatlab-mid-color); }
.swatch.axis2 { background: repeating-linear-gradient(90deg, var(--quatlab-mid-color) 0 4px, transparent 4px 6px); }
.hint { margin: 0.2rem 0 0; }
.steps { list-style: none; counter-reset: step; margin: 0; padding: 0; display: grid; grid-template-columns: minmax(0, 1fr); gap: 0.5rem; }
.steps li {
  counter-increment: step;
  min-width: 0; /* long formulas scroll inside their block, never widen the column */
  border: 1px solid var(--quatlab-border);
  border-left: 4px solid var(--quatlab-border);
  border-radius: 8px;
  padding: 0.35rem 0.7rem 0.5rem;
  background: var(--quatlab-bg);
}
.steps li.selected { border-left-color: var(--quatlab-accent); background: var(--quatlab-panel); }
.step-title {
  all: unset;
  cursor: pointer;
  font-weight: 600;
  display: block;
  width: 100%;
  padding: 0.15rem 0;
}
.step-title::before { content: counter(step) '. '; color: var(--quatlab-muted); }
.step-title:focus-visible { outline: 2px solid var(--quatlab-focus); outline-offset: 2px; border-radius: 4px; }
.formula, .substituted, .result { overflow-x: auto; overflow-y: hidden; }
.formula .katex-display, .substituted .katex-display { margin: 0.3rem 0; text-align: left; }
.formula .katex-display > .katex, .substituted .katex-display > .katex { text-align: left; }
.formula { color: var(--quatlab-muted); }
.result { font-size: 1.05rem; padding: 0.1rem 0; }
.note { margin: 0.3rem 0 0; color: var(--quatlab-muted); font-size: 0.88rem; }
.mode-link {
  all: unset;
  cursor: pointer;
  margin-top: 0.3rem;
  color: var(--quatlab-accent);
  text-decoration: underline;
  font-size: 0.88rem;
}
.mode-link:focus-visible { outline: 2px solid var(--quatlab-focus); outline-offset: 2px; border-radius: 4px; }
@media print {
  /* The values are in the derivation: the form goes (but for the compose convention); the view, stacked, above the steps. */
  .inputs > :not(.convention) { display: none; }
  /* … so the given values are said in one line instead. */
  .print-summary { display: block; grid-area: summary; margin: 0; }
  .mode-back { display: none; }
  .layout, .layout:not([data-layout='stacked']), .layout[data-layout='wide'] {
    grid-template-columns: minmax(0, 1fr);
    grid-template-areas: 'inputs' 'summary' 'alert' 'view' 'derivation';
  }
  .layout .view, .layout:not([data-layout='stacked']) .view { position: static; }
  .layout { padding: 0.5rem; gap: 0.4rem; }
  canvas { max-width: 9cm; }
  /* The steps in two columns, each step whole: one widget and its derivation on two A4 pages. */
  .steps { display: block; columns: 2; column-gap: 0.6rem; }
  .steps li { margin: 0 0 0.4rem; padding: 0.2rem 0.5rem 0.3rem; }
  .steps .katex { font-size: 1.05em; }
  .step-title { cursor: auto; }
  .steps li.selected { background: var(--quatlab-bg); }
}
@container (max-width: 420px) {
  .layout { padding: 0.6rem; }
  input.number { width: 3.5rem; }
  .angle input[type='range'] { width: 100%; }
}
/* At phone width the steps' formulas a little smaller (KaTeX's 1.21em), so that the rows fit a 320 px column. */
@container (max-width: 360px) {
  .steps .katex { font-size: 1.08em; }
}
`;

/** The element's sheet, made once per page. */
export const rotationCss = constructedSheet(css);
