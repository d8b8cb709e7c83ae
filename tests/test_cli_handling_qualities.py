"""pyanalysis.cli.handling_qualities (``scripts/handling_qualities.py``): its argument handling
and its output folder's refusals. The whole run (three flights and the levels, about 10 s) is
tested in test_scripts.py and test_cli_root.py.

The expected behaviour is the tools' documented contract (pyanalysis.cli's docstring, the
README's "What the scripts do"): bad arguments exit 2 with one line ``handling_qualities.py:
error: ...``; the output folder is checked before any work, and a folder holding files no run
of this tool wrote is refused in one line (an InputError: exit 1 through pyanalysis.cli.run);
--page writes the shipped model's page, so it refuses --root and --no-figures; a run that fails
leaves no folder behind. An autouse fixture makes the flights raise, so a check that let a bad
argument through fails loudly instead of flying.
"""

import functools
import json

import pytest

from conftest import exit_code, help_text, one_error_line, refuse_calls
from pyanalysis.cli import handling_qualities, run
from pyanalysis.errors import ModelError

PROG = "handling_qualities.py"


class Stop(ModelError):
    """What the patched flight raises: a model error, as a departed flight would."""


@pytest.fixture(autouse=True)
def no_flight(monkeypatch):
    """The flights raise Stop if reached (the tool imports them from pyanalysis.comparison)."""
    import pyanalysis.comparison as comparison
    refuse_calls(monkeypatch, comparison, "fly_accelerating", "fly_steady", error=Stop("the flight was reached"))


_one_line = functools.partial(one_error_line, PROG)


def test_help_names_the_outputs_and_the_default_folder(capsys):
    """--help: exit 0, the usage on stdout, its options and the default out/handling_qualities."""
    out = help_text(handling_qualities.main, capsys, PROG)
    for s in ("--out", "--page", "--no-figures", "--root", "--quiet", "out/handling_qualities",
              "MIL-F-8785C", "handling_qualities.csv"):
        assert s in out, s


@pytest.mark.parametrize("argv,says", [
    (["--page", "--root", "."], "--page writes the shipped model's page"),
    (["--page", "--no-figures"], "--page draws the page's figure"),
    (["--out", ""], "--out must name a path"),
    (["--root", "/no-such-folder-p1127"], "no such folder"),
    (["--bogus"], "unrecognized arguments"),
], ids=["page with root", "page without figures", "empty out", "root not there", "unknown option"])
def test_bad_arguments_are_one_line_and_exit_2(argv, says, tmp_path, capsys):
    """Each refused before anything is flown: exit 2, one line naming the option."""
    code, lines = exit_code(handling_qualities.main, [*argv, "--out", str(tmp_path / "hq")] if "--out" not in argv
                            else argv, capsys)
    _one_line(code, lines, says)
    assert not (tmp_path / "hq").exists()


def test_an_output_that_is_a_file_is_refused_first(tmp_path, capsys):
    """--out naming a file: one line naming --out, exit 2, the file left as it was."""
    target = tmp_path / "taken"
    target.write_text("mine")
    code, lines = exit_code(handling_qualities.main, ["--out", str(target)], capsys)
    _one_line(code, lines, "--out", str(target))
    assert target.read_text() == "mine"


@pytest.mark.parametrize("case", ["foreign files", "another tool's"])
def test_a_folder_this_tool_did_not_write_is_refused(case, tmp_path, capsys):
    """A folder with files and no manifest, or with another tool's manifest: refused in one line
    (InputError, exit 1 through run) before any flight, and every file left as it was."""
    out = tmp_path / "hq"
    out.mkdir()
    if case == "foreign files":
        (out / "notes.txt").write_text("mine")
    else:
        (out / "manifest.json").write_text(json.dumps({"tool": "hover.py"}))
    before = {p.name: p.read_text() for p in out.iterdir()}
    code = run(lambda: handling_qualities.main(["--out", str(out), "--quiet"]), PROG, exiting=False)
    lines = [ln for ln in capsys.readouterr().err.splitlines() if ln.strip()]
    assert code == 1 and len(lines) == 1 and lines[0].startswith(f"{PROG}: --out {out}"), lines
    assert ("no manifest.json" if case == "foreign files" else "hover.py") in lines[0], lines
    assert {p.name: p.read_text() for p in out.iterdir()} == before


def test_a_failed_run_leaves_no_folder_behind(tmp_path, capsys):
    """--out two folders deep that do not exist yet: the check makes and removes them (keep=False),
    and a run whose flight fails (a ModelError: one line, exit 1) leaves neither."""
    out = tmp_path / "a" / "b"
    code = run(lambda: handling_qualities.main(["--out", str(out), "--quiet"]), PROG, exiting=False)
    lines = [ln for ln in capsys.readouterr().err.splitlines() if ln.strip()]
    assert code == 1 and lines == [f"{PROG}: the flight was reached"], lines
    assert not (tmp_path / "a").exists()


def test_page_outside_a_checkout_is_refused(tmp_path, monkeypatch, capsys):
    """--page writes a checkout's docs/ and README.md: outside one, one line, exit 2."""
    monkeypatch.setattr(handling_qualities, "checkout_root", lambda: None)
    code, lines = exit_code(handling_qualities.main, ["--page", "--out", str(tmp_path / "hq")], capsys)
    _one_line(code, lines, "--page", "checkout")
