"""The thesis's two transition programs (Appendices B and C) ported onto the model's data."""

import numpy as np
import pytest

from pyanalysis.model import ModelError
from pyanalysis.thesis_model import evaluate
from pyanalysis.transitions import G0, accelerating, isa_density, nonaccelerating


@pytest.fixture(scope="module")
def acc(data):
    return accelerating(data)


@pytest.fixture(scope="module")
def steady(data):
    return nonaccelerating(data)


def test_accelerating_schedule_and_moment_balance(acc):
    """Appendix B: nozzles from the hover angle (84 deg) at 3.5 deg per 1 s step to 0, alpha =
    theta_0 - gamma at every step, and the moment equation balanced by the stick (Sec. III:
    M + M_T + M_R = 0) to round-off wherever the controls do not saturate."""
    noz = np.array([p.nozzle_deg for p in acc])
    assert noz[0] == pytest.approx(84.0) and noz[-1] == 0.0
    assert np.allclose(np.diff(noz), -3.5)
    assert all(p.alpha_deg == pytest.approx(6.0 - p.gamma_deg, abs=1e-9) for p in acc[1:])
    assert max(abs(p.moment_residual_lbft) for p in acc) < 1e-6


def test_accelerating_starts_straight_up(acc):
    """Sec. III: at 95 % RPM the aircraft "initially accelerate[s] straight up causing an angle
    of attack of -90 deg": after the first step the climb angle is near 90 deg and alpha near -84."""
    assert acc[1].gamma_deg > 85.0 and acc[1].alpha_deg < -80.0


def test_euler_steps_converge(data, acc):
    """The finer-step option: halving the step from 0.25 to 0.125 s changes the end speed by less
    than half what going from 1 s to 0.25 s did (first-order Euler converging)."""
    v1 = acc[-1].V_kts
    v4 = accelerating(data, dt=0.25)[-1].V_kts
    v8 = accelerating(data, dt=0.125)[-1].V_kts
    assert abs(v8 - v4) < 0.5 * abs(v4 - v1), (v1, v4, v8)


def test_hover_roots_like_the_thesis(acc):
    """Sec. VI, hover: "The unstable real root causes a time to double amplitude of 6.5 sec ...
    the second oscillatory unstable mode ... has a time to double amplitude of 8 sec".
    Tolerance 20 %: the hover roots come from the intake momentum (arm l_N + h), the thrust
    slopes and I_yy, whose estimates here move them by about that much (docs/validation.md:
    I_yy 10-12 %, intake station and thrust slope a few per cent each)."""
    modes = {m.label: m for m in acc[0].modes}
    assert modes["unstable real"].t_double_s == pytest.approx(6.5, rel=0.20)
    assert modes["unstable oscillatory"].t_double_s == pytest.approx(8.0, rel=0.20)
    assert modes["stable real"].t_half_s is not None


def test_nonaccelerating_points_are_in_equilibrium(data, steady):
    """Appendix C: level flight at alpha 6 deg, each point solved for RPM, nozzle angle and
    stick so that X, Z (with gravity) and M vanish; the nozzle angle falls from the hover
    angle to 0 deg, and the transition ends wing-borne."""
    from pyanalysis.model import FlightState
    rho = isa_density(500.0)
    a = np.radians(6.0)  # alpha = attitude in level flight (at V = 0 the point reports alpha 0)
    for p in steady:
        s = FlightState(u_fps=p.V_fps * np.cos(a), w_fps=p.V_fps * np.sin(a), theta_deg=6.0, nozzle_deg=p.nozzle_deg,
                        stick_in=p.stick_in, rpm_pct=p.rpm_pct, flaps=1.0, downwash_schedule=1)
        fm = evaluate(s, data, rho)
        fx = fm.X * np.cos(a) + fm.Z * np.sin(a)
        fz = -fm.X * np.sin(a) + fm.Z * np.cos(a) + data.mass_slug * G0
        assert abs(fx) < 1e-4 and abs(fz) < 1e-4 and abs(fm.M(data.x_cg_in, data.z_cg_in)) < 1e-3
    noz = np.array([p.nozzle_deg for p in steady])
    assert noz[0] == pytest.approx(84.0, abs=0.01) and np.all(np.diff(noz) < 0) and noz[-1] < 10.0


def test_nonaccelerating_rpm_follows_the_thrust(data, steady):
    """The RPM comes out of the thrust needed (App. C: RPM_x from Sec. III's law): it falls as
    the wing takes the weight, from the hover's to about 60 % at the end."""
    rpm = np.array([p.rpm_pct for p in steady])
    assert rpm[0] > 90.0 and rpm[-1] < 65.0 and np.all(np.diff(rpm[5:]) < 0)


def test_bad_arguments_are_refused(data):
    with pytest.raises(ModelError, match="rate"):
        accelerating(data, rate_dps=-1.0)
    with pytest.raises(ModelError, match="step"):
        nonaccelerating(data, dV_fps=0.0)
