"""pyanalysis.comparison.reconstruction: the stored reconstructions evaluated.

What is checked, and where each expectation comes from:

* :func:`table1_rms`: the RMS relative error on a closed form made up here with known errors per
  row, worked out by hand, M_q over 75-200 kt only (docs/errata.md E29: Table I's -0.96 at 50 kt
  is taken as an OCR error), against Table I's wind-axis M_q (thesis line 1056, M_q = M_q');
* :func:`fit_evaluation` (slow): its held-out Table I score recomputed here from its closed form
  and Table I typed from the thesis (lines 1073-1079); the independent data set's parameters,
  docs/data-provenance.md's estimates; the thesis's nonaccelerating statements (line 1251);
* :func:`compare_records` (slow): what a fit is for, the defining property of an optimum: each
  reconstruction's cost is lowest in the form it was fitted through, and below the independent
  data set's (which lies inside the bounds, so the search could have returned it); the stored
  costs re-evaluated (bookkeeping, named so);
* :func:`cost_slices_at` (slow): no point of any slice through the stored optimum is below the
  optimum's cost by more than the search's own seed-to-seed spread.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from pyanalysis.comparison import reconstruction as R

from conftest import quotes_off_their_lines, thesis_lines

THESIS_QUOTES = {
    1056: "M_q = M_q'",
    1073: "50 .003 -.96 -.029 -.0054 -.03 -.173 .0024 .0032",
    1074: "75 .0055 -.23 -.036 .00164 -.055 -.282 .0034 .0060",
    1075: "100 .0075 -.31 -.036 .00774 -.0922 -.379 .0045 .0080",
    1076: "125 .0050 -.42 -.0407 .01305 -.122 -.473 .0054 .0056",
    1077: "150 -.001 -.58 -.047 .039 -.149 -.508 .0037 -.0007",
    1078: "175 -.0055 -.68 -.053 .059 -.162 -.535 .0031 -.0053",
    1079: "200 -.0075 -.72 -.063 .061 -.166 -.630 .0017 -.0074",
    1251: "becomes completely stable at about 160 kts",
}
# Table I's body-axis X_u, Z_w, M_u, M_w and wind-axis M'_q' (= M_q), thesis lines 1073-1079
TABLE1 = pd.DataFrame({
    "V_kts": [50, 75, 100, 125, 150, 175, 200],
    "Mq_w": [-.96, -.23, -.31, -.42, -.58, -.68, -.72],
    "Xu_b": [-.029, -.036, -.036, -.0407, -.047, -.053, -.063],
    "Zw_b": [-.173, -.282, -.379, -.473, -.508, -.535, -.630],
    "Mu_b": [.0024, .0034, .0045, .0054, .0037, .0031, .0017],
    "Mw_b": [.0032, .0060, .0080, .0056, -.0007, -.0053, -.0074],
})


def test_thesis_quotes_are_on_their_lines():
    """Every thesis line this file cites holds the text quoted for it (whitespace-normalised)."""
    bad = quotes_off_their_lines(thesis_lines(), THESIS_QUOTES)
    assert not bad, bad


def _rms_by_hand(cf, k, col):
    e = [(c - h) / abs(h) for c, h in zip(cf[f"{k}_b"], TABLE1[col])]
    if k == "Mq":
        e = e[1:]  # docs/errata.md E29: the 50 kt entry is taken as an OCR error
    return math.sqrt(sum(x * x for x in e) / len(e))


def test_table1_compared_are_table1s_columns():
    """The held-out score compares X_u, Z_w, M_u, M_w with Table I's body-axis columns and M_q
    with its wind-axis one, Table I's only M_q (thesis line 1056: M_q = M_q')."""
    assert R.TABLE1_COMPARED == (("Xu", "Xu_b"), ("Zw", "Zw_b"), ("Mq", "Mq_w"), ("Mu", "Mu_b"), ("Mw", "Mw_b"))


def test_table1_rms_on_known_errors():
    """On a closed form made up here as Table I times (1 + e) with e known at every row, the RMS
    relative error is sqrt(mean(e^2)), worked out by hand; M_q's leaves out the 50 kt row (E29),
    whose large made-up error (+300 %) must not count. Round-off only."""
    e = {"Xu": [0.1, -0.2, 0.0, 0.05, 0.3, -0.1, 0.0], "Zw": [0.0] * 7, "Mq": [3.0, 0.1, -0.1, 0.2, 0.0, 0.0, -0.2],
         "Mu": [-0.5, 0.5, -0.5, 0.5, -0.5, 0.5, -0.5], "Mw": [1.0, 0, 0, 0, 0, 0, 0]}
    cf = pd.DataFrame({f"{k}_b": TABLE1[col].to_numpy() * (1 + np.array(e[k])) for k, col in R.TABLE1_COMPARED})
    got = R.table1_rms(cf, TABLE1)
    want = {"Xu": math.sqrt((0.01 + 0.04 + 0.0025 + 0.09 + 0.01) / 7), "Zw": 0.0,
            "Mq": math.sqrt((0.01 + 0.01 + 0.04 + 0.04) / 6), "Mu": 0.5, "Mw": math.sqrt(1.0 / 7)}
    assert got == pytest.approx(want, rel=1e-12, abs=1e-15)
    for k, col in R.TABLE1_COMPARED:
        assert got[k] == pytest.approx(_rms_by_hand(cf, k, col), rel=1e-12, abs=1e-15)


# --- The stored fits re-evaluated (slow: each fit's targets, identifiability, held-out rows) ---------

@pytest.fixture(scope="module")
def stored():
    from pyanalysis.identification.stored import load_fit
    return load_fit("reconstructed"), load_fit("reconstructed-fortran")


@pytest.fixture(scope="module")
def results(data, stored):
    return R.reconstruction_results(data, *stored)


@pytest.mark.slow
def test_fit_evaluation_scores_table1_as_the_thesis_prints_it(results):
    """Both evaluations' held-out scores (``rms_ind``, ``rms_rec``) are the RMS relative errors of
    their closed forms at Table I's rows against Table I as the thesis prints it (typed above),
    recomputed here. Round-off only (the same numbers, summed in another order)."""
    for form in ("derived", "fortran"):
        ev = results[form]
        for which in ("ind", "rec"):
            cf = ev[f"cf_{which}"]
            assert list(cf.V_kts) == list(TABLE1.V_kts)
            for k, col in R.TABLE1_COMPARED:
                assert ev[f"rms_{which}"][k] == pytest.approx(_rms_by_hand(cf, k, col), rel=1e-12), (form, which, k)


@pytest.mark.slow
def test_fit_evaluation_starts_from_the_provenance_estimates(results, stored):
    """``x_ind`` is the independent data set's estimates as docs/data-provenance.md gives them
    (weight 13,000 lb, k_y 0.36 L/2, CG 0.12 MAC, nozzles 50 in apart, intake 60 in ahead of the
    apex, C5 2.374 lbf/(ft/s), C6 0, the wing-body a.c. 20 in above the FDL), each to the XML's
    rounding (I_yy to four figures: k_y to 3e-5; the CG 61.75 in: 4e-5 MAC); ``x_rec`` is the stored
    optimum; and the thesis's nonaccelerating statements are carried (160 kt, thesis line 1251)."""
    want = [13000.0, 0.36, 0.12, 50.0, -60.0, 2.374, 0.0, 20.0]
    tol = [1e-6, 3e-5, 4e-5, 1e-9, 1e-9, 1e-12, 1e-12, 1e-9]
    for ev, s in ((results["derived"], stored[0]), (results["fortran"], stored[1])):
        for got, w, t in zip(ev["x_ind"], want, tol):
            assert got == pytest.approx(w, abs=t)
        assert list(ev["x_rec"]) == s["readings"]["fortran"]["x"]
        assert ev["thesis_non"]["nonaccelerating, stable from"] == "about 160 kt"


@pytest.mark.slow
def test_each_fit_is_best_in_its_own_form_and_beats_the_estimates(results):
    """What a fit is for: the cost 0.5 |r|^2 of each reconstruction is lowest through the form it
    was fitted through (``reconstructed`` the derived form, ``reconstructed-fortran`` the Fortran
    form), and there below the independent data set's, which lies inside every parameter's bounds
    (pyanalysis.identification.parameters) and so was open to the search. Strict inequalities:
    the optimum's defining property, no band."""
    cost = {(r["dataset"], r["form"]): r["cost"] for r in results["records"]}
    for name, form, other in (("reconstructed", "derived", "fortran"), ("reconstructed-fortran", "fortran", "derived")):
        assert cost[(name, form)] < cost[(name, other)], (name, cost)
        assert cost[(name, form)] < cost[("independent", form)], (name, cost)
    for r in results["records"]:
        assert 0 <= r["met"] <= len(results["derived"]["r_ind"])


@pytest.mark.slow
def test_bookkeeping_the_records_reproduce_the_stored_costs(results, stored):
    """Bookkeeping, the stored search reproduced: the records' cost of each reconstruction in its
    own form and of the independent data set are the costs the search stored beside its optimum."""
    cost = {(r["dataset"], r["form"]): r["cost"] for r in results["records"]}
    for s, name, form in ((stored[0], "reconstructed", "derived"), (stored[1], "reconstructed-fortran", "fortran")):
        main = s["readings"]["fortran"]
        assert cost[(name, form)] == pytest.approx(main["cost"], rel=1e-9)
        assert cost[("independent", form)] == pytest.approx(main["independent_cost"], rel=1e-9)


@pytest.mark.slow
def test_no_slice_through_the_optimum_goes_below_it(data, stored):
    """The stored optimum (through the derived form) is a minimum along every parameter: on each
    slice across a parameter's bounds, the others held at the optimum, no point's cost is below the
    optimum's stored cost by more than the search's own convergence, the spread of the costs its
    seeds stopped at (stored beside the optimum: about 0.01 of 149). A point nearer a bound than
    the search stopped (the optimum has k_y 1.6e-6 above its bound of 0.34) may be lower by that
    much; a missed basin would be lower by tens."""
    s = stored[0]
    main = s["readings"]["fortran"]
    best, spread = main["cost"], max(main["costs"]) - min(main["costs"])
    assert 0 < spread < 1e-3 * best
    slices = R.cost_slices_at(data, s, "derived")
    assert set(slices) == set(s["parameters"])
    for name, (values, costs) in slices.items():
        assert min(costs) >= best - spread, (name, min(costs), best, spread)
