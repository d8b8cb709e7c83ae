"""pyanalysis.__main__ (``python -m pyanalysis``): the ``root`` and ``version`` subcommands and
the argument errors, run as real processes (``subprocess``), their exit codes and output.

Where the expected values come from:

* ``root``: the checkout's own top-level ``aircraft/``, ``engine/``, ``systems/``, ``scripts/``
  (pyanalysis/model/files.py's docstring: in a checkout the package's root links to them), so
  the printed folder must hold the very files of the repository (``os.path.samefile``), and
  JSBSim's own command-line convention (``jsbsim --root DIR``) needs an absolute folder.
* ``version``: ``pyproject.toml``'s ``[project] version``, read with ``tomllib`` (the
  distribution's version; the package types its ``__version__`` separately).
* Errors: the contract of pyanalysis.cli's docstring, "Bad arguments exit 2 with one line
  (``prog: error: ...``), never a usage dump or a traceback".

The datcom, lateral-sas and fg-aircraft subcommands are tested in their modules' files; here
only their argument errors, which exit before any work. ``root`` and ``version`` run as real
processes (about 0.4 s each); the argument errors run in-process through ``main(argv)``, the
function ``python -m pyanalysis`` calls (conftest's ``exit_code``), to keep the file fast.
"""

import os
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

from conftest import REPO_ROOT, exit_code
from pyanalysis.__main__ import main


def _run(*args, cwd=None):
    """``python -m pyanalysis ARGS`` in a separate process: (exit code, stdout, stderr lines)."""
    out = subprocess.run([sys.executable, "-m", "pyanalysis", *args], capture_output=True, text=True, timeout=60,
                         cwd=cwd or REPO_ROOT)
    return out.returncode, out.stdout, [ln for ln in out.stderr.splitlines() if ln.strip()]


def test_root_prints_the_checkouts_model_folder(tmp_path):
    """``root`` prints one absolute folder (exit 0, nothing on stderr) whose aircraft, engine,
    systems and scripts are the checkout's own files, from any working folder."""
    code, out, err = _run("root", cwd=tmp_path)
    assert code == 0 and err == [], err
    lines = out.splitlines()
    assert len(lines) == 1
    root = Path(lines[0])
    assert root.is_absolute() and root.is_dir()
    for rel in ("aircraft/P1127/P1127.xml", "aircraft/P1127/P1127-aerodynamics.xml", "systems/Pegasus.xml",
                "scripts/accel_transition.xml"):
        assert os.path.samefile(root / rel, REPO_ROOT / rel), rel
    assert (root / "engine").is_dir() and os.path.samefile(root / "engine", REPO_ROOT / "engine")


def test_version_is_the_distributions():
    """``version`` and ``--version`` print pyproject.toml's [project] version, one line, exit 0."""
    want = tomllib.loads((REPO_ROOT / "pyproject.toml").read_text())["project"]["version"]
    for args in (("version",), ("--version",)):
        code, out, err = _run(*args)
        assert code == 0 and err == [], (args, err)
        assert out.splitlines() == [want], (args, out)


@pytest.mark.parametrize("args,says", [
    ((), "required"), (("bogus",), "invalid choice"), (("root", "extra"), "unrecognized arguments"),
    (("datcom-deck", "--out", "/"), "is a folder"),
    (("datcom-deck", "--out", "/no-such-folder-p1127/deck.dat"), "does not exist"),
    (("lateral-sas", "--xml", "/"), "is a folder"),
], ids=["no command", "unknown command", "extra argument", "deck into a folder", "deck into no folder",
        "lateral-sas into a folder"])
def test_bad_arguments_are_one_line_and_exit_2(args, says, capsys):
    """No subcommand, an unknown one, an extra argument, an output that is a folder or in a
    folder that does not exist: exit 2, one line ``python -m pyanalysis: error: ...``, nothing on
    stdout."""
    code, err = exit_code(main, list(args), capsys)
    assert code == 2 and len(err) == 1, err
    assert err[0].startswith("python -m pyanalysis: error: ") and says in err[0], err


def test_the_process_exit_code_of_a_bad_argument_is_2():
    """The same through a real process (``sys.exit(run(main, ...))``): exit 2 and one line."""
    code, out, err = _run("bogus")
    assert code == 2 and len(err) == 1 and "invalid choice" in err[0] and out == "", err


@pytest.mark.parametrize("args", [("datcom-deck",), ("datcom-deck", "--out", "x.dat", "--dataset", "guessed")],
                         ids=["deck without --out", "deck of an unknown data set"])
def test_a_subcommands_bad_argument_is_one_line_too(args, tmp_path, monkeypatch, capsys):
    """A subcommand's own argument error (a required option missing, a choice not among the
    data sets): exit 2 and one line, as for the top-level parser, and nothing written."""
    monkeypatch.chdir(tmp_path)
    code, err = exit_code(main, list(args), capsys)
    assert list(tmp_path.iterdir()) == []
    assert code == 2 and len(err) == 1, err
