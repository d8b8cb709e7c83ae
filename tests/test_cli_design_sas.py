"""pyanalysis.cli.design_sas (``scripts/design_sas.py``): its argument handling. The design
itself (13 s of flight and design) is tested in test_handling_sas.py and test_cli_root.py.

The expected behaviour is the tools' documented contract (pyanalysis.cli's docstring and the
README): bad arguments exit 2 with one line ``design_sas.py: error: ...``, never a usage dump;
an output that cannot be written is refused before any work; ``--root DIR`` must hold the
model's aircraft file, ``engine/`` and ``systems/``; without ``--xml`` an installed copy's
systems/P1127-sas.xml is not edited. Every test here must stop at the arguments: an autouse
fixture makes the flight raise, so a check that let a bad argument through fails loudly
instead of designing for 13 s and rewriting the checkout's XML.
"""

import functools

import pytest

from conftest import exit_code, help_text, one_error_line, refuse_calls
from pyanalysis.cli import design_sas

PROG = "design_sas.py"


@pytest.fixture(autouse=True)
def no_flight(monkeypatch):
    """The tool must not get as far as flying: fly_accelerating raises if it is reached."""
    import pyanalysis.comparison as comparison
    refuse_calls(monkeypatch, comparison, "fly_accelerating",
                 error=AssertionError("design_sas.main went past its argument checks and started the flight"))


_one_line = functools.partial(one_error_line, PROG)


def test_help_says_what_it_writes(capsys):
    """--help: exit 0, the usage on stdout, the options and the default file named."""
    out = help_text(design_sas.main, capsys, PROG)
    for s in ("--xml", "--root", "systems/P1127-sas.xml"):
        assert s in out, s


@pytest.mark.parametrize("bad,says", [
    ("folder", "is a folder, not a file"), ("missing", "does not exist"), ("proc", "--xml"), ("empty", "must name a path"),
], ids=["a folder", "in no folder", "unwritable", "empty"])
def test_an_xml_that_cannot_be_written_is_refused_first(bad, says, tmp_path, capsys):
    """--xml a folder, in a folder that does not exist, where no file can be made (/proc), or
    empty: one line naming --xml, exit 2, nothing flown and nothing made."""
    xml = {"folder": str(tmp_path), "missing": str(tmp_path / "no" / "sas.xml"), "proc": "/proc/p1127-test.xml",
           "empty": ""}[bad]
    code, lines = exit_code(design_sas.main, ["--xml", xml], capsys)
    _one_line(code, lines, "--xml", says)
    assert not (tmp_path / "no").exists()


@pytest.mark.parametrize("bad,says", [("missing", "no such folder"), ("file", "is a file, not a folder"),
                                      ("not a model", "not a JSBSim root of the P.1127")],
                         ids=["no such folder", "a file", "not a model"])
def test_a_root_that_is_not_a_model_is_refused(bad, says, tmp_path, capsys):
    """--root that does not exist, is a file, or lacks aircraft/P1127/P1127.xml, engine/ and
    systems/: one line naming --root, exit 2."""
    root = tmp_path / "root"
    if bad == "file":
        root.write_text("")
    elif bad == "not a model":
        (root / "systems").mkdir(parents=True)
    code, lines = exit_code(design_sas.main, ["--root", str(root), "--xml", str(tmp_path / "sas.xml")], capsys)
    _one_line(code, lines, "--root", says)
    if bad == "not a model":
        assert "aircraft/P1127/P1127.xml" in lines[0] and "engine/" in lines[0]


def test_an_installed_copy_is_not_edited_without_xml(monkeypatch, capsys):
    """Without --xml the default is the model's own systems/P1127-sas.xml; in an installed
    package (site-packages) the tool refuses in one line and asks for --xml."""
    monkeypatch.setattr(design_sas, "installed_copy", lambda path: True)
    code, lines = exit_code(design_sas.main, [], capsys)
    _one_line(code, lines, "installed copy", "--xml")


@pytest.mark.parametrize("argv", [["--bogus"], ["--xml"], ["positional"]],
                         ids=["unknown option", "option without its value", "stray argument"])
def test_malformed_command_lines_are_one_line(argv, capsys):
    """argparse's own errors go through the one-line parser too: exit 2, no usage dump."""
    code, lines = exit_code(design_sas.main, argv, capsys)
    _one_line(code, lines)


def test_design_points_every_5_kt_bookkeeping():
    """Bookkeeping between two modules: the design's spacing is 5 kt, and handling_qualities.py's
    SAS flight every 2.5 kt puts half its points between the design points, as its
    SAS_EVERY_KTS docstring says ("the schedule's design points (every 5 kt)")."""
    from pyanalysis.cli.handling_qualities import SAS_EVERY_KTS
    assert design_sas.DESIGN_EVERY_KTS == 5.0 == 2 * SAS_EVERY_KTS
