// Every HTML sample on the docs site, rendered: each element in it loads and shows its
// content without an inline error (or with one, where the sample is about a bad attribute),
// and nothing logs an error. iframe samples are mounted the way embed.html mounts them.
// Also: each element's generated reference lists every attribute the element observes.
import { afterEach, beforeAll, describe, expect, it, vi } from 'vitest';
import { init } from '../../web/src/index.js';
import '../../web/src/elements.js';
import { ELEMENT_TAGS, type ElementTag } from '../../web/src/elements/registry.js';
import { mountEmbed } from '../../web/src/elements/shared/share.js';
import { readyOrRefused } from './page.js';

const pages = import.meta.glob('../../web/site/*.html', { query: '?raw', import: 'default', eager: true }) as Record<string, string>;

interface Sample { page: string; code: string; expectAlert: boolean }
const samples: Sample[] = Object.entries(pages).flatMap(([file, html]) => {
  const doc = new DOMParser().parseFromString(html, 'text/html');
  return [...doc.querySelectorAll('pre > code')]
    .filter((code) => (code.className || 'language-html') === 'language-html')
    .map((code) => ({ page: file.split('/').pop()!, code: code.textContent ?? '', expectAlert: code.getAttribute('data-expect') === 'alert' }));
});

// What each registered element exposes once the core has loaded and it has computed something.
const READY: Record<ElementTag, string> = { 'quatlab-rotation': 'derivation', 'quatlab-slerp': 'trace', 'quatlab-exercise': 'exercise', 'quatlab-exercise-set': 'result', 'quatlab-hypersphere': 'points', 'quatlab-euler': 'snippets' };

const errors = vi.spyOn(console, 'error');
beforeAll(() => init());
afterEach(() => {
  document.body.replaceChildren();
  localStorage.clear();
});

describe('site HTML samples', () => {
  it('exist on several pages', () => {
    expect(new Set(samples.map((s) => s.page)).size).toBeGreaterThan(3);
  });

  it.each(samples.map((s) => [`${s.page}: ${s.code.slice(0, 90).replace(/\s+/g, ' ')}`, s] as const))('%s', async (_, s) => {
    const container = document.createElement('div');
    document.body.append(container);
    const iframe = /<iframe[^>]*src="([^"]+)"/.exec(s.code);
    if (iframe) {
      // The sample's own URL, as embed.html would read it (the test page is not embed.html).
      expect(new URL(iframe[1], location.href).pathname.endsWith('/embed.html'), 'the iframe shows embed.html').toBe(true);
      expect(mountEmbed(new URL(iframe[1], location.href).search, container), 'embed.html knows the widget').toBeDefined();
    } else {
      // Our own samples (script tags in them do not run here; the elements are already registered).
      container.innerHTML = s.code;
    }
    const elements = [...container.querySelectorAll<HTMLElement>(ELEMENT_TAGS.join(','))];
    expect(elements.length, 'the sample shows a quatlab element').toBeGreaterThan(0);
    for (const el of elements) {
      const ready = READY[el.localName as ElementTag];
      // A sample about a bad attribute may show nothing derived (a refused value with no good one before it).
      const computed = (e: HTMLElement) => (e as unknown as Record<string, unknown>)[ready];
      await expect.poll(() => (s.expectAlert ? readyOrRefused(computed)(el) : computed(el)), { message: `${el.localName}.${ready}` }).toBeDefined();
      const alert = [...el.shadowRoot!.querySelectorAll('[role="alert"]')].map((a) => a.textContent ?? '').join('').trim();
      if (s.expectAlert) expect(alert, 'the bad attribute is reported').not.toBe('');
      else expect(alert, 'no inline error').toBe('');
    }
    expect(errors, 'no console errors').not.toHaveBeenCalled();
  });
});

interface Decl { tagName: string; attributes: { name: string }[]; cssParts: { name: string }[]; cssProperties: { name: string }[] }
async function declarations(): Promise<Decl[]> {
  const manifest = (await (await fetch('/dist/custom-elements.json')).json()) as { modules: { declarations: Decl[] }[] };
  return manifest.modules.flatMap((m) => m.declarations);
}

describe('the generated element reference', () => {
  it('lists every part each element shows', async () => {
    const decls = await declarations();
    for (const tag of ELEMENT_TAGS) {
      const el = document.createElement(tag);
      document.body.append(el);
      await expect.poll(() => (el as unknown as Record<string, unknown>)[READY[tag]]).toBeDefined();
      const parts = new Set([...el.shadowRoot!.querySelectorAll('[part]')].flatMap((p) => p.getAttribute('part')!.split(/\s+/)));
      expect(parts.size, `${tag} has parts`).toBeGreaterThan(3);
      const documented = decls.find((d) => d.tagName === tag)!.cssParts.map((p) => p.name);
      expect([...parts].filter((p) => !documented.includes(p)), `${tag}: parts without a @csspart`).toEqual([]);
      el.remove();
    }
  });

  // The other elements' TSDoc refers to "the shared theme" for these; <quatlab-rotation>
  // lists each one, so its page must show every custom property its styles read.
  it('lists every CSS custom property <quatlab-rotation> reads', async () => {
    const decl = (await declarations()).find((d) => d.tagName === 'quatlab-rotation')!;
    const el = document.createElement('quatlab-rotation');
    document.body.append(el);
    const css = el.shadowRoot!.adoptedStyleSheets.flatMap((sheet) => [...sheet.cssRules].map((r) => r.cssText)).join('\n');
    const used = new Set([...css.matchAll(/var\((--quatlab-[\w-]+)/g)].map((m) => m[1]));
    expect(used.size, 'the styles read custom properties').toBeGreaterThan(5);
    const documented = decl.cssProperties.map((p) => p.name);
    expect([...used].filter((p) => !documented.includes(p)), 'custom properties without a @cssproperty').toEqual([]);
  });

  it('lists every attribute each element observes', async () => {
    const manifest = { modules: [{ declarations: await declarations() }] };
    for (const tag of ELEMENT_TAGS) {
      const decl = manifest.modules.flatMap((m) => m.declarations).find((d) => d.tagName === tag);
      expect(decl, `${tag} is in dist/custom-elements.json`).toBeDefined();
      const observed = (customElements.get(tag) as unknown as { observedAttributes: string[] }).observedAttributes;
      const documented = decl!.attributes.map((a) => a.name);
      expect(observed.filter((a) => !documented.includes(a)), `${tag}: observed attributes without an @attr`).toEqual([]);
    }
  });
});
