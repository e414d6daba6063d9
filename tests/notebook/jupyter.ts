// The notebook tests' set-up: the built wheel installed into the cached venv, a JupyterLab
// server of its own (a free port, a token, its config and data in a temp folder), and
// Chromium driving it (playwright-core, the project's Chromium and flags).
import { type ChildProcess, spawn, spawnSync } from 'node:child_process';
import crypto from 'node:crypto';
import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import { type Browser, type Page, chromium } from 'playwright-core';
import { CHROMIUM_ARGS, chromiumPath } from '../../web/scripts/chromium.mjs';
import { WHEEL_DIR, uv, venv } from '../../web/scripts/python-env.mjs';

export const ROOT = path.resolve(import.meta.dirname, '../..');

let installed: { bin: string; python: string } | undefined;

/** The test venv with the built wheel freshly installed in it (once per test file); its bin folder and python. */
export function pythonWithWheel(): { bin: string; python: string } {
  if (installed) return installed;
  const wheels = fs.existsSync(WHEEL_DIR) ? fs.readdirSync(WHEEL_DIR).filter((f) => f.endsWith('.whl')) : [];
  if (wheels.length !== 1) throw new Error(`no quatlab wheel in ${WHEEL_DIR}: run \`node web/scripts/run.mjs build\` first`);
  const env = venv('tests/notebook/requirements.txt');
  const r = spawnSync(uv(), ['pip', 'install', '--quiet', '--python', env.python, '--no-deps', '--reinstall', path.join(WHEEL_DIR, wheels[0])], { encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`installing the wheel failed:\n${r.stderr}`);
  installed = env;
  return env;
}

/** Jupyter's folders in `dir`, so that nothing of the user's (settings, kernels) is read: the venv's kernel and extensions. */
export function jupyterEnv(dir: string, bin: string): NodeJS.ProcessEnv {
  const { JUPYTER_PATH: _path, PYTHONPATH: _pythonPath, ...env } = process.env;
  return {
    ...env,
    JUPYTER_DATA_DIR: path.join(dir, 'data'),
    PATH: `${bin}${path.delimiter}${process.env.PATH ?? ''}`,
    JUPYTER_CONFIG_DIR: path.join(dir, 'config'),
    JUPYTER_RUNTIME_DIR: path.join(dir, 'runtime'),
    IPYTHONDIR: path.join(dir, 'ipython'),
    JUPYTERLAB_SETTINGS_DIR: path.join(dir, 'settings'),
    JUPYTERLAB_WORKSPACES_DIR: path.join(dir, 'workspaces'),
  };
}

async function freePort(): Promise<number> {
  return new Promise((resolve, reject) => {
    const server = net.createServer();
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address() as net.AddressInfo;
      server.close(() => resolve(port));
    });
    server.on('error', reject);
  });
}

export interface Lab {
  url: (route: string) => string;
  dir: string;
  stop: () => Promise<void>;
}

/** Starts JupyterLab on a free port serving `dir`; resolves once it answers. */
export async function startLab(dir: string, bin: string): Promise<Lab> {
  // No "get notified about Jupyter news?" toast over the outputs.
  const labConfig = path.join(dir, 'config/labconfig');
  fs.mkdirSync(labConfig, { recursive: true });
  fs.writeFileSync(path.join(labConfig, 'page_config.json'), JSON.stringify({ disabledExtensions: { '@jupyterlab/apputils-extension:announcements': true } }));
  const port = await freePort();
  const token = crypto.randomBytes(12).toString('hex');
  const args = [
    'lab', '--allow-root', '--no-browser', `--ServerApp.port=${port}`, '--ServerApp.ip=127.0.0.1', `--IdentityProvider.token=${token}`,
    `--ServerApp.root_dir=${dir}`, '--LabApp.expose_app_in_browser=True', '--LabApp.news_url=None',
    '--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate', '--ServerApp.port_retries=0',
  ];
  const log: string[] = [];
  const child: ChildProcess = spawn(path.join(bin, 'jupyter'), args, { env: jupyterEnv(dir, bin), stdio: ['ignore', 'pipe', 'pipe'] });
  child.stdout!.on('data', (b) => log.push(String(b)));
  child.stderr!.on('data', (b) => log.push(String(b)));
  const url = (route: string) => `http://127.0.0.1:${port}${route}${route.includes('?') ? '&' : '?'}token=${token}`;
  const deadline = Date.now() + 90_000;
  for (;;) {
    if (child.exitCode !== null) throw new Error(`jupyter lab exited (${child.exitCode}):\n${log.join('')}`);
    try {
      if ((await fetch(url('/api/status'))).ok) break;
    } catch {
      // not listening yet
    }
    if (Date.now() > deadline) throw new Error(`jupyter lab did not answer in 90 s:\n${log.join('')}`);
    await new Promise((r) => setTimeout(r, 300));
  }
  const stop = async () => {
    if (child.exitCode !== null) return;
    const exited = new Promise((r) => child.once('exit', r));
    child.kill('SIGTERM');
    await Promise.race([exited, new Promise((r) => setTimeout(r, 5000))]);
    if (child.exitCode === null) child.kill('SIGKILL');
  };
  return { url, dir, stop };
}

/** A notebook file of code cells. */
export function notebook(cells: string[]): string {
  return JSON.stringify({
    nbformat: 4,
    nbformat_minor: 5,
    metadata: { kernelspec: { name: 'python3', display_name: 'Python 3', language: 'python' } },
    cells: cells.map((source, i) => ({ cell_type: 'code', id: `cell-${i}`, metadata: {}, execution_count: null, outputs: [], source })),
  });
}

/** Counts WebGL contexts, animation-frame requests and quatlab element definitions in every page (before any script runs). */
const COUNTERS = `
  window.__webglContexts = 0; window.__frames = 0; window.__quatlabDefines = 0;
  const define = customElements.define.bind(customElements);
  customElements.define = (name, ...rest) => { if (name.startsWith('quatlab-')) window.__quatlabDefines++; return define(name, ...rest); };
  const getContext = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function (kind, ...rest) {
    const context = getContext.call(this, kind, ...rest);
    if (String(kind).startsWith('webgl') && context && !this.__counted) { this.__counted = true; window.__webglContexts++; }
    return context;
  };
  const raf = window.requestAnimationFrame.bind(window);
  window.requestAnimationFrame = (callback) => { window.__frames++; return raf(callback); };
`;

export async function browser(): Promise<Browser> {
  return chromium.launch({ executablePath: chromiumPath(), args: CHROMIUM_ARGS, headless: true });
}

export async function newPage(b: Browser): Promise<{ page: Page; errors: string[] }> {
  const page = await b.newPage({ viewport: { width: 1280, height: 1000 } });
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  await page.addInitScript(COUNTERS);
  return { page, errors };
}

export const tmpDir = (name: string) => fs.mkdtempSync(path.join(os.tmpdir(), `quatlab-${name}-`));
