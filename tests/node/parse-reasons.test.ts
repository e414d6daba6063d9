// The parse errors' reasons come from the Rust table (crate/src/error.rs `Reason::ALL`,
// written by crate/examples/exercise_tables.rs into web/src/generated/exercise-codes.*):
// no hand-kept copy in TypeScript, and the documentation of ParseReason names each one.
import fs from 'node:fs';
import { describe, expect, it } from 'vitest';
import { PARSE_REASON_NAMES } from '../../web/src/generated/exercise-codes.js';
import { PARSE_REASONS } from '../../web/src/index.js';

describe('PARSE_REASONS', () => {
  it('is the list generated from the Rust table, frozen', () => {
    expect(PARSE_REASONS).toBe(PARSE_REASON_NAMES);
    expect(Object.isFrozen(PARSE_REASONS)).toBe(true);
  });

  it('is documented one by one in ParseReason, and only those', () => {
    const source = fs.readFileSync(new URL('../../web/src/core/errors.ts', import.meta.url), 'utf8');
    const doc = /\/\*\*((?:(?!\*\/)[\s\S])*)\*\/\s*export type ParseReason\b/.exec(source)?.[1] ?? '';
    const named = new Set([...doc.matchAll(/- `'([a-z-]+)'`|, `'([a-z-]+)'`/g)].map((m) => m[1] ?? m[2]));
    expect(named).toEqual(new Set(PARSE_REASONS));
  });
});
