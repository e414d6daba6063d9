// "Copy link" / "Copy embed code" for every quatlab element: the link opens embed.html with
// the element's whole state in the query (?widget=rotation&axis=0+0+1&…), and the embed
// code is an <iframe> of that link. embed.html (web/src/embed-page.ts) sets the query's
// values back as attributes, with setAttribute only.
import { QuatError } from '../../index.js';
import { tooLong } from './attributes.js';
import { ELEMENT_REGISTRY, elementByTag, elementByWidget } from '../registry.js';
import { constructedSheet } from './sheet.js';

/** The query parameter that names the element (`rotation` → `<quatlab-rotation>`). */
export const WIDGET_PARAM = 'widget';

// A variable, not a literal: bundlers would try to resolve `new URL('embed.html', …)` as an
// asset of this source file, which has none beside it.
const EMBED_PAGE = 'embed.html';

/**
 * Where embed.html is: the page's `<meta name="quatlab-embed-page" content="…">` if any,
 * else embed.html next to the module that contains this code (dist/elements.js or
 * dist/quatlab-embed.js when served as shipped), else next to the page.
 */
export function embedPageUrl(): URL {
  const meta = document.querySelector<HTMLMetaElement>('meta[name="quatlab-embed-page"]');
  if (meta?.content) return new URL(meta.content, document.baseURI);
  // webpack replaces import.meta.url by the source's file: URL, which no browser can open.
  const here = new URL(EMBED_PAGE, import.meta.url);
  return here.protocol === 'http:' || here.protocol === 'https:' ? here : new URL(EMBED_PAGE, document.baseURI);
}

/** A value as a message names it: a string quoted (and cut short), else its kind. */
function describe(value: unknown): string {
  if (typeof value === 'string') return JSON.stringify(value.length > 60 ? `${value.slice(0, 60)}…` : value);
  if (typeof value === 'number' || value instanceof URL) return String(value);
  return `a ${typeof value}`;
}

/** The widget name of a registered tag (web/src/elements/registry.ts): `quatlab-rotation` → `rotation`. */
export function widgetName(tag: string): string {
  const record = typeof tag === 'string' ? elementByTag(tag) : undefined;
  if (!record) throw new QuatError('INVALID_ARGUMENT', `not a quatlab element tag: ${describe(tag)}`);
  return record.widget;
}

/**
 * The embed.html URL that shows `<tag>` with these attributes. Attributes whose value is
 * `null` are left out. `base` (embed.html's URL) is an http(s) URL or one relative to the
 * page.
 *
 * @throws QuatError `INVALID_ARGUMENT` for any other base (`javascript:`, `data:`, `file:` …)
 *   or a tag that is not quatlab's.
 */
export function embedUrl(tag: string, attributes: Record<string, string | null>, base: string | URL = embedPageUrl()): string {
  let url: URL | undefined;
  try {
    url = new URL(base, document.baseURI);
  } catch {
    // reported below
  }
  if (url?.protocol !== 'https:' && url?.protocol !== 'http:') {
    throw new QuatError('INVALID_ARGUMENT', `embed page base ${describe(base)}: expected an http(s) URL or a relative one`);
  }
  url.search = '';
  url.searchParams.set(WIDGET_PARAM, widgetName(tag));
  for (const [name, value] of Object.entries(attributes)) {
    if (value !== null) url.searchParams.set(name, value);
  }
  return url.href;
}

/**
 * What embed.html does: shows the widget that `search` (a URL query) describes in
 * `container`, each parameter the element observes set with setAttribute; returns the
 * element, or undefined (with a message) for an unknown widget.
 */
export function mountEmbed(search: string, container: HTMLElement): HTMLElement | undefined {
  const params = new URLSearchParams(search);
  const widget = params.get(WIDGET_PARAM) ?? 'rotation';
  const tag = elementByWidget(widget)?.tag;
  const element = tag ? customElements.get(tag) : undefined;
  if (!tag || !element) {
    const message = document.createElement('p');
    message.setAttribute('role', 'alert');
    // Only the widgets this page has defined (a page may load some elements only).
    const known = ELEMENT_REGISTRY.filter((e) => customElements.get(e.tag)).map((e) => e.widget);
    message.textContent = `Unknown widget "${widget.slice(0, 40)}". Use widget=${known.join(', ')}.`;
    container.replaceChildren(message);
    return undefined;
  }
  const observed: readonly string[] = (element as { observedAttributes?: readonly string[] }).observedAttributes ?? [];
  const node = document.createElement(tag);
  // A value too long is not passed on (the element would refuse it too): said here, above it.
  const refused: string[] = [];
  for (const [name, value] of params) {
    if (name === WIDGET_PARAM || !observed.includes(name)) continue;
    const long = tooLong(name, value);
    if (long) refused.push(long);
    else node.setAttribute(name, value);
  }
  const nodes: Node[] = [node];
  if (refused.length) {
    const message = document.createElement('p');
    message.setAttribute('role', 'alert');
    message.textContent = `Not used from the link: ${refused.join(' · ')}`;
    nodes.unshift(message);
  }
  container.replaceChildren(...nodes);
  document.title = `quatlab ${widget}`;
  return node;
}

const escapeAttribute = (s: string) => s.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');

/** Options of {@link embedCode}. */
export interface EmbedCodeOptions {
  base?: string | URL;
  /** The iframe's height in CSS pixels, a whole number from 1 to 100000. Default 720 (the widget stacked at ~400 px wide). */
  height?: number;
  /** The iframe's accessible name. Default "quatlab <widget> widget". */
  title?: string;
}

/**
 * An `<iframe>` snippet that embeds {@link embedUrl} on another page; the URL and the title
 * are escaped.
 *
 * @throws QuatError `INVALID_ARGUMENT` for a height that is not a whole number from 1 to
 *   100000 (a string such as `'1" onload="…'` is refused, not written), and as {@link embedUrl}.
 */
export function embedCode(tag: string, attributes: Record<string, string | null>, options: EmbedCodeOptions = {}): string {
  const src = embedUrl(tag, attributes, options.base);
  const title = options.title ?? `quatlab ${widgetName(tag)} widget`;
  const height = options.height ?? 720;
  if (!Number.isInteger(height) || height < 1 || height > 100_000) {
    throw new QuatError('INVALID_ARGUMENT', `embed code height ${describe(height)}: expected a whole number of pixels from 1 to 100000`);
  }
  if (typeof title !== 'string') throw new QuatError('INVALID_ARGUMENT', `embed code title ${describe(title)}: expected a string`);
  return `<iframe src="${escapeAttribute(src)}" title="${escapeAttribute(title)}" width="100%" height="${height}" loading="lazy" style="border:0"></iframe>`;
}

const css = `
.share { display: inline-flex; flex-wrap: wrap; gap: 0.4rem; align-items: center; }
.share-status { color: var(--quatlab-muted); font-size: 0.85rem; }
.share-text { font: 0.8rem ui-monospace, monospace; width: 100%; max-width: 28rem; }
.share-text[hidden] { display: none; }
`;
/** The share controls' styles, to adopt in the element's shadow root. */
export const shareSheet = constructedSheet(css);

/** What the share controls copy: the element's tag and its current state as attributes. */
export type ShareState = () => {
  tag: string;
  attributes: Record<string, string | null>;
  height?: number;
  /**
   * An exercise's seed as the page set it (its `seed` attribute, or null): Copy embed code
   * writes it instead of the seed shown, so that without one each student draws a problem
   * of their own. Copy link keeps the problem shown.
   */
  pinnedSeed?: string | null;
};

/** What Copy embed code says it copied: for an exercise, whether every student gets the same problem. */
function embedCopied(pinned: string | null | undefined, shown: string | null): string {
  if (pinned === undefined) return 'Embed code copied.';
  if (pinned === null) {
    return `Embed code copied, without a seed: each student gets a problem of their own (this one is seed ${shown}; add seed="${shown}" to the element to give everyone this one).`;
  }
  return `Embed code copied, with seed="${pinned}" as set on this page: every student gets the same problem.`;
}

/**
 * Why the embed page at `url` would not open, or undefined. Only a page of this origin is
 * asked (a request elsewhere may be refused by the page's Content-Security-Policy, and
 * another origin's answer cannot be read); a failed request (offline) says nothing.
 */
async function embedPageProblem(url: string): Promise<string | undefined> {
  const page = new URL(url);
  page.search = '';
  if (page.origin !== location.origin) return undefined;
  try {
    const response = await fetch(page, { method: 'HEAD', cache: 'no-store' });
    if (response.ok) return undefined;
    return `Not copied: there is no embed page at ${page.href} (the server answers ${response.status}), so the link would not open. ` +
      'Put embed.html, embed-page.js and quatlab-embed.js there (they are in the course kit), or give embed.html\'s address with <meta name="quatlab-embed-page" content="…">.';
  } catch {
    return undefined;
  }
}

/**
 * Two buttons, "Copy link" and "Copy embed code", and a status line. `state` is read at
 * each click, so the copy carries the user's edits. Where the clipboard is refused (no
 * secure context, no permission) the text is shown selected in a read-only field instead.
 */
export function shareControls(state: ShareState): HTMLElement {
  const box = document.createElement('div');
  box.className = 'share';
  box.setAttribute('part', 'share');
  const status = document.createElement('span');
  status.className = 'share-status';
  status.setAttribute('role', 'status');
  const text = document.createElement('input');
  text.className = 'share-text';
  text.readOnly = true;
  text.hidden = true;
  text.setAttribute('aria-label', 'text to copy');
  // `make` gives the text to copy, the embed page it links to, and what to say once copied.
  const button = (label: string, make: () => { value: string; page: string; done: string }) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.textContent = label;
    b.addEventListener('click', async () => {
      let copy: { value: string; page: string; done: string };
      try {
        if (embedPageUrl().protocol === 'file:') {
          throw new Error('This page is opened from a file on this computer, so a link to it would open nowhere else: put the page on a web server (with embed.html beside the script) to copy links and embed code.');
        }
        copy = make();
      } catch (error) {
        text.hidden = true;
        status.textContent = error instanceof Error ? error.message : String(error);
        return;
      }
      const problem = await embedPageProblem(copy.page);
      if (problem) {
        text.hidden = true;
        status.textContent = problem;
        return;
      }
      text.value = copy.value;
      try {
        await navigator.clipboard.writeText(copy.value);
        text.hidden = true;
        status.textContent = copy.done;
      } catch {
        text.hidden = false;
        text.select();
        status.textContent = 'Copy this text:';
      }
    });
    return b;
  };
  box.append(
    button('Copy link', () => {
      const s = state();
      const link = embedUrl(s.tag, s.attributes);
      return { value: link, page: link, done: 'Link copied.' };
    }),
    button('Copy embed code', () => {
      const s = state();
      const attributes = s.pinnedSeed === undefined ? s.attributes : { ...s.attributes, seed: s.pinnedSeed };
      return { value: embedCode(s.tag, attributes, { height: s.height }), page: embedUrl(s.tag, attributes), done: embedCopied(s.pinnedSeed, s.attributes.seed ?? null) };
    }),
    status,
    text,
  );
  return box;
}
