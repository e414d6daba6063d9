// The Python widget classes are generated from custom-elements.json (web/scripts/python-widgets.mjs):
// every element and attribute of the manifest gets its class and trait, a new element needs no
// Python written by hand, and the words Python checks are read from the manifest.
import fs from 'node:fs';
import { describe, expect, it } from 'vitest';
import { attributeKind, pythonModule, pythonName } from '../../web/scripts/python-widgets.mjs';
import { ELEMENT_REGISTRY } from '../../web/src/elements/registry.js';

const manifest = JSON.parse(fs.readFileSync(new URL('../../dist/custom-elements.json', import.meta.url), 'utf8'));

describe('the Python widgets generated from custom-elements.json', () => {
  it('names attributes as Python can: keywords and ipywidgets names get a trailing _', () => {
    expect(['axis', 'storage-key', 'from', 'layout', 'type'].map(pythonName)).toEqual(['axis', 'storage_key', 'from_', 'layout_', 'type']);
  });

  it('writes a class per registered element with a trait per attribute', () => {
    const { source, classes } = pythonModule(manifest, '0.1.0');
    expect(classes).toHaveLength(ELEMENT_REGISTRY.length);
    for (const element of manifest.modules.flatMap((m: { declarations?: unknown[] }) => m.declarations ?? [])) {
      expect(source, element.tagName).toContain(`_tag = traitlets.Unicode("${element.tagName}")`);
      for (const a of element.attributes) expect(source, `${element.tagName} ${a.name}`).toContain(`    ${pythonName(a.name)} = Attribute("${a.name}"`);
      for (const e of element.events ?? []) expect(source).toContain(`def on_${e.name.replace('quatlab-', '').replace(/-/g, '_')}(self`);
    }
  });

  it('makes a class for a new element from its manifest entry alone', () => {
    const euler = {
      kind: 'class', name: 'QuatlabEuler', tagName: 'quatlab-euler', description: 'Euler angles.',
      attributes: [{ name: 'order', type: { text: "'xyz' | 'zyx'" } }, { name: 'frame', description: '`"intrinsic"` (default) or `"extrinsic"`.' }, { name: 'angles' }],
      members: [{ kind: 'field', name: 'snippets', description: 'code' }, { kind: 'method', name: 'reset', signature: 'reset()' }],
      events: [{ name: 'quatlab-change' }],
    };
    const { source, classes } = pythonModule({ modules: [{ declarations: [euler] }] }, '0.1.0');
    expect(classes).toEqual(['Euler']);
    expect(source).toContain('class Euler(QuatlabWidget):');
    expect(source).toContain('order = Attribute("order", "enum", ["xyz","zyx"]');
    expect(source).toContain('frame = Attribute("frame", "enum", ["intrinsic","extrinsic"]');
    expect(source).toContain('snippets = Property(');
    expect(source).toContain('def reset(self) -> None:');
    expect(source).toContain('def on_change(self');
  });

  it('reads the words an attribute takes from its type, or from its description', () => {
    expect(attributeKind({ type: { text: 'boolean' } })).toEqual({ kind: 'boolean', values: [] });
    expect(attributeKind({ description: '(boolean) play on load.' }).kind).toBe('boolean');
    // Quoted words are the values; unquoted ones beside them (step names) are not.
    expect(attributeKind({ description: '`"rotate"` (default), `"half-angle"` (steps `split`, `result`).' })).toEqual({ kind: 'enum', values: ['rotate', 'half-angle'] });
    expect(attributeKind({ description: '`final` (default) or `steps`.' })).toEqual({ kind: 'enum', values: ['final', 'steps'] });
    // Without a default it is not a list of choices (compare="conjugate", or present and empty).
    expect(attributeKind({ description: '`"conjugate"` also shows q p q*.' }).kind).toBe('text');
    expect(attributeKind({ description: 'time: `"4s"` (default), `"2500ms"`.' }).kind).toBe('text');
  });
});
