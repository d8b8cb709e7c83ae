"""Where a flown transition leaves what its results can be read for, one line each.

A transition that departs (attitude lost, into the ground, a non-finite state) is an error
of the flight itself (:func:`pyanalysis.fdm.transition_flights.fly_states`). These are the milder
excursions a transition survives: faster than the model's data hold
(:func:`speed_warning`), the stick on a stop, an end with the nozzles aft and the airfoils
stalled (:func:`aft_end`): :func:`envelope_warnings` lists them for the tools to print.
"""

from __future__ import annotations

import numpy as np

from ..model import apply_state, control_travel, load_fdm, root_of

__all__ = ["MAXIMUM_SPEED_KTS", "speed_warning", "STICK_STOP_TOLERANCE_IN", "envelope_warnings", "aft_end"]


MAXIMUM_SPEED_KTS = 300.0
"""The fastest the model's data hold [kt]: Appendix A's data are incompressible (Mach 0.45
at 300 kt at sea level) and the thesis's transitions end near 240 kt. A slow nozzle rate
accelerates past it (1.5 deg/s ends near 350 kt): the tools say so (a warning), and the
studies ask no output beyond it."""


def speed_warning(top_kts: float) -> str | None:
    """The warning for a transition faster than :data:`MAXIMUM_SPEED_KTS`, or None.

    Parameters
    ----------
    top_kts : float
        The transition's highest airspeed [kt].
    """
    if top_kts > MAXIMUM_SPEED_KTS:
        return (f"the transition reached {top_kts:.0f} kt, beyond {MAXIMUM_SPEED_KTS:g} kt where the model's "
                "incompressible data end: results there are extrapolations")
    return None


STICK_STOP_TOLERANCE_IN = 1e-3
"""How close to an end of its travel [in] the stick counts as on its stop: the FCS clips
it there exactly, and the controllers' commands move by far more than this in 0.1 s."""


def envelope_warnings(tr, fdm=None) -> list:
    """What a flown transition did beyond what its results can be read for: one line each.

    The departures that end a flight (:func:`pyanalysis.fdm.transition_flights.fly_states`) are errors; these are the
    milder ones a transition survives, whose numbers a reader must not take at face
    value: faster than the data hold (:func:`speed_warning`); the stick on a stop (the
    pitch control ran out, so the attitude was not held); an end with the nozzles aft and
    the airfoils stalled (Appendix B: no wing lift), so the transition never reached
    wing-borne flight.

    Parameters
    ----------
    tr : Transition
        A flown accelerating transition.
    fdm : jsbsim.FGFDMExec, optional
        A loaded P.1127 of the transition's data set and root (default: one is loaded).
    """
    ts = tr.timeseries
    out = [w for w in (speed_warning(float(ts.V_kts.max())),) if w]
    fdm = fdm if fdm is not None else load_fdm(tr.root, dataset=tr.dataset)
    lo, hi = control_travel(root_of(fdm))["stick_in"]
    held = tr.theta_ref_deg if tr.theta_ref_deg is not None else float(ts.theta_deg.iloc[0])
    sample_s = float(np.median(np.diff(ts.t_s))) if len(ts) > 1 else 0.0
    for stop, name in ((hi, "forward"), (lo, "aft")):
        on = ts[np.abs(ts.stick_in - stop) < STICK_STOP_TOLERANCE_IN]
        if len(on):
            err = ts.theta_deg[ts.t_s >= on.t_s.iloc[0]] - held
            out.append(f"the stick reached its {name} stop ({stop:+g} in) at t = {on.t_s.iloc[0]:.1f} s, "
                       f"V = {on.V_kts.iloc[0]:.0f} kt, and was on it for about {len(on) * sample_s:.1f} s: the pitch "
                       f"control ran out (from then on the attitude was {err.min():+.1f} to {err.max():+.1f} deg from "
                       f"the held {held:.0f} deg), so the points after it are not of the transition asked for")
    end = aft_end(tr, fdm)
    if end is not None and not end[1]:
        alpha_max = np.degrees(fdm["aero/alpha-max-flaps50-rad"])
        out.append(f"the transition ends stalled: nozzles aft at {end[0].V_kts:.0f} kt with alpha "
                   f"{fdm['aero/alpha-deg']:.1f} deg, beyond the airfoils' {alpha_max:.1f} deg (App. B), climb angle "
                   f"{fdm['flight-path/gamma-deg']:.1f} deg: it never reaches wing-borne flight")
    return out


def aft_end(tr, fdm) -> "tuple | None":
    """The transition's last point if the nozzles are aft there, and whether its airfoils
    fly (Appendix B): a wing-borne end, or a stalled one; None if it ends otherwise.

    Parameters
    ----------
    tr : Transition
    fdm : jsbsim.FGFDMExec
        A loaded P.1127 of the transition's data set; left at the end state.
    """
    end = max(tr.points, key=lambda p: p.point_id) if tr.points else None
    if end is None or end.nozzle_deg > 0.05:
        return None
    apply_state(fdm, end.state)
    return end, fdm["aero/airfoils-flying"] > 0.5
