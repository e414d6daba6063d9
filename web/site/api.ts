// The demo page: a few results of the core API, recomputed on every input.
import { QuatError, Quaternion, buildInfo, deriveRotation, init, traceSlerp, type RotationStep, type Vec3, type Wxyz } from '../src/index.js';

const $ = <T extends Element>(selector: string) => document.querySelector(selector) as T;
const fmt = (n: number) => String(Number(n.toPrecision(6)));
const vec = (v: readonly number[]) => `(${v.map(fmt).join(', ')})`;
const q = (w: Wxyz) => Quaternion.fromWXYZ(w.w, w.x, w.y, w.z).toString(6);

function numbers(name: string, text: string, count: number): number[] {
  const parts = text.trim().split(/[\s,]+/);
  const values = parts.map(Number);
  if (parts.length !== count || values.some((v) => !Number.isFinite(v))) {
    throw new QuatError('PARSE', `${name} needs ${count} numbers separated by spaces, got "${text}"`);
  }
  return values;
}

function angle(text: string): { angle: number; unit: 'deg' | 'rad' } {
  const m = /^\s*(-?[\d.]+(?:e-?\d+)?)\s*(deg|°|rad)?\s*$/i.exec(text);
  if (!m) throw new QuatError('PARSE', `angle must be a number with an optional unit (90deg, 1.57rad), got "${text}"`);
  return { angle: Number(m[1]), unit: m[2] === undefined || m[2] === 'rad' ? 'rad' : 'deg' };
}

function list(target: HTMLElement, entries: [string, string][]) {
  target.replaceChildren(
    ...entries.flatMap(([k, v]) => {
      const dt = document.createElement('dt');
      const dd = document.createElement('dd');
      dt.textContent = k;
      dd.textContent = v;
      return [dt, dd];
    }),
  );
}

function describeStep(s: RotationStep): string {
  switch (s.id) {
    case 'axis': return `n = axis/‖axis‖ = ${vec(s.given)}/${fmt(s.length)} = ${vec(s.unit)}`;
    case 'half-angle': return `θ/2 = ${fmt(s.half)} rad; cos θ/2 = ${fmt(s.cos)}, sin θ/2 = ${fmt(s.sin)}`;
    case 'q': return `q = ${q(s.q)}  (‖q‖ = ${fmt(s.norm)}${s.unit ? ', unit' : ', not unit'})`;
    case 'p': return `p = (0, v) = ${q(s.p)}`;
    case 'conjugate': return `q* = ${q(s.conjugate)}`;
    case 'norm-squared': return `‖q‖² = ${s.squares.map(fmt).join(' + ')} = ${fmt(s.normSquared)}`;
    case 'inverse': return `q⁻¹ = q*/‖q‖² = ${q(s.inverse)}`;
    case 'qp':
    case 'qpq-inverse':
      return `${s.id === 'qp' ? 'q p' : '(q p) q⁻¹'}: ss′ = ${fmt(s.scalarProduct)}, v·v′ = ${fmt(s.dot)}, v×v′ = ${vec(s.cross)}, sv′ = ${vec(s.leftScalarRightVector)}, s′v = ${vec(s.rightScalarLeftVector)} → ${q(s.product)}`;
    case 'result': return `r = (${fmt(s.real)}, ${vec(s.vector)}); length ${fmt(s.lengthBefore)} → ${fmt(s.lengthAfter)}`;
    case 'matrix-check': return `M v = ${vec(s.vector)} (largest difference ${s.maxDifference.toExponential(1)})`;
    case 'split': return `v∥ = ${vec(s.parallel)}, v⊥ = ${vec(s.perpendicular)} about n = ${vec(s.axis)}`;
    case 'left-half':
    case 'right-half':
      return `${s.id === 'left-half' ? 'q p' : '(q p) q⁻¹'} = ${q(s.parallel)} (from v∥) + ${q(s.perpendicular)} (from v⊥) = ${q(s.product)}`;
    case 'qpq-conjugate': return `q p q* = ${vec(s.vector)}: scaled by ‖q‖² = ${fmt(s.scale)}`;
  }
}

function rotation() {
  const form = $<HTMLFormElement>('#rotation');
  const data = new FormData(form);
  try {
    const axis = numbers('axis', String(data.get('axis')), 3) as unknown as Vec3;
    const v = numbers('vector', String(data.get('vector')), 3) as unknown as Vec3;
    const a = angle(String(data.get('angle')));
    const d = deriveRotation({ axis, ...a }, v);
    const quat = Quaternion.fromWXYZ(d.q.w, d.q.x, d.q.y, d.q.z);
    list($('#rotation-results'), [
      ['q', quat.toString(6)],
      ['r = q p q⁻¹', vec(d.result)],
      ['axis, angle back', `${vec(quat.toAxisAngle().axis)}, ${fmt(quat.toAxisAngle().angle)} rad`],
      ['Euler XYZ (intrinsic)', vec(quat.toEuler('XYZ'))],
    ]);
    const steps = $<HTMLOListElement>('#steps');
    steps.replaceChildren(
      ...d.steps.map((s) => {
        const li = document.createElement('li');
        li.dataset.step = s.id;
        const code = document.createElement('code');
        code.textContent = s.id;
        li.append(code, ' ', describeStep(s));
        return li;
      }),
    );
    $('#rotation-error').textContent = '';
  } catch (e) {
    $('#rotation-error').textContent = e instanceof Error ? e.message : String(e);
  }
}

function slerpDemo() {
  const data = new FormData($<HTMLFormElement>('#slerp'));
  try {
    const [aw, ax, ay, az] = numbers('q₁', String(data.get('from')), 4);
    const [bw, bx, by, bz] = numbers('q₂', String(data.get('to')), 4);
    const t = traceSlerp(Quaternion.fromWXYZ(aw, ax, ay, az), Quaternion.fromWXYZ(bw, bx, by, bz), Number(data.get('u')), {
      shortest: data.get('long') === null,
    });
    list($('#slerp-results'), [
      ['u', fmt(t.u)],
      ['q₁·q₂', `${fmt(t.dot)}${t.negated ? ' < 0: q₂ negated for the short way' : ''}`],
      ['ω = arccos(q₁·q₂)', `${fmt(t.omega)} rad`],
      ['weights', `${fmt(t.weightFrom)}, ${fmt(t.weightTo)}`],
      ['method', t.method + (t.normalized ? ' (inputs normalized)' : '')],
      ['slerp', q(t.result)],
    ]);
    $('#slerp-error').textContent = '';
  } catch (e) {
    $('#slerp-error').textContent = e instanceof Error ? e.message : String(e);
  }
}

await init();
$('#build').textContent = `Core loaded (${buildInfo().simd ? 'SIMD' : 'scalar'} WebAssembly build).`;
$('#rotation').addEventListener('input', rotation);
$('#slerp').addEventListener('input', slerpDemo);
rotation();
slerpDemo();
