// MyST's tools for the MyST test, from the npm registry, installed once into the cache (not
// into the project's node_modules: the package's own dependencies stay as they are): the
// `myst` CLI (mystmd) and MyST's anywidget front-end model (@myst-theme/anywidget's models.js).
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

export const MYSTMD = 'mystmd@1.8.3';
export const MYST_ANYWIDGET = '@myst-theme/anywidget@1.4.1';

function run(cmd: string, args: string[], cwd: string): void {
  const r = spawnSync(cmd, args, { cwd, encoding: 'utf8', shell: process.platform === 'win32' });
  if (r.status !== 0) throw new Error(`\`${cmd} ${args.join(' ')}\` failed:\n${r.stdout}\n${r.stderr}`);
}

/** The `myst` binary and the path of MystAnyModel's module. */
export function mystTools(): { myst: string; models: string } {
  const cache = process.env.QUATLAB_CACHE || path.join(os.homedir(), '.cache/quatlab');
  const dir = path.join(cache, `myst-${MYSTMD}-${MYST_ANYWIDGET}`.replace(/[@/]/g, '_'));
  const myst = path.join(dir, 'node_modules/.bin/myst');
  const models = path.join(dir, 'package/dist/models.js');
  if (fs.existsSync(path.join(dir, '.complete'))) return { myst, models };
  fs.rmSync(dir, { recursive: true, force: true });
  fs.mkdirSync(dir, { recursive: true });
  fs.writeFileSync(path.join(dir, 'package.json'), '{ "private": true }\n');
  run('npm', ['install', '--no-audit', '--no-fund', '--no-save', MYSTMD], dir);
  // Only its models.js is needed (its React renderer is what this mirrors): the tarball alone.
  run('npm', ['pack', '--silent', MYST_ANYWIDGET], dir);
  const tarball = fs.readdirSync(dir).find((f) => f.endsWith('.tgz'))!;
  run('tar', ['-xzf', tarball], dir);
  fs.writeFileSync(path.join(dir, '.complete'), `${new Date().toISOString()}\n`);
  return { myst, models };
}
