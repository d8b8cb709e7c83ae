"""pyanalysis.cli.accel_transition (``scripts/accel_transition.py``, the main job): what it
cannot fly refused before the flight, a departure or a flight past the model's speed range
said in one line, and what it writes (no stale figures, the cross-check only on request, the
handling-qualities tables, the data set named).
"""

import subprocess
import sys

import pandas as pd
import pytest

from conftest import REPO_ROOT, exit_code
from pyanalysis.cli import accel_transition
from pyanalysis.fdm.transition_flights import minimum_rate_dps, script_end_s


def test_slow_rate_is_refused_first_with_its_limit(capsys):
    """--rate below the script's limit (the start angle over its end time) is refused at once,
    with the limit, instead of failing after the whole flight; --help states the limit."""
    slowest = minimum_rate_dps()
    assert slowest == pytest.approx(84.0 / script_end_s())
    code, lines = exit_code(accel_transition.main, ["--rate", f"{0.9 * slowest:g}", "--out", "x"], capsys)
    assert code == 2 and len(lines) == 1 and f"{slowest:.3g}" in lines[0]
    assert f"{slowest:.2f} deg/s" in " ".join(accel_transition.parser().format_help().split())


def test_slow_transitionexit_code(tmp_path):
    out = subprocess.run([sys.executable, str(REPO_ROOT / "scripts" / "accel_transition.py"), "--rate", "0.3",
                          "--nozzle0", "30", "--out", str(tmp_path), "--quiet"], capture_output=True, text=True,
                         timeout=120)
    lines = [line for line in out.stderr.splitlines() if line.strip()]
    assert out.returncode == 1 and len(lines) == 1 and "departed" in lines[0], out.stderr
    assert not (tmp_path / "roots.csv").exists()


@pytest.mark.parametrize("argv,option", [
    (["--nozzle0", "0"], "--nozzle0"), (["--rate", "1e9"], "--rate"), (["--rate", "101"], "--rate"),
    # issue 27, item 9: 1e-300 deg was accepted where 0 was refused; less than one frame's
    # retraction (3.5/120 deg) is nothing to retract
    (["--nozzle0", "1e-300"], "--nozzle0"), (["--nozzle0", "0.02"], "--nozzle0"),
], ids=["nozzle0 0", "rate 1e9", "rate 101", "nozzle0 1e-300", "nozzle0 under a frame"])
def test_accel_transition_refuses_what_it_cannot_fly(argv, option, capsys):
    code, lines = exit_code(accel_transition.main, [*argv, "--out", "x"], capsys)
    assert code == 2 and len(lines) == 1 and option in lines[0], lines


@pytest.mark.slow
def test_a_transition_past_the_models_speed_range_warns(tmp_path):
    """At 1 deg/s the transition accelerates to about 400 kt before the nozzles are aft:
    beyond the model's incompressible data (300 kt), which the tool says in one line."""
    r = subprocess.run([sys.executable, str(REPO_ROOT / "scripts" / "accel_transition.py"), "--rate", "1",
                        "--out", str(tmp_path / "o"), "--quiet", "--no-figures"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    warn = [ln for ln in r.stderr.splitlines() if "warning" in ln]
    assert len(warn) == 1 and "beyond 300 kt" in warn[0], r.stderr


def test_no_figures_leaves_no_stale_figures(tmp_path, capsys):
    """Issue 27, item 3: the default run draws every figure and embeds it in report.html (the
    seven of the report's captions, each the PNG on disk). Issue 21, D8, and issue 27: a run
    with --no-figures into that folder leaves none of the earlier figures (the folder is
    written whole), and its manifest lists exactly the files there."""
    import base64
    import json
    import re

    from pyanalysis.report.run_report import FIGURE_CAPTIONS
    out = tmp_path / "run"
    assert accel_transition.main(["--out", str(out), "--quiet"]) == 0
    drawn = {p.name: p.read_bytes() for p in (out / "figures").glob("*.png")}
    assert set(drawn) == set(FIGURE_CAPTIONS) and len(drawn) == 7
    embedded = [base64.b64decode(m) for m in
                re.findall(r"src=.data:image/png;base64,([^'\"]+)", (out / "report.html").read_text())]
    assert sorted(embedded) == sorted(drawn.values())
    assert accel_transition.main(["--out", str(out), "--quiet", "--no-figures"]) == 0
    assert not (out / "figures").exists()
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["tool"] == "accel_transition.py" and manifest["options"]["figures"] is False
    on_disk = {str(p.relative_to(out)) for p in out.rglob("*") if p.is_file()} - {"manifest.json"}
    assert set(manifest["files"]) == on_disk


def test_no_cross_check_leaves_out_fglinearization(tmp_path):
    """Issue 18, speed: the cross-check is an option (off by default, --cross-check); without
    it roots.csv has no fglinearization rows and the report says it was off."""
    assert accel_transition.main(["--out", str(tmp_path), "--quiet", "--no-figures"]) == 0
    r = pd.read_csv(tmp_path / "roots.csv", comment="#")
    assert "fglinearization" not in set(r.source) and {"jsbsim", "closed_form"} <= set(r.source)
    assert "FGLinearization cross-check | False" in (tmp_path / "report.md").read_text()


@pytest.mark.slow
def test_handling_qualities_csv_has_the_issue_columns(tmp_path):
    out = tmp_path / "acc"
    r = subprocess.run([sys.executable, str(REPO_ROOT / "scripts" / "accel_transition.py"), "--out", str(out),
                        "--quiet", "--no-figures", "--pitch-control", "sas"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    t = pd.read_csv(out / "handling_qualities.csv", comment="#")
    assert {"V_kts", "source", "sas", "mode_name", "criterion", "value", "level"} <= set(t.columns)
    c = pd.read_csv(out / "control_derivatives.csv", comment="#")
    assert set(c.input) == {"stick_in", "nozzle_deg", "rpm_pct", "aileron_norm", "rudder_norm"}
    assert set(c.source) == {"jsbsim", "closed_form"}


@pytest.mark.slow
def test_outputs_name_their_data_set(tmp_path, capsys):
    """accel_transition.py --dataset reconstructed writes the output contract, naming its data set."""
    import pandas as pd

    from pyanalysis.cli import accel_transition
    assert accel_transition.main(["--dataset", "reconstructed", "--out", str(tmp_path), "--quiet",
                                  "--no-figures"]) == 0
    assert "data set: reconstructed" in capsys.readouterr().out
    for name in ("timeseries.csv", "derivatives.csv", "roots.csv"):
        assert "(reconstructed data set)" in (tmp_path / name).read_text().splitlines()[0], name
        pd.read_csv(tmp_path / name, comment="#")
    assert "(reconstructed data set)" in (tmp_path / "table1_comparison.md").read_text()
