"""The lateral-directional checks of docs/validation.md, flown and trimmed in JSBSim.

The thesis gives no lateral numbers, only Fisher's remark (Recommendations, Ref 8:4): "the
P-1127 is laterally unstable at low speeds". :func:`lateral_results` flies the
accelerating transition and trims the nonaccelerating one in JSBSim and collects what the
section reports: the derivatives and roots at :data:`SECTION_SPEEDS_KTS`, where the
lateral roots are unstable, where N_v changes sign, N_v at 200 kt term by term
(:func:`pyanalysis.fdm.lateral_linearize.nv_terms`), the shape of the 200 kt oscillatory pair and
the lateral hold's hover disturbances (:func:`pyanalysis.fdm.disturbances.hover_disturbances`).
:mod:`pyanalysis.report.lateral_validation` writes the section from them.
"""

from __future__ import annotations

import numpy as np

from ..fdm.disturbances import hover_disturbances
from ..fdm.lateral_linearize import lateral_matrix, nv_terms
from ..model import load_fdm
from .sources import fly_accelerating, fly_steady

__all__ = ["lateral_results", "SECTION_SPEEDS_KTS"]

SECTION_SPEEDS_KTS = (0, 10, 20, 30, 40, 60, 80, 100, 125, 150, 175, 200)
"""The transition's points the section tabulates [kt]."""


def _sign_change(pairs) -> str:
    """Where a quantity sampled at (V_kts, value) first goes from negative to positive [kt], as text."""
    for (v0, y0), (v1, y1) in zip(pairs, pairs[1:]):
        if y0 < 0 <= y1:
            return f"{v0 + (v1 - v0) * (-y0) / (y1 - y0):.0f} kt"
    return "no speed of the transition"


def _stable_from(tr) -> str:
    """The lowest speed above which every lateral root of a transition is stable, as text."""
    bad = [p.V_kts for p in tr.points if max(lam.real for lam, _ in p.lateral["jsbsim"][1]) > 0]
    later = [p.V_kts for p in tr.points if not bad or p.V_kts > max(bad)]
    return f"{min(later):.0f} kt" if later else "no speed of the transition"


def lateral_results(dataset: str = "independent") -> dict:
    """What the lateral-directional section reports, for one data set.

    Parameters
    ----------
    dataset : {"independent", "reconstructed", "reconstructed-fortran"}
        The data set flown.

    Returns
    -------
    dict
        ``dataset``; ``table``: (V [kt], nozzle [deg], LateralDerivatives, roots) at
        :data:`SECTION_SPEEDS_KTS`; ``n_points`` and ``unstable_kts`` (the speeds [kt] with
        an unstable lateral root) of the accelerating transition; ``worst_low`` (largest
        real part [1/s], V [kt]) below 30 kt; ``nv_terms`` at 200 kt and ``nv_fin_doubled``;
        ``cross`` and ``stable_from`` (text, per transition); ``pair200`` (root, |phi/beta|,
        yaw rate over (g/V) phi, Dutch roll or not) or None; ``runs`` (the hover disturbances).
    """
    tr = fly_accelerating(fglin_above_kts=None, dataset=dataset)
    table = []
    for v in SECTION_SPEEDS_KTS:
        p = min(tr.points, key=lambda q: abs(q.target_kts - v))
        if abs(p.target_kts - v) > 1e-9:
            continue
        ld, roots = p.lateral["jsbsim"]
        table.append((p.V_kts, p.nozzle_deg, ld, roots))
    unstable = [p.V_kts for p in tr.points if max(lam.real for lam, _ in p.lateral["jsbsim"][1]) > 0]
    low = [p for p in tr.points if p.V_kts < 30.0]
    worst_low = max((max(lam.real for lam, _ in p.lateral["jsbsim"][1]), p.V_kts) for p in low)
    fdm = load_fdm(dataset=dataset)
    p200 = min(tr.points, key=lambda q: abs(q.target_kts - 200.0))
    terms = nv_terms(fdm, p200.state)
    # where N_v changes sign along both transitions (linear between the points either side)
    steady = fly_steady(dV_fps=10.0, fglin_above_kts=1e9, dataset=dataset)
    cross = {name: _sign_change([(p.V_kts, p.lateral["jsbsim"][0].Nv) for p in t.points])
             for name, t in (("accelerating", tr), ("nonaccelerating", steady))}
    stable_from = {name: _stable_from(t) for name, t in (("accelerating", tr), ("nonaccelerating", steady))}
    # the 200 kt oscillatory pair's shape: bank against sideslip, and its yaw rate against the
    # turn rate of its bank, (g/V) phi
    s200 = p200.state
    A200 = lateral_matrix(p200.lateral["jsbsim"][0], s200.u_fps, s200.w_fps, np.radians(s200.theta_deg),
                          p200.gravity_fps2)
    lam200, vec200 = np.linalg.eig(A200)
    pair200 = None
    if np.max(lam200.imag) > 0:
        k = int(np.argmax(lam200.imag))
        pair = vec200[:, k]
        beta, r_, phi = abs(pair[0] / s200.u_fps), abs(pair[2]), abs(pair[3])
        turn = p200.gravity_fps2 / s200.V_fps * phi
        pair200 = (lam200[k], phi / beta, r_ / turn, abs(lam200[k]) * beta >= turn)
    return {"dataset": dataset, "table": table, "n_points": len(tr.points), "unstable_kts": unstable,
            "worst_low": worst_low, "nv_terms": terms, "cross": cross, "stable_from": stable_from,
            "pair200": pair200, "runs": hover_disturbances(load_fdm(dataset=dataset))}
