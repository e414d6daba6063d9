// SCORM content packages of a page with quatlab exercises, in Node (the `quatlab scorm`
// command) and in the browser (the docs site's builder) alike: the same inputs give the
// same bytes. The signature:
//
//   buildScormPackage({ page, files, version, title?, mastery?, launch? }): Uint8Array
//
//   page     the launch page's HTML, kept as written except for the two script tags below;
//   files    every other file of the package by its path in the zip ('img/a.png'), with
//            the embed bundle (EMBED_FILE) and the bridge (BRIDGE_FILE) when the page does
//            not load its own;
//   version  '1.2' or '2004' (SCORM 2004 4th Edition);
//   title    the course title in the LMS (default: the page's <title>);
//   mastery  the scaled score that passes, in [0, 1] (default 0.8; the command gives a
//            set's mastery attribute, pageMastery(page), when no --mastery is given);
//   launch   the page's file name (default 'index.html').
//
// The zip has imsmanifest.xml at its root with one organization whose root item is a
// cluster, not launchable (Moodle's player needs that, exelearning#2222), holding one SCO
// whose resource href is the launch page. The manifest identifier is a hash of the title,
// so that packaging the page again (a typo fixed) updates the same LMS activity instead of
// making a new one (exelearning#1785).
import { zipSync } from 'fflate';
import { QuatError } from '../core/errors.js';

export type ScormVersion = '1.2' | '2004';

export const SCORM_VERSIONS: readonly ScormVersion[] = ['1.2', '2004'];

/** The classic-script embed bundle, added beside the page when the page loads no quatlab bundle. */
export const EMBED_FILE = 'quatlab-embed-classic.js';
/** The runtime bridge (quatlab-scorm-bridge.js in dist/), added when the page does not load it. */
export const BRIDGE_FILE = 'quatlab-scorm-bridge.js';
export const MANIFEST_FILE = 'imsmanifest.xml';
export const DEFAULT_MASTERY = 0.8;

export interface ScormPackageOptions {
  page: string;
  files?: Record<string, Uint8Array>;
  version: ScormVersion;
  title?: string;
  mastery?: number;
  launch?: string;
}

// A fixed date, so that the same inputs give the same zip.
const ZIP_DATE = new Date('2026-01-01T00:00:00Z');

/** The package (a zip) of `options.page` and its files. @throws QuatError `INVALID_ARGUMENT` */
export function buildScormPackage(options: ScormPackageOptions): Uint8Array {
  const { entries } = scormPackageEntries(options);
  return zipSync(entries, { level: 9, mtime: ZIP_DATE });
}

/** The files of the package by path, imsmanifest.xml first, and the manifest's text. */
export function scormPackageEntries(options: ScormPackageOptions): { entries: Record<string, Uint8Array>; manifest: string } {
  const version = readVersion(options.version);
  const mastery = readMastery(options.mastery);
  const launch = options.launch ?? 'index.html';
  const files = options.files ?? {};
  for (const name of [launch, ...Object.keys(files)]) checkPath(name);
  if (launch in files) throw new QuatError('INVALID_ARGUMENT', `the launch page ${launch} is also among the other files`);
  const title = (options.title ?? pageTitle(options.page) ?? 'quatlab exercises').trim() || 'quatlab exercises';
  const page = withRuntime(options.page, version, mastery);
  const needed = [...(loadsQuatlab(options.page) ? [] : [EMBED_FILE]), ...(loadsBridge(options.page) ? [] : [BRIDGE_FILE])];
  for (const name of needed) {
    if (!files[name]) throw new QuatError('INVALID_ARGUMENT', `the package needs ${name} among its files (the page does not load its own)`);
  }
  const others = Object.keys(files).sort();
  const manifest = scormManifest({ version, title, mastery, launch, files: [launch, ...others] });
  const encoder = new TextEncoder();
  const entries: Record<string, Uint8Array> = { [MANIFEST_FILE]: encoder.encode(manifest), [launch]: encoder.encode(page) };
  for (const name of others) entries[name] = files[name];
  return { entries, manifest };
}

export interface ManifestOptions {
  version: ScormVersion;
  title: string;
  mastery: number;
  /** The SCO's launch page; also first of `files`. */
  launch: string;
  files: string[];
}

/** imsmanifest.xml for one SCO (see the top of this file). */
export function scormManifest({ version, title, mastery, launch, files }: ManifestOptions): string {
  const t = escapeXml(title);
  const fileList = files.map((f) => `      <file href="${escapeXml(encodePath(f))}"/>`).join('\n');
  const href = escapeXml(encodePath(launch));
  const id = manifestIdentifier(title);
  // One organization whose root item is not launchable (what Moodle wants), one SCO under it.
  const organization = (itemExtra: string, rootExtra = '') => `  <organizations default="ORG-1">
    <organization identifier="ORG-1">
      <title>${t}</title>
      <item identifier="ITEM-ROOT">
        <title>${t}</title>
        <item identifier="ITEM-1" identifierref="RES-1" isvisible="true">
          <title>${t}</title>
${itemExtra}
        </item>
${rootExtra}      </item>
    </organization>
  </organizations>
  <resources>
    <resource identifier="RES-1" type="webcontent" adlcp:${version === '1.2' ? 'scormtype' : 'scormType'}="sco" href="${href}">
${fileList}
    </resource>
  </resources>
</manifest>
`;
  if (version === '1.2') {
    return `<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="${id}" version="1"
  xmlns="http://www.imsproject.org/xsd/imscp_rootv1p1p2"
  xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_rootv1p2"
  xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
  xsi:schemaLocation="http://www.imsproject.org/xsd/imscp_rootv1p1p2 imscp_rootv1p1p2.xsd http://www.imsglobal.org/xsd/imsmd_rootv1p2p1 imsmd_rootv1p2p1.xsd http://www.adlnet.org/xsd/adlcp_rootv1p2 adlcp_rootv1p2.xsd">
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>1.2</schemaversion>
  </metadata>
${organization(`          <adlcp:masteryscore>${round(mastery * 100, 2)}</adlcp:masteryscore>`)}`;
  }
  return `<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="${id}" version="1"
  xmlns="http://www.imsglobal.org/xsd/imscp_v1p1"
  xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_v1p3"
  xmlns:adlseq="http://www.adlnet.org/xsd/adlseq_v1p3"
  xmlns:adlnav="http://www.adlnet.org/xsd/adlnav_v1p3"
  xmlns:imsss="http://www.imsglobal.org/xsd/imsss"
  xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
  xsi:schemaLocation="http://www.imsglobal.org/xsd/imscp_v1p1 imscp_v1p1.xsd http://www.adlnet.org/xsd/adlcp_v1p3 adlcp_v1p3.xsd http://www.adlnet.org/xsd/adlseq_v1p3 adlseq_v1p3.xsd http://www.adlnet.org/xsd/adlnav_v1p3 adlnav_v1p3.xsd http://www.imsglobal.org/xsd/imsss imsss_v1p0.xsd">
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>2004 4th Edition</schemaversion>
  </metadata>
${organization(`          <imsss:sequencing>
            <imsss:objectives>
              <imsss:primaryObjective objectiveID="mastery" satisfiedByMeasure="true">
                <imsss:minNormalizedMeasure>${round(mastery, 4)}</imsss:minNormalizedMeasure>
              </imsss:primaryObjective>
            </imsss:objectives>
          </imsss:sequencing>`, `        <imsss:sequencing>
          <imsss:controlMode choice="true" flow="true"/>
        </imsss:sequencing>
`)}`;
}

/**
 * The manifest identifier: `quatlab-` and a 64-bit FNV-1a hash of the title (an XML name, as
 * the schema's xs:ID wants). Stable across edits of the page's text, so an LMS takes a new
 * package of the same course as an update.
 */
export function manifestIdentifier(title: string): string {
  let hash = 0xcbf29ce484222325n;
  for (const byte of new TextEncoder().encode(title.trim())) {
    hash ^= BigInt(byte);
    hash = (hash * 0x100000001b3n) & 0xffffffffffffffffn;
  }
  return `quatlab-${hash.toString(16).padStart(16, '0')}`;
}

/** The text of the page's <title>, its character references read; undefined when it has none. */
export function pageTitle(html: string): string | undefined {
  const m = /<title[^>]*>([^]*?)<\/title>/i.exec(html);
  const text = m ? decodeEntities(m[1]).replace(/\s+/g, ' ').trim() : '';
  return text || undefined;
}

/**
 * The mastery attribute of the page's <quatlab-exercise-set>, if valid: the command's
 * default when no --mastery is given (a builder gives the same to match its zip).
 */
export function pageMastery(html: string): number | undefined {
  const m = /<quatlab-exercise-set\b[^>]*\smastery\s*=\s*["']?([0-9.]+)/i.exec(html);
  const value = m ? Number(m[1]) : NaN;
  return value >= 0 && value <= 1 ? value : undefined;
}

// A script whose src names a quatlab bundle: the embed (module or classic) or the elements.
const QUATLAB_SCRIPT = /<script\b[^>]*\bsrc\s*=\s*["']?[^"'\s>]*quatlab-embed(?:-classic)?\.js/i;
const BRIDGE_SCRIPT = new RegExp(`<script\\b[^>]*\\bsrc\\s*=\\s*["']?[^"'\\s>]*${BRIDGE_FILE.replace(/[.-]/g, '\\$&')}`, 'i');

/** Whether the page loads a quatlab embed bundle of its own. */
export function loadsQuatlab(html: string): boolean {
  return QUATLAB_SCRIPT.test(html);
}

/** Whether the page loads the SCORM bridge itself. */
export function loadsBridge(html: string): boolean {
  return BRIDGE_SCRIPT.test(html);
}

/**
 * The page with the bridge and the embed bundle's script tags added where it lacks them: at
 * the end of <head> (else at the start of <body>, else first), the rest of the page unchanged.
 * The bridge's tag carries the version and the mastery score.
 */
export function withRuntime(html: string, version: ScormVersion, mastery: number): string {
  const tags: string[] = [];
  if (!loadsBridge(html)) tags.push(`<script src="${BRIDGE_FILE}" data-scorm="${version}" data-mastery="${round(mastery, 4)}"></script>`);
  if (!loadsQuatlab(html)) tags.push(`<script src="${EMBED_FILE}"></script>`);
  if (!tags.length) return html;
  const block = tags.join('\n');
  const head = /<\/head\s*>/i.exec(html);
  if (head) return `${html.slice(0, head.index)}${block}\n${html.slice(head.index)}`;
  const body = /<body\b[^>]*>/i.exec(html);
  if (body) {
    const at = body.index + body[0].length;
    return `${html.slice(0, at)}\n${block}${html.slice(at)}`;
  }
  return `${block}\n${html}`;
}

function readVersion(version: unknown): ScormVersion {
  if (version === '1.2' || version === '2004') return version;
  throw new QuatError('INVALID_ARGUMENT', `SCORM version ${JSON.stringify(version)}: expected "1.2" or "2004"`);
}

function readMastery(mastery: unknown): number {
  if (mastery === undefined) return DEFAULT_MASTERY;
  if (typeof mastery !== 'number' || !Number.isFinite(mastery) || mastery < 0 || mastery > 1) {
    throw new QuatError('INVALID_ARGUMENT', `mastery ${String(mastery)}: expected a scaled score from 0 to 1, such as 0.8`);
  }
  return mastery;
}

/** A path in the zip: relative, with forward slashes, no `..`, not the manifest's name. */
function checkPath(name: string): void {
  const bad = !name || name.startsWith('/') || name.includes('\\') || /^[a-z]+:/i.test(name) || name.split('/').some((s) => s === '..' || s === '.' || s === '') || name.toLowerCase() === MANIFEST_FILE;
  if (bad) throw new QuatError('INVALID_ARGUMENT', `file name ${JSON.stringify(name)}: expected a relative path inside the package, such as "img/figure.png"`);
}

// The manifest's hrefs are URIs: a space or a non-ASCII letter in a file name is escaped.
function encodePath(name: string): string {
  return name.split('/').map((s) => encodeURIComponent(s)).join('/');
}

function escapeXml(text: string): string {
  return text.replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&apos;' })[c]!);
}

const NAMED: Record<string, string> = { amp: '&', lt: '<', gt: '>', quot: '"', apos: "'", nbsp: '\u00a0' };

function decodeEntities(text: string): string {
  return text.replace(/&(#x[0-9a-f]+|#[0-9]+|[a-z]+);/gi, (all, ref: string) => {
    if (ref[0] === '#') {
      const code = ref[1] === 'x' || ref[1] === 'X' ? parseInt(ref.slice(2), 16) : parseInt(ref.slice(1), 10);
      return code > 0 && code <= 0x10ffff ? String.fromCodePoint(code) : all;
    }
    return NAMED[ref.toLowerCase()] ?? all;
  });
}

function round(x: number, digits: number): number {
  const f = 10 ** digits;
  return Math.round(x * f) / f;
}
