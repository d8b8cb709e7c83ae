"""pyanalysis.handling.lateral_sas: the roll and yaw augmentation, its design and its gains.

What is checked, and where each expectation comes from (the module's documented design rule and
targets, worked out independently here):

* the closed loop of :func:`closed_loop_matrix` with :func:`axis_gains` on an airframe made up here
  whose roll and yaw are uncoupled: its eigenvalues (numpy.linalg.eigvals) are the roots of the
  characteristic polynomials derived by hand from the documented control laws,
  s^3 + 2 zeta w s^2 + w^2 s + w^3/5 for each axis (the integrator a factor 5 below), at
  ``ROLL_POLES`` and ``YAW_POLES``; without the integrators exactly the targets' (w, zeta);
* the lateral-acceleration feedback: the closed loop's N'_v is ``NV_TARGET`` (N'_v + N'_dr K_ay
  Y_v, worked out), capped at ``KAY_MAX``; with a pedal that makes side force, the loop algebraic
  in the pedal is solved: the pedal the closed loop applies satisfies the documented law at a
  random state;
* the heading hold's fade between ``HEADING_HOLD_KTS`` and the five-state loop without it;
* :func:`gains_at`: bilinear interpolation, held at the ends, by hand on a made-up schedule;
* :func:`design`: the documented floor (at 0 kt with the nozzles aft the puffers have no bleed,
  so the roll gain is that of ``POWER_FLOOR`` of the hover's power: 4 times);
* :func:`write_xml`: the tables read back with xml.etree, to the five figures written;
* bad input: control powers of the wrong sign (a ModelError).
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from types import SimpleNamespace

import numpy as np
import pytest

from pyanalysis.handling import lateral_sas as L

THETA = math.radians(6.0)   # the transitions' attitude
LDA, NDR = 1.2, -0.3        # made-up control powers, per unit stick and pedal (right signs)


def _airframe(Lp=-0.4, Nr=-0.15, Yv=-0.03, Nv=0.01):
    """Uncoupled roll and yaw (v is driven by the bank alone): A, B, the derivatives."""
    A = np.zeros((4, 4))
    A[0, 3] = 32.174 * math.cos(THETA)
    A[1, 1], A[2, 2] = Lp, Nr
    A[3, 1], A[3, 2] = 1.0, math.tan(THETA)
    B = np.zeros((4, 2))
    B[1, 0], B[2, 1] = LDA, NDR
    return A, B, SimpleNamespace(Lp=Lp, Nr=Nr, Yv=Yv, Nv=Nv)


def _cubic(w, z):
    return np.roots([1.0, 2 * z * w, w * w, w ** 3 / L.INTEGRATOR_DECADE])


def test_closed_loop_roots_are_the_designed_polynomials():
    """The hover (heading hold on), roll and yaw uncoupled: roll p_dot = L_p p + L_da stick with
    stick = -(K_phi phi + K_p p + K_iphi int phi) gives s^3 + (K_p L_da - L_p) s^2 + K_phi L_da s +
    K_iphi L_da; yaw r_dot = N_r r + N_dr pedal, pedal = K_psi psi + K_r r + K_ipsi int psi,
    psi_dot = r/cos theta, gives s^3 - (N_r + N_dr K_r) s^2 - (N_dr/cos theta)(K_psi s + K_ipsi). With
    the design rule both are s^3 + 2 zeta w s^2 + w^2 s + w^3/5 at the targets (derived by hand);
    the side velocity, driven by the bank only, adds a root at 0. The 7x7 loop's eigenvalues by
    numpy against these roots: round-off (1e-9)."""
    A, B, ld = _airframe()
    g = L.axis_gains(ld, B, THETA, 0.0)
    Ac = L.closed_loop_matrix(A, B, g, THETA)
    assert Ac.shape == (7, 7)
    want = np.concatenate([[0.0], _cubic(*L.ROLL_POLES), _cubic(*L.YAW_POLES)])
    got = np.linalg.eigvals(Ac)
    key = lambda x: (round(x.real, 6), round(x.imag, 6))  # noqa: E731
    assert np.allclose(sorted(got, key=key), sorted(want, key=key), atol=1e-9)


def test_without_integrators_the_loops_are_at_the_targets():
    """The integral gains set to 0: each axis is second order at the documented (w, zeta), roll
    (2.5 rad/s, 0.8), zeta w = 2.0 1/s (MIL-F-8785C 3.3.1.4, Level 1 from 0.5), heading
    (1 rad/s, 0.8): |s| = w and -Re s/|s| = zeta of each pair (round-off)."""
    assert L.ROLL_POLES[0] * L.ROLL_POLES[1] == pytest.approx(2.0)
    A, B, ld = _airframe()
    g = {**L.axis_gains(ld, B, THETA, 0.0), "Kiphi": 0.0, "Kipsi": 0.0}
    lam = np.linalg.eigvals(L.closed_loop_matrix(A, B, g, THETA))
    pairs = sorted((x for x in lam if x.imag > 1e-9), key=abs)
    assert len(pairs) == 2
    for s, (w, z) in zip(pairs, (L.YAW_POLES, L.ROLL_POLES)):
        assert abs(s) == pytest.approx(w, rel=1e-9) and -s.real / abs(s) == pytest.approx(z, rel=1e-9)


def test_lateral_acceleration_raises_nv_to_the_target():
    """Where N'_v is below ``NV_TARGET`` and Y_v < 0, pedal K_ay a_y adds N'_dr K_ay Y_v to N'_v: the
    closed loop's r-row, v-column element (pedal without side force) is the target exactly; a
    stiffness far below asks for more than ``KAY_MAX`` and gets the cap; one above the target
    gets no feedback."""
    A, B, ld = _airframe(Yv=-0.06, Nv=0.001)
    A[0, 0], A[2, 0] = ld.Yv, ld.Nv
    g = L.axis_gains(ld, B, THETA, 0.0)
    assert 0 < g["Kay"] < L.KAY_MAX
    assert g["Kay"] == pytest.approx((L.NV_TARGET - ld.Nv) / (NDR * ld.Yv), rel=1e-12)
    assert L.closed_loop_matrix(A, B, g, THETA)[2, 0] == pytest.approx(L.NV_TARGET, rel=1e-12)
    _, _, far = _airframe(Nv=-0.1)
    assert L.axis_gains(far, B, THETA, 0.0)["Kay"] == L.KAY_MAX
    _, _, stiff = _airframe(Nv=0.01)
    assert L.axis_gains(stiff, B, THETA, 0.0)["Kay"] == 0.0


def test_the_pedal_solves_its_algebraic_loop():
    """With a pedal that makes side force (B[0,1] != 0) the feedback a_y depends on the pedal
    itself. At a random state of the closed loop, with the reference speeds u0 = 100, w0 = 10
    ft/s: the pedal the loop applies (read back from its r row) equals K_psi psi + K_r r + K_ipsi
    int psi + K_ay a_y, with a_y the accelerometer's specific force v_dot + u0 r - w0 p -
    g cos(theta) phi (the module's definition) of that same state: round-off."""
    rng = np.random.default_rng(7)
    A, B, ld = _airframe(Nv=-0.004)
    u0, w0, g0 = 100.0, 10.0, 32.174
    A[0] = [ld.Yv, 0.05 + w0, 0.2 - u0, g0 * math.cos(THETA) + 0.1]
    A[2, 0] = ld.Nv
    B[0] = [0.02, 0.8]
    gains = L.axis_gains(ld, B, THETA, 0.0)
    Ac = L.closed_loop_matrix(A, B, gains, THETA, u0_fps=u0, w0_fps=w0, g_fps2=g0)
    x = rng.normal(size=7)
    xdot = Ac @ x
    v, p, r, phi, psi, iphi, ipsi = x
    stick = -(gains["Kphi"] * phi + gains["Kp"] * p + gains["Kiphi"] * iphi)
    pedal = (xdot[2] - A[2] @ x[:4] - B[2, 0] * stick) / B[2, 1]
    ay = xdot[0] + u0 * r - w0 * p - g0 * math.cos(THETA) * phi
    want = gains["Kpsi"] * psi + gains["Kr"] * r + gains["Kipsi"] * ipsi + gains["Kay"] * ay
    assert pedal == pytest.approx(want, rel=1e-10)


def test_the_heading_hold_fades_out_and_leaves_a_five_state_loop():
    """The heading gain is full below 60 kt, half at 80 kt (linear between ``HEADING_HOLD_KTS``),
    none from 100 kt; without it the loop has the five states (v, p, r, phi, int e_phi)."""
    A, B, ld = _airframe()
    k = {V: L.axis_gains(ld, B, THETA, V)["Kpsi"] for V in (0.0, 60.0, 80.0, 100.0, 150.0)}
    assert k[60.0] == k[0.0] > 0
    assert k[80.0] == pytest.approx(0.5 * k[0.0], rel=1e-12)
    assert k[100.0] == 0.0 and k[150.0] == 0.0
    assert L.closed_loop_matrix(A, B, L.axis_gains(ld, B, THETA, 150.0), THETA).shape == (5, 5)


def test_control_powers_of_the_wrong_sign_are_refused():
    """Bad input: a rolling power L'_da < 0 or a yawing power N'_dr > 0 (the gains' signs would
    destabilize) is refused with a ModelError (a design that cannot be made, pyanalysis.errors)
    naming the speed."""
    from pyanalysis.errors import ModelError
    _, B, ld = _airframe()
    for i, j, value in ((1, 0, -1.2), (2, 1, 0.3)):
        bad = B.copy()
        bad[i, j] = value
        with pytest.raises(ModelError, match="wrong sign at 40 kt"):
            L.axis_gains(ld, bad, THETA, 40.0)


def _made_up_schedule():
    return L.LateralSchedule((0.0, 20.0), (0.0, 10.0), {k: ((1.0, 2.0), (3.0, 5.0)) for k in L.GAINS})


def test_gains_at_is_bilinear_and_held_at_the_ends():
    """On a made-up 2 x 2 schedule (1, 2; 3, 5): the middle is the mean of the corners, 2.75;
    (5 kt, 10 deg) is 2 + 0.25 (5 - 2) = 2.75 too; beyond the grid the edge value is held (the
    tables' ends in JSBSim): (30 kt, -5 deg) gives the (20 kt, 0 deg) corner, 3."""
    s = _made_up_schedule()
    assert L.gains_at(s, 10.0, 5.0)["Kphi"] == pytest.approx(2.75, rel=1e-12)
    assert L.gains_at(s, 5.0, 10.0)["Kr"] == pytest.approx(2.75, rel=1e-12)
    assert L.gains_at(s, 30.0, -5.0)["Kay"] == pytest.approx(3.0, rel=1e-12)


def test_design_floors_the_power_with_the_nozzles_aft_in_the_hover(fdm):
    """The documented floor: at 0 kt with the nozzles aft (0 deg) the puffers have no bleed and no
    airspeed moves the ailerons, so the roll gain is designed for ``POWER_FLOOR`` of the hover's
    power at full bleed (the 20 deg column, the floor's reference): K_phi there is 1/0.25 = 4
    times the 20 deg one (K_phi = w^2/L'_da; round-off)."""
    s = L.design(fdm)
    assert s.V_kts == L.GRID_V_KTS and s.nozzle_deg == L.GRID_NOZZLE_DEG
    kphi = s.gains["Kphi"][0]
    assert kphi[0] == pytest.approx(kphi[-1] / L.POWER_FLOOR, rel=1e-9)


def test_write_xml_tables_read_back(tmp_path):
    """The written system, read back with xml.etree: one table per gain, on the documented
    property, against true airspeed (rows) and nozzle angle (columns), holding the schedule's
    breakpoints and values to the five figures written; the engage switch off by default."""
    s = L.LateralSchedule((0.0, 20.0, 40.0), (0.0, 10.0, 20.0),
                          {k: tuple(tuple(1.2345678 * (i + 1) + j for j in range(3)) for i in range(3))
                           for k in L.GAINS})
    root = ET.parse(L.write_xml(s, tmp_path / "sas.xml")).getroot()
    assert root.tag == "system"
    props = {p.text.strip(): p.get("value") for p in root.iter("property") if p.get("value") is not None}
    assert props["sas/lateral-engage"] == "0"
    tables = {f.get("name"): f for f in root.iter("fcs_function")}
    for k, prop in L.GAIN_PROPERTIES.items():
        t = tables[prop].find("function/table")
        assert [v.text for v in t.findall("independentVar")] == ["velocities/vtrue-kts", "fcs/nozzle-pos-deg"]
        rows = [[float(x) for x in ln.split()] for ln in t.find("tableData").text.strip().splitlines()]
        assert rows[0] == list(s.nozzle_deg)
        assert [r[0] for r in rows[1:]] == list(s.V_kts)
        assert np.allclose([r[1:] for r in rows[1:]], s.gains[k], rtol=5e-5), k
