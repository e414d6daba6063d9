// @ts-check
// Python for the notebook widget: a virtual environment per requirements file, made once and
// cached (under $QUATLAB_CACHE, else ~/.cache/quatlab, keyed by the file's contents and the
// Python version: a changed pin makes a new one), and the quatlab wheel. pip installs uv
// (python/requirements-tools.txt) once; uv makes the other venvs, installs and builds.
import { spawnSync } from 'node:child_process';
import crypto from 'node:crypto';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const WHEEL_DIR = path.join(ROOT, 'dist/python');
const TOOLS = 'python/requirements-tools.txt';
const isWindows = process.platform === 'win32';

/** The Python that makes the venvs: $QUATLAB_PYTHON, else python3; null if there is none. */
export function systemPython() {
  const python = process.env.QUATLAB_PYTHON || (isWindows ? 'python' : 'python3');
  const r = spawnSync(python, ['-c', 'import sys, venv; print("%d.%d.%d" % sys.version_info[:3])'], { encoding: 'utf8' });
  return r.status === 0 ? { python, version: r.stdout.trim() } : null;
}

/**
 * @param {string} cmd
 * @param {string[]} args
 */
export function runPython(cmd, args) {
  const r = spawnSync(cmd, args, { cwd: ROOT, stdio: ['ignore', 'inherit', 'inherit'] });
  if (r.status !== 0) throw new Error(`\`${[cmd, ...args].join(' ')}\` failed (exit ${r.status ?? r.signal})`);
}

/**
 * The venv of `requirements` (relative to the repo), made and installed when missing: its
 * folder, bin folder and python. A venv whose install did not finish (no `.complete`) is
 * made again.
 * @param {string} requirements
 * @param {(msg: string) => void} [log]
 */
export function venv(requirements, log = console.log) {
  const found = systemPython();
  if (!found) throw new Error('python3 (3.9 or later, with venv) not found: install it, or set QUATLAB_PYTHON to one');
  const text = fs.readFileSync(path.join(ROOT, requirements), 'utf8');
  const key = crypto.createHash('sha256').update(`${found.version}\n${text}`).digest('hex').slice(0, 12);
  const cache = process.env.QUATLAB_CACHE || path.join(os.homedir(), '.cache/quatlab');
  const name = requirements.replace(/\.txt$/, '').replace(/[/\\]/g, '-');
  const dir = path.join(cache, `venv-${name}-${key}`);
  const bin = path.join(dir, isWindows ? 'Scripts' : 'bin');
  const python = path.join(bin, isWindows ? 'python.exe' : 'python');
  if (fs.existsSync(path.join(dir, '.complete'))) return { dir, bin, python };
  log(`    making the Python venv of ${requirements} (once; cached in ${dir})`);
  fs.rmSync(dir, { recursive: true, force: true });
  fs.mkdirSync(cache, { recursive: true });
  if (requirements === TOOLS) {
    runPython(found.python, ['-m', 'venv', dir]);
    runPython(python, ['-m', 'pip', 'install', '--quiet', '--disable-pip-version-check', '-r', path.join(ROOT, requirements)]);
  } else {
    const uvBin = uv(log);
    runPython(uvBin, ['venv', '--quiet', '--python', found.python, dir]);
    runPython(uvBin, ['pip', 'install', '--quiet', '--python', python, '-r', path.join(ROOT, requirements)]);
  }
  fs.writeFileSync(path.join(dir, '.complete'), `${new Date().toISOString()}\n`);
  return { dir, bin, python };
}

/** The pinned uv (installed by pip into its own cached venv the first time). */
export function uv(log = console.log) {
  return path.join(venv(TOOLS, log).bin, isWindows ? 'uv.exe' : 'uv');
}

/** Builds python/ into dist/python/quatlab-<version>-py3-none-any.whl (`uv build`: hatchling, as pyproject.toml pins it). */
export function buildWheel(log = console.log) {
  fs.rmSync(WHEEL_DIR, { recursive: true, force: true });
  runPython(uv(log), ['build', '--quiet', '--wheel', '--out-dir', WHEEL_DIR, path.join(ROOT, 'python')]);
  const wheels = fs.readdirSync(WHEEL_DIR).filter((f) => f.endsWith('.whl'));
  if (wheels.length !== 1) throw new Error(`expected one wheel in ${WHEEL_DIR}, found ${wheels.join(', ') || 'none'}`);
  return path.join(WHEEL_DIR, wheels[0]);
}
