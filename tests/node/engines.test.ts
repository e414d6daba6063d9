// The Node versions the README supports install the dev tree cleanly: every package in
// package-lock.json accepts them in its `engines.node` (npm prints EBADENGINE otherwise), and
// the KaTeX that quatlab's own tree uses needs no newer Node for its CLI's commander.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';

const read = (file: string) => readFileSync(new URL(`../../${file}`, import.meta.url), 'utf8');
interface Locked { version?: string; engines?: { node?: string } | string[]; optional?: boolean; cpu?: string[] }
const lock = JSON.parse(read('package-lock.json')) as { packages: Record<string, Locked> };
// An optional binding for another processor (rolldown's wasm32 one) is never installed here: npm skips it before its engines.
const installed = (p: Locked) => !(p.optional && p.cpu && !p.cpu.includes(process.arch));

type Version = [number, number, number];
const parse = (v: string): Version => {
  const [a = 0, b = 0, c = 0] = v.replace(/^[v=]/, '').split('-')[0].split('.').map((x) => (x === 'x' || x === '*' ? 0 : Number(x)));
  return [a, b, c];
};
const compare = (a: Version, b: Version) => a[0] - b[0] || a[1] - b[1] || a[2] - b[2];

/** Whether `version` satisfies a node-semver range of the forms engines use (||, ^, ~, >=, >, <=, <, =, x, a - b). */
function satisfies(version: string, range: string): boolean {
  const v = parse(version);
  return range.split('||').some((set) => {
    const hyphen = /^\s*(\S+)\s+-\s+(\S+)\s*$/.exec(set);
    if (hyphen) return compare(v, parse(hyphen[1])) >= 0 && compare(v, parse(hyphen[2])) <= 0;
    return set
      .trim()
      .replace(/(>=|<=|>|<|=|\^|~)\s+/g, '$1')
      .split(/\s+/)
      .filter(Boolean)
      .every((comparator) => {
        const [, op = '', rest] = /^(>=|<=|>|<|=|\^|~)?(.*)$/.exec(comparator)!;
        if (rest === '*' || rest === 'x' || rest === '') return true;
        const w = parse(rest);
        const c = compare(v, w);
        switch (op) {
          case '>=': return c >= 0;
          case '>': return c > 0;
          case '<=': return c <= 0;
          case '<': return c < 0;
          case '^': return c >= 0 && (w[0] > 0 ? v[0] === w[0] : w[1] > 0 ? v[0] === 0 && v[1] === w[1] : compare(v, [0, 0, w[2] + 1]) < 0);
          case '~': return c >= 0 && v[0] === w[0] && v[1] === w[1];
          default: {
            // A bare version: x-ranges compare only the parts given (20 is 20.x.x).
            const parts = rest.split('.').filter((p) => p !== 'x' && p !== '*').length;
            return v.slice(0, parts).every((n, i) => n === w[i]);
          }
        }
      });
  });
}

describe('the Node versions the README supports', () => {
  const minimum = /\*\*Node\.js (\d+\.\d+)\*\* or newer/.exec(read('README.md'))?.[1];

  it('the range reader reads engines ranges as npm does', () => {
    expect(satisfies('20.20.2', '>=22.12.0')).toBe(false);
    expect(satisfies('20.19.0', '^20.19.0 || >=22.12.0')).toBe(true);
    expect(satisfies('20.18.3', '^20.19.0 || >=22.12.0')).toBe(false);
    expect(satisfies('21.0.0', '>=20.19.0 <22.0.0 || >=22.12.0')).toBe(true);
    expect(satisfies('22.1.0', '>=20.19.0 <22.0.0 || >=22.12.0')).toBe(false);
    expect(satisfies('20.0.0', '>= 12')).toBe(true);
    expect(satisfies('18.0.0', '^16 || ^18')).toBe(true);
  });

  it('install with no EBADENGINE: every locked package accepts the minimum, 22.12 and 24', () => {
    expect(minimum, 'the README names a minimum Node version').toBeDefined();
    for (const version of [`${minimum}.0`, '20.20.2', '22.12.0', '24.0.0']) {
      const refused = Object.entries(lock.packages)
        .filter(([, p]) => installed(p) && p.engines && !Array.isArray(p.engines) && p.engines.node && !satisfies(version, p.engines.node))
        .map(([name, p]) => `${name.replace(/^.*node_modules\//, '')}@${p.version} wants node ${(p.engines as { node: string }).node}`);
      expect(refused, `Node ${version}`).toEqual([]);
    }
  });
});
