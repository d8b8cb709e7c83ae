"""The thesis's closed form at each row of Hawker Siddeley's Table I.

Table I of the thesis (:mod:`pyanalysis.thesis.hawker_siddeley`) gives Hawker Siddeley's
derivatives of the accelerating transition at 50-200 kt, in wind axes and, converted by
the thesis, in body axes, both about the wing-body aerodynamic centre.
:func:`closed_form_at_table1` evaluates the closed form at each row's speed and angle of
attack, with the nozzle angle the accelerating transition (Appendix B,
:func:`pyanalysis.thesis.transition_programs.accelerating`) has at that speed and the stick that
balances the moment there; :func:`misses` lists the rows beyond :data:`TARGET`;
:func:`xu_breakdown` splits X_u by force.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pandas as pd

from ..errors import InputError
from ..model import AircraftData, FlightState
from ..thesis.closed_form import derivatives
from ..thesis.forces import evaluate
from ..thesis.forms import resolve_form
from ..thesis.hawker_siddeley import load_table1
from ..thesis.transition_programs import accelerating, isa_density, moment_trim_stick

__all__ = ["COMPARED", "TARGET", "H_FT", "closed_form_at_table1", "xu_breakdown", "misses", "load_table1"]

COMPARED = ("Xu", "Xw", "Zu", "Zw", "Mu", "Mw")
"""Derivatives Table I gives in body axes at the a.c.; M_q is given in wind axes, equal to body M_q."""


TARGET = {"Xu": 0.20, "Zw": 0.20, "Mq": 0.20}
"""The issue's target: X_u, Z_w and M_q within 20 % of Hawker Siddeley at every row."""


H_FT = 500.0
"""Altitude of the comparison (Table I gives none; the transitions fly at 500 ft)."""


def closed_form_at_table1(d: AircraftData, table: pd.DataFrame | None = None, theta_deg: float = 6.0,
                          rpm_pct: float = 95.0, form: str = "derived") -> pd.DataFrame:
    """Closed-form derivatives, body axes and wind axes at the a.c., at each row of Table I.

    Parameters
    ----------
    d : AircraftData
    table : pandas.DataFrame, optional
        Rows of Table I (default all, :func:`load_table1`).
    theta_deg : float
        Attitude of the accelerating transition [deg].
    rpm_pct : float
        Engine speed [%].
    form : {"derived", "printed", "fortran"} or Form
        The closed form's form (:mod:`pyanalysis.thesis.forms`).

    Returns
    -------
    pandas.DataFrame
        V_kts, alpha_deg, nozzle_deg, stick_in and, per derivative, ``<name>_b``
        (body) and ``<name>_w`` (wind).
    """
    form = resolve_form(form)  # once: the rows' evaluations check nothing again
    table = load_table1() if table is None else table
    rho = isa_density(H_FT)
    pts = accelerating(d, theta_deg=theta_deg, rpm_pct=rpm_pct)
    V = np.array([p.V_kts for p in pts])
    N = np.array([p.nozzle_deg for p in pts])
    rows = []
    for _, r in table.iterrows():
        noz = float(np.interp(r.V_kts, V, N))
        s = FlightState.from_airspeed(r.V_kts, r.alpha_deg, theta_deg=theta_deg, nozzle_deg=noz,
                                      rpm_pct=rpm_pct, flaps=1.0, downwash_schedule=0)
        stick, _ = moment_trim_stick(s, d, rho)
        cf = derivatives(replace(s, stick_in=stick), d, rho, d.x_ac_in, d.z_ac_in, form=form)
        wind = cf.to_wind(np.radians(r.alpha_deg)).as_dict()
        rows.append({"V_kts": r.V_kts, "alpha_deg": r.alpha_deg, "nozzle_deg": noz, "stick_in": stick,
                     **{f"{k}_b": v for k, v in cf.as_dict().items()}, **{f"{k}_w": v for k, v in wind.items()}})
    return pd.DataFrame(rows)


def xu_breakdown(d: AircraftData, V_kts: float) -> dict:
    """X_u [1/s] at the Table I row ``V_kts``, split by force: intake momentum, wing-body,
    tail, and the thrust-speed slope of each stream (the chain rule of
    :mod:`pyanalysis.thesis.closed_form`, term by term).

    Parameters
    ----------
    d : AircraftData
    V_kts : float
        A Table I speed [kt].
    """
    t = load_table1()
    if not (t.V_kts == V_kts).any():
        raise InputError(f"{V_kts:g} kt is not a Table I speed: Table I has {', '.join(f'{v:g}' for v in t.V_kts)} kt")
    r = t[t.V_kts == V_kts].iloc[0]
    c = closed_form_at_table1(d, t[t.V_kts == V_kts])
    s = FlightState.from_airspeed(r.V_kts, r.alpha_deg, theta_deg=6.0, nozzle_deg=float(c.nozzle_deg.iloc[0]),
                                  stick_in=float(c.stick_in.iloc[0]), rpm_pct=95.0, flaps=1.0)
    fm = evaluate(s, d, isa_density(H_FT))
    sa, ca = np.sin(fm.alpha), np.cos(fm.alpha)
    return {comp.name: (comp.X_V * ca - comp.X_a_V * sa + comp.X_u) / d.mass_slug for comp in fm.components}


def misses(d: AircraftData, cf: pd.DataFrame | None = None):
    """Rows of Table I where X_u, Z_w or M_q miss :data:`TARGET`, with the relative error.

    Parameters
    ----------
    d : AircraftData
    cf : pandas.DataFrame, optional
        :func:`closed_form_at_table1` (computed if not given).

    Returns
    -------
    misses : dict
        Derivative -> list of (V [kt], relative error).
    table : pandas.DataFrame
        Table I.
    cf : pandas.DataFrame
        The closed form at its rows.
    """
    t = load_table1()
    cf = closed_form_at_table1(d, t) if cf is None else cf
    out = {}
    for k, col in (("Xu", "Xu_b"), ("Zw", "Zw_b"), ("Mq", "Mq_w")):
        err = (cf[f"{k}_b"] - t[col]) / t[col].abs()
        out[k] = [(int(v), float(e)) for v, e in zip(t.V_kts, err) if abs(e) > TARGET[k]]
    return out, t, cf
