"""pyanalysis.fdm.transition_flights: the transitions flown and trimmed in the JSBSim FDM. The trims'
residuals, the attitude held and the end wing-borne, the start's nozzle angle honoured, a
departure an error, the flight envelope's warnings, the scratch folder cleaned up, and the
largest nozzle rate the actuator's."""

import gc
import warnings

import numpy as np
import pytest

from pyanalysis.comparison import fly_accelerating


def test_steady_trim_residuals(steady):
    """Every trim of the nonaccelerating transition, the hover included, leaves
    |udot|, |wdot| < 1e-6 ft/s^2 and |qdot| < 1e-6 rad/s^2."""
    ts = steady.timeseries
    assert ts.V_kts.iloc[0] == 0.0
    assert (ts.trim_residual_max < 1e-6).all(), ts.trim_residual_max.max()
    assert ts.nozzle_deg.iloc[-1] < 0.05  # ends wing-borne: nozzles at 0 deg


def test_accelerating_transition_holds_attitude_and_ends_wing_borne(accelerating):
    """The script's pilot holds 6 deg (thesis Sec. III) within 1 deg while the nozzles move
    and the transition ends with the nozzles at 0 deg after (84 deg)/(3.5 deg/s) = 24 s."""
    ts = accelerating.timeseries
    moving = ts[ts.nozzle_deg > 0]
    assert np.max(np.abs(moving.theta_deg - 6.0)) < 1.0
    assert ts.t_s.iloc[-1] == pytest.approx(24.0, abs=0.02)
    assert ts.nozzle_deg.iloc[-1] == 0.0


def test_nozzle0_is_honoured():
    """--nozzle0 60 starts the transition at 60 deg (it used to start at the hover's 84 deg
    whatever was asked: the script's start event came after the initial condition)."""
    tr = fly_accelerating(nozzle0_deg=60.0, fglin_above_kts=None)
    assert tr.timeseries.nozzle_deg.iloc[0] == pytest.approx(60.0, abs=1e-9)
    # and then retracts at the thesis's 3.5 deg/s
    t1 = tr.timeseries[tr.timeseries.t_s.between(0.95, 1.05)].iloc[0]
    assert t1.nozzle_deg == pytest.approx(60.0 - 3.5 * t1.t_s, abs=0.01)


def test_a_slow_transition_that_departs_stops_with_one_line(capsys):
    """A transition that departs (it tumbled or flew into the ground, and used to exit 0
    with NaN or nonsense): one line naming the departure, exit 1, no output files.
    Slow nozzle rates (below about 1.5 deg/s from the hover) departed in pitch while the
    model was longitudinal only, its lateral drift unrestrained; with the lateral model
    and the script's lateral hold they complete (0.3 to 1.5 deg/s), so the departing case
    is now a start with the nozzles at 30 deg, retracted slowly: too little lift, it comes
    down."""
    from pyanalysis.errors import ModelError
    with pytest.raises(ModelError, match="departed at t = .* came down") as e:
        fly_accelerating(rate_dps=0.3, nozzle0_deg=30.0, fglin_above_kts=None, every_kts=1000.0)
    # Issue 27, item 9: the hint points the way that flies (it said "a lower start angle")
    assert "from a start angle of 30 deg at 0.3 deg/s" in str(e.value)
    assert "start nearer the hover angle" in str(e.value) and "lower" not in str(e.value)


def test_fly_accelerating_leaves_no_resource_warning():
    """The scratch folder for JSBSim's script output is cleaned up, not left to the garbage
    collector (which warned: ResourceWarning, implicitly cleaning up TemporaryDirectory)."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        fly_accelerating(fglin_above_kts=None, every_kts=1000.0)
        gc.collect()
    assert not [w for w in caught if issubclass(w.category, ResourceWarning)], [str(w.message) for w in caught]


def test_the_maximum_nozzle_rate_is_the_actuators(fdm):
    """Bookkeeping: the CLI's largest --rate is the nozzle actuator's default rate in the XML."""
    from pyanalysis.fdm.transition_flights import MAXIMUM_RATE_DPS
    from pyanalysis.model import declared
    assert MAXIMUM_RATE_DPS == declared("fcs/nozzle-rate-dps")


def test_fly_accelerating_leaves_out_the_cross_check_by_default():
    """Issue 27, item 6: pyanalysis.fly_accelerating() ran FGLinearization by default (12.9 s),
    the CLI not (1.3 s). The library's default is now the CLI's: no cross-check."""
    import inspect
    from pyanalysis.fdm.transition_flights import fly_accelerating
    assert inspect.signature(fly_accelerating).parameters["fglin_above_kts"].default is None


def test_the_t0_row_holds_the_controls_that_fly(accelerating):
    """Issue 27, item 8: the t = 0 row of the time series (and the first frame) took the controls
    before the script's start event (stick 0 against the hold's -1.4 in, the RCS at -7000 ft lbf),
    which looked like a control input. Now the stick at t = 0 is the start event's -1.4 in, and
    the stick, tail incidence and RCS moment continue into the next rows as the attitude hold's
    start-up transient: a transient decaying with time constant tau,
    sampled every 0.1 s, has consecutive steps in the ratio exp(0.1/tau), under 3 for any mode
    slower than 0.09 s (the hold's are about 0.3 s: 1.5 flown); the stale row stepped 1.4 in, 48
    times the next step."""
    ts = accelerating.timeseries
    assert ts.stick_in.iloc[0] == pytest.approx(-1.4)  # scripts/accel_transition.xml's start stick
    for col in ("stick_in", "tail_incidence_deg", "rcs_moment_lbft"):
        steps = np.abs(np.diff(ts[col].to_numpy()[:3]))
        assert steps[0] <= 3.0 * steps[1], (col, steps)


@pytest.mark.parametrize("rate, nozzle0, argument, says", [
    (100.0, None, "rate_dps", "above 90 deg/s"),
    (0.1, None, "rate_dps", "needs at least 0.28 deg/s"),   # 84 deg over the script's 300 s
    (3.5, 120.0, "nozzle0_deg", "outside the actuator's 0 to 98.5 deg"),
    (3.5, 0.02, "nozzle0_deg", "already aft"),               # under one frame's 3.5/120 = 0.029 deg
])
def test_one_check_of_the_rate_and_start_angle_for_the_tool_and_the_library(rate, nozzle0, argument, says, capsys):
    """Issue 28, item 3: the rate limits were checked in two places with two messages. The
    library's check and the tool's refusal are one: the same words, the tool's naming its
    option. The limits: the nozzle drive's 90 deg/s, the hover angle over the script's 300 s end
    time, the actuator's 0-98.5 deg travel (systems/P1127-fcs.xml) and one frame's retraction."""
    from conftest import exit_code

    from pyanalysis.cli import accel_transition
    from pyanalysis.fdm.transition_flights import TransitionInputError, check_transition
    with pytest.raises(TransitionInputError, match=says) as e:
        check_transition(rate, nozzle0)
    assert e.value.argument == argument
    argv = ["--rate", f"{rate:g}", "--out", "x"] + ([] if nozzle0 is None else ["--nozzle0", f"{nozzle0:g}"])
    code, lines = exit_code(accel_transition.main, argv, capsys)
    option = {"rate_dps": "--rate", "nozzle0_deg": "--nozzle0"}[argument]
    assert code == 2 and lines == [f"accel_transition.py: error: {option} {e.value}"]
    with pytest.raises(TransitionInputError, match=says):
        fly_accelerating(rate_dps=rate, nozzle0_deg=nozzle0)
