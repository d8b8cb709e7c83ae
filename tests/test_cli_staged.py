"""Issue 27, item 2: output folders written whole (pyanalysis.cli.staged). A run writes into a
hidden sibling and swaps it into place when complete; an interrupted run leaves the earlier
folder byte for byte; each folder has a manifest; a folder of another tool's, or of files no
run wrote, is refused in one line before anything is flown."""

import hashlib
import json

import pytest

from pyanalysis.cli import accel_transition, hover, staged
from pyanalysis.errors import InputError


def _tree(folder):
    return {str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(folder.rglob("*")) if p.is_file()}


def test_an_interrupted_run_leaves_the_earlier_folder_byte_for_byte(tmp_path, monkeypatch):
    """A run that fails (here: Ctrl-C while the report is written, the last step) leaves the
    earlier complete folder as it was, file for file, and no partial folder beside it."""
    out = tmp_path / "run"
    assert accel_transition.main(["--out", str(out), "--quiet", "--no-figures"]) == 0
    before = _tree(out)

    def interrupted(*a, **k):
        raise KeyboardInterrupt
    import pyanalysis.report.run_report as rr
    monkeypatch.setattr(rr, "transition_report", interrupted)
    with pytest.raises(KeyboardInterrupt):
        accel_transition.main(["--out", str(out), "--quiet", "--rate", "5", "--no-figures"])
    assert _tree(out) == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run"]


def test_manifest_says_what_wrote_the_folder(tmp_path):
    """The manifest: the tool, its options, the package version and each file's SHA-256,
    checked here against the files themselves."""
    from pyanalysis import __version__
    out = tmp_path / "hover"
    assert hover.main(["--out", str(out), "--duration", "1", "--no-figures"]) == 0
    m = json.loads((out / "manifest.json").read_text())
    assert m["tool"] == "hover.py" and m["version"] == __version__ and m["options"]["duration"] == 1.0
    files = _tree(out)
    files.pop("manifest.json")
    assert m["files"] == files


def test_another_tools_folder_and_a_foreign_folder_are_refused(tmp_path, capsys):
    """Two tools aimed at one folder: the second is refused in one line (exit 1), before it
    flies, and the folder is untouched; a folder holding files no run wrote is refused too
    (swapping it would delete them)."""
    out = tmp_path / "shared"
    assert hover.main(["--out", str(out), "--duration", "1", "--no-figures"]) == 0
    before = _tree(out)
    with pytest.raises(InputError, match="holds the outputs of hover.py"):
        accel_transition.main(["--out", str(out), "--quiet"])
    assert _tree(out) == before
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "notes.txt").write_text("mine")
    with pytest.raises(InputError, match="no manifest.json"):
        staged(mine, "hover.py", {})
    assert (mine / "notes.txt").read_text() == "mine"


@pytest.mark.slow
@pytest.mark.parametrize("after_s", [0.3, 0.9, 1.5, 2.1, 2.7, 3.3, 3.9])
def test_ctrl_c_at_any_moment_exits_130_or_completes(tmp_path, after_s):
    """Ctrl-C to the whole process group (as a terminal sends it) at moments spread over the
    default run (flight, tables, figures, report): either the run had finished (exit 0, the new
    folder whole: its manifest matches its files) or it exits 130 with one line on stderr (no
    "Exception ignored", no traceback) and the earlier folder byte for byte. Issue 27, item 5."""
    import os
    import signal
    import subprocess
    import sys
    import time
    from pathlib import Path
    script = Path(__file__).resolve().parents[1] / "scripts" / "accel_transition.py"
    out = tmp_path / "run"
    first = subprocess.run([sys.executable, str(script), "--out", str(out), "--quiet", "--no-figures"],
                           capture_output=True, text=True)
    assert first.returncode == 0, first.stderr
    before = _tree(out)
    p = subprocess.Popen([sys.executable, str(script), "--out", str(out), "--quiet", "--rate", "5"],
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, start_new_session=True)
    time.sleep(after_s)
    try:
        os.killpg(p.pid, signal.SIGINT)
    except ProcessLookupError:  # already finished
        pass
    err = p.communicate(timeout=60)[1]
    assert sorted(q.name for q in tmp_path.iterdir()) == ["run"]
    if p.returncode == 0:
        files = _tree(out)
        manifest = json.loads((out / "manifest.json").read_text())
        files.pop("manifest.json")
        assert manifest["files"] == files and manifest["options"]["rate"] == 5.0
    else:
        assert p.returncode == 130, err
        assert err == "accel_transition.py: interrupted\n"
        assert _tree(out) == before
