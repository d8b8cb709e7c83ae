"""A pilot model in JSBSim on the standard inputs only: out to wing-borne flight and back to
a vertical landing, with the augmentation on.

The pilot moves what a FlightGear pilot moves: the throttle ``fcs/throttle-cmd-norm``, the
nozzle lever ``fcs/nozzle-cmd-deg`` (at the thesis's 3.5 deg/s), the flaps, and the
augmentation's switches (``sas/engage``, ``sas/lateral-engage``, ``sas/vertical-engage``);
the stick, lateral stick and pedals stay centred (the augmentation holds attitude, bank and
heading). The scripts' holds (``ap/*``) stay off. The flight (:func:`fly_out_and_back`):

1. ``hover``: 10 s hands off at 500 ft, the throttle at the vertical-speed command's neutral;
2. ``out``: full throttle, the nozzle lever aft at 3.5 deg/s, to :data:`OUT_KTS`;
3. ``cruise``: 10 s at that speed, the throttle closing the airspeed error;
4. ``back``: the nozzle lever to the braking stop at 3.5 deg/s while above
   :data:`BRAKING_ABOVE_KTS`, then to the hover stop; the throttle holds the height (on the
   engine speed until the vertical-speed command blends in, then at its neutral);
5. ``land``: once the airspeed is under 5 kt, the throttle commands a descent of a tenth of
   the height per second (2 to 15 ft/s) down to the gear; ``down``: idle on the gear, 10 s.
"""

from __future__ import annotations


import numpy as np

from ..model import FlightState, apply_state
from ..units import KTS_TO_FPS

__all__ = ["OUT_KTS", "BRAKING_ABOVE_KTS", "RATE_DPS", "PHASES", "fly_out_and_back"]

OUT_KTS = 200.0
"""The wing-borne speed the pilot flies out to [kt]."""

BRAKING_ABOVE_KTS = 60.0
"""Above this airspeed [kt] the pilot decelerates on the braking stop."""

RATE_DPS = 3.5
"""The nozzle lever's rate [deg/s] (the thesis's transition rate, Sec. III)."""

PHASES = ("hover", "out", "cruise", "back", "land", "down")

_NEUTRAL = 0.5          # the vertical-speed command's neutral (systems/P1127-vertical-sas.xml)


def _vs_lever(vs_fps: float, fdm) -> float:
    """The throttle that commands a vertical speed (the lever's table inverted)."""
    a = fdm["sas/vs-authority-fps"]
    return 0.45 + 0.45 * vs_fps / a if vs_fps < 0 else 0.55 + 0.45 * vs_fps / a


def fly_out_and_back(fdm, *, crosswind_kts: float = 5.0, turbulence: int = 1, h_ft: float = 500.0,
                     every_s: float = 0.1, max_s: float = 900.0) -> dict:
    """Fly the out-and-back flight; return its time history.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded P.1127 (:func:`pyanalysis.load_fdm`).
    crosswind_kts : float
        Wind from the right of the initial heading (north), steady [kt].
    turbulence : int
        JSBSim's MIL-F-8785C turbulence severity (``atmosphere/turbulence/milspec/severity``:
        1 light, 3 moderate, 6 severe; 0 none), at the crosswind's speed.
    h_ft : float
        The hover's height [ft].
    every_s : float
        Sampling interval of the record [s].
    max_s : float
        Bound on the flight's length [s] (simulated).

    Returns
    -------
    dict
        ``t`` [s], ``phase`` (index into :data:`PHASES`), ``h_agl_ft``, ``theta_deg``,
        ``phi_deg``, ``psi_deg``, ``V_kts``, ``nozzle_deg``, ``rpm_pct``, ``hdot_fps``,
        ``gear_lbf`` (the gear's load, up positive), arrays; and ``weight_lbf``,
        ``intake_force_lbf`` (the jet-induced intake force F_I at the end, down).
    """
    theta = 6.0
    apply_state(fdm, FlightState(h_ft=h_ft, theta_deg=theta, nozzle_deg=84.0, rpm_pct=92.0, stick_in=0.0, flaps=1.0))
    fdm["ap/theta-ref-deg"] = theta
    for k in ("sas/engage", "sas/lateral-engage", "sas/vertical-engage"):
        fdm[k] = 1.0
    fdm["fcs/throttle-cmd-norm"] = _NEUTRAL
    fdm["fcs/stick-cmd-in"] = 0.0
    fdm.run_ic()
    fdm["atmosphere/wind-east-fps"] = -crosswind_kts * KTS_TO_FPS
    if turbulence:
        fdm["atmosphere/turb-type"] = 3
        fdm["atmosphere/turbulence/milspec/windspeed_at_20ft_AGL-fps"] = crosswind_kts * KTS_TO_FPS
        fdm["atmosphere/turbulence/milspec/severity"] = turbulence
    dt = fdm.get_delta_t()
    names = ("t", "phase", "h_agl_ft", "theta_deg", "phi_deg", "psi_deg", "V_kts", "nozzle_deg", "rpm_pct",
             "hdot_fps", "gear_lbf")
    rec = {k: [] for k in names}
    phase, t_phase, lever, h_hold = 0, 0.0, 84.0, None
    next_sample = 0.0
    W = fdm["inertia/weight-lbs"]
    while True:
        t = fdm["simulation/sim-time-sec"]
        V, h, hdot = fdm["velocities/vtrue-kts"], fdm["position/h-agl-ft"], fdm["velocities/h-dot-fps"]
        name = PHASES[phase]
        if name == "hover" and t >= 10.0:
            phase, t_phase = 1, t
        elif name == "out":
            fdm["fcs/throttle-cmd-norm"] = 1.0
            lever = max(0.0, lever - RATE_DPS * dt)
            if V >= OUT_KTS:
                phase, t_phase = 2, t
        elif name == "cruise":
            fdm["fcs/throttle-cmd-norm"] = float(np.clip(0.75 + 0.02 * (OUT_KTS - V), 0.0, 1.0))
            if t - t_phase >= 10.0:
                phase, t_phase, h_hold = 3, t, h
        elif name == "back":
            stop = 98.5 if V > BRAKING_ABOVE_KTS else 84.0
            lever = min(stop, lever + RATE_DPS * dt) if lever < stop else max(stop, lever - RATE_DPS * dt)
            w = fdm["sas/vertical-weight"]
            direct = float(np.clip(0.8 + 0.01 * (h_hold - h) - 0.02 * hdot, 0.0, 1.0))
            fdm["fcs/throttle-cmd-norm"] = (1.0 - w) * direct + w * _NEUTRAL
            if V < 5.0 and abs(lever - 84.0) < 1e-9:
                phase, t_phase = 4, t
        elif name == "land":
            fdm["fcs/throttle-cmd-norm"] = _vs_lever(-min(15.0, max(2.0, h / 10.0)), fdm)
            if fdm["forces/fbz-gear-lbs"] < -0.3 * W:
                phase, t_phase = 5, t
        elif name == "down":
            fdm["fcs/throttle-cmd-norm"] = 0.0
            if t - t_phase >= 10.0:
                break
        fdm["fcs/nozzle-cmd-deg"] = lever
        if t >= next_sample - 1e-9:
            next_sample += every_s
            for k, v in zip(names, (t, phase, h, fdm["attitude/theta-deg"], fdm["attitude/phi-deg"],
                                    fdm["attitude/psi-deg"], V, fdm["fcs/nozzle-pos-deg"],
                                    fdm["propulsion/pegasus/rpm-pct"], hdot, -fdm["forces/fbz-gear-lbs"])):
                rec[k].append(v)
        if t >= max_s:
            break
        fdm.run()
    out = {k: np.array(v) for k, v in rec.items()}
    out["weight_lbf"] = W
    out["intake_force_lbf"] = fdm["propulsion/pegasus/intake-force-lbf"]
    return out
