"""The thesis's force model of the P.1127, component by component (Sections III-IV).

Each force of Section IV is a component with a body-axis force (X, Z) acting at
its station, or a couple; the total X, Z and the moment about any reference
point follow, and so do their partial derivatives with respect to airspeed and
angle of attack, which :mod:`pyanalysis.thesis.closed_form` turns into the stability
derivatives. The aircraft's numbers come from the JSBSim XML
(:mod:`pyanalysis.model`).

Body axes x forward, z down; X, Z exclude gravity [lbf]; M nose up [ft lbf].
Signs of the intake momentum terms follow ``docs/errata.md`` E1-E3.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..derivatives import moment_about
from ..errors import InputError
from ..model import AircraftData, FlightState, rpm_range_pct, xml_table
from ..units import IN_PER_FT

__all__ = ["Component", "ForceModel", "evaluate", "pegasus", "table", "table_slope"]


def table(name: str, x: float, root=None) -> float:
    """Value of the model's table ``name`` at ``x`` (linear, ends held, as JSBSim).

    Parameters
    ----------
    name : str
        The table's function name in the XML (:func:`pyanalysis.model.xml_table`).
    x : float
        The independent variable, in the table's unit.
    root : path, optional
        The JSBSim root whose XML holds the table (``AircraftData.root``); default the package's.
    """
    _, xs, ys = xml_table(name, root)
    return float(np.interp(x, xs, ys))


def table_slope(name: str, x: float, root=None) -> float:
    """Slope d(table)/dx at ``x``: the segment's slope (the mean of the two at a breakpoint).

    Parameters
    ----------
    name : str
        The table's function name in the XML.
    x : float
        The independent variable, in the table's unit.
    root : path, optional
        As :func:`table`.
    """
    _, xs, ys = xml_table(name, root)
    h = 1e-7 * max(1.0, abs(x))
    return float((np.interp(x + h, xs, ys) - np.interp(x - h, xs, ys)) / (2 * h))


@dataclass
class Component:
    """One force of Section IV with its partials at fixed controls.

    X, Z [lbf] act at station (x_in aft of the apex, z_in up from the FDL);
    ``couple`` [ft lbf] is a pure moment. ``*_V`` are partials with respect to
    airspeed at constant alpha [per ft/s]; ``*_a_V`` partials with respect to
    alpha at constant airspeed divided by V [per ft/s], so that they stay
    finite at V = 0. Intake momentum drag is linear in the body velocities and
    carries its own partials (``*_u``, ``*_w``) instead.
    """

    name: str
    x_in: float
    z_in: float
    X: float = 0.0
    Z: float = 0.0
    couple: float = 0.0
    X_V: float = 0.0
    Z_V: float = 0.0
    couple_V: float = 0.0
    X_a_V: float = 0.0
    Z_a_V: float = 0.0
    couple_a_V: float = 0.0
    X_u: float = 0.0
    X_w: float = 0.0
    Z_u: float = 0.0
    Z_w: float = 0.0

    def moment(self, x_ref_in: float, z_ref_in: float) -> float:
        """Pitching moment [ft lbf] about a point.

        Parameters
        ----------
        x_ref_in, z_ref_in : float
            The point [in aft of the apex, in up from the FDL].
        """
        return self.arm_moment(self.X, self.Z, x_ref_in, z_ref_in) + self.couple

    def arm_moment(self, X: float, Z: float, x_ref_in: float, z_ref_in: float) -> float:
        """Moment [ft lbf] of a force acting at this component's station about a point.

        Parameters
        ----------
        X, Z : float
            The force [lbf], body axes.
        x_ref_in, z_ref_in : float
            The point [in aft of the apex, in up from the FDL].
        """
        return moment_about(X, Z, (x_ref_in - self.x_in) / IN_PER_FT, (z_ref_in - self.z_in) / IN_PER_FT)


@dataclass
class ForceModel:
    """The forces at a flight state, their totals and the quantities behind them."""

    state: FlightState
    components: list
    rho: float
    V: float
    alpha: float
    # rate terms of the tail lift: dL_T/dq [lbf s/rad], dL_T/d(alphadot) [lbf s/rad]
    # and the latter divided by V [lbf s^2/(rad ft)], finite at V = 0
    LT_q: float
    LT_adot: float
    LT_adot_V: float
    alpha_t: float
    parts: dict

    @property
    def X(self) -> float:
        return sum(c.X for c in self.components)

    @property
    def Z(self) -> float:
        return sum(c.Z for c in self.components)

    def M(self, x_ref_in: float, z_ref_in: float) -> float:
        """Total pitching moment [ft lbf] about a point.

        Parameters
        ----------
        x_ref_in, z_ref_in : float
            The point [in aft of the apex, in up from the FDL].
        """
        return sum(c.moment(x_ref_in, z_ref_in) for c in self.components)

    def component(self, name: str) -> Component:
        """The component called ``name``.

        Parameters
        ----------
        name : str
            E.g. ``"tail"``, ``"wing-body"``, ``"intake"``.
        """
        for c in self.components:
            if c.name == name:
                return c
        raise InputError(f"no component {name!r}: the components are {', '.join(c.name for c in self.components)}")


def evaluate(state: FlightState, d: AircraftData, rho: float, alphadot: float = 0.0,
             bleed_cost: bool = False) -> ForceModel:
    """The Section IV forces of the P.1127 at ``state``.

    Parameters
    ----------
    state : FlightState
        Body velocities, attitude, pitch rate and the controls.
    d : AircraftData
        The aircraft (:func:`pyanalysis.model.aircraft_data`).
    rho : float
        Air density [slug/ft^3].
    alphadot : float
        d alpha/dt [rad/s], for the downwash-lag term of the tail lift.
    bleed_cost : bool
        Take the puffer thrust from the cold stream.

    Notes
    -----
    Wing-body lift and drag (Sec. III, App. A) act at the aerodynamic centre,
    stalled outside the linear lift range (App. B); the flap moment M_0 is a
    couple; the tail lift L_T = a_T S_T [qbar alpha_t + (rho V/2) l_t (q +
    (1 - eps')eps' alphadot)] acts at the tail a.c. and is resolved with
    alpha_t (Sec. IV); the Pegasus streams T1, T2 act at their nozzles at
    delta_j + theta_0T; the intake carries -m_a u, -m_a w and F_I (down the
    local vertical); the puffers carry M_R/arm upward.
    """
    p = d.prop
    u, w, q = state.u_fps, state.w_fps, state.q_rad_sec
    V = float(np.hypot(u, w))
    alpha = float(np.arctan2(w, u)) if V > 0 else 0.0
    sa, ca = np.sin(alpha), np.cos(alpha)
    th0 = np.radians(state.theta_deg)
    f = state.flaps
    qbar, rhoV, half_rhoV = 0.5 * rho * V**2, rho * V, 0.5 * rho * V
    S, cbar, S_T = d.S_w_ft2, d.c_bar_ft, d.S_T_ft2

    # --- wing-body (Sec. III; App. A Tables A-1..A-4; App. B stall) ---
    a0 = p("aero/a-wb-flaps0-per-rad")
    a_wb = (1 - f) * a0 + f * p("aero/a-wb-flaps50-per-rad")
    cl0 = (1 - f) * a0 * d.i_w_rad + f * p("aero/cl0-flaps50")
    a_max = (1 - f) * (p("aero/clmax-flaps0") - a0 * d.i_w_rad) / a0 + f * p("aero/alpha-max-flaps50-rad")
    a_min = (1 - f) * (-p("aero/clmax-flaps0") - a0 * d.i_w_rad) / a0 + f * p("aero/alpha-min-flaps50-rad")
    flying = 1.0 if a_min <= alpha <= a_max else 0.0
    aw = np.degrees(alpha + d.i_w_rad)
    deg = 180.0 / np.pi  # tables in wing alpha, deg: slopes per deg -> per rad
    C_L = flying * (cl0 + a_wb * alpha)
    C_La = flying * a_wb
    C_Di = (1 - f) * table("aero/cdi-wb-flaps0", aw, d.root) + f * table("aero/cdi-wb-flaps50", aw, d.root)
    C_Dia = deg * ((1 - f) * table_slope("aero/cdi-wb-flaps0", aw, d.root)
                   + f * table_slope("aero/cdi-wb-flaps50", aw, d.root))
    C_D = table("aero/cd0-wb", V, d.root) + f * p("aero/dcd-min-flaps50") + flying * C_Di
    C_DV = table_slope("aero/cd0-wb", V, d.root)
    C_Da = flying * C_Dia
    C_M = flying * f * p("aero/cm-ac-flaps50")
    C_Ma = 0.0  # about the a.c. the flap moment does not vary with alpha (errata E8)
    wb = Component(
        "wing-body", d.x_ac_in, d.z_ac_in,
        X=qbar * S * (C_L * sa - C_D * ca), Z=-qbar * S * (C_L * ca + C_D * sa),
        X_V=rhoV * S * (C_L * sa - C_D * ca) - qbar * S * C_DV * ca,
        Z_V=-rhoV * S * (C_L * ca + C_D * sa) - qbar * S * C_DV * sa,
        X_a_V=half_rhoV * S * (C_La * sa + C_L * ca - C_Da * ca + C_D * sa),
        Z_a_V=-half_rhoV * S * (C_La * ca - C_L * sa + C_Da * sa + C_D * ca))
    m0 = Component("flap moment", d.x_ac_in, d.z_ac_in, couple=qbar * S * cbar * C_M,
                   couple_V=rhoV * S * cbar * C_M, couple_a_V=half_rhoV * S * cbar * C_Ma)

    # --- tail (Sec. III C_LT, downwash schedules; Sec. IV Z_q, Z_wdot) ---
    noz = state.nozzle_deg
    sched = "steady" if state.downwash_schedule == 1 else "accel"
    eps0 = np.radians(p("aero/downwash-eps-max-deg")) * table(f"aero/downwash-eps0-norm-{sched}", noz, d.root)
    deda = table(f"aero/downwash-deda-shape-{sched}", noz, d.root) + \
        p("aero/downwash-deda-conventional") * table("aero/downwash-conventional-weight", noz, d.root)
    stick = state.stick_in
    i_t = table("fcs/tail-incidence-rad", stick, d.root)
    alpha_t = (1 - deda) * alpha + i_t - eps0
    sat, cat = np.sin(alpha_t), np.cos(alpha_t)
    a_T = flying * p("aero/a-t-per-rad")
    l_t = (d.x_tail_ac_in - d.x_cg_in) / IN_PER_FT
    LT_q = a_T * S_T * half_rhoV * l_t
    LT_adot_V = a_T * S_T * 0.5 * rho * l_t * (1 - deda) * deda
    LT_adot = LT_adot_V * V
    C_LT = a_T * alpha_t
    L_T = qbar * S_T * C_LT + LT_q * q + LT_adot * alphadot
    e = 1 - deda
    tail = Component(
        "tail", d.x_tail_ac_in, d.heights_in["tail_ac"],
        X=L_T * sat, Z=-L_T * cat,
        X_V=rhoV * S_T * C_LT * sat, Z_V=-rhoV * S_T * C_LT * cat,
        X_a_V=half_rhoV * S_T * e * (a_T * sat + C_LT * cat),
        Z_a_V=-half_rhoV * S_T * e * (a_T * cat - C_LT * sat))

    # --- Pegasus (Sec. III; App. B, C) ---
    N = float(np.clip(state.rpm_pct, *rpm_range_pct(d.root)))
    T1, T2, W_a = pegasus(V, N, d)
    dV = 1e-4
    T1p, T2p, Wp = pegasus(V + dV, N, d)
    T1m, T2m, Wm = pegasus(max(V - dV, 0.0), N, d)
    span = dV + min(V, dV)
    T1_V, T2_V, W_V = (T1p - T1m) / span, (T2p - T2m) / span, (Wp - Wm) / span
    g0 = p("propulsion/pegasus/g0-ft_sec2")
    m_a, m_a_V = W_a / g0, W_V / g0
    delta = np.radians(noz + p("propulsion/pegasus/engine-offset-deg"))
    sd, cd = np.sin(delta), np.cos(delta)

    # --- reaction controls (Sec. III, Fig. 11) ---
    bleed = max(0.0, 1 - p("rcs/bleed-rpm-coefficient") * (1 - N / 100.0)) * \
        min(1.0, noz / p("rcs/full-bleed-nozzle-deg"))
    bleed_ref = 1 - p("rcs/bleed-rpm-coefficient") * (1 - p("rcs/reference-rpm-pct") / 100.0)
    M_R = table("rcs/moment-ref-lbft", stick, d.root) * bleed / bleed_ref
    x_n, x_tp = d.stations_in["nose_puffer"], d.stations_in["tail_puffer"]
    F_R2 = max(M_R, 0.0) / ((d.x_cg_in - x_n) / IN_PER_FT)
    F_R1 = max(-M_R, 0.0) / ((x_tp - d.x_cg_in) / IN_PER_FT)
    if bleed_cost:
        T1 -= F_R1 + F_R2

    cold = Component("cold nozzles", d.stations_in["cold_nozzle"], d.heights_in["cold_nozzle"],
                     X=T1 * cd, Z=-T1 * sd, X_V=T1_V * cd, Z_V=-T1_V * sd)
    hot = Component("hot nozzles", d.stations_in["hot_nozzle"], d.heights_in["hot_nozzle"],
                    X=T2 * cd, Z=-T2 * sd, X_V=T2_V * cd, Z_V=-T2_V * sd)
    F_I = p("propulsion/pegasus/intake-force-hover-lbf") * noz / p("propulsion/pegasus/intake-force-hover-nozzle-deg")
    intake = Component(
        "intake", d.stations_in["intake"], d.heights_in["intake"],
        X=-m_a * u - F_I * np.sin(th0), Z=-m_a * w + F_I * np.cos(th0),
        X_u=-m_a - u * m_a_V * ca, X_w=-u * m_a_V * sa,
        Z_u=-w * m_a_V * ca, Z_w=-m_a - w * m_a_V * sa)
    nose_p = Component("nose puffer", x_n, d.heights_in["nose_puffer"], Z=-F_R2)
    tail_p = Component("tail puffer", x_tp, d.heights_in["tail_puffer"], Z=-F_R1)

    parts = dict(C_L=C_L, C_La=C_La, C_D=C_D, C_Da=C_Da, C_DV=C_DV, C_M=C_M, C_Ma=C_Ma, C_LT=C_LT,
                 L_T=L_T, i_t=i_t, eps0=eps0, deda=deda, T1=T1, T2=T2, T1_V=T1_V, T2_V=T2_V, W_a=W_a,
                 F_I=F_I, M_R=M_R, F_R1=F_R1, F_R2=F_R2, flying=flying, bleed=bleed, l_t=l_t, a_T=a_T,
                 delta=delta, m_a=m_a, m_a_V=m_a_V)
    return ForceModel(state=state, components=[wb, m0, tail, cold, hot, intake, nose_p, tail_p], rho=rho,
                      V=V, alpha=alpha, LT_q=LT_q, LT_adot=LT_adot, LT_adot_V=LT_adot_V, alpha_t=alpha_t, parts=parts)


def pegasus(V: float, rpm_pct: float, d: AircraftData) -> tuple[float, float, float]:
    """Pegasus gross thrusts and intake air flow (systems/Pegasus.xml; Sec. III, App. B, C).

    Parameters
    ----------
    V : float
        True airspeed [ft/s].
    rpm_pct : float
        Engine speed [% of maximum].
    d : AircraftData

    Returns
    -------
    T1, T2 : float
        Cold (front) and hot (rear) gross thrust [lbf].
    W_a : float
        Intake air flow [lbf/s].
    """
    p = d.prop
    T1s = p("propulsion/pegasus/thrust-cold-ref-static-lbf")
    T2s = p("propulsion/pegasus/thrust-hot-ref-static-lbf")
    T1_95 = T1s + table("propulsion/pegasus/thrust-cold-ref-lbf", V, d.root)
    T2_95 = T2s + p("propulsion/pegasus/thrust-hot-speed-slope-lbf_fps") * V
    T = max(0.0, T1_95 + T2_95 + (rpm_pct - p("propulsion/pegasus/rpm-ref-pct")) / 100.0
            * (T1s + T2s) / p("propulsion/pegasus/rpm-span-zero-thrust"))
    s = T / (T1_95 + T2_95)
    W0 = p("propulsion/pegasus/airflow-zero-thrust-lbs_sec")
    W_a = W0 + (p("propulsion/pegasus/airflow-ref-static-lbs_sec") - W0) * T / (T1s + T2s) \
        + p("propulsion/pegasus/airflow-speed-slope-lbs_sec_fps") * max(0.0, V - 100.0)
    return s * T1_95, s * T2_95, W_a
