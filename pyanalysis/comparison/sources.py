"""The comparison of sources at the FDM's points: above both pipelines.

The FDM pipeline (:mod:`pyanalysis.fdm`) flies, trims and linearizes JSBSim; the thesis's
pipeline (:mod:`pyanalysis.thesis`) evaluates its closed form. Neither imports the other:
this module asks the FDM for its points with the thesis's closed form evaluated at the
same states (``source = closed_form``, derived form: what the FDM computes, so the two can
be compared) and at Table I's speeds, where Hawker Siddeley's derivatives are given.
Callers that need the FDM alone (the studies) use :mod:`pyanalysis.fdm` directly.
"""

from __future__ import annotations

from ..fdm import transition_flights
from ..thesis.closed_form import control_derivatives, derivatives_from_model
from ..thesis.forces import evaluate
from ..thesis.hawker_siddeley import table1_speeds_kts

__all__ = ["closed_form_source", "SOURCES", "fly_accelerating", "fly_steady"]


def closed_form_source(state, d, rho: float, refs: dict) -> tuple:
    """The thesis's closed form (derived form) at a state, as a source of the FDM's points.

    Parameters
    ----------
    state : FlightState
        The point.
    d : AircraftData
        The aircraft's data.
    rho : float
        Air density [slug/ft^3] at the point (JSBSim's).
    refs : dict
        axes -> moment reference (x_in, z_in).

    Returns
    -------
    derivs : dict
        axes -> :class:`~pyanalysis.derivatives.Derivatives`.
    controls : ControlDerivatives
        The B matrix of the Section IV force model (body axes, CG).
    """
    fm = evaluate(state, d, rho)
    derivs = {axes: derivatives_from_model(fm, d, x, z) for axes, (x, z) in refs.items()}
    return derivs, control_derivatives(state, d, rho)


SOURCES = {"closed_form": closed_form_source}
"""The sources the comparison adds at every point of the FDM's transitions."""


def fly_accelerating(**kwargs):
    """:func:`pyanalysis.fdm.transition_flights.fly_accelerating` with the thesis's closed form at
    every point and Table I's speeds sampled too.

    Parameters
    ----------
    **kwargs
        As :func:`pyanalysis.fdm.transition_flights.fly_accelerating` (not ``sources``, ``also_at_kts``).
    """
    return transition_flights.fly_accelerating(sources=SOURCES, also_at_kts=table1_speeds_kts(), **kwargs)


def fly_steady(**kwargs):
    """:func:`pyanalysis.fdm.transition_flights.fly_steady` with the thesis's closed form at every point.

    Parameters
    ----------
    **kwargs
        As :func:`pyanalysis.fdm.transition_flights.fly_steady` (not ``sources``).
    """
    return transition_flights.fly_steady(sources=SOURCES, **kwargs)
