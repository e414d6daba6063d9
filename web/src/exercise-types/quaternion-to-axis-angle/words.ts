// The quaternion-to-axis-angle exercise type: what the core says of it (the element part: ./solution.ts).
import { decimalText, piText, roundedText } from '../../core/format.js';
import type { TypeWords } from '../words.js';

/** quaternion-to-axis-angle's opposite sense, blamed on the part that must change. */
const AXIS_ANGLE_SENSE = {
  axis: 'Your axis points the other way: it is −n. With the angle from 0° to 180° asked, θ about −n is another rotation (the inverse of θ about n). Take the axis from the quaternion with w ≥ 0 (q, or −q if w < 0: the same rotation): n is its vector part divided by its length.',
  angle: 'Your angle has the wrong sign: −θ (or 360° − θ) about n turns the other way, the inverse rotation. The angle asked is from 0° to 180°: from the quaternion with w ≥ 0 (q, or −q if w < 0: the same rotation), θ = 2·atan2(‖v‖, w) about n = v/‖v‖.',
};

export const quaternionToAxisAngleWords: TypeWords = {
  prompt: () => 'Find the rotation angle θ (from 0° to 180°) and the unit axis n of q.',
  parts: {
    angle: { label: '\\theta', name: 'the angle θ' },
    axis: { label: '\\hat n', name: 'the unit axis n' },
  },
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
};
