"""The main job against the bare ``jsbsim`` CLI flying the same script, paired run by run.

Targets: ``python scripts/accel_transition.py``, its default run with the figures, within 5x
of ``jsbsim --script scripts/accel_transition.xml`` on a 2-core machine (issue 27); with
``--no-figures`` within 3x (issue 18); the median of 7 paired ratios. The two commands run in
turn (A B A B ...), each a fresh process timed from its start to its exit, and the ratio is
taken pair by pair, so that a machine whose speed drifts (a shared one) moves both sides of
each ratio alike. Also timed: each run's CPU seconds (user + system, its children included),
which bound the wall time from below on two cores.

Run: ``python benchmarks/bench_transition.py [--repeat N]``.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


CPU: list[float] = []
"""CPU seconds of each run timed, in order (user + system of the finished children)."""


def timed(cmd: list[str]) -> float:
    """Wall seconds of one run of ``cmd``, start to exit (its output thrown away)."""
    before = os.times()
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=ROOT)
    wall = time.perf_counter() - t0
    after = os.times()
    CPU.append(after.children_user + after.children_system - before.children_user - before.children_system)
    return wall


def paired(a: list[str], b: list[str], repeat: int) -> tuple[list[float], list[float]]:
    """``repeat`` pairs of runs, A then B, after one unmeasured run of each (disk caches)."""
    timed(a), timed(b)
    ta, tb = [], []
    for _ in range(repeat):
        ta.append(timed(a))
        tb.append(timed(b))
    return ta, tb


def spread(v: list[float]) -> str:
    return f"median {statistics.median(v):.2f} (min {min(v):.2f}, max {max(v):.2f})"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=7, help="pairs of runs (default 7)")
    args = ap.parse_args(argv)
    if args.repeat < 1:
        ap.error("--repeat must be at least 1")
    sys.path.insert(0, str(ROOT))
    from pyanalysis.model import jsbsim_root

    with tempfile.TemporaryDirectory() as tmp:
        out, cli_out = Path(tmp) / "out", Path(tmp) / "cli"
        cli_out.mkdir()
        job = [sys.executable, "scripts/accel_transition.py", "--out", str(out), "--quiet"]
        cli = ["jsbsim", f"--root={jsbsim_root()}", "--script=scripts/accel_transition.xml",
               f"--outputpath={cli_out}"]
        CPU.clear()
        ta, tb = paired(job, cli, args.repeat)
        cpu_a = CPU[2::2]
        ratios = [a / b for a, b in zip(ta, tb)]
        print(f"machine: {os.cpu_count()} cores; {args.repeat} pairs")
        print(f"python scripts/accel_transition.py     wall s {spread(ta)}, CPU s {spread(cpu_a)}")
        print(f"jsbsim --script accel_transition.xml   wall s {spread(tb)}")
        print(f"main job / jsbsim CLI                  ratio  {spread(ratios)}  (target <= 5)")
        CPU.clear()
        tn, tb2 = paired(job + ["--no-figures"], cli, args.repeat)
        print(f"  --no-figures / jsbsim CLI            ratio  {spread([a / b for a, b in zip(tn, tb2)])}  "
              f"(target <= 3), wall s {spread(tn)}, CPU s {spread(CPU[2::2])}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
