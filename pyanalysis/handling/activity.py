"""What a controller does in a flown transition: the attitude excursion it allows and the stick
activity it takes (the comparison of the attitude hold and the pitch SAS, docs/handling-qualities.md).
"""

from __future__ import annotations

import numpy as np

__all__ = ["ACTIVITY_WINDOW_S", "flight_metrics"]


ACTIVITY_WINDOW_S = 2.0
"""The moving mean taken out of the stick rate for the control activity [s]: the trim's
drift through the transition changes over 5-10 s (the nozzles move 3.5 deg/s)."""


def flight_metrics(transition, theta_ref_deg: float = 6.0) -> dict:
    """Attitude excursion and stick activity of a flown transition.

    Parameters
    ----------
    transition : pyanalysis.fdm.transition_flights.Transition
        Flown (its timeseries every 0.1 s).
    theta_ref_deg : float
        The held attitude [deg].

    Returns
    -------
    dict
        ``theta_err_min_deg``, ``theta_err_max_deg`` (attitude less the held one),
        ``stick_rate_rms_in_s`` (RMS of d stick/dt [in/s] after the first sample: the
        script's start event sets the pilot's stick at t = 0), ``control_activity_rms_in_s``
        (the same less its :data:`ACTIVITY_WINDOW_S` moving mean: what the controller adds
        to the trim's own drift, which any controller holding the attitude must follow),
        ``V_end_kts``.
    """
    ts = transition.timeseries
    t, stick, theta = (ts[c].to_numpy(dtype=float) for c in ("t_s", "stick_in", "theta_deg"))
    ref = theta_ref_deg
    later = t > t[1] - 1e-9
    rate = np.gradient(stick[later], t[later])
    n = max(1, int(round(ACTIVITY_WINDOW_S / np.median(np.diff(t[later])))))
    trend = np.convolve(rate, np.ones(n) / n, mode="same")
    return {"theta_err_min_deg": float(np.min(theta - ref)), "theta_err_max_deg": float(np.max(theta - ref)),
            "stick_rate_rms_in_s": float(np.sqrt(np.mean(rate**2))),
            "control_activity_rms_in_s": float(np.sqrt(np.mean((rate - trend) ** 2))),
            "V_end_kts": float(ts.V_kts.iloc[-1])}
