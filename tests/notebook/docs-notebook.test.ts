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

const CHECKS = `
import math, quatlab
w = quatlab.Rotation(axis=(0, 0, 1), angle=90, vector=[1.5, 0, 0], layout_="stacked")
assert (w.axis, w.angle, w.vector, w.layout_) == ("0 0 1", "90", "1.5 0 0", "stacked"), (w.axis, w.angle, w.vector)
w.hide = ["steps", "legend"]; assert w.hide == "steps legend"
s = quatlab.Slerp(autoplay=True, loop=False); assert (s.autoplay, s.loop) == ("", None)
refused = []
for where, value in [("mode", "spin"), ("axis", {"x": 1}), ("vector", (1, float("nan"), 0)), ("angle", True), ("notation", 3)]:
    try:
        setattr(w, where, value)
    except ValueError as e:
        refused.append(str(e))
print("\\n".join(refused))
assert len(refused) == 5, refused
assert all(r.startswith("Rotation.") for r in refused), refused
try:
    quatlab.Rotation(axsi=(0, 0, 1))
except TypeError as e:
    print(e)
else:
    raise AssertionError("an unknown argument was taken")
assert quatlab.Exercise.on_answer.__doc__ and quatlab.Rotation.__doc__
print("OK", quatlab.__version__, sorted(quatlab.__all__))
`;

it('checks in Python what Python can: types, words, unknown arguments, each refusal naming its trait', () => {
  const { python } = pythonWithWheel();
  const r = spawnSync(python, ['-c', CHECKS], { encoding: 'utf8' });
  expect(r.status, r.stderr).toBe(0);
  expect(r.stdout).toContain("Rotation.mode: 'spin' is not one of 'rotate', 'compose' or 'half-angle'");
  expect(r.stdout).toContain("Rotation() has no attribute 'axsi'");
  expect(r.stdout).toMatch(/OK 0\.1\.0 \[.*'Rotation'.*\]/);
}, 120_000);
