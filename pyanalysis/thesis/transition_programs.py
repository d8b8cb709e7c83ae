"""The thesis's two transition programs (Appendices B and C), on the thesis's force model.

* :func:`accelerating`: Appendix B. From the hover at 95 % RPM and attitude
  6 deg, the nozzles retract at 3.5 deg/s; at each step the moment equation is
  solved for the stick (hence tail incidence and reaction moment), the X and Z
  equations give the accelerations in Earth axes, and Euler steps of 1 s (the
  thesis's; finer on request) give the new velocities, climb angle and angle of
  attack, alpha = theta_0 - gamma.
* :func:`nonaccelerating`: Appendix C. At alpha 6 deg in level flight, for
  V = 0, 10, 20 ... ft/s, the X, Z and M equations are solved together for
  engine speed, nozzle angle and stick. Appendix C reaches the same equilibrium
  by iteration (the moment with the bleed ratio, then thrust and nozzle angle,
  then RPM from thrust); solving the three equations at once gives the
  iteration's fixed point without its 100 lbf ft tolerance.

At every point the closed-form derivatives (:mod:`pyanalysis.thesis.closed_form`)
about the CG and the wing-body a.c., and the roots of the stability quartic
about the CG (:mod:`pyanalysis.stability`), are evaluated, in the form asked
for (:mod:`pyanalysis.thesis.forms`: ``"derived"`` exactly, the default;
``"printed"`` as Sec. IV prints it; ``"fortran"`` as App. B computed it). The
form changes the derivatives and roots at each point, not the trim: the
flight conditions are the same in every form.

The forces are the thesis's (:mod:`pyanalysis.thesis.forces`) with the
P.1127's data from the JSBSim model; the atmosphere is ISA at the given
altitude (500 ft by default, where the JSBSim transitions fly).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from ..derivatives import Derivatives
from ..errors import InputError, ModelError
from ..model import (AircraftData, FlightState, hover_nozzle_deg, neutral_stick_in, nozzle_range_deg, rpm_range_pct,
                     stick_range_in)
from ..stability import modes, roots
from ..units import G_FPS2, KTS_TO_FPS
from .closed_form import derivatives_from_model
from .forces import evaluate
from .forms import Form, quartic_theta0, resolve_form

__all__ = ["TransitionPoint", "accelerating", "nonaccelerating", "in_form", "end_warning", "isa_density", "isa_speed_of_sound_fps",
           "moment_trim_stick"]


def _isa_temperature_R(h_ft: float) -> float:
    """ISA temperature [deg R] at geopotential altitude ``h_ft`` [ft] (troposphere)."""
    return 518.67 - 0.00356616 * h_ft


def isa_density(h_ft: float) -> float:
    """ISA density [slug/ft^3] at geopotential altitude ``h_ft`` [ft] (troposphere).

    Parameters
    ----------
    h_ft : float
        Geopotential altitude [ft], below 36,089 ft.
    """
    return 0.0023769 * (_isa_temperature_R(h_ft) / 518.67) ** 4.2559


def isa_speed_of_sound_fps(h_ft: float) -> float:
    """ISA speed of sound [ft/s] at geopotential altitude ``h_ft`` [ft] (troposphere).

    Parameters
    ----------
    h_ft : float
        Geopotential altitude [ft], below 36,089 ft.
    """
    return (1.4 * 1716.49 * _isa_temperature_R(h_ft)) ** 0.5


@dataclass
class TransitionPoint:
    """One point of a transition: the trim and, about it, derivatives and roots.

    Angles in deg, speeds in ft/s (``V_kts`` in kt), stick in in, moments in ft lbf,
    thrusts in lbf; ``body_cg``, ``body_ac`` the closed-form derivatives about the CG
    and the wing-body a.c.; ``roots`` about the CG [1/s]; ``form`` the closed form's
    (:data:`pyanalysis.thesis.forms.FORMS`); ``state`` the trimmed flight state.
    """

    point_id: int
    t_s: float
    V_fps: float
    alpha_deg: float
    gamma_deg: float
    theta_deg: float
    nozzle_deg: float
    stick_in: float
    tail_incidence_deg: float
    rcs_moment_lbft: float
    rpm_pct: float
    thrust_cold_lbf: float
    thrust_hot_lbf: float
    moment_residual_lbft: float
    body_cg: Derivatives
    body_ac: Derivatives
    roots: np.ndarray
    modes: list = field(default_factory=list)
    form: str = "derived"
    state: FlightState | None = None

    @property
    def V_kts(self) -> float:
        """True airspeed [kt]."""
        return self.V_fps / KTS_TO_FPS

    @property
    def derivs(self) -> dict:
        """(source, axes) -> Derivatives, as the FDM's sample points have them."""
        return {("closed_form", "body_cg"): self.body_cg, ("closed_form", "body_ac"): self.body_ac}

    def root_sets(self) -> dict:
        """source -> roots about the CG."""
        return {"closed_form": self.roots}


def moment_trim_stick(state: FlightState, d: AircraftData, rho: float) -> tuple[float, float]:
    """Stick [in] that balances the moment about the CG (the thesis's moment
    equation, solved for l_s), and the moment left [ft lbf] (0 unless the
    controls saturate). M falls monotonically with forward stick (both the
    tailplane and the puffers pitch the nose down), so a bracket finds it.

    Parameters
    ----------
    state : FlightState
        The point; its stick is ignored.
    d : AircraftData
    rho : float
        Air density [slug/ft^3].
    """
    lo, hi = stick_range_in(d.root)

    def M(stick):
        return evaluate(replace(state, stick_in=stick), d, rho).M(d.x_cg_in, d.z_cg_in)

    m_lo, m_hi = M(lo), M(hi)
    if m_lo * m_hi > 0:
        stick = lo if abs(m_lo) < abs(m_hi) else hi
        return stick, M(stick)
    from scipy.optimize import brentq  # imported here: scipy.optimize costs 0.3 s at import

    stick = brentq(M, lo, hi, xtol=1e-10)
    return stick, M(stick)


def _point(point_id, t, state, gamma, d, rho, residual, form: Form, exact=()):
    # ``form`` resolved by the public entry point: nothing below checks it again
    fm = evaluate(state, d, rho)
    cg = derivatives_from_model(fm, d, form=form, exact=exact)
    ac = derivatives_from_model(fm, d, d.x_ac_in, d.z_ac_in, form=form, exact=exact)
    r = roots(cg, state.u_fps, state.w_fps, quartic_theta0(form, np.radians(state.theta_deg), exact), g=G_FPS2)
    return TransitionPoint(
        point_id=point_id, t_s=t, V_fps=fm.V, alpha_deg=np.degrees(fm.alpha), gamma_deg=gamma, theta_deg=state.theta_deg,
        nozzle_deg=state.nozzle_deg, stick_in=state.stick_in, tail_incidence_deg=np.degrees(fm.parts["i_t"]),
        rcs_moment_lbft=fm.parts["M_R"], rpm_pct=state.rpm_pct, thrust_cold_lbf=fm.parts["T1"],
        thrust_hot_lbf=fm.parts["T2"], moment_residual_lbft=residual, body_cg=cg, body_ac=ac, roots=r,
        modes=modes(r), form=form.name, state=state)


def in_form(points: list, d: AircraftData, form: str, exact=(), h_ft: float = 500.0) -> list:
    """The same transition's points with the closed form in another form.

    The trim does not depend on the form, so the points' flight conditions are
    kept and only the derivatives and roots are evaluated again.

    Parameters
    ----------
    points : list of TransitionPoint
        From :func:`accelerating` or :func:`nonaccelerating` with the same ``d``
        and ``h_ft``.
    d : AircraftData
    form : {"derived", "printed", "fortran"} or Form
    exact : sequence of str
        Errata taken in the derived form (:func:`pyanalysis.thesis.forms.section_iv_derivatives`).
    h_ft : float
        The altitude the points were trimmed at [ft].
    """
    form = resolve_form(form)
    rho = isa_density(h_ft)
    out = []
    for p in points:
        out.append(_point(p.point_id, p.t_s, p.state, p.gamma_deg, d, rho, p.moment_residual_lbft, form, exact))
    return out


def accelerating(d: AircraftData, theta_deg: float = 6.0, rpm_pct: float = 95.0, rate_dps: float = 3.5,
                 nozzle0_deg: float | None = None, dt: float = 1.0, h_ft: float = 500.0,
                 form: str = "derived") -> list[TransitionPoint]:
    """The accelerating transition of Appendix B.

    Parameters
    ----------
    d : AircraftData
        The aircraft (:func:`pyanalysis.model.aircraft_data`).
    theta_deg : float
        Constant attitude theta_0 [deg] (thesis 6).
    rpm_pct : float
        Constant engine speed [%] (thesis 95).
    rate_dps : float
        Nozzle retraction rate [deg/s] (thesis 3.5).
    nozzle0_deg : float, optional
        Starting nozzle angle [deg]; default the hover angle, thrust vertical:
        90 - theta_0 - theta_0T.
    dt : float
        Euler step [s]; the thesis's is 1 s.
    h_ft : float
        Altitude for the density [ft].
    form : {"derived", "printed", "fortran"} or Form
        The closed form's form at each point (:mod:`pyanalysis.thesis.forms`), resolved once.

    Returns
    -------
    list of TransitionPoint, from the hover to the nozzles at 0 deg.
    """
    form = resolve_form(form)
    if not rate_dps > 0:
        raise InputError(f"nozzle rate must be positive, got {rate_dps:g} deg/s")
    if not dt > 0:
        raise InputError(f"time step must be positive, got {dt:g} s")
    rho = isa_density(h_ft)
    noz = hover_nozzle_deg(theta_deg, d.prop("propulsion/pegasus/engine-offset-deg")) if nozzle0_deg is None \
        else nozzle0_deg
    m = d.mass_slug
    th = np.radians(theta_deg)
    u_x = w_z = 0.0  # Earth axes: forward, down [ft/s]
    t, out = 0.0, []
    stick = neutral_stick_in(d.root)
    while True:
        V = np.hypot(u_x, w_z)
        gamma = np.arctan2(-w_z, u_x) if V > 0 else 0.0
        alpha = th - gamma
        state = FlightState(u_fps=V * np.cos(alpha), w_fps=V * np.sin(alpha), theta_deg=theta_deg,
                            nozzle_deg=noz, stick_in=stick, rpm_pct=rpm_pct, flaps=1.0, downwash_schedule=0)
        stick, residual = moment_trim_stick(state, d, rho)
        state = replace(state, stick_in=stick)
        out.append(_point(len(out), t, state, np.degrees(gamma), d, rho, residual, form))
        if noz <= 0.0:
            return out
        fm = evaluate(state, d, rho)
        ax = (fm.X * np.cos(th) + fm.Z * np.sin(th)) / m
        az = (-fm.X * np.sin(th) + fm.Z * np.cos(th)) / m + G_FPS2
        u_x, w_z = u_x + ax * dt, w_z + az * dt
        noz = max(0.0, noz - rate_dps * dt)
        t += dt


def nonaccelerating(d: AircraftData, alpha_deg: float = 6.0, dV_fps: float = 10.0, h_ft: float = 500.0,
                    V_max_fps: float = 600.0, form: str = "derived") -> list[TransitionPoint]:
    """The nonaccelerating transition of Appendix C: level flight at constant alpha.

    Parameters
    ----------
    d : AircraftData
        The aircraft (:func:`pyanalysis.model.aircraft_data`).
    alpha_deg : float
        Angle of attack [deg], also the attitude in level flight (thesis 6).
    dV_fps : float
        Speed step [ft/s] (thesis 10).
    h_ft : float
        Altitude for the density [ft].
    V_max_fps : float
        Give up above this speed if the nozzles have not reached 0 deg.
    form : {"derived", "printed", "fortran"} or Form
        The closed form's form at each point (:mod:`pyanalysis.thesis.forms`), resolved once.

    Returns
    -------
    list of TransitionPoint from V = 0 until the trimmed nozzle angle reaches 0 deg.
    """
    if not dV_fps > 0:
        raise InputError(f"speed step must be positive, got {dV_fps:g} ft/s")
    form = resolve_form(form)
    from scipy import optimize

    rho = isa_density(h_ft)
    a = np.radians(alpha_deg)
    W = d.mass_slug * G_FPS2
    lim = [rpm_range_pct(d.root), nozzle_range_deg(d.root), stick_range_in(d.root)]
    x = np.array([90.0, 90.0 - alpha_deg, neutral_stick_in(d.root)])
    out = []
    for V in np.arange(0.0, V_max_fps + dV_fps / 2, dV_fps):
        base = FlightState(u_fps=V * np.cos(a), w_fps=V * np.sin(a), theta_deg=alpha_deg, flaps=1.0,
                           downwash_schedule=1)

        def trial(x):
            return replace(base, rpm_pct=float(x[0]), nozzle_deg=float(x[1]), stick_in=float(x[2]))

        def f(x):
            fm = evaluate(trial(x), d, rho)
            fx = fm.X * np.cos(a) + fm.Z * np.sin(a)
            fz = -fm.X * np.sin(a) + fm.Z * np.cos(a) + W
            return [fx / W, fz / W, fm.M(d.x_cg_in, d.z_cg_in) / (W * d.c_bar_ft)]

        # The nozzles cannot go below 0 deg: solve with the angle free to go
        # negative (the force law is smooth there) and stop once it does.
        sol = optimize.root(f, x, method="hybr", options={"xtol": 1e-12})
        res = np.abs(f(sol.x))
        if not sol.success or res.max() > 1e-9:
            raise ModelError(f"nonaccelerating trim failed at V = {V:.0f} ft/s: residuals {res}")
        x = sol.x
        rpm, noz, stick = x
        if not (lim[0][0] <= rpm <= lim[0][1] and lim[2][0] <= stick <= lim[2][1]):
            raise ModelError(f"nonaccelerating trim at V = {V:.0f} ft/s needs RPM {rpm:.1f} % and "
                             f"stick {stick:.2f} in, outside their travel")
        state = trial(np.array([rpm, max(noz, 0.0), stick]))
        if noz <= 0.0:
            return out
        out.append(_point(len(out), 0.0, state, 0.0, d, rho, f(x)[2] * W * d.c_bar_ft, form))
    raise ModelError(f"the nozzles did not reach 0 deg by {V_max_fps:g} ft/s")


def end_warning(points: list, d: AircraftData, h_ft: float = 500.0) -> str | None:
    """The warning for a transition of the ports that ends with its airfoils stalled (App. B:
    outside the linear lift range they give no lift), so that it never reaches wing-borne
    flight, or None.

    Parameters
    ----------
    points : list of TransitionPoint
        From :func:`accelerating` or :func:`nonaccelerating`.
    d : AircraftData
    h_ft : float
        The altitude they were computed at [ft].
    """
    if not points:
        return None
    end = points[-1]
    if evaluate(end.state, d, isa_density(h_ft)).parts["flying"]:
        return None
    return (f"the transition ends stalled: nozzles at {end.nozzle_deg:.0f} deg at {end.V_kts:.1f} kt with alpha "
            f"{end.alpha_deg:.1f} deg, outside the airfoils' linear range (App. B): it never reaches wing-borne "
            "flight (a slower nozzle rate flies it)")

