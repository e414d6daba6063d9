// The course kit's HOW-TO.txt names what a lecturer can put on a page: every exercise type
// (and no other) with its levels, the hypersphere widget with its modes, and the rotation
// widget's half-angle mode.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { EXERCISE_TYPES } from '../../web/src/core/exercise.js';

const text = readFileSync(new URL('../../web/kit/HOW-TO.txt', import.meta.url), 'utf8');

describe('the course kit HOW-TO', () => {
  it('lists every exercise type, and only those, with the levels', () => {
    for (const type of EXERCISE_TYPES) expect(text, type).toMatch(new RegExp(`^ {4}${type} {2,}\\S`, 'm'));
    const listed = [...text.matchAll(/^ {4}([a-z][a-z-]*) {3,}\S/gm)].map((m) => m[1]);
    expect(listed.sort()).toEqual([...EXERCISE_TYPES].sort());
    expect(text).toContain('level="1", "2" or "3" (default 1)');
    expect(text).toContain('mode="steps" asks for q p first');
  });

  it('mentions <quatlab-hypersphere> with its modes, and mode="half-angle"', () => {
    expect(text).toMatch(/<quatlab-hypersphere [^>]*>…<\/quatlab-hypersphere>/);
    for (const mode of ['"slerp"', '"left"', '"right"', '"double-cover"']) expect(text, mode).toContain(mode);
    expect(text).toMatch(/<quatlab-rotation mode="half-angle"[^>]*>…<\/quatlab-rotation>/);
  });

  it('keeps lines short enough for Notepad (at most 100 characters)', () => {
    for (const line of text.split('\n')) expect(line.length, line).toBeLessThanOrEqual(100);
  });
});
