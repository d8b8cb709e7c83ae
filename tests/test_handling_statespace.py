"""pyanalysis.handling.statespace: the Section V equations with their inputs as python-control
models. Their poles are the roots roots.csv lists and the lateral roots the transition
lists; their responses to stick and nozzle steps follow the nonlinear FDM flown about trim.
"""

import math

import control
import numpy as np
import pandas as pd
import pytest

from pyanalysis.derivatives import CONTROLS
from pyanalysis.fdm.responses import step_response
from pyanalysis.handling.statespace import STATES, model_at
from pyanalysis.report.export import ROOT_UNITS, root_table, write_csv


@pytest.fixture(scope="module")
def steady(steady_coarse):
    """This file's nonaccelerating transition: the 50 ft/s one (tests/conftest.py)."""
    return steady_coarse


def test_state_space_poles_are_the_roots_in_roots_csv(accelerating, tmp_path):
    """The python-control model of each point (JSBSim's derivatives) has the poles that
    roots.csv lists for it: the same Section V equations, as a matrix and as a quartic.
    roots.csv prints 6 significant figures: each part within 5e-6 of its magnitude, the
    root within 7.1e-6 |s|; the tolerance is 1e-5 |s|."""
    path = write_csv(root_table(accelerating.points), tmp_path / "roots.csv", ROOT_UNITS, "roots")
    roots = pd.read_csv(path, comment="#")
    for p in accelerating.points:
        m = model_at(p)
        assert list(m.state_labels) == list(STATES) and list(m.input_labels) == list(CONTROLS)
        listed = roots[(roots.point == p.point_id) & (roots.source == "jsbsim")]
        listed = np.sort_complex(listed.re.to_numpy() + 1j * listed.im.to_numpy())
        poles = np.sort_complex(m.poles())
        assert len(poles) == len(listed) == 4
        for s in poles:
            assert np.min(np.abs(listed - s)) <= 1e-5 * abs(s), (p.V_kts, poles, listed)


# The 5 %, over 2 s. Each state's error is measured against its own peak, the
# velocities together (the perturbation of the airspeed vector: at some points one of u, w
# barely moves while the other carries the response). The steps are small (0.05 in of
# stick, 0.1 deg of nozzle: about 1/60 of the trim changes across the transition), so the
# response is linear; at 0.5 deg of nozzle the errors grow to 3.5 % (second order). In the
# hover the thrust's |V| law is a cone: the linear model takes its forward branch
# (pyanalysis.fdm.linearize), so there the steps are the ones that move the aircraft
# forward (nozzle aft, stick forward).
STEPS = {"stick_in": 0.05, "nozzle_deg": 0.1}
RESPONSE_TOL = 0.05

# A step must stay within one segment of the piecewise-linear tables its input drives: across a
# breakpoint the response follows two slopes and the linear model (the derivative at the trim)
# only one. At 148 kt the stick trims at 1.52 in, 0.08 in short of the 1.6 in breakpoint of the
# gearing (Fig. 10) and the puffers' moment (Fig. 11); a 3 % change of S_T moved the trim to 1.56
# in and the 0.05 in step across 1.6 in, failing this test for a reason that is not the linear
# model's (issue 28). So a step that would cross a breakpoint goes the other way, and in the
# hover, where its direction is fixed (forward, above), stops short of it. The breakpoints are
# the tables' in systems/P1127-fcs.xml, P1127-rcs.xml and P1127-aerodynamics.xml: the stick's
# travel and Fig. 10's and 11's stations (Fortran App. B); the nozzles' travel, the full-bleed
# angle (Sec. III) and the downwash schedules' 30, 60 and 90 deg (E4; 60.01, the accelerating
# schedule's step).
BREAKPOINTS = {"stick_in": (-8.661, -5.0, -2.0, -1.4, 0.0, 1.0, 1.6, 4.547),
               "nozzle_deg": (0.0, 20.0, 30.0, 60.0, 60.01, 90.0, 98.5)}


def _step_within_one_segment(name, x, amplitude, may_reverse):
    """The step from ``x``: ``amplitude``, reversed if it would cross a breakpoint of ``name``'s
    tables (and ``may_reverse``), else shortened to 0.9 of the distance to the breakpoint."""
    def crossed(a):
        return [b for b in BREAKPOINTS[name] if min(x, x + a) < b < max(x, x + a)]
    if not crossed(amplitude):
        return amplitude
    if may_reverse and not crossed(-amplitude):
        return -amplitude
    return math.copysign(0.9 * min(abs(b - x) for b in crossed(amplitude)), amplitude)


def _response_errors(fdm, point, name, amplitude):
    t, x = step_response(fdm, point.state, name, amplitude, duration_s=2.0)
    m = model_at(point, g=fdm["accelerations/gravity-ft_sec2"])
    lin = control.forced_response(m[:, list(CONTROLS).index(name)], T=t, U=np.full_like(t, amplitude)).states.T
    e = np.abs(x - lin)
    vel = np.max(np.hypot(e[:, 0], e[:, 1])) / np.max(np.hypot(x[:, 0], x[:, 1]))
    return {"velocity": vel, "q": e[:, 2].max() / np.abs(x[:, 2]).max(),
            "theta": e[:, 3].max() / np.abs(x[:, 3]).max()}


@pytest.mark.parametrize("name", list(STEPS))
def test_linear_model_follows_the_nonlinear_fdm_for_2_s(fdm, steady, name):
    """Stick and nozzle steps about every trim of the nonaccelerating transition (the
    trimmed points: the linear model is of a steady flight), JSBSim flown open loop."""
    bad = {}
    for p in steady.points:
        amplitude = STEPS[name]
        hover = p.V_kts < 1.0
        if hover and name == "nozzle_deg":
            amplitude = -amplitude  # nozzles aft: forward, the linearized branch
        if p.state.nozzle_deg + amplitude < 0.0:
            amplitude = -amplitude
        amplitude = _step_within_one_segment(name, getattr(p.state, name), amplitude, may_reverse=not hover)
        err = {k: float(v) for k, v in _response_errors(fdm, p, name, amplitude).items()}
        if max(err.values()) > RESPONSE_TOL:
            bad[f"{p.V_kts:.0f} kt"] = err
    assert len(steady.points) >= 6
    assert not bad, bad


def test_lateral_state_space_poles_are_the_lateral_roots(fdm, accelerating):
    """Bookkeeping: the lateral python-control model's poles are the lateral roots the
    transition lists (the same state matrix), to 1e-9 of |s|."""
    from pyanalysis.handling.statespace import LATERAL_STATES, lateral_model_at
    for p in accelerating.points:
        m = lateral_model_at(p)  # JSBSim's gravity at the point, as the roots were found with
        assert list(m.state_labels) == list(LATERAL_STATES)
        listed = np.sort_complex([r for r, _ in p.lateral["jsbsim"][1]])
        assert np.allclose(np.sort_complex(m.poles()), listed, rtol=1e-9, atol=1e-12), p.V_kts
