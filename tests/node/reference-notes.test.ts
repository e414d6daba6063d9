// The element references' notes (the words of a TSDoc list that are not names, such as
// "and the shared theme's properties") read as a sentence on the docs site.
import { describe, expect, it } from 'vitest';
import { elementsManifest, renderElementHtml } from '../../web/scripts/reference.mjs';

const manifest = elementsManifest(); // one TypeScript program for the three

describe('element reference notes', () => {
  it.each(['quatlab-rotation', 'quatlab-slerp', 'quatlab-exercise'])('%s: no "also and"', (tag) => {
    const notes = [...renderElementHtml(tag, manifest).matchAll(/<p class="reference-note">([^<]*)<\/p>/g)].map((m) => m[1]);
    for (const note of notes) expect(note, `${tag}: ${note}`).toMatch(/^[A-Z][\w ]+: also (?!and |or )/);
  });

  it('the slerp page says its CSS custom properties include the theme\'s', () => {
    expect(renderElementHtml('quatlab-slerp', manifest)).toContain('CSS custom properties: also the shared theme\'s properties.');
  });
});
