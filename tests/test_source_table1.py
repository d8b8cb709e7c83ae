"""Hawker Siddeley's Table I (body axes, wing-body a.c.) against the model: the closed-form
derivatives, and JSBSim's linearization along the flown transition (the last section).

Conditions of the closed form: each Table I row's speed and angle of attack, the nozzle
angle of the accelerating transition (Appendix B port) at that speed, the moment-
balancing stick (pyanalysis.report.validation_tables.closed_form_at_table1). The aircraft
data are the JSBSim model's; none was fitted to Table I.

Tolerances (the issue's target, and why it is that size):

* X_u, Z_w, M_q: 20 %. Two parts: the agreement the thesis reports for its own
  calculation with Hawker Siddeley's data (Sec. VI: X_u within about 16 %, Z_w
  and M_q "very good"), and the spread the estimated inputs cause
  (docs/validation.md, "What the estimated inputs cost": weight about 9 % on
  X_u and Z_w, I_yy and the tail geometry about 12 % each on M_q).
  Rows that miss it are listed in KNOWN_MISSES with the cause found
  (docs/validation.md) and marked strict xfail: they must keep failing until
  the cause is mended, and a mend shows up as an XPASS.
* X_w, Z_u, M_u, M_w, M_wdot: what Section VI says holds (signs, trends).
"""

import numpy as np
import pytest

from pyanalysis.comparison.closed_form_at_table1 import closed_form_at_table1, load_table1


TABLE = load_table1()
TOL = {"Xu": 0.20, "Zw": 0.20, "Mq": 0.20}
HS_COLUMN = {"Xu": "Xu_b", "Zw": "Zw_b", "Mq": "Mq_w"}  # Table I prints no body M_q; M_q = M'_q

X_U_CAUSE = ("X_u about 0.7 of Hawker Siddeley's: the gross-thrust gain with speed, with the estimated "
             "hot-stream slope C5, offsets the intake momentum drag (docs/validation.md)")
M_Q_CAUSE = ("M_q about 1.6 times Hawker Siddeley's: S_T a_T l_t^2 / I_yy of the estimated inertia and "
             "tail geometry; no plausible single estimate explains it (docs/validation.md)")
KNOWN_MISSES = {
    ("Xu", 50): X_U_CAUSE, ("Xu", 75): X_U_CAUSE, ("Xu", 100): X_U_CAUSE, ("Xu", 150): X_U_CAUSE,
    ("Xu", 175): X_U_CAUSE, ("Xu", 200): X_U_CAUSE,
    ("Mq", 50): "Table I's M'q = -0.96 at 50 kt breaks the trend of the other rows: an OCR error (flagged in the CSV)",
    ("Mq", 75): M_Q_CAUSE, ("Mq", 100): M_Q_CAUSE, ("Mq", 125): M_Q_CAUSE, ("Mq", 150): M_Q_CAUSE,
    ("Mq", 175): M_Q_CAUSE, ("Mq", 200): M_Q_CAUSE,
}


@pytest.fixture(scope="module")
def ours(data):
    return closed_form_at_table1(data, TABLE)


def _cases():
    for name in TOL:
        for v in TABLE.V_kts:
            marks = [pytest.mark.xfail(strict=True, raises=AssertionError, reason=KNOWN_MISSES[(name, int(v))])] \
                if (name, int(v)) in KNOWN_MISSES else []
            yield pytest.param(name, int(v), marks=marks, id=f"V={int(v)}kt-{name}")


@pytest.mark.parametrize("name,V", list(_cases()))
def test_against_hawker_siddeley(ours, name, V):
    hs = float(TABLE.loc[TABLE.V_kts == V, HS_COLUMN[name]].iloc[0])
    got = float(ours.loc[ours.V_kts == V, f"{name}_b"].iloc[0])
    err = (got - hs) / abs(hs)
    assert abs(err) <= TOL[name], f"{name} at {V} kt: computed {got:.4g}, Hawker Siddeley {hs:.4g}, error {err:+.1%}"


def test_known_misses_regression_bound(ours):
    """Regression bound, not physics: set from the model of 2026-12-14, whose X_u is 0.66-0.85
    of Hawker Siddeley's and M_q 1.49-1.89 times (75-200 kt; 50 kt's -0.96 is an OCR error).
    The bounds are those extremes widened by 5 %, so that a change of the model that makes a
    known miss larger is seen here, as a new error, before the xfails above hide it. Move them
    when the model is mended (issue: reconstruct the lost data card), not to make them pass."""
    xu = (ours.Xu_b / TABLE.Xu_b).to_numpy()
    mq = (ours.Mq_b / TABLE.Mq_w).to_numpy()[1:]
    assert np.all(xu > 0.657 * 0.95) and np.all(xu < 0.845 * 1.05), xu
    assert np.all(mq > 1.489 * 0.95) and np.all(mq < 1.885 * 1.05), mq


def _b(ours, name):
    return ours[f"{name}_b"].to_numpy()


def test_signs_and_trends_of_section_vi(ours):
    """X_u, Z_u, Z_w, M_q negative and growing in magnitude with speed (Table I's trend;
    Sec. VI: Z_u "decreases continually with speed", Z_w "constantly decreasing")."""
    for name in ("Xu", "Zu", "Zw", "Mq"):
        v = _b(ours, name)
        assert np.all(v < 0) and np.all(np.diff(v) < 0), (name, v)


def test_mu_positive_throughout(ours):
    """Sec. VI: "for this VTOL configuration M_u remains positive at all times in the transition"
    (body axes at the a.c.)."""
    assert np.all(_b(ours, "Mu") > 0), _b(ours, "Mu")


def test_mw_unstable_mid_transition_stable_at_the_end(ours):
    """Table I and Sec. VI: M_w > 0 (statically unstable) in the middle of the transition,
    75-125 kt, and < 0 at its end, 175-200 kt."""
    mw = dict(zip(ours.V_kts, _b(ours, "Mw")))
    assert all(mw[v] > 0 for v in (75, 100, 125)), mw
    assert all(mw[v] < 0 for v in (175, 200)), mw


def test_mwdot_stabilizing(ours):
    """Sec. VI: "M_wdot ... is stabilizing or neutral in all cases"."""
    assert np.all(_b(ours, "Mwdot") <= 0), _b(ours, "Mwdot")


def test_xw_grows_over_the_transition(ours):
    """Table I's X_w grows from 50 to 200 kt (-0.0054 to 0.061); Sec. VI gives no more that
    holds for a model without the jet-induced lift loss."""
    xw = _b(ours, "Xw")
    assert xw[-1] > xw[0], xw


# JSBSim's own comparison with Table I: the FDM linearized along the flown transition at
# each Table I speed, body axes about the wing-body a.c., against Hawker Siddeley's. The
# tolerance is the closed form's (test_against_hawker_siddeley above: the thesis's own agreement with
# Hawker Siddeley, about 16 % on X_u, plus the spread of the estimated inputs): 20 %.
# The flown transition's alpha is its own, not Table I's, so this compares what a user of
# the FDM gets; misses are strict xfails with the cause found (docs/validation.md).
_HS_TOL = {"Xu": 0.20, "Zw": 0.20, "Mq": 0.20}
_HS_COLUMN = {"Xu": "Xu_b", "Zw": "Zw_b", "Mq": "Mq_w"}
_XU = "X_u about 0.7-0.8 of Hawker Siddeley's: the estimated hot-stream thrust slope C5 (docs/validation.md)"
_MQ = "M_q 1.5-1.9 times Hawker Siddeley's: S_T a_T l_t^2 / I_yy of the estimated inertia and tail (docs/validation.md)"
_HS_MISSES = {("Xu", 50): _XU, ("Xu", 75): _XU, ("Xu", 100): _XU, ("Xu", 200): _XU,
              ("Mq", 50): "Table I's M'q = -0.96 at 50 kt: an OCR error (the CSV's note)",
              **{("Mq", v): _MQ for v in (75, 100, 125, 150, 175, 200)}}


def _hs_cases():
    from pyanalysis.thesis.hawker_siddeley import table1_speeds_kts
    for name in _HS_TOL:
        for v in table1_speeds_kts():
            key = (name, int(v))
            marks = [pytest.mark.xfail(strict=True, raises=AssertionError, reason=_HS_MISSES[key])] if key in _HS_MISSES else []
            yield pytest.param(name, v, marks=marks, id=f"V={int(v)}kt-{name}")


@pytest.mark.parametrize("name,V", list(_hs_cases()))
def test_jsbsim_against_hawker_siddeley(accelerating, name, V):
    from pyanalysis.thesis.hawker_siddeley import load_table1
    t = load_table1()
    hs = float(t.loc[t.V_kts == V, _HS_COLUMN[name]].iloc[0])
    p = next(p for p in accelerating.points if p.target_kts == V)
    got = getattr(p.derivs[("jsbsim", "body_ac")], name)
    err = (got - hs) / abs(hs)
    assert abs(err) <= _HS_TOL[name], f"{name} at {V:g} kt: JSBSim {got:.4g}, Hawker Siddeley {hs:.4g}, {err:+.1%}"


def test_jsbsim_signs_and_trends_of_table1(accelerating):
    """As Table I and Sec. VI: X_u, Z_w, M_q negative and growing in magnitude with speed over
    the Table I rows; M_u positive at every row (Sec. VI: "M_u remains positive at all times")."""
    from pyanalysis.thesis.hawker_siddeley import table1_speeds_kts
    rows = [next(p for p in accelerating.points if p.target_kts == v).derivs[("jsbsim", "body_ac")]
            for v in table1_speeds_kts()]
    for name in ("Xu", "Zw", "Mq"):
        v = np.array([getattr(r, name) for r in rows])
        assert np.all(v < 0) and np.all(np.diff(v) < 0), (name, v)
    assert all(r.Mu > 0 for r in rows), [r.Mu for r in rows]
