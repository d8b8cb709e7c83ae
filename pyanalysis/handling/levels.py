"""The handling-qualities levels of every point of a transition, open loop and with the SAS.

Longitudinal (:data:`pyanalysis.handling.criteria.CLAUSES`) and, on JSBSim's lateral model,
lateral-directional (:data:`~pyanalysis.handling.criteria.LATERAL_CLAUSES`, levels from V_con).

At each linearization point the roots of each source's linear model
(:func:`pyanalysis.handling.statespace.model_at`) are judged by every clause of
:data:`pyanalysis.handling.criteria.CLAUSES`: open loop (stick fixed), and with the SAS
closed (``A + b [K_u, K_w, K_q, K_theta]``, the gains JSBSim's ``systems/P1127-sas.xml``
gives at the point's airspeed, K_u and K_w the trim feedforward's slope with speed). The
modes' clauses judge that four-state loop; the attitude command's integrator, automatic
too, adds a state, and the flown five-state loop is judged by 3.2.1.1 on its fastest
divergence (the rows of :data:`INTEGRATOR_CRITERION`).
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from ..fdm.envelope import aft_end
from ..fdm.lateral_linearize import lateral_matrix
from ..model import apply_state
from ..stability import state_matrix
from ..units import KTS_TO_FPS
from .criteria import CLAUSES, SPEC_8785C, assess, assess_lateral, level_of
from .sas import closed_loop_matrix, speed_feedback
from .statespace import input_matrix

__all__ = ["sas_gains", "point_levels", "lateral_levels", "dutch_roll_phi_beta", "transition_levels", "worst_levels",
           "INTEGRATOR_CRITERION"]


def sas_gains(fdm, state) -> tuple:
    """(K_q [in per rad/s], K_theta [in per rad], K_u, K_w [in per ft/s]) of the SAS at
    ``state``: the gains from JSBSim's tables there, and the speed feedback of the trim
    feedforward, its slope with airspeed from JSBSim's own table
    (:func:`pyanalysis.handling.sas.speed_feedback`; none about the hover).

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded P.1127 (its ``systems/P1127-sas.xml``).
    state : FlightState
    """
    V = state.V_fps
    h = 0.05 * KTS_TO_FPS  # ft/s along the airspeed: as the design's map slope
    scale = (V + h) / V if V > 0 else 1.0
    ffs = []
    for k in (scale, max(V - h, 0.0) / V if V > 0 else 1.0):
        apply_state(fdm, replace(state, u_fps=state.u_fps * k, w_fps=state.w_fps * k))
        ffs.append(fdm["sas/trim-feedforward-in"])
    apply_state(fdm, state)
    dV_kts = (V * scale - max(V - h, 0.0)) / KTS_TO_FPS if V > 0 else 1.0
    slope = (ffs[0] - ffs[1]) / dV_kts
    return (fdm["sas/kq-in_per_rad_sec"], fdm["sas/ktheta-in_per_rad"], *speed_feedback(slope, state.u_fps, state.w_fps))


INTEGRATOR_CRITERION = "MIL-F-8785C 3.2.1.1 T2 (s), fastest divergence with the attitude command's integrator"
"""The row that judges the flown five-state loop."""


def _with_integrator(A_sas: np.ndarray, b: np.ndarray, Ki: float, in_scope: bool) -> dict:
    """3.2.1.1 on the loop with the integrator: state xi = integral of (theta - theta_cmd),
    stick += K_i xi."""
    A5 = np.zeros((5, 5))
    A5[:4, :4] = A_sas
    A5[:4, 4] = b * Ki
    A5[4, 3] = 1.0
    grow = float(np.max(np.linalg.eigvals(A5).real))
    T2 = math.log(2) / grow if grow > 0 else math.inf
    (clause,) = [c for c in CLAUSES if c.paragraph == "MIL-F-8785C 3.2.1.1"]
    return {"spec": SPEC_8785C, "mode_name": "aperiodic", "criterion": INTEGRATOR_CRITERION, "value": T2,
            "level": level_of(T2, clause.limits), "in_scope": in_scope}


def dutch_roll_phi_beta(point) -> float:
    """|phi/beta|_d of the point's JSBSim Dutch roll (its eigenvector in the lateral state
    matrix, beta = v/V), NaN if the point has no Dutch roll.

    Parameters
    ----------
    point : pyanalysis.fdm.transition_flights.SamplePoint
    """
    ld, named = point.lateral["jsbsim"]
    dr = [complex(lam) for lam, name in named if name == "dutch_roll" and complex(lam).imag > 0]
    s = point.state
    if not dr or not s.V_fps > 0:
        return float("nan")
    lam, vec = np.linalg.eig(lateral_matrix(ld, s.u_fps, s.w_fps, np.radians(s.theta_deg), point.gravity_fps2))
    v = vec[:, int(np.argmin(np.abs(lam - dr[0])))]
    return float(abs(v[3]) * s.V_fps / abs(v[0]))


def lateral_levels(point, in_scope: bool) -> list:
    """The lateral-directional clauses (:data:`pyanalysis.handling.criteria.LATERAL_CLAUSES`)
    at one point, on JSBSim's lateral model (the closed form has none).

    Parameters
    ----------
    point : pyanalysis.fdm.transition_flights.SamplePoint
    in_scope : bool
        At or above V_con.
    """
    if "jsbsim" not in getattr(point, "lateral", {}):
        return []
    # |phi/beta|_d only moves a level's limit, and levels are given from V_con only
    return assess_lateral(point.lateral["jsbsim"][1], dutch_roll_phi_beta(point) if in_scope else float("nan"),
                          in_scope)


def point_levels(point, fdm, V_con_kts: float, sources=("jsbsim", "closed_form")) -> list:
    """Every clause at one point, each source, open loop and with the SAS.

    Parameters
    ----------
    point : pyanalysis.fdm.transition_flights.SamplePoint
    fdm : jsbsim.FGFDMExec
        For the SAS gains.
    V_con_kts : float
        The speed [kt] from which MIL-F-8785C applies (the end of the transition:
        :data:`pyanalysis.handling.criteria.SCOPE_NOTE`).
    sources : tuple of str

    Returns
    -------
    list of dict
        Rows of handling_qualities.csv.
    """
    Kq, Kt, Ku, Kw = sas_gains(fdm, point.state)
    Ki = fdm["sas/ki-in_per_rad_sec"]
    s = point.state
    rows = []
    lateral = lateral_levels(point, point.V_kts >= V_con_kts - 1e-6) if "jsbsim" in sources else []
    for source in sources:
        # The matrices of model_at's StateSpace, without building one (a python-control
        # object costs more than the rest of a point's judgement).
        d = point.derivs[(source, "body_cg")]
        A0 = state_matrix(d, s.u_fps, s.w_fps, np.radians(s.theta_deg))
        b = input_matrix(d, point.controls[source])[:, 0]
        Zw = d.Zw
        for sas in (False, True):
            A = closed_loop_matrix(A0, b, Kq, Kt, Ku, Kw) if sas else A0
            r = np.linalg.eigvals(A)
            judged = assess(r, Zw, point.state.u_fps, in_scope=point.V_kts >= V_con_kts - 1e-6)
            if sas:
                judged.append(_with_integrator(A, b, Ki, point.V_kts >= V_con_kts - 1e-6))
            if source == "jsbsim":  # the pitch SAS leaves the lateral model as it is: the same rows
                judged += [dict(r) for r in lateral]
            for row in judged:
                rows.append({"point": point.point_id, "V_kts": point.V_kts, "source": source, "sas": sas,
                             **row, "Kq_in_per_rad_sec": Kq if sas else 0.0, "Ktheta_in_per_rad": Kt if sas else 0.0})
    return rows


def worst_levels(table, by=("sas",)):
    """The worst level of each clause over the points, grouped.

    Parameters
    ----------
    table : pandas.DataFrame
        handling_qualities.csv rows.
    by : tuple of str
        Further grouping columns.
    """
    judged = table[table["level"].notna()]
    return judged.groupby(list(by) + ["criterion"])["level"].max().unstack(list(by))


def transition_levels(transition, fdm) -> list:
    """Every clause at every point of a transition, open loop and with the SAS (the rows of
    handling_qualities.csv, :func:`point_levels` each, with the transition's name).

    MIL-F-8785C applies from V_con, the transition's end speed, if it ends wing-borne
    (nozzles aft, the airfoils flying); a transition that ends stalled (a fast nozzle rate
    ends near 11 kt, descending at alpha 29 deg) never reaches conventional flight, and
    nothing is in scope.

    Parameters
    ----------
    transition : pyanalysis.fdm.transition_flights.Transition
        Flown or trimmed in JSBSim (points with control derivatives).
    fdm : jsbsim.FGFDMExec
        A loaded P.1127, for the SAS gains.
    """
    end = aft_end(transition, fdm)
    V_con = end[0].V_kts if end is not None and end[1] else float("inf")
    return [{"transition": transition.name, **r} for p in transition.points for r in point_levels(p, fdm, V_con)]
