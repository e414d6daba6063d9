// Telling the parent window about each checked answer when <quatlab-exercise> runs in an
// iframe (embed.html): to the origin the author names with `target-origin`, by default to
// the embedding page's origin, and to any parent ('*') only when `target-origin="*"` is
// written. When no origin can be known, nothing is posted (and the element says so).
import { QuatError } from '../../index.js';

/** What is posted: `{ source: 'quatlab', type: 'quatlab-answer', detail }`. */
export interface AnswerMessage<D> {
  source: 'quatlab';
  type: 'quatlab-answer';
  detail: D;
}

/**
 * Reads a `target-origin` value: `*` (any parent, only when written so) or an http(s)
 * origin such as `https://course.example.org` (no path). Undefined when absent: then the
 * answers go to the embedding page's origin ({@link embeddingOrigin}).
 *
 * @throws QuatError `INVALID_ARGUMENT` naming the value.
 */
export function readTargetOrigin(value: string | null): string | undefined {
  if (value === null) return undefined;
  const text = value.trim();
  if (text === '*') return text;
  let origin: string | undefined;
  try {
    const url = new URL(text);
    if ((url.protocol === 'https:' || url.protocol === 'http:') && (text === url.origin || text === `${url.origin}/`)) origin = url.origin;
  } catch {
    // not a URL: reported below
  }
  if (!origin) throw new QuatError('INVALID_ARGUMENT', `target-origin="${value}": expected "*" or an origin such as "https://course.example.org" (scheme, host and port only)`);
  return origin;
}

/** Whether this window is in a frame (has a parent window to post to). */
export function framed(): boolean {
  return typeof window !== 'undefined' && !!window.parent && window.parent !== window;
}

/** What {@link embeddingOrigin} reads (the page's own `location` and `document` by default). */
interface Where {
  location: { ancestorOrigins?: { readonly length: number; readonly [i: number]: string } };
  document: { referrer: string };
}

/**
 * The origin of the page that embeds this one: the parent's entry of
 * `location.ancestorOrigins` where the browser has it (Chromium, WebKit), else the origin of
 * `document.referrer` (Firefox); undefined when neither tells (an opaque origin, a
 * referrer policy that sends none).
 */
export function embeddingOrigin(where: Where = { location, document }): string | undefined {
  const ancestors = where.location.ancestorOrigins;
  if (ancestors && ancestors.length > 0) return httpOrigin(ancestors[0]);
  return where.document.referrer ? httpOrigin(where.document.referrer) : undefined;
}

function httpOrigin(text: string): string | undefined {
  try {
    const url = new URL(text);
    return url.protocol === 'https:' || url.protocol === 'http:' ? url.origin : undefined;
  } catch {
    return undefined; // 'null' (an opaque origin), or not a URL
  }
}

/** Posts `detail` to the parent window, if there is one, for `targetOrigin` only. */
export function postToParent<D>(detail: D, targetOrigin: string): void {
  if (!framed()) return;
  const message: AnswerMessage<D> = { source: 'quatlab', type: 'quatlab-answer', detail };
  window.parent.postMessage(message, targetOrigin);
}
