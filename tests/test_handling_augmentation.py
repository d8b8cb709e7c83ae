"""Issue 26: the augmentation a pilot flies with (pitch SAS and attitude command, roll and yaw
SAS, vertical-speed command), judged on the linear models along both transitions, the hover's
bandwidths, and JSBSim with the XML's loops answering as designed.
"""

import math

import numpy as np
import pytest

from pyanalysis.handling.augmentation import augmented_roots, bandwidth_of, hover_bandwidth
from pyanalysis.handling import lateral_sas as L


@pytest.fixture(scope="module")
def fdm():
    from pyanalysis.model.state import load_fdm
    return load_fdm()


@pytest.mark.parametrize("which", ["accelerating", "steady"])
def test_every_augmented_root_is_stable_along_both_transitions(request, fdm, which):
    """The issue's judgement: with the augmentation, every longitudinal root (pitch SAS, its
    integrator, the vertical-speed command) and every lateral root (roll and yaw SAS) at every
    point of each transition has a negative real part. A strict bound, no band: 0 is the
    boundary of stability, and the heading's neutral root is left out only where the heading
    hold is off (pyanalysis.handling.lateral_sas.closed_loop_matrix)."""
    tr = request.getfixturevalue(which)
    for r in augmented_roots(tr, fdm):
        assert r["longitudinal"].real.max() < 0.0, (which, r["V_kts"], r["longitudinal"])
        assert r["lateral"].real.max() < 0.0, (which, r["V_kts"], r["lateral"])


def test_lateral_design_places_the_hover_roll_and_heading_loops():
    """The per-axis rule against the characteristic polynomial solved by numpy: with the
    hover's numbers (L'_da 1.21, N'_dr -0.288 per unit, L'_p -0.5, N'_r -0.2 1/s, typed here),
    s^2 + (K_p L'_da - L'_p) s + K_phi L'_da has the roll poles (2.5 rad/s, 0.8), and
    s^2 - (N'_r + N'_dr K_r) s - N'_dr K_psi / cos(theta) the heading's (1 rad/s, 0.8)."""
    class LD:
        Lp, Nr, Yv, Nv = -0.5, -0.2, -0.03, -0.004
    B = np.zeros((4, 2))
    B[1, 0], B[2, 1] = 1.21, -0.288
    th = math.radians(6.0)
    g = L.axis_gains(LD, B, th, 0.0)
    for roots, (w, z) in ((np.roots([1.0, g["Kp"] * 1.21 + 0.5, g["Kphi"] * 1.21]), L.ROLL_POLES),
                          (np.roots([1.0, -(-0.2 - 0.288 * g["Kr"]), 0.288 * g["Kpsi"] / math.cos(th)]), L.YAW_POLES)):
        assert np.allclose(sorted(abs(roots)), [w, w], rtol=1e-9)
        assert np.allclose(-roots.real / abs(roots), z, rtol=1e-9)


def test_lateral_sas_xml_is_the_design_bookkeeping(fdm):
    """Bookkeeping: systems/P1127-lateral-sas.xml holds what pyanalysis.handling.lateral_sas
    designs from this model (python -m pyanalysis lateral-sas writes it), to the 5 figures it
    writes."""
    from pyanalysis.model import xml_table2d
    s = L.design(fdm)
    for k, prop in L.GAIN_PROPERTIES.items():
        _, _, V, n, got = xml_table2d(prop)
        assert np.allclose(V, s.V_kts) and np.allclose(n, s.nozzle_deg), "run python -m pyanalysis lateral-sas"
        want = np.array(s.gains[k])
        assert np.allclose(got, want, rtol=1e-4, atol=1e-4 * max(1.0, np.abs(want).max())), k


def test_bandwidth_of_a_second_order_attitude_answer():
    """ADS-33's phase bandwidth against the analytic one: omega^2/(s^2 + 2 zeta omega s +
    omega^2) reaches -135 deg at x = omega (zeta + sqrt(zeta^2 + 1)) and never -180 deg (no
    gain bandwidth, no phase delay); with a pure delay tau (Pade, 8th order) it reaches -180
    deg and tau_p is tau plus the lag's own excess over 180 deg at 2 omega_180, computed here
    from the formula."""
    import control
    w, z = 2.5, 0.8
    sys = control.tf([w * w], [1.0, 2 * z * w, w * w])
    b = bandwidth_of(sys, "test")
    assert b.phase_rad_s == pytest.approx(w * (z + math.sqrt(z * z + 1.0)), rel=2e-3)  # the grid's spacing
    assert math.isnan(b.gain_rad_s) and math.isnan(b.phase_delay_s)
    tau = 0.1
    d = sys * control.tf(*control.pade(tau, 8))
    b = bandwidth_of(d, "test")
    phase = lambda x: -math.degrees(math.atan2(2 * z * w * x, w * w - x * x)) - math.degrees(x * tau)
    from scipy.optimize import brentq
    w180 = brentq(lambda x: phase(x) + 180.0, 0.5, 20.0)
    tau_p = -math.radians(phase(2 * w180) + 180.0) / (2 * w180)
    assert b.phase_delay_s == pytest.approx(tau_p, rel=0.02)  # the grid and the Pade's fit at 2 omega_180


def test_hover_bandwidths_are_reported_in_each_axis(fdm, accelerating):
    """The hover's attitude bandwidth and phase delay, pitch, roll and yaw: values, no level
    (no V/STOL criterion is readable here). What is checked is what the design sets: each
    bandwidth at least its loop's natural frequency less a third (the roll loop's 2.5 rad/s, the
    heading's 1 rad/s, the pitch stiffness's 3 rad/s; the -135 deg phase of a well damped pair
    lies above its natural frequency), and each phase delay under 3 frames (a frame's delay,
    no more lag in the loops)."""
    b = {x.axis: x for x in hover_bandwidth(accelerating.points[0], fdm)}
    assert set(b) == {"pitch", "roll", "yaw"}
    for axis, w in (("pitch", 3.0), ("roll", L.ROLL_POLES[0]), ("yaw", L.YAW_POLES[0])):
        assert b[axis].bandwidth_rad_s >= w * 2.0 / 3.0, b[axis]
        assert 0.0 < b[axis].phase_delay_s < 3.0 / 120.0, b[axis]


def test_vertical_speed_command_in_jsbsim_answers_as_its_loop(fdm):
    """JSBSim with the vertical-speed command: in the hover a throttle at 0.775 commands
    15 (0.775 - 0.55)/0.45 = 7.5 ft/s up; the loop s^2 + 2 zeta omega s + omega^2 (omega 1
    rad/s, zeta 0.9, the XML's) reaches 95 % of a step in about 4.7/omega s: after 10 s the
    climb is within 5 % of the command (the engine speed's power changes by well under 1 %
    with the attitude's small excursions), and hands off at the neutral throttle the height
    is held to 1 ft over the next 20 s."""
    from pyanalysis.model import FlightState, apply_state
    apply_state(fdm, FlightState(h_ft=500.0, theta_deg=6.0, nozzle_deg=84.0, rpm_pct=92.4, stick_in=0.0, flaps=1.0))
    for k in ("sas/engage", "sas/lateral-engage", "sas/vertical-engage"):
        fdm[k] = 1.0
    fdm["ap/theta-ref-deg"] = 6.0
    fdm["fcs/throttle-cmd-norm"] = 0.775
    fdm.run_ic()
    while fdm["simulation/sim-time-sec"] < 10.0:
        fdm.run()
    assert fdm["velocities/h-dot-fps"] == pytest.approx(7.5, rel=0.05)
    fdm["fcs/throttle-cmd-norm"] = 0.5
    while fdm["simulation/sim-time-sec"] < 20.0:
        fdm.run()
    h0 = fdm["position/h-sl-ft"]
    while fdm["simulation/sim-time-sec"] < 40.0:
        fdm.run()
        assert abs(fdm["position/h-sl-ft"] - h0) < 1.0


@pytest.mark.parametrize("which", ["accelerating", "steady"])
def test_lateral_level_1_from_v_con_with_the_augmentation(request, fdm, which):
    """MIL-F-8785C (Category C, Class IV) from V_con, the transition's wing-borne end, on the
    loop with the roll and yaw SAS: every lateral clause that gives a level gives Level 1
    (the roll attitude loop couples roll and spiral into one oscillation, judged by 3.3.1.4;
    the roll-mode and spiral clauses then give none). The longitudinal levels with the pitch
    SAS are the handling-qualities table's (tests/test_handling_levels.py); the vertical-speed
    command is blended out at V_con (nozzles aft)."""
    from pyanalysis.fdm.envelope import aft_end
    from pyanalysis.handling.augmentation import lateral_levels_augmented
    tr = request.getfixturevalue(which)
    V_con = aft_end(tr, fdm)[0].V_kts
    judged = 0
    for p in tr.points:
        if p.V_kts < V_con - 1e-6:
            continue
        for row in lateral_levels_augmented(p, fdm, True):
            if row["level"] is not None:
                judged += 1
                assert row["level"] == 1, (which, p.V_kts, row)
    assert judged >= 4  # the Dutch roll's three and 3.3.1.4 at least


def test_the_committed_lateral_sas_file_is_what_the_design_writes_byte_for_byte(fdm, tmp_path):
    """Issue 27, item 9, bookkeeping of a generated file: writing the lateral design again
    gives the committed systems/P1127-lateral-sas.xml byte for byte."""
    from pyanalysis.model import jsbsim_root
    out = L.write_xml(L.design(fdm), tmp_path / "P1127-lateral-sas.xml")
    assert out.read_bytes() == (jsbsim_root() / "systems" / "P1127-lateral-sas.xml").read_bytes(), \
        "run python -m pyanalysis lateral-sas"
