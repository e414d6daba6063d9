// Styles of <quatlab-hypersphere> (the theme's custom properties come from shared/theme.ts).
import { constructedSheet } from '../shared/sheet.js';
import { bodyColorsCss } from '../shared/theme.js';

const css = `
${bodyColorsCss('antipode-color')}
.layout { display: grid; gap: 0.6rem; padding: 0.9rem; grid-template-columns: minmax(0, 1fr); }
.controls { display: flex; align-items: center; gap: 0.6rem; flex-wrap: wrap; }
.play { min-width: 6.2rem; font-weight: 600; }
.play[aria-pressed='true'] { background: var(--quatlab-accent); color: var(--quatlab-bg); border-color: var(--quatlab-accent); }
.t-label { font-family: 'KaTeX_Math', 'Times New Roman', serif; font-style: italic; font-size: 1.1rem; }
input[type='range'] { flex: 1 1 10rem; min-width: 8rem; accent-color: var(--quatlab-accent); }
.t-value { font-variant-numeric: tabular-nums; min-width: 3.6rem; color: var(--quatlab-fg); }
.controls > .share { margin-left: auto; font-size: 0.85rem; }
.controls > .share button { background: transparent; color: var(--quatlab-muted); padding: 0.15rem 0.5rem; }
.readout { margin: 0; font-variant-numeric: tabular-nums; color: var(--quatlab-fg); }
.caption { margin: 0; color: var(--quatlab-muted); font-size: 0.9rem; }
.note { margin: 0; color: var(--quatlab-muted); font-size: 0.9rem; }
.note:empty { display: none; }
.view { margin: 0; min-width: 0; }
.canvases { display: grid; gap: 0.5rem; grid-template-columns: minmax(0, 3fr) minmax(0, 2fr); }
.canvases[data-body='off'] { grid-template-columns: minmax(0, 1fr); }
.canvases[data-body='off'] .body-view { display: none; }
.canvases canvas { aspect-ratio: 4 / 3; }
/* A phone: each view the full width, the S³ view square (more room above and below the sphere; the camera nearer: hypersphere-element.ts PHONE). */
@container (max-width: 480px) {
  .canvases { grid-template-columns: minmax(0, 1fr); }
  .canvases canvas.s3 { aspect-ratio: 1 / 1; }
}
.swatch { height: 0.55rem; }
.swatch.short { background: var(--quatlab-arc-color); height: 0.3rem; }
.swatch.long { height: 0.3rem; background: repeating-linear-gradient(90deg, var(--quatlab-arc-color) 0 3px, transparent 3px 5px); }
.swatch.x { background: var(--quatlab-x-color); }
.swatch.y { background: var(--quatlab-y-color); }
.swatch.z { background: var(--quatlab-z-color); }
.swatch.sphere { background: var(--quatlab-axis-color); height: 0.2rem; }
.swatch.antipode { background: var(--quatlab-antipode-color); }
.swatch.current { background: var(--quatlab-r-color); }
.swatch.ends { background: var(--quatlab-v-color); }
.hint { margin: 0.2rem 0 0; }
`;

/** The element's sheet, made once per page. */
export const hypersphereCss = constructedSheet(css);
