// What the element shows of an exercise type (its record in <type>/solution.ts): the
// interface of that record and the helpers the records share. Every number is the core's
// (the exercise's given values, its traces and derivations, the parts' solutions): nothing
// is computed here but TeX and text. Element code: the core imports none of it.
import { type Exercise, Quaternion, type RotationDerivation, type RotationStep, deriveRotation, toDegrees } from '../index.js';
import { numberTex, numberText, quaternionText, vectorText } from '../core/format.js';

export type V = readonly number[];
export const q4 = (v: V) => Quaternion.fromWXYZ(v[0], v[1], v[2], v[3]);
export const arr = (q: { w: number; x: number; y: number; z: number }) => [q.w, q.x, q.y, q.z];
export const sol = (ex: Exercise, k: number) => ex.parts[k].solution;
export const given = (ex: Exercise, name: string) => ex.given.find((g) => g.name === name)?.values ?? [];
export const deg = (radians: number) => `${numberTex(Math.round(toDegrees(radians) * 1e6) / 1e6)}^\\circ`;

/** A step of the core's derivation of q p q⁻¹ (any v: the steps taken are about q alone). */
export function derivationStep<I extends RotationStep['id']>(rotation: Parameters<typeof deriveRotation>[0], id: I): Extract<RotationStep, { id: I }> {
  return deriveRotation(rotation, [1, 0, 0]).steps.find((s) => s.id === id) as Extract<RotationStep, { id: I }>;
}

// Plain text for the hints (exact where nice).
export const num = (x: number) => numberText(x);
export const vec = (v: V) => vectorText(v);
export const quat = (q: V) => quaternionText(q);
export const degText = (radians: number) => `${num(Math.round(toDegrees(radians) * 1e6) / 1e6)}°`;

/** One step of a worked solution: its id (the core's diagnoses point at it), title, TeX and note. */
export interface SolutionStep {
  id: string;
  title: string;
  tex: string;
  note?: string;
}

/** What the element shows of an exercise type: the words of its record (assembled in EXERCISE_WORDS, elements/exercise/solution.ts). */
export interface TypeSolution {
  /** The heading of the exercise. */
  title: string;
  /** The hints, one idea each: where to start, the next idea, then most of the computation with this problem's numbers (none restates the prompt or a mistake's words). */
  hints(ex: Exercise): string[];
  /** The worked solution, step by step (none where the core's derivation is shown: {@link derivation}). */
  steps(ex: Exercise): SolutionStep[];
  /** The core's derivation of q p q⁻¹ shown as the worked solution, for rotate-vector. */
  derivation?(ex: Exercise): RotationDerivation;
  /** What a wrong answer no known mistake explains is not, and where to look, by part id. */
  unmatchedParts?: Record<string, string>;
  /** What a wrong answer no known mistake explains is not, where its part has no words of its own. */
  unmatched?: string;
}
