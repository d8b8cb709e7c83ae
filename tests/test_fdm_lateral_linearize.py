"""pyanalysis.fdm.lateral_linearize: the lateral linearization along the transitions. The longitudinal
results unchanged, the modes at 200 kt against the classical approximations, the primed
derivatives, the control matrix in the hover by hand, the low-speed lateral behaviour Fisher
reports, and issue 17's criteria at the transition's end."""

from __future__ import annotations

from dataclasses import asdict, replace

import numpy as np
import pytest

from pyanalysis.fdm.lateral_linearize import LateralDerivatives, classify_lateral, lateral_derivatives, lateral_matrix, primed
from pyanalysis.model import FlightState, apply_state


# REGRESSION BOUND (a copy of the model's own earlier output, so it checks bookkeeping, not
# physics): JSBSim's longitudinal derivatives (body axes, CG) at points of both transitions,
# typed from the model as it was before the lateral-directional model was added (commit
# 7a3cebd, `fly_accelerating(fglin_above_kts=None)` and `fly_steady(dV_fps=50)`), 12 digits.
BEFORE_LATERAL = {
    # The accelerating points re-recorded for issue 27, item 8: the flight now starts with the
    # script's start controls (stick -1.4 in), where its first frame flew the stick 0 and RCS
    # -7000 ft lbf of before the start event: the hover point's Zw moved 1e-5 relative, the
    # later points' speeds 1e-4 kt, their derivatives up to about 1e-5 relative.
    ("acc", 0): (0.0, {'Xu': -0.0261658753462, 'Xw': 0.0, 'Zu': -0.0218421879533, 'Zw': -0.0284620047115, 'Zwdot': 0.0, 'Zq': 0.0, 'Mu': 0.00047455262764, 'Mw': 0.00493556662378, 'Mwdot': 0.0, 'Mq': 0.0}),
    ("acc", 6): (60.08870561548669, {'Xu': -0.0245608214141, 'Xw': 0.0219503860932, 'Zu': -0.0480124348672, 'Zw': -0.226330011119, 'Zwdot': -0.0019117144823, 'Zq': -0.930575924794, 'Mu': 0.00138144844167, 'Mw': -0.00193058938916, 'Mwdot': -0.000724917912802, 'Mq': -0.352872337037}),
    ("acc", 12): (110.06211321609376, {'Xu': -0.0265536383714, 'Xw': 0.0553601012771, 'Zu': -0.0823016197617, 'Zw': -0.373751240853, 'Zwdot': -0.000475930090054, 'Zq': -1.7006026068, 'Mu': 0.00297511706256, 'Mw': -0.000952281869122, 'Mwdot': -0.000180333976742, 'Mq': -0.644372856441}),
    ("acc", 20): (175.08259379304013, {'Xu': -0.042654027507, 'Xw': 0.0589954000084, 'Zu': -0.114881094589, 'Zw': -0.599959572017, 'Zwdot': -0.00181119238436, 'Zq': -2.70910131493, 'Mu': 0.000850242390397, 'Mw': -0.013964152845, 'Mwdot': -0.000687660250265, 'Mq': -1.02857173103}),
    ("steady", 0): (0.0, {'Xu': -0.0259231476506, 'Xw': 0.0, 'Zu': -0.0218421713559, 'Zw': -0.0282194349329, 'Zwdot': 0.0, 'Zq': 0.0, 'Mu': 0.000450462411884, 'Mw': 0.00489350223552, 'Mwdot': 0.0, 'Mq': -1.93842988352e-19}),
    ("steady", 3): (88.87257019438445, {'Xu': -0.0303792477997, 'Xw': 0.0336940548358, 'Zu': -0.0895810204646, 'Zw': -0.335627374177, 'Zwdot': -0.0021930622611, 'Zq': -1.38205829413, 'Mu': 0.000636572696353, 'Mw': -0.00803829348219, 'Mwdot': -0.000833065153013, 'Mq': -0.524994034048}),
    ("steady", 6): (176.84771923018843, {'Xu': -0.0349027432422, 'Xw': 0.0633764983477, 'Zu': -0.142660883371, 'Zw': -0.661574417298, 'Zwdot': -0.00218096300338, 'Zq': -2.74913314729, 'Mu': 0.00275038526074, 'Mw': -0.0307325628162, 'Mwdot': -0.000828137911177, 'Mq': -1.04387895223}),
}


@pytest.fixture(scope="module")
def accel(accelerating):
    """The accelerating transition (tests/conftest.py)."""
    return accelerating


@pytest.fixture(scope="module")
def steady(steady_coarse):
    """This file's nonaccelerating transition: the 50 ft/s one (tests/conftest.py)."""
    return steady_coarse


def test_longitudinal_derivatives_unchanged_by_the_lateral_model_regression_bound(accel, steady):
    """Regression bound: the longitudinal numbers are what they were, to round-off.

    Tolerance 1e-6 relative (and 1e-12 absolute): the trimmed (nonaccelerating) points are
    unchanged to 1e-11; the flown transition carries the tiny off-plane motion JSBSim's
    rotating Earth gives a symmetric flight (v of about 0.015 ft/s, bank 0.03 deg), to which
    the lateral model and the lateral hold now respond; its effect on the longitudinal state
    is second order (of (v/V)^2, about 1e-8) and moves the sampled point by 1e-7 kt."""
    for (kind, i), (V, before) in BEFORE_LATERAL.items():
        p = (accel if kind == "acc" else steady).points[i]
        assert p.V_kts == pytest.approx(V, rel=1e-6, abs=1e-6)
        now = asdict(p.derivs[("jsbsim", "body_cg")])
        for k, v in before.items():
            assert now[k] == pytest.approx(v, rel=1e-6, abs=1e-12), f"{kind} point {i}, {k}: {now[k]!r} was {v!r}"


def test_primed_derivatives_solve_the_coupled_roll_yaw_equations():
    """Etkin & Reid's primed derivatives are the solution of I_x pdot - I_xz rdot = L,
    -I_xz pdot + I_z rdot = N: checked against numpy's solve with a non-zero I_xz (the
    model's is 0)."""
    rng = np.random.default_rng(8)
    J = rng.normal(size=(3, 4)) * [[100.0], [5000.0], [8000.0]]
    Ix, Iz, Ixz = 4120.0, 27760.0, 900.0
    ld = primed(J, 404.0, Ix, Iz, Ixz)
    sol = np.linalg.solve([[Ix, -Ixz], [-Ixz, Iz]], J[1:])
    assert np.allclose([ld.Lv, ld.Lp, ld.Lr, ld.Lphi], sol[0], rtol=1e-12)
    assert np.allclose([ld.Nv, ld.Np, ld.Nr, ld.Nphi], sol[1], rtol=1e-12)
    assert ld.Yv == J[0, 0] / 404.0


def test_lateral_control_derivatives_in_the_hover_by_hand(fdm, data):
    """In the hover only the puffers act: L'_aileron = the roll puffers' maximum moment
    (a couple, no side force) and N'_rudder = -the yaw puffer's, each times the bleed
    relative to the Fig. 11 RPM's (1 at 95 % RPM with the nozzles above 20 deg: thesis
    Sec. III), over I_xx and I_zz (I_xz = 0). The yaw puffer's force is the moment over
    its arm from the CG, so Y_rudder = N_rudder I_zz / arm / m. Tolerance 1e-6: the
    differences of linear laws."""
    from pyanalysis.fdm.lateral_linearize import lateral_control_matrix
    s = FlightState(theta_deg=6.0, nozzle_deg=84.0, stick_in=-0.5, rpm_pct=95.0)
    B = lateral_control_matrix(fdm, s)
    apply_state(fdm, s)
    Ixx, Izz = fdm["inertia/ixx-slugs_ft2"], fdm["inertia/izz-slugs_ft2"]
    assert fdm["inertia/ixz-slugs_ft2"] == 0.0
    assert B[1, 0] == pytest.approx(fdm["rcs/roll-moment-max-lbft"] / Ixx, rel=1e-6)
    assert B[0, 0] == pytest.approx(0.0, abs=1e-9)
    assert B[2, 1] == pytest.approx(-fdm["rcs/yaw-moment-max-lbft"] / Izz, rel=1e-6)
    assert B[3].tolist() == [0.0, 0.0]


def _approximations(ld: LateralDerivatives, u0: float, A: np.ndarray) -> dict:
    """The classical approximations (Etkin & Reid, Sec. 6.9): roll subsidence L_p; the
    Dutch roll of sideslip and yaw alone, lambda^2 - (Y_v + N_r) lambda + Y_v N_r - N_v (Y_r - u0)
    = 0; the spiral -E/D from the last two coefficients of the characteristic quartic (the
    Routh discriminant's E: the spiral is stable when E > 0)."""
    c = np.poly(A)
    D, E = c[3], c[4]
    dr = np.roots([1.0, -(ld.Yv + ld.Nr), ld.Yv * ld.Nr - ld.Nv * (ld.Yr - u0)])
    return {"roll": ld.Lp, "spiral": -E / D, "dutch_roll": dr[np.argmax(dr.imag)], "E": E}


# Bands, argued from what each approximation leaves out:
# - roll subsidence ~ L_p leaves out the roll's coupling with sideslip and yaw through L_v
#   and L_r; with |L_p| several times the other roots' magnitudes the error is of the order
#   of the L_r N_p / L_p^2 and L_v terms, a few per cent: 15 %.
# - the spiral -E/D is the first term of the small-root expansion of the quartic; its error
#   is of the order of the spiral root over the next root, for a spiral separated from the
#   rest: 30 %.
# - the two-degree-of-freedom Dutch roll leaves out roll and bank, which for a wing with a
#   strong dihedral effect shifts its frequency by tens of per cent (Etkin & Reid call it
#   poor for such aircraft): natural frequency within 30 %, and the same sign of damping.
ROLL_BAND, SPIRAL_BAND, DUTCH_ROLL_FREQ_BAND = 0.15, 0.30, 0.30

VARIANTS = {"independent": {}}
"""The data set at 200 kt. (A variant with 2.5 times the fin stood in for a weathercock-stable
aircraft while the fin was the exposed panel alone; with the panel Datcom defines, issue 17,
the data set itself is.)"""


@pytest.fixture(scope="module")
def at_200kt(accel):
    from pyanalysis.model import load_fdm
    fdm = load_fdm()
    p = min(accel.points, key=lambda q: abs(q.target_kts - 200.0))
    assert abs(p.V_kts - 200.0) < 1.0
    out = {}
    for name, extra in VARIANTS.items():
        s = replace(p.state, extra=extra)
        ld = lateral_derivatives(fdm, s)
        g = fdm["accelerations/gravity-ft_sec2"]
        A = lateral_matrix(ld, s.u_fps, s.w_fps, np.radians(s.theta_deg), g)
        out[name] = (ld, s, A, dict((n, lam) for lam, n in classify_lateral(A, p.V_kts) if lam.imag >= 0))
    return out


SEPARATION_PREMISE = ("the roll-subsidence and residualized-roll approximations assume the roll "
                      "separated from the Dutch roll (|L_p| several times omega_d); with Datcom 7.1.2.2's roll "
                      "damping (issue 25: C_l_p -0.28 per rad against strip theory's -0.43) L_p is -1.3 1/s "
                      "against a Dutch roll near 1.9 rad/s at 200 kt, and the modes couple: the premise fails "
                      "(test_roll_and_dutch_roll_are_not_separated_at_200kt measures it)")


def test_roll_and_dutch_roll_are_not_separated_at_200kt(at_200kt):
    """Why the two approximations below are strict xfails: |L_p|/omega_d, which they need
    several times 1, is under 1 at 200 kt."""
    ld, s, A, modes = at_200kt["independent"]
    assert abs(ld.Lp) / abs(modes["dutch_roll"]) < 1.0


@pytest.mark.xfail(strict=True, reason=SEPARATION_PREMISE)
@pytest.mark.parametrize("variant", list(VARIANTS))
def test_roll_subsidence_at_200kt_is_L_p(at_200kt, variant):
    ld, s, A, modes = at_200kt[variant]
    approx = _approximations(ld, s.u_fps, A)["roll"]
    got = modes["roll_subsidence"].real
    assert abs(got - approx) <= ROLL_BAND * abs(approx), f"roll subsidence {got:.4f} 1/s, L_p {approx:.4f} 1/s"


@pytest.mark.parametrize("variant", list(VARIANTS))
def test_spiral_at_200kt_is_minus_E_over_D(at_200kt, variant):
    ld, s, A, modes = at_200kt[variant]
    ap = _approximations(ld, s.u_fps, A)
    got = modes["spiral"].real
    assert np.sign(got) == -np.sign(ap["E"]), f"spiral {got:.4f} 1/s, Routh E {ap['E']:.4g}"
    assert abs(got - ap["spiral"]) <= SPIRAL_BAND * abs(ap["spiral"]), f"spiral {got:.4f}, -E/D {ap['spiral']:.4f}"


@pytest.mark.parametrize("variant", list(VARIANTS))
def test_dutch_roll_at_200kt_from_N_v_N_r_Y_v(at_200kt, variant):
    ld, s, A, modes = at_200kt[variant]
    ap = _approximations(ld, s.u_fps, A)["dutch_roll"]
    got = modes["dutch_roll"]
    assert ap.imag > 0, f"the approximation gives no oscillation: {ap}"
    assert abs(abs(got) - abs(ap)) <= DUTCH_ROLL_FREQ_BAND * abs(ap), f"Dutch roll {got:.4f}, approximation {ap:.4f}"
    assert np.sign(got.real) == np.sign(ap.real), f"Dutch roll {got:.4f}, approximation {ap:.4f}"


# The residualized-roll approximation (added after the two-degree-of-freedom one missed):
# the roll subsidence taken as instantaneous (pdot = 0, so p = -(L_v v + L_r r + L_phi phi)/L_p),
# leaving (v, r, phi): its complex pair is the Dutch roll, its real root the spiral. It leaves
# out only the roll mode's lag, 1/|L_p| = 0.5 s against a Dutch roll of about 1 rad/s: an
# error of the order of (omega/L_p)^2 = 0.3 of the roll coupling's effect (36 % above),
# about 10 %: 15 %.
RESIDUALIZED_BAND = 0.15


@pytest.mark.xfail(strict=True, reason=SEPARATION_PREMISE)
@pytest.mark.parametrize("variant", list(VARIANTS))
def test_dutch_roll_at_200kt_with_the_roll_residualized(at_200kt, variant):
    ld, s, A, modes = at_200kt[variant]
    keep = [0, 2, 3]
    Ar = A[np.ix_(keep, keep)] - np.outer(A[keep, 1], A[1, keep]) / A[1, 1]
    lam = np.linalg.eigvals(Ar)
    ap = lam[np.argmax(lam.imag)]
    got = modes["dutch_roll"]
    assert ap.imag > 0, f"no oscillation in the residualized model: {lam}"
    assert abs(got - ap) <= RESIDUALIZED_BAND * abs(ap), f"Dutch roll {got:.4f}, residualized {ap:.4f}"


def test_fisher_laterally_unstable_at_low_speed(accel):
    """Thesis line 1269: "I. A. Fisher has indicated that the P-1127 is laterally unstable at
    low speeds (Ref 8:4)." The model: along the accelerating transition, below 30 kt (the
    speed Fisher divides the regimes at, thesis line 1231), every point has a lateral root
    with a positive real part."""
    low = [p for p in accel.points if p.V_kts < 30.0]
    assert low
    for p in low:
        worst = max(lam.real for lam, _ in p.lateral["jsbsim"][1])
        assert worst > 0.0, f"{p.V_kts:.0f} kt: lateral roots all stable ({worst:.4f} 1/s)"


def test_every_point_of_both_transitions_has_its_lateral_linearization(accel, steady):
    for tr in (accel, steady):
        for p in tr.points:
            ld, roots = p.lateral["jsbsim"]
            assert len(roots) == 4 and all(np.isfinite(lam) for lam, _ in roots)
            assert np.isfinite(list(ld.as_dict().values())).all()


def test_end_of_transition_lateral_modes(accel):
    """Issue 17's criterion, at the accelerating transition's end (nozzles at 0 deg): every
    lateral root stable, a Dutch roll of period 1.5-10 s and a roll subsidence faster than
    0.5 1/s (the bands the issue states)."""
    end = accel.points[-1]
    roots = end.lateral["jsbsim"][1]
    assert all(lam.real < 0 for lam, _ in roots), roots
    names = {n: lam for lam, n in roots if lam.imag >= 0}
    dr, roll = names["dutch_roll"], names["roll_subsidence"]
    assert 1.5 <= 2 * np.pi / dr.imag <= 10.0, dr
    assert roll.real < -0.5, roll
