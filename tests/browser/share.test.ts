// The "copy link" / "copy embed code" helper and the embed page's mounting: the link carries
// the widget's whole state, user edits included, and mounting it shows the same result.
import { userEvent } from 'vitest/browser';
import { afterEach, beforeAll, describe, expect, it, vi } from 'vitest';
import { init } from '../../web/src/index.js';
import '../../web/src/elements.js';
import type { QuatlabExercise, QuatlabRotation, QuatlabSlerp } from '../../web/src/elements.js';
import { ELEMENT_REGISTRY } from '../../web/src/elements/registry.js';
import { embedCode, embedUrl, mountEmbed } from '../../web/src/elements/shared/share.js';
import { thrown } from '../node/thrown.js';
import { mount } from './page.js';

const errors = vi.spyOn(console, 'error');
beforeAll(() => init());
afterEach(() => {
  document.body.replaceChildren();
  expect(errors, 'no console errors').not.toHaveBeenCalled();
});

async function ready(el: QuatlabRotation): Promise<QuatlabRotation> {
  await expect.poll(() => el.derivation).toBeDefined();
  return el;
}

const BASE = 'https://example.org/quatlab/embed.html';

/** Runs `fn` with embed.html at BASE (the page's <meta name="quatlab-embed-page">). */
async function withEmbedPage(fn: () => Promise<void>): Promise<void> {
  const meta = document.createElement('meta');
  meta.name = 'quatlab-embed-page';
  meta.content = BASE;
  document.head.append(meta);
  try {
    await fn();
  } finally {
    meta.remove();
  }
}

/** Clicks the element's share button `label` and returns what it wrote to the clipboard. */
async function copied(el: HTMLElement, label: 'Copy link' | 'Copy embed code'): Promise<string> {
  const button = [...el.shadowRoot!.querySelectorAll('button')].find((b) => b.textContent === label);
  expect(button, `<${el.localName}> has a ${label} button`).toBeTruthy();
  let text = '';
  const spy = vi.spyOn(navigator.clipboard, 'writeText').mockImplementation(async (value) => { text = value; });
  try {
    button!.click();
    await expect.poll(() => text, { message: `${label} wrote to the clipboard` }).not.toBe('');
  } finally {
    spy.mockRestore();
  }
  return text;
}

/** What the element's share controls say. */
const statusOf = (el: HTMLElement) => el.shadowRoot!.querySelector('.share-status')!.textContent;

/** The iframe of an embed code: its src, title and height (parsed, not pattern-matched). */
function iframeOf(code: string): HTMLIFrameElement {
  const doc = new DOMParser().parseFromString(code, 'text/html');
  expect(doc.body.children, 'the embed code is one element').toHaveLength(1);
  const iframe = doc.body.firstElementChild as HTMLIFrameElement;
  expect(iframe.localName).toBe('iframe');
  return iframe;
}

/** Shows the link as embed.html would, in a fresh container. */
function mountLink(link: string): HTMLElement {
  const main = document.createElement('main');
  document.body.append(main);
  const el = mountEmbed(new URL(link).search, main);
  expect(el, 'embed.html knows the widget').toBeDefined();
  return el!;
}

describe('share.ts', () => {
  it('embedUrl puts the widget and every attribute in the query, and leaves out nulls', () => {
    const url = new URL(embedUrl('quatlab-rotation', { axis: '0 0 1', angle: '90deg', layout: null }, BASE));
    expect(url.origin + url.pathname).toBe(BASE);
    expect([...url.searchParams]).toEqual([['widget', 'rotation'], ['axis', '0 0 1'], ['angle', '90deg']]);
  });

  it('embedCode escapes what it quotes, so a hostile value cannot close the attribute', () => {
    const code = embedCode('quatlab-rotation', { axis: '"><script>alert(1)</script>' }, { base: BASE, title: 'a "b"' });
    const iframe = new DOMParser().parseFromString(code, 'text/html').querySelector('iframe')!;
    expect(iframe.parentElement!.querySelectorAll('script'), 'no script element from the value').toHaveLength(0);
    expect(new URL(iframe.src).searchParams.get('axis')).toBe('"><script>alert(1)</script>');
    expect(iframe.title).toBe('a "b"');
  });

  it('embedCode refuses a height that is not a whole number of pixels, rather than write it into the snippet', () => {
    for (const height of ['1" onload="alert(1)', 0, -5, 1.5, Number.NaN, Infinity, 1e6, 10n, {}] as unknown[]) {
      const e = thrown(() => embedCode('quatlab-rotation', {}, { base: BASE, height: height as number }));
      expect(e.code, `height ${String(height)}`).toBe('INVALID_ARGUMENT');
      expect(e.message, 'the message names the option').toContain('height');
    }
    expect(thrown(() => embedCode('quatlab-rotation', {}, { base: BASE, height: '1" onload="alert(1)' as unknown as number })).message).toContain('"1\\" onload=');
    expect(iframeOf(embedCode('quatlab-rotation', {}, { base: BASE, height: 480 })).getAttribute('height')).toBe('480');
    expect(thrown(() => embedCode('quatlab-rotation', {}, { base: BASE, title: 5 as unknown as string })).code).toBe('INVALID_ARGUMENT');
  });

  it('embedUrl refuses a base that is not http(s) or relative, and a tag that is not quatlab\'s', () => {
    for (const base of ['javascript:alert(1)', 'JavaScript:alert(1)//embed.html', 'data:text/html,<script>alert(1)</script>', 'file:///etc/embed.html', 'blob:https://example.org/x', 'ftp://example.org/embed.html']) {
      const e = thrown(() => embedUrl('quatlab-rotation', {}, base));
      expect(e.code, base).toBe('INVALID_ARGUMENT');
      expect(e.message, 'the message names the base').toContain(JSON.stringify(base).slice(0, 20));
      expect(thrown(() => embedCode('quatlab-rotation', {}, { base })).code, `embedCode with ${base}`).toBe('INVALID_ARGUMENT');
    }
    expect(thrown(() => embedUrl('quatlab-rotation', {}, new URL('javascript:alert(1)'))).code).toBe('INVALID_ARGUMENT');
    // Relative to the page, as a link in its own markup would be.
    expect(embedUrl('quatlab-rotation', {}, 'embed.html')).toBe(new URL('embed.html?widget=rotation', document.baseURI).href);
    expect(new URL(embedUrl('quatlab-rotation', {}, 'http://example.org/e.html')).protocol).toBe('http:');
    expect(thrown(() => embedUrl('script', {}, BASE)).code).toBe('INVALID_ARGUMENT');
  });

  it('mountEmbed sets observed parameters as attributes, never as HTML, and ignores others', async () => {
    const main = document.createElement('main');
    document.body.append(main);
    const el = mountEmbed('?widget=rotation&axis=0+0+1&angle=90deg&vector=1+0+0&onclick=alert(1)&foo=%3Cb%3E', main) as QuatlabRotation;
    expect(el.localName).toBe('quatlab-rotation');
    expect(el.getAttributeNames().sort()).toEqual(['angle', 'axis', 'vector']);
    await ready(el);
    expect(el.derivation!.result.map((c) => +c.toFixed(9))).toEqual([0, 1, 0]);
  });

  it('every registered element has its widget name in links, and embed.html shows it from that name', () => {
    const main = document.createElement('main');
    document.body.append(main);
    for (const { tag, widget } of ELEMENT_REGISTRY) {
      expect(new URL(embedUrl(tag, {}, BASE)).searchParams.get('widget'), tag).toBe(widget);
      expect(mountEmbed(`?widget=${widget}`, main)?.localName, widget).toBe(tag);
    }
    // A quatlab-looking tag that no element has would make a link embed.html cannot show.
    expect(thrown(() => embedUrl('quatlab-dual-quaternion', {}, BASE)).code).toBe('INVALID_ARGUMENT');
    mountEmbed('?widget=dual-quaternion', main);
    expect(main.querySelector('[role="alert"]')!.textContent).toBe(`Unknown widget "dual-quaternion". Use widget=${ELEMENT_REGISTRY.map((e) => e.widget).join(', ')}.`);
  });

  it('mountEmbed reports an unknown widget as text', () => {
    const main = document.createElement('main');
    document.body.append(main);
    expect(mountEmbed('?widget=%3Cimg%20src%3Dx%3E', main)).toBeUndefined();
    expect(main.querySelector('img'), 'the name is not parsed as HTML').toBeNull();
    expect(main.querySelector('[role="alert"]')!.textContent).toContain('Unknown widget "<img src=x>"');
  });

  it("<quatlab-rotation>'s Copy link carries the user's edits, and the link reproduces the result", async () => {
    const meta = document.createElement('meta');
    meta.name = 'quatlab-embed-page';
    meta.content = BASE;
    document.head.append(meta);
    try {
      const el = document.createElement('quatlab-rotation');
      el.setAttribute('axis', '1 1 1');
      el.setAttribute('angle', '120deg');
      el.setAttribute('precision', '3');
      document.body.append(el);
      await ready(el);
      // A user edit that no attribute records: v = (0, 2, 0).
      const field = (name: string) => el.shadowRoot!.querySelector<HTMLInputElement>(`input[name="${name}"]`)!;
      field('v-x').value = '0';
      field('v-y').value = '2';
      field('v-y').dispatchEvent(new Event('input', { bubbles: true }));
      const expected = el.derivation!.result;
      const button = [...el.shadowRoot!.querySelectorAll('button')].find((b) => b.textContent === 'Copy link')!;
      expect(button, 'a Copy link button').toBeTruthy();
      let copied = '';
      const spy = vi.spyOn(navigator.clipboard, 'writeText').mockImplementation(async (text) => { copied = text; });
      button.click();
      await expect.poll(() => copied).not.toBe('');
      spy.mockRestore();
      const url = new URL(copied);
      expect(url.origin + url.pathname).toBe(BASE);
      expect(Object.fromEntries(url.searchParams)).toMatchObject({ widget: 'rotation', axis: '1 1 1', angle: '120deg', vector: '0 2 0', precision: '3' });
      const main = document.createElement('main');
      document.body.append(main);
      const copy = await ready(mountEmbed(url.search, main) as QuatlabRotation);
      copy.derivation!.result.forEach((c, i) => expect(c).toBeCloseTo(expected[i], 12));
    } finally {
      meta.remove();
    }
  });

  it('falls back to a selected read-only field when the clipboard is refused', async () => {
    // (embed.html is not beside share.ts in the source tree: name one, as a page would.)
    await withEmbedPage(async () => {
      const el = document.createElement('quatlab-rotation');
      document.body.append(el);
      await ready(el);
      const spy = vi.spyOn(navigator.clipboard, 'writeText').mockRejectedValue(new DOMException('denied', 'NotAllowedError'));
      const button = [...el.shadowRoot!.querySelectorAll('button')].find((b) => b.textContent === 'Copy embed code')!;
      button.click();
      const text = el.shadowRoot!.querySelector<HTMLInputElement>('.share-text')!;
      await expect.poll(() => text.hidden).toBe(false);
      spy.mockRestore();
      expect(text.value).toMatch(/^<iframe src="[^"]*embed\.html\?widget=rotation&amp;axis=0\+0\+1&amp;angle=90deg/);
    });
  });
  it("<quatlab-slerp>'s Copy link carries u, the path, compare, loop, duration and a dragged end; the link shows the same q(u)", async () => {
    await withEmbedPage(async () => {
      const el = document.createElement('quatlab-slerp');
      el.setAttribute('from', 'axis 1 0 0 angle 60deg');
      el.setAttribute('to', 'euler 90deg 0 45deg ZYX');
      el.setAttribute('duration', '2.5s');
      el.setAttribute('compare', 'nlerp');
      document.body.append(el);
      await expect.poll(() => el.trace).toBeDefined();
      // User changes that no attribute records: u, the path, loop, and q₂ turned from the keyboard.
      const $ = <T extends Element>(s: string) => el.shadowRoot!.querySelector(s) as T;
      const slider = $<HTMLInputElement>('input[name="u"]');
      slider.value = '0.37';
      slider.dispatchEvent(new Event('input', { bubbles: true }));
      $<HTMLInputElement>('input[name="shortest"]').click();
      $<HTMLInputElement>('input[name="loop"]').click();
      $<HTMLInputElement>('input[name="drag"][value="to"]').click();
      const given = el.to;
      $<HTMLCanvasElement>('canvas').focus();
      await userEvent.keyboard('{ArrowLeft}');
      expect(el.to.sameRotation(given, 1e-6), 'q₂ was turned').toBe(false);
      expect(el.path).toBe('long');
      const link = await copied(el, 'Copy link');
      const url = new URL(link);
      expect(url.origin + url.pathname).toBe(BASE);
      const params = Object.fromEntries(url.searchParams);
      expect(params, 'the state, with from in the author’s notation').toEqual({
        widget: 'slerp',
        from: 'axis 1 0 0 angle 60deg',
        to: `${el.to.w} ${el.to.x} ${el.to.y} ${el.to.z}`,
        u: '0.37',
        path: 'long',
        compare: 'nlerp',
        duration: '2.5s',
        loop: '',
      });
      const copy = mountLink(link) as QuatlabSlerp;
      expect(copy.localName).toBe('quatlab-slerp');
      await expect.poll(() => copy.trace).toBeDefined();
      expect(copy.shadowRoot!.querySelector('[role="alert"]')!.textContent, 'the link’s values all read').toBe('');
      expect(copy.u).toBe(el.u);
      expect(copy.path).toBe('long');
      expect(copy.to.equals(el.to, 0), 'q₂ exactly as dragged').toBe(true);
      expect(copy.current.equals(el.current, 0), `current: ${copy.current} vs ${el.current}`).toBe(true);
      expect(copy.trace!.negated).toBe(el.trace!.negated);
      expect(copy.shadowRoot!.querySelector<HTMLInputElement>('input[name="loop"]')!.checked, 'loop').toBe(true);
      expect(copy.shadowRoot!.querySelector<HTMLInputElement>('input[name="compare"]')!.checked, 'compare').toBe(true);

      const iframe = iframeOf(await copied(el, 'Copy embed code'));
      expect(iframe.getAttribute('src'), 'the iframe shows the link').toBe(link);
      expect(iframe.title).toBe('quatlab slerp widget');
      expect(Number(iframe.getAttribute('height')), 'tall enough for the stacked widget with the plot').toBeGreaterThanOrEqual(1200);
    });
  });

  it("<quatlab-slerp>'s link leaves out defaults, keeps autoplay, and shows the ends as given", async () => {
    await withEmbedPage(async () => {
      const el = await mount<QuatlabSlerp>('quatlab-slerp', { to: 'axis 0 1 0 angle 2', autoplay: '', u: '0.25' }, (e) => e.trace);
      el.pause();
      el.u = 0.25;
      const params = [...new URL(await copied(el, 'Copy link')).searchParams];
      expect(params).toEqual([['widget', 'slerp'], ['to', 'axis 0 1 0 angle 2'], ['u', '0.25'], ['autoplay', '']]);
    });
  });

  it("<quatlab-exercise>'s Copy link carries the problem (the drawn seed, New problem's too), not the answer; the link shows the same problem", async () => {
    await withEmbedPage(async () => {
      const el = await mount<QuatlabExercise>('quatlab-exercise', { type: 'multiply', level: '2', 'storage-key': 'share-test' }, (e) => e.exercise);
      const $ = <T extends Element>(s: string) => el.shadowRoot!.querySelector(s) as T;
      const answer = '7 + 8i + 9j + 10k';
      const check = async (expectedSeed: number) => {
        const input = $<HTMLInputElement>('.parts input');
        input.value = answer;
        input.dispatchEvent(new Event('input', { bubbles: true }));
        const link = await copied(el, 'Copy link');
        const url = new URL(link);
        expect(url.origin + url.pathname).toBe(BASE);
        expect([...url.searchParams], 'type, seed, level and storage key, nothing else').toEqual([
          ['widget', 'exercise'], ['type', 'multiply'], ['seed', String(expectedSeed)], ['level', '2'], ['storage-key', 'share-test'],
        ]);
        expect(decodeURIComponent(link), 'the answer typed is not in the link').not.toContain('7 + 8i');
        const copy = mountLink(link) as QuatlabExercise;
        await expect.poll(() => copy.exercise).toBeDefined();
        expect(copy.exercise, 'the same problem').toEqual(el.exercise);
        expect(copy.shadowRoot!.querySelector('.question')!.textContent).toBe($('.question').textContent);
        expect(copy.shadowRoot!.querySelector<HTMLInputElement>('.parts input')!.value, 'the copy starts with no answer').toBe('');
        copy.parentElement!.remove();
        return link;
      };
      // No seed attribute: the seed drawn at random is the one in the link.
      const drawn = el.exercise!.seed;
      expect(el.hasAttribute('seed')).toBe(false);
      await check(drawn);
      $<HTMLButtonElement>('button.new').click();
      expect(el.exercise!.seed).not.toBe(drawn);
      const link = await check(el.exercise!.seed);

      // The embed code is for a page of students: the page set no seed, so it has none either.
      const iframe = iframeOf(await copied(el, 'Copy embed code'));
      const withoutSeed = new URL(link);
      withoutSeed.searchParams.delete('seed');
      expect(iframe.getAttribute('src'), 'the iframe shows the link without the seed drawn here').toBe(withoutSeed.href);
      expect(iframe.title).toBe('quatlab exercise widget');
      expect(statusOf(el), 'it says so, and which seed this one is').toContain(`without a seed: each student gets a problem of their own (this one is seed ${el.exercise!.seed}`);
    });
    localStorage.removeItem('quatlab:share-test');
  });

  it("<quatlab-exercise>'s embed code keeps the seed the page pinned, also after New problem, and says so", async () => {
    await withEmbedPage(async () => {
      const el = document.createElement('quatlab-exercise') as QuatlabExercise;
      el.setAttribute('type', 'compose');
      el.setAttribute('seed', '11');
      document.body.append(el);
      await expect.poll(() => el.exercise).toBeDefined();
      el.shadowRoot!.querySelector<HTMLButtonElement>('button.new')!.click();
      const shown = el.exercise!.seed;
      expect(shown).not.toBe(11);
      expect(new URL(await copied(el, 'Copy link')).searchParams.get('seed'), 'the link: the problem shown').toBe(String(shown));
      const iframe = iframeOf(await copied(el, 'Copy embed code'));
      expect(new URL(iframe.getAttribute('src')!).searchParams.get('seed'), 'the embed code: the seed pinned').toBe('11');
      expect(statusOf(el)).toBe('Embed code copied, with seed="11" as set on this page: every student gets the same problem.');
    });
  });

  it('says where embed.html is missing instead of copying a link that would not open, and copies where it is', async () => {
    const el = await ready(document.body.appendChild(document.createElement('quatlab-rotation')));
    const meta = document.createElement('meta');
    meta.name = 'quatlab-embed-page';
    document.head.append(meta);
    const writeText = vi.spyOn(navigator.clipboard, 'writeText').mockImplementation(async () => {});
    try {
      meta.content = '/no-such-folder/embed.html';
      for (const label of ['Copy link', 'Copy embed code']) {
        [...el.shadowRoot!.querySelectorAll('button')].find((b) => b.textContent === label)!.click();
        await expect.poll(() => statusOf(el), { message: label }).toContain(`there is no embed page at ${location.origin}/no-such-folder/embed.html (the server answers 404)`);
      }
      expect(writeText, 'nothing copied').not.toHaveBeenCalled();
      // The embed page of the source tree, which this test server serves.
      meta.content = '/web/site/embed.html';
      [...el.shadowRoot!.querySelectorAll('button')].find((b) => b.textContent === 'Copy link')!.click();
      await expect.poll(() => statusOf(el)).toBe('Link copied.');
      expect(new URL(writeText.mock.calls[0][0]).pathname).toBe('/web/site/embed.html');
    } finally {
      writeText.mockRestore();
      meta.remove();
    }
  });

  it("<quatlab-exercise>'s link keeps mode=steps and the seed given", async () => {
    await withEmbedPage(async () => {
      const el = await mount<QuatlabExercise>('quatlab-exercise', { type: 'rotate-vector', mode: 'steps', seed: '7' }, (e) => e.exercise);
      const link = await copied(el, 'Copy link');
      expect([...new URL(link).searchParams]).toEqual([['widget', 'exercise'], ['type', 'rotate-vector'], ['seed', '7'], ['level', '1'], ['mode', 'steps']]);
      const copy = mountLink(link) as QuatlabExercise;
      await expect.poll(() => copy.exercise).toBeDefined();
      expect(copy.exercise!.mode).toBe('steps');
      expect(copy.exercise).toEqual(el.exercise);
      expect(copy.shadowRoot!.querySelectorAll('.parts input'), 'two parts: q p, then the result').toHaveLength(2);
    });
  });
});
