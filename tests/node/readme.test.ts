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
