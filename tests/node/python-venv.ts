// A Python venv for a test that runs Python: the notebook tests' venv machinery
// (web/scripts/python-env.mjs: made once with uv, cached under ~/.cache/quatlab keyed by the
// requirements file and the Python version). Returns the venv's python, or the reason there is
// none (no python3, no registry), so that a test can say why it did not run rather than pass.
import { venv } from '../../web/scripts/python-env.mjs';

/** The venv's python for `requirements` (a path from the repo root), made or reused. */
export function pythonVenv(requirements: string): { python: string } | { missing: string } {
  try {
    return { python: venv(requirements, () => {}).python };
  } catch (error) {
    return { missing: error instanceof Error ? error.message : String(error) };
  }
}
