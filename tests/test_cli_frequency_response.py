"""pyanalysis.cli.frequency_response (``scripts/frequency_response.py``): what it cannot do
refused in one line (exit 2), the folder it writes whole with its manifest, and its summary
the peaks of the doublets it wrote."""

import hashlib
import json
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

from conftest import REPO_ROOT, exit_code
from pyanalysis.cli import frequency_response as tool
from pyanalysis.report.frequency import DOUBLET_UNITS, FREQUENCY_UNITS


def _exit_code(argv, capsys):
    return exit_code(tool.main, argv, capsys)


@pytest.mark.parametrize("argv,option", [
    (["--speeds", "-10"], "--speeds"), (["--speeds", "nan"], "--speeds"), (["--speeds", "fast"], "--speeds"),
    (["--amplitude-stick", "0"], "--amplitude-stick"), (["--amplitude-aileron", "1.5"], "--amplitude-aileron"),
    (["--bogus"], "--bogus"), (["--root", "/nonexistent-p1127-root"], "--root"),
], ids=["negative speed", "nan speed", "word", "zero stick", "aileron past its travel", "unknown option",
        "no such root"])
def test_bad_arguments_give_one_line_and_exit_2(argv, option, tmp_path, capsys):
    code, lines = _exit_code([*argv, "--out", str(tmp_path / "o"), "--quiet"], capsys)
    assert code == 2 and len(lines) == 1 and option in lines[0], lines
    assert not (tmp_path / "o").exists() or not any((tmp_path / "o").iterdir())


def test_a_speed_the_transition_does_not_reach_gives_one_line_naming_the_range(tmp_path, capsys):
    """The transition ends at about 236 kt (nozzles aft): 300 kt is refused after the flight,
    in one line naming the speed and the range flown, exit 2, nothing written: not even the
    folder (issue 27, item 9: a failed run left an empty one)."""
    out = tmp_path / "o"
    code, lines = _exit_code(["--speeds", "120", "300", "--out", str(out), "--quiet"], capsys)
    assert code == 2 and len(lines) == 1, lines
    assert "--speeds 300 kt" in lines[0] and "reaches 0 to 236." in lines[0], lines
    assert not out.exists() and list(tmp_path.iterdir()) == []


def test_a_stick_doublet_past_the_sticks_travel_is_refused(tmp_path, capsys):
    """At 200 kt the stick stands at -1.8 in; 7 in aft of it is past the travel's -8.66 in."""
    code, lines = _exit_code(["--speeds", "200", "--amplitude-stick", "7", "--out", str(tmp_path), "--quiet"],
                             capsys)
    assert code == 2 and len(lines) == 1 and "--amplitude-stick 7 in" in lines[0] and "travel" in lines[0], lines


def test_an_output_that_is_a_file_is_refused(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("")
    code, lines = _exit_code(["--out", str(blocker), "--quiet"], capsys)
    assert code == 2 and len(lines) == 1 and "--out" in lines[0], lines


def test_the_folder_holds_its_files_and_manifest(tmp_path, capsys):
    """The files named, each column's unit, a manifest with every file's SHA-256; the
    summary's peaks are those of doublets.csv; the doublet JSBSim was fed integrates to zero."""
    out = tmp_path / "fr"
    assert tool.main(["--speeds", "120", "200", "--out", str(out), "--quiet"]) == 0
    printed = capsys.readouterr().out
    files = sorted(str(p.relative_to(out)) for p in out.rglob("*") if p.is_file())
    assert files == ["doublets.csv", "figures/bode.png", "figures/doublets.png", "frequency_response.csv",
                     "manifest.json"]
    m = json.loads((out / "manifest.json").read_text())
    assert m["tool"] == "frequency_response.py" and m["options"]["speeds"] == [120.0, 200.0]
    assert m["files"] == {f: hashlib.sha256((out / f).read_bytes()).hexdigest() for f in files if f != "manifest.json"}

    freq = pd.read_csv(out / "frequency_response.csv", comment="#")
    dbl = pd.read_csv(out / "doublets.csv", comment="#")
    assert list(freq.columns) == list(FREQUENCY_UNITS) and list(dbl.columns) == list(DOUBLET_UNITS)
    assert set(zip(freq["input"], freq["output"])) == {("stick_in", "q_rad_sec"), ("aileron_norm", "p_rad_sec")}
    assert sorted(np.round(freq.V_kts.unique())) == [120.0, 200.0] and set(dbl.model) == {"jsbsim", "linear"}
    for (V, inp, model), g in dbl.groupby(["V_kts", "input", "model"]):
        dt = np.diff(g.t_s.to_numpy())
        assert abs(np.sum(g.input_value.to_numpy()[:-1] * dt)) <= 1e-9, (V, inp, model)
    from pyanalysis.report.frequency import doublet_peaks
    for r in doublet_peaks(dbl).itertuples():
        assert f"{r.peak_jsbsim:+.4g} against {r.peak_linear:+.4g} rad/s ({r.difference_pct:+.1f} %)" in printed


def test_no_figures_leaves_them_out(tmp_path):
    out = tmp_path / "fr"
    assert tool.main(["--speeds", "120", "--out", str(out), "--quiet", "--no-figures"]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["doublets.csv", "frequency_response.csv", "manifest.json"]


@pytest.mark.slow
def test_the_script_runs_as_a_program(tmp_path):
    """scripts/frequency_response.py, the default speeds, in a process of its own: exit 0 and
    the summary's three speeds."""
    r = subprocess.run([sys.executable, str(REPO_ROOT / "scripts" / "frequency_response.py"), "--out",
                        str(tmp_path / "fr"), "--quiet"], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    for V in ("40 kt", "120 kt", "200 kt"):
        assert V in r.stdout, r.stdout
    assert (tmp_path / "fr" / "figures" / "bode.png").is_file()


def test_help():
    r = subprocess.run([sys.executable, str(REPO_ROOT / "scripts" / "frequency_response.py"), "--help"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and "--speeds" in r.stdout and "--amplitude-stick" in r.stdout
