"""pyanalysis.cli.validate_table1 (``scripts/validate_table1.py``): its argument handling, and
the generated blocks it rewrites. The page itself (docs/validation.md, regenerated in
``pytest -m slow``) is tested in test_report_validation_page.py.

The expected behaviour is the tools' documented contract (pyanalysis.cli's docstring, the
README): bad arguments exit 2 with one line ``validate_table1.py: error: ...``; the output is
checked before any work; ``--root`` is refused with the reason (ROOT_REFUSED, README: the tool
writes the shipped model's page); outside a checkout there is no default page and ``--out`` is
asked for. An autouse fixture makes the comparison raise, so a check that let a bad argument
through fails loudly instead of running (and rewriting docs/).
"""

import functools
from pathlib import Path

import pytest

from conftest import REPO_ROOT, exit_code, help_text, one_error_line, refuse_calls
from pyanalysis.cli import validate_table1

PROG = "validate_table1.py"


@pytest.fixture(autouse=True)
def no_work(monkeypatch):
    """validation_results raises if reached (the tool imports it from pyanalysis.comparison.validation_results)."""
    import pyanalysis.comparison.validation_results as validation
    refuse_calls(monkeypatch, validation, "validation_results",
                 error=AssertionError("validate_table1.main went past its argument checks"))


_one_line = functools.partial(one_error_line, PROG)


def test_help_states_the_default_page(capsys):
    """--help: exit 0, the usage, and the page written without --out (the default given), or
    that there is none outside a checkout."""
    for default, says in ((Path("some/docs/validation.md"), "default: some/docs/validation.md"),
                          (None, "none outside a checkout")):
        out = help_text(validate_table1.main, capsys, PROG, default_out=default)
        assert says in out, out


def test_root_is_refused_with_its_reason(tmp_path, capsys):
    """Any --root (even the package's own model): one line, exit 2, the README's reason."""
    from pyanalysis.model import jsbsim_root
    for root in (tmp_path, jsbsim_root()):
        code, lines = exit_code(validate_table1.main, ["--root", str(root), "--out", str(tmp_path / "v.md")], capsys)
        _one_line(code, lines, "--root", "not taken by this tool", "docs/validation.md is the record of the shipped model")
    assert not (tmp_path / "v.md").exists()


@pytest.mark.parametrize("bad,says", [("folder", "is a folder, not a file"), ("missing folder", "cannot be written"),
                                      ("empty", "must name a path")],
                         ids=["a folder", "in a folder that cannot be made", "empty"])
def test_an_output_that_cannot_be_written_is_refused(bad, says, tmp_path, capsys):
    """--out a folder, a file in a folder that cannot be made (under /proc), or empty: one line
    naming --out, exit 2."""
    out = {"folder": str(tmp_path), "missing folder": "/proc/p1127-test/validation.md", "empty": ""}[bad]
    code, lines = exit_code(validate_table1.main, ["--out", out], capsys)
    _one_line(code, lines, "--out", says)


def test_outside_a_checkout_out_is_asked_for(tmp_path, monkeypatch, capsys):
    """No checkout (default_out None) and no --out: one line asking for --out, nothing written."""
    monkeypatch.chdir(tmp_path)
    code, lines = exit_code(validate_table1.main, [], capsys)
    _one_line(code, lines, "--out FILE is needed", "not a checkout")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("argv", [["--bogus"], ["--out"]], ids=["unknown option", "option without its value"])
def test_malformed_command_lines_are_one_line(argv, capsys):
    """argparse's own errors: one line, exit 2."""
    code, lines = exit_code(validate_table1.main, argv, capsys)
    _one_line(code, lines)


@pytest.mark.parametrize("path,begin,end", [
    ("README.md", validate_table1.README_BEGIN, validate_table1.README_END),
    ("docs/errata.md", validate_table1.ERRATA_BEGIN, validate_table1.ERRATA_END),
], ids=["README", "errata"])
def test_the_checkouts_pages_hold_the_blocks_it_rewrites(path, begin, end):
    """The tool rewrites only the text between its markers, and skips a page without them: the
    checkout's README.md and docs/errata.md each hold the pair once, in order, so the blocks are
    kept up to date (a marker lost would silently stop the updates)."""
    text = (REPO_ROOT / path).read_text()
    assert text.count(begin) == 1 and text.count(end) == 1, path
    assert text.index(begin) < text.index(end)
