"""pyanalysis.comparison.closed_form_at_table1: the thesis's closed form at each row of Hawker Siddeley's Table I.

What is checked, and where each expectation comes from:

* the Table I it compares with (``load_table1``, re-exported) is the thesis's, every entry used
  typed here from its line of the thesis text (``# thesis line N``);
* each row of :func:`closed_form_at_table1` is at Table I's own speed and angle of attack, the
  stick there balances the pitching moment about the CG (the module's definition, checked with
  the Section IV forces of :mod:`pyanalysis.thesis.forces`, which the module does not call for
  it), and its wind-axis columns are its body-axis ones turned through alpha, the rotation
  worked out here (Table I's own consistency under it is tests/test_derivatives.py's, E29);
* :func:`xu_breakdown`'s parts add up to the closed form's X_u (the chain rule, term by term);
* :func:`misses` flags exactly the rows beyond the issue's 20 % (``TARGET``), on a closed form
  made up here with known errors;
* bad input: an unknown form, a speed that is not a Table I row.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from pyanalysis.comparison import closed_form_at_table1 as T
from pyanalysis.errors import InputError

from conftest import quotes_off_their_lines, thesis_lines

# --- Table I, typed from the thesis (GAM/AE/68-11, Table I) ----------------------------------------
# (V kt, alpha deg, X'_u', X'_w', Z'_u', Z'_w', M'_u')       thesis lines 1064-1070 (wind axes)
WIND = {
    50: (4.0, -.032, -.015, -.04, -.17, .0026),    # thesis line 1064
    75: (6.5, -.043, -.025, -.08, -.27, .0040),    # thesis line 1065 ("6 1/2°")
    100: (7.0, -.050, -.032, -.13, -.36, .0054),   # thesis line 1066
    125: (6.2, -.056, -.026, -.16, -.41, .0059),   # thesis line 1067
    150: (5.5, -.061, -.002, -.19, -.49, .0036),   # thesis line 1068
    175: (4.8, -.065, .021, -.20, -.52, .0026),    # thesis line 1069
    200: (3.5, -.072, .029, -.20, -.62, .0012),    # thesis line 1070
}
# (V kt, M'_w', M'_q', X_u, X_w, Z_u, Z_w, M_u, M_w)         thesis lines 1073-1079 (body axes)
BODY = {
    50: (.003, -.96, -.029, -.0054, -.03, -.173, .0024, .0032),        # thesis line 1073
    75: (.0055, -.23, -.036, .00164, -.055, -.282, .0034, .0060),      # thesis line 1074
    100: (.0075, -.31, -.036, .00774, -.0922, -.379, .0045, .0080),    # thesis line 1075
    125: (.0050, -.42, -.0407, .01305, -.122, -.473, .0054, .0056),    # thesis line 1076
    150: (-.001, -.58, -.047, .039, -.149, -.508, .0037, -.0007),      # thesis line 1077
    175: (-.0055, -.68, -.053, .059, -.162, -.535, .0031, -.0053),     # thesis line 1078
    200: (-.0075, -.72, -.063, .061, -.166, -.630, .0017, -.0074),     # thesis line 1079
}
THESIS_QUOTES = {
    1064: "50 4° .0695 1 .00483 -.032 -.015 -.04 -.17 .0026",
    1065: "75 6 1/2° .113 1 .0128 -.043 -.025 -.08 -.27 .0040",
    1066: "100 7 .122 1 .0149 -.050 -.032 -.13 -.36 .0054",
    1067: "125 6.2 .108 1 .0117 -.056 -.026 -.16 -.41 .0059",
    1068: "150 5.5 .096 1 .0092 -.061 -.002 -.19 -.49 .0036",
    1069: "175 4.8 .0835 1 .00697 -.065 .021 -.20 -.52 .0026",
    1070: "200 3.5° .061 1 .00372 -.072 .029 -.20 -.62 .0012",
    1073: "50 .003 -.96 -.029 -.0054 -.03 -.173 .0024 .0032",
    1074: "75 .0055 -.23 -.036 .00164 -.055 -.282 .0034 .0060",
    1075: "100 .0075 -.31 -.036 .00774 -.0922 -.379 .0045 .0080",
    1076: "125 .0050 -.42 -.0407 .01305 -.122 -.473 .0054 .0056",
    1077: "150 -.001 -.58 -.047 .039 -.149 -.508 .0037 -.0007",
    1078: "175 -.0055 -.68 -.053 .059 -.162 -.535 .0031 -.0053",
    1079: "200 -.0075 -.72 -.063 .061 -.166 -.630 .0017 -.0074",
    1056: "M_q = M_q'",   # M_q is the same in both axes: Table I gives it in wind axes only
}

ROUND_OFF = 1e-12
"""Identities evaluated in floating point on numbers of order 0.001-1: 1e-12 is a thousand times
double precision's round-off on them, and far below any term of the identity (the smallest
derivative compared is of order 1e-4)."""


def test_thesis_quotes_are_on_their_lines():
    """Every thesis line this file cites holds the text quoted for it (whitespace-normalised)."""
    bad = quotes_off_their_lines(thesis_lines(), THESIS_QUOTES)
    assert not bad, bad


@pytest.fixture(scope="module")
def cf(data):
    return T.closed_form_at_table1(data)


def test_load_table1_is_the_thesis_table():
    """The Table I the comparison uses (``load_table1``, re-exported here) holds the thesis's
    printed entries: every speed, angle of attack and derivative typed above from its line.
    Exact: it is a transcription (the printed digits, no arithmetic)."""
    t = T.load_table1()
    assert list(t.V_kts) == list(WIND)
    for _, r in t.iterrows():
        a, xu, xw, zu, zw, mu = WIND[int(r.V_kts)]
        mw_w, mq_w, Xu, Xw, Zu, Zw, Mu, Mw = BODY[int(r.V_kts)]
        got = (r.alpha_deg, r.Xu_w, r.Xw_w, r.Zu_w, r.Zw_w, r.Mu_w, r.Mw_w, r.Mq_w,
               r.Xu_b, r.Xw_b, r.Zu_b, r.Zw_b, r.Mu_b, r.Mw_b)
        want = (a, xu, xw, zu, zw, mu, mw_w, mq_w, Xu, Xw, Zu, Zw, Mu, Mw)
        assert got == pytest.approx(want, abs=1e-12), f"Table I row {r.V_kts:g} kt"


def test_rows_are_at_table1s_speeds_and_angles_of_attack(cf):
    """Each row of the closed form is evaluated at its Table I row's speed and angle of attack
    (typed from the thesis), in Table I's order; the nozzle angle is inside the nozzle's travel,
    0-98.5 deg (docs: the nozzle lever's stops), and falls as the speed rises (the accelerating
    transition retracts the nozzles monotonically, Sec. VI's Fig. 15)."""
    assert list(cf.V_kts) == list(WIND)
    assert list(cf.alpha_deg) == [WIND[v][0] for v in WIND]
    assert ((cf.nozzle_deg >= 0.0) & (cf.nozzle_deg <= 98.5)).all()
    assert (np.diff(cf.nozzle_deg) < 0).all(), list(cf.nozzle_deg)


def test_the_stick_balances_the_pitching_moment_about_the_cg(cf, data):
    """The module's stick is "the stick that balances the moment there": the Section IV forces
    (pyanalysis.thesis.forces) at each row's state with that stick give no pitching moment about
    the CG. Tolerance 1e-3 ft lbf: the stick is solved to 1e-10 in and the stick's moment power is
    of order 10^4 ft lbf per in (Fig. 11: 12,000 ft lbf over 2.4 in), so the residual is of order
    1e-6 ft lbf; a stick off by 1e-6 in would leave 0.01 ft lbf."""
    from pyanalysis.model import FlightState
    from pyanalysis.thesis.forces import evaluate
    from pyanalysis.thesis.transition_programs import isa_density
    rho = isa_density(T.H_FT)
    for _, r in cf.iterrows():
        s = FlightState.from_airspeed(r.V_kts, r.alpha_deg, theta_deg=6.0, nozzle_deg=r.nozzle_deg, rpm_pct=95.0,
                                      flaps=1.0, downwash_schedule=0, stick_in=r.stick_in)
        M = evaluate(s, data, rho).M(data.x_cg_in, data.z_cg_in)
        assert abs(M) < 1e-3, f"{r.V_kts:g} kt: M = {M:.3g} ft lbf with the stick at {r.stick_in:.4f} in"


def _rotate(alpha_deg, Xu, Xw, Zu, Zw, Mu, Mw):
    """Body-axis derivatives turned into wind axes, worked out here: wind axes are the body axes
    turned nose down through alpha about y, so a perturbation (u', w') = R (u, w), forces
    (X', Z') = R (X, Z), R = [[cos a, sin a], [-sin a, cos a]], and the derivative matrix
    d(X', Z')/d(u', w') = R D R^T; the moment row M' = (M_u, M_w) R^T (M is about y, unchanged)."""
    a = math.radians(alpha_deg)
    R = np.array([[math.cos(a), math.sin(a)], [-math.sin(a), math.cos(a)]])
    W = R @ np.array([[Xu, Xw], [Zu, Zw]]) @ R.T
    m = np.array([Mu, Mw]) @ R.T
    return W[0, 0], W[0, 1], W[1, 0], W[1, 1], m[0], m[1]


def test_wind_axis_columns_are_the_body_columns_turned_through_alpha(cf):
    """Every row's ``*_w`` columns are its ``*_b`` columns in wind axes (the rotation above,
    worked out here), and M_q is the same in both (thesis line 1056: M_q = M_q'). Round-off only."""
    for _, r in cf.iterrows():
        want = _rotate(r.alpha_deg, r.Xu_b, r.Xw_b, r.Zu_b, r.Zw_b, r.Mu_b, r.Mw_b)
        got = (r.Xu_w, r.Xw_w, r.Zu_w, r.Zw_w, r.Mu_w, r.Mw_w)
        assert got == pytest.approx(want, rel=ROUND_OFF, abs=ROUND_OFF), f"{r.V_kts:g} kt"
        assert r.Mq_w == pytest.approx(r.Mq_b, rel=ROUND_OFF)


def test_xu_breakdown_adds_up_to_the_closed_form_xu(cf, data):
    """X_u split by force (intake, wing-body, tail, each stream's thrust slope) is the chain rule
    of the closed form term by term, so the parts add up to the closed form's X_u at the same
    Table I row (body axes: X does not depend on the moment reference). At 100 kt, the row
    docs/validation.md breaks down. Round-off only."""
    parts = T.xu_breakdown(data, 100)
    assert {"intake", "wing-body", "tail", "cold nozzles", "hot nozzles"} <= set(parts)
    want = float(cf[cf.V_kts == 100].Xu_b.iloc[0])
    assert sum(parts.values()) == pytest.approx(want, rel=ROUND_OFF)


def test_misses_flags_exactly_the_rows_beyond_20_percent(data):
    """The issue's target (``TARGET``): X_u, Z_w and M_q within 20 % of Hawker Siddeley at every
    row. On a closed form made up here as Table I times (1 + e), e known per row (the errors just
    inside and just outside 20 %, either sign), the misses are the rows with |e| > 0.2, each with
    its relative error (cf - HS)/|HS| = e sign(HS) worked out here; M_q is compared with Table I's
    wind-axis column (thesis line 1056, M_q = M_q')."""
    assert T.TARGET == {"Xu": 0.20, "Zw": 0.20, "Mq": 0.20}
    t = T.load_table1()
    e = {"Xu": [0.0, 0.19, 0.21, -0.25, 0.0, 0.1, -0.19],
         "Zw": [-0.199, 0.0, 0.0, 0.0, 0.0, 0.0, 0.201],
         "Mq": [0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]}
    cols = {"Xu": "Xu_b", "Zw": "Zw_b", "Mq": "Mq_w"}
    made = pd.DataFrame({f"{k}_b": t[cols[k]].to_numpy() * (1 + np.array(e[k])) for k in e})
    out, table, _ = T.misses(data, made)
    for k in e:
        hs = t[cols[k]].to_numpy()
        want = [(int(v), ek * math.copysign(1.0, h)) for v, ek, h in zip(t.V_kts, e[k], hs) if abs(ek) > 0.2]
        assert [v for v, _ in out[k]] == [v for v, _ in want], k
        assert [x for _, x in out[k]] == pytest.approx([x for _, x in want], rel=1e-9), k
    assert list(table.V_kts) == list(WIND)


def test_an_unknown_form_is_refused_with_the_choices(data):
    """Bad input: a form that is not one of the closed form's gives an InputError (a ValueError)
    that names the three forms."""
    with pytest.raises(InputError, match="derived, printed, fortran"):
        T.closed_form_at_table1(data, T.load_table1().iloc[:1], form="exact")


def test_a_speed_off_table1_is_refused_with_the_speeds(data):
    """Bad input: X_u's breakdown is at a Table I row; another speed (110 kt) should be refused
    with a ValueError naming Table I's speeds."""
    with pytest.raises(ValueError, match="50"):
        T.xu_breakdown(data, 110)
