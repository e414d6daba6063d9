// Styles of <quatlab-exercise> (colours come from the shared theme).
import { constructedSheet } from '../shared/sheet.js';

const css = `
.exercise { padding: 0.9rem 1rem; display: grid; gap: 0.6rem; min-width: 0; }
header { display: flex; flex-wrap: wrap; align-items: baseline; justify-content: space-between; gap: 0.25rem 1rem; }
h3 { margin: 0; font-size: 1.05rem; }
.meta { color: var(--quatlab-muted); font-size: 0.85rem; }
.question { margin: 0; }
.given { overflow-x: auto; overflow-y: hidden; }
.given .katex-display { margin: 0.2rem 0; text-align: left; }
.given .katex-display > .katex { text-align: left; white-space: normal; }
form { display: grid; gap: 0.6rem; margin: 0; }
.part { display: grid; gap: 0.2rem; min-width: 0; }
.part label { font-weight: 600; }
.part input[type='text'] { width: 100%; font-family: ui-monospace, 'SFMono-Regular', Menlo, Consolas, monospace; padding: 0.35rem 0.5rem; }
.part input[aria-invalid='true'] { border-color: var(--quatlab-error); }
.part.right input { border-color: #2e9e4f; }
.part.wrong input { border-color: var(--quatlab-error); }
.format, .preview { margin: 0; font-size: 0.85rem; color: var(--quatlab-muted); overflow-wrap: anywhere; }
.preview.error { color: var(--quatlab-error); }
.preview .caret { white-space: pre; font-family: ui-monospace, Menlo, Consolas, monospace; }
.actions { display: flex; flex-wrap: wrap; gap: 0.4rem; }
@media print {
  /* On paper the buttons go; an answer field is a line to write on (or the answer typed). */
  .actions { display: none; }
  .part input[type='text'] { border: 0; border-bottom: 1px solid var(--quatlab-fg); border-radius: 0; background: transparent; }
}
button.primary { background: var(--quatlab-accent); color: var(--quatlab-bg); border-color: var(--quatlab-accent); font-weight: 600; }
button:disabled { opacity: 0.55; cursor: default; }
.feedback:empty { display: none; }
.feedback { margin: 0; padding: 0.5rem 0.75rem; border-radius: 6px; background: var(--quatlab-panel); border-left: 4px solid var(--quatlab-border); }
.feedback.right { border-left-color: #2e9e4f; }
.feedback.wrong { border-left-color: var(--quatlab-error); }
.feedback ul { margin: 0.35rem 0 0; padding-left: 1.2rem; }
.feedback .remarks { color: var(--quatlab-muted); }
.hints:empty { display: none; }
.hints { margin: 0; padding-left: 1.3rem; color: var(--quatlab-fg); }
.hints li { margin: 0.15rem 0; }
.solution h4 { margin: 0.2rem 0 0.4rem; font-size: 0.98rem; }
.steps { list-style: none; counter-reset: step; margin: 0; padding: 0; display: grid; grid-template-columns: minmax(0, 1fr); gap: 0.45rem; }
.steps li {
  counter-increment: step;
  min-width: 0;
  border: 1px solid var(--quatlab-border);
  border-left: 4px solid var(--quatlab-border);
  border-radius: 8px;
  padding: 0.35rem 0.7rem 0.45rem;
}
.steps li.wrong { border-left-color: var(--quatlab-error); background: var(--quatlab-error-bg); }
.steps .step-title, .steps h5 { all: unset; display: block; font-weight: 600; padding: 0.15rem 0; }
.steps .step-title::before, .steps h5::before { content: counter(step) '. '; color: var(--quatlab-muted); }
.steps .wrong-note { margin: 0.2rem 0 0; color: var(--quatlab-error); font-weight: 600; font-size: 0.88rem; }
.formula, .substituted, .result, .tex { overflow-x: auto; overflow-y: hidden; }
.formula .katex-display, .substituted .katex-display, .tex .katex-display { margin: 0.25rem 0; text-align: left; }
.formula .katex-display > .katex, .substituted .katex-display > .katex, .tex .katex-display > .katex { text-align: left; }
.formula { color: var(--quatlab-muted); }
.note { margin: 0.25rem 0 0; color: var(--quatlab-muted); font-size: 0.88rem; }
/* Copy link / Copy embed code: a footer, quieter than Check and the other actions. */
.exercise > .share { justify-content: flex-end; border-top: 1px solid var(--quatlab-border); padding-top: 0.5rem; font-size: 0.85rem; }
.exercise > .share button { background: transparent; color: var(--quatlab-muted); padding: 0.15rem 0.5rem; }
.exercise > .share button:hover { color: var(--quatlab-fg); }
@container (max-width: 420px) {
  .exercise { padding: 0.6rem; }
  .actions button { flex: 1 1 auto; }
}
`;

/** The element's sheet, made once per page. */
export const exerciseCss = constructedSheet(css);
