"""pyanalysis.thesis.transition_programs: the thesis's two transition programs (Appendices B and C) ported
onto the model's data."""

import numpy as np
import pytest

from pyanalysis.errors import ModelError
from pyanalysis.thesis.forces import evaluate
from pyanalysis.thesis.transition_programs import accelerating, in_form, isa_density, nonaccelerating
from pyanalysis.units import G_FPS2 as G0


@pytest.fixture(scope="module")
def acc(data):
    return accelerating(data)


@pytest.fixture(scope="module")
def steady(data):
    return nonaccelerating(data)


@pytest.fixture(scope="module")
def forms(data, acc, steady):
    """Both transitions in the derived form (the default, the FDM's) and in the form the
    thesis's program computed (App. B's Fortran, pyanalysis.thesis.forms): the same trim."""
    return {"derived": (acc, steady),
            "fortran": (in_form(acc, data, "fortran"), in_form(steady, data, "fortran"))}


def _form(form, xfail=None):
    """A form as a test parameter, a strict xfail naming its cause where ``xfail`` says."""
    marks = [pytest.mark.xfail(strict=True, raises=AssertionError, reason=xfail)] if xfail else []
    return pytest.param(form, marks=marks, id=form)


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
    """Sec. VI, hover: "three unstable roots, two oscillatory and one real. The one negative
    real root is unimportant ... The unstable real root causes a time to double amplitude of
    6.5 sec ... the second oscillatory unstable mode ... has a time to double amplitude of
    8 sec." The structure must be the thesis's: one stable real root, one unstable real root,
    one unstable oscillatory pair."""
    labels = sorted(m.label for m in acc[0].modes)
    assert labels == ["stable real", "unstable oscillatory", "unstable real"], labels


@pytest.mark.parametrize("form", [
    _form("derived", "Sec. VI: the hover's unstable real root doubles in 6.5 s, the oscillation in 8 s; in the "
                     "derived form 8.8 s and 6.2 s, the order reversed. The form decides it: the program's quartic "
                     "drops the g sin(theta_0) terms (erratum E26), and in the Fortran form the order is the "
                     "thesis's (4.6 s and 13.2 s; docs/errata.md, measured)"),
    _form("fortran")])
def test_hover_real_root_faster_than_the_oscillation(forms, form):
    by = {m.label: m for m in forms[form][0][0].modes}
    assert by["unstable real"].t_double_s < by["unstable oscillatory"].t_double_s


@pytest.mark.parametrize("form", [
    _form("derived", "the thesis prints 6.5 s and 8 s; its precision (half a unit of the last digit: 0.05 s and "
                     "0.5 s) is not reached with the estimated inputs: 8.8 s and 6.2 s in the derived form"),
    _form("fortran", "the thesis prints 6.5 s and 8 s; in the Fortran form the estimated inputs give 4.6 s and "
                     "13.2 s (the order right, the values not)")])
def test_hover_times_to_double_to_the_thesis_precision(forms, form):
    by = {m.label: m for m in forms[form][0][0].modes}
    assert by["unstable real"].t_double_s == pytest.approx(6.5, abs=0.05)
    assert by["unstable oscillatory"].t_double_s == pytest.approx(8.0, abs=0.5)


def test_hover_times_to_double_regression_bound(acc):
    """Regression bound, not physics: the model of 2026-12-14 gives 8.77 s (real) and 6.19 s
    (oscillatory). 1 %: far above round-off (the roots are exact functions of data typed to
    4 figures), below what a few per cent of one hover input (I_yy, a thrust slope, the intake
    air flow) moves them. A change here is a change of the hover's data: say why."""
    by = {m.label: m for m in acc[0].modes}
    assert by["unstable real"].t_double_s == pytest.approx(8.77, rel=0.01)
    assert by["unstable oscillatory"].t_double_s == pytest.approx(6.19, rel=0.01)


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


def _nearest(points, V_kts):
    return min(points, key=lambda p: abs(p.V_kts - V_kts))


def test_accelerating_unstable_oscillation_near_110kt(acc):
    """Sec. VI: "the airplane becomes increasingly unstable as the airspeed increases to about
    110 kts ... The period of the oscillation is 21.8 sec". An unstable oscillatory mode at
    the point nearest 110 kt, its period within 20 % (the period of this slow mode is set by
    the speed stiffness Z_u, within about 15 % of Hawker Siddeley's here, docs/validation.md)."""
    p = _nearest(acc, 110.0)
    osc = [m for m in p.modes if m.re > 0 and m.period_s]
    assert osc, [(m.label, m.re) for m in p.modes]
    assert osc[0].period_s == pytest.approx(21.8, rel=0.20)


@pytest.mark.parametrize("form", [
    _form("derived", "Sec. VI: time to double 2.5 s at 110 kt; in the derived form about 8 s. First the form: in the "
                     "Fortran form the same data give 3.4 s, and the one difference that does it is the wing-body's "
                     "height terms (erratum E24: 6.5 s with them alone). Then data: M_w about the CG (the CG "
                     "estimate; docs/validation.md, 'The form of the closed form')"),
    _form("fortran", "Sec. VI: time to double 2.5 s at 110 kt; in the Fortran form 3.4 s, just outside 30 %: what is "
                     "left is data (the CG, M_w at the a.c.; docs/validation.md)")])
def test_accelerating_time_to_double_at_110kt(forms, form):
    """Sec. VI: "The stability is at its worst at 110 kts when the time to double amplitude is
    2.5 sec". 30 %: the 1 s steps sample the root every 7 kt or so, and near 110 kt it moves by
    about a second between samples (pyanalysis.identification.targets)."""
    p = _nearest(forms[form][0], 110.0)
    t2 = min(m.t_double_s for m in p.modes if m.re > 0)
    assert t2 == pytest.approx(2.5, rel=0.3)


def test_accelerating_stable_above_135kt_with_classical_modes(acc):
    """Sec. VI: "it rapidly approaches stable flight becoming completely stable at about 135 kts.
    After the airplane becomes stable the roots produce the normal short period and phugoid
    modes. At the completion of the transition the phugoid mode has a period of about 55 sec".
    Phugoid period within 15 %: it goes as the speed (about sqrt(2) pi V/g), and this
    transition ends at 233 kt where the thesis's ends near 205 kt."""
    fast = [p for p in acc if p.V_kts > 135.0]
    assert fast and all(all(m.re < 0 for m in p.modes) for p in fast)
    end = {m.label: m for m in acc[-1].modes}
    assert set(end) == {"short period", "phugoid"}
    assert end["phugoid"].period_s == pytest.approx(55.0, rel=0.15)


def test_nonaccelerating_stable_at_the_end(steady):
    """Sec. VI: the nonaccelerating transition "becomes completely stable at about 160 kts".
    Every root stable at every point above 160 kt."""
    fast = [p for p in steady if p.V_kts > 160.0]
    assert fast and all(all(m.re < 0 for m in p.modes) for p in fast)


@pytest.mark.parametrize("form", [
    _form("derived", "Sec. VI: nonaccelerating most unstable at 90-125 kt, time to double about 1.5 s at 125 kt; in "
                     "the derived form at most a slow phugoid divergence (67 s). The form first: in the Fortran form "
                     "4.3 s, and with the height terms (E24) alone taken derived 62 s (docs/validation.md)"),
    _form("fortran", "Sec. VI: about 1.5 s to double at 125 kt; in the Fortran form 4.3 s: the rest is data (this "
                     "transition is held out of the reconstruction)")])
def test_nonaccelerating_instability_90_to_125kt(forms, form):
    steady = forms[form][1]
    band = [p for p in steady if 90.0 <= p.V_kts <= 126.0]
    t2 = min((m.t_double_s for p in band for m in p.modes if m.re > 0), default=np.inf)
    assert t2 == pytest.approx(1.5, rel=0.3)
