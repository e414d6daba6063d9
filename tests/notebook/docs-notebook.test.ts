// The docs notebook (python/notebooks/rotations.ipynb: q p q⁻¹, slerp, an exercise) executed
// top to bottom by nbclient, with the built wheel: its own asserts pass, its widgets are
// displayed as widget views, and the bad value it shows is refused by name.
import { spawnSync } from 'node:child_process';
import path from 'node:path';
import { expect, it } from 'vitest';
import { ROOT, jupyterEnv, pythonWithWheel, tmpDir } from './jupyter.js';

const RUN = `
import json, sys, nbformat
from nbclient import NotebookClient
nb = nbformat.read(sys.argv[1], as_version=4)
NotebookClient(nb, timeout=120, kernel_name="python3").execute()
outputs = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs]
print(json.dumps({
    "errors": [o.get("ename", "") + ": " + o.get("evalue", "") for o in outputs if o.output_type == "error"],
    "views": [o["data"]["application/vnd.jupyter.widget-view+json"]["model_id"] for o in outputs
              if "data" in o and "application/vnd.jupyter.widget-view+json" in o["data"]],
    "text": "".join(o.get("text", "") for o in outputs if o.output_type == "stream"),
}))
`;

it('runs the docs notebook: the derivations, three widgets, and the refusal by name', () => {
  const { bin, python } = pythonWithWheel();
  const dir = tmpDir('nbclient');
  const r = spawnSync(python, ['-c', RUN, path.join(ROOT, 'python/notebooks/rotations.ipynb')], { encoding: 'utf8', cwd: dir, env: jupyterEnv(dir, bin) });
  expect(r.status, r.stderr).toBe(0);
  const result = JSON.parse(r.stdout.trim().split('\n').at(-1)!);
  expect(result.errors, 'no cell failed').toEqual([]);
  expect(result.views, 'the rotation, the slerp and the exercise shown').toHaveLength(3);
  expect(result.text).toContain('r = [0.0, 0.0, 1.0, 0.0]');
  expect(result.text).toContain("Hypersphere.mode: 'triple-cover' is not one of 'slerp', 'left', 'right' or 'double-cover'");
}, 180_000);
