// Styles of <quatlab-exercise-set> (colours come from the shared theme; each exercise keeps its own).
import { constructedSheet } from '../shared/sheet.js';

const css = `
.set { padding: 0.9rem 1rem; display: grid; gap: 0.6rem; min-width: 0; }
header { display: flex; flex-wrap: wrap; align-items: baseline; justify-content: space-between; gap: 0.25rem 1rem; }
h3 { margin: 0; font-size: 1.05rem; }
.position, .score { margin: 0; color: var(--quatlab-muted); font-size: 0.9rem; }
.score { font-weight: 600; color: var(--quatlab-fg); }
.progress { display: flex; align-items: center; gap: 0.6rem; font-size: 0.85rem; color: var(--quatlab-muted); }
.bar { flex: 1 1 auto; height: 0.5rem; border-radius: 999px; background: var(--quatlab-panel); border: 1px solid var(--quatlab-border); overflow: hidden; }
.bar > span { display: block; height: 100%; width: 0; background: var(--quatlab-accent); transition: width 0.2s; }
@media (prefers-reduced-motion: reduce) { .bar > span { transition: none; } }
.exercises > quatlab-exercise { display: block; border: 1px solid var(--quatlab-border); border-radius: 8px; }
@media screen { .exercises > quatlab-exercise:not([data-current]), .set[data-view='summary'] .exercises { display: none; } }
.nav { display: flex; flex-wrap: wrap; gap: 0.4rem; justify-content: space-between; }
.nav .finish, .summary .retry { background: var(--quatlab-accent); color: var(--quatlab-bg); border-color: var(--quatlab-accent); font-weight: 600; }
.set[data-view='summary'] .nav { display: none; }
button:disabled { opacity: 0.55; cursor: default; }
.summary h4 { margin: 0 0 0.3rem; font-size: 1rem; }
.summary h4:focus { outline: none; }
.verdict { margin: 0 0 0.5rem; padding: 0.5rem 0.75rem; border-radius: 6px; background: var(--quatlab-panel); border-left: 4px solid var(--quatlab-border); }
.verdict.passed { border-left-color: #2e9e4f; }
.verdict.not-passed { border-left-color: var(--quatlab-error); }
.results { margin: 0 0 0.6rem; padding-left: 1.4rem; display: grid; gap: 0.4rem; }
.results > li.wrong::marker { color: var(--quatlab-error); }
.result-line { margin: 0; overflow-wrap: anywhere; }
.what-went-wrong { margin: 0.2rem 0 0; padding-left: 1.1rem; color: var(--quatlab-fg); font-size: 0.92rem; }
.summary-actions { display: flex; flex-wrap: wrap; gap: 0.4rem; }
.set > .share { justify-content: flex-end; border-top: 1px solid var(--quatlab-border); padding-top: 0.5rem; font-size: 0.85rem; }
.set > .share button { background: transparent; color: var(--quatlab-muted); padding: 0.15rem 0.5rem; }
.set > .share button:hover { color: var(--quatlab-fg); }
@media print {
  /* On paper every exercise is printed, one after the other; the bar and the buttons go. */
  .progress, .nav { display: none; }
  .exercises { display: grid; gap: 0.6rem; }
  .exercises > quatlab-exercise { break-inside: avoid; }
}
@container (max-width: 420px) {
  .set { padding: 0.6rem; }
  .nav button { flex: 1 1 auto; }
}
`;

/** The element's sheet, made once per page. */
export const exerciseSetCss = constructedSheet(css);
