// Derivations as list items: for each step of the core's trace of r = q p q⁻¹, the formula,
// the formula with the numbers put in, and the result; and the one <li> builder of every
// step list (the rotation element's derivation, the exercise's worked solutions).
import { type HamiltonTerms, type RotationDerivation, type RotationStep, type RotationStepId, toDegrees } from '../../index.js';
import { halfAngleContent } from './half-angle-steps.js';
import { MATRIX_COLUMNS } from './matrix-columns.js';
import { type StepContent, quatRows, rows } from './step-content.js';
import { type Numbers, degreesTex, significantText } from '../../core/format.js';
import { tex, unitUpToRounding } from './tex.js';

// The step lists' importers take StepContent from here, as before it moved.
export type { StepContent } from './step-content.js';

const V = '\\mathbf v';

/** The step with this id (every derivation has the steps from `q` on). */
function find<I extends RotationStepId>(d: RotationDerivation, id: I): Extract<RotationStep, { id: I }> {
  return d.steps.find((s) => s.id === id) as Extract<RotationStep, { id: I }>;
}

/** A Hamilton product expanded into its terms; `note` says which factor is (s, v). */
export function productContent(t: HamiltonTerms, n: Numbers, left: string, right: string, note: string): Omit<StepContent, 'id' | 'title'> {
  const dot = n.num(t.dot);
  // s s′ − (v·v′): a negative dot product gets parentheses, not "− −".
  const scalar = `${n.num(t.scalarProduct)} - ${dot.startsWith('-') ? `(${dot})` : dot}`;
  // One term per row, so that each row fits a narrow column.
  return {
    formula: `${left}\\,${right} = \\left(s s' - ${V}\\cdot${V}',\\ ${V}\\times${V}' + s${V}' + s'${V}\\right)`,
    substituted:
      `\\begin{aligned} s s' - ${V}\\cdot${V}' &= ${scalar} = ${n.num(t.product.w)}\\\\ ` +
      `${V}\\times${V}' &= ${n.vec(t.cross)}\\\\ ` +
      `s${V}' &= ${n.vec(t.leftScalarRightVector)}\\\\ ` +
      `s'${V} &= ${n.vec(t.rightScalarLeftVector)}\\\\ ` +
      `${V}\\times${V}' + s${V}' + s'${V} &= ${n.vec([t.product.x, t.product.y, t.product.z])} \\end{aligned}`,
    result: `${left}\\,${right} = ${n.quat(t.product)}`,
    note,
  };
}

/** What q p's real part is, −(vector part of q)·v, with the numbers: q p is not a pure quaternion. */
function qpReal(qp: HamiltonTerms, d: RotationDerivation, n: Numbers): string {
  const real = n.numText(qp.product.w);
  const factor = (x: number) => (x < 0 ? `(${n.numText(x)})` : n.numText(x));
  const vec = (v: readonly number[]) => n.vecText(v);
  const axis = d.steps.find((s) => s.id === 'axis');
  const half = d.steps.find((s) => s.id === 'half-angle');
  const q = find(d, 'q');
  const value =
    axis && half
      ? `−sin(θ/2) n·v = −${factor(half.sin)} · ${factor(axis.unit.reduce((sum, c, i) => sum + c * d.vector[i], 0))} = ${real}`
      : `−(x, y, z)·v = −${vec([qp.left.x, qp.left.y, qp.left.z])}·${vec(d.vector)} = ${real}`;
  const angle = axis ? '' : ` (with q = ${q.unit ? '' : '‖q‖ '}(cos θ/2, sin θ/2 · n), −${q.unit ? '' : '‖q‖ '}sin(θ/2) n·v)`;
  return real === '0'
    ? `Its real part, ${value}${angle}, is 0 here; in general q p is not a pure quaternion, and only the second product brings its real part back to 0.`
    : `q p is not a pure quaternion: its real part is ${value}${angle}. Only the second product brings it back to 0.`;
}

/** The content of one step, from the core's values (`d` gives the other steps' values). */
export function stepContent(step: RotationStep, d: RotationDerivation, n: Numbers): StepContent {
  switch (step.id) {
    case 'axis':
      return {
        id: step.id,
        title: 'Normalize the axis',
        formula: `\\hat n = \\frac{\\mathbf a}{\\lVert \\mathbf a \\rVert}`,
        substituted: `\\hat n = \\frac{${n.vec(step.given)}}{${n.num(step.length)}}`,
        result: `\\hat n = ${n.vec(step.unit)}`,
        note: 'q = (cos θ/2, sin θ/2 · n) needs a unit axis.',
      };
    case 'half-angle':
      return {
        id: step.id,
        title: 'Half the angle',
        formula: `\\tfrac{\\theta}{2},\\quad \\cos\\tfrac{\\theta}{2},\\quad \\sin\\tfrac{\\theta}{2}`,
        substituted: `\\tfrac{\\theta}{2} = \\tfrac{${degreesTex(toDegrees(step.angle))}^\\circ}{2} = ${n.num(step.half)}\\ \\text{rad}`,
        result: `\\cos\\tfrac{\\theta}{2} = ${n.num(step.cos)},\\quad \\sin\\tfrac{\\theta}{2} = ${n.num(step.sin)}`,
        note:
          'q appears twice in q p q⁻¹: q and q⁻¹ each turn the part of v perpendicular to n by θ/2, θ in all. ' +
          'The part along n is not turned: q p gives it a real part, and q⁻¹ takes that away again. ' +
          'The trigonometry takes radians.',
      };
    case 'q': {
      // A typed q that is not unit is no (cos θ/2, sin θ/2 · n); it is ‖q‖ times one, used as typed.
      const scaled = !step.unit && !unitUpToRounding(step.norm);
      return {
        id: step.id,
        title: 'The rotation quaternion',
        formula: `q = ${scaled ? '\\lVert q \\rVert\\,' : ''}\\left(\\cos\\tfrac{\\theta}{2},\\ \\sin\\tfrac{\\theta}{2}\\,\\hat n\\right)`,
        substituted: rows(...quatRows('q', step.q, n)),
        result: `\\lVert q \\rVert = ${n.num(step.norm)}`,
        note: step.unit
          ? 'A unit quaternion.'
          : scaled
            ? `Not a unit quaternion, so not (cos θ/2, sin θ/2 · n) itself but ‖q‖ = ${n.numText(step.norm)} times it. It is used as typed, ` +
              'not normalized: q p q⁻¹ divides by ‖q‖², so it rotates as q/‖q‖ does, without scaling.'
            : `Unit up to the rounding of the digits given (‖q‖ = ${significantText(step.norm, 8)}); q p q⁻¹ divides by ‖q‖², so the rotation is exact anyway.`,
      };
    }
    case 'p':
      return {
        id: step.id,
        title: 'The vector as a pure quaternion',
        formula: `p = (0,\\ ${V})`,
        substituted: `p = \\left(0,\\ ${n.vec([step.p.x, step.p.y, step.p.z])}\\right)`,
        result: `p = ${n.quat(step.p)}`,
      };
    case 'conjugate':
      return {
        id: step.id,
        title: 'The conjugate',
        formula: `q^* = (s,\\ -${V})`,
        substituted: `q^* = \\left(${n.num(step.conjugate.w)},\\ ${n.vec([step.conjugate.x, step.conjugate.y, step.conjugate.z])}\\right)`,
        result: `q^* = ${n.quat(step.conjugate)}`,
      };
    case 'norm-squared':
      return {
        id: step.id,
        title: 'The squared norm',
        formula: `\\lVert q \\rVert^2 = q\\,q^* = s^2 + x^2 + y^2 + z^2`,
        substituted: `\\lVert q \\rVert^2 = ${step.squares.map((s) => n.num(s)).join(' + ')}`,
        result: `\\lVert q \\rVert^2 = ${n.num(step.normSquared)},\\quad \\lVert q \\rVert = ${n.num(step.norm)}`,
        note: 'q q* is the squared norm ‖q‖², not the norm; some texts call it the magnitude.',
      };
    case 'inverse':
      return {
        id: step.id,
        title: 'The inverse',
        formula: `q^{-1} = \\frac{q^*}{\\lVert q \\rVert^2}`,
        substituted: `q^{-1} = \\frac{${n.quat(find(d, 'conjugate').conjugate)}}{${n.num(find(d, 'norm-squared').normSquared)}}`,
        result: `q^{-1} = ${n.quat(step.inverse)}`,
      };
    case 'qp':
      return { id: step.id, title: 'First product: q p', ...productContent(step, n, 'q', 'p', `Here (s, v) is q and (s′, v′) is p. ${qpReal(step, d, n)}`) };
    case 'qpq-inverse':
      return { id: step.id, title: 'Second product: (q p) q⁻¹', ...productContent(step, n, '(q\\,p)', 'q^{-1}', 'Here (s, v) is q p and (s′, v′) is q⁻¹.') };
    case 'result':
      return {
        id: step.id,
        title: 'The rotated vector',
        formula: `r = q\\,p\\,q^{-1} = (0,\\ ${V}')`,
        substituted: `r = \\left(${Math.abs(step.real) < 10 ** -n.precision / 2 ? n.small(step.real) : n.num(step.real)},\\ ${n.vec(step.vector)}\\right)`,
        result: `${V}' = ${n.vec(step.vector)},\\quad \\lVert ${V}' \\rVert = ${n.num(step.lengthAfter)} = \\lVert ${V} \\rVert`,
        note:
          step.real === 0
            ? 'The real part is exactly 0.'
            : 'The real part is 0 up to rounding; the length is unchanged: q p q⁻¹ never scales.',
      };
    case 'matrix-check':
      return {
        id: step.id,
        title: 'Check with the rotation matrix',
        formula: `M(q) \\begin{pmatrix}${V}\\\\ 0\\end{pmatrix}`,
        substituted: `${n.matrix(step.matrix)}${n.column([...d.vector, 0])}`,
        result: `M\\,${V} = ${n.vec(step.vector)},\\quad M = \\big(q\\,\\hat x\\, q^{-1}\\ \\big|\\ q\\,\\hat y\\, q^{-1}\\ \\big|\\ q\\,\\hat z\\, q^{-1}\\big)`,
        note:
          `It agrees with q p q⁻¹ ${step.maxDifference === 0 ? 'exactly' : '(up to rounding)'}. ${MATRIX_COLUMNS} ` +
          'Select this step to see the three columns in the view.',
      };
    case 'split':
    case 'left-half':
    case 'right-half':
      return halfAngleContent(step, n, find(d, 'split'));
    case 'qpq-conjugate':
      return {
        id: step.id,
        title: 'Compare: q p q* (the conjugate instead of the inverse)',
        formula: `q\\,p\\,q^* = \\lVert q \\rVert^2\\, q\\,p\\,q^{-1}`,
        substituted: `q\\,p\\,q^* = ${n.num(step.scale)}\\cdot r`,
        result: `q\\,p\\,q^* = \\left(${n.num(step.product.w)},\\ ${n.vec(step.vector)}\\right)`,
        note:
          Math.abs(step.scale - 1) < 1e-12
            ? 'For a unit q the two agree.'
            : `It scales the vector by ‖q‖² = ${n.numText(step.scale)}: only q p q⁻¹ is a pure rotation.`,
      };
  }
}

/**
 * How a step's title is shown: a button where steps are selected (the rotation element's
 * view follows the selected step), a heading where they are only read (worked solutions).
 */
export type StepTitle = 'button' | 'heading';

/** Renders the steps as list items with `data-step` ids (text only through KaTeX or textContent). */
export function renderSteps(derivation: RotationDerivation, n: Numbers, include: (id: RotationStepId) => boolean, title: StepTitle = 'button'): HTMLLIElement[] {
  return derivation.steps.filter((s) => include(s.id)).map((s) => renderStep(stepContent(s, derivation, n), title));
}

/** One step as a list item: a title button (selects it), formula, substitution, result, note. */
export function renderStep(c: StepContent, title: StepTitle = 'button'): HTMLLIElement {
  return stepItem(c.id, c.title, title, [['formula', c.formula, true], ['substituted', c.substituted, true], ['result', c.result, false]], c.note);
}

/** A list item `data-step="id"` `part="step"`: the title, each block of TeX (class, TeX, display), a note. */
export function stepItem(id: string, heading: string, title: StepTitle, blocks: readonly (readonly [string, string, boolean])[], note?: string): HTMLLIElement {
  const li = document.createElement('li');
  li.dataset.step = id;
  li.setAttribute('part', 'step');
  const t = document.createElement(title === 'button' ? 'button' : 'h5');
  if (t instanceof HTMLButtonElement) {
    t.type = 'button';
    t.className = 'step-title';
    t.setAttribute('aria-pressed', 'false');
  }
  t.textContent = heading;
  li.append(t);
  for (const [cls, source, display] of blocks) {
    const div = document.createElement('div');
    div.className = cls;
    div.innerHTML = tex(source, display);
    li.append(div);
  }
  if (note) {
    const p = document.createElement('p');
    p.className = 'note';
    p.textContent = note;
    li.append(p);
  }

  return li;
}
