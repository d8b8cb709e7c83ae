"""Tables of derivatives and roots along a transition, in the project's CSV contract.

``derivatives.csv``: one row per (point, source, axes); ``roots.csv``: one row
per root. Both carry a ``point`` id that joins the rows of every source at one
linearization point (their speeds differ in the last digits). Units are in
:data:`UNITS` and :data:`ROOT_UNITS` and written as ``#`` comment lines above
the header (``pandas.read_csv(path, comment="#")`` reads them).

The same builders serve both pipelines: the thesis's transition programs
(:mod:`pyanalysis.thesis.transition_programs`) and the FDM's
(:mod:`pyanalysis.fdm.transition_flights`); a point of either has ``point_id``,
``V_kts``, ``alpha_deg``, ``theta_deg``, ``nozzle_deg``, ``derivs`` ((source,
axes) -> Derivatives) and ``root_sets()``.
"""

from __future__ import annotations


import numpy as np
import pandas as pd

from ..derivatives import CONTROLS, DERIVATIVES, NONDIMENSIONAL, UNITS as DERIVATIVE_UNITS
from ..fdm.lateral_linearize import LATERAL_CONTROLS
from ..stability import mode_shape_ratios, modes
from ..thesis.hawker_siddeley import load_table1
from ..thesis.transition_programs import isa_density
from .csvfile import ROUND_OFF, ROUND_OFF_ABS, check_writable, units_for, write_csv  # noqa: F401 (the contract's)
from .lateral_tables import lateral_root_table
from .run_report import table1_markdown  # noqa: F401 (the tools' and README's table, kept here for them)

__all__ = ["UNITS", "ROOT_UNITS", "CONTROL_UNITS", "HQ_UNITS", "NONDIMENSIONAL_UNITS", "nondimensional_table", "point_frames", "MODE_SHAPE_UNITS", "mode_shape_table", "units_for", "with_form", "derivative_table", "root_table",
           "control_table", "hq_table",
           "mode_rows", "write_csv",
           "hawker_siddeley_table", "table1_markdown", "check_writable", "ROUND_OFF"]

UNITS = {
    "point": "id of the linearization point along the transition (joins sources); "
             "hawker_siddeley rows: the point taken at that Table I speed, empty if the transition did not reach it",
    "V_kts": "kt", "alpha_deg": "deg", "theta_deg": "deg (empty for hawker_siddeley: Table I gives none)",
    "nozzle_deg": "deg (empty for hawker_siddeley: Table I gives none)",
    "source": "jsbsim | closed_form (the thesis's Sec. IV closed form in its derived form, the one the FDM "
              "computes: docs/errata.md) | hawker_siddeley",
    "frame": "body_cg (body axes, moments about the CG) | body_ac (body axes about the wing-body a.c.) | "
            "wind_ac (wind axes about the a.c.)",
    **{k: DERIVATIVE_UNITS[k] for k in DERIVATIVES},
}
"""Column units of derivatives.csv (thesis Sec. IV dimensional derivatives)."""

HS_NOTE = ("hawker_siddeley rows: Table I gives no Zwdot, Zq, Mwdot (empty), and M_q only in wind axes "
           "(body M_q = M'_q, thesis Sec. IV)")

ROOT_UNITS = {
    "point": "id of the linearization point (as in derivatives.csv)",
    "V_kts": "kt", "source": "jsbsim | closed_form (the thesis's closed form in its derived form: docs/errata.md) | "
                             "fglinearization (JSBSim's own linearizer, a cross-check)",
    "plane": "longitudinal (state u, w, q, theta) | lateral (state v, p, r, phi: JSBSim's, as lateral_roots.csv)",
    "re": "1/s", "im": "rad/s",
    "t_double_s": "s, time to double amplitude (unstable roots)",
    "t_half_s": "s, time to half amplitude (stable roots)", "period_s": "s (oscillatory roots)",
    "mode_name": "short period | phugoid | plain description (longitudinal); dutch_roll | roll_spiral_oscillation | roll_subsidence | spiral "
            "(lateral, from 40 kt; the pair by its shape, as lateral_roots.csv says; below: roll | yaw modes)",
}
"""Column units of roots.csv."""

def with_form(units: dict, form: str) -> dict:
    """``units`` with the ``closed_form`` source described in ``form`` (:mod:`pyanalysis.thesis.forms`).

    Parameters
    ----------
    units : dict
        :data:`UNITS` or :data:`ROOT_UNITS`.
    form : {"derived", "printed", "fortran"}
    """
    what = {"derived": "in its derived form, the one the FDM computes",
            "printed": "as Sec. IV prints it, no height terms",
            "fortran": "as the App. B program computed it"}[form]
    parts = [f"closed_form (the thesis's Sec. IV closed form {what}: docs/errata.md)"
             if p.split(" (")[0].strip() == "closed_form" else p for p in units["source"].split(" | ")]
    return {**units, "source": " | ".join(parts)}


def derivative_table(points, sources=None) -> pd.DataFrame:
    """derivatives.csv rows: one per (point, source, axes), wind axes added from body_ac.

    Parameters
    ----------
    points : sequence
        Points of a transition (thesis or FDM; see the module docstring).
    sources : sequence of str, optional
        Keep only these sources.

    Returns
    -------
    pandas.DataFrame
        Columns :data:`UNITS`.
    """
    rows = []
    for p in points:
        base = {"point": p.point_id, "V_kts": p.V_kts, "alpha_deg": p.alpha_deg, "theta_deg": p.theta_deg,
                "nozzle_deg": p.nozzle_deg}
        rows += [{**base, "source": source, "frame": frame, **dv.as_dict()} for source, frame, dv in point_frames(p)
                 if sources is None or source in sources]
    return pd.DataFrame(rows, columns=list(UNITS))


def point_frames(p):
    """(source, frame, Derivatives) of a point in the frames the tables give: its own
    (``body_cg``, ``body_ac``) and, after each ``body_ac``, ``wind_ac`` (at the point's alpha).

    Parameters
    ----------
    p : point
        A transition point with ``derivs`` and ``alpha_deg``.
    """
    for (source, frame), dv in p.derivs.items():
        yield source, frame, dv
        if frame == "body_ac":
            yield source, "wind_ac", dv.to_wind(np.radians(p.alpha_deg))


NONDIMENSIONAL_UNITS = {
    "point": UNITS["point"], "V_kts": "kt", "h_ft": "ft (the point's altitude; its ISA density scales)",
    "source": "jsbsim | closed_form (whose derivatives)", "frame": "body_cg | body_ac | wind_ac (as derivatives.csv)",
    **{k: "per rad" if ("alpha" in k or k.endswith("_q")) else "dimensionless (per unit u/V)"
       for k in NONDIMENSIONAL},
}
"""derivatives_nondimensional.csv columns (:meth:`pyanalysis.derivatives.Derivatives.nondimensional`:
forces over (1/2) rho V^2 S, moments over it times c_bar, rates over 2V/c_bar)."""


def nondimensional_table(points, d) -> pd.DataFrame:
    """derivatives_nondimensional.csv rows: every source and frame of every point, as
    coefficient derivatives (Cm_alpha, Cm_q, CZ_alpha ...), at the point's airspeed and the
    ISA density of its altitude; empty at V = 0.

    Parameters
    ----------
    points : sequence
        Points of a transition (thesis or FDM).
    d : pyanalysis.model.AircraftData
        S, c_bar, mass and I_yy.
    """
    rows = []
    for p in points:
        V_fps = p.state.V_fps
        rho = isa_density(p.state.h_ft)
        rows += [{"point": p.point_id, "V_kts": p.V_kts, "h_ft": p.state.h_ft, "source": source, "frame": frame,
                  **dv.nondimensional(V_fps, rho, S_ft2=d.S_w_ft2, c_bar_ft=d.c_bar_ft, mass_slug=d.mass_slug,
                                      Iyy_slug_ft2=d.Iyy_slug_ft2)}
                 for source, frame, dv in point_frames(p)]
    return pd.DataFrame(rows, columns=list(NONDIMENSIONAL_UNITS))


def mode_rows(point_id: int, V_kts: float, source: str, mode_list) -> list[dict]:
    """roots.csv rows of one point's modes: a complex pair is one mode, both roots listed.

    Parameters
    ----------
    point_id : int
    V_kts : float
        Airspeed [kt].
    source : str
    mode_list : list of pyanalysis.stability.Mode
    """
    return [{"point": point_id, "V_kts": V_kts, "source": source, "plane": "longitudinal", "re": m.re, "im": im,
             "t_double_s": m.t_double_s, "t_half_s": m.t_half_s, "period_s": m.period_s, "mode_name": m.label}
            for m in mode_list for im in ((m.im, -m.im) if m.im else (0.0,))]


def root_table(points, lateral: bool = False) -> pd.DataFrame:
    """roots.csv rows: one per root about the CG, every source of every point.

    Parameters
    ----------
    points : sequence
        Points of a transition (thesis or FDM).
    lateral : bool
        Add the lateral-directional roots of the points that have them (plane
        ``lateral``, :func:`pyanalysis.report.lateral_tables.lateral_root_table`) after the
        longitudinal ones.
    """
    rows = [row for p in points for source, r in p.root_sets().items()
            for row in mode_rows(p.point_id, p.V_kts, source, modes(r))]
    table = pd.DataFrame(rows, columns=list(ROOT_UNITS))
    if lateral:
        lat = lateral_root_table(points)
        if len(lat):
            table = pd.concat([table, lat[list(ROOT_UNITS)]], ignore_index=True)
    return table


MODE_SHAPE_UNITS = {
    "point": "id of the linearization point along the transition (joins derivatives.csv and roots.csv)",
    "V_kts": "kt", "source": "jsbsim | closed_form (whose derivatives, body axes about the CG)",
    "re": "1/s", "im": "rad/s (of the root with im >= 0; a pair is one mode)",
    "mode_name": "as roots.csv",
    "u_per_theta": "|u| / |theta|, ft/s per rad", "u_phase_deg": "deg, of u relative to theta",
    "w_per_theta": "|w| / |theta|, ft/s per rad", "w_phase_deg": "deg, of w relative to theta",
    "q_per_theta": "|q| / |theta|, rad/s per rad (= |s|: q is theta's rate)",
    "q_phase_deg": "deg, of q relative to theta (= arg s)",
}
"""mode_shapes.csv columns: the eigenvector of each mode in the thesis's states (u, w, q,
theta), scaled to theta = 1 rad at phase 0."""


def mode_shape_table(points) -> pd.DataFrame:
    """mode_shapes.csv rows: :func:`pyanalysis.stability.mode_shape_ratios` (each longitudinal
    mode's eigenvector of the Section V state matrix, whose roots roots.csv lists, scaled to
    theta = 1 rad, as magnitudes and phases) for every source with body-axis derivatives about
    the CG.

    Parameters
    ----------
    points : sequence
        Points of a transition (FDM, or the thesis's with ``state``).
    """
    rows = [{"point": p.point_id, "V_kts": p.V_kts, "source": source, **shape}
            for p in points for (source, frame), dv in p.derivs.items() if frame == "body_cg"
            for shape in mode_shape_ratios(dv, p.state.u_fps, p.state.w_fps, np.radians(p.state.theta_deg))]
    cols = list(MODE_SHAPE_UNITS)
    return pd.DataFrame(rows, columns=cols)[cols]


CONTROL_UNITS = {
    "point": "id of the linearization point along the transition (joins derivatives.csv and roots.csv)",
    "V_kts": "kt", "nozzle_deg": "deg (the point's nozzle angle)",
    "source": "jsbsim | closed_form",
    "frame": "body_cg (body axes, moments about the CG)",
    "input": " | ".join(f"{k} ({u})" for k, u in CONTROLS.items())
             + " | aileron_norm (fcs/aileron-cmd-norm) | rudder_norm (fcs/rudder-cmd-norm)",
    "input_unit": "unit of one input step: in | deg | % | norm (the full travel is -1 to 1)",
    "X": "(1/m) dX/d(input), ft/s^2 per input_unit (longitudinal inputs; empty for the lateral ones)",
    "Z": "(1/m) dZ/d(input), ft/s^2 per input_unit (z down)",
    "M": "(1/I_yy) dM/d(input), rad/s^2 per input_unit (nose up)",
    "Y": "(1/m) dY/d(input), ft/s^2 per input_unit (lateral inputs; empty for the longitudinal ones)",
    "L": "L'_input, primed with I_xz (pyanalysis.fdm.lateral_linearize), rad/s^2 per input_unit (right wing down)",
    "N": "N'_input, primed with I_xz, rad/s^2 per input_unit (nose right)",
}
"""Column units of control_derivatives.csv: the B matrix (before the w_dot coupling of
:func:`pyanalysis.handling.statespace.input_matrix`)."""

_INPUT_UNIT = {"stick_in": "in", "nozzle_deg": "deg", "rpm_pct": "%"}


HQ_UNITS = {
    "transition": "accelerating | nonaccelerating",
    "point": "id of the linearization point along the transition (joins derivatives.csv and roots.csv)",
    "V_kts": "kt", "source": "jsbsim | closed_form (whose derivatives)",
    "sas": "False: open loop, stick fixed | True: with the pitch SAS (systems/P1127-sas.xml; the lateral rows are "
           "the same: the pitch SAS leaves the lateral model as it is)",
    "spec": "the specification whose clause the row is: MIL-F-8785C (MIL-F-83300's clauses, for below V_con, "
            "were not found)",
    "mode_name": "short period | phugoid | aperiodic (pyanalysis.handling.criteria.equivalent_modes); "
                 "dutch_roll | roll_subsidence | spiral | roll_spiral_oscillation (JSBSim's lateral model)",
    "criterion": "specification paragraph and the quantity it limits, with its unit",
    "value": "the quantity (nan: no such mode, e.g. a real pair of opposite signs has no damping ratio; "
             "inf: a stable mode's time to double)",
    "level": "1, 2 or 3; 4 worse than Level 3; empty where the clause is not applied (n/alpha, CAP below V_con)",
    "in_scope": "True at or above V_con, where MIL-F-8785C applies; False below, where its longitudinal "
                "clauses stand in for MIL-F-83300's (not found) and its lateral ones give no level",
    "Kq_in_per_rad_sec": "SAS pitch-rate gain at the point, in of stick per rad/s (0 open loop)",
    "Ktheta_in_per_rad": "SAS attitude gain at the point, in of stick per rad (0 open loop)",
}
"""Column units of handling_qualities.csv."""


def hq_table(rows) -> pd.DataFrame:
    """handling_qualities.csv: the rows of :func:`pyanalysis.handling.levels.transition_levels` as a table.

    Parameters
    ----------
    rows : list of dict
        ``transition_levels(transition, fdm)``: MIL-F-8785C applies from the transition's end
        speed, V_con (:data:`pyanalysis.handling.criteria.SCOPE_NOTE`), if it ends wing-borne.
    """
    return pd.DataFrame(rows, columns=list(HQ_UNITS))


def control_table(points) -> pd.DataFrame:
    """control_derivatives.csv rows: one per (point, source, axes, input).

    Parameters
    ----------
    points : sequence
        Points of a transition with ``controls`` (source -> ControlDerivatives); points
        without (the thesis's own programs) give no rows.
    """
    rows = [{"point": p.point_id, "V_kts": p.V_kts, "nozzle_deg": p.nozzle_deg, "source": source, "frame": "body_cg",
             "input": k, "input_unit": _INPUT_UNIT[k], "X": c.X[k], "Z": c.Z[k], "M": c.M[k]}
            for p in points for source, c in getattr(p, "controls", {}).items() for k in c.inputs]
    rows += [{"point": p.point_id, "V_kts": p.V_kts, "nozzle_deg": p.nozzle_deg, "source": source, "frame": "body_cg",
              "input": k, "input_unit": "norm", "Y": B[0, j], "L": B[1, j], "N": B[2, j]}
             for p in points for source, B in getattr(p, "lateral_controls", {}).items()
             for j, k in enumerate(LATERAL_CONTROLS)]
    return pd.DataFrame(rows, columns=list(CONTROL_UNITS))


def hawker_siddeley_table(points=None) -> pd.DataFrame:
    """Table I in the derivatives.csv contract.

    Parameters
    ----------
    points : sequence, optional
        The transition's points (FDM sample points with ``target_kts``); a Table I
        row gets the id of the point taken at its speed, or none if not reached.

    Returns
    -------
    pandas.DataFrame
        Source ``hawker_siddeley``, axes ``wind_ac`` (Hawker Siddeley's own) and
        ``body_ac`` (the thesis's conversion); M_q = M'_q in both. Derivatives
        Table I does not give are NaN.
    """
    t = load_table1()
    ids = {float(p.target_kts): p.point_id for p in (points or []) if hasattr(p, "target_kts")}
    rows = []
    for _, r in t.iterrows():
        base = {"point": ids.get(float(r.V_kts), pd.NA), "V_kts": r.V_kts, "alpha_deg": r.alpha_deg,
                "theta_deg": np.nan, "nozzle_deg": np.nan, "source": "hawker_siddeley"}
        for axes, suffix in (("wind_ac", "_w"), ("body_ac", "_b")):
            vals = {k: float(r[k + suffix]) if k + suffix in t.columns else np.nan for k in DERIVATIVES}
            vals["Mq"] = float(r.Mq_w)
            rows.append({**base, "frame": axes, **vals})
    df = pd.DataFrame(rows, columns=list(UNITS))
    df["point"] = df["point"].astype("Int64")
    return df
