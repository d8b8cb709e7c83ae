"""Shared fixtures: a fresh P.1127 for each test (JSBSim's own JSBSimTestCase pattern: no
test sees what another left in the property tree), the aircraft's data, the schemas, the
flights the handling-qualities tests share, and the ``slow`` marker.

Test layout, flat (pytest's default import mode needs unique basenames); a test goes with the
module it is about: ``pyanalysis/<pkg>/<mod>.py`` in ``test_<pkg>_<mod>.py`` (``test_cli.py``: the
plumbing of ``cli/__init__.py``), a top-level ``pyanalysis/<mod>.py`` in ``test_<mod>.py`` (``test_package.py``:
``__init__``); the JSBSim XML model itself in
``test_xml_<what>.py``; a published source's values against the whole model in ``test_source_<source>.py``;
cross-cutting checks keep their names (``test_docstrings.py``, ``test_readme.py``, ``test_scripts.py``).
"""

import os
from pathlib import Path

import pytest

os.environ.setdefault("MPLBACKEND", "Agg")  # as the tools choose: figures to files, none shown

from pyanalysis.model import aircraft_data, load_fdm  # noqa: E402

REPO_ROOT = Path(__file__).resolve().parents[1]
THESIS_NAME = "GAM-AE-68-11-winters-1968.txt"


def thesis_path() -> Path | None:
    """The thesis's text: $P1127_THESIS_TXT, else ../shared/thesis/ next to the checkout; None if
    neither is there (a clone outside the workplace)."""
    for c in (os.environ.get("P1127_THESIS_TXT"), REPO_ROOT.parent / "shared" / "thesis" / THESIS_NAME):
        if c and Path(c).is_file():
            return Path(c)
    return None


def thesis_lines() -> list:
    """The thesis's lines (line n is ``[n - 1]``); the calling test is skipped without the text."""
    path = thesis_path()
    if path is None:
        pytest.skip("thesis text not found: set P1127_THESIS_TXT")
    return path.read_text(encoding="utf-8").splitlines()


def quotes_off_their_lines(lines: list, quotes: dict) -> dict:
    """Of ``quotes`` (line number -> text), those not on their line, whitespace-normalised: line
    -> the line's first 100 characters. Empty when every quote is where it is cited."""
    def norm(text):
        return " ".join(text.split())
    return {n: lines[n - 1][:100] for n, q in quotes.items() if norm(q) not in norm(lines[n - 1])}


@pytest.fixture
def fdm():
    """A P.1127 loaded for this test alone (about 10 ms)."""
    return load_fdm()


@pytest.fixture(scope="session")
def data():
    """The aircraft's data, read once from a model of its own (immutable)."""
    return aircraft_data(load_fdm())


@pytest.fixture(scope="session")
def schema_dir():
    """JSBSim's XML schemas: $JSBSIM_SCHEMA_DIR, else ../shared/jsbsim-schema."""
    candidates = [os.environ.get("JSBSIM_SCHEMA_DIR"), REPO_ROOT.parent / "shared" / "jsbsim-schema"]
    for c in candidates:
        if c and (Path(c) / "JSBSim.xsd").is_file():
            return Path(c)
    pytest.skip("JSBSim's schemas not found: set JSBSIM_SCHEMA_DIR to the folder holding JSBSim.xsd")


# The flights the test files share, made once for the session (each file used to fly them again).
# Read-only: a test that changes a transition flies its own.

@pytest.fixture(scope="session")
def accelerating():
    """The accelerating transition flown in JSBSim with the attitude hold, the closed form at its
    points (no FGLinearization: test_fdm_fglinearization.py checks it on level trims)."""
    from pyanalysis.comparison import fly_accelerating
    return fly_accelerating(fglin_above_kts=None)


@pytest.fixture(scope="session")
def steady():
    """The nonaccelerating transition trimmed in JSBSim every 10 ft/s (no FGLinearization)."""
    from pyanalysis.comparison import fly_steady
    return fly_steady(fglin_above_kts=1e9)


@pytest.fixture(scope="session")
def steady_coarse():
    """The nonaccelerating transition trimmed every 50 ft/s (no FGLinearization)."""
    from pyanalysis.comparison import fly_steady
    return fly_steady(dV_fps=50.0, fglin_above_kts=1e9)


@pytest.fixture(scope="session")
def hold(accelerating):
    """The accelerating transition flown with the attitude hold (the handling tests' name)."""
    return accelerating


@pytest.fixture(scope="session")
def sas():
    """The accelerating transition flown with the pitch SAS, a point every 2.5 kt."""
    from pyanalysis.comparison import fly_accelerating
    return fly_accelerating(fglin_above_kts=None, pitch_control="sas", every_kts=2.5)


@pytest.fixture(scope="session")
def levels(sas, steady):
    """The handling-qualities levels of ``sas`` and of the nonaccelerating transition
    (``fly_steady(fglin_above_kts=1e9)``)."""
    import pandas as pd

    from pyanalysis.handling.levels import transition_levels
    from pyanalysis.report.export import hq_table
    fdm = load_fdm()
    return pd.concat([hq_table(transition_levels(sas, fdm)), hq_table(transition_levels(steady, fdm))],
                     ignore_index=True)


@pytest.fixture(scope="session")
def schedule():
    """The SAS's gain schedule as pyanalysis.handling.sas designs it from this model."""
    from pyanalysis.cli.design_sas import DESIGN_EVERY_KTS
    from pyanalysis.comparison import fly_accelerating
    from pyanalysis.handling.sas import design

    fdm = load_fdm()
    return design(fly_accelerating(fglin_above_kts=None, every_kts=DESIGN_EVERY_KTS), fdm, aircraft_data(fdm))


# A small study the studies' tests run (test_cli_design_study.py, test_studies_runner.py).
SMALL_STUDY = """
[study]
name = "small"
sampling = "lhs"
samples = {n}
seed = 5
[inputs]
cg_mac = {{ estimate = true }}
intake_x_in = {{ estimate = true }}
intake_z_in = {{ range = [-20.0, 20.0] }}
[outputs]
names = ["worst_t_double_s", "worst_V_kts", "stable_from_kts", "end_V_kts", "worst_re_per_s"]
derivatives = ["Mw", "Mq"]
axes = ["cg", "ac"]
at_kts = [50, 100]
"""


def exit_code(main, argv, capsys):
    """Run a tool's ``main(argv)`` that must exit (bad input): its exit code and the non-blank
    lines it wrote on stderr. The one copy (issue 28: it was in seven test files)."""
    with pytest.raises(SystemExit) as e:
        main(argv)
    err = capsys.readouterr().err
    return e.value.code, [line for line in err.splitlines() if line.strip()]


def refuse_calls(monkeypatch, module, *names, error: Exception):
    """Make ``module``'s functions ``names`` raise ``error`` if called: a test of a tool's
    argument checks then fails loudly, instead of doing the work, when a bad argument gets through."""
    def refused(*a, **k):
        raise error
    for name in names:
        monkeypatch.setattr(module, name, refused)


def one_error_line(prog, code, lines, *says):
    """Assert a refusal as the tools' contract has it: exit 2 and one line ``PROG: error: ...``
    holding each of ``says`` (``code`` and ``lines`` from :func:`exit_code`)."""
    assert code == 2 and len(lines) == 1, lines
    assert lines[0].startswith(f"{prog}: error: "), lines
    for s in says:
        assert s in lines[0], lines


def help_text(main, capsys, prog, **kwargs) -> str:
    """Run ``main(["--help"], **kwargs)``, assert it exits 0 with ``prog``'s usage on stdout, and
    return that text with its white space made single spaces (argparse wraps at the terminal)."""
    with pytest.raises(SystemExit) as e:
        main(["--help"], **kwargs)
    out = " ".join(capsys.readouterr().out.split())
    assert e.value.code == 0 and out.startswith(f"usage: {prog}"), out
    return out


def write_file(tmp_path, text, name="study.toml"):
    """Write ``text`` to ``tmp_path/name``; returns the path."""
    p = tmp_path / name
    p.write_text(text)
    return p

