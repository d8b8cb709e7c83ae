"""The README's Python examples run as written: from a trim to a step response (issue 21),
its numbers those of independent routes to them; "Load it from Python", which starts in
the hover."""

import re

import numpy as np
import pytest

from conftest import REPO_ROOT


def _block():
    text = (REPO_ROOT / "README.md").read_text()
    return re.search(r"From a trim to a step response.*?```python\n(.*?)```", text, re.S).group(1)


def test_readme_python_example_runs_and_agrees_with_itself(capsys):
    """Bookkeeping, not physics: the example's trim leaves residuals below the trim's 1e-6
    tolerance; python-control's poles of its StateSpace are the Section V quartic's roots
    (two routes to one matrix: to 1e-9 relative, round-off); the step response's final
    attitude is the one from integrating the same A, B by scipy (to 1e-6 relative, the ODE
    solver's tolerance)."""
    env = {}
    exec(compile(_block(), "README.md", "exec"), env)
    assert max(abs(env["t"].residuals)) < 1e-6
    poles = np.sort_complex(env["sys"].poles())
    assert np.allclose(poles, np.sort_complex(env["lam"]), rtol=1e-9, atol=1e-12)
    from scipy.integrate import solve_ivp
    A, B = env["sys"].A, env["sys"].B[:, 0]
    sol = solve_ivp(lambda _, x: A @ x + B, (0.0, 20.0), np.zeros(4), rtol=1e-10, atol=1e-12)
    assert env["theta"][-1] == pytest.approx(sol.y[3, -1], rel=1e-6)
    assert "short period" in capsys.readouterr().out


def test_readme_example_prints_what_its_comments_show(capsys):
    """Issue 27, item 7: every example shows its expected output. Each ``# ->`` line of the
    example is what the print above it prints, in order, character for character (the values
    are rounded in the example to what is reproducible: 2 decimals of a trim converged to
    1e-6)."""
    block = _block()
    expected = [ln.split("# -> ", 1)[1] for ln in block.splitlines() if ln.startswith("# -> ")]
    assert len(expected) >= 4
    exec(compile(block, "README.md", "exec"), {})
    printed = capsys.readouterr().out.splitlines()
    assert printed == expected


def test_readme_python_snippet_starts_in_the_hover():
    """The README's "Load it from Python" snippet leaves the aircraft at the hover initial
    condition (500 ft, attitude 6 deg), not on the ground."""
    text = (REPO_ROOT / "README.md").read_text()
    block = re.search(r"Load it from Python:\n\n```python\n(.*?)```", text, re.S).group(1)
    env = {}
    exec(compile(block, "README.md", "exec"), env)
    fdm = env["fdm"]
    assert fdm["position/h-sl-ft"] == pytest.approx(500.0, abs=0.5)
    assert fdm["attitude/theta-deg"] == pytest.approx(6.0, abs=1e-6)


def test_readme_load_snippet_is_quiet_and_prints_what_it_says():
    """Issue 27, item 7: the snippet printed some 1000 lines of JSBSim's banner and log. Run as
    a user runs it (its own process), it prints one line, the one its comment shows."""
    import subprocess
    import sys
    text = (REPO_ROOT / "README.md").read_text()
    block = re.search(r"Load it from Python:\n\n```python\n(.*?)```", text, re.S).group(1)
    expected = re.search(r"print\(.*\)\s+#\s*(.+)\n", block).group(1).strip()
    out = subprocess.run([sys.executable, "-c", block], capture_output=True, text=True, timeout=120, cwd="/")
    assert out.returncode == 0, out.stderr[-1000:]
    lines = [ln for ln in out.stdout.splitlines() if ln.strip()]
    assert lines == [expected], out.stdout[:2000]


def test_quick_start_shows_what_the_main_job_prints(tmp_path, capsys):
    """Issue 27, item 7: the Quick start shows the main job's output; its summary lines are
    what the default run prints, line for line (the last, "wrote ...", abridged in the README,
    is checked for its folder and its figures)."""
    from pyanalysis.cli import accel_transition
    text = (REPO_ROOT / "README.md").read_text()
    block = re.search(r"It prints:\n\n```text\n(.*?)```", text, re.S).group(1).splitlines()
    assert accel_transition.main(["--out", str(tmp_path / "accel_transition"), "--quiet"]) == 0
    printed = capsys.readouterr().out.splitlines()
    assert printed[:-1] == block[:-1]
    assert printed[-1].startswith(f"wrote {tmp_path / 'accel_transition'}/ (timeseries.csv, derivatives.csv, ")
    assert block[-1].startswith("wrote out/accel_transition/ (") and "figures/" in printed[-1]


def test_the_layout_table_lists_every_package():
    """Issue 28, item 4: the README's layout table left out handling/, identification/ and
    studies/ (28 % of the package). Every subpackage of pyanalysis/ has a row."""
    text = (REPO_ROOT / "README.md").read_text()
    packages = sorted(p.parent.name for p in (REPO_ROOT / "pyanalysis").glob("*/__init__.py"))
    missing = [name for name in packages if f"| `pyanalysis/{name}/` |" not in text]
    assert not missing, missing


def test_the_layout_table_names_only_modules_its_package_has():
    """The layout table's rows name their package's modules in backticks (`linearize`); after
    the renames of issue 28 (fdm/transitions -> transition_flights, ...) a stale name would
    send a reader to a file that is not there. Every bare lower-case name in a package's
    row is a module or subpackage of it."""
    text = (REPO_ROOT / "README.md").read_text()
    stale = []
    for package, row in re.findall(r"^\| `pyanalysis/(\w+)/` \|(.*)$", text, flags=re.M):
        have = {p.stem for p in (REPO_ROOT / "pyanalysis" / package).glob("*.py")}
        have |= {p.parent.name for p in (REPO_ROOT / "pyanalysis" / package).glob("*/__init__.py")}
        stale += [f"{package}/{name}" for name in re.findall(r"`([a-z][a-z0-9_]*)`", row)
                  if name not in have]
    assert not stale, stale


def test_every_module_has_its_test_file():
    """Issue 28, item 5: the tests mirror the code: every module pyanalysis/PKG/NAME.py has
    tests/test_PKG_NAME.py (a top-level module pyanalysis/NAME.py: tests/test_NAME.py)."""
    root = REPO_ROOT / "pyanalysis"
    missing = []
    for path in sorted(root.rglob("*.py")):
        if path.name == "__init__.py" or "jsbsim_root" in path.parts:
            continue
        parts = path.relative_to(root).with_suffix("").parts
        name = "test_" + "_".join(parts) + ".py"
        if not (REPO_ROOT / "tests" / name).is_file():
            missing.append(f"{path.relative_to(REPO_ROOT)} -> tests/{name}")
    assert not missing, missing
