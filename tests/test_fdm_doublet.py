"""pyanalysis.fdm.responses' doublets: the input (its net integral zero, what JSBSim applied),
the linear model's doublet against closed-form solutions, and the linear models' doublets
against the nonlinear FDM flown about the same points, stick fixed and the holds off.

The tolerances of the comparisons with JSBSim were argued before they were run
(issue 27, item 4):

* Linearization error: central differences with steps of 1e-3 in, 1e-3 of aileron,
  1e-4 rad/s, 0.01 ft/s; their truncation error is of the step squared, below 1e-4 of any
  derivative, unless a step straddles a table breakpoint (2 % at worst, X_w at 180 kt,
  README), which none of the derivatives driving q and p here does.
* Simulation: the FDM holds the input over each 1/120 s frame and the linear model is
  sampled with the same zero-order hold, exact for such an input; JSBSim's integration
  (rectangular for the rates and attitudes, Adams-Bashforth for the velocities) errs by
  about omega dt = 3/120 of a perturbation's rate of change over a frame, below 0.1 % of
  the peak over 1.5 s. (First run, about the trims: the histories missed by 3 % where
  the peaks agreed to 0.5 %. JSBSim integrates before it runs the FCS and the forces in
  each frame, so an input acts one frame late, :data:`JSBSIM_INPUT_DELAY_FRAMES`; the
  linear model now gets it as late, and the test below pins the frame. The tolerances
  are as argued before the first run.)
* Nonlinearity at the amplitude: 0.1 in of stick stays within one segment of the
  tailplane's and the puffers' gearing at 120 and 200 kt (nearest breakpoint 0.2 in away,
  at 200 kt; checked below, and about the trims the doublet is made smaller where a
  breakpoint is nearer), so the input is linear; it moves the tail by 0.18 deg and alpha by a few
  tenths of a degree, within the airfoils' linear lift range, and 0.05 of aileron is
  linear in the stick (ailerons and puffers). Second-order terms (the drag polar, the
  angles' sines) are then of the order of those angles in rad: at most 1 %, allowed 2 %.
* The reference flight: the accelerating transition's points are not equilibria. With
  the nozzles held, the undisturbed flight keeps accelerating at dV/dt (22.7 ft/s^2 at
  120 kt, 22.2 at 200 kt), so the dynamic pressure a perturbation flies in grows as
  V(t)^2 while the linear model keeps the point's. If every control and damping power
  were aerodynamic (proportional to dynamic pressure: an upper bound, the puffers' are
  not), the response at time t would carry the average of V^2 over [0, t], about
  1 + (dV/dt) t / V times the point's: over a record of 1.5 s (the doublet and a half
  period after it) (dV/dt) 1.5 / V = 16.8 % at 120 kt and 9.9 % at 200 kt.

So JSBSim's and the linear model's responses over 1.5 s, their peaks and their whole
histories (against the peak), are to agree within (dV/dt) t_w / V + 2 %: 18.8 % at
120 kt, 11.9 % at 200 kt. About a trim, with no acceleration, within the 2 % of the
nonlinearity and 1 % for the rest: 3 %.
"""

import numpy as np
import pytest

from pyanalysis.errors import InputError
from pyanalysis.fdm.responses import (DOUBLET_STATES, doublet_input, doublet_response, linear_doublet_response)
from pyanalysis.model import apply_state
from pyanalysis.report.linear_models import linear_models

DT = 1.0 / 120.0


@pytest.mark.parametrize("half_period_s,dt", [(0.5, DT), (0.3, DT), (1.0, 0.01), (0.25, 1.0 / 60.0)],
                         ids=["0.5 s at 120 Hz", "0.3 s at 120 Hz", "1 s at 100 Hz", "0.25 s at 60 Hz"])
def test_doublet_input_integrates_to_zero(half_period_s, dt):
    """The doublet is +A for n = T/dt frames, -A for n, 0 after: its integral (sum u_k dt of
    an input held over each frame) is A n dt - A n dt = 0, exactly."""
    t = np.arange(int(round(3 * half_period_s / dt)) + 1) * dt
    u = doublet_input(t, 0.1, half_period_s)
    n = int(round(half_period_s / dt))
    assert np.all(u[:n] == 0.1) and np.all(u[n:2 * n] == -0.1) and np.all(u[2 * n:] == 0.0)
    # the same n values either way: the two halves' sums cancel exactly (summed each on its own)
    assert np.sum(u[u > 0]) * dt == -np.sum(u[u < 0]) * dt
    assert abs(np.sum(u) * dt) <= 1e-15


def test_linear_doublet_of_a_first_order_lag_is_its_closed_form():
    """x' = (k u - x) / tau driven by the doublet: x = kA (1 - e^(-t/tau)) for the first half,
    then x(T) e^(-(t-T)/tau) - kA (1 - e^(-(t-T)/tau)), then the decay from x(2T), the
    solution for a piecewise-constant input; the zero-order-hold sampling is exact, so to
    1e-12 of the peak."""
    import control
    k, tau, A, T = 2.0, 0.4, 0.1, 0.5
    sys = control.ss([[-1.0 / tau]], [[k / tau]], [[1.0]], [[0.0]], inputs=["stick_in"], outputs=["x"])
    t = np.arange(361) * DT
    u, y = linear_doublet_response(sys, "stick_in", A, T, t, delay_frames=0)
    x1 = k * A * (1.0 - np.exp(-T / tau))
    x2 = x1 * np.exp(-T / tau) - k * A * (1.0 - np.exp(-T / tau))
    expected = np.where(t <= T, k * A * (1.0 - np.exp(-t / tau)),
                        np.where(t <= 2 * T, x1 * np.exp(-(t - T) / tau) - k * A * (1.0 - np.exp(-(t - T) / tau)),
                                 x2 * np.exp(-(t - 2 * T) / tau)))
    assert np.max(np.abs(y[:, 0] - expected)) <= 1e-12 * np.max(np.abs(expected))
    assert np.array_equal(u, doublet_input(t, A, T))


def test_linear_doublet_of_an_integrator_comes_back_to_zero():
    """q' = M u (a pure pitch acceleration, the hover's stick): the doublet's q is the
    triangle M A t, M A (2T - t), and 0 after the doublet, since its net input is zero."""
    import control
    M, A, T = -0.25, 0.1, 0.5
    sys = control.ss([[0.0]], [[M]], [[1.0]], [[0.0]], inputs=["stick_in"], outputs=["q_rad_sec"])
    t = np.arange(241) * DT
    _, y = linear_doublet_response(sys, "stick_in", A, T, t, delay_frames=0)
    expected = M * A * np.where(t <= T, t, np.where(t <= 2 * T, 2 * T - t, 0.0))
    assert np.max(np.abs(y[:, 0] - expected)) <= 1e-12 * abs(M * A * T)


def test_the_linear_doublet_is_delayed_by_whole_frames():
    """The delay shifts the response by whole frames and changes nothing else."""
    import control
    sys = control.ss([[-2.5]], [[1.0]], [[1.0]], [[0.0]], inputs=["stick_in"], outputs=["x"])
    t = np.arange(181) * DT
    _, y0 = linear_doublet_response(sys, "stick_in", 0.1, 0.5, t, delay_frames=0)
    _, y1 = linear_doublet_response(sys, "stick_in", 0.1, 0.5, t)
    assert y1[0, 0] == 0.0 and np.array_equal(y1[1:, 0], y0[:-1, 0])


@pytest.mark.parametrize("name,output", [("stick_in", "q_rad_sec"), ("aileron_norm", "p_rad_sec")])
def test_jsbsim_feels_an_input_one_frame_after_it_is_set(fdm, accelerating, name, output):
    """JSBSim's order within a frame (integrate, then the FCS and the forces): the input set
    before the first frame leaves the state untouched at its end, and moves it at the end of
    the second (JSBSIM_INPUT_DELAY_FRAMES)."""
    from pyanalysis.fdm.responses import JSBSIM_INPUT_DELAY_FRAMES
    p = next(p for p in accelerating.points if p.target_kts == 120.0)
    _, _, x = doublet_response(fdm, p.state, name, 0.1, 0.5, 1.0)
    k = list(DOUBLET_STATES).index(output)
    assert JSBSIM_INPUT_DELAY_FRAMES == 1
    assert abs(x[1, k]) <= 1e-12 < abs(x[2, k]), x[:3, k]


@pytest.mark.parametrize("name,amplitude", [("stick_in", 0.1), ("aileron_norm", 0.05)])
def test_jsbsim_is_fed_the_doublet_stick_fixed(fdm, accelerating, name, amplitude):
    """What the FCS applied (fcs/stick-pos-in, fcs/lateral-stick-norm), less the undisturbed
    flight's, is the doublet to round-off, and integrates to zero: no hold or SAS moves
    the stick in one flight and not the other (the transition's points are taken with the
    holds off, and apply_state writes their engage switches)."""
    p = next(p for p in accelerating.points if p.target_kts == 120.0)
    assert not p.state.attitude_hold and not p.state.lateral_hold
    t, u, x = doublet_response(fdm, p.state, name, amplitude, 0.5, 1.5)
    assert np.allclose(np.diff(t), DT, rtol=0, atol=1e-9) and x.shape == (len(t), len(DOUBLET_STATES))
    assert np.max(np.abs(u - doublet_input(t, amplitude, 0.5))) <= 1e-9 * amplitude
    assert abs(np.sum(u[:-1]) * DT) <= 1e-9 * amplitude


def test_an_engaged_hold_would_show_in_what_jsbsim_applied(fdm, accelerating):
    """The check above can fail: with the attitude hold engaged the hold answers the doublet
    with the stick, and what the FCS applied is no longer the doublet."""
    from dataclasses import replace
    p = next(p for p in accelerating.points if p.target_kts == 120.0)
    t, u, _ = doublet_response(fdm, replace(p.state, attitude_hold=True, theta_ref_deg=p.state.theta_deg),
                               "stick_in", 0.1, 0.5, 1.5)
    assert np.max(np.abs(u - doublet_input(t, 0.1, 0.5))) > 0.01


@pytest.mark.parametrize("kwargs,match", [
    (dict(input_name="nozzle_deg"), "no doublet"), (dict(amplitude=0.0), "amplitude"),
    (dict(half_period_s=0.001), "under one frame"), (dict(duration_s=0.9), "shorter than the doublet"),
], ids=["nozzle", "zero amplitude", "half period under a frame", "too short"])
def test_bad_doublets_are_refused(fdm, kwargs, match):
    from pyanalysis.model import FlightState
    args = {**dict(input_name="stick_in", amplitude=0.1, half_period_s=0.5, duration_s=1.5), **kwargs}
    with pytest.raises(InputError, match=match):
        doublet_response(fdm, FlightState(), **args)


# Comparisons with JSBSim: (input, output, plane, amplitude), the doublet of 0.5 s each way
# recorded for 1.5 s (the module docstring's tolerances).
CHANNELS = [("stick_in", "q_rad_sec", "long", 0.1), ("aileron_norm", "p_rad_sec", "lat", 0.05)]
HALF_PERIOD_S, WINDOW_S = 0.5, 1.5
NONLINEARITY = 0.02


def _breakpoint_distance_in(stick_in):
    """How far [in] the stick stands from the nearest breakpoint of its gearing: the
    tailplane's (Fig. 10) and the pitch puffers' (Fig. 11), read from the XML."""
    from pyanalysis.model import xml_table
    x = np.concatenate([xml_table(name)[1] for name in ("fcs/tail-incidence-rad", "rcs/moment-ref-lbft")])
    return float(np.min(np.abs(x - stick_in)))


def _compare(fdm, points, i, channel, amplitude=None):
    """Peak and history errors of the linear model's doublet against JSBSim's, at points[i]."""
    import control
    name, output, plane, default = channel
    amplitude = default if amplitude is None else amplitude
    lm = linear_models(points)
    sys = control.ss(lm[f"{plane}_A"][i], lm[f"{plane}_B"][i], lm[f"{plane}_C"][i], lm[f"{plane}_D"][i],
                     states=list(lm[f"{plane}_states"]), inputs=list(lm[f"{plane}_inputs"]),
                     outputs=list(lm[f"{plane}_states"]))
    t, _, x = doublet_response(fdm, points[i].state, name, amplitude, HALF_PERIOD_S, WINDOW_S)
    _, y = linear_doublet_response(sys, name, amplitude, HALF_PERIOD_S, t)
    jsb, lin = x[:, list(DOUBLET_STATES).index(output)], y[:, list(sys.output_labels).index(output)]
    pj, pl = jsb[np.argmax(np.abs(jsb))], lin[np.argmax(np.abs(lin))]
    return {"peak_jsbsim": pj, "peak_linear": pl, "peak_error": abs(pj - pl) / abs(pl),
            "history_error": np.max(np.abs(jsb - lin)) / np.max(np.abs(jsb))}


def _airspeed_rate(fdm, state):
    """dV/dt [ft/s^2] of the undisturbed flight at ``state``: (u u' + w w') / V."""
    apply_state(fdm, state)
    return (state.u_fps * fdm["accelerations/udot-ft_sec2"] + state.w_fps * fdm["accelerations/wdot-ft_sec2"]) \
        / state.V_fps


@pytest.mark.parametrize("V_kts", [120.0, 200.0], ids=["V=120kt", "V=200kt"])
@pytest.mark.parametrize("channel", CHANNELS, ids=["q/stick", "p/aileron"])
def test_linear_doublet_follows_jsbsim_along_the_accelerating_transition(fdm, accelerating, V_kts, channel):
    """Within (dV/dt) t_w / V + 2 % (module docstring): the frozen-point linear model in an
    accelerating flight, stick fixed, the holds off."""
    points = accelerating.points
    i = next(i for i, p in enumerate(points) if p.target_kts == V_kts)
    assert _breakpoint_distance_in(points[i].state.stick_in) > channel[3]  # the argument's premise
    tol = _airspeed_rate(fdm, points[i].state) * WINDOW_S / points[i].state.V_fps + NONLINEARITY
    err = _compare(fdm, points, i, channel)
    assert err["peak_error"] <= tol and err["history_error"] <= tol, (V_kts, channel[:2], tol, err)


def test_linear_doublet_follows_jsbsim_about_trims(fdm, steady_coarse):
    """About the nonaccelerating transition's trims from 50 kt (59, 89, 118, 148 kt and its
    end): no acceleration, so within the nonlinearity's 2 % and 1 % for the rest (module
    docstring). The stick doublet stays within one segment of the gearing: at 148 kt the
    stick trims 0.08 in from a breakpoint, and the doublet there is 0.9 of that."""
    points = steady_coarse.points
    bad, n = {}, 0
    for i, p in enumerate(points):
        if p.V_kts < 50.0:
            continue
        for channel in CHANNELS:
            amplitude = channel[3]
            if channel[0] == "stick_in":
                amplitude = min(amplitude, 0.9 * _breakpoint_distance_in(p.state.stick_in))
            err = _compare(fdm, points, i, channel, amplitude)
            n += 1
            if max(err["peak_error"], err["history_error"]) > 0.03:
                bad[f"{p.V_kts:.0f} kt {channel[1]}"] = err
    assert n >= 10 and not bad, bad
