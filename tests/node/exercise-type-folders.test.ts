// An exercise type is one folder, web/src/exercise-types/<type>/: its core part (words.ts,
// in TYPE_WORDS) and its element part (solution.ts, in EXERCISE_WORDS) side by side. The
// core reaches no element part (dist/index.js is tsc output, not a bundle: an element import
// would be shipped with the core), and no import loop runs through the folders.
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { TYPE_WORDS } from '../../web/src/core/exercise-type-words.js';
import { EXERCISE_WORDS } from '../../web/src/elements/exercise/solution.js';
import { EXERCISE_TYPES } from '../../web/src/index.js';

const words = import.meta.glob<Record<string, unknown>>('../../web/src/exercise-types/*/words.ts', { eager: true });
const solutions = import.meta.glob<Record<string, unknown>>('../../web/src/exercise-types/*/solution.ts', { eager: true });
const src = new URL('../../web/src/', import.meta.url).pathname;

/** The folder whose module exports `record`, of the modules given (undefined where none does). */
function folderOf(modules: Record<string, Record<string, unknown>>, record: unknown): string | undefined {
  const found = Object.entries(modules).find(([, exports]) => Object.values(exports).includes(record));
  return found && path.basename(path.dirname(found[0]));
}

/** The relative imports of a source file, type-only ones and re-exports included, as paths. */
function importsOf(file: string): string[] {
  const text = readFileSync(file, 'utf8');
  const specifiers = [...text.matchAll(/^\s*(?:import|export)\b[^'";]*?(?:\bfrom\s*)?['"](\.[^'"]+)['"]/gm)].map((m) => m[1]);
  return specifiers.map((s) => path.resolve(path.dirname(file), s.replace(/\.js$/, '.ts')));
}

/** Every file reached from `entry` by relative imports, each with its imports. */
function graphFrom(entry: string): Map<string, string[]> {
  const graph = new Map<string, string[]>();
  const todo = [entry];
  while (todo.length) {
    const file = todo.pop()!;
    if (graph.has(file) || !file.endsWith('.ts') || file.includes(`${path.sep}generated${path.sep}`)) continue;
    const next = importsOf(file);
    graph.set(file, next);
    todo.push(...next);
  }
  return graph;
}

describe('exercise types', () => {
  it.each(EXERCISE_TYPES)('%s: its words and its solution are exported from one folder of web/src/exercise-types', (type) => {
    const folder = folderOf(words, TYPE_WORDS[type]);
    expect(folder, `TYPE_WORDS['${type}'] comes from no exercise-types/*/words.ts`).toBeDefined();
    expect(folderOf(solutions, EXERCISE_WORDS[type]), `EXERCISE_WORDS['${type}']`).toBe(folder);
  });

  it('the core (web/src/index.ts and what it imports) reaches no element code', () => {
    const reached = [...graphFrom(path.join(src, 'index.ts')).keys()].map((f) => path.relative(src, f));
    expect(reached).toContain(path.join('exercise-types', 'multiply', 'words.ts'));
    expect(reached.filter((f) => f.startsWith(`elements${path.sep}`) || (f.startsWith(`exercise-types${path.sep}`) && f.endsWith('solution.ts')))).toEqual([]);
  });

  it('no import loop runs through an exercise type (type-only imports included)', () => {
    const graph = graphFrom(path.join(src, 'elements', 'exercise', 'solution.ts'));
    const loops: string[] = [];
    const state = new Map<string, 'open' | 'done'>();
    const visit = (file: string, trail: string[]) => {
      if (state.get(file) === 'done') return;
      if (state.get(file) === 'open') {
        loops.push([...trail.slice(trail.indexOf(file)), file].map((f) => path.relative(src, f)).join(' → '));
        return;
      }
      state.set(file, 'open');
      for (const next of graph.get(file) ?? []) visit(next, [...trail, file]);
      state.set(file, 'done');
    };
    for (const file of graph.keys()) visit(file, []);
    expect([...graph.keys()].filter((f) => f.includes(`exercise-types${path.sep}`)).length).toBeGreaterThan(18);
    expect(loops).toEqual([]);
  });
});
