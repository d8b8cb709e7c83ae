"""Trim of the P.1127 in the JSBSim FDM, from hover to wing-borne flight.

JSBSim's own trim pairs wdot with alpha and cannot use the nozzle angle, so it
cannot trim a hover or a jet-borne point (``../shared/notes/jsbsim.md``). This
trim works on JSBSim's own force and moment evaluation instead: for a given
airspeed, flight-path angle and attitude (or angle of attack) it solves for the
chosen controls so that the body accelerations udot, wdot and qdot vanish
(:func:`trim`). :func:`level_trim` is the level-flight trim at a held nozzle
angle that the FGLinearization cross-check and the lateral checks start from:
it solves for the angle of attack (a state, with theta = alpha) besides RPM and
stick, from several starts, and refuses a stalled wing, which :func:`trim`
(controls only, one start) does not.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ..errors import InputError, TrimError
from ..model import FlightState, apply_state, control_travel, root_of
from ..units import KTS_TO_FPS

__all__ = ["TrimError", "TrimResult", "control_limits", "trim", "level_trim", "trim_residuals", "state_at",
           "RESIDUALS", "RESIDUAL_UNITS", "FLYING"]


def control_limits(root=None) -> dict:
    """Travel of each trim control, read from systems/P1127-fcs.xml: ``rpm_pct`` [%],
    ``nozzle_deg`` [deg], ``stick_in`` [in] -> (min, max). The stick ends are where
    Fig. 10's gearing reaches the stabilator's +12 and -10 deg.

    Parameters
    ----------
    root : path, optional
        The JSBSim root (:func:`pyanalysis.model.root_of` a loaded FDM); default the package's.
    """
    travel = control_travel(root)
    return {k: travel[k] for k in ("rpm_pct", "nozzle_deg", "stick_in")}

RESIDUALS = ("accelerations/udot-ft_sec2", "accelerations/wdot-ft_sec2", "accelerations/qdot-rad_sec2")
RESIDUAL_UNITS = ("ft/s^2", "ft/s^2", "rad/s^2")


@dataclass
class TrimResult:
    """A trimmed state with its residuals (udot, wdot [ft/s^2], qdot [rad/s^2])."""

    state: FlightState
    residuals: np.ndarray
    controls: dict


def state_at(V_fps: float, gamma_deg: float, theta_deg: float, **kw) -> FlightState:
    """The state at an airspeed, flight-path angle and attitude: alpha = theta - gamma
    (wings level, no wind).

    Parameters
    ----------
    V_fps : float
        True airspeed [ft/s].
    gamma_deg, theta_deg : float
        Flight-path angle and pitch attitude [deg].
    **kw
        Further :class:`FlightState` fields (controls, altitude, ...).
    """
    a = np.radians(theta_deg - gamma_deg)
    return FlightState(u_fps=V_fps * np.cos(a), w_fps=V_fps * np.sin(a), theta_deg=theta_deg, **kw)


FLYING = "aero/airfoils-flying"
"""1 where alpha is in the linear lift range, 0 where the airfoils are stalled."""


def trim_residuals(fdm, state: FlightState) -> np.ndarray:
    """JSBSim's accelerations at ``state``: udot, wdot [ft/s^2], qdot [rad/s^2].

    The state is applied (:func:`pyanalysis.model.apply_state`) and the FDM is
    left there.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
    state : FlightState
    """
    apply_state(fdm, state)
    return np.array([fdm[name] for name in RESIDUALS])


def trim(fdm, state: FlightState, free=("rpm_pct", "nozzle_deg", "stick_in"),
         targets=RESIDUALS, tol: float = 1e-6) -> TrimResult:
    """Solve for the ``free`` controls so that the ``targets`` accelerations vanish.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded P.1127 (:func:`pyanalysis.model.load_fdm`).
    state : FlightState
        The flight condition; its values of the free controls are the first guess.
    free : sequence of str
        Controls to solve for, any of ``rpm_pct``, ``nozzle_deg``, ``stick_in``.
    targets : sequence of str
        Acceleration properties to null, as many as ``free``.
    tol : float
        Largest accepted |residual| [ft/s^2 or rad/s^2].

    Returns
    -------
    TrimResult

    Raises
    ------
    TrimError
        If the solver does not bring every residual below ``tol`` within the
        controls' travel; the message gives the residuals and the limits hit.
    """
    free, targets = tuple(free), tuple(targets)
    if len(free) != len(targets):
        raise InputError(f"{len(free)} free controls for {len(targets)} residuals")
    limits = control_limits(root_of(fdm))
    unknown = [c for c in free if c not in limits]
    if unknown:
        raise InputError(f"cannot trim with {unknown}: choose from {sorted(limits)}")
    lo = np.array([limits[c][0] for c in free])
    hi = np.array([limits[c][1] for c in free])
    idx = [RESIDUALS.index(t) for t in targets]

    def trial(x):
        return replace(state, **{c: float(v) for c, v in zip(free, np.clip(x, lo, hi))})

    def f(x):
        r = trim_residuals(fdm, trial(x))[idx]
        # Outside the travel the residual grows with the overshoot, so the
        # solver is pushed back inside instead of wandering on a flat clip.
        over = x - np.clip(x, lo, hi)
        return r + over * 10.0

    x0 = np.array([getattr(state, c) for c in free], dtype=float)
    from scipy.optimize import root  # imported here: scipy.optimize costs 0.3 s at import

    sol = root(f, x0, method="hybr", options={"xtol": 1e-12})
    x = np.clip(sol.x, lo, hi)
    final = trial(x)
    r = trim_residuals(fdm, final)
    hit = [f"{c} at {'min' if v <= l else 'max'} {v:g}" for c, v, l, h in zip(free, x, lo, hi) if v <= l or v >= h]
    if np.max(np.abs(r[idx])) > tol:
        res = ", ".join(f"{n.split('/')[-1]} = {v:.3g} {u}" for n, v, u in zip(RESIDUALS, r, RESIDUAL_UNITS))
        limits = f"; limits hit: {', '.join(hit)}" if hit else ""
        raise TrimError(f"trim did not converge at V = {state.V_fps / KTS_TO_FPS:.1f} kt: {res}{limits}",
                        residuals={n.split('/')[-1]: float(v) for n, v in zip(RESIDUALS, r)},
                        limits_hit={c: "min" if v <= l else "max" for c, v, l, h in zip(free, x, lo, hi)
                                    if v <= l or v >= h})
    return TrimResult(state=final, residuals=r, controls={c: float(v) for c, v in zip(free, x)})


def _level_state(V_kts, x, nozzle_deg, h_ft, flaps):
    alpha_deg, rpm_pct, stick_in = (float(v) for v in x)
    return FlightState.from_airspeed(V_kts, alpha_deg, theta_deg=alpha_deg, h_ft=h_ft, nozzle_deg=nozzle_deg,
                                     rpm_pct=rpm_pct, stick_in=stick_in, flaps=flaps)


_STARTS = [(a, n, s) for a in (6.0, 2.0, 10.0) for n in (70.0, 90.0, 55.0) for s in (-4.0, 0.0)]


def level_trim(fdm, V_kts: float, nozzle_deg: float = 0.0, h_ft: float = 500.0, *, flaps: float = 1.0,
               tol: float = 1e-6, require_flying: bool = True) -> FlightState:
    """Trim the P.1127 in level flight (gamma = 0) at ``V_kts``.

    Solves ``udot = wdot = qdot = 0`` (JSBSim's own accelerations) for
    (alpha [deg], rpm_pct [%], stick_in [in]) with ``theta = alpha``, at fixed
    nozzle angle, flaps and altitude, by ``scipy.optimize.root`` (hybr) from a
    few starting points; the first solution that satisfies every check is
    returned.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded P.1127 (:func:`pyanalysis.model.load_fdm`).
    V_kts : float
        True airspeed [kt] (no wind).
    nozzle_deg : float
        Nozzle angle delta_j [deg], held.
    h_ft : float
        Altitude above sea level [ft].
    flaps : float
        0 flaps up, 1 flaps 50 deg.
    tol : float
        Largest accepted |residual| [ft/s^2 or rad/s^2], evaluated afresh on the
        returned state.
    require_flying : bool
        Accept only trims with the airfoils in their linear lift range
        (``aero/airfoils-flying`` = 1). Without it the solver also finds
        "trims" with the wing stalled (no lift, Appendix B) hanging on the
        thrust at 40-80 deg angle of attack: not wing-borne flight.

    Returns
    -------
    FlightState
        The trimmed state; ``theta_deg`` = alpha, ``q_rad_sec`` = 0. The FDM is
        left at it.

    Raises
    ------
    pyanalysis.errors.TrimError
        If no start gives residuals below ``tol`` with rpm within 50-100 %,
        stick within its travel (:func:`control_limits`) and, if required, the
        airfoils flying. The message gives the best attempt's residuals and
        the checks it failed.
    """
    limits = control_limits(root_of(fdm))
    checks = {"rpm_pct": limits["rpm_pct"], "stick_in": limits["stick_in"]}

    def f(x):
        return trim_residuals(fdm, _level_state(V_kts, x, nozzle_deg, h_ft, flaps))

    from scipy.optimize import root  # imported here: scipy.optimize costs 0.3 s at import

    best = None
    for x0 in _STARTS:
        sol = root(f, np.array(x0), method="hybr", options={"xtol": 1e-12})
        if not np.all(np.isfinite(sol.x)):
            continue
        state = _level_state(V_kts, sol.x, nozzle_deg, h_ft, flaps)
        trim_residuals(fdm, state)          # evaluate twice: the result must not
        r = trim_residuals(fdm, state)      # depend on the state evaluated before
        failed = [f"{name} = {getattr(state, name):.4g} outside {lo:g}..{hi:g}"
                  for name, (lo, hi) in checks.items() if not lo <= getattr(state, name) <= hi]
        if require_flying and fdm[FLYING] != 1.0:
            failed.append(f"airfoils stalled at alpha = {sol.x[0]:.3g} deg")
        rmax = float(np.max(np.abs(r)))
        if rmax > tol:
            failed.append(f"max |residual| {rmax:.3g} > {tol:g}")
        if not failed:
            return state
        if best is None or (len(failed), rmax) < (len(best[2]), best[1]):
            best = (state, rmax, failed, r)
    if best is None:
        raise TrimError(f"level trim at {V_kts:g} kt, nozzle {nozzle_deg:g} deg: the solver diverged from every start")
    state, _, failed, r = best
    res = ", ".join(f"{n.split('/')[-1]} = {v:.3g} {u}" for n, v, u in zip(RESIDUALS, r, RESIDUAL_UNITS))
    raise TrimError(f"no level trim at {V_kts:g} kt, nozzle {nozzle_deg:g} deg, flaps {flaps:g}: best attempt "
                    f"alpha = {state.alpha_rad * 180 / np.pi:.4g} deg, rpm = {state.rpm_pct:.4g} %, "
                    f"stick = {state.stick_in:.4g} in: {res}; {'; '.join(failed)}")
