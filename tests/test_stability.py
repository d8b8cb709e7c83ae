"""pyanalysis.stability: the Section V stability quartic (Winters 1968, GAM/AE/68-11) and its modes.

Everything here is an exact-math check: the state matrix against the Section V
equations, the quartic against (1 - Zwdot) det(sI - A), the roots against the
eigenvalues, the quartic against the thesis's printed formulas at theta0 = 0,
and modes() against roots built from known times and periods.
"""

import math

import numpy as np
import pytest
from scipy.optimize import linear_sum_assignment

from pyanalysis.derivatives import Derivatives
from pyanalysis.stability import Mode, modes, quartic, roots, state_matrix
from pyanalysis.units import G_FPS2


KTS_FPS = 1.6878099  # ft/s per knot

CONVENTIONAL = (
    Derivatives(Xu=-0.02, Xw=0.05, Zu=-0.2, Zw=-0.6, Zwdot=-0.01, Zq=-3.0,
                Mu=0.0005, Mw=-0.005, Mwdot=-0.0005, Mq=-0.7),
    dict(u0=300.0, w0=15.0, theta0_rad=0.05),
)
# Hover: u0 = w0 = 0, only thrust/intake-momentum terms (Sec. VI: Zu, Zw small
# and non-zero from the thrust, Mq = 0 at the hover), attitude 6 deg.
HOVER = (
    Derivatives(Xu=-0.03, Xw=0.0, Zu=-0.005, Zw=-0.03, Zwdot=0.0, Zq=0.0,
                Mu=0.002, Mw=0.001, Mwdot=0.0, Mq=0.0),
    dict(u0=0.0, w0=0.0, theta0_rad=math.radians(6.0)),
)
# The magnitudes of Table I's 100 kt body-axis row (Hawker Siddeley), alpha = 7 deg,
# level flight (theta0 = alpha), Zwdot = Zq = Mwdot = 0: statically unstable
# (Mw > 0), four real roots. Only a consistency case, not a thesis result.
TABLE_I_100KT = (
    Derivatives(Xu=-0.036, Xw=0.00774, Zu=-0.0922, Zw=-0.379, Zwdot=0.0, Zq=0.0,
                Mu=0.0045, Mw=0.0080, Mwdot=0.0, Mq=-0.31),
    dict(u0=100 * KTS_FPS * math.cos(math.radians(7)), w0=100 * KTS_FPS * math.sin(math.radians(7)),
         theta0_rad=math.radians(7)),
)
# Every term non-zero and a steep attitude, so the g sin(theta0) terms matter.
STEEP = (
    Derivatives(Xu=-0.04, Xw=0.08, Zu=-0.3, Zw=-0.9, Zwdot=-0.05, Zq=-5.0,
                Mu=0.003, Mw=-0.01, Mwdot=-0.002, Mq=-1.2),
    dict(u0=250.0, w0=60.0, theta0_rad=0.5),
)
CASES = {"conventional": CONVENTIONAL, "hover": HOVER, "table_I_100kt": TABLE_I_100KT, "steep": STEEP}


def _match(a, b):
    """Pair the roots of a with those of b one to one (least total distance)."""
    a, b = np.asarray(a), np.asarray(b)
    i, j = linear_sum_assignment(np.abs(a[:, None] - b[None, :]))
    return a[i], b[j]


def _printed_quartic(d, u0, w0, g):
    """Section V's printed A..E (theta0 = 0 form), as typeset in the text (Z_w^* is Zwdot)."""
    Xu, Xw, Zu, Zw, Zwd, Zq, Mu, Mw, Mwd, Mq = (d.Xu, d.Xw, d.Zu, d.Zw, d.Zwdot, d.Zq,
                                               d.Mu, d.Mw, d.Mwdot, d.Mq)
    A = 1 - Zwd
    B = -Xu + Zwd * (Xu + Mq) - Zw - Mq - Mwd * (Zq + u0)
    C = (-Xu * (Mq * (Zwd - 1) - Zw - Mwd * (Zq + u0)) + Zw * Mq - Mw * (Zq + u0)
         - Zu * (Xw - w0 * Mwd) - w0 * Mu * (Zwd - 1))
    D = (-Xu * (Zw * Mq - Mw * (Zq + u0)) + Xw * (Zu * Mq - Mu * (Zq + u0))
         + g * (Zu * Mwd - Mu * (Zwd - 1)) + w0 * (Zu * Mw - Mu * Zw))
    E = g * (Zu * Mw - Mu * Zw)
    return np.array([A, B, C, D, E])


def _fortran_appendix_b(d, U0, W0):
    """Appendix B's A..E, with the OCR read back (WC/UD -> W0/U0, MWCOTM -> MWDOTM,
    'ZU P' -> ZUM, the second 'C=' is D=). g = 32.2 is hard-coded there."""
    XUM, XWM, ZUM, ZWM, ZWDOTM, ZQM = d.Xu, d.Xw, d.Zu, d.Zw, d.Zwdot, d.Zq
    MUPM, MWPM, MWDOTM, MQM = d.Mu, d.Mw, d.Mwdot, d.Mq
    A = ZWDOTM - 1.
    B = XUM - ZWDOTM * (XUM + MQM) + ZWM + MQM + MWDOTM * (ZQM + U0)
    C = (XUM * (MQM * (ZWDOTM - 1.) - ZWM - MWDOTM * (ZQM + U0)) - ZWM * MQM + MWPM * (ZQM + U0)
         + ZUM * (XWM - W0 * MWDOTM) + W0 * MUPM * (ZWDOTM - 1.))
    D = (XUM * (ZWM * MQM - MWPM * (ZQM + U0)) - XWM * (ZUM * MQM - MUPM * (ZQM + U0))
         - 32.2 * (ZUM * MWDOTM - MUPM * (ZWDOTM - 1.)) - W0 * (ZUM * MWPM - MUPM * ZWM))
    E = 32.2 * (MUPM * ZWM - ZUM * MWPM)
    return np.array([A, B, C, D, E])


@pytest.mark.parametrize("name", CASES)
def test_state_matrix_satisfies_section_v_equations(name):
    """x_dot = A x satisfies the X, Z, M and theta equations term by term."""
    d, fc = CASES[name]
    u0, w0, th0, g = fc["u0"], fc["w0"], fc["theta0_rad"], G_FPS2
    A = state_matrix(d, **fc)
    assert A.shape == (4, 4)
    rng = np.random.default_rng(1968)
    for x in rng.normal(size=(5, 4)) * [10.0, 5.0, 0.1, 0.05]:
        u, w, q, th = x
        ud, wd, qd, thd = A @ x
        X = [ud, -d.Xu * u, -d.Xw * w, g * math.cos(th0) * th, w0 * q]
        Z = [(1 - d.Zwdot) * wd, -d.Zu * u, -d.Zw * w, -(d.Zq + u0) * q, g * math.sin(th0) * th]
        M = [qd, -d.Mu * u, -d.Mw * w, -d.Mwdot * wd, -d.Mq * q]
        # Each residual is a sum of O(1) products: round-off is ~1e-16 of the
        # largest term; 1e-12 leaves room and still catches any wrong term.
        for terms in (X, Z, M):
            assert abs(sum(terms)) <= 1e-12 * max(map(abs, terms))
        assert thd == q


@pytest.mark.parametrize("name", CASES)
def test_quartic_is_one_minus_zwdot_times_det_sI_minus_A(name):
    """A s^4 + ... + E = (1 - Zwdot) det(sI - A), checked at points of the s plane (s = 0 gives E)."""
    d, fc = CASES[name]
    A = state_matrix(d, **fc)
    coef = quartic(d, **fc)
    assert coef[0] == 1 - d.Zwdot
    for s in (0.0, 1.0, -0.37, 0.3 + 0.7j, -2.0j, -1.5 + 0.2j, 0.01 + 0.1j):
        lhs = np.polyval(coef, s)
        rhs = (1 - d.Zwdot) * np.linalg.det(s * np.eye(4) - A)
        # Compare with the size of the terms summed (the polynomial can cancel
        # near a root): LU determinant and Horner are both ~1e-15 of that.
        scale = np.sum(np.abs(coef) * abs(s) ** np.arange(4, -1, -1)) + abs(coef[-1])
        assert abs(lhs - rhs) <= 1e-12 * scale


@pytest.mark.parametrize("name", CASES)
def test_quartic_roots_are_state_matrix_eigenvalues(name):
    d, fc = CASES[name]
    r = roots(d, **fc)
    assert r.shape == (4,) and r.dtype == complex
    a, b = _match(r, np.linalg.eigvals(state_matrix(d, **fc)))
    # Both are eigenvalues of well-conditioned 4x4 matrices (companion and A),
    # roots well separated: backward-stable errors ~1e-13 relative at worst.
    np.testing.assert_allclose(a, b, rtol=1e-9, atol=0)


def test_roots_are_sorted_deterministically():
    for d, fc in CASES.values():
        r = roots(d, **fc)
        keys = list(zip(r.real, r.imag))
        assert keys == sorted(keys)  # ascending real part, then imaginary part
        np.testing.assert_array_equal(r, roots(d, **fc))


@pytest.mark.parametrize("name", CASES)
def test_quartic_at_theta0_zero_is_the_printed_one(name):
    """At theta0 = 0 the exact quartic is Section V's printed A..E and, with the
    opposite sign, Appendix B's program (g = 32.2 as there).

    What disagreed in the thesis as transcribed (/work/shared/thesis/...txt):
    - the printed B..E say "assuming cos theta0 ~ 1" but also drop every
      g sin(theta0) term of the determinant (g S Mwdot in C, g S (Mw - Xu Mwdot)
      in D, g S (Xw Mu - Xu Mw) in E), i.e. they are the theta0 = 0 form;
    - the programs use A = ZWDOTM - 1 = -(1 - Zwdot), all of A..E negated (same roots);
    - Appendix B's listing names its D coefficient "C=" a second time (OCR or typo);
    - Appendix C's listing has MUPM (Mu) where Mw belongs in C (MUPM*(ZQM+UO)),
      twice in D (XUM*(...-MUPM*(ZQM+UO)), ZUM*MUPM) and in E (ZUM*MUPM); its Mw is
      called MWPW. Read literally it is wrong unless Mu = Mw; Appendix B (MWPM)
      and the printed text agree with the determinant, so we take it as OCR/typo.
    Apart from that and OCR noise, no printed term disagrees with the determinant.
    """
    d, fc = CASES[name]
    u0, w0 = fc["u0"], fc["w0"]
    exact = quartic(d, u0, w0, 0.0, g=32.2)
    # Same sums of products in a different order: ~1e-16 relative; 1e-12 per the brief.
    np.testing.assert_allclose(exact, _printed_quartic(d, u0, w0, 32.2), rtol=1e-12, atol=0)
    np.testing.assert_allclose(exact, -_fortran_appendix_b(d, u0, w0), rtol=1e-12, atol=0)


def test_printed_theta0_zero_form_is_not_exact_at_hover_attitude():
    """At theta0 = 6 deg the printed (theta0 = 0) quartic gives other roots than the
    state matrix: why the exact cos/sin form is kept."""
    d, fc = HOVER
    printed = np.roots(_printed_quartic(d, fc["u0"], fc["w0"], G_FPS2))
    a, b = _match(printed, np.linalg.eigvals(state_matrix(d, **fc)))
    # E changes by g sin(6 deg) Xu Mw ~ 6 % here; roots move far beyond round-off.
    assert np.max(np.abs(a - b) / np.abs(b)) > 1e-3


def test_g_enters_only_the_gravity_terms():
    d, fc = STEEP
    q1, q2 = quartic(d, **fc), quartic(d, **fc, g=32.2)
    np.testing.assert_array_equal(q1[:2], q2[:2])  # A, B have no g
    # E is proportional to g: only the division's rounding differs.
    assert q2[4] / q1[4] == pytest.approx(32.2 / G_FPS2, rel=1e-14)


def test_zwdot_of_one_is_refused():
    d = Derivatives(Xu=0, Xw=0, Zu=0, Zw=0, Zwdot=1.0, Zq=0, Mu=0, Mw=0, Mwdot=0, Mq=0)
    with pytest.raises(ValueError):
        state_matrix(d, 100.0, 0.0, 0.0)
    with pytest.raises(ValueError):
        quartic(d, 100.0, 0.0, 0.0)


def test_conventional_set_has_classical_short_period_and_phugoid():
    d, fc = CONVENTIONAL
    m = modes(roots(d, **fc))
    assert [x.label for x in m] == ["short period", "phugoid"]  # ascending re: short period first
    sp, ph = m
    assert sp.wn > ph.wn and sp.stable and ph.stable
    r = roots(d, **fc)
    for x in m:
        assert x.im > 0 and x.t_double_s is None and 0 < x.zeta < 1
        # What the description means, not how it is computed: the amplitude e^(re t) halves
        # at t_half, the motion repeats after a period, and the second-order root rebuilt from
        # (zeta, wn), -zeta wn + j wn sqrt(1 - zeta^2), is one of the quartic's roots.
        assert math.exp(x.re * x.t_half_s) == pytest.approx(0.5, rel=1e-12)
        assert x.im * x.period_s == pytest.approx(2 * math.pi, rel=1e-12)
        rebuilt = complex(-x.zeta * x.wn, x.wn * math.sqrt(1 - x.zeta**2))
        assert min(abs(rebuilt - z) for z in r) <= 1e-12 * abs(rebuilt)


def test_hover_and_table_I_sets_get_plain_labels():
    plain = {"unstable real", "stable real", "unstable oscillatory", "stable oscillatory"}
    d, fc = HOVER
    m = modes(roots(d, **fc))
    assert [x.label for x in m] == ["stable real", "stable real", "unstable oscillatory"]
    d, fc = TABLE_I_100KT
    m = modes(roots(d, **fc))
    assert {x.label for x in m} <= plain and len(m) == 4
    for x in m:  # real roots: zeta = -sign(re), wn = |re|, no period
        assert x.is_real and x.period_s is None and x.zeta == -math.copysign(1.0, x.re)
        assert x.wn == abs(x.re)


def _round_trip(r):
    """Roots -> polynomial (np.poly) -> np.roots -> modes."""
    back = np.roots(np.poly(r))
    a, b = _match(back, np.asarray(r, dtype=complex))
    # Well separated roots of a degree-4 polynomial: ~1e-14 relative.
    np.testing.assert_allclose(a, b, rtol=1e-9)
    return modes(back)


def test_mode_description_round_trip_with_the_thesis_end_modes():
    """Bookkeeping of the mode description, not a validation: roots built from the thesis's
    end-of-transition modes (Sec. VI: phugoid period ~55 s, time to half 23 s; short period
    ~2 s, 0.7 s) go through a polynomial and back, and are described as they were built."""
    ln2 = math.log(2)
    sp = complex(-ln2 / 0.7, 2 * math.pi / 2.0)
    ph = complex(-ln2 / 23.0, 2 * math.pi / 55.0)
    m = _round_trip([sp, sp.conjugate(), ph, ph.conjugate()])
    assert [x.label for x in m] == ["short period", "phugoid"]
    # The round trip is accurate to ~1e-14 relative (see _round_trip).
    assert m[0].period_s == pytest.approx(2.0, rel=1e-9)
    assert m[0].t_half_s == pytest.approx(0.7, rel=1e-9)
    assert m[1].period_s == pytest.approx(55.0, rel=1e-9)
    assert m[1].t_half_s == pytest.approx(23.0, rel=1e-9)
    assert all(x.t_double_s is None for x in m)


def test_mode_description_round_trip_with_the_thesis_110kt_root():
    """Bookkeeping of the mode description, not a validation: a root built from Sec. VI at
    110 kt (time to double 2.5 s, period 21.8 s, 'doubles its amplitude in only 11.5 % of the
    period'; root 0.2777 -> t_double = 2.496 s) is described as it was built."""
    osc = complex(0.2777, 2 * math.pi / 21.8)
    m = _round_trip([osc, osc.conjugate(), -1.2, -0.05])  # with two stable real roots
    assert [x.label for x in m] == ["stable real", "stable real", "unstable oscillatory"]
    x = m[-1]
    assert x.t_double_s == pytest.approx(2.496, abs=5e-4)  # the thesis prints 3 decimals
    assert x.period_s == pytest.approx(21.8, rel=1e-9)
    # Printed 11.5 % comes from the rounded 2.5 s (2.5 / 21.8 = 0.1147); 2.5 s is
    # good to +-0.05 s, i.e. +-0.0023 on the ratio.
    assert x.t_double_s / x.period_s == pytest.approx(0.115, abs=0.0025)
    assert x.t_half_s is None and x.zeta < 0


def test_modes_hover_roots():
    """Sec. VI, hover: an unstable real root (t_double 6.5 s), an unstable oscillation
    (t_double 8 s; its frequency is not given, 0.4 rad/s taken) and a stable real root."""
    ln2 = math.log(2)
    osc = complex(ln2 / 8.0, 0.4)
    m = _round_trip([ln2 / 6.5, osc, osc.conjugate(), -0.3])
    assert [x.label for x in m] == ["stable real", "unstable oscillatory", "unstable real"]
    assert m[1].t_double_s == pytest.approx(8.0, rel=1e-9)
    assert m[2].t_double_s == pytest.approx(6.5, rel=1e-9)
    assert m[2].zeta == -1.0 and m[0].zeta == 1.0


def test_real_root_tolerance_and_pairing():
    # |im| <= 1e-9 max(1, |s|) is real; just above it is a (near-degenerate) pair.
    m = modes([-0.5 + 1e-10j, -0.5 - 1e-10j, 2.0, -3.0])
    assert [x.label for x in m] == ["stable real", "stable real", "stable real", "unstable real"]
    assert all(x.im == 0.0 for x in m)
    m = modes([-0.5 + 1e-8j, -0.5 - 1e-8j])
    assert len(m) == 1 and m[0].label == "stable oscillatory" and m[0].im == 1e-8
    with pytest.raises(ValueError):
        modes([-0.5 + 1j, -0.2 - 1j])
    with pytest.raises(ValueError):
        modes([-0.5 + 1j])
    assert modes([0.0])[0] == Mode(0.0, 0.0, None, None, None, None, 0.0, "neutral real")


def test_mode_shape_ratios_rebuild_eigenvectors_of_the_state_matrix():
    """mode_shape_ratios: each mode's |v| and arg v against theta rebuild a vector with
    A v = s v, and q / theta = s (theta_dot = q), for the conventional aircraft's two pairs."""
    from pyanalysis.stability import mode_shape_ratios
    d, fc = CONVENTIONAL
    A = state_matrix(d, fc["u0"], fc["w0"], fc["theta0_rad"])
    shapes = mode_shape_ratios(d, fc["u0"], fc["w0"], fc["theta0_rad"])
    assert {m["mode_name"] for m in shapes} == {"short period", "phugoid"}
    for m in shapes:
        s = complex(m["re"], m["im"])
        assert m["q_per_theta"] == pytest.approx(abs(s), rel=1e-9)
        v = np.array([m[f"{n}_per_theta"] * np.exp(1j * np.radians(m[f"{n}_phase_deg"])) for n in "uwq"] + [1.0])
        assert np.allclose(A @ v, s * v, rtol=1e-9, atol=1e-9 * np.abs(v).max())
