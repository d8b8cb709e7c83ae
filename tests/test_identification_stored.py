"""pyanalysis.identification.stored: the stored reconstructions (``load_fit``) and their writer
(``save_fit``).

Expected values come from outside the module:

* the thesis's limits on the fitted numbers (AFIT GAM/AE/68-11,
  ../shared/thesis/GAM-AE-68-11-winters-1968.txt): the CG range "from 0.095 to 0.145" of the
  MAC (line 286), and the heaviest weight that can "initially accelerate straight up" at 95 %
  (Sec. III): the 95 % thrust, 13,950 lbf (line 686), less the intake force with the thrust
  vertical at the 6 deg attitude (line 472), nozzles at 84 deg, 200 x 84/90 lbf (lines 418, 1966);
* JSBSim reading the shipped reconstructed aircraft (aircraft/P1127-reconstructed*/): the fit
  stored is the one those files carry, to the 6 significant figures they are written with
  (REL = 2e-5, four times that rounding, 5e-6, for the derived radius of gyration, whose
  I_yy and mass are each rounded);
* the standard library's ``json`` reading what ``save_fit`` wrote.

Some checks are the file against itself (the best of the seeds is the one stored as best):
bookkeeping, named so. ``save_fit`` is only ever given a temporary path here: the package's
stored fits are not rewritten by the tests.
"""

import json
import math
from types import SimpleNamespace

import numpy as np
import pytest

from conftest import REPO_ROOT, quotes_off_their_lines, thesis_lines
from pyanalysis.errors import InputError
from pyanalysis.identification.parameters import PARAMETERS, independent_values
from pyanalysis.identification.stored import FIT_FILE, load_fit, save_fit
from pyanalysis.model import aircraft_data, load_fdm

DATASETS = ("reconstructed", "reconstructed-fortran")
READINGS = ("fortran", "nozzles_zero")
CG_RANGE = (0.095, 0.145)      # thesis line 286: "from 0.095 to 0.145"
T95 = 13950.0                  # thesis line 686: "13,950"
F_I0 = 200.0                   # thesis line 418: "about 200 lbf"; line 1966: FI=(DELJ/1.57)*FIO
START_NOZZLE_DEG = 84.0        # the thrust vertical at the start: 90 - the 6 deg attitude of thesis line 472
W_MAX = T95 - F_I0 * START_NOZZLE_DEG / 90.0   # 13,763 lbf
REL = 2e-5                     # the module docstring's argument
NAMES = [p.name for p in PARAMETERS]
THESIS_QUOTES = {286: "from 0.095 to 0.145", 686: "13,950", 418: "about 200 lbf", 1966: "FI=(DELJ/1.57)*FIO",
                 472: "attitude angle, 6°"}


@pytest.fixture(scope="module", params=DATASETS)
def fit(request):
    return request.param, load_fit(request.param)


def test_the_default_is_the_derived_forms_fit():
    """load_fit() without a name is the reconstructed data set's (FIT_FILE)."""
    assert FIT_FILE == "reconstructed.json"
    assert load_fit() == load_fit("reconstructed")


def test_the_file_names_its_parameters_and_readings(fit):
    """Bookkeeping: the stored parameter names are PARAMETERS' in order, and both readings of the
    transition's end are there, each with one optimum and cost per seed of the settings."""
    _, f = fit
    assert f["parameters"] == NAMES
    assert set(f["readings"]) == set(READINGS)
    for reading, r in f["readings"].items():
        assert r["seeds"] == f["settings"]["seeds"], reading
        assert len(r["optima"]) == len(r["costs"]) == len(r["seeds"]), reading
        assert all(len(o) == len(NAMES) for o in r["optima"]) and len(r["x"]) == len(NAMES)
        assert r["evaluations"] > 0


def test_the_best_is_the_best_of_the_seeds(fit):
    """Bookkeeping: the stored best is the seeds' lowest cost, and its optimum."""
    _, f = fit
    for reading, r in f["readings"].items():
        i = int(np.argmin(r["costs"]))
        assert r["cost"] == min(r["costs"]), reading
        assert r["x"] == r["optima"][i], reading


def test_the_fits_improve_on_the_independent_data_set(fit):
    """Each reconstruction costs less than the independent data set it was searched from (a fit
    that did not would not be a reconstruction)."""
    _, f = fit
    for reading, r in f["readings"].items():
        assert r["cost"] < r["independent_cost"], (reading, r["cost"], r["independent_cost"])


def test_the_fitted_values_are_inside_the_thesiss_limits(fit):
    """Every optimum inside the parameters' bounds (a polished optimum may sit on one: 1e-9 of the
    range allowed for its round-off), the CG inside the thesis's range (line 286), and the weight
    under what 95 % can lift at the start, 13,950 - 200 x 84/90 = 13,763 lbf (lines 686, 418)."""
    _, f = fit
    for reading, r in f["readings"].items():
        for x in r["optima"]:
            v = dict(zip(NAMES, x))
            for p in PARAMETERS:
                slack = 1e-9 * (p.upper - p.lower)
                assert p.lower - slack <= v[p.name] <= p.upper + slack, (reading, p.name, v[p.name])
            assert CG_RANGE[0] - 1e-9 <= v["cg_mac"] <= CG_RANGE[1] + 1e-9, (reading, v["cg_mac"])
            assert v["weight_lbf"] < W_MAX, (reading, v["weight_lbf"])


@pytest.mark.parametrize("dataset", DATASETS)
def test_the_shipped_reconstruction_is_the_stored_fit(dataset):
    """JSBSim's reading of the shipped aircraft of the data set (its weight, I_yy as k_y, CG,
    nozzle spacing, intake, C5, C6, wing-body a.c. height) is the stored fit's ``fortran``
    reading (the transition's end as the Fortran reads it), to REL (module docstring)."""
    stored = load_fit(dataset)["readings"]["fortran"]["x"]
    flown = independent_values(aircraft_data(load_fdm(dataset=dataset)))
    for name, s, g in zip(NAMES, stored, flown):
        assert g == pytest.approx(s, rel=REL, abs=1e-6), name


def test_save_fit_writes_what_json_reads_back(tmp_path):
    """save_fit of two readings (numpy values, as FitResult holds them) to a given path: json
    reads back the parameter names, the settings and every field as plain numbers; one file,
    newline-terminated; the path returned is the one given."""
    def result(scale):
        return SimpleNamespace(x=np.arange(8.0) * scale, cost=np.float64(3.5 * scale), independent_cost=np.float64(99.0),
                               seeds=[1, 2], optima=[np.arange(8.0) * scale, np.ones(8)],
                               costs=[np.float64(3.5 * scale), np.float64(7.0)], evaluations=np.int64(42))
    settings = {"seeds": [1, 2], "popsize": 6, "maxiter": 25}
    path = tmp_path / "fit.json"
    assert save_fit({"fortran": result(1.0), "nozzles_zero": result(2.0)}, settings, path=path) == path
    text = path.read_text()
    assert text.endswith("\n") and list(tmp_path.iterdir()) == [path]
    back = json.loads(text)
    assert back["parameters"] == NAMES and back["settings"] == settings
    assert list(back)[0] == "generated_by" and back["generated_by"].startswith("python scripts/reconstruct.py (")
    r = back["readings"]["nozzles_zero"]
    assert r == {"x": [2.0 * i for i in range(8)], "cost": 7.0, "independent_cost": 99.0, "seeds": [1, 2],
                 "optima": [[2.0 * i for i in range(8)], [1.0] * 8], "costs": [7.0, 7.0], "evaluations": 42}
    assert all(type(v) is float for v in r["x"]) and type(r["evaluations"]) is int


def test_each_stored_fit_says_it_is_generated_and_by_what(fit):
    """Issue 28, item 2: the stored fits are generated files, named so: each opens with the
    command that writes it, the fortran form's with its --form (the CLI's option, typed here
    from scripts/reconstruct.py's --help: 'derived' or 'fortran'), and is byte for byte what
    save_fit writes from what it holds (json's own indent=1 dump, newline-terminated)."""
    dataset, stored = fit
    command = {"reconstructed": "python scripts/reconstruct.py",
               "reconstructed-fortran": "python scripts/reconstruct.py --form fortran"}[dataset]
    assert list(stored)[0] == "generated_by" and stored["generated_by"].startswith(command + " (")
    assert "do not edit by hand" in stored["generated_by"]
    path = REPO_ROOT / "pyanalysis" / "identification" / "data" / f"{dataset}.json"
    assert path.read_text() == json.dumps(stored, indent=1) + "\n"


def test_the_stored_fits_are_finite_numbers(fit):
    """Every stored number is finite (JSON has no NaN or infinity: a fit that diverged would
    write a non-standard token)."""
    _, f = fit
    for r in f["readings"].values():
        nums = [*r["x"], r["cost"], r["independent_cost"], *r["costs"], *(v for o in r["optima"] for v in o)]
        assert all(math.isfinite(v) for v in nums)


@pytest.mark.parametrize("dataset", ["independent", "guessed"])
def test_a_data_set_without_a_fit_is_an_input_error(dataset):
    """load_fit of the independent data set (never fitted) or an unknown name: an InputError (a
    ValueError) naming the reconstructions, as aircraft_name does for unknown data sets."""
    with pytest.raises(InputError, match="reconstructed"):
        load_fit(dataset)


def test_thesis_quotes_are_on_their_lines():
    """Bookkeeping: every thesis line this file cites holds the text quoted for it."""
    bad = quotes_off_their_lines(thesis_lines(), THESIS_QUOTES)
    assert not bad, bad
