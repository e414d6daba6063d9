// Telling the parent window about each checked answer when <quatlab-exercise> runs in an
// iframe (embed.html), to the origin the author names with `target-origin`.
import { QuatError } from '../../index.js';

/** What is posted: `{ source: 'quatlab', type: 'quatlab-answer', detail }`. */
export interface AnswerMessage<D> {
  source: 'quatlab';
  type: 'quatlab-answer';
  detail: D;
}

/**
 * Reads a `target-origin` value: `*` (any parent; the default when absent) or an http(s)
 * origin such as `https://course.example.org` (no path).
 *
 * @throws QuatError `INVALID_ARGUMENT` naming the value.
 */
export function readTargetOrigin(value: string | null): string {
  const text = (value ?? '*').trim();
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

/** Posts `detail` to the parent window, if there is one, for `targetOrigin` only. */
export function postToParent<D>(detail: D, targetOrigin: string): void {
  if (typeof window === 'undefined' || !window.parent || window.parent === window) return;
  const message: AnswerMessage<D> = { source: 'quatlab', type: 'quatlab-answer', detail };
  window.parent.postMessage(message, targetOrigin);
}
