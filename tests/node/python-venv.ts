// A Python venv for the tests that run Python, made once and kept in target/ (ignored by git,
// kept between runs): made again only when its requirements file changed (a stamp holds the
// file's text). Returns the venv's python, or the reason there is none (no python3, no
// registry), so that a test can say why it did not run rather than pass silently.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

const ROOT = new URL('../..', import.meta.url).pathname;

/** The venv's python for `requirements` (a path from the repo root), made or reused. */
export function pythonVenv(name: string, requirements: string): { python: string } | { missing: string } {
  const dir = join(ROOT, 'target', `venv-${name}`);
  const python = join(dir, 'bin', 'python');
  const stamp = join(dir, 'requirements.stamp');
  const wanted = readFileSync(join(ROOT, requirements), 'utf8');
  if (existsSync(python) && existsSync(stamp) && readFileSync(stamp, 'utf8') === wanted) return { python };
  try {
    mkdirSync(dir, { recursive: true });
    execFileSync('python3', ['-m', 'venv', dir], { stdio: 'pipe' });
    execFileSync(python, ['-m', 'pip', 'install', '--quiet', '-r', join(ROOT, requirements)], { stdio: 'pipe', timeout: 600_000 });
    writeFileSync(stamp, wanted);
    return { python };
  } catch (error) {
    const e = error as { stderr?: Buffer; message: string };
    return { missing: `${e.message}\n${e.stderr?.toString() ?? ''}` };
  }
}
