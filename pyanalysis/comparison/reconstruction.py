"""The stored reconstructions evaluated: what the reconstruction page reports.

:func:`fit_evaluation` re-evaluates one stored fit (:mod:`pyanalysis.identification.stored`)
through the thesis's Appendix B port: the targets' quantities and residuals of the
independent and the reconstructed data sets, the identifiability at the optimum, the bound
conflicts and opposing targets, the other reading of the end (E31), and the held-out
comparisons (the closed form at Table I's rows, the nonaccelerating transition's Section VI
rows). :func:`compare_records` scores every data set in both forms;
:func:`cost_slices_at` the cost across each parameter's bounds for the figure.
:mod:`pyanalysis.report.reconstruction_page` formats them.
"""

from __future__ import annotations

import numpy as np

from ..identification.fit import Problem, bound_conflicts, cost_slices, identifiability, opposing_targets
from ..identification.parameters import apply, independent_values, to_unit
from ..thesis.transition_programs import in_form, nonaccelerating
from .section_vi import section_vi_rows, worst_root
from .closed_form_at_table1 import closed_form_at_table1, load_table1

__all__ = ["NEAR_BOUND", "TABLE1_COMPARED", "fit_evaluation", "table1_rms", "compare_records", "cost_slices_at",
           "reconstruction_results"]

NEAR_BOUND = 0.02
"""A parameter within this fraction of its bounds' width from a bound counts as at it."""


TABLE1_COMPARED = (("Xu", "Xu_b"), ("Zw", "Zw_b"), ("Mq", "Mq_w"), ("Mu", "Mu_b"), ("Mw", "Mw_b"))
"""Table I's derivatives the held-out comparison scores (name, Table I column)."""


def fit_evaluation(d, stored: dict, form: str) -> dict:
    """One stored fit re-evaluated.

    Parameters
    ----------
    d : AircraftData
        The independent data set.
    stored : dict
        :func:`pyanalysis.identification.stored.load_fit`.
    form : {"derived", "fortran"}
        The form it was fitted through.

    Returns
    -------
    dict
        ``x_rec``, ``x_ind`` (parameters, their units); ``q_ind``, ``q_rec`` (the targets'
        quantities), ``r_ind``, ``r_rec`` (residuals in tolerances); ``ident``
        (:func:`~pyanalysis.identification.fit.identifiability`); ``conflicts``, ``opposed``;
        ``rz`` (residuals under the 0 deg reading of the end, or None); ``t1``, ``cf_ind``,
        ``cf_rec`` (Table I and the closed form at its rows); ``rms_ind``, ``rms_rec``
        (:func:`table1_rms` of each); ``non_ind``, ``non_rec``,
        ``thesis_non`` (the nonaccelerating Section VI rows: where -> text).
    """
    readings = stored["readings"]
    main = readings["fortran"]
    x_rec = np.array(main["x"])
    x_ind = independent_values(d)
    problem = Problem(d, end="fortran", form=form)
    z_rec = to_unit(x_rec)
    q_ind, q_rec = problem.quantities(problem.z0()), problem.quantities(z_rec)
    r_ind, r_rec = problem.residuals_of(q_ind), problem.residuals_of(q_rec)
    ident = identifiability(problem, x_rec)

    rz = None
    other = readings.get("nozzles_zero")
    if other is not None:
        pz = Problem(d, end="nozzles_zero", form=form)
        rz = pz.residuals(to_unit(np.array(other["x"])))
    # Held out: Table I, closed form at its rows
    t1 = load_table1()
    d_rec = apply(d, x_rec)
    cf_ind, cf_rec = closed_form_at_table1(d, form=form), closed_form_at_table1(d_rec, form=form)
    non_ind = {a: c for a, b, c in section_vi_rows(d, ("nonaccelerating",), form=form)}
    non_rec = {a: c for a, b, c in section_vi_rows(d_rec, ("nonaccelerating",), form=form)}
    thesis_non = {a: b for a, b, c in section_vi_rows(d, ("nonaccelerating",))}
    conflicts = bound_conflicts(problem, x_rec, ident, near=NEAR_BOUND)
    opposed = opposing_targets(problem, x_rec, ident)
    return {"x_rec": x_rec, "x_ind": x_ind, "q_ind": q_ind, "q_rec": q_rec, "r_ind": r_ind, "r_rec": r_rec,
            "ident": ident, "conflicts": conflicts, "opposed": opposed, "rz": rz, "t1": t1, "cf_ind": cf_ind,
            "cf_rec": cf_rec, "rms_ind": table1_rms(cf_ind, t1), "rms_rec": table1_rms(cf_rec, t1),
            "non_ind": non_ind, "non_rec": non_rec, "thesis_non": thesis_non}


def table1_rms(cf, t1) -> dict:
    """RMS relative error of the closed form at Table I's rows, per derivative (M_q over
    75-200 kt: the 50 kt entry is an OCR error, docs/errata.md E29).

    Parameters
    ----------
    cf : pandas.DataFrame
        :func:`pyanalysis.comparison.closed_form_at_table1.closed_form_at_table1`.
    t1 : pandas.DataFrame
        Table I.
    """
    out = {}
    for k, col in TABLE1_COMPARED:
        e = (cf[f"{k}_b"].to_numpy() - t1[col].to_numpy()) / np.abs(t1[col].to_numpy())
        out[k] = float(np.sqrt(np.mean((e[1:] if k == "Mq" else e) ** 2)))
    return out


def compare_records(d, stored, stored_fortran) -> list:
    """Every data set in both forms: the fit's cost and targets met, and the held-out results.

    Parameters
    ----------
    d : AircraftData
        The independent data set.
    stored, stored_fortran : dict
        :func:`pyanalysis.identification.stored.load_fit` of the two reconstructions.

    Returns
    -------
    list of dict
        ``dataset``, ``form``, ``cost``, ``met``, ``table1`` (name -> RMS relative error),
        ``non`` (the nonaccelerating Section VI rows, where -> text) and ``non_t2`` (the
        fastest time to double at 90-125 kt [s], inf if none is unstable).
    """
    t1 = load_table1()
    xs = {"independent": None, "reconstructed": stored["readings"]["fortran"]["x"],
          "reconstructed-fortran": stored_fortran["readings"]["fortran"]["x"]}
    out = []
    for name, x in xs.items():
        dx = d if x is None else apply(d, np.array(x))
        non_pts = nonaccelerating(dx)
        for form in ("derived", "fortran"):
            prob = Problem(d, end="fortran", form=form)
            r = prob.residuals(prob.z0() if x is None else to_unit(np.array(x)))
            w = worst_root(in_form(non_pts, dx, form), 90.0, 126.0)
            out.append({"dataset": name, "form": form, "cost": 0.5 * float(r @ r), "met": int(np.sum(np.abs(r) <= 1.0)),
                        "table1": table1_rms(closed_form_at_table1(dx, t1, form=form), t1),
                        "non": {a: c for a, b, c in section_vi_rows(dx, ("nonaccelerating",), form=form,
                                                                    points={"nonaccelerating": non_pts})},
                        "non_t2": float("inf") if w is None else float(w[0])})
    return out


def cost_slices_at(d, stored: dict, form: str) -> dict:
    """:func:`~pyanalysis.identification.fit.cost_slices` at a stored fit's optimum (the figure's).

    Parameters
    ----------
    d : AircraftData
        The independent data set.
    stored : dict
        :func:`pyanalysis.identification.stored.load_fit`.
    form : {"derived", "fortran"}
    """
    return cost_slices(Problem(d, form=form), np.array(stored["readings"]["fortran"]["x"]))


def reconstruction_results(d, stored: dict, stored_fortran: dict) -> dict:
    """What docs/reconstruction.md reports: both stored fits evaluated and every data set scored.

    Parameters
    ----------
    d : AircraftData
        The independent data set.
    stored, stored_fortran : dict
        :func:`pyanalysis.identification.stored.load_fit` of the reconstructions through the
        derived and the Fortran form.

    Returns
    -------
    dict
        ``stored``, ``stored_fortran`` (as given), ``derived`` and ``fortran``
        (:func:`fit_evaluation` of each), ``records`` (:func:`compare_records`).
    """
    return {"stored": stored, "stored_fortran": stored_fortran,
            "derived": fit_evaluation(d, stored, "derived"), "fortran": fit_evaluation(d, stored_fortran, "fortran"),
            "records": compare_records(d, stored, stored_fortran)}
