// "Copy link" / "Copy embed code" for every quatlab element: the link opens embed.html with
// the element's whole state in the query (?widget=rotation&axis=0+0+1&…), and the embed
// code is an <iframe> of that link. embed.html (web/src/embed-page.ts) sets the query's
// values back as attributes, with setAttribute only.
import { QuatError } from '../../index.js';
import { tooLong } from './attributes.js';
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

/** The widget name of a tag: `quatlab-rotation` → `rotation`. */
export function widgetName(tag: string): string {
  if (typeof tag !== 'string' || !/^quatlab-[a-z]+$/.test(tag)) throw new QuatError('INVALID_ARGUMENT', `not a quatlab element tag: ${describe(tag)}`);
  return tag.slice('quatlab-'.length);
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
  const tag = `quatlab-${widget}`;
  const element = /^[a-z]+$/.test(widget) ? customElements.get(tag) : undefined;
  if (!element) {
    const message = document.createElement('p');
    message.setAttribute('role', 'alert');
    message.textContent = `Unknown widget "${widget.slice(0, 40)}". Use widget=rotation${customElements.get('quatlab-slerp') ? ', slerp' : ''}${customElements.get('quatlab-exercise') ? ', exercise' : ''}${customElements.get('quatlab-hypersphere') ? ', hypersphere' : ''}.`;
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
export type ShareState = () => { tag: string; attributes: Record<string, string | null>; height?: number };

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
  const button = (label: string, make: () => string, done: string) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.textContent = label;
    b.addEventListener('click', async () => {
      let value: string;
      try {
        value = make();
      } catch (error) {
        // e.g. a page opened from file:, whose embed.html no one else can open
        text.hidden = true;
        status.textContent = error instanceof Error ? error.message : String(error);
        return;
      }
      text.value = value;
      try {
        await navigator.clipboard.writeText(value);
        text.hidden = true;
        status.textContent = done;
      } catch {
        text.hidden = false;
        text.select();
        status.textContent = 'Copy this text:';
      }
    });
    return b;
  };
  box.append(
    button('Copy link', () => { const s = state(); return embedUrl(s.tag, s.attributes); }, 'Link copied.'),
    button('Copy embed code', () => { const s = state(); return embedCode(s.tag, s.attributes, { height: s.height }); }, 'Embed code copied.'),
    status,
    text,
  );
  return box;
}
