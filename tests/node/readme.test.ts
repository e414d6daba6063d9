// The README's API example is run against the built dist/, and must print what it says.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { expect, it } from 'vitest';

const root = new URL('../../', import.meta.url);

it('the README example prints what its comments say', () => {
  const readme = readFileSync(new URL('README.md', root), 'utf8');
  const example = /## Using the API\s+```js\n([\s\S]*?)```/.exec(readme)?.[1];
  expect(example, 'README has a js example under "Using the API"').toBeTruthy();
  const expected = [...example!.matchAll(/\/\/ → (.*)$/gm)].map((m) => m[1]);
  expect(expected.length, 'the example states its output').toBeGreaterThan(3);
  const dist = pathToFileURL(join(new URL('dist/index.js', root).pathname)).href;
  const file = join(mkdtempSync(join(tmpdir(), 'quatlab-readme-')), 'example.mjs');
  writeFileSync(file, example!.replace("from 'quatlab'", `from '${dist}'`));
  const printed = execFileSync(process.execPath, [file], { encoding: 'utf8' }).trimEnd().split('\n');
  expect(printed).toEqual(expected);
});

it("the README's links to its own sections and files lead somewhere", () => {
  const readme = readFileSync(new URL('README.md', root), 'utf8');
  // GitHub's anchors: lower case, punctuation dropped, spaces as hyphens.
  const anchors = [...readme.matchAll(/^#+ (.*)$/gm)].map((m) => m[1].toLowerCase().replace(/[^\p{L}\p{N} -]/gu, '').replace(/ /g, '-'));
  const links = [...readme.matchAll(/\]\(([^)\s]+)\)/g)].map((m) => m[1]).filter((href) => !/^https?:/.test(href));
  expect(links.length, 'the contents links its sections').toBeGreaterThan(10);
  for (const href of links) {
    if (href.startsWith('#')) expect(anchors, href).toContain(href.slice(1));
    else expect(existsSync(new URL(href, root)), href).toBe(true);
  }
});

it("the README's instanced-mesh recipe leaves the mesh its matrices, three.js's compose of each, and re-taking the view works as it says", async () => {
  const readme = readFileSync(new URL('README.md', root), 'utf8');
  const recipe = /Instanced meshes:[\s\S]*?```js\n([\s\S]*?)```/.exec(readme)?.[1];
  expect(recipe, 'README has the recipe').toBeTruthy();
  const THREE = await import('three');
  const quatlab = await import('../../web/src/index.js');
  await quatlab.init();
  const count = 5;
  const points = Array.from({ length: count }, (_, i) => new THREE.Vector3(i, -i, 2 * i));
  const quaternions = Array.from({ length: count }, (_, i) => new THREE.Quaternion(i, 1, -2, 3)); // not unit: the recipe normalizes
  const sizes = Array.from({ length: count }, (_, i) => [1 + i, 2, 0.5]);
  const mesh = new THREE.InstancedMesh(new THREE.BufferGeometry(), new THREE.MeshBasicMaterial(), count);
  // The recipe as a function of the names it uses (its import line gives the package's), handing back its matrices.
  const names = ['QuaternionBuffer', 'Vector3Buffer', 'Matrix4Buffer', 'composeMatrixBuffer', 'normalizeBuffer'] as const;
  const body = `${recipe!.replace(/^import .*$/m, '')}\nreturn matrices;`;
  const run = new Function('THREE', 'points', 'quaternions', 'sizes', 'mesh', ...names, body) as (...args: unknown[]) => InstanceType<typeof quatlab.Matrix4Buffer>;
  const matrices = run(THREE, points, quaternions, sizes, mesh, ...names.map((n) => quatlab[n]));
  const expectComposed = () => {
    for (let i = 0; i < count; i++) {
      const expected = new THREE.Matrix4().compose(points[i], quaternions[i].clone().normalize(), new THREE.Vector3(...sizes[i]));
      const got = new THREE.Matrix4();
      mesh.getMatrixAt(i, got);
      got.elements.forEach((e, k) => expect(e, `instance ${i}, element ${k}`).toBeCloseTo(expected.elements[k], 5));
    }
  };
  expectComposed();
  // Another buffer made and freed elsewhere: the mesh's view reads as empty, as the README says, until taken again.
  quatlab.QuaternionBuffer.from([0, 0, 0, 1]).free();
  expect(mesh.instanceMatrix.array.length).toBe(0);
  mesh.instanceMatrix.array = matrices.array();
  expectComposed();
});
