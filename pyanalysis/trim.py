"""Trim of the P.1127 in the JSBSim FDM, from hover to wing-borne flight.

JSBSim's own trim pairs wdot with alpha and cannot use the nozzle angle, so it
cannot trim a hover or a jet-borne point (``../shared/notes/jsbsim.md``). This
trim works on JSBSim's own force and moment evaluation instead: for a given
airspeed, flight-path angle and attitude (or angle of attack) it solves for the
chosen controls so that the body accelerations udot, wdot and qdot vanish.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from scipy.optimize import root

from .model import KTS_TO_FPS, NOZZLE_RANGE_DEG, RPM_RANGE_PCT, FlightState, ModelError, apply_state, stick_range_in

__all__ = ["TrimError", "TrimResult", "CONTROL_LIMITS", "trim", "state_at"]

CONTROL_LIMITS = {
    "rpm_pct": RPM_RANGE_PCT,
    "nozzle_deg": NOZZLE_RANGE_DEG,
    "stick_in": stick_range_in(),
}
"""Travel of each trim control, read from systems/P1127-fcs.xml. The stick ends
are where Fig. 10's gearing reaches the stabilator's +12 and -10 deg."""

RESIDUALS = ("accelerations/udot-ft_sec2", "accelerations/wdot-ft_sec2", "accelerations/qdot-rad_sec2")
RESIDUAL_UNITS = ("ft/s^2", "ft/s^2", "rad/s^2")


class TrimError(RuntimeError):
    """The trim did not converge; the message names the residuals and limits hit."""


@dataclass
class TrimResult:
    """A trimmed state with its residuals (udot, wdot [ft/s^2], qdot [rad/s^2])."""

    state: FlightState
    residuals: np.ndarray
    controls: dict


def state_at(V_fps: float, gamma_deg: float, theta_deg: float, **kw) -> FlightState:
    """The state at airspeed ``V_fps`` [ft/s], flight-path angle ``gamma_deg`` and
    attitude ``theta_deg`` [deg]: alpha = theta - gamma (wings level, no wind)."""
    a = np.radians(theta_deg - gamma_deg)
    return FlightState(u_fps=V_fps * np.cos(a), w_fps=V_fps * np.sin(a), theta_deg=theta_deg, **kw)


def _residuals(fdm, state):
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
        raise ModelError(f"{len(free)} free controls for {len(targets)} residuals")
    unknown = [c for c in free if c not in CONTROL_LIMITS]
    if unknown:
        raise ModelError(f"cannot trim with {unknown}: choose from {sorted(CONTROL_LIMITS)}")
    lo = np.array([CONTROL_LIMITS[c][0] for c in free])
    hi = np.array([CONTROL_LIMITS[c][1] for c in free])
    idx = [RESIDUALS.index(t) for t in targets]

    def trial(x):
        return replace(state, **{c: float(v) for c, v in zip(free, np.clip(x, lo, hi))})

    def f(x):
        r = _residuals(fdm, trial(x))[idx]
        # Outside the travel the residual grows with the overshoot, so the
        # solver is pushed back inside instead of wandering on a flat clip.
        over = x - np.clip(x, lo, hi)
        return r + over * 10.0

    x0 = np.array([getattr(state, c) for c in free], dtype=float)
    sol = root(f, x0, method="hybr", options={"xtol": 1e-12})
    x = np.clip(sol.x, lo, hi)
    final = trial(x)
    r = _residuals(fdm, final)
    hit = [f"{c} at {'min' if v <= l else 'max'} {v:g}" for c, v, l, h in zip(free, x, lo, hi) if v <= l or v >= h]
    if np.max(np.abs(r[idx])) > tol:
        res = ", ".join(f"{n.split('/')[-1]} = {v:.3g} {u}" for n, v, u in zip(RESIDUALS, r, RESIDUAL_UNITS))
        limits = f"; limits hit: {', '.join(hit)}" if hit else ""
        raise TrimError(f"trim did not converge at V = {state.V_fps / KTS_TO_FPS:.1f} kt: {res}{limits}")
    return TrimResult(state=final, residuals=r, controls={c: float(v) for c, v in zip(free, x)})
