"""The thesis's closed-form stability derivatives (Section IV), for the P.1127 model.

X_u = (1/m) dX/du, ..., M_q = (1/I_yy) dM/dq, dimensional, body axes, about a
moment reference the caller chooses (the CG, or the wing-body aerodynamic
centre as H1 of Appendix C, where Hawker Siddeley's Table I is given).

Each force of Section IV (:mod:`pyanalysis.thesis.forces`) is differentiated
analytically at constant controls with the chain rule the thesis uses,

    d/du = cos(alpha) d/dV - (sin(alpha)/V) d/d(alpha),
    d/dw = sin(alpha) d/dV + (cos(alpha)/V) d/d(alpha),

so that every term of the thesis's final expressions is there (wing-body lift
and drag with a_WB and the drag slope a_D, the tail with (1 - d eps/d alpha),
the thrust slopes dT1/dV and dT2/dV with their nozzle arms, the intake
momentum w_a/g with its arm l_N + h, the flap moment M_0) and none is
approximated: where the printed derivation drops a term or makes a
small-angle step, or the Fortran differs from it, the decision is the exact
derivative and the case is listed in ``docs/errata.md`` (E15-E25). Z_q, M_q,
Z_wdot and M_wdot are the tail's, as in the thesis.

Units: Xu, Xw, Zu, Zw, Mq [1/s]; Zwdot [-]; Zq [ft/s per rad/s]; Mu, Mw
[1/(ft s)]; Mwdot [1/ft].
"""

from __future__ import annotations

import numpy as np

from dataclasses import replace

from ..derivatives import CONTROL_STEPS, CONTROLS, ControlDerivatives, Derivatives, state_derivative
from ..model import AircraftData, FlightState, control_travel
from .forces import ForceModel, evaluate
from .forms import resolve_form, section_iv_derivatives

__all__ = ["derivatives", "derivatives_from_model", "control_derivatives"]


def derivatives_from_model(fm: ForceModel, d: AircraftData, x_ref_in: float | None = None,
                           z_ref_in: float | None = None, form: str = "derived", exact=()) -> Derivatives:
    """Closed-form derivatives from an evaluated force model.

    Parameters
    ----------
    fm : ForceModel
        :func:`pyanalysis.thesis.forces.evaluate` at the reference condition
        (steady: q = 0, alphadot = 0).
    d : AircraftData
        The aircraft's data (mass, I_yy, CG).
    x_ref_in, z_ref_in : float, optional
        Moment reference [in aft of the apex, in up from the FDL]; default the CG.
        The wing-body a.c. is ``d.x_ac_in, d.z_ac_in``.
    form : {"derived", "printed", "fortran"} or Form
        The form of the closed form (:mod:`pyanalysis.thesis.forms`): derived
        exactly (the default, what the FDM computes), Section IV as printed, or
        as the Appendix B program computed it.
    exact : sequence of str
        In the printed or Fortran form, errata (:data:`pyanalysis.thesis.forms.ERRATA`)
        whose terms are taken in the derived form.

    Returns
    -------
    Derivatives
        Body axes, about the reference.
    """
    form = resolve_form(form)
    if not form.derived:
        return section_iv_derivatives(fm, d, form, x_ref_in, z_ref_in, exact)
    x_ref = d.x_cg_in if x_ref_in is None else x_ref_in
    z_ref = d.z_cg_in if z_ref_in is None else z_ref_in
    sa, ca = np.sin(fm.alpha), np.cos(fm.alpha)

    def du(c, which):  # d/du of component force 'X' or 'Z' (or the couple)
        return getattr(c, f"{which}_V") * ca - getattr(c, f"{which}_a_V") * sa

    def dw(c, which):
        return getattr(c, f"{which}_V") * sa + getattr(c, f"{which}_a_V") * ca

    Xu = sum(du(c, "X") + c.X_u for c in fm.components)
    Xw = sum(dw(c, "X") + c.X_w for c in fm.components)
    Zu = sum(du(c, "Z") + c.Z_u for c in fm.components)
    Zw = sum(dw(c, "Z") + c.Z_w for c in fm.components)
    Mu = sum(c.arm_moment(du(c, "X") + c.X_u, du(c, "Z") + c.Z_u, x_ref, z_ref) + du(c, "couple")
             for c in fm.components)
    Mw = sum(c.arm_moment(dw(c, "X") + c.X_w, dw(c, "Z") + c.Z_w, x_ref, z_ref) + dw(c, "couple")
             for c in fm.components)

    # Tail rate terms (Sec. IV Z_q, Z_wdot): the tail lift's parts in q and in
    # alphadot = (u wdot - w udot)/V^2, so d(alphadot)/d(wdot) = cos(alpha)/V.
    tail = fm.component("tail")
    sat, cat = np.sin(fm.alpha_t), np.cos(fm.alpha_t)
    # At V = 0 the lag term, like the tail lift it belongs to, vanishes (rho V/2 alphadot
    # with alphadot undefined): 0, as the FDM has it.
    LT_wdot = fm.LT_adot_V * ca if fm.V > 0 else 0.0
    Zq, Zwdot = -cat * fm.LT_q, -cat * LT_wdot
    Mq = tail.arm_moment(sat * fm.LT_q, Zq, x_ref, z_ref)
    Mwdot = tail.arm_moment(sat * LT_wdot, Zwdot, x_ref, z_ref)

    m, Iyy = d.mass_slug, d.Iyy_slug_ft2
    return Derivatives(Xu=Xu / m, Xw=Xw / m, Zu=Zu / m, Zw=Zw / m, Zwdot=Zwdot / m, Zq=Zq / m,
                       Mu=Mu / Iyy, Mw=Mw / Iyy, Mwdot=Mwdot / Iyy, Mq=Mq / Iyy)


def derivatives(state: FlightState, d: AircraftData, rho: float, x_ref_in: float | None = None,
                z_ref_in: float | None = None, bleed_cost: bool = False, form: str = "derived") -> Derivatives:
    """Closed-form derivatives at a steady flight condition.

    Parameters
    ----------
    state : FlightState
        Airspeed (u, w), attitude, controls (nozzle angle, stick hence tail
        incidence and reaction moment, RPM hence thrust, flaps, downwash
        schedule). Its pitch rate is ignored: derivatives are taken about
        steady flight.
    d : AircraftData
        The aircraft's data, read from the JSBSim model.
    rho : float
        Air density [slug/ft^3].
    x_ref_in, z_ref_in : float, optional
        Moment reference; default the CG.
    bleed_cost : bool
        Puffer thrust taken from the cold stream.
    form : {"derived", "printed", "fortran"} or Form
        The form of the closed form (:mod:`pyanalysis.thesis.forms`).

    Returns
    -------
    Derivatives
    """
    steady = state if state.q_rad_sec == 0.0 else replace(state, q_rad_sec=0.0)
    return derivatives_from_model(evaluate(steady, d, rho, 0.0, bleed_cost), d, x_ref_in, z_ref_in, form)


def control_derivatives(state: FlightState, d: AircraftData, rho: float) -> ControlDerivatives:
    """Control derivatives of the Section IV force model: stick, nozzle angle, engine speed.

    The thesis derives no control derivatives; these are the derivatives of its
    Section IV forces (:func:`pyanalysis.thesis.forces.evaluate`) in the pilot's
    inputs, by the same differences as the FDM's (one-sided at the end of an
    input's travel). Through the stick act the Fig. 10 tail incidence (in alpha_t)
    and the Fig. 11 puffer moment with its bleed law; through the nozzle angle the
    thrust direction delta_j + theta_0T, the jet-induced intake force F_I, the
    bleed's nozzle factor and the downwash schedules; through the engine speed the
    thrust and air-flow laws and the bleed.

    Parameters
    ----------
    state : FlightState
        The reference condition (q = 0, alphadot = 0).
    d : AircraftData
        The aircraft's data.
    rho : float
        Air density [slug/ft^3].

    Returns
    -------
    ControlDerivatives
        Body axes, about the CG.
    """
    travel = control_travel(d.root)
    def forces(st):
        fm = evaluate(st, d, rho)
        return np.array([fm.X, fm.Z, fm.M(d.x_cg_in, d.z_cg_in)])

    cols = [state_derivative(forces, state, name, CONTROL_STEPS[name], *travel[name]) for name in CONTROLS]
    return ControlDerivatives.from_jacobian(np.column_stack(cols), d.mass_slug, d.Iyy_slug_ft2)
