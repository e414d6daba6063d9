// The copy-as-code snippets of <quatlab-euler> (elements/euler/snippets.ts), run: three.js and
// gl-matrix here in Node, SciPy in python3 (a venv from the registry, made once by web/scripts/python-env.mjs), glam in
// a Rust test (crate/tests/euler_snippets.rs runs the snippets of the fixture this test checks
// is what the generator writes now). Each must give the core's fromEuler, up to sign, to 1e-6,
// for all 12 orders × 2 frames and a spread of angles (near gimbal lock and past ±π too).
import { execFileSync } from 'node:child_process';
import { mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { type EulerFrame, type EulerOrder, Quaternion, init } from '../../web/src/index.js';
import { eulerSnippets } from '../../web/src/elements/euler/snippets.js';
import { pythonVenv } from './python-venv.js';

const ROOT = new URL('../..', import.meta.url).pathname;
const ORDERS: EulerOrder[] = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX', 'XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ'];
const FRAMES: EulerFrame[] = ['intrinsic', 'extrinsic'];
export const GLAM_FIXTURE = 'crate/tests/fixtures/euler_glam_snippets.rs';

/** A spread of angles (radians, in sequence order): small, large, past ±π, and within 1° of each lock. */
function anglesFor(order: EulerOrder): [number, number, number][] {
  const lock = order[0] === order[2] ? 0.01 : Math.PI / 2 - 0.01;
  return [
    [0.3, -0.7, 1.1],
    [-2.5, 1.2, 3.0],
    [4.0, -0.2, -5.5],
    [1.25, lock, -0.4],
    [-0.6, -lock, 2.2],
  ];
}

interface Case { order: EulerOrder; frame: EulerFrame; angles: [number, number, number]; name: string }
const CASES: Case[] = ORDERS.flatMap((order) => FRAMES.flatMap((frame) => anglesFor(order).map((angles, k) => ({ order, frame, angles, name: `${order}_${frame}_${k}` }))));

beforeAll(() => init());

/** q (x, y, z, w) equals the core's fromEuler up to sign, to 1e-6. */
function expectSameQuaternion(c: Case, [x, y, z, w]: readonly number[], library: string): void {
  const r = Quaternion.fromEuler(c.angles, c.order, c.frame);
  const sign = r.w * w + r.x * x + r.y * y + r.z * z < 0 ? -1 : 1;
  const gap = Math.max(Math.abs(r.x - sign * x), Math.abs(r.y - sign * y), Math.abs(r.z - sign * z), Math.abs(r.w - sign * w));
  expect(gap, `${library} snippet for ${c.order} ${c.frame} ${c.angles.join(', ')} gives (x, y, z, w) = ${[x, y, z, w].join(', ')}, quatlab ${r}`).toBeLessThan(1e-6);
}

describe('the JavaScript snippets, run in Node', () => {
  const dir = join(ROOT, 'tmp', 'euler-snippets');
  beforeAll(() => mkdirSync(dir, { recursive: true }));
  afterAll(() => rmSync(dir, { recursive: true, force: true }));

  for (const library of ['three', 'glMatrix'] as const) {
    it(`${library}: all 12 orders × 2 frames`, async () => {
      for (const c of CASES) {
        const file = join(dir, `${library}-${c.name}.mjs`);
        writeFileSync(file, `${eulerSnippets(c.order, c.frame, c.angles)[library]}export { q };\n`);
        const { q } = (await import(pathToFileURL(file).href)) as { q: unknown };
        // three.js's Quaternion has x, y, z, w fields; gl-matrix's quat is [x, y, z, w].
        const xyzw = library === 'three' ? (({ x, y, z, w }) => [x, y, z, w])(q as Record<'x' | 'y' | 'z' | 'w', number>) : Array.from(q as Float32Array);
        expectSameQuaternion(c, xyzw, library);
      }
    });
  }
});

describe('the glam snippets', () => {
  it(`are the ones ${GLAM_FIXTURE} runs (cargo test -p quatlab --test euler_snippets)`, () => {
    const fixture = glamFixture();
    if (process.env.UPDATE_SNIPPETS) writeFileSync(join(ROOT, GLAM_FIXTURE), fixture);
    expect(readFileSync(join(ROOT, GLAM_FIXTURE), 'utf8'), 'the fixture is out of date: run this test with UPDATE_SNIPPETS=1').toBe(fixture);
  });
});

describe('the SciPy snippets, run in python3', () => {
  it('all 12 orders × 2 frames', { timeout: 600_000 }, () => {
    const venv = pythonVenv('tests/python/requirements-euler.txt');
    if ('missing' in venv) throw new Error(`SciPy could not be installed, so its snippets are untested: ${venv.missing}`);
    const program = [
      'import json',
      'out = []',
      ...CASES.map((c) => `ns = {}\nexec(${JSON.stringify(eulerSnippets(c.order, c.frame, c.angles).scipy)}, ns)\nout.append([float(v) for v in ns['q']])`),
      'print(json.dumps(out))',
    ].join('\n');
    const quaternions = JSON.parse(execFileSync(venv.python, ['-c', program], { encoding: 'utf8' })) as number[][];
    expect(quaternions).toHaveLength(CASES.length);
    CASES.forEach((c, k) => expectSameQuaternion(c, quaternions[k], 'SciPy'));
  });
});

/** The Rust fixture: every case's glam snippet as a block giving its q, with its order, frame and angles. */
function glamFixture(): string {
  const indent = (code: string) => code.trimEnd().split('\n').map((line) => `            ${line}`).join('\n');
  const f64 = (x: number) => (/[.eE]/.test(String(x)) ? String(x) : `${x}.0`);
  const cases = CASES.map((c) => `        (
            "${c.order}", "${c.frame}", [${c.angles.map(f64).join(', ')}],
            {
${indent(eulerSnippets(c.order, c.frame, c.angles).glam)}
            q
            },
        ),`).join('\n');
  return `// Generated by tests/node/euler-snippets.test.ts (UPDATE_SNIPPETS=1) from the glam snippets of
// web/src/elements/euler/snippets.ts; that test fails when this file is not what the snippets
// are now. crate/tests/euler_snippets.rs runs them. Do not edit.
#[rustfmt::skip]
pub fn glam_snippets() -> Vec<(&'static str, &'static str, [f64; 3], glam::DQuat)> {
    vec![
${cases}
    ]
}
`;
}
