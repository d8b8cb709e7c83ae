"""pyanalysis.fdm.fglinearization: JSBSim's own linearizer (jsbsim.FGLinearization) at level
trims of 100, 150, 200 kt, and the lateral roots against it.

An independent cross-check of the P.1127's longitudinal dynamics: the trims
use JSBSim's accelerations, the linear model JSBSim's own numerical
differentiation, converted to the body states (u, w, q, theta) of
``pyanalysis.stability``. Trims: flaps 50 deg, 500 ft, level, nozzle angle
``REFERENCE_NOZZLE_DEG`` (0 at 150 and 200 kt; 60 deg at 100 kt, where the
aircraft cannot fly level with the nozzles aft).

The lateral linearization against FGLinearization, where the latter works (the last
section). FGLinearization (states Vt, Alpha, Theta, Q, Beta, Phi, P, Psi, R, Latitude, Longitude,
Alt; ``pyanalysis.fdm.fglinearization`` describes it) differentiates JSBSim's accelerations
with JSBSim's own kinematics and gravity; the project's lateral model takes central
differences of the forces only and writes the kinematics and gravity out
(:mod:`pyanalysis.fdm.lateral_linearize`). The (Beta, P, R, Phi) block of FGLinearization's A is a
diagonal rescaling of the (v, p, r, phi) model (v = V cos(beta) d beta at beta = 0), so the
eigenvalues must agree. Compared at the level trims of the longitudinal cross-check (an
equilibrium: along the accelerating transition FGLinearization's beta_dot also carries
the reference flight's own acceleration, -v Vdot/V^2, which a quasi-steady linearization
leaves out, 0.07 1/s on the Dutch roll's real part at 40 kt).

Tolerance of the lateral roots: 3 % of each root's magnitude. What FGLinearization holds
fixed differs (it steps beta at constant Vt and alpha, moving u and w at second order; it
keeps the Earth's rotation and the heading and position states, which the 4-state model
drops), worth a few tenths of a per cent on the fast roots; the slow ones differ more in
relative terms (1.3 % on the 100 kt spiral, seen before the band was set, so this is partly
a regression bound).
"""

import math
from dataclasses import replace

import jsbsim
import numpy as np
import pytest

from pyanalysis.fdm.fglinearization import (
    ALPHADOT_IC,
    JSBSIM_UNITS,
    LONGITUDINAL_STATES,
    REFERENCE_NOZZLE_DEG,
    chain_term,
    jsbsim_longitudinal_A,
    va_to_body_jacobian,
)
from pyanalysis.fdm.lateral_linearize import lateral_derivatives, lateral_modes
from pyanalysis.model import FlightState, apply_state, load_fdm
from pyanalysis.errors import TrimError
from pyanalysis.fdm.trim import control_limits, level_trim, trim_residuals


SPEEDS = (100.0, 150.0, 200.0)
WING_BORNE = (150.0, 200.0)


@pytest.fixture(scope="module")
def lfdm():
    return load_fdm()


@pytest.fixture(scope="module")
def plain_fdm():
    return load_fdm()


@pytest.fixture(scope="module")
def trims(lfdm):
    return {V: level_trim(lfdm, V, REFERENCE_NOZZLE_DEG[V]) for V in SPEEDS}


@pytest.fixture(scope="module")
def lins(lfdm, trims):
    return {V: jsbsim_longitudinal_A(lfdm, s) for V, s in trims.items()}


def _pairs(ev):
    """Complex pairs (positive imaginary part), by ascending natural frequency."""
    ev = np.asarray(ev)
    assert np.all(np.abs(ev.imag) > 1e-6), f"not two complex pairs: {ev}"
    up = sorted(ev[ev.imag > 0], key=abs)
    assert len(up) == 2, f"not two complex pairs: {ev}"
    return up


def _va_dot(fdm):
    u, w = fdm["velocities/u-fps"], fdm["velocities/w-fps"]
    ud, wd = fdm["accelerations/udot-ft_sec2"], fdm["accelerations/wdot-ft_sec2"]
    return np.array([(u * ud + w * wd) / math.hypot(u, w), (u * wd - w * ud) / (u * u + w * w),
                     fdm["velocities/thetadot-rad_sec"], fdm["accelerations/qdot-rad_sec2"]])


def _state_va(s, x, adot=0.0):
    Vt, a, th, q = x
    return FlightState(u_fps=Vt * math.cos(a), w_fps=Vt * math.sin(a), theta_deg=math.degrees(th), q_rad_sec=q,
                       h_ft=s.h_ft, nozzle_deg=s.nozzle_deg, rpm_pct=s.rpm_pct, stick_in=s.stick_in, flaps=s.flaps,
                       extra={ALPHADOT_IC: adot})


def _x0(s):
    return np.array([s.V_fps, s.alpha_rad, math.radians(s.theta_deg), s.q_rad_sec])


# --- (a) the trims ---------------------------------------------------------

@pytest.mark.parametrize("V", SPEEDS)
def test_level_trim(lfdm, plain_fdm, trims, V):
    s = trims[V]
    assert s.theta_deg == pytest.approx(math.degrees(s.alpha_rad), abs=1e-9)  # gamma = 0
    assert s.V_fps == pytest.approx(V * 1.6878098571011957, rel=1e-12)
    for f in (lfdm, plain_fdm):
        assert np.max(np.abs(trim_residuals(f, s))) < 1e-6
        assert f["aero/airfoils-flying"] == 1.0
    for c in ("rpm_pct", "stick_in"):
        lo, hi = control_limits()[c]
        assert lo <= getattr(s, c) <= hi, c


@pytest.mark.parametrize("nozzle_deg", [0.0, 10.0])
def test_no_level_flight_at_100kt_with_nozzles_aft(lfdm, nozzle_deg):
    """At 100 kt, 50 deg flaps, wing lift (C_Lmax 1.04 x qbar S = 6500 lbf) plus the
    thrust's share at the stall cannot carry 12 400 lbf: no level trim."""
    with pytest.raises(TrimError, match="no level trim"):
        level_trim(lfdm, 100.0, nozzle_deg)


# --- FGLinearization: API, units, what it leaves behind --------------------

@pytest.mark.parametrize("V", SPEEDS)
def test_fglinearization_states_units_point(lins, trims, V):
    A, info = lins[V]
    s = trims[V]
    assert info.x_names[:4] == LONGITUDINAL_STATES and info.x_names[-1] == "Alt"
    assert len(info.x_names) == 12 and info.u_names == ("ThtlCmd", "DaCmd", "DeCmd", "DrCmd")
    for n in (*LONGITUDINAL_STATES, "Alt"):
        assert info.x_units[info.x_names.index(n)] == JSBSIM_UNITS[n]
    # The linearization point is the trim, in ft/s, rad, rad, rad/s, ft.
    np.testing.assert_allclose([info.x0[n] for n in (*LONGITUDINAL_STATES, "Alt")],
                               [*_x0(s), s.h_ft], rtol=1e-10, atol=1e-12)
    # theta_dot = q; h_dot = Vt sin(theta - alpha): the units are as named.
    np.testing.assert_allclose(info.A_va[2], [0, 0, 0, 1], atol=1e-9)
    np.testing.assert_allclose(info.alt_row, [0, -s.V_fps, s.V_fps, 0], rtol=1e-9, atol=1e-6)
    # Of its inputs (throttle, aileron, elevator, rudder norms) the aileron and rudder do not
    # reach the longitudinal rows; the elevator adds to the stick
    # (test_fglinearization_elevator_is_the_stick) and the throttle moves the engine speed
    # (50 % per unit), whose thrust, the nozzles short of vertical, pushes forward.
    # "Do not reach" to round-off, not to the bit: JSBSim's differences of accelerations of order
    # 1-10 per unit input leave entries near 1e-15 (a 3 % change of S_T gave -1e-15 and failed an
    # exact == 0). 1e-9 of the largest longitudinal entry is a million times that round-off and
    # far below any coupling a model change could make (a tip puffer's force not cancelling its
    # twin's, 219 lbf per unit aileron, would be about 1e-2 of it).
    B_long = info.B_full[:4]
    np.testing.assert_allclose(B_long[:, [1, 3]], 0.0, atol=1e-9 * np.max(np.abs(B_long)))
    assert info.B_full[0, 0] > 0.0
    # Dropped couplings are small: altitude (density gradient), lateral and Earth rotation.
    assert np.max(np.abs(info.alt_column)) < 2e-4
    assert info.lateral_coupling < 1e-3


@pytest.mark.parametrize("V", SPEEDS)
def test_fglinearization_leaves_fdm_as_it_was(lins, V):
    """Nothing watched (controls, nozzle, flaps, state, forces, accelerations, sim time)
    differs after FGLinearization; re-applying the trim restores it."""
    _, info = lins[V]
    assert info.changed == {}
    assert info.restored


@pytest.mark.parametrize("V", SPEEDS)
def test_fglinearization_against_direct_differences(lfdm, lins, trims, V):
    """JSBSim's block equals central differences of the FDM's own accelerations at
    the trim's RPM, stick, nozzle and flaps, but for d(alpha_dot)/dVt: FGStateSpace
    takes alpha_dot from the first of its two runs, where the Pegasus system
    (which JSBSim runs before FGAuxiliary) still sees the previous trial's airspeed,
    so the thrust's speed dependence is missing from that one entry."""
    s = trims[V]
    _, info = lins[V]
    x0 = _x0(s)
    steps = (1e-2, 1e-5, 1e-5, 1e-5)
    cols = []
    for i, h in enumerate(steps):
        e = np.eye(4)[i] * h
        apply_state(lfdm, _state_va(s, x0 + e))
        fp = _va_dot(lfdm)
        apply_state(lfdm, _state_va(s, x0 - e))
        cols.append((fp - _va_dot(lfdm)) / (2 * h))
    A_fd = np.column_stack(cols)
    scale = np.max(np.abs(A_fd), axis=1, keepdims=True)
    err = np.abs(info.A_va - A_fd) / scale
    err[1, 0] = 0.0
    assert np.max(err) < 1e-6

    def stale_alphadot(dV):
        apply_state(lfdm, s)
        Vt = s.V_fps + dV
        lfdm["ic/u-fps"], lfdm["ic/w-fps"] = Vt * math.cos(s.alpha_rad), Vt * math.sin(s.alpha_rad)
        lfdm.run_ic()
        return lfdm["aero/alphadot-rad_sec"]

    replica = (stale_alphadot(1e-2) - stale_alphadot(-1e-2)) / 2e-2
    assert info.A_va[1, 0] == pytest.approx(replica, rel=1e-6)
    apply_state(lfdm, s)


# --- (b) the conversion to body states -------------------------------------

def test_chain_term_is_the_chain_rule():
    """Analytic against numerical: for any smooth x_va_dot = g(x_va), the body rates
    T(x_va) g(x_va) have the Jacobian T G + C with C = chain_term at g(x0). Checked by
    central differences of T g on a nonlinear g (an accelerating point's magnitudes:
    Vt 150 ft/s, Vt_dot 20 ft/s^2). Tolerance 1e-7 of each row's scale: the
    differences' truncation error, h^2 = 1e-10 times the third derivatives, is far
    below it, and round-off, 1e-16 / h = 1e-11, too."""
    rng = np.random.default_rng(5)
    G = rng.normal(size=(4, 4)) * [[5.0], [0.02], [1.0], [0.5]]

    def g(x):
        return np.array([20.0, 0.01, 0.0, 0.0]) + G @ (x - x0) + 0.1 * np.sin(x - x0)

    def body_rates(x):
        return va_to_body_jacobian(x[0], x[1]) @ g(x)

    x0 = np.array([150.0, 0.2, 0.1, 0.0])
    h = 1e-5
    J = np.column_stack([(body_rates(x0 + h * e) - body_rates(x0 - h * e)) / (2 * h) for e in np.eye(4)])
    Vt_dot, alpha_dot = g(x0)[:2]
    analytic = va_to_body_jacobian(*x0[:2]) @ (G + 0.1 * np.eye(4)) + chain_term(x0[0], x0[1], Vt_dot, alpha_dot)
    scale = np.max(np.abs(J), axis=1, keepdims=True)
    assert np.max(np.abs(analytic - J) / scale) < 1e-7
    assert not np.any(chain_term(150.0, 0.2, 0.0, 0.0))  # 0 at an equilibrium


@pytest.fixture(scope="module")
def accelerating_points(accelerating):
    return {p.target_kts: p.state for p in accelerating.points if p.target_kts in (60.0, 100.0, 200.0)}


def _body_jacobian(fdm, s):
    """Central differences of the FDM's (udot, wdot, qdot, thetadot) in (u, w, q, theta)."""
    steps = {"u_fps": 1e-2, "w_fps": 1e-2, "q_rad_sec": 1e-5, "theta_deg": math.degrees(1e-5)}
    per_rad = {"theta_deg": math.degrees(1.0)}  # the state's theta is in deg, the Jacobian's per rad
    cols = []
    for name, h in steps.items():
        rates = []
        for sign in (1.0, -1.0):
            apply_state(fdm, replace(s, **{name: getattr(s, name) + sign * h}, extra={**s.extra, ALPHADOT_IC: 0.0}))
            rates.append(np.array([fdm["accelerations/udot-ft_sec2"], fdm["accelerations/wdot-ft_sec2"],
                                   fdm["accelerations/qdot-rad_sec2"], fdm["velocities/thetadot-rad_sec"]]))
        cols.append((rates[0] - rates[1]) / (2 * h) * per_rad.get(name, 1.0))
    return np.column_stack(cols)


@pytest.mark.parametrize("V", [60.0, 100.0, 200.0])
def test_conversion_is_exact_off_equilibrium(lfdm, accelerating_points, V):
    """At points of the accelerating transition (not equilibria: Vt_dot about 20 ft/s^2),
    FGLinearization's block, with its one stale entry (d(alpha_dot)/dVt, above) replaced by
    a central difference of the FDM's own alpha_dot, converted with the chain term,
    equals the FDM's own body-axis Jacobian (central differences of its accelerations in
    u, w, q, theta); without the chain term it does not. Tolerance 1e-7 of each row's
    scale: both are central differences of one smooth FDM, whose truncation error is of
    the order of (h/x)^2, (1e-2 ft/s / 100 ft/s)^2 = 1e-8 for u and w, (1e-5 rad)^2 for the
    angles, and whose round-off, 1e-16 |a| / h, is below 1e-12; the conversion adds
    round-off. A chain term wrong by 1 % in one entry, or the stale entry left in,
    moves some row by more than 1e-6 of its scale."""
    s = accelerating_points[V]
    _, info = jsbsim_longitudinal_A(lfdm, s, downwash_lag=False)
    A = info.A_va_static.copy()
    h = 1e-3

    def adot(Vt):
        apply_state(lfdm, replace(s, u_fps=Vt * math.cos(s.alpha_rad), w_fps=Vt * math.sin(s.alpha_rad),
                                  extra={**s.extra, ALPHADOT_IC: 0.0}))
        return _va_dot(lfdm)[1]

    A[1, 0] = (adot(s.V_fps + h) - adot(s.V_fps - h)) / (2 * h)
    T_inv = np.linalg.inv(info.T)
    fd = _body_jacobian(lfdm, s)
    scale = np.max(np.abs(fd), axis=1, keepdims=True)
    exact = (info.T @ A + info.C) @ T_inv
    similarity = info.T @ A @ T_inv
    assert np.max(np.abs(exact - fd) / scale) < 1e-7
    # the chain term is what closes it: without it an entry of the (u, w) block (X_u, X_w,
    # Z_u, Z_w: the ones it touches) is off by more than 1 % of itself
    uw = np.s_[:2, :2]
    assert np.max(np.abs(similarity[uw] - fd[uw]) / np.abs(fd[uw])) > 0.01
    apply_state(lfdm, s)


@pytest.mark.parametrize("V", SPEEDS)
def test_conversion_keeps_eigenvalues(lins, trims, V):
    A, info = lins[V]
    s = trims[V]
    ev_uw = np.sort_complex(np.linalg.eigvals(A))
    ev_va = np.sort_complex(np.linalg.eigvals(info.A_va))
    assert np.all(np.abs(ev_uw - ev_va) <= 1e-9 * np.abs(ev_va))
    # theta_dot = q in the body states too; the gravity terms are those of level flight.
    np.testing.assert_allclose(A[3], [0, 0, 1, 0], atol=1e-12)
    g_eff = -info.A_va[0, 2]                   # -dVt_dot/dtheta at gamma = 0: g plus F_I / m
    th = math.radians(s.theta_deg)
    assert A[0, 3] == pytest.approx(-g_eff * math.cos(th), rel=1e-6)
    assert A[1, 3] == pytest.approx(-g_eff * math.sin(th), rel=1e-6)


# --- (c) the modes ---------------------------------------------------------

@pytest.mark.parametrize("V", SPEEDS)
def test_two_stable_oscillations(lins, V):
    """Classical structure at all three speeds: a short period and a phugoid, both
    damped, well separated in frequency."""
    _, info = lins[V]
    ph, sp = _pairs(info.eig)
    assert sp.real < 0 and ph.real < 0
    assert abs(sp) > 5 * abs(ph)


def _jet_lift_fraction(fdm, s):
    """Share of the weight the jets carry: (T1 + T2) sin(thrust angle + theta) / W."""
    apply_state(fdm, s)
    T = fdm["propulsion/pegasus/thrust-cold-lbf"] + fdm["propulsion/pegasus/thrust-hot-lbf"]
    return T * math.sin(fdm["propulsion/pegasus/thrust-angle-rad"] + math.radians(s.theta_deg)) / fdm["inertia/weight-lbs"]


@pytest.mark.parametrize("V", WING_BORNE)
def test_phugoid_lanchester(lfdm, lins, trims, V):
    """Wing-borne (the jets carry < 10 % of the weight): the phugoid period is within
    20 % of Lanchester's sqrt(2) pi V / g. Lanchester assumes lift = weight, L ~ V^2 at
    constant alpha, no drag and no thrust change with speed; compressibility is nil
    here, but drag (50 deg flaps), the thrust's speed slope and the change of alpha
    move the period by a few to tens of per cent (7-11 % found)."""
    s = trims[V]
    _, info = lins[V]
    assert _jet_lift_fraction(lfdm, s) < 0.1
    ph, _ = _pairs(info.eig)
    period = 2 * math.pi / ph.imag
    g = -info.A_va[0, 2]
    lanchester = math.sqrt(2) * math.pi * s.V_fps / g
    assert period == pytest.approx(lanchester, rel=0.2)


def test_phugoid_partly_jet_borne_100kt(lfdm, lins, trims):
    """At 100 kt (nozzle 60 deg) the jets carry over half the weight, so Lanchester's
    premise (the wing's lift, growing as V^2, carries it all) fails and the phugoid is
    much slower than his period. The classical phugoid approximation with the model's
    own speed stiffness Z_u in place of Lanchester's -2 g / V, omega^2 = -g Z_u / u0,
    still gives it within 20 %."""
    s = trims[100.0]
    A, info = lins[100.0]
    assert _jet_lift_fraction(lfdm, s) > 0.5
    ph, _ = _pairs(info.eig)
    period = 2 * math.pi / ph.imag
    g = -info.A_va[0, 2]
    assert period > 1.5 * math.sqrt(2) * math.pi * s.V_fps / g
    u0 = s.u_fps
    Zu = A[1, 0]
    assert period == pytest.approx(2 * math.pi * math.sqrt(u0 / (-g * Zu)), rel=0.2)


# --- the downwash lag JSBSim's linearization point leaves out ---------------

@pytest.mark.parametrize("V", SPEEDS)
def test_downwash_lag_is_the_fixed_point(lfdm, lins, trims, V):
    """downwash_lag=True equals differences in which the alphadot fed to the tail is
    the state's own alpha_dot (iterated to its fixed point); it adds short-period
    damping (M_wdot) and leaves the phugoid nearly as it was."""
    s = trims[V]
    _, static = lins[V]
    _, lag = jsbsim_longitudinal_A(lfdm, s, downwash_lag=True)
    x0 = _x0(s)

    def consistent(x):
        adot = 0.0
        for _ in range(8):
            apply_state(lfdm, _state_va(s, x, adot))
            xd = _va_dot(lfdm)
            adot = xd[1]
        return xd

    # Only the alpha_dot feedback differs from the static block: difference it.
    steps = (1e-2, 1e-5, 1e-5, 1e-5)
    D = np.zeros((4, 4))
    for i, h in enumerate(steps):
        e = np.eye(4)[i] * h
        fix = consistent(x0 + e) - consistent(x0 - e)
        stat = []
        for sign in (1, -1):
            apply_state(lfdm, _state_va(s, x0 + sign * e))
            stat.append(_va_dot(lfdm))
        D[:, i] = (fix - (stat[0] - stat[1])) / (2 * h)
    err = np.abs((lag.A_va - static.A_va) - D) / np.max(np.abs(lag.A_va), axis=1, keepdims=True)
    assert np.max(err[:, 1:]) < 1e-6
    # The Vt column inherits JSBSim's stale d(alpha_dot)/dVt (10 % off at 100 kt,
    # see test_fglinearization_against_direct_differences) through the alpha_dot feedback.
    assert np.max(err[:, 0]) < 1e-4
    ph0, sp0 = _pairs(static.eig)
    ph1, sp1 = _pairs(lag.eig)
    assert sp1.real < sp0.real
    assert ph1.imag == pytest.approx(ph0.imag, rel=0.01)
    apply_state(lfdm, s)


def test_fdm_still_advances_after_fglinearization(lfdm, trims):
    """FGLinearization leaves JSBSim's integration suspended (dt = 0); the wrapper resumes it."""
    jsbsim_longitudinal_A(lfdm, trims[150.0])
    apply_state(lfdm, trims[150.0])
    lfdm.run()
    assert lfdm["simulation/sim-time-sec"] == pytest.approx(lfdm.get_delta_t()) and lfdm.get_delta_t() > 0


@pytest.mark.parametrize("V", SPEEDS)
def test_fglinearization_elevator_is_the_stick(lfdm, lins, trims, V):
    """FGLinearization's elevator column is the stick's control derivatives (central
    differences of JSBSim's forces, pyanalysis.fdm.linearize) in its states (Vt, alpha,
    theta, q), times d stick / d elevator-cmd-norm: the same direction (to 1e-3), and a
    scale between the map's two slopes, 4.547 and 8.661 in per unit (its step straddles
    the map's kink at 0)."""
    from pyanalysis.fdm.linearize import control_derivatives, linearize
    from pyanalysis.handling.statespace import input_matrix
    from pyanalysis.model import aircraft_data, stick_range_in

    _, info = lins[V]
    s = trims[V]
    d = aircraft_data(lfdm)
    b = input_matrix(linearize(lfdm, s, d), control_derivatives(lfdm, s, d))[:, 0]  # u, w, q, theta per in
    u0, w0, Vt = s.u_fps, s.w_fps, s.V_fps
    ours = np.array([(u0 * b[0] + w0 * b[1]) / Vt, (u0 * b[1] - w0 * b[0]) / Vt**2, b[3], b[2]])
    fg = info.B_full[:4][:, 2]
    scale = fg @ ours / (ours @ ours)
    assert np.linalg.norm(fg - scale * ours) <= 1e-3 * np.linalg.norm(fg)
    lo, hi = stick_range_in()
    assert min(-lo, hi) * (1 - 1e-3) <= scale <= max(-lo, hi) * (1 + 1e-3)


# --- the lateral roots against FGLinearization (pyanalysis.fdm.lateral_linearize) -----------


LATERAL = ("Beta", "P", "R", "Phi")


@pytest.mark.parametrize("V_kts", list(REFERENCE_NOZZLE_DEG), ids=lambda v: f"V={v:g}kt")
def test_lateral_roots_equal_fglinearization_at_level_trims(fdm, V_kts):
    s = level_trim(fdm, V_kts, REFERENCE_NOZZLE_DEG[V_kts])
    ld = lateral_derivatives(fdm, s)
    ours = np.sort_complex(np.array([lam for lam, _ in lateral_modes(ld, s, fdm["accelerations/gravity-ft_sec2"])]))
    theirs = _fglin_lateral(fdm, s)
    err = np.abs(theirs - ours) / np.maximum(np.abs(ours), SMALL_ROOT * np.abs(ours).max())
    assert err.max() < 0.03, f"ours {np.round(ours, 4)}, FGLinearization {np.round(theirs, 4)}"


SMALL_ROOT = 0.05
"""Roots under this fraction of the largest (the near-neutral spiral) are held to 3 % of it, not of
themselves: the spiral is the quartic's small root, E/D, a difference of products of the
derivatives that set the other roots, so the per-mille differences of the two linearizations'
entries (their steps: FGLinearization's fixed absolute ones, ours pyanalysis.fdm.lateral_linearize's)
move it by a per-mille of the spectrum, not of itself (at 100 kt, 0.0006 1/s on a spiral of
0.007 1/s, the largest root 1.4 1/s)."""


def _fglin_lateral(fdm, s):
    apply_state(fdm, s)
    dt = fdm.get_delta_t()
    lin = jsbsim.FGLinearization(fdm)
    if fdm.get_delta_t() == 0:  # FGLinearization leaves integration suspended
        fdm.set_dt(dt)
    names = list(lin.x_names)
    assert all(n in names for n in LATERAL), names
    A = np.array(lin.system_matrix, dtype=float)
    ix = [names.index(n) for n in LATERAL]
    return np.sort_complex(np.linalg.eigvals(A[np.ix_(ix, ix)]))


@pytest.mark.slow
def test_lateral_roots_equal_fglinearization_along_the_nonaccelerating_transition(fdm, steady):
    """Every point of the nonaccelerating transition above 30 kt is a level trim, an
    equilibrium, where FGLinearization works (below 30 kt its alpha and beta, angles of a
    small airspeed, are ill-conditioned): the lateral roots of each point against it, to the
    3 % argued above (the issue's cross-check at every point; along the accelerating
    transition the reference flight's acceleration enters FGLinearization's beta_dot). A slow
    root's relative error means little: each root within 3 % of its magnitude plus the
    model's neutral threshold (1e-3 1/s, pyanalysis.fdm.lateral_linearize.NEUTRAL_PER_SEC; the spiral
    differs by 5e-4 1/s at 41 kt, 11 % of itself, from what FGLinearization holds fixed)."""
    from pyanalysis.fdm.lateral_linearize import NEUTRAL_PER_SEC
    checked = 0
    for p in steady.points:
        if p.V_kts <= 30.0:
            continue
        ours = np.sort_complex(np.array([lam for lam, _ in p.lateral["jsbsim"][1]]))
        theirs = _fglin_lateral(fdm, p.state)
        assert np.all(np.abs(theirs - ours) <= 0.03 * np.abs(ours) + NEUTRAL_PER_SEC), \
            (p.V_kts, np.round(ours, 4), np.round(theirs, 4))
        checked += 1
    assert checked >= 15
