// The builder page's form as custom-elements.json gives it (web/site/builder-fields.ts), on
// the built manifest: when an attribute's description changes its wording, the field it
// gets must still be the right kind, with the values and default the description names.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { ELEMENT_TAGS } from '../../web/src/elements/registry.js';
import { describedDefault, elementHtml, fieldOf, scormPageHtml, type Field, type ManifestAttribute } from '../../web/site/builder-fields.js';
import { pageMastery, pageTitle } from '../../web/src/scorm/package.js';

const manifestFile = fileURLToPath(new URL('../../dist/custom-elements.json', import.meta.url));
const manifest = JSON.parse(readFileSync(manifestFile, 'utf8')) as { modules: { declarations: { tagName: string; attributes: ManifestAttribute[] }[] }[] };
const declarations = manifest.modules.flatMap((m) => m.declarations);
const field = (tag: string, name: string): Field => fieldOf(declarations.find((d) => d.tagName === tag)!.attributes.find((a) => a.name === name)!);
const summary = (f: Field) => ({ kind: f.kind, values: 'values' in f ? f.values : undefined, default: 'default' in f ? f.default : undefined });

describe('the builder form from custom-elements.json', () => {
  it('has every registered element, each with attributes and hide as a set of checkboxes', () => {
    expect(declarations.map((d) => d.tagName)).toEqual(ELEMENT_TAGS);
    for (const tag of ELEMENT_TAGS) {
      const hide = field(tag, 'hide');
      expect(hide.kind, tag).toBe('tokens');
      expect(summary(hide).values, tag).toContain('share');
    }
  });

  it('makes selects of the attributes whose description names the values, with their default', () => {
    expect(summary(field('quatlab-rotation', 'mode'))).toEqual({ kind: 'enum', values: ['rotate', 'compose', 'half-angle'], default: 'rotate' });
    expect(summary(field('quatlab-rotation', 'notation'))).toEqual({ kind: 'enum', values: ['hamilton', 'scalar-vector'], default: 'hamilton' });
    expect(summary(field('quatlab-slerp', 'path'))).toEqual({ kind: 'enum', values: ['shortest', 'long'], default: 'shortest' });
    expect(summary(field('quatlab-euler', 'frame'))).toEqual({ kind: 'enum', values: ['intrinsic', 'extrinsic'], default: 'intrinsic' });
    expect(summary(field('quatlab-exercise-set', 'mode'))).toEqual({ kind: 'enum', values: ['final', 'steps'], default: 'final' });
    const type = summary(field('quatlab-exercise', 'type'));
    expect(type.kind).toBe('enum');
    expect(type.values).toEqual(expect.arrayContaining(['multiply', 'rotate-vector', 'quaternion-to-axis-angle']));
    expect(type.default).toBe('rotate-vector');
  });

  it('makes boxes of the booleans and text fields of the rest, with the default the description states', () => {
    expect(field('quatlab-slerp', 'autoplay').kind).toBe('boolean');
    expect(summary(field('quatlab-rotation', 'axis'))).toEqual({ kind: 'text', values: undefined, default: '0 0 1' });
    expect(summary(field('quatlab-rotation', 'precision'))).toEqual({ kind: 'text', values: undefined, default: '4' });
    expect(summary(field('quatlab-exercise-set', 'mastery'))).toEqual({ kind: 'text', values: undefined, default: '0.8' });
    expect(summary(field('quatlab-slerp', 'duration')), 'a value with a number is not an enum').toEqual({ kind: 'text', values: undefined, default: '4s' });
    expect(summary(field('quatlab-exercise', 'seed'))).toEqual({ kind: 'text', values: undefined, default: undefined });
    expect(describedDefault('how many, 1 to 20. Default: one per type.'), 'a default in words is no value').toBeUndefined();
  });

  it("takes a manifest's type and default where it has them", () => {
    expect(summary(fieldOf({ name: 'size', type: { text: "'small' | 'large'" }, default: "'small'" }))).toEqual({ kind: 'enum', values: ['small', 'large'], default: 'small' });
    expect(fieldOf({ name: 'open', type: { text: 'boolean' } }).kind).toBe('boolean');
  });
});

describe('the texts the builder hands out', () => {
  it('escapes attribute values and writes an empty one bare', () => {
    expect(elementHtml('quatlab-slerp', { to: '"><script>', autoplay: '' })).toBe('<quatlab-slerp to="&quot;&gt;&lt;script&gt;" autoplay>This widget needs JavaScript.</quatlab-slerp>');
  });

  it("packages a page whose <title> and set's mastery the command reads as the builder gave them", () => {
    const page = scormPageHtml('Week 3 & 4 <quiz>', 'quatlab-exercise-set', { types: 'multiply', mastery: '0.7' });
    expect(pageTitle(page)).toBe('Week 3 & 4 <quiz>');
    expect(pageMastery(page)).toBe(0.7);
  });
});
