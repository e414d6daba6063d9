// The words of the exercises: prompts, part names, the explanation of each mistake and
// remark, worded from what holds for the problem and the student's answer.
import { ownFields } from './args.js';
import { EULER_MESSAGES } from './exercise-euler.js';
import { decimal, decimalText, givenTex, minus, numberText, piText, quaternionText, rounded, vectorText } from './exercise-format.js';
import { type CoreExercise, type CorePart, type Diagnosis, type Exercise, type ExercisePart, type ExerciseType, EXERCISE_TYPES, type MistakeCode, type Reading, type RemarkCode, invalid, isType } from './exercise-types.js';

/** What {@link explain} may know of an exercise: its type, and where known its givens and parts. */
type ExerciseWords = Pick<Exercise, 'type'> & Partial<Pick<Exercise, 'given'>> & { parts?: readonly { id: string; rotation: boolean; solution: readonly number[] }[] };

/** What {@link explain} may know of the answer: its part, its values as read, the mistake's form. */
type AnswerWords = { part?: string; parsed?: readonly number[]; form?: string };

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
 * Mistakes that give the same answer in a type, said once: [first, second, the words for
 * both, or how to word them from the answer] (no words: the first one's already name the
 * second).
 */
type SameAnswerWords = string | ((second: AnswerWords) => string) | undefined;
const SAME_ANSWER: Partial<Record<ExerciseType, [MistakeCode, MistakeCode, SameAnswerWords][]>> = {
  // q* p q = q⁻¹ p q for a unit q: the opposite-sense words name the passive reading.
  'rotate-vector': [
    ['opposite-sense', 'reversed-order', undefined],
    // For v perpendicular to the axis, p q = q* p.
    [
      'cross-sign',
      'opposite-sense',
      'Here p q and q* p are the same quaternion (v is perpendicular to the axis), so this answer fits either slip: the factors in the other order (keep q on the left: q p), or q taken the other way round, q* for q (check the sign of its i, j, k parts).',
    ],
  ],
  // q₂q₁ and one of the opposite-sense forms are the same rotation here: said from the
  // form that matched (and, for both factors, why: q₂q₁ is a half turn).
  compose: [['reversed-order', 'opposite-sense', composeOrderOrSense]],
};

/** The opposite-sense forms of compose: the quaternion, and the slip in words. */
const COMPOSE_SENSE: Record<string, [string, string]> = {
  inverse: ['(q₁q₂)*', 'the combined rotation turned the other way (its inverse, the conjugate of q₁q₂)'],
  both: ['q₁*q₂*', 'both rotations taken with the opposite angle (each factor conjugated)'],
  q1: ['q₁*q₂', 'q₁ built with the opposite angle (its conjugate), q₂ as asked'],
  q2: ['q₁q₂*', 'q₂ built with the opposite angle (its conjugate), q₁ as asked'],
};

/**
 * compose, where q₂q₁ is also one of the opposite-sense forms: which one, and, where it
 * holds, why (q₂q₁ a half turn: its conjugate is its negative, the same rotation, so
 * q₁*q₂* = (q₂q₁)* = −q₂q₁).
 */
function composeOrderOrSense(second: AnswerWords): string {
  const [product, slip] = COMPOSE_SENSE[second.form ?? ''] ?? ['the inverse of the combined rotation', 'the combined rotation turned the other way'];
  const w = second.parsed?.[0];
  const halfTurn = second.form === 'both' && typeof w === 'number' && Math.abs(w) < 1e-3;
  const why = halfTurn ? ': your q₂q₁ is a half turn (its real part is 0), and the conjugate of a half turn is its negative, the same rotation, so (q₂q₁)* = q₁*q₂* = −q₂q₁' : '';
  return `Here q₂q₁ is the same rotation as ${product}${why}. So this answer fits either slip: the factors in the other order (q = q₁q₂ applies q₂ first, then q₁: the right factor acts first), or ${slip}. Write q₁q₂, with q₂ on the right, and check the sign of each angle (sin θ/2 has the sign of θ).`;
}

/**
 * The explanations of a part's diagnoses, in their order, each said once: two mistakes
 * that give the same answer here share one explanation (its `codes` name both).
 */
export function explainPart(exercise: ExerciseWords, part: { part: string; diagnoses: readonly { code: MistakeCode; form?: string }[]; parsed?: readonly number[] }): PartExplanation[] {
  const codes = part.diagnoses.map((d) => d.code);
  const pairs = SAME_ANSWER[exercise.type] ?? [];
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
      const d = (x: number) => `${minus(rounded(x, 2))}°`;
      return flip
        ? `The same rotation: ${d(degrees)} about −n is ${d(theta)} about n. The question asks for an angle from 0° to 180°: write ${d(theta)} about n.`
        : `The same rotation: ${d(degrees)} about n is ${d(theta)} about n. The question asks for an angle from 0° to 180°: write ${d(theta)}.`;
    }
  }
}

/** A unit axis in words: x, −z for the coordinate axes, else its components (exact where nice). */
function axisWords(axis: readonly number[]): string {
  const k = axis.findIndex((c) => Math.abs(Math.abs(c) - 1) < 1e-9);
  if (k >= 0 && axis.every((c, j) => j === k || Math.abs(c) < 1e-9)) return `${axis[k] < 0 ? '−' : ''}${'xyz'[k]}`;
  return vectorText(axis.map((c) => Math.round(c * 1e9) / 1e9));
}

/** Degrees as a student reads them: whole where they are, else two decimals. */
function degreesWords(x: number): string {
  return `${minus(rounded(Math.abs(x - Math.round(x)) < 1e-6 ? Math.round(x) : x, 2))}°`;
}

/** What a wrong rotation answer is, from the core's reading. */
function readBackMessage(reading: Reading, part: string, type: ExerciseType): string {
  const yours = part === 'matrix' ? 'Your matrix' : part === 'result' ? 'Your v′' : type === 'slerp' ? 'Your quaternion' : 'Your q';
  switch (reading.kind) {
    case 'rotation': {
      const turn = reading.angle < 1e-6 ? 'no turn at all (the identity)' : `the rotation by ${degreesWords(reading.angle)} about ${axisWords(reading.axis)}`;
      if (Math.abs(reading.norm - 1) > 0.005) return `${yours} has norm ${decimal(reading.norm)}, so it is no rotation quaternion; divided by its norm it is ${turn}.`;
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

/** Words that depend on the exercise's type. */
const TYPE_MESSAGES: Partial<Record<ExerciseType, Partial<Record<MistakeCode, string>>>> = {
  'axis-angle-to-quaternion': {
    'opposite-sense': 'Your quaternion turns the other way: it is the rotation by −θ, the conjugate q* = (cos θ/2, −sin θ/2 · n). Keep the sign of the angle: a negative angle makes sin θ/2 negative, and the vector part then points along −n.',
  },
  multiply: {
    'reversed-order': 'Your answer is q₂q₁: quaternion products do not commute, and q₁q₂ ≠ q₂q₁. Keep q₁ on the left: s and v come from q₁, s′ and v′ from q₂ (the other order is the same as taking v′ × v instead of v × v′ in the vector part; nothing else changes).',
  },
  'to-matrix': {
    'full-angle': 'Your matrix turns by 2θ, twice the turn of q: it is the matrix of q². The components of q already hold the half angle (s = cos θ/2): put them into the matrix as they are, or, from the angle, turn by θ = 2·arccos(s), not by twice that.',
  },
  compose: {
    'reversed-order': `Your answer is q₂q₁, the other order. Here q = q₁q₂: q₂ is applied first, then q₁, r = q₁(q₂ v q₂⁻¹)q₁⁻¹ (the right factor acts first). q₂q₁ is what a left-to-right reading or the passive convention (turning the frame) gives.`,
    'opposite-sense': 'Your quaternion turns the other way: it is the inverse of the combined rotation (its conjugate q*), or both rotations taken with the opposite angle. Check the sign of each angle: sin θ/2 has the sign of θ.',
    'not-unit': 'Your quaternion is not a unit quaternion: its norm is not 1, but q₁ and q₂ are unit quaternions and so is their product. Check q₁, q₂ and each term of the product.',
  },
  'rotate-vector': {
    'reversed-order': 'Your answer is q⁻¹ p q: the passive rotation (the frame turned by q, the vector held still), which turns v the other way, as the inverse rotation would. quatlab uses active rotations: v turns by q p q⁻¹, with q on the left.',
    'opposite-sense': 'Your v′ is turned the other way: by −θ instead of θ (the same as q⁻¹ p q, the frame turned instead of the vector). Check the sign of sin θ/2 in q, and keep q on the left: q p q⁻¹.',
    'cross-sign': "Your q p is p q: the factors are in the other order. Hamilton's product does not commute: keep q on the left (p q is the same as taking v′ × v instead of v × v′ in the vector part, the JPL left-handed product, where ij = −k).",
    'conjugate-for-inverse': 'Your answer is q p q*: with ‖q‖ ≠ 1 that scales the vector by ‖q‖². Rotate with q p q⁻¹, where q⁻¹ = q*/‖q‖² (or normalize q first).',
  },
  'euler-to-quaternion': {
    'full-angle': 'Your quaternion is built from the full angles: each turn is (cos θ/2, sin θ/2 · axis), with half of its angle. Halve each of the three angles before taking cos and sin.',
    'degrees-as-radians': 'Your answer put the degrees into sin and cos as if they were radians: convert each angle, θ° · π/180, first.',
  },
  'quaternion-to-euler': {
    'degrees-as-radians': 'Your angles have no unit, so they are read as radians, but their numbers are the degrees: write the unit (30°), or give radians (π/6).',
  },
  slerp: {
    'full-angle': 'Your answer doubles ω: ω = arccos(q₁·q₂) is already the angle on the sphere, half the turn between the two orientations. Use it as it is in sin((1−u)ω)/sin ω and sin(uω)/sin ω.',
    'opposite-sense': 'Your quaternion turns the other way: it is the conjugate of the right value, the inverse rotation. The weights multiply q₁ and q₂ as they are: keep the signs of their vector parts.',
    'not-unit': 'Your quaternion is not a unit quaternion: its norm is not 1, but slerp between unit quaternions stays on the unit sphere. Check the two weights and their sum.',
  },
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
  if (code === 'opposite-sense' && type === 'axis-angle-to-quaternion') {
    // With the exercise's own angle, when it is given: "+90° where −90° was asked".
    const angle = Array.isArray(exercise.given) ? exercise.given.find((g) => g?.name === 'angle')?.values : undefined;
    const degrees = Array.isArray(angle) ? angle[1] : undefined;
    if (typeof degrees === 'number' && Number.isFinite(degrees) && degrees !== 0) {
      const signed = (d: number) => `${d < 0 ? '−' : '+'}${decimal(Math.abs(d))}°`;
      return `Your quaternion turns the other way: it is the rotation by ${signed(-degrees)} where ${signed(degrees)} was asked, the conjugate q* = (cos θ/2, −sin θ/2 · n). Keep the sign of θ when you halve it: here θ/2 = ${signed(degrees / 2)}, and sin θ/2 has that sign.`;
    }
  }
  if (code === 'opposite-sense' && type === 'rotate-vector' && typeof answer === 'object' && answer !== null && answer.part === 'qp') {
    const shown = Array.isArray(exercise.given) && exercise.given.some((g) => g?.name === 'q');
    return shown
      ? 'Your q p is q* p: the conjugate of q, the rotation the other way. Multiply by q as given, on the left: q p.'
      : 'Your q p is q* p: q built for the other sense, by −θ instead of θ. Check the sign of sin θ/2 in q (it has the sign of θ), and keep q on the left.';
  }
  const parsed: unknown = typeof answer === 'object' && answer !== null ? answer.parsed : undefined;
  const part: unknown = typeof answer === 'object' && answer !== null ? answer.part : undefined;
  const form: unknown = typeof answer === 'object' && answer !== null ? answer.form : undefined;
  const formWords = typeof form === 'string' ? FORM_MESSAGES[`${type} ${code} ${form}`] : undefined;
  if (formWords) return formWords;
  if (code === 'opposite-sense' && type === 'quaternion-to-axis-angle' && (part === 'axis' || part === 'angle')) return AXIS_ANGLE_SENSE[part];
  if (code === 'rounded-too-far') {
    const worst = roundedWords(exercise, part, parsed);
    if (worst) return `${worst} ${MESSAGES[code].replace(/^Your answer is right but for the rounding: a number is rounded further than the answer allows\. /, '')}`;
  }
  const angle = Array.isArray(parsed) && parsed.length === 3 && parsed.every((x) => typeof x === 'number' && Number.isFinite(x)) ? (parsed as number[]) : undefined;
  if (code === 'degrees-as-radians' && type === 'quaternion-to-axis-angle' && angle && angle[2] === 2) {
    // A bare number, read as radians: the student's own number, from the core's reading.
    const [radians, written] = angle;
    const pi = piText(written / 180);
    return `Your angle has no unit, so it is read as radians: ${decimalText(written)} means ${decimalText(written)} rad (${minus(rounded((radians * 180) / Math.PI, 2))}°). Write ${decimalText(written)}°${pi ? ` (or ${pi})` : ''}.`;
  }
  return TYPE_MESSAGES[type]?.[code] ?? MESSAGES[code];
}

/** Words for one form of a mistake (`type code form`), where a mistake has several. */
const FORM_MESSAGES: Record<string, string> = {
  'compose opposite-sense inverse': 'Your quaternion is (q₁q₂)*: the inverse of the combined rotation, which turns the other way. Check the sign of each angle (sin θ/2 has the sign of θ) and keep both factors as they are: q = q₁q₂.',
  'compose opposite-sense both': 'Your quaternion is q₁*q₂*: both rotations taken with the opposite angle (each factor conjugated). Check the sign of each angle: sin θ/2 has the sign of θ.',
  'compose opposite-sense q1': 'Your quaternion is q₁*q₂: q₁ taken with the opposite angle (its conjugate), q₂ as asked. Check the sign of θ₁: sin θ₁/2 has the sign of θ₁.',
  'compose opposite-sense q2': 'Your quaternion is q₁q₂*: q₂ taken with the opposite angle (its conjugate), q₁ as asked. Check the sign of θ₂: sin θ₂/2 has the sign of θ₂.',
  'compose full-angle q1': 'Your quaternion is q₁′q₂ with q₁′ built from the full angle θ₁, where q₁ = (cos θ₁/2, sin θ₁/2 · n₁) takes half of it; q₂ is as asked. Halve θ₁ too.',
  'compose full-angle q2': 'Your quaternion is q₁q₂′ with q₂′ built from the full angle θ₂, where q₂ = (cos θ₂/2, sin θ₂/2 · n₂) takes half of it; q₁ is as asked. Halve θ₂ too.',
  'compose full-angle both': 'Your quaternion is built from the full angles θ₁ and θ₂ where each factor takes half: q₁ = (cos θ₁/2, sin θ₁/2 · n₁), and likewise q₂.',
  'inverse sign-of-conjugate unconjugated': 'Your inverse is q/‖q‖²: q divided by its squared norm without conjugating it first. The inverse is q⁻¹ = q*/‖q‖²: negate the i, j, k parts, then divide.',
  'inverse sign-of-conjugate all-negated': 'Your inverse is −q/‖q‖²: every sign of q flipped before dividing, the real part too. The inverse is q⁻¹ = q*/‖q‖², and q* = (s, −v) keeps the real part.',
  'inverse sign-of-conjugate scalar-negated': 'Your inverse is (−s, v)/‖q‖²: the real part negated instead of the i, j, k parts. The inverse is q⁻¹ = q*/‖q‖² with q* = (s, −v).',
};

/** quaternion-to-axis-angle's opposite sense, blamed on the part that must change. */
const AXIS_ANGLE_SENSE = {
  axis: 'Your axis points the other way: it is −n. With the angle from 0° to 180° asked, θ about −n is another rotation (the inverse of θ about n). Take the axis from the quaternion with w ≥ 0 (q, or −q if w < 0: the same rotation): n is its vector part divided by its length.',
  angle: 'Your angle has the wrong sign: −θ (or 360° − θ) about n turns the other way, the inverse rotation. The angle asked is from 0° to 180°: from the quaternion with w ≥ 0 (q, or −q if w < 0: the same rotation), θ = 2·atan2(‖v‖, w) about n = v/‖v‖.',
};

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

// Each part's label (TeX) and name (words), by part id; a part named for its type otherwise.
const PART_WORDS: Record<string, { label: string; name: string }> = {
  product: { label: 'q_1 q_2', name: 'the product q₁q₂' },
  conjugate: { label: 'q^*', name: 'the conjugate q*' },
  norm: { label: '\\lVert q \\rVert', name: 'the norm ‖q‖' },
  inverse: { label: 'q^{-1}', name: 'the inverse q⁻¹' },
  qp: { label: 'q\\,p', name: 'the product q p' },
  result: { label: "\\mathbf v'", name: 'the rotated vector v′' },
  matrix: { label: 'M', name: 'the 3×3 rotation matrix M' },
  angle: { label: '\\theta', name: 'the angle θ' },
  axis: { label: '\\hat n', name: 'the unit axis n' },
  angle1: { label: 'a', name: 'the first angle a' },
  angle2: { label: 'b', name: 'the second angle b' },
  angle3: { label: 'c', name: 'the third angle c' },
};

function partWords(type: ExerciseType, id: string): { label: string; name: string } {
  if (Object.hasOwn(PART_WORDS, id)) return PART_WORDS[id];
  return type === 'slerp' ? { label: '\\operatorname{slerp}', name: 'the interpolated quaternion' } : { label: 'q', name: 'the quaternion q' };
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
  const has = (name: string) => data.given.some((g) => g.name === name);
  let text: string;
  switch (data.type) {
    case 'axis-angle-to-quaternion':
      text = 'Write the unit quaternion q of the rotation by θ about the axis a.';
      break;
    case 'multiply':
      text = 'Compute the Hamilton product q₁q₂.';
      break;
    case 'inverse':
      text = 'For q, find the conjugate q*, the norm ‖q‖ and the inverse q⁻¹.';
      break;
    case 'rotate-vector':
      text =
        (has('q') ? 'Rotate v by the quaternion q (not a unit quaternion): ' : 'Rotate v by θ about the axis a: ') +
        (data.mode === 'steps' ? 'compute q p with p = (0, v), then v′ from q p q⁻¹ = (0, v′).' : 'find v′, where q p q⁻¹ = (0, v′) with p = (0, v).');
      break;
    case 'compose':
      text = has('q1')
        ? 'q₂ is applied first, then q₁. Write the single quaternion q = q₁q₂ of the combined rotation.'
        : 'Rotate first by q₂ (θ₂ about a₂), then by q₁ (θ₁ about a₁): q₂ is applied first, then q₁. Write the single unit quaternion q = q₁q₂ of the combined rotation.';
      break;
    case 'to-matrix':
      text = 'Write the 3×3 rotation matrix M of q (so that M v = q v q⁻¹), row by row.';
      break;
    case 'slerp':
      text = 'Compute slerp(q₁, q₂, u), on the shortest path.';
      break;
    case 'quaternion-to-axis-angle':
      text = 'Find the rotation angle θ (from 0° to 180°) and the unit axis n of q.';
      break;
    case 'euler-to-quaternion':
      text = 'Write the unit quaternion q of the Euler angles a, b, c in the sequence given (a about its first axis, b about its second, c about its third).';
      break;
    case 'quaternion-to-euler':
      text = 'Find the Euler angles a, b, c of q in the sequence given, in its order (a about its first axis, b about its second, c about its third), with units.';
      break;
  }
  const tex = data.given.map(givenTex).join(',\\quad ');
  return { text, tex };
}

