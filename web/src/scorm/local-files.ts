// The files a page references on disk, for its SCORM package: what its tags load or link
// (src, href, poster, data, srcset) and the url(…) of its styles, and in turn what the
// pages and style sheets among them reference. Nothing is fetched: a reference to another
// site (https:, //host) is left as it is and reported, so the author knows the page needs
// the network there; a root-relative one (/img/a.png) would point into the LMS, and a
// missing file or one outside the page's folder cannot be packaged: those are errors.
import fs from 'node:fs';
import path from 'node:path';
import { QuatError } from '../core/errors.js';

export interface LocalFiles {
  /** Path in the package (relative to the page's folder, forward slashes) → file on disk. */
  files: Map<string, string>;
  /** The references to other sites, left as they are. */
  remote: string[];
}

// Schemes that name no file: left alone, not reported.
const NOT_FILES = /^(?:data|blob|mailto|tel|javascript|about):/i;
const REMOTE = /^(?:[a-z][a-z0-9+.-]*:|\/\/)/i;

/**
 * The files `pagePath` references, found from its text, recursively through the .html and
 * .css among them. `provided`: package paths that the caller supplies when they are absent
 * on disk (the embed bundle and the bridge beside the page).
 * @throws QuatError `INVALID_ARGUMENT` naming the page and the reference.
 */
export function localFiles(pagePath: string, provided: readonly string[] = []): LocalFiles {
  const root = path.dirname(path.resolve(pagePath));
  const files = new Map<string, string>();
  const remote = new Set<string>();
  const queue: string[] = [path.resolve(pagePath)];
  const seen = new Set(queue);
  while (queue.length) {
    const file = queue.shift()!;
    const text = fs.readFileSync(file, 'utf8');
    const refs = /\.css$/i.test(file) ? cssReferences(text) : htmlReferences(text);
    for (const ref of refs) {
      const where = `${path.relative(root, file) || path.basename(file)}: "${ref}"`;
      if (!ref || ref.startsWith('#') || NOT_FILES.test(ref)) continue;
      if (REMOTE.test(ref)) {
        remote.add(ref);
        continue;
      }
      if (ref.startsWith('/')) throw new QuatError('INVALID_ARGUMENT', `${where} starts at the web server's root, which in an LMS is not the page's folder: write it relative to the page`);
      let relative: string;
      try {
        relative = decodeURIComponent(ref.replace(/[?#].*$/, ''));
      } catch {
        throw new QuatError('INVALID_ARGUMENT', `${where} is not a valid address`);
      }
      if (!relative) continue;
      const target = path.resolve(path.dirname(file), relative);
      const inPackage = path.relative(root, target).split(path.sep).join('/');
      if (inPackage.startsWith('../') || path.isAbsolute(inPackage)) throw new QuatError('INVALID_ARGUMENT', `${where} is outside the page's folder: put it in the folder (or below) and write the reference relative to the page`);
      if (target === path.resolve(pagePath) || files.has(inPackage)) continue;
      if (!fs.existsSync(target) || !fs.statSync(target).isFile()) {
        if (provided.includes(inPackage)) continue;
        throw new QuatError('INVALID_ARGUMENT', `${where}: no such file beside the page (${target})`);
      }
      files.set(inPackage, target);
      if (/\.(?:html?|css)$/i.test(target) && !seen.has(target)) {
        seen.add(target);
        queue.push(target);
      }
    }
  }
  return { files, remote: [...remote] };
}

/** The addresses in an HTML page's tags (comments left out) and in its styles. */
export function htmlReferences(html: string): string[] {
  const text = html.replace(/<!--[^]*?-->/g, '');
  const refs: string[] = [];
  for (const [tag] of text.matchAll(/<[a-z][a-z0-9-]*\b[^>]*>/gi)) {
    for (const m of tag.matchAll(/\s(src|href|poster|data|srcset|style)\s*=\s*("[^"]*"|'[^']*'|[^\s>]+)/gi)) {
      const value = decodeAttribute(m[2].replace(/^["']|["']$/g, ''));
      const name = m[1].toLowerCase();
      if (name === 'srcset') refs.push(...value.split(',').map((c) => c.trim().split(/\s+/)[0]).filter(Boolean));
      else if (name === 'style') refs.push(...cssReferences(value));
      else refs.push(value.trim());
    }
  }
  for (const [, css] of text.matchAll(/<style\b[^>]*>([^]*?)<\/style>/gi)) refs.push(...cssReferences(css));
  return refs;
}

/** The url(…) and @import addresses of a style sheet. */
export function cssReferences(css: string): string[] {
  const text = css.replace(/\/\*[^]*?\*\//g, '');
  const refs = [...text.matchAll(/url\(\s*("[^"]*"|'[^']*'|[^)\s]*)\s*\)/gi)].map((m) => m[1].replace(/^["']|["']$/g, ''));
  refs.push(...[...text.matchAll(/@import\s+("[^"]*"|'[^']*')/gi)].map((m) => m[1].slice(1, -1)));
  return refs.map((r) => r.trim());
}

function decodeAttribute(value: string): string {
  return value.replace(/&amp;/g, '&').replace(/&quot;/g, '"').replace(/&#39;|&apos;/g, "'");
}
