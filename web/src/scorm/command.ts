// `quatlab scorm PAGE.html --out FILE.zip [--scorm 1.2|2004] [--title T] [--mastery 0.8]`:
// the page and the files it references locally (local-files.ts) in a SCORM package
// (package.ts), with the embed bundle and the bridge of this installed package added when
// the page does not load its own.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { QuatError } from '../core/errors.js';
import { localFiles } from './local-files.js';
import { BRIDGE_FILE, DEFAULT_MASTERY, EMBED_FILE, buildScormPackage, manifestIdentifier, pageMastery, pageTitle, type ScormVersion } from './package.js';

export const SCORM_USAGE = `Usage: quatlab scorm PAGE.html --out FILE.zip [--scorm 1.2|2004] [--title TITLE] [--mastery 0.8]

Packages PAGE.html, the files it references beside it, quatlab's embed bundle and its SCORM
bridge into a SCORM package for an LMS (Moodle, Canvas, Blackboard, D2L, Open edX...).
  --out FILE.zip   where to write the package
  --scorm VERSION  1.2 (the default: every LMS takes it) or 2004 (4th Edition)
  --title TITLE    the activity's title in the LMS (default: the page's <title>)
  --mastery X      the scaled score that passes, 0 to 1 (default: a set's mastery attribute, else 0.8)`;

export interface ScormArguments {
  page: string;
  out: string;
  version: ScormVersion;
  title?: string;
  mastery?: number;
}

/** Reads the command's arguments (after `scorm`). @throws QuatError `INVALID_ARGUMENT` */
export function readScormArguments(args: readonly string[]): ScormArguments {
  let page: string | undefined;
  let out: string | undefined;
  let version: ScormVersion = '1.2';
  let title: string | undefined;
  let mastery: number | undefined;
  for (let i = 0; i < args.length; i++) {
    const arg = args[i];
    const [flag, inline] = arg.startsWith('--') && arg.includes('=') ? [arg.slice(0, arg.indexOf('=')), arg.slice(arg.indexOf('=') + 1)] : [arg, undefined];
    const value = () => {
      const v = inline ?? args[++i];
      if (v === undefined) throw new QuatError('INVALID_ARGUMENT', `${flag} needs a value`);
      return v;
    };
    if (flag === '--out' || flag === '-o') out = value();
    else if (flag === '--scorm') {
      const v = value();
      if (v !== '1.2' && v !== '2004') throw new QuatError('INVALID_ARGUMENT', `--scorm ${v}: expected 1.2 or 2004`);
      version = v;
    } else if (flag === '--title') title = value();
    else if (flag === '--mastery') {
      const v = value();
      mastery = Number(v);
      if (v.trim() === '' || !Number.isFinite(mastery) || mastery < 0 || mastery > 1) throw new QuatError('INVALID_ARGUMENT', `--mastery ${v}: expected a scaled score from 0 to 1, such as 0.8`);
    } else if (flag.startsWith('-')) throw new QuatError('INVALID_ARGUMENT', `unknown option ${flag}`);
    else if (page === undefined) page = arg;
    else throw new QuatError('INVALID_ARGUMENT', `one page only (got ${page} and ${arg})`);
  }
  if (!page) throw new QuatError('INVALID_ARGUMENT', 'which page? (quatlab scorm PAGE.html --out FILE.zip)');
  if (!out) throw new QuatError('INVALID_ARGUMENT', 'where to? (--out FILE.zip)');
  return { page, out, version, title, mastery };
}

export interface ScormResult {
  out: string;
  identifier: string;
  title: string;
  files: string[];
  remote: string[];
}

/** Writes the package; what it holds. @throws QuatError `INVALID_ARGUMENT` */
export function scormCommand(a: ScormArguments, distDir = path.dirname(path.dirname(fileURLToPath(import.meta.url)))): ScormResult {
  if (!fs.existsSync(a.page) || !fs.statSync(a.page).isFile()) throw new QuatError('INVALID_ARGUMENT', `no page at ${a.page}`);
  const html = fs.readFileSync(a.page, 'utf8');
  if (!/<quatlab-[a-z-]+[\s>]/i.test(html)) throw new QuatError('INVALID_ARGUMENT', `${a.page} has no quatlab element (<quatlab-exercise>, <quatlab-exercise-set>…): nothing would report a score`);
  const runtime = [EMBED_FILE, BRIDGE_FILE];
  const { files: found, remote } = localFiles(a.page, runtime);
  const files: Record<string, Uint8Array> = {};
  for (const [name, file] of found) files[name] = fs.readFileSync(file);
  for (const name of runtime) {
    if (files[name]) continue;
    const file = path.join(distDir, name);
    if (!fs.existsSync(file)) throw new QuatError('INVALID_ARGUMENT', `${file} is missing (is quatlab built?)`);
    files[name] = fs.readFileSync(file);
  }
  const title = a.title ?? pageTitle(html) ?? 'quatlab exercises';
  const mastery = a.mastery ?? pageMastery(html) ?? DEFAULT_MASTERY;
  const zip = buildScormPackage({ page: html, files, version: a.version, title, mastery, launch: path.basename(a.page) });
  fs.mkdirSync(path.dirname(path.resolve(a.out)), { recursive: true });
  fs.writeFileSync(a.out, zip);
  return { out: a.out, identifier: manifestIdentifier(title), title, files: [path.basename(a.page), ...Object.keys(files).sort()], remote };
}

/** Runs `quatlab scorm …` as the command line does: the exit code. */
export function runScorm(args: readonly string[], log: (s: string) => void = console.log, warn: (s: string) => void = console.error): number {
  if (args.includes('--help') || args.includes('-h')) {
    log(SCORM_USAGE);
    return 0;
  }
  try {
    const a = readScormArguments(args);
    const r = scormCommand(a);
    for (const ref of r.remote) warn(`quatlab scorm: left as it is (loads from the network when the learner opens the page): ${ref}`);
    log(`${r.out}: SCORM ${a.version === '1.2' ? '1.2' : '2004 4th Edition'} package "${r.title}" (identifier ${r.identifier}), ${r.files.length} files: ${r.files.join(', ')}`);
    return 0;
  } catch (e) {
    if (!(e instanceof QuatError)) throw e;
    warn(`quatlab scorm: ${e.message}\n\n${SCORM_USAGE}`);
    return 1;
  }
}
