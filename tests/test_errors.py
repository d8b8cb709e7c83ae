"""pyanalysis.errors: each error subclasses what a caller would catch, and the model files'
errors are translated at one place, naming the file and JSBSim's line."""

import re
import shutil
from pathlib import Path

import pytest

from pyanalysis.errors import InputError, ModelError, ModelFileError, TrimError
from pyanalysis.model import jsbsim_root, load_fdm

PACKAGE = Path(__file__).resolve().parents[1] / "pyanalysis"


def test_the_hierarchy():
    assert issubclass(InputError, ValueError) and issubclass(InputError, ModelError)
    assert issubclass(ModelFileError, ModelError) and issubclass(TrimError, ModelError)
    assert not issubclass(ModelFileError, ValueError)


def test_a_bad_argument_is_a_value_error(data):
    from pyanalysis.thesis.transition_programs import accelerating
    with pytest.raises(ValueError, match="nozzle rate must be positive"):
        accelerating(data, rate_dps=-1.0)
    with pytest.raises(ValueError, match="unknown data set"):
        load_fdm(dataset="guessed")


def test_a_malformed_aircraft_file_names_the_file_and_line(tmp_path):
    """D4 of issue 21: one tag broken in the aircraft file; JSBSim's own error is translated
    into one ModelFileError line with the file and JSBSim's line number."""
    root = tmp_path / "root"
    for sub in ("aircraft", "engine", "systems"):
        shutil.copytree(jsbsim_root() / sub, root / sub, symlinks=False)
    path = root / "aircraft" / "P1127" / "P1127.xml"
    path.write_text(path.read_text().replace("<metrics>", "<metrics", 1))
    with pytest.raises(ModelFileError) as e:
        load_fdm(root=root)
    msg = str(e.value)
    assert "\n" not in msg and "P1127.xml" in msg and re.search(r"line \d+", msg), msg


def test_no_private_name_is_imported_across_modules():
    """No ``from module import _name`` anywhere in the package: what another module needs is
    public (an alias such as ``import modes as _modes`` imports a public name)."""
    bad = []
    for path in PACKAGE.rglob("*.py"):
        for n, line in enumerate(path.read_text().splitlines(), 1):
            m = re.match(r"\s*from\s+\S+\s+import\s+(.+)", line)
            if m:
                names = [x.strip().split(" as ")[0] for x in m.group(1).strip("()\\ ").split(",")]
                bad += [f"{path.relative_to(PACKAGE)}:{n}: {x}" for x in names if x.startswith("_")
                        and not x.startswith("__")]
    assert not bad, bad


def test_no_assertion_error_in_library_code():
    """Library code raises the package's errors or a builtin a caller can branch on, never
    AssertionError (which ``python -O`` would also strip were it an ``assert``)."""
    hits = [f"{p.relative_to(PACKAGE)}" for p in PACKAGE.rglob("*.py") if "AssertionError" in p.read_text()]
    assert not hits, hits


def test_user_errors_are_input_errors_and_the_rest_is_named():
    """Issue 28, item 5: 27 plain ``raise ValueError`` remained against errors.py's promise that
    every error a user can cause is an InputError. What remains raises on a broken invariant of
    the package's own data or code, not on a user's input; each is named here, with why."""
    import re

    from conftest import REPO_ROOT
    invariants = {
        "stability.py": "Zwdot = 1 and unpaired complex roots: the quartic's own algebra",
        "model/datasets.py": "a script that does not name the P1127 aircraft once: the package's script",
        "report/csvfile.py": "a column without a unit: the package's CSV contract",
        "identification/dataset.py": "the independent aircraft file's patterns: the package's XML",
        "datcom/rates.py": "an unknown internal term name",
        "datcom/charts.py": "a digitized chart whose values do not fit its grids",
        "cli/__init__.py": "a tool asking for a form outside the registry",
        "handling/criteria.py": "a longitudinal model without four roots",
    }
    found = set()
    for path in (REPO_ROOT / "pyanalysis").rglob("*.py"):
        if "jsbsim_root" in path.parts:
            continue
        if re.search(r"raise ValueError\b", path.read_text()):
            found.add(str(path.relative_to(REPO_ROOT / "pyanalysis")))
    assert found == set(invariants), found ^ set(invariants)
