"""The command-line entry points (scripts/*.py): their outputs, and one-line errors for bad input."""

import subprocess
import sys

import pandas as pd
import pytest

from conftest import REPO_ROOT


SCRIPTS = REPO_ROOT / "scripts"


def _run(*args, cwd=None):
    return subprocess.run([sys.executable, *map(str, args)], capture_output=True, text=True, timeout=120, cwd=cwd)


@pytest.mark.parametrize("script", ["accel_transition.py", "steady_transition.py", "export_derivatives.py",
                                    "validate_table1.py", "hover.py", "reconstruct.py"])
def test_help(script):
    out = _run(SCRIPTS / script, "--help")
    assert out.returncode == 0 and "usage" in out.stdout.lower()


@pytest.mark.parametrize("args", [
    ("accel_transition.py", "--rate", "-1"),
    ("accel_transition.py", "--nozzle0", "120"),
    ("accel_transition.py", "--bogus"),
    ("steady_transition.py", "--dv", "0"),
    ("steady_transition.py", "--alpha", "30"),
    ("export_derivatives.py", "--transition", "sideways", "--out", "x.csv"),
    ("export_derivatives.py", "--transition", "accelerating"),
    ("steady_transition.py", "--dv", "inf"),
    ("hover.py", "--duration", "-5"),
    ("validate_table1.py", "--bogus"),
    ("reconstruct.py", "--popsize", "0"),
    ("reconstruct.py", "--docs", "/proc/p1127-test"),
], ids=lambda a: " ".join(a))
def test_bad_arguments_give_one_line_and_exit_2(args, tmp_path):
    out = _run(SCRIPTS / args[0], *args[1:], cwd=tmp_path)
    assert out.returncode == 2, out.stderr
    lines = [line for line in out.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and "error" in lines[0] and "Traceback" not in out.stderr, out.stderr


def test_unwritable_output_gives_one_line_and_exit_2(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("")
    out = _run(SCRIPTS / "hover.py", "--out", blocker / "sub", "--duration", "0.1", cwd=tmp_path)
    assert out.returncode == 2 and "Traceback" not in out.stderr, out.stderr
    assert len([line for line in out.stderr.splitlines() if line.strip()]) == 1, out.stderr


@pytest.mark.slow
def test_accel_transition_outputs(tmp_path):
    """The main job's output contract (transitions issue): the CSV files with their columns, in
    its default run (no cross-check: issue 18; the figures: issue 27)."""
    out = _run(SCRIPTS / "accel_transition.py", "--out", tmp_path, "--quiet")
    assert out.returncode == 0, out.stderr
    ts = pd.read_csv(tmp_path / "timeseries.csv", comment="#")
    for col in ("t_s", "V_kts", "alpha_deg", "gamma_deg", "theta_deg", "nozzle_deg", "rpm_pct", "stick_in",
                "tail_incidence_deg", "rcs_moment_lbft", "thrust_cold_lbf", "thrust_hot_lbf", "h_ft"):
        assert col in ts.columns, col
    d = pd.read_csv(tmp_path / "derivatives.csv", comment="#")
    assert list(d.columns) == ["point", "V_kts", "alpha_deg", "theta_deg", "nozzle_deg", "source", "frame", "Xu", "Xw", "Zu",
                               "Zw", "Zwdot", "Zq", "Mu", "Mw", "Mwdot", "Mq"]
    assert set(d["source"]) == {"jsbsim", "closed_form", "hawker_siddeley"}
    assert set(d["frame"]) == {"body_cg", "body_ac", "wind_ac"}
    n = pd.read_csv(tmp_path / "derivatives_nondimensional.csv", comment="#")
    assert list(n.columns[:5]) == ["point", "V_kts", "h_ft", "source", "frame"] and "Cm_alpha" in n.columns
    assert len(n) == len(d[d.source != "hawker_siddeley"])  # a row per row of the sources it scales
    shapes = pd.read_csv(tmp_path / "mode_shapes.csv", comment="#")
    assert {"u_per_theta", "q_phase_deg", "mode_name"} <= set(shapes.columns) and set(shapes.source) == {
        "jsbsim", "closed_form"}
    r = pd.read_csv(tmp_path / "roots.csv", comment="#")
    assert list(r.columns) == ["point", "V_kts", "source", "plane", "re", "im", "t_double_s", "t_half_s", "period_s",
                               "mode_name"]
    assert set(r["source"]) == {"jsbsim", "closed_form"}  # fglinearization with --cross-check (test_report_run_report.py)
    assert {f.name for f in (tmp_path / "figures").glob("*.png")} >= {"time_history.png", "roots.png"}
    # The lateral rows (issue: lateral rows in roots.csv with a plane column) are lateral_roots.csv's.
    assert set(r["plane"]) == {"longitudinal", "lateral"}
    lat = pd.read_csv(tmp_path / "lateral_roots.csv", comment="#")
    assert len(r[r.plane == "lateral"]) == len(lat) and set(r[r.plane == "lateral"].source) == {"jsbsim"}
    assert len(r[r.plane == "longitudinal"]) % 4 == 0  # four roots a point and source
    assert "end of transition" in out.stdout and "every root stable from" in out.stdout


@pytest.mark.parametrize("args, message", [
    (["design_sas.py", "--xml", "{tmp}"], "is a folder"),
    # issue 21, D5: refused before the design's flight, not after it
    (["design_sas.py", "--xml", "{tmp}/no-such-folder/sas.xml"], "does not exist"),
    (["handling_qualities.py", "--out", "{file}"], "--out"),
    # issue 27, item 5: a seed numpy refuses was a traceback
    (["reconstruct.py", "--seeds", "-1"], "--seeds must be at least 0"),
    (["reconstruct.py", "--seeds", "4294967296"], "--seeds must be at most 2**32 - 1"),
    (["reconstruct.py", "--popsize", "0"], "--popsize must be at least 1"),
])
def test_bad_arguments_get_one_line(tmp_path, args, message):
    f = tmp_path / "a-file"
    f.write_text("")
    argv = [a.format(tmp=tmp_path, file=f) for a in args]
    r = subprocess.run([sys.executable, str(REPO_ROOT / "scripts" / argv[0]), *argv[1:]], capture_output=True,
                       text=True)
    assert r.returncode == 2 and message in r.stderr and len(r.stderr.strip().splitlines()) == 1, r.stderr


@pytest.mark.parametrize("args, named", [
    (("export_derivatives.py", "--transition", "accelerating", "--out", "/proc/p1127-x.csv"),
     "--out /proc/p1127-x.csv: its folder /proc cannot be written"),
    (("validate_table1.py", "--out", "/proc/p1127-x.md"), "--out /proc/p1127-x.md: its folder /proc cannot be written"),
    (("accel_transition.py", "--out", "/proc/p1127-x"), "--out /proc/p1127-x cannot be written"),
], ids=lambda a: " ".join(a) if isinstance(a, tuple) else "")
def test_an_unwritable_output_is_named_as_given(args, named, tmp_path):
    """Issue 27, item 9: the refusal names the path as given, then its folder (``--out
    /proc/x.csv`` was refused as ``--out /proc``)."""
    out = _run(SCRIPTS / args[0], *args[1:], cwd=tmp_path)
    assert out.returncode == 2 and named in out.stderr, out.stderr
