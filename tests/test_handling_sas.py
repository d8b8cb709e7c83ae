"""pyanalysis.handling.sas: the pitch SAS's design. systems/P1127-sas.xml holds it
(bookkeeping; the ``schedule`` fixture: tests/conftest.py), JSBSim with the SAS engaged
answers as the designed loop, and why the attitude-held speed modes diverge off the hover.
"""

import math

import numpy as np

from pyanalysis.handling.statespace import model_at


def test_sas_xml_is_the_design_bookkeeping(schedule):
    """Bookkeeping: systems/P1127-sas.xml holds what pyanalysis.handling.sas designs from
    this model (scripts/design_sas.py writes it), to the figures it writes (6 for the gains,
    5 decimals for the trim map)."""
    from pyanalysis.model import xml_table, xml_table2d

    s = schedule
    for prop, want in (("sas/kq-in_per_rad_sec", s.Kq_in_per_rad_sec), ("sas/ktheta-in_per_rad", s.Ktheta_in_per_rad),
                       ("sas/ki-in_per_rad_sec", s.Ki_in_per_rad_sec)):
        _, V, got = xml_table(prop)
        assert np.allclose(V, s.V_kts, atol=0.051), "run python scripts/design_sas.py"
        assert np.allclose(got, want, rtol=5e-6, atol=5e-6 * np.max(np.abs(want))), prop
    rows, cols, V, n, stick = xml_table2d("sas/trim-feedforward-in")
    assert (rows, cols) == ("velocities/vtrue-kts", "fcs/nozzle-pos-deg")
    assert np.allclose(V, s.map_V_kts) and np.allclose(n, s.map_nozzle_deg)
    assert np.allclose(stick, np.array(s.map_stick_in), atol=5e-6)


def test_attitude_held_speed_modes_diverge_off_the_hover(sas):
    """A property of the model, not a published value: why the SAS leaves a divergence at
    2.5-5 kt. With theta held (q = 0, theta = 0) by
    the stick that zeroes q_dot, stick = -(M_u u + M_w w) / M_stick, the u, w equations
    become A_uw - b_uw (M_u, M_w) / M_stick, the limit of infinite attitude gain. Its
    roots: one positive at 2.5 kt, both negative from 7.5 kt and at the hover."""
    def held(p):
        m = model_at(p)
        A, b = m.A, m.B[:, 0]
        return np.linalg.eigvals(A[:2, :2] - np.outer(b[:2], A[2, :2]) / b[2]).real.max()

    by_speed = {round(p.V_kts, 1): held(p) for p in sas.points if p.V_kts < 15.0}
    assert by_speed[2.5] > 0.0 and by_speed[5.0] > 0.0
    assert all(v < 0.0 for V, v in by_speed.items() if V >= 7.5 or V == 0.0)


def test_the_sas_in_jsbsim_is_the_designed_loop(fdm, steady):
    """The XML's SAS and attitude command against the loop the design closes: at trims of
    the nonaccelerating transition, JSBSim with sas/engage = 1 answers a 0.5 deg step of
    the attitude command as the linear model with u = K_u u + K_w w + K_q q + K_theta (theta -
    theta_cmd) + K_i integral(theta - theta_cmd) (the gains JSBSim's tables give there; K_u,
    K_w the trim feedforward's slope with speed) does, for 3 s:
    attitude and pitch rate within 5 % of their peaks (the issue's bound on the open-loop
    responses; the step is small, and the gains, scheduled with speed, move by well under
    1 % as the speed changes by a few ft/s). The schedule is piecewise linear in airspeed:
    a response that crosses one of its breakpoints sees a kink no linear model has, so
    points within 1.5 kt of one (the speed falls by about 1 kt in the 3 s) are left out."""
    from scipy.signal import lsim

    from pyanalysis.fdm.responses import property_step_response
    from pyanalysis.handling.levels import sas_gains
    from pyanalysis.model import apply_state

    step_deg = 0.5
    checked = 0
    from pyanalysis.model import xml_table
    _, breakpoints, _ = xml_table("sas/kq-in_per_rad_sec")
    for p in steady.points:
        if not 40.0 <= p.V_kts <= 170.0 or np.min(np.abs(breakpoints - p.V_kts)) < 1.5:
            continue
        s0 = p.state
        apply_state(fdm, s0)
        Kq, Kt, Ku, Kw = sas_gains(fdm, s0)
        Ki, ff = fdm["sas/ki-in_per_rad_sec"], fdm["sas/trim-feedforward-in"]
        # The pilot's stick takes out the feedforward: the SAS then holds the trim.
        s = type(s0)(**{**s0.__dict__, "stick_in": s0.stick_in - ff,
                        "extra": {"sas/engage": 1.0, "ap/theta-ref-deg": s0.theta_deg}})
        t, x = property_step_response(fdm, s, "ap/theta-ref-deg", s0.theta_deg + step_deg, duration_s=3.0)
        m = model_at(p)
        A, b = m.A, m.B[:, 0]
        K = np.array([Ku, Kw, Kq, Kt])  # the feedforward's slope with speed is a speed feedback
        A5 = np.zeros((5, 5))
        A5[:4, :4] = A + np.outer(b, K)
        A5[:4, 4] = b * Ki
        A5[4, 3] = 1.0
        B5 = np.concatenate([-b * Kt, [-1.0]])[:, None]  # per rad of theta_cmd
        _, _, lin = lsim((A5, B5, np.eye(5), np.zeros((5, 1))), np.full_like(t, math.radians(step_deg)), t)
        for k in (2, 3):  # q, theta
            err = np.max(np.abs(x[:, k] - lin[:, k])) / np.max(np.abs(x[:, k]))
            assert err <= 0.05, (p.V_kts, k, err)
        checked += 1
    assert checked >= 3


def test_the_committed_sas_file_is_what_the_design_writes_byte_for_byte(tmp_path, schedule):
    """Issue 27, item 9, bookkeeping of a generated file: writing the design again gives the
    committed systems/P1127-sas.xml byte for byte (it differed in a last digit, the 250 kt trim
    map's -1.73250 against -1.73251: the file was written before a later model change)."""
    from pyanalysis.handling.sas import write_xml
    from pyanalysis.model import jsbsim_root
    out = write_xml(schedule, tmp_path / "P1127-sas.xml")
    assert out.read_bytes() == (jsbsim_root() / "systems" / "P1127-sas.xml").read_bytes(), \
        "run python scripts/design_sas.py"
