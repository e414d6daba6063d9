// The element reference (web/scripts/reference.mjs, from the elements' TSDoc): what the
// docs site's reference pages and dist/custom-elements.json show. A lecturer reading it
// finds every attribute, part, property and event described, in sentences that read.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { ELEMENT_TAGS } from '../../web/src/elements/registry.js';

const dir = mkdtempSync(path.join(tmpdir(), 'quatlab-reference-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

interface Entry { name: string; description?: string }
interface Declaration { tagName?: string; description?: string; notes?: Record<string, string>; [kind: string]: unknown }

function manifest(): Declaration[] {
  const file = path.join(dir, 'custom-elements.json');
  execFileSync(process.execPath, ['web/scripts/reference.mjs', file], { encoding: 'utf8' });
  const m = JSON.parse(readFileSync(file, 'utf8')) as { modules: { declarations: Declaration[] }[] };
  return m.modules.flatMap((mod) => mod.declarations).filter((d) => d.tagName);
}

describe('the element reference', () => {
  const elements = manifest();
  it('covers every registered element, in the registry order', () => {
    expect(elements.map((d) => d.tagName)).toEqual(ELEMENT_TAGS);
  });
  for (const d of elements) {
    it(`${d.tagName}: every attribute, member, event, CSS part and property has a description`, () => {
      for (const kind of ['attributes', 'members', 'events', 'cssParts', 'cssProperties']) {
        const entries = (d[kind] ?? []) as Entry[];
        expect(entries.length, `${kind} listed`).toBeGreaterThan(kind === 'events' || kind === 'members' ? -1 : 0);
        for (const e of entries) expect(e.description?.trim(), `${d.tagName} ${kind} ${e.name}`).toBeTruthy();
      }
      const text = JSON.stringify(d);
      expect(text, 'no broken list sentence').not.toMatch(/also and|, and the shared theme/);
    });
  }
});
