"""pyanalysis.cli (its ``__init__``): the plumbing every tool shares. The output path checked
before any work and an empty one refused, --out's help stating its default, the checkout found
(the page tools outside one ask for their folder), a console script per tool, an installed
copy recognised.

Most run the tools in-process (``main(argv)``), which is what the scripts call;
the exit codes of the real processes are checked in ``test_scripts.py``.
"""

from pathlib import Path

import pytest

from conftest import REPO_ROOT, exit_code
from pyanalysis.cli import accel_transition, export_derivatives, hover, reconstruct, steady_transition, validate_table1


@pytest.mark.parametrize("main,extra", [
    (accel_transition.main, []), (steady_transition.main, []), (hover.main, []),
], ids=["accel_transition", "steady_transition", "hover"])
@pytest.mark.parametrize("bad", ["file", "proc"])
def test_output_folder_is_checked_before_any_work(main, extra, bad, tmp_path, capsys):
    """An output folder that is a file, or cannot be made (/proc), is refused with one line and
    exit 2 before anything is flown (it used to fail after the whole flight)."""
    if bad == "file":
        target = tmp_path / "taken"
        target.write_text("")
    else:
        target = Path("/proc/p1127-test/x")
    code, lines = exit_code(main, ["--out", str(target), *extra], capsys)
    assert code == 2 and len(lines) == 1 and "--out" in lines[0], lines


@pytest.mark.parametrize("main,argv", [
    (export_derivatives.main, ["--transition", "accelerating", "--out", "/proc/p1127-test/d.csv"]),
    (validate_table1.main, ["--out", "/proc/p1127-test/v.md"]),
], ids=["export_derivatives", "validate_table1"])
def test_output_file_folder_is_checked_first(main, argv, capsys):
    code, lines = exit_code(main, argv, capsys)
    assert code == 2 and len(lines) == 1 and "--out" in lines[0], lines


@pytest.mark.parametrize("main", [accel_transition.main, steady_transition.main, hover.main, validate_table1.main])
def test_an_empty_output_path_is_refused(main, capsys):
    """--out "" is the current folder to pathlib: the outputs went into the repository's root."""
    code, lines = exit_code(main, ["--out", ""], capsys)
    assert code == 2 and len(lines) == 1 and "--out" in lines[0], lines


@pytest.mark.parametrize("main", [validate_table1.main, reconstruct.main], ids=["validate_table1", "reconstruct"])
def test_page_tools_outside_a_checkout_ask_for_the_folder(main, tmp_path, monkeypatch, capsys):
    """Issue 21, D10: the installed p1127-reconstruct made ./docs wherever it ran. Without a
    checkout (default None) the tools ask for --docs / --out and write nothing."""
    monkeypatch.chdir(tmp_path)
    code, lines = exit_code(main, ["--page-only"] if main is reconstruct.main else [], capsys)
    assert code == 2 and len(lines) == 1 and "not a checkout" in lines[0], lines
    assert list(tmp_path.iterdir()) == []


def test_the_checkout_is_found_and_every_tool_has_a_console_script():
    """In this checkout the page tools default to its docs/; pyproject.toml gives each tool in
    pyanalysis/cli a console script (validate_table1 had none)."""
    import tomllib
    from pyanalysis.cli import checkout_root
    assert checkout_root() == REPO_ROOT
    scripts = tomllib.loads((REPO_ROOT / "pyproject.toml").read_text())["project"]["scripts"].values()
    tools = {p.stem for p in (REPO_ROOT / "pyanalysis" / "cli").glob("*.py") if "\ndef cli() -> int:" in p.read_text()}
    assert {"accel_transition", "hover", "validate_table1"} <= tools  # the glob and the marker still find the tools
    assert tools == {s.split(":")[0].rsplit(".", 1)[1] for s in scripts}


def test_every_tool_runs_as_a_module_and_as_its_command():
    """Issue 27, item 7: ``python -m pyanalysis.cli.accel_transition --help`` printed nothing.
    Every tool in pyanalysis/cli answers --help as a module, with its usage line, exit 0; the
    installed console scripts (pyproject.toml's p1127-*) do too where they are on PATH."""
    import shutil
    import subprocess
    import sys
    import tomllib
    scripts = tomllib.loads((REPO_ROOT / "pyproject.toml").read_text())["project"]["scripts"]
    for command, target in scripts.items():
        module = target.split(":")[0]
        out = subprocess.run([sys.executable, "-m", module, "--help"], capture_output=True, text=True, timeout=60)
        assert out.returncode == 0 and out.stdout.startswith("usage: "), (module, out.stderr[-500:])
        exe = shutil.which(command)
        if exe:
            out = subprocess.run([exe, "--help"], capture_output=True, text=True, timeout=60)
            assert out.returncode == 0 and out.stdout.startswith("usage: "), (command, out.stderr[-500:])


@pytest.mark.parametrize("tool, default", [(accel_transition, "out/accel_transition"),
                                           (steady_transition, "out/steady_transition"), (hover, "out/hover")])
def test_out_help_states_its_default(tool, default, capsys):
    """Issue 21, D10: --out's help did not say where the outputs go."""
    with pytest.raises(SystemExit):
        tool.main(["--help"])
    assert default in " ".join(capsys.readouterr().out.split())


def test_an_installed_copy_is_recognised():
    """Issue 21, D10: design_sas.py without --xml edits the model's own systems/P1127-sas.xml,
    which in an installed package (site-packages) is not the user's to edit."""
    from pyanalysis.cli import installed_copy
    assert installed_copy(Path("/usr/lib/python3/dist-packages/pyanalysis/jsbsim/systems/P1127-sas.xml"))
    assert installed_copy(Path("/venv/lib/python3.12/site-packages/pyanalysis/systems/P1127-sas.xml"))
    assert not installed_copy(REPO_ROOT / "systems" / "P1127-sas.xml")


def test_handling_qualities_page_outside_a_checkout_is_refused(tmp_path, monkeypatch, capsys):
    """Issue 27, item 3: the installed p1127-handling-qualities --page wrote
    site-packages/docs/ and then failed on a missing README. Outside a checkout --page is
    refused in one line before anything is flown or written."""
    from pyanalysis.cli import handling_qualities
    monkeypatch.setattr(handling_qualities, "checkout_root", lambda: None)
    code, lines = exit_code(handling_qualities.main, ["--page", "--out", str(tmp_path / "hq")], capsys)
    assert code == 2 and len(lines) == 1 and "--page" in lines[0] and "checkout" in lines[0], lines
    assert not (tmp_path / "hq").exists()


def test_dataset_and_form_choices_come_from_the_registries():
    """Issue 28, item 3: --dataset and --form were typed by hand in six argparse sites; they come
    from DATASETS and FORMS through one helper each, so no tool names a data set or form itself."""
    import re

    from pyanalysis.model.datasets import DATASETS
    from pyanalysis.thesis.forms import FORMS
    for path in (REPO_ROOT / "pyanalysis" / "cli").glob("*.py"):
        text = path.read_text()
        assert not re.search(r'choices=\[?\(?"independent"', text), path.name
        assert not re.search(r'choices=\[?\(?"derived"', text), path.name
    help_text = " ".join(accel_transition.parser().format_help().split())
    assert "{" + ",".join(DATASETS) + "}" in help_text
    from pyanalysis.cli import export_derivatives
    import contextlib
    import io
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf), pytest.raises(SystemExit):
        export_derivatives.main(["--help"])
    assert "{" + ",".join(FORMS) + "}" in " ".join(buf.getvalue().split())
