// The words of each exercise type, one record per type: its prompt, the name of its one
// quaternion answer where it has no part of its own, the words of its mistakes where they
// differ from the general ones (and of each form of a mistake), the mistakes that give the
// same answer in it, and the explanations worked from the problem and the answer. The
// element's words of a type (its title, hints and worked solution) are its record in
// elements/exercise/solution.ts. A type missing here is a tsc error.
import { decimalText, piText, roundedText, signedText } from './format.js';
import type { CoreExercise, Exercise, ExerciseType, MistakeCode } from './exercise-types.js';

/** What {@link explain} may know of an exercise: its type, and where known its givens and parts. */
export type ExerciseWords = Pick<Exercise, 'type'> & Partial<Pick<Exercise, 'given'>> & { parts?: readonly { id: string; rotation: boolean; solution: readonly number[] }[] };

/** What {@link explain} may know of the answer: its part, its values as read, the mistake's form. */
export type AnswerWords = { part?: string; parsed?: readonly number[]; form?: string };

/**
 * Mistakes that give the same answer in a type, said once: [first, second, the words for
 * both, or how to word them from the answer] (no words: the first one's already name the
 * second).
 */
type SameAnswerWords = string | ((second: AnswerWords) => string) | undefined;

/** The words of one exercise type. */
export interface TypeWords {
  /** The prompt, from the problem (its givens and mode). */
  prompt(data: CoreExercise): string;
  /** The label, name and "Your …" of its quaternion answer, where the part has no words of its own (default q). */
  quaternion?: { label: string; name: string; yours: string };
  /** Its words for a mistake where they differ from the general ones. */
  mistakes?: Partial<Record<MistakeCode, string>>;
  /** Its words for one form of a mistake (`code form`), where a mistake has several. */
  forms?: Record<string, string>;
  /** Mistakes that give the same answer here, said once. */
  sameAnswer?: readonly [MistakeCode, MistakeCode, SameAnswerWords][];
  /** Words worked from the exercise and the answer (its own angle, the student's number), where they apply. */
  special?(code: MistakeCode, exercise: ExerciseWords, answer: AnswerWords | undefined): string | undefined;
}

const has = (data: CoreExercise, name: string) => data.given.some((g) => g.name === name);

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

/** quaternion-to-axis-angle's opposite sense, blamed on the part that must change. */
const AXIS_ANGLE_SENSE = {
  axis: 'Your axis points the other way: it is −n. With the angle from 0° to 180° asked, θ about −n is another rotation (the inverse of θ about n). Take the axis from the quaternion with w ≥ 0 (q, or −q if w < 0: the same rotation): n is its vector part divided by its length.',
  angle: 'Your angle has the wrong sign: −θ (or 360° − θ) about n turns the other way, the inverse rotation. The angle asked is from 0° to 180°: from the quaternion with w ≥ 0 (q, or −q if w < 0: the same rotation), θ = 2·atan2(‖v‖, w) about n = v/‖v‖.',
};

/** The words of each type, in the order of the Rust table (Kind::ALL). */
export const TYPE_WORDS: Record<ExerciseType, TypeWords> = {
  'axis-angle-to-quaternion': {
    prompt: () => 'Write the unit quaternion q of the rotation by θ about the axis a.',
    mistakes: {
      'opposite-sense': 'Your quaternion turns the other way: it is the rotation by −θ, the conjugate q* = (cos θ/2, −sin θ/2 · n). Keep the sign of the angle: a negative angle makes sin θ/2 negative, and the vector part then points along −n.',
    },
    special(code, exercise) {
      if (code !== 'opposite-sense') return undefined;
      // With the exercise's own angle, when it is given: "+90° where −90° was asked".
      const angle = Array.isArray(exercise.given) ? exercise.given.find((g) => g?.name === 'angle')?.values : undefined;
      const degrees = Array.isArray(angle) ? angle[1] : undefined;
      if (typeof degrees !== 'number' || !Number.isFinite(degrees) || degrees === 0) return undefined;
      const signed = (d: number) => `${signedText(d)}°`;
      return `Your quaternion turns the other way: it is the rotation by ${signed(-degrees)} where ${signed(degrees)} was asked, the conjugate q* = (cos θ/2, −sin θ/2 · n). Keep the sign of θ when you halve it: here θ/2 = ${signed(degrees / 2)}, and sin θ/2 has that sign.`;
    },
  },
  multiply: {
    prompt: () => 'Compute the Hamilton product q₁q₂.',
    mistakes: {
      'reversed-order': 'Your answer is q₂q₁: quaternion products do not commute, and q₁q₂ ≠ q₂q₁. Keep q₁ on the left: s and v come from q₁, s′ and v′ from q₂ (the other order is the same as taking v′ × v instead of v × v′ in the vector part; nothing else changes).',
    },
  },
  inverse: {
    prompt: () => 'For q, find the conjugate q*, the norm ‖q‖ and the inverse q⁻¹.',
    forms: {
      'sign-of-conjugate unconjugated': 'Your inverse is q/‖q‖²: q divided by its squared norm without conjugating it first. The inverse is q⁻¹ = q*/‖q‖²: negate the i, j, k parts, then divide.',
      'sign-of-conjugate all-negated': 'Your inverse is −q/‖q‖²: every sign of q flipped before dividing, the real part too. The inverse is q⁻¹ = q*/‖q‖², and q* = (s, −v) keeps the real part.',
      'sign-of-conjugate scalar-negated': 'Your inverse is (−s, v)/‖q‖²: the real part negated instead of the i, j, k parts. The inverse is q⁻¹ = q*/‖q‖² with q* = (s, −v).',
    },
  },
  'rotate-vector': {
    prompt: (data) =>
      (has(data, 'q') ? 'Rotate v by the quaternion q (not a unit quaternion): ' : 'Rotate v by θ about the axis a: ') +
      (data.mode === 'steps' ? 'compute q p with p = (0, v), then v′ from q p q⁻¹ = (0, v′).' : 'find v′, where q p q⁻¹ = (0, v′) with p = (0, v).'),
    mistakes: {
      'reversed-order': 'Your answer is q⁻¹ p q: the passive rotation (the frame turned by q, the vector held still), which turns v the other way, as the inverse rotation would. quatlab uses active rotations: v turns by q p q⁻¹, with q on the left.',
      'opposite-sense': 'Your v′ is turned the other way: by −θ instead of θ (the same as q⁻¹ p q, the frame turned instead of the vector). Check the sign of sin θ/2 in q, and keep q on the left: q p q⁻¹.',
      'cross-sign': "Your q p is p q: the factors are in the other order. Hamilton's product does not commute: keep q on the left (p q is the same as taking v′ × v instead of v × v′ in the vector part, the JPL left-handed product, where ij = −k).",
      'conjugate-for-inverse': 'Your answer is q p q*: with ‖q‖ ≠ 1 that scales the vector by ‖q‖². Rotate with q p q⁻¹, where q⁻¹ = q*/‖q‖² (or normalize q first).',
    },
    sameAnswer: [
      // q* p q = q⁻¹ p q for a unit q: the opposite-sense words name the passive reading.
      ['opposite-sense', 'reversed-order', undefined],
      // For v perpendicular to the axis, p q = q* p.
      [
        'cross-sign',
        'opposite-sense',
        'Here p q and q* p are the same quaternion (v is perpendicular to the axis), so this answer fits either slip: the factors in the other order (keep q on the left: q p), or q taken the other way round, q* for q (check the sign of its i, j, k parts).',
      ],
    ],
    special(code, exercise, answer) {
      if (code !== 'opposite-sense' || typeof answer !== 'object' || answer === null || answer.part !== 'qp') return undefined;
      const shown = Array.isArray(exercise.given) && exercise.given.some((g) => g?.name === 'q');
      return shown
        ? 'Your q p is q* p: the conjugate of q, the rotation the other way. Multiply by q as given, on the left: q p.'
        : 'Your q p is q* p: q built for the other sense, by −θ instead of θ. Check the sign of sin θ/2 in q (it has the sign of θ), and keep q on the left.';
    },
  },
  compose: {
    prompt: (data) =>
      has(data, 'q1')
        ? 'q₂ is applied first, then q₁. Write the single quaternion q = q₁q₂ of the combined rotation.'
        : 'Rotate first by q₂ (θ₂ about a₂), then by q₁ (θ₁ about a₁): q₂ is applied first, then q₁. Write the single unit quaternion q = q₁q₂ of the combined rotation.',
    mistakes: {
      'reversed-order': `Your answer is q₂q₁, the other order. Here q = q₁q₂: q₂ is applied first, then q₁, r = q₁(q₂ v q₂⁻¹)q₁⁻¹ (the right factor acts first). q₂q₁ is what a left-to-right reading or the passive convention (turning the frame) gives.`,
      'opposite-sense': 'Your quaternion turns the other way: it is the inverse of the combined rotation (its conjugate q*), or both rotations taken with the opposite angle. Check the sign of each angle: sin θ/2 has the sign of θ.',
      'not-unit': 'Your quaternion is not a unit quaternion: its norm is not 1, but q₁ and q₂ are unit quaternions and so is their product. Check q₁, q₂ and each term of the product.',
    },
    forms: {
      'opposite-sense inverse': 'Your quaternion is (q₁q₂)*: the inverse of the combined rotation, which turns the other way. Check the sign of each angle (sin θ/2 has the sign of θ) and keep both factors as they are: q = q₁q₂.',
      'opposite-sense both': 'Your quaternion is q₁*q₂*: both rotations taken with the opposite angle (each factor conjugated). Check the sign of each angle: sin θ/2 has the sign of θ.',
      'opposite-sense q1': 'Your quaternion is q₁*q₂: q₁ taken with the opposite angle (its conjugate), q₂ as asked. Check the sign of θ₁: sin θ₁/2 has the sign of θ₁.',
      'opposite-sense q2': 'Your quaternion is q₁q₂*: q₂ taken with the opposite angle (its conjugate), q₁ as asked. Check the sign of θ₂: sin θ₂/2 has the sign of θ₂.',
      'full-angle q1': 'Your quaternion is q₁′q₂ with q₁′ built from the full angle θ₁, where q₁ = (cos θ₁/2, sin θ₁/2 · n₁) takes half of it; q₂ is as asked. Halve θ₁ too.',
      'full-angle q2': 'Your quaternion is q₁q₂′ with q₂′ built from the full angle θ₂, where q₂ = (cos θ₂/2, sin θ₂/2 · n₂) takes half of it; q₁ is as asked. Halve θ₂ too.',
      'full-angle both': 'Your quaternion is built from the full angles θ₁ and θ₂ where each factor takes half: q₁ = (cos θ₁/2, sin θ₁/2 · n₁), and likewise q₂.',
    },
    // q₂q₁ and one of the opposite-sense forms are the same rotation here: said from the
    // form that matched (and, for both factors, why: q₂q₁ is a half turn).
    sameAnswer: [['reversed-order', 'opposite-sense', composeOrderOrSense]],
  },
  'to-matrix': {
    prompt: () => 'Write the 3×3 rotation matrix M of q (so that M v = q v q⁻¹), row by row.',
    mistakes: {
      'full-angle': 'Your matrix turns by 2θ, twice the turn of q: it is the matrix of q². The components of q already hold the half angle (s = cos θ/2): put them into the matrix as they are, or, from the angle, turn by θ = 2·arccos(s), not by twice that.',
    },
  },
  slerp: {
    prompt: () => 'Compute slerp(q₁, q₂, u), on the shortest path.',
    quaternion: { label: '\\operatorname{slerp}', name: 'the interpolated quaternion', yours: 'Your quaternion' },
    mistakes: {
      'full-angle': 'Your answer doubles ω: ω = arccos(q₁·q₂) is already the angle on the sphere, half the turn between the two orientations. Use it as it is in sin((1−u)ω)/sin ω and sin(uω)/sin ω.',
      'opposite-sense': 'Your quaternion turns the other way: it is the conjugate of the right value, the inverse rotation. The weights multiply q₁ and q₂ as they are: keep the signs of their vector parts.',
      'not-unit': 'Your quaternion is not a unit quaternion: its norm is not 1, but slerp between unit quaternions stays on the unit sphere. Check the two weights and their sum.',
    },
  },
  'quaternion-to-axis-angle': {
    prompt: () => 'Find the rotation angle θ (from 0° to 180°) and the unit axis n of q.',
    special(code, _exercise, answer) {
      const part: unknown = typeof answer === 'object' && answer !== null ? answer.part : undefined;
      if (code === 'opposite-sense' && (part === 'axis' || part === 'angle')) return AXIS_ANGLE_SENSE[part];
      const parsed: unknown = typeof answer === 'object' && answer !== null ? answer.parsed : undefined;
      const angle = Array.isArray(parsed) && parsed.length === 3 && parsed.every((x) => typeof x === 'number' && Number.isFinite(x)) ? (parsed as number[]) : undefined;
      if (code !== 'degrees-as-radians' || !angle || angle[2] !== 2) return undefined;
      // A bare number, read as radians: the student's own number, from the core's reading.
      const [radians, written] = angle;
      const pi = piText(written / 180);
      return `Your angle has no unit, so it is read as radians: ${decimalText(written)} means ${decimalText(written)} rad (${roundedText((radians * 180) / Math.PI, 2)}°). Write ${decimalText(written)}°${pi ? ` (or ${pi})` : ''}.`;
    },
  },
  'euler-to-quaternion': {
    prompt: () => 'Write the unit quaternion q of the Euler angles a, b, c in the sequence given (a about its first axis, b about its second, c about its third).',
    mistakes: {
      'full-angle': 'Your quaternion is built from the full angles: each turn is (cos θ/2, sin θ/2 · axis), with half of its angle. Halve each of the three angles before taking cos and sin.',
      'degrees-as-radians': 'Your answer put the degrees into sin and cos as if they were radians: convert each angle, θ° · π/180, first.',
    },
  },
  'quaternion-to-euler': {
    prompt: () => 'Find the Euler angles a, b, c of q in the sequence given, in its order (a about its first axis, b about its second, c about its third), with units.',
    mistakes: {
      'degrees-as-radians': 'Your angles have no unit, so they are read as radians, but their numbers are the degrees: write the unit (30°), or give radians (π/6).',
    },
  },
};
