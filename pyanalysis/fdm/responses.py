"""Responses of the nonlinear FDM to control steps and doublets, for checking the linear models.

A step response of the flown FDM about a trimmed state is taken as the
difference of two flights from the same initial condition: one with the input
stepped at t = 0, one without. The difference removes what the trim leaves
(its residual accelerations) and keeps what the step causes, the quantity a
linear model predicts. A doublet (:func:`doublet_response`) is taken the same
way, and :func:`linear_doublet_response` puts the same doublet through a linear
model, held over the FDM's frames as the FDM holds it.

Stick fixed, the bare airframe
------------------------------
The linear models (:mod:`pyanalysis.handling.statespace`) are the bare airframe:
the controls held, no hold and no augmentation. The flights here are the same
when the initial condition says so, and a transition's points do: their states
are taken with ``attitude_hold`` and ``lateral_hold`` False
(:func:`pyanalysis.fdm.transition_flights.fly_states`), and :func:`~pyanalysis.model.apply_state`
writes ``ap/attitude-hold-engage`` and ``ap/lateral-hold-engage`` from them (0:
the holds' stick and aileron outputs are multiplied by it, so zero); the SAS's
``sas/engage``, ``sas/lateral-engage`` and ``sas/vertical-engage`` are 0 as the
XML declares them unless ``state.extra`` sets them. The stick then stands at the
point's ``fcs/stick-pos-in``, what the attitude hold was holding it at, as a
pilot's hand would. A point of the accelerating transition is not an
equilibrium (it accelerates at about 15 to 23 ft/s^2 with the nozzles held): the
undisturbed flight goes on accelerating, and the difference is the response about
that flight, which the frozen-point linear model approximates.
"""

from __future__ import annotations

import numpy as np

from ..derivatives import CONTROLS
from ..errors import InputError
from ..model import FlightState, apply_state, throttle_norm

__all__ = ["INPUT_PROPERTIES", "LATERAL_INPUT_PROPERTIES", "DOUBLET_INPUTS", "DOUBLET_STATES", "step_response",
           "property_step_response", "JSBSIM_INPUT_DELAY_FRAMES", "doublet_input", "doublet_response",
           "linear_doublet_response"]

INPUT_PROPERTIES = {"stick_in": ("fcs/stick-cmd-in", float), "nozzle_deg": ("fcs/nozzle-cmd-deg", float),
                    "rpm_pct": ("fcs/throttle-cmd-norm", throttle_norm)}
"""The JSBSim property each control input of :data:`~pyanalysis.derivatives.CONTROLS` is
commanded through, and the map from the input's value to the property's (the engine
speed through the standard throttle)."""

LATERAL_INPUT_PROPERTIES = {"aileron_norm": ("fcs/aileron-cmd-norm", float),
                            "rudder_norm": ("fcs/rudder-cmd-norm", float)}
"""The JSBSim property each lateral input of :data:`~pyanalysis.fdm.lateral_linearize.LATERAL_CONTROLS`
is commanded through (JSBSim's standard pilot inputs), as :data:`INPUT_PROPERTIES`."""

DOUBLET_INPUTS = {"stick_in": "fcs/stick-pos-in", "aileron_norm": "fcs/lateral-stick-norm",
                  "rudder_norm": "fcs/pedal-norm"}
"""The inputs a doublet is flown on, and the FCS property that says what the FDM applied: the
ones the FCS passes on in the frame they are set (no actuator; the nozzles have a rate-limited
one and the engine its spool-up, which the linear models leave out)."""

JSBSIM_INPUT_DELAY_FRAMES = 1
"""Frames from setting an input to its first effect on JSBSim's state. Each of JSBSim's
frames integrates first, with the accelerations the last frame left, and then runs the FCS
and the forces (JSBSim's ``FGFDMExec.h``: the models run in the order of ``eModels``,
``ePropagate`` first, then ``eSystems``, ``ePropulsion``, ``eAerodynamics``): an input set
before frame k moves the state at the end of frame k + 1, one frame (1/120 s) after a
zero-order-hold model would. Left out, the delay costs a doublet of 0.5 s halves about 3 %
of its peak (``tests/test_fdm_doublet.py``)."""

_STATE = ("velocities/u-aero-fps", "velocities/w-aero-fps", "velocities/q-rad_sec", "attitude/theta-rad")

DOUBLET_STATES = {"u_fps": "velocities/u-aero-fps", "w_fps": "velocities/w-aero-fps",
                  "q_rad_sec": "velocities/q-rad_sec", "theta_rad": "attitude/theta-rad",
                  "v_fps": "velocities/v-aero-fps", "p_rad_sec": "velocities/p-rad_sec",
                  "r_rad_sec": "velocities/r-rad_sec", "phi_rad": "attitude/phi-rad"}
"""The states a doublet response records, named as the linear models' states
(:data:`~pyanalysis.handling.statespace.STATES` then
:data:`~pyanalysis.handling.statespace.LATERAL_STATES`: body axes, ft/s, rad/s, rad), and
the JSBSim property of each."""


def _fly(fdm, state: FlightState, prop: str | None, command, duration_s: float, states=_STATE,
         applied: str | None = None) -> tuple:
    """One flight from ``state``: ``prop`` set to ``command(k)`` before frame k; the states
    recorded at every frame, and ``applied`` (if given) after each frame."""
    # Twice: JSBSim's run_ic seeds the Adams-Bashforth integrators' past derivatives with
    # the accelerations it holds, those of the last state evaluated before (another flight's
    # end); the second run_ic seeds them with this state's own.
    apply_state(fdm, state)
    apply_state(fdm, state)
    t, x, a, k = [0.0], [[fdm[p] for p in states]], [], 0
    while fdm["simulation/sim-time-sec"] < duration_s - 1e-9:
        if prop is not None:
            fdm[prop] = command(k)
        fdm.run()
        k += 1
        if applied is not None:
            a.append(fdm[applied])
        t.append(fdm["simulation/sim-time-sec"])
        x.append([fdm[p] for p in states])
    return np.array(t), np.array(x), np.array(a)


def step_response(fdm, state: FlightState, input_name: str, amplitude: float,
                  duration_s: float = 2.0) -> tuple:
    """The FDM's open-loop response to a step of one input, about ``state``.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded P.1127; the attitude hold is off unless ``state`` engages it.
    state : FlightState
        The initial condition (a trimmed state, for a response about trim).
    input_name : str
        One of :data:`~pyanalysis.derivatives.CONTROLS`.
    amplitude : float
        Step size, in the input's unit (in, deg, %).
    duration_s : float
        Length of the flight [s].

    Returns
    -------
    t : numpy.ndarray
        Times [s], at the FDM's time step.
    x : numpy.ndarray
        (len(t), 4): perturbations of u, w [ft/s], q [rad/s], theta [rad], the
        stepped flight minus the unstepped one.
    """
    if input_name not in CONTROLS:
        raise InputError(f"unknown input {input_name!r}; known: {list(CONTROLS)}")
    prop, to_property = INPUT_PROPERTIES[input_name]
    return property_step_response(fdm, state, prop, to_property(getattr(state, input_name) + amplitude), duration_s)


def property_step_response(fdm, state: FlightState, prop: str, value: float, duration_s: float = 2.0) -> tuple:
    """As :func:`step_response`, for any JSBSim property set to ``value`` at t = 0 (an
    attitude command ``ap/theta-ref-deg``, say).

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
    state : FlightState
        The initial condition; its ``extra`` properties (a SAS engaged, say) hold in both flights.
    prop : str
        The property stepped.
    value : float
        Its value after the step.
    duration_s : float
        Length of the flight [s].

    Returns
    -------
    t, x : numpy.ndarray
        As :func:`step_response`.
    """
    if duration_s <= 0:
        raise InputError(f"duration must be positive, got {duration_s:g} s")
    t, base, _ = _fly(fdm, state, None, None, duration_s)
    _, stepped, _ = _fly(fdm, state, prop, lambda k: value, duration_s)
    apply_state(fdm, state)
    return t, stepped - base


def _frames(half_period_s: float, dt: float) -> int:
    n = int(round(half_period_s / dt))
    if n < 1:
        raise InputError(f"doublet half period {half_period_s:g} s is under one frame ({dt:.4g} s)")
    return n


def doublet_input(t, amplitude: float, half_period_s: float) -> np.ndarray:
    """A doublet sampled at the FDM's frames: ``+amplitude`` for the first half period,
    ``-amplitude`` for the second, 0 after.

    Parameters
    ----------
    t : array_like
        Times [s], uniform from 0 (the FDM's frames).
    amplitude : float
        The input's excursion, in its unit (in of stick, normalized aileron).
    half_period_s : float
        Length of each half [s], taken to the nearest frame.

    Returns
    -------
    numpy.ndarray
        u[k], the input held over frame k, [t_k, t_k+1): what the FDM applies when the
        input is set before each ``run()``.

    Notes
    -----
    Each half is a whole number n of frames, so the input's integral, the sum of u_k dt,
    is A n dt - A n dt = 0 (each half's sum cancels the other's exactly; one sum over both
    to round-off): a doublet leaves no net change of what it drives directly (the rate a
    pure control moment gives), only the motion between.

    Examples
    --------
    >>> doublet_input([0.0, 0.5, 1.0, 1.5, 2.0], 0.1, 1.0).tolist()
    [0.1, 0.1, -0.1, -0.1, 0.0]
    """
    t = np.asarray(t, dtype=float)
    if len(t) < 2:
        raise InputError("a doublet needs at least two times")
    n = _frames(half_period_s, t[1] - t[0])
    k = np.arange(len(t))
    return np.where(k < n, amplitude, np.where(k < 2 * n, -amplitude, 0.0)).astype(float)


def _doublet_checks(input_name: str, amplitude: float, half_period_s: float, duration_s: float) -> None:
    if input_name not in DOUBLET_INPUTS:
        raise InputError(f"no doublet on {input_name!r}; inputs: {list(DOUBLET_INPUTS)}")
    if not (np.isfinite(amplitude) and amplitude != 0.0):
        raise InputError(f"doublet amplitude must be finite and not zero, got {amplitude:g}")
    if not half_period_s > 0:
        raise InputError(f"doublet half period must be positive, got {half_period_s:g} s")
    if not duration_s >= 2.0 * half_period_s:
        raise InputError(f"duration {duration_s:g} s is shorter than the doublet ({2 * half_period_s:g} s)")


def doublet_response(fdm, state: FlightState, input_name: str, amplitude: float, half_period_s: float,
                     duration_s: float) -> tuple:
    """The FDM's open-loop response to a doublet of one input, about ``state``.

    The difference of two flights from ``state`` (module docstring): one with the doublet
    (:func:`doublet_input`) added to the state's input, set before each of JSBSim's frames,
    one without. Stick fixed and no augmentation unless ``state`` engages it (a transition
    point does not: the bare airframe of the linear models).

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded P.1127 (:func:`pyanalysis.model.load_fdm`); left at ``state``.
    state : FlightState
        The initial condition (a transition's point, a trim).
    input_name : str
        One of :data:`DOUBLET_INPUTS`: ``stick_in`` (through ``fcs/stick-cmd-in``, in,
        positive forward), ``aileron_norm`` (``fcs/aileron-cmd-norm``, -1 to 1, positive
        right roll), ``rudder_norm`` (``fcs/rudder-cmd-norm``).
    amplitude : float
        The doublet's excursion, in the input's unit [in or -]; positive: forward or right first.
    half_period_s : float
        Length of each half [s], taken to the nearest frame (1/120 s by default).
    duration_s : float
        Length of the flights [s], at least the doublet's 2 ``half_period_s``.

    Returns
    -------
    t : numpy.ndarray
        Times [s], at the FDM's frames, from 0.
    u : numpy.ndarray
        (len(t),): the input the FDM applied over [t_k, t_k+1), read back from its FCS
        (``fcs/stick-pos-in``, ``fcs/lateral-stick-norm``, ``fcs/pedal-norm``), less the
        undisturbed flight's; the last value, after the record, as :func:`doublet_input`.
    x : numpy.ndarray
        (len(t), 8): perturbations of :data:`DOUBLET_STATES` (u, w [ft/s], q [rad/s],
        theta [rad], v [ft/s], p, r [rad/s], phi [rad]), the doublet's flight minus the
        undisturbed one.

    Raises
    ------
    pyanalysis.errors.InputError
        For an input without a doublet, a zero or non-finite amplitude, a half period
        under a frame, or a duration shorter than the doublet.
    """
    _doublet_checks(input_name, amplitude, half_period_s, duration_s)
    prop, to_property = {**INPUT_PROPERTIES, **LATERAL_INPUT_PROPERTIES}[input_name]
    trim = getattr(state, input_name)
    n = _frames(half_period_s, fdm.get_delta_t())

    def command(k):
        return to_property(trim + (amplitude if k < n else -amplitude if k < 2 * n else 0.0))

    states, applied = tuple(DOUBLET_STATES.values()), DOUBLET_INPUTS[input_name]
    t, base, a0 = _fly(fdm, state, None, None, duration_s, states, applied)
    _, flown, a1 = _fly(fdm, state, prop, command, duration_s, states, applied)
    apply_state(fdm, state)
    u = np.append(a1 - a0, doublet_input(t, amplitude, half_period_s)[-1])
    return t, u, flown - base


def linear_doublet_response(sys, input_name: str, amplitude: float, half_period_s: float, t,
                            delay_frames: int = JSBSIM_INPUT_DELAY_FRAMES) -> tuple:
    """The same doublet through a linear model: :func:`doublet_input` held over each frame,
    and reaching the state when JSBSim's does.

    The model is sampled with a zero-order hold at the frames' interval
    (``control.sample_system``), which is exact for an input held over each frame, as the
    FDM holds it, and given the input ``delay_frames`` late, as JSBSim feels it
    (:data:`JSBSIM_INPUT_DELAY_FRAMES`): what is left between this and
    :func:`doublet_response` is the linear model's, not the simulation's.

    Parameters
    ----------
    sys : control.StateSpace
        A continuous linear model with ``input_name`` among its inputs (states and outputs
        as the perturbations of :mod:`pyanalysis.handling.statespace`'s models).
    input_name : str
        The input driven.
    amplitude : float
        The doublet's excursion, in the input's unit.
    half_period_s : float
        Length of each half [s], to the nearest frame.
    t : array_like
        Times [s], uniform from 0 (the FDM's, from :func:`doublet_response`).
    delay_frames : int
        Frames between setting the input and its first effect on the state (0 for a
        continuous model's own response).

    Returns
    -------
    u : numpy.ndarray
        (len(t),): the input as set, :func:`doublet_input` (the model is driven by it
        ``delay_frames`` later).
    y : numpy.ndarray
        (len(t), number of outputs): the outputs' response from rest, in the outputs' units.
    """
    import control

    t = np.asarray(t, dtype=float)
    names = list(sys.input_labels)
    if input_name not in names:
        raise InputError(f"the model has no input {input_name!r}; inputs: {names}")
    if not (isinstance(delay_frames, (int, np.integer)) and 0 <= delay_frames < len(t)):
        raise InputError(f"delay must be a whole number of frames within the record, got {delay_frames!r}")
    u = doublet_input(t, amplitude, half_period_s)
    felt = np.concatenate([np.zeros(delay_frames), u[:len(u) - delay_frames]])
    dt = t[1] - t[0]
    j = names.index(input_name)
    sysd = control.sample_system(control.ss(sys.A, sys.B[:, [j]], sys.C, sys.D[:, [j]]), dt, method="zoh")
    r = control.forced_response(sysd, T=np.arange(len(t)) * dt, U=felt)
    return u, np.atleast_2d(np.asarray(r.outputs, dtype=float)).reshape(sys.noutputs, -1).T
