"""The hover flown through disturbances in JSBSim: a released bank and a crosswind, with and
without the lateral hold (the lateral section of docs/validation.md reports them)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..model import FlightState, apply_state
from ..units import KTS_TO_FPS
from .trim import trim

__all__ = ["hover_disturbances"]


def hover_disturbances(fdm) -> dict:
    """Fly the hover's three disturbance cases (30 s each, 500 ft, attitude held at 6 deg).

    A 5 deg bank released with the lateral hold; a 20 kt crosswind from the east with the
    lateral hold; the same crosswind without it.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded P.1127; its wind is set back to calm after each flight.

    Returns
    -------
    dict
        ``settle_0.5``, ``settle_0.25``: the last time [s] the bank is at least 0.5 or 0.25 deg
        (0 if never); ``xwind_phi``, ``xwind_psi``: the largest |bank| and |heading change|
        [deg] in the crosswind; ``xwind_climb``: the height change [ft] over its 30 s;
        ``free_t20``: when the bank first passes 20 deg without the lateral hold [s] (NaN if
        never).
    """
    h = trim(fdm, FlightState(h_ft=500.0, theta_deg=6.0, nozzle_deg=84.0, rpm_pct=92.0, stick_in=-1.4))

    def fly(state, wind_fps=0.0, seconds=30.0):
        apply_state(fdm, state)
        fdm["atmosphere/wind-east-fps"] = wind_fps
        rows = []
        while fdm["simulation/sim-time-sec"] < seconds:
            fdm.run()
            rows.append((fdm["simulation/sim-time-sec"], fdm["attitude/phi-deg"],
                         (fdm["attitude/psi-deg"] + 180.0) % 360.0 - 180.0, fdm["position/h-sl-ft"]))
        fdm["atmosphere/wind-east-fps"] = 0.0
        return np.array(rows)

    held = dict(attitude_hold=True, theta_ref_deg=6.0, lateral_hold=True)
    bank = fly(replace(h.state, phi_deg=5.0, **held))
    out = {}
    for thr in (0.5, 0.25):
        above = np.where(np.abs(bank[:, 1]) >= thr)[0]
        out[f"settle_{thr}"] = bank[above[-1], 0] if len(above) else 0.0
    xw = fly(replace(h.state, **held), 20.0 * KTS_TO_FPS)
    out["xwind_phi"] = np.nanmax(np.abs(xw[:, 1]))
    out["xwind_psi"] = np.nanmax(np.abs(xw[:, 2]))
    out["xwind_climb"] = xw[-1, 3] - 500.0
    free = fly(replace(h.state, attitude_hold=True, theta_ref_deg=6.0), 20.0 * KTS_TO_FPS)
    gone = np.where(~(np.abs(free[:, 1]) < 20.0))[0]
    out["free_t20"] = free[gone[0], 0] if len(gone) else np.nan
    return out
