// The words of the exercises: prompts, part names, the explanation of each mistake and
// remark, worded from what holds for the problem and the student's answer.
import { ownFields } from './args.js';
import { EULER_MESSAGES } from './exercise-euler.js';
import { givenTex } from './exercise-format.js';
import { TYPE_WORDS } from './exercise-type-words.js';
import type { AnswerWords, ExerciseWords } from '../exercise-types/words.js';
import { decimalText, numberText, quaternionText, roundedText, signText, vectorText } from './format.js';
import { type CoreExercise, type CorePart, type Diagnosis, type Exercise, type ExercisePart, type ExerciseType, EXERCISE_TYPES, type MistakeCode, type Reading, type RemarkCode, invalid, isType } from './exercise-types.js';


/**
 * The words of a part's diagnoses: where several mistakes fit, the first message adds the
 * others' words (no codes: the codes are in `code`); two that give the same answer in this
 * type are said once ({@link explainPart}).
 */
export function described(r: CorePart, exercise: CoreExercise): Diagnosis[] {
  const groups = explainPart(exercise, r);
  const out = r.diagnoses.map((d) => ({ ...d, message: groups.find((g) => g.codes.includes(d.code))?.message ?? explain(d.code, exercise) }));
  if (groups.length > 1 && out.length) {
    const others = groups.slice(1).map((g) => g.message);
    out[0] = { ...out[0], message: `${groups[0].message} This answer also fits ${others.length === 1 ? 'another explanation' : `${others.length} other explanations`}: ${others.join(' ')}` };
  }
  return out;
}

/** One explanation of a wrong part: the mistakes it covers, in words. */
export interface PartExplanation {
  codes: MistakeCode[];
  message: string;
}

/**
 * The explanations of a part's diagnoses, in their order, each said once: two mistakes
 * that give the same answer here share one explanation (its `codes` name both).
 */
export function explainPart(exercise: ExerciseWords, part: { part: string; diagnoses: readonly { code: MistakeCode; form?: string }[]; parsed?: readonly number[] }): PartExplanation[] {
  const codes = part.diagnoses.map((d) => d.code);
  const pairs = (isType(exercise.type) && TYPE_WORDS[exercise.type].sameAnswer) || [];
  const used = new Set<number>();
  const out: PartExplanation[] = [];
  codes.forEach((code, k) => {
    if (used.has(k)) return;
    const pair = pairs.find(([a, b]) => a === code && codes.includes(b, k + 1));
    const answer = { part: part.part, parsed: part.parsed, form: part.diagnoses[k].form };
    if (pair) {
      const second = codes.indexOf(pair[1], k + 1);
      used.add(second);
      const words = pair[2];
      const message = typeof words === 'function' ? words({ ...answer, form: part.diagnoses[second].form }) : (words ?? explain(code, exercise, answer));
      out.push({ codes: [code, pair[1]], message });
    } else {
      out.push({ codes: [code], message: explain(code, exercise, answer) });
    }
  });
  return out;
}

/** The words of a remark on a part (`part`), with every remark code of that part (`all`). */
export function remarkMessage(r: { code: RemarkCode; parts?: string[]; reading?: Reading }, data: CoreExercise, parsed: readonly number[], part = '', all: readonly RemarkCode[] = []): string {
  switch (r.code) {
    case 'negated':
      if (part === 'qp') {
        return all.includes('normalized')
          ? 'The sign too: −q/‖q‖ is the same rotation as q/‖q‖ (the signs cancel in q p q⁻¹), so that is right as well.'
          : 'Your q p is (−q) p: −q is the same rotation as q (a turn by θ ± 360°, as −90° for 270°, gives −q), and the signs cancel in (−q) p (−q)⁻¹, so it is right too. For v′, multiply on the right by (−q)⁻¹ = −q⁻¹.';
      }
      return 'The same rotation: q and −q are the two quaternions of every rotation, so −q is right too.';
    case 'normalized':
      return 'Your q p is (q/‖q‖) p: q/‖q‖ is the same rotation as q, since ‖q‖ cancels in q p q⁻¹, so it is right too. For v′, multiply on the right by (q/‖q‖)⁻¹ = q*/‖q‖.';
    case 'read-back':
      return r.reading ? readBackMessage(r.reading, part, data.type) : '';
    case 'equal-arcs':
      return 'q₁·q₂ = 0: the arcs to q₂ and to −q₂ are equally short (90° on the sphere each), so both are right.';
    case 'follow-through': {
      const names = (r.parts ?? []).map((id) => partWords(data.type, id).name).join(' and ');
      return `Right for your own answer for ${names}, so half its credit: fix ${names} and this part follows.`;
    }
    case 'gimbal-lock':
    case 'other-angles':
      return EULER_MESSAGES[r.code];
    case 'outside-range': {
      // The angle as written, and the one from 0° to 180° asked (the core's solution).
      const [radians, written, unit] = parsed;
      const degrees = unit === 1 ? written : (radians * 180) / Math.PI;
      const theta = data.parts.find((p) => p.id === 'angle')?.solution[1] ?? 0;
      // The same angle about the same axis (420° for 60°), or minus it about −n (300° about
      // −n for 60° about n): then the axis written is −n.
      const turns = (degrees - theta) / 360;
      const flip = Math.abs(turns - Math.round(turns)) > 1e-3;
      const d = (x: number) => `${roundedText(x, 2)}°`;
      return flip
        ? `The same rotation: ${d(degrees)} about −n is ${d(theta)} about n. The question asks for an angle from 0° to 180°: write ${d(theta)} about n.`
        : `The same rotation: ${d(degrees)} about n is ${d(theta)} about n. The question asks for an angle from 0° to 180°: write ${d(theta)}.`;
    }
  }
}

/** A unit axis in words: x, −z for the coordinate axes, else its components (exact where nice). */
function axisWords(axis: readonly number[]): string {
  const k = axis.findIndex((c) => Math.abs(Math.abs(c) - 1) < 1e-9);
  if (k >= 0 && axis.every((c, j) => j === k || Math.abs(c) < 1e-9)) return `${signText(axis[k])}${'xyz'[k]}`;
  return vectorText(axis.map((c) => Math.round(c * 1e9) / 1e9));
}

/** Degrees as a student reads them: whole where they are, else two decimals. */
function degreesWords(x: number): string {
  return `${roundedText(Math.abs(x - Math.round(x)) < 1e-6 ? Math.round(x) : x, 2)}°`;
}

/** What a wrong rotation answer is, from the core's reading. */
function readBackMessage(reading: Reading, part: string, type: ExerciseType): string {
  const { parts, quaternion } = TYPE_WORDS[type];
  const yours = (parts && Object.hasOwn(parts, part) ? parts[part].yours : undefined) ?? (quaternion ?? QUATERNION_PART).yours;
  switch (reading.kind) {
    case 'rotation': {
      const turn = reading.angle < 1e-6 ? 'no turn at all (the identity)' : `the rotation by ${degreesWords(reading.angle)} about ${axisWords(reading.axis)}`;
      if (Math.abs(reading.norm - 1) > 0.005) return `${yours} has norm ${decimalText(reading.norm)}, so it is no rotation quaternion; divided by its norm it is ${turn}.`;
      return `${yours} is ${turn}.`;
    }
    case 'not-rotation':
      return {
        'columns-not-unit': `${yours} is not a rotation: its columns are not unit vectors (a rotation's columns are the turned x, y, z axes, each of length 1).`,
        'columns-not-perpendicular': `${yours} is not a rotation: its columns are not perpendicular to each other (a rotation's columns are the turned x, y, z axes).`,
        reflection: `${yours} is not a rotation: its determinant is −1, so it mirrors as well as turns.`,
      }[reading.reason];
    case 'turned':
      return `${yours} is v turned by ${degreesWords(reading.angle)} about the axis ${axisWords(reading.axis)}.`;
    case 'axis-angle':
      return `Your angle and axis are the turn whose unit quaternion is ${quaternionText(reading.quaternion, decimalText)} (cos θ/2 + sin θ/2 · n, taken with w ≥ 0): compare it with q/‖q‖, or with −q/‖q‖ (the same rotation).`;
    case 'off-axis':
      return `${yours} is not v turned about the axis ${axisWords(reading.axis)}: its component along the axis is ${decimalText(reading.along)}, where v's is ${decimalText(reading.expected)}, and a turn about the axis keeps that component.`;
  }
}

// ---------------------------------------------------------------------------------------
// Words

/** The active-rotation convention of this project, named where an answer amounts to another one. */
const CONVENTION = 'quatlab uses Hamilton quaternions (ij = k) and active rotations: q = q₁q₂ applies q₂ first, then q₁, and v turns by q v q⁻¹.';

const MESSAGES: Record<MistakeCode, string> = {
  'full-angle': 'Your answer uses the full angle θ where the formula takes θ/2: q = (cos θ/2, sin θ/2 · n). q appears twice in q p q⁻¹: the part of v perpendicular to n turns by θ/2 in q p and by θ/2 again in (q p) q⁻¹ (the part along n is left as it was), so a q built from θ turns by 2θ.',
  'half-angle': 'Your angle is θ/2, not θ: w = cos(θ/2), so the angle is θ = 2·arccos(w) (or 2·atan2(‖v‖, w)). Double it.',
  'degrees-as-radians': 'Your answer put the degrees into sin and cos as if they were radians. sin and cos take radians: convert θ° to θ·π/180 first (and write a unit, 90° or π/2, when you answer an angle: a bare number is read as radians).',
  'unnormalized-axis': 'Your answer uses the axis without dividing it by its length. Divide first: n = a/‖a‖. q = (cos θ/2, sin θ/2 · n) is a rotation by θ only for a unit n.',
  'reversed-order': `Your answer has the factors in the other order: quaternion products do not commute. ${CONVENTION} The other order is what the passive convention (turning the frame, not the vector) gives.`,
  'conjugate-for-inverse': 'Your answer uses the conjugate q* where the inverse q⁻¹ = q*/‖q‖² belongs. They differ unless ‖q‖ = 1: q p q* scales the vector by ‖q‖².',
  'component-order': 'Your list has the right numbers in the wrong order: read with w at the other end, it is the right answer. Check whether w comes first or last.',
  'cross-sign': "Your answer has the cross product the wrong way round: v′ × v where the product (s s′ − v·v′, v × v′ + s v′ + s′ v) has v × v′. In Hamilton's product that is the product in the other order (it is also the JPL or Shuster product, a left-handed convention where ij = −k).",
  'sin-cos-swapped': 'Your answer has cos and sin swapped: the real part is cos θ/2 and the vector part sin θ/2 · n.',
  'missing-cross': 'Your answer leaves out the cross product v × v′: quaternions do not commute, and that term is what makes q q′ differ from q′ q.',
  'dot-sign': 'Your real part adds v·v′ where it should subtract it: the real part is s s′ − v·v′, because i² = j² = k² = −1.',
  'sign-of-conjugate': 'Your conjugate has the wrong signs: q* = (s, −v) keeps the real part and negates only the vector part.',
  'norm-squared-for-norm': 'Your answer is ‖q‖², the squared norm (s² + x² + y² + z²); the norm ‖q‖ is its square root.',
  'norm-for-norm-squared': 'Your answer divides q* by the norm ‖q‖; the inverse divides by the squared norm: q⁻¹ = q*/‖q‖², because q q* = ‖q‖². (Some textbooks call q q* the magnitude; it is the squared norm.)',
  transpose: 'Your matrix is the transposed matrix (rows and columns exchanged): the matrix of q*, the rotation the other way. That is what the passive convention (turning the frame) gives, or a column-major matrix (three.js, WebGL) read as rows. Row 1 is (1 − 2(y² + z²), 2xy − 2sz, 2xz + 2sy).',
  'lerp-for-slerp': 'Your answer is a straight-line blend (1 − u)q₁ + u q₂ (normalized or not); slerp moves along the arc: q₁ sin((1−u)ω)/sin ω + q₂ sin(uω)/sin ω with ω = arccos(q₁·q₂).',
  'long-way': 'Your answer goes the long way round: q₁·q₂ < 0, so negate q₂ first (−q₂ is the same rotation) and take ω from the new dot product.',
  'swapped-weights': 'Your answer has the weights swapped: q₁ gets sin((1−u)ω)/sin ω and q₂ gets sin(uω)/sin ω, so that u = 0 gives q₁.',
  'opposite-sense': 'Your answer turns the other way: it is the inverse rotation, θ about −n (or −θ about n), whose quaternion is the conjugate q*. Check the sign of the angle.',
  unchanged: 'Your answer is the value you were given, unchanged: the step that transforms it is missing.',
  'missing-inverse': 'Your answer is q p q: the rotation is q p q⁻¹, with the inverse on the right (for a unit q, q⁻¹ = q* = (s, −v)).',
  'componentwise-product': 'Your answer multiplies component by component; the Hamilton product mixes them: q q′ = (s s′ − v·v′, v × v′ + s v′ + s′ v).',
  'degrees-in-weights': 'Your weights put ω into sin in degrees: sin((1−u)ω)/sin ω and sin(uω)/sin ω take ω in radians (ω° · π/180).',
  'unnormalized-quaternion': 'Your angle comes from w of q as given, but q is not a unit quaternion, so w is not cos(θ/2): divide q by ‖q‖ first (or use θ = 2·atan2(‖v‖, w), which does not need it).',
  'added-instead-of-multiplied': 'Your answer adds the rotations; rotations compose by multiplying their quaternions, not by adding them (nor by adding the axis–angle vectors): q = q₁q₂.',
  'norm-without-scalar': 'Your norm leaves out the real part: ‖q‖² = s² + x² + y² + z², with s².',
  'componentwise-reciprocal': 'Your inverse takes the reciprocal of each component; the inverse is q⁻¹ = q*/‖q‖² = (s, −v)/(s² + x² + y² + z²).',
  'not-unit': 'Your quaternion is not a unit quaternion: its norm is not 1, and a rotation quaternion always has norm 1 (cos²(θ/2) + sin²(θ/2) = 1 with a unit axis). Check each number you put in.',
  'length-changed': 'Your vector does not have the length of v: a rotation keeps lengths, so ‖v′‖ must equal ‖v‖. Check the two products, q p and then (q p) q⁻¹, term by term.',
  'intrinsic-for-extrinsic': EULER_MESSAGES['intrinsic-for-extrinsic'],
  'reversed-axis-order': EULER_MESSAGES['reversed-axis-order'],
  'angle-order': EULER_MESSAGES['angle-order'],
  'rounded-too-far': 'Your answer is right but for the rounding: a number is rounded further than the answer allows. Keep three significant figures, or write the exact value (√2/2, 1/3).',
};

const isMistake = (c: unknown): c is MistakeCode => typeof c === 'string' && Object.prototype.hasOwnProperty.call(MESSAGES, c);

/**
 * The explanation of a mistake, in words (for the exercise's type where it matters; with
 * the exercise's own angle where it is given, as for `opposite-sense` in
 * axis-angle-to-quaternion: "the rotation by +90° where −90° was asked"). `answer` (a
 * {@link PartResult}'s `part` and `parsed`) gives the words for that part and the student's
 * own number where they differ: rotate-vector's `qp` step, a bare angle ("60 means 60 rad").
 *
 * @throws QuatError `INVALID_ARGUMENT` for a code that is not a {@link MistakeCode}, or an
 *   exercise that is not an object with one of the {@link EXERCISE_TYPES}.
 */
export function explain(
  code: MistakeCode,
  exercise?: ExerciseWords,
  answer?: AnswerWords,
): string {
  if (!isMistake(code)) throw invalid('the mistake code', 'one of the MistakeCode strings', code);
  if (exercise === undefined) return MESSAGES[code];
  if (typeof exercise !== 'object' || exercise === null) throw invalid('exercise', 'an exercise (or undefined)', exercise);
  // Own properties only: a polluted Object.prototype.type (or .part, .parsed) must not choose the words.
  exercise = ownFields(exercise) as unknown as ExerciseWords;
  if (typeof answer === 'object' && answer !== null) answer = ownFields(answer) as AnswerWords;
  const type: unknown = exercise.type;
  if (!isType(type)) throw invalid('exercise.type', `one of ${EXERCISE_TYPES.join(', ')}`, type);
  const words = TYPE_WORDS[type];
  const special = words.special?.(code, exercise, answer);
  if (special) return special;
  const parsed: unknown = typeof answer === 'object' && answer !== null ? answer.parsed : undefined;
  const part: unknown = typeof answer === 'object' && answer !== null ? answer.part : undefined;
  const form: unknown = typeof answer === 'object' && answer !== null ? answer.form : undefined;
  const formWords = typeof form === 'string' && words.forms && Object.hasOwn(words.forms, `${code} ${form}`) ? words.forms[`${code} ${form}`] : undefined;
  if (formWords) return formWords;
  if (code === 'rounded-too-far') {
    const worst = roundedWords(exercise, part, parsed);
    if (worst) return `${worst} ${MESSAGES[code].replace(/^Your answer is right but for the rounding: a number is rounded further than the answer allows\. /, '')}`;
  }
  return words.mistakes?.[code] ?? MESSAGES[code];
}

/**
 * The student's number that is rounded furthest, and the exact one: "Your 0.7 is √2/2 =
 * 0.7071 rounded too far." (undefined where the part or its solution is not known).
 */
function roundedWords(exercise: ExerciseWords, part: unknown, parsed: unknown): string | undefined {
  const parts: unknown = exercise.parts;
  const found: unknown = Array.isArray(parts) ? parts.find((x) => typeof x === 'object' && x !== null && x.id === part) : undefined;
  const numbers = (v: unknown): v is number[] => Array.isArray(v) && v.every((x) => typeof x === 'number' && Number.isFinite(x));
  const p = typeof found === 'object' && found !== null && numbers((found as { solution?: unknown }).solution) ? (found as { rotation?: unknown; solution: number[] }) : undefined;
  if (!p || !numbers(parsed) || parsed.length !== p.solution.length) return undefined;
  const values = parsed as number[];
  const distance = (s: readonly number[]) => Math.max(...s.map((x, k) => Math.abs(x - values[k])));
  const minus = p.solution.map((x) => -x);
  const exact: readonly number[] = p.rotation && distance(minus) < distance(p.solution) ? minus : p.solution;
  let k = 0;
  exact.forEach((x, j) => {
    if (Math.abs(x - values[j]) > Math.abs(exact[k] - values[k])) k = j;
  });
  const nice = numberText(exact[k]);
  const shown = nice === decimalText(exact[k]) ? nice : `${nice} = ${decimalText(exact[k])}`;
  return `Your answer is right but for the rounding: your ${decimalText(values[k])} is ${shown} rounded too far.`;
}

/** The part of an exercise with one quaternion answer, where its type names it no other way. */
const QUATERNION_PART = { label: 'q', name: 'the quaternion q', yours: 'Your q' };

/** A part's label (TeX) and name (words): its type's words for that part, else for its one quaternion answer. */
function partWords(type: ExerciseType, id: string): { label: string; name: string } {
  const { parts, quaternion } = TYPE_WORDS[type];
  const { label, name } = (parts && Object.hasOwn(parts, id) ? parts[id] : undefined) ?? quaternion ?? QUATERNION_PART;
  return { label, name };
}

export function describePart(data: CoreExercise, id: string, order: string): Pick<ExercisePart, 'label' | 'name' | 'format'> {
  const words = partWords(data.type, id);
  const p = data.parts.find((x) => x.id === id);
  let format = '';
  switch (p?.answer) {
    case 'quaternion':
      format = `w + xi + yj + zk, also factored (1 + 2(i + j), (1 + i)/2), or (s, [x, y, z]), or a list of four in the order ${order === 'xyzw' ? '[x, y, z, w] (w last)' : '[w, x, y, z] (w first)'}`;
      break;
    case 'vector':
    case 'axis':
      format = '(x, y, z), or (x; y; z) with decimal commas';
      break;
    case 'number':
      format = 'a number, e.g. √2 or 3/2';
      break;
    case 'angle':
      format = 'an angle with a unit, e.g. 120° or 2π/3 (no unit: radians)';
      break;
    case 'matrix':
      format = 'three rows, e.g. 1 0 0; 0 1 0; 0 0 1';
      break;
  }
  return { ...words, format };
}

export function promptOf(data: CoreExercise): { text: string; tex: string } {
  return { text: TYPE_WORDS[data.type].prompt(data), tex: data.given.map(givenTex).join(',\\quad ') };
}
