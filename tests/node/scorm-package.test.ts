// SCORM packages (web/src/scorm/package.ts): each imsmanifest.xml validated against the ADL
// schemas of its version with xmllint (tests/fixtures/scorm-xsd/), the traps other tools fell
// into, the page kept as written, and the command's reading of a page's local files.
import { mkdtempSync, mkdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { strFromU8, unzipSync } from 'fflate';
import { afterAll, describe, expect, it } from 'vitest';
import { BRIDGE_FILE, EMBED_FILE, MANIFEST_FILE, buildScormPackage, manifestIdentifier, pageMastery, scormManifest, withRuntime, type ScormVersion } from '../../web/src/scorm/package.js';
import { localFiles } from '../../web/src/scorm/local-files.js';
import { readScormArguments } from '../../web/src/scorm/command.js';
import { QuatError } from '../../web/src/index.js';
import { schemaErrors } from '../fixtures/scorm-xsd/validate.js';

const PAGE = `<!doctype html>
<html lang="en">
<head><meta charset="utf-8"><title>Week 1 &amp; 2: quaternions</title></head>
<body>
  <h1>Rotate a vector</h1>
  <!-- a note for the author -->
  <quatlab-exercise type="rotate-vector" seed="7">This widget needs JavaScript.</quatlab-exercise>
</body>
</html>
`;
const RUNTIME = { [EMBED_FILE]: new TextEncoder().encode('/* bundle */'), [BRIDGE_FILE]: new TextEncoder().encode('/* bridge */') };
const unpack = (zip: Uint8Array) => unzipSync(zip);

// xmllint-wasm starts a worker and compiles its .wasm for each validation: ~1 s, more on a busy machine.
describe('SCORM manifests against the ADL schemas', () => {
  for (const version of ['1.2', '2004'] as const) {
    it(`SCORM ${version}: the built package's imsmanifest.xml is valid (and strictly so)`, async () => {
      const files = { ...RUNTIME, 'img/a b.png': new Uint8Array([1, 2, 3]) };
      const zip = unpack(buildScormPackage({ page: PAGE, files, version, mastery: 0.75 }));
      const manifest = strFromU8(zip[MANIFEST_FILE]);
      expect(await schemaErrors(manifest, version)).toEqual([]);
      expect(await schemaErrors(manifest, version, true)).toEqual([]);
      expect(manifest).toContain(`<schemaversion>${version === '1.2' ? '1.2' : '2004 4th Edition'}</schemaversion>`);
    });

    it(`SCORM ${version}: the validation can fail (a manifest with no resources is refused)`, async () => {
      const manifest = scormManifest({ version, title: 't', mastery: 0.8, launch: 'index.html', files: ['index.html'] }).replace(/<resources>[^]*<\/resources>/, '');
      expect((await schemaErrors(manifest, version)).join('\n')).toMatch(/resources/);
    });
  }
});

describe('SCORM traps', () => {
  it('1.2 spells the resource attribute adlcp:scormtype, 2004 adlcp:scormType: the other spelling fails the schema', async () => {
    const m12 = scormManifest({ version: '1.2', title: 't', mastery: 0.8, launch: 'index.html', files: ['index.html'] });
    const m2004 = scormManifest({ version: '2004', title: 't', mastery: 0.8, launch: 'index.html', files: ['index.html'] });
    expect(m12).toContain('adlcp:scormtype="sco"');
    expect(m2004).toContain('adlcp:scormType="sco"');
    expect((await schemaErrors(m12.replace('adlcp:scormtype', 'adlcp:scormType'), '1.2')).join('\n')).toMatch(/scormType/);
    expect((await schemaErrors(m2004.replace('adlcp:scormType', 'adlcp:scormtype'), '2004', true)).join('\n')).toMatch(/scormtype/);
  });

  it('Moodle: the organization\'s root item is a cluster, not launchable; its one child is the SCO whose href is the launch page (exelearning#2222)', () => {
    for (const version of ['1.2', '2004'] as const) {
      const manifest = strFromU8(unpack(buildScormPackage({ page: PAGE, files: RUNTIME, version, launch: 'quiz.html' }))[MANIFEST_FILE]);
      const organization = /<organization [^>]*>([^]*)<\/organization>/.exec(manifest)![1];
      const items = [...organization.matchAll(/<item ([^>]*)>/g)].map((m) => m[1]);
      expect(items.length, version).toBe(2);
      expect(items[0], 'the root item has no resource').not.toMatch(/identifierref/);
      expect(items[1]).toMatch(/identifierref="RES-1"/);
      const resources = [...manifest.matchAll(/<resource ([^>]*)>/g)].map((m) => m[1]);
      expect(resources.length, 'one SCO').toBe(1);
      expect(resources[0]).toMatch(/identifier="RES-1" type="webcontent" adlcp:scorm[tT]ype="sco" href="quiz.html"/);
    }
  });

  it('the manifest identifier stays the same when the same page is packaged again, edited (exelearning#1785)', () => {
    const id = (page: string, version: ScormVersion, title?: string) => /<manifest identifier="([^"]+)"/.exec(strFromU8(unpack(buildScormPackage({ page, files: RUNTIME, version, title }))[MANIFEST_FILE]))![1];
    const first = id(PAGE, '1.2');
    expect(first).toBe(manifestIdentifier('Week 1 & 2: quaternions'));
    expect(id(PAGE.replace('Rotate a vector', 'Rotate a vector with q'), '1.2'), 'a typo fixed in the text').toBe(first);
    expect(id(PAGE, '2004'), 'the other version').toBe(first);
    expect(id(PAGE, '1.2', 'Week 3'), 'another title is another activity').not.toBe(first);
    expect(first).toMatch(/^quatlab-[0-9a-f]{16}$/);
  });
});

describe('the package', () => {
  it('keeps the page as written, with the bridge and the bundle added at the end of the head', () => {
    const zip = unpack(buildScormPackage({ page: PAGE, files: RUNTIME, version: '1.2', mastery: 0.9 }));
    expect(Object.keys(zip)).toEqual([MANIFEST_FILE, 'index.html', EMBED_FILE, BRIDGE_FILE]);
    const page = strFromU8(zip['index.html']);
    const added = `<script src="${BRIDGE_FILE}" data-scorm="1.2" data-mastery="0.9"></script>\n<script src="${EMBED_FILE}"></script>\n`;
    expect(page).toBe(PAGE.replace('</head>', `${added}</head>`));
  });

  it('adds neither script to a page that loads its own bundle and bridge, and then needs no runtime files', () => {
    const own = PAGE.replace('</head>', `<script src="js/quatlab-embed.js" type="module"></script><script src="./${BRIDGE_FILE}" data-scorm="2004"></script></head>`);
    expect(withRuntime(own, '2004', 0.8)).toBe(own);
    const zip = unpack(buildScormPackage({ page: own, files: { 'js/quatlab-embed.js': new Uint8Array([1]), [BRIDGE_FILE]: new Uint8Array([2]) }, version: '2004' }));
    expect(strFromU8(zip['index.html'])).toBe(own);
  });

  it("takes a set's mastery attribute as the command's default mastery", () => {
    expect(pageMastery('<quatlab-exercise-set types="multiply" mastery="0.9"></quatlab-exercise-set>')).toBe(0.9);
    expect(pageMastery('<quatlab-exercise-set mastery="90"></quatlab-exercise-set>')).toBeUndefined();
    expect(pageMastery(PAGE)).toBeUndefined();
  });

  it('gives the same bytes for the same inputs', () => {
    const a = buildScormPackage({ page: PAGE, files: RUNTIME, version: '2004' });
    const b = buildScormPackage({ page: PAGE, files: { [BRIDGE_FILE]: RUNTIME[BRIDGE_FILE], [EMBED_FILE]: RUNTIME[EMBED_FILE] }, version: '2004' });
    expect(Buffer.from(a).equals(Buffer.from(b))).toBe(true);
  });

  it('refuses bad input with a QuatError: a version, a mastery, a path outside the package, a missing bundle', () => {
    const refused = (f: () => unknown) => {
      try {
        f();
      } catch (e) {
        return e instanceof QuatError ? e.code : 'not a QuatError';
      }
      return 'accepted';
    };
    expect(refused(() => buildScormPackage({ page: PAGE, files: RUNTIME, version: '2004 3rd' as ScormVersion }))).toBe('INVALID_ARGUMENT');
    expect(refused(() => buildScormPackage({ page: PAGE, files: RUNTIME, version: '1.2', mastery: 80 }))).toBe('INVALID_ARGUMENT');
    expect(refused(() => buildScormPackage({ page: PAGE, files: { ...RUNTIME, '../x.js': new Uint8Array() }, version: '1.2' }))).toBe('INVALID_ARGUMENT');
    expect(refused(() => buildScormPackage({ page: PAGE, files: { [EMBED_FILE]: RUNTIME[EMBED_FILE] }, version: '1.2' }))).toBe('INVALID_ARGUMENT');
    expect(refused(() => readScormArguments(['p.html', '--out', 'x.zip', '--scorm', '2004v4']))).toBe('INVALID_ARGUMENT');
    expect(refused(() => readScormArguments(['p.html', '--out', 'x.zip', '--mastery', '80']))).toBe('INVALID_ARGUMENT');
    expect(readScormArguments(['p.html', '--out=x.zip', '--scorm', '2004', '--title', 'T', '--mastery', '0.5'])).toEqual({ page: 'p.html', out: 'x.zip', version: '2004', title: 'T', mastery: 0.5 });
  });
});

describe("a page's local files", () => {
  const dir = mkdtempSync(path.join(tmpdir(), 'quatlab-scorm-files-'));
  afterAll(() => rmSync(dir, { recursive: true, force: true }));
  const write = (name: string, text: string) => {
    mkdirSync(path.dirname(path.join(dir, name)), { recursive: true });
    writeFileSync(path.join(dir, name), text);
  };

  it('are what its tags, styles and style sheets reference, and the pages it links; other sites are left and reported', () => {
    write('page.html', `<link rel="stylesheet" href="css/site.css"><img src="img/a%20b.png" srcset="img/a%20b.png 1x, img/big.png 2x">
      <a href="more.html#top">more</a> <a href="https://example.org/">web</a> <a href="#x">here</a> <img src="data:,">
      <div style="background: url('img/bg.png')"></div><!-- <img src="gone.png"> -->
      <script src="${EMBED_FILE}"></script>`);
    write('css/site.css', '@import "fonts.css"; body { background: url(../img/bg.png) } /* url(nothing.png) */');
    write('css/fonts.css', '@font-face { src: url("f.woff2") }');
    write('css/f.woff2', 'font');
    for (const f of ['img/a b.png', 'img/big.png', 'img/bg.png']) write(f, 'png');
    write('more.html', '<img src="img/more.png">');
    write('img/more.png', 'png');
    const { files, remote } = localFiles(path.join(dir, 'page.html'), [EMBED_FILE]);
    expect([...files.keys()].sort()).toEqual(['css/f.woff2', 'css/fonts.css', 'css/site.css', 'img/a b.png', 'img/bg.png', 'img/big.png', 'img/more.png', 'more.html']);
    expect(remote).toEqual(['https://example.org/']);
  });

  it('refuse a missing file, one outside the page\'s folder and a root-relative reference, naming them', () => {
    write('sub/p1.html', '<img src="missing.png">');
    write('sub/p2.html', '<img src="../img/bg.png">');
    write('sub/p3.html', '<img src="/img/bg.png">');
    const message = (name: string) => {
      try {
        localFiles(path.join(dir, name));
      } catch (e) {
        return e instanceof QuatError ? e.message : String(e);
      }
      return 'accepted';
    };
    expect(message('sub/p1.html')).toMatch(/p1\.html: "missing\.png": no such file/);
    expect(message('sub/p2.html')).toMatch(/"\.\.\/img\/bg\.png" is outside the page's folder/);
    expect(message('sub/p3.html')).toMatch(/"\/img\/bg\.png" starts at the web server's root/);
  });
});
