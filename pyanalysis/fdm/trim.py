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

from ..errors import InputError, TrimError
from ..model import FlightState, apply_state, control_travel, root_of
from ..units import KTS_TO_FPS

__all__ = ["TrimError", "TrimResult", "control_limits", "trim", "state_at", "RESIDUALS", "RESIDUAL_UNITS"]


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
        r = _residuals(fdm, trial(x))[idx]
        # Outside the travel the residual grows with the overshoot, so the
        # solver is pushed back inside instead of wandering on a flat clip.
        over = x - np.clip(x, lo, hi)
        return r + over * 10.0

    x0 = np.array([getattr(state, c) for c in free], dtype=float)
    from scipy.optimize import root  # imported here: scipy.optimize costs 0.3 s at import

    sol = root(f, x0, method="hybr", options={"xtol": 1e-12})
    x = np.clip(sol.x, lo, hi)
    final = trial(x)
    r = _residuals(fdm, final)
    hit = [f"{c} at {'min' if v <= l else 'max'} {v:g}" for c, v, l, h in zip(free, x, lo, hi) if v <= l or v >= h]
    if np.max(np.abs(r[idx])) > tol:
        res = ", ".join(f"{n.split('/')[-1]} = {v:.3g} {u}" for n, v, u in zip(RESIDUALS, r, RESIDUAL_UNITS))
        limits = f"; limits hit: {', '.join(hit)}" if hit else ""
        raise TrimError(f"trim did not converge at V = {state.V_fps / KTS_TO_FPS:.1f} kt: {res}{limits}",
                        residuals={n.split('/')[-1]: float(v) for n, v in zip(RESIDUALS, r)},
                        limits_hit={c: "min" if v <= l else "max" for c, v, l, h in zip(free, x, lo, hi)
                                    if v <= l or v >= h})
    return TrimResult(state=final, residuals=r, controls={c: float(v) for c, v in zip(free, x)})
