"""pyanalysis.fdm.responses: the FDM's step responses (the doublets' comparisons with the linear
models are in test_fdm_doublet.py), the doublet input's framing, and the bad inputs refused.

Expected values come from outside the module:

* A stick step in the hover moves only the pitch puffers (no airspeed: the tail incidence the
  stick also moves makes no lift). Their moment is Fig. 11's, as the Appendix B Fortran
  linearises it (thesis lines 2015 and 2039: zero at -1.4 in, -12,000 ft lbf at 1 in, so
  -5,000 ft lbf per in between), full at 95 % and the nozzles above 20 deg (lines 460, 638);
  the pitch acceleration is that moment over I_yy = m (0.36 L/2)^2 (docs/data-provenance.md's
  estimate, W = 13,000 lb, L = 509.92 in from thesis line 1589); the vertical acceleration is
  the tail puffer's upward force, the moment over its arm, over the mass.
* The definitions of the doublet (n = round(T/dt) frames each way) and of a zero-order hold.

Tolerance of the hover step, argued before the run: over t = 0.1-0.3 s after a 1.2 in step
the response is Newton's law for a constant moment, up to what the motion itself changes. The
pitch attitude moves by 0.5 qdot t^2 = 0.011 rad, which turns the weight's component along the
body axes by g sin(theta_0) dtheta = 0.04 ft/s^2 (7 % of dw/dt at 0.3 s, 0.7 % at 0.1 s) and
adds no moment; the vertical speed reached (0.2 ft/s) makes an intake momentum moment of m_a w
l_I = 11.5 x 0.2 x 10.1 = 23 ft lbf, 0.4 % of the 6,000 ft lbf step; there is no aerodynamic
damping at zero airspeed. So q's slope over 0.1-0.3 s is within 1 % of M/I_yy, and w's over
0.05-0.15 s within 1 % of F/m; 2 % is allowed, against the 3 % a 3 % change of I_yy, the
moment or the puffer station would make.

Run time: the flights take 0.1 s; run alone the file takes about 4 s, 3.5 s of it importing
python-control (scipy.signal) for linear_doublet_response, which the suite has imported already
(test_fdm_doublet.py, the handling tests) by the time it gets here.
"""

import math

import numpy as np
import pytest

from pyanalysis.errors import InputError
from pyanalysis.fdm.responses import (DOUBLET_STATES, INPUT_PROPERTIES, doublet_input, linear_doublet_response,
                                      property_step_response, step_response)
from pyanalysis.model import FlightState, load_fdm, throttle_norm

TOL = 0.02  # the module docstring's argument
G0 = 32.174
W_LB = 13000.0                        # provenance "weight W"
I_YY = W_LB / G0 * (0.36 * 509.92 / 24.0) ** 2   # provenance "I_yy" (k_y 0.36 L/2; thesis line 1589): 23,639
FIG11_SLOPE = -12000.0 / (1.0 - -1.4)  # thesis lines 2039, 2015: ft lbf per in of stick on -1.4..1 in
X_CG_IN, X_TAIL_PUFFER_IN = 61.75, 350.0  # provenance: the CG at 0.12 MAC; the tail puffer 16 in ahead of the body's end
HOVER = FlightState(theta_deg=6.0, nozzle_deg=84.0, rpm_pct=95.0, stick_in=-1.4)
STEP_IN = 1.2
DT = 1.0 / 120.0
iU, iW, iQ, iTH = 0, 1, 2, 3


@pytest.fixture(scope="module")
def hover_step():
    """The hover's response to a 1.2 in stick step, 0.35 s (two flights of 42 frames)."""
    return step_response(load_fdm(), HOVER, "stick_in", STEP_IN, duration_s=0.35)


def _slope(t, y, t0, t1):
    i0, i1 = int(round(t0 / DT)), int(round(t1 / DT))
    return (y[i1] - y[i0]) / (t[i1] - t[i0])


def test_a_hover_stick_step_pitches_at_moment_over_inertia(hover_step):
    """dq/dt over 0.1-0.3 s = Delta M / I_yy = -5,000 x 1.2 / 23,639 rad/s^2 (module docstring)."""
    t, x = hover_step
    want = FIG11_SLOPE * STEP_IN / I_YY
    got = _slope(t, x[:, iQ], 0.1, 0.3)
    assert got == pytest.approx(want, rel=TOL), f"dq/dt {got:.5g}, M/I_yy {want:.5g}"


def test_a_hover_stick_step_lifts_the_tail_by_the_puffer_force(hover_step):
    """dw/dt over 0.05-0.15 s = -F_R1 / m: the nose-down moment blows the tail puffer, whose
    force, |Delta M| over its arm (h_R1 - h), acts up (w is positive down)."""
    t, x = hover_step
    F = abs(FIG11_SLOPE * STEP_IN) / ((X_TAIL_PUFFER_IN - X_CG_IN) / 12.0)
    want = -F / (W_LB / G0)
    got = _slope(t, x[:, iW], 0.05, 0.15)
    assert got == pytest.approx(want, rel=TOL), f"dw/dt {got:.5g}, -F/m {want:.5g}"


def test_the_step_is_the_difference_of_two_flights(hover_step):
    """Nothing moves before the step acts: at t = 0 the two flights are the same state (all
    zero), and the pitch attitude is the integral of q (trapezoid over the frames, numpy), to
    within the integrators' first-order difference over 0.35 s (5 % of theta)."""
    t, x = hover_step
    assert np.all(x[0] == 0.0)
    theta = np.concatenate([[0.0], np.cumsum(0.5 * (x[1:, iQ] + x[:-1, iQ]) * np.diff(t))])
    assert x[-1, iTH] == pytest.approx(theta[-1], rel=0.05)


def test_a_response_does_not_depend_on_what_was_flown_before(hover_step):
    """The flights start from two apply_state calls (JSBSim's run_ic seeds its integrators from
    the last state evaluated): the same step on a model that has just flown a fast, nozzles-aft
    flight gives the same response to round-off (bookkeeping of the module against itself, on
    two histories; 1e-9 of the peak)."""
    fdm = load_fdm()
    property_step_response(fdm, FlightState(u_fps=350.0, theta_deg=0.0, nozzle_deg=0.0, stick_in=-3.0),
                           "fcs/stick-cmd-in", -2.0, duration_s=0.5)
    t, x = step_response(fdm, HOVER, "stick_in", STEP_IN, duration_s=0.35)
    assert np.max(np.abs(x - hover_step[1])) <= 1e-9 * np.max(np.abs(hover_step[1]))


def test_the_inputs_properties():
    """Bookkeeping: each control is commanded through JSBSim's pilot input, the engine speed
    through the standard throttle (throttle_norm, 50 + 50 x throttle in the FCS); each recorded
    state's property is JSBSim's body-axis one."""
    assert {k: v[0] for k, v in INPUT_PROPERTIES.items()} == {"stick_in": "fcs/stick-cmd-in",
                                                           "nozzle_deg": "fcs/nozzle-cmd-deg",
                                                           "rpm_pct": "fcs/throttle-cmd-norm"}
    assert INPUT_PROPERTIES["rpm_pct"][1](95.0) == throttle_norm(95.0) == pytest.approx(0.9)
    fdm = load_fdm()
    for name, prop in DOUBLET_STATES.items():
        assert math.isfinite(fdm[prop]), name


# --- The doublet's framing --------------------------------------------------------------------------

@pytest.mark.parametrize("half_period_s,dt,n", [(0.504, 0.01, 50), (0.506, 0.01, 51), (0.0125, DT, 2)],
                         ids=["rounds down", "rounds up", "1.5 frames: round half to even"])
def test_the_doublet_halves_are_whole_frames_to_the_nearest(half_period_s, dt, n):
    """Each half is n = round(T/dt) frames (Python's round: half to even, so 1.5 frames -> 2): +A
    over n frames, -A over n, 0 after."""
    t = np.arange(3 * n + 3) * dt
    u = doublet_input(t, 0.2, half_period_s)
    assert (np.sum(u == 0.2), np.sum(u == -0.2)) == (n, n)
    assert np.all(u[:n] == 0.2) and np.all(u[n:2 * n] == -0.2) and np.all(u[2 * n:] == 0.0)


def test_a_zero_order_hold_integrator_follows_the_running_sum():
    """linear_doublet_response of x' = u (an integrator) without delay: x_k = dt sum_{j<k} u_j, the
    zero-order hold's exact discretisation of an integrator (numpy.cumsum). Round-off only."""
    import control
    sys = control.ss([[0.0]], [[1.0]], [[1.0]], [[0.0]], inputs=["stick_in"], outputs=["x"], states=["x"])
    t = np.arange(200) * DT
    u, y = linear_doublet_response(sys, "stick_in", 0.1, 0.5, t, delay_frames=0)
    want = np.concatenate([[0.0], np.cumsum(u)[:-1] * DT])
    assert y[:, 0] == pytest.approx(want, abs=1e-12)


# --- Bad input ------------------------------------------------------------------------------------------

def test_an_unknown_input_is_refused(fdm):
    """step_response of a name that is not a longitudinal control: a ValueError listing them."""
    with pytest.raises(ValueError, match="unknown input 'aileron'.*stick_in"):
        step_response(fdm, HOVER, "aileron", 0.1)


@pytest.mark.parametrize("duration_s", [0.0, -1.0])
def test_a_duration_that_is_not_positive_is_refused(fdm, duration_s):
    with pytest.raises(ValueError, match="duration must be positive"):
        property_step_response(fdm, HOVER, "fcs/stick-cmd-in", 0.0, duration_s)


@pytest.mark.parametrize("t,half,match", [([0.0], 0.5, "at least two times"),
                                          (np.arange(10) * DT, 0.001, "under one frame")],
                         ids=["one time", "half period under a frame"])
def test_a_doublet_input_that_cannot_be_framed_is_refused(t, half, match):
    with pytest.raises(InputError, match=match):
        doublet_input(t, 0.1, half)


@pytest.mark.parametrize("kwargs,match", [(dict(input_name="rudder_norm"), "no input 'rudder_norm'"),
                                          (dict(delay_frames=-1), "whole number of frames"),
                                          (dict(delay_frames=1.5), "whole number of frames"),
                                          (dict(delay_frames=200), "whole number of frames")],
                         ids=["input not in the model", "negative delay", "fractional delay", "delay past the record"])
def test_bad_linear_doublets_are_refused(kwargs, match):
    """linear_doublet_response: an input the model lacks, or a delay that is not a whole number
    of frames inside the record: InputError."""
    import control
    sys = control.ss([[0.0]], [[1.0]], [[1.0]], [[0.0]], inputs=["stick_in"], outputs=["x"], states=["x"])
    args = {**dict(input_name="stick_in", delay_frames=1), **kwargs}
    with pytest.raises(InputError, match=match):
        linear_doublet_response(sys, args["input_name"], 0.1, 0.5, np.arange(200) * DT,
                                delay_frames=args["delay_frames"])
