"""The package as a user installs it: a wheel that carries the model, the public entry
points, no XML parsed at import, ``python -m pyanalysis``, and this checkout's code under test."""

import importlib.util
import os
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

import pyanalysis
from conftest import REPO_ROOT


def test_tests_import_this_checkouts_package():
    """pytest puts this checkout first (pyproject's pythonpath): an editable install of another
    clone must not be what these tests test."""
    assert Path(pyanalysis.__file__).resolve().is_relative_to(REPO_ROOT)


def test_public_entry_points_import_from_the_package():
    for name in ("load_fdm", "apply_state", "aircraft_data", "FlightState", "Derivatives", "trim", "linearize",
                 "fly_accelerating", "fly_steady", "accelerating", "nonaccelerating", "jsbsim_root",
                 "ModelError", "TrimError", "load_table1", "closed_form_derivatives"):
        assert getattr(pyanalysis, name) is not None, name
    with pytest.raises(AttributeError):
        pyanalysis.no_such_thing  # noqa: B018


def test_no_xml_is_parsed_at_import():
    """Importing every module of the package parses no XML (the model is read on first use)."""
    code = ("import xml.etree.ElementTree as ET, pkgutil, importlib\n"
            "calls = []\n"
            "orig = ET.parse\n"
            "ET.parse = lambda *a, **k: calls.append(a) or orig(*a, **k)\n"
            "import pyanalysis\n"
            "for m in pkgutil.walk_packages(pyanalysis.__path__, 'pyanalysis.'):\n"
            "    importlib.import_module(m.name)\n"
            "print(len(calls))\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60, cwd=REPO_ROOT)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "0"


def test_python_m_pyanalysis_root_prints_the_jsbsim_root():
    out = subprocess.run([sys.executable, "-m", "pyanalysis", "root"], capture_output=True, text=True, timeout=60,
                         cwd=REPO_ROOT)
    assert out.returncode == 0, out.stderr
    root = Path(out.stdout.strip())
    assert (root / "aircraft" / "P1127" / "P1127.xml").is_file() and (root / "scripts" / "accel_transition.xml").is_file()


def test_python_m_pyanalysis_version():
    out = subprocess.run([sys.executable, "-m", "pyanalysis", "--version"], capture_output=True, text=True,
                         timeout=60, cwd=REPO_ROOT)
    import pyanalysis
    assert out.returncode == 0 and out.stdout.strip() == pyanalysis.__version__


@pytest.mark.skipif(importlib.util.find_spec("setuptools") is None or importlib.util.find_spec("wheel") is None,
                    reason="building the wheel offline needs setuptools and wheel (the test extras)")
@pytest.mark.slow
def test_a_wheel_carries_the_model_and_loads_outside_the_checkout(tmp_path):
    """A non-editable install used to fail: the XML was not package data and the code found it
    through the checkout. Build the wheel, install it into a bare folder, and load the aircraft
    from /tmp's side of the world (no checkout on the path)."""
    wheel_dir = tmp_path / "wheel"
    out = subprocess.run([sys.executable, "-m", "pip", "wheel", str(REPO_ROOT), "--no-deps", "--no-build-isolation",
                          "-q", "-w", str(wheel_dir)], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    wheel = next(wheel_dir.glob("*.whl"))
    names = set(zipfile.ZipFile(wheel).namelist())
    for member in ("pyanalysis/model/jsbsim_root/aircraft/P1127/P1127.xml",
                   "pyanalysis/model/jsbsim_root/aircraft/P1127/hover500.xml",
                   "pyanalysis/model/jsbsim_root/systems/Pegasus.xml",
                   "pyanalysis/model/jsbsim_root/systems/P1127-fcs.xml",
                   "pyanalysis/model/jsbsim_root/scripts/accel_transition.xml",
                   "pyanalysis/thesis/data/table1_hawker_siddeley.csv",
                   "pyanalysis/identification/data/reconstructed.json",
                   "pyanalysis/model/jsbsim_root/aircraft/P1127-reconstructed/P1127-reconstructed.xml",
                   "pyanalysis/model/jsbsim_root/aircraft/P1127-reconstructed-fortran/P1127-reconstructed-fortran.xml",
                   "pyanalysis/model/jsbsim_root/aircraft/P1127/P1127-aerodynamics.xml"):
        assert member in names, member
    site = tmp_path / "site"
    out = subprocess.run([sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--target", str(site), str(wheel)],
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    # every data set of the registry loads (issue 27: the wheel had no reconstructed-fortran)
    code = ("import pyanalysis, pathlib; f = pyanalysis.load_fdm(); "
            "assert pathlib.Path(pyanalysis.__file__).is_relative_to(pathlib.Path(r'%s')); "
            "from pyanalysis.model.datasets import DATASETS; "
            "[pyanalysis.load_fdm(dataset=d) for d in DATASETS]; "
            "print(len(pyanalysis.load_table1()), f['inertia/weight-lbs'])" % site)
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=120, cwd="/", env=env)
    assert out.returncode == 0, out.stderr[-2000:]
    assert out.stdout.split()[0] == "7"
    # Issue 26: the FlightGear aircraft from the installed wheel, its links into the wheel's copy
    fg = tmp_path / "fg"
    out = subprocess.run([sys.executable, "-m", "pyanalysis", "fg-aircraft", "--out", str(fg)], capture_output=True,
                         text=True, timeout=120, cwd="/", env=env)
    assert out.returncode == 0, out.stderr[-2000:]
    assert (fg / "P1127" / "P1127-set.xml").is_file() and (fg / "P1127" / "Models" / "P1127.ac").is_file()
    assert (fg / "P1127" / "Systems" / "Pegasus.xml").resolve().is_relative_to(site)


def _imports_inside_functions(path: Path):
    """(line, module) of every import statement inside a function of ``path``; a relative
    import's module is given with its leading dots."""
    import ast
    tree = ast.parse(path.read_text())
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            for inner in ast.walk(node):
                if isinstance(inner, ast.Import):
                    yield from ((inner.lineno, a.name) for a in inner.names)
                elif isinstance(inner, ast.ImportFrom):
                    yield inner.lineno, "." * inner.level + (inner.module or "")


def test_imports_are_at_the_top_but_the_documented_lazy_ones():
    """Issue 28, item 4: 270 imports were made inside functions, for start-up time, hidden
    from readers. The rule is now pyanalysis/__init__.py's "Imports": outside the command-line
    tools (pyanalysis/cli/, pyanalysis/__main__.py) and the packages' ``__getattr__`` registries, a function imports
    only a library of LAZY_LIBRARIES. The standard library and the package's own modules
    import at the top."""
    root = REPO_ROOT / "pyanalysis"
    hidden = []
    for path in sorted(root.rglob("*.py")):
        rel = path.relative_to(REPO_ROOT)
        if "cli" in path.relative_to(root).parts or "jsbsim_root" in path.parts or rel.name == "__main__.py":
            continue
        for line, module in _imports_inside_functions(path):
            if path.name == "__init__.py" and module.startswith("."):
                continue  # a registry's __getattr__
            if module.split(".")[0] not in pyanalysis.LAZY_LIBRARIES:
                hidden.append(f"{rel}:{line}: {module}")
    assert not hidden, hidden


def test_every_lazy_library_is_imported_lazily_somewhere():
    """LAZY_LIBRARIES lists what is kept lazy, not what once was: each entry is imported inside
    a function of some module outside the tools (a stale entry would let a new hidden import
    through unexplained)."""
    used = set()
    for path in (REPO_ROOT / "pyanalysis").rglob("*.py"):
        if "cli" in path.relative_to(REPO_ROOT / "pyanalysis").parts or path.name == "__main__.py":
            continue
        used |= {m.split(".")[0] for _, m in _imports_inside_functions(path) if not m.startswith(".")}
    assert set(pyanalysis.LAZY_LIBRARIES) <= used, sorted(set(pyanalysis.LAZY_LIBRARIES) - used)


def test_the_tables_modules_import_without_matplotlib():
    """The import rule's promise for the figures: the modules that write a run's tables and
    pages (what --no-figures runs) load neither matplotlib nor any figure module."""
    tables = ("pyanalysis.report.export", "pyanalysis.report.lateral_tables", "pyanalysis.report.run_report",
              "pyanalysis.report.linear_models", "pyanalysis.report.frequency", "pyanalysis.report.handling_page",
              "pyanalysis.report.csvfile", "pyanalysis.handling.levels", "pyanalysis.fdm.transition_flights",
              "pyanalysis.comparison", "pyanalysis.thesis.transition_programs")
    code = ("import importlib, sys\n"
            f"for m in {tables!r}:\n"
            "    importlib.import_module(m)\n"
            "print(sorted(m for m in sys.modules if m.split('.')[0] == 'matplotlib' or m.endswith('figures')"
            " or m == 'pyanalysis.report.plots'))\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, cwd=REPO_ROOT)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "[]", out.stdout
