"""Measure a worker script in an earlier revision's tree and in the working tree, alternately.

The earlier revision is checked out into a temporary ``git worktree``; each round runs the
worker once in a fresh interpreter per tree (the baseline first), so that both trees see the
same machine, drift and all. The worker prints one JSON object on its last line; its first
argument is the path of a JSON file holding ``payload``, its second the tree ("baseline" or
"current"). It runs in its tree's folder with numpy's BLAS on one thread, as every ``olley``
process does.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]


def short_revision(revision: str) -> str:
    return subprocess.run(
        ["git", "rev-parse", "--short", revision],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    ).stdout.strip()


ONE_THREAD = {"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}


def _measure(tree: Path, label: str, script: Path, payload: Path) -> Any:
    paths = [tree / "backend", tree / "shared", tree / "frontend", tree]
    env = {**os.environ, **ONE_THREAD, "PYTHONPATH": os.pathsep.join(map(str, paths))}
    done = subprocess.run(
        [sys.executable, str(script), str(payload), label],
        env=env,
        cwd=tree,
        capture_output=True,
        text=True,
        check=True,
    )
    return json.loads(done.stdout.strip().splitlines()[-1])


def alternate(revision: str, worker: str, rounds: int, payload: Any = None) -> dict[str, list[Any]]:
    """``{"baseline": [...], "current": [...]}``: the worker's answer in each tree, per round."""
    with tempfile.TemporaryDirectory(prefix="olley-baseline-") as tmp:
        baseline = Path(tmp) / "tree"
        subprocess.run(
            ["git", "worktree", "add", "--detach", "-q", str(baseline), revision],
            cwd=ROOT,
            check=True,
        )
        try:
            script = Path(tmp) / "worker.py"
            script.write_text(worker)
            data = Path(tmp) / "payload.json"
            data.write_text(json.dumps(payload))
            runs: dict[str, list[Any]] = {"baseline": [], "current": []}
            for _ in range(rounds):
                runs["baseline"].append(_measure(baseline, "baseline", script, data))
                runs["current"].append(_measure(ROOT, "current", script, data))
        finally:
            subprocess.run(
                ["git", "worktree", "remove", "--force", str(baseline)], cwd=ROOT, check=False
            )
    return runs
