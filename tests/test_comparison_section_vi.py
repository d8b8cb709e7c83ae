"""pyanalysis.comparison.section_vi: the thesis's Section VI stability statements beside this model's.

What is checked, and where each expectation comes from:

* the thesis's side of every row, and ``EFFECT_COLUMNS``' thesis values: the numbers of Section
  VI, typed here with their lines;
* the model's hover statement: the roots of the Section V equations (thesis lines 1103, 1119,
  1133, written out here as a state matrix and solved with numpy.linalg.eigvals) at the hover
  point's derivatives, against the row's text and ``form_effects``' numbers;
* ``mw_cg_near`` in the hover, where Section IV's M_w is its intake term alone,
  (l_N + h) (w_a/g)/I_yy (thesis line 994, every other term has rho V or a derivative of F_I),
  worked out with the thesis's air flow (line 1973) at the estimated CG and at the aft end of the
  thesis's CG range (line 286);
* ``worst_root``'s rule on points made up here; ``form_variants`` against the errata;
* bad input: an unknown form, an unknown transition.
"""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from pyanalysis.comparison import section_vi as S
from pyanalysis.errors import InputError

from conftest import quotes_off_their_lines, thesis_lines

THESIS_QUOTES = {
    1229: "characterized by three unstable roots, two oscillatory and one real",
    1231: "time to double amplitude of 6.5 sec",
    1235: "The stability is at its worst at 110 kts when the time to double amplitude is 2.5 sec. The period of "
          "the oscillation is 21.8 sec",
    1237: "completely stable at about 135 kts",
    1245: "The time to double amplitude at 25 kts is 2.5 sec",
    1249: "The maximum instability at 125 kts results in a time to double amplitude of about 1.5 sec",
    1251: "becomes completely stable at about 160 kts",
    1103: "X_u u + X_w w - g\\theta \\cos\\theta_0 = \\dot{u} + qw_0",
    1119: "Z_u u + Z_w w + Z_{\\dot{w}} \\dot{w} - \\dot{w} + Z_q q + u_0 q - g\\theta \\sin\\theta_0 = 0",
    1133: "M_u u + M_w w + M_{\\dot{w}} \\dot{w} + M_q q",
    994: "(\\ell_N + h) \\frac{w_a}{g} + \\rho V S",
    1973: "WA=370.",
    286: "from 0.095 to 0.145",
    1494: "(2.797)",
    1474: "(132.1/186)",
    1484: "56 / 140 = .4",
    1496: "(0.84)",
}
# Section VI's numbers (thesis lines as above)
HOVER_REAL_T2, HOVER_OSC_T2 = 6.5, 8.0          # thesis line 1231 ("6.5 sec", "8 sec")
T2_30KT = 1.65                                   # thesis line 1231
WORST_T2, WORST_KTS, WORST_PERIOD = 2.5, 110.0, 21.8   # thesis line 1235
STABLE_FROM_KTS = 135.0                          # thesis line 1237
END_SP_PERIOD, END_SP_HALF, END_PH_PERIOD, END_PH_HALF = 2.0, 0.7, 55.0, 23.0   # thesis line 1237

G = 32.174            # standard gravity (pyanalysis.units): the model's slug
WA_95 = 370.0         # thesis line 1973: intake air flow at 95 % and V = 0, lbf/s
X_CG_IN = 61.75       # aircraft/P1127/P1127.xml CG: 0.12 MAC (docs/data-provenance.md)
X_INTAKE_IN = -60.0   # docs/data-provenance.md "intake": l_N = 60 in ahead of the apex
IYY = 23640.0         # aircraft/P1127/P1127.xml <iyy>
S_W, A_W, C_R, LAMBDA, TAN_LE = 186.0, 2.797, 140.0, 0.4, 0.84   # thesis lines 1474, 1494, 1484, 1496


def test_thesis_quotes_are_on_their_lines():
    """Every thesis line this file cites holds the text quoted for it (whitespace-normalised)."""
    bad = quotes_off_their_lines(thesis_lines(), THESIS_QUOTES)
    assert not bad, bad


@pytest.fixture(scope="module")
def acc(data):
    from pyanalysis.thesis.transition_programs import accelerating
    return accelerating(data)


@pytest.fixture(scope="module")
def rows(data, acc):
    return S.section_vi_rows(data, ("accelerating",), points={"accelerating": acc})


def test_effect_columns_carry_section_vi_s_numbers():
    """``EFFECT_COLUMNS``' thesis values are Section VI's, typed from the thesis's lines."""
    want = (HOVER_REAL_T2, HOVER_OSC_T2, T2_30KT, WORST_T2, WORST_KTS, WORST_PERIOD, STABLE_FROM_KTS,
            END_SP_PERIOD, END_SP_HALF, END_PH_PERIOD, END_PH_HALF)
    assert tuple(c[2] for c in S.EFFECT_COLUMNS) == want


def test_the_thesis_column_states_section_vi(data):
    """The thesis's side of each row quotes Section VI's numbers (thesis lines 1231-1251): the
    hover's 6.5 and 8 s, 1.65 s at 30 kt, 2.5 s with a 21.8 s period at 110 kt, stable from 135 kt,
    the end's 2 s, 0.7 s, 55 s and 23 s; nonaccelerating, 2.5 s at 25 kt, about 1.5 s at 125 kt,
    stable from 160 kt. (The rows are made without flying: the transitions are given as empty.)"""
    pts = {"accelerating": [SimpleNamespace(form="derived", modes=[], V_kts=0.0)],
           "nonaccelerating": [SimpleNamespace(form="derived", modes=[], V_kts=0.0)]}
    thesis = {where: text for where, text, _ in S.section_vi_rows(data, points=pts)}
    must = {"accelerating, hover": ("6.5 s", "8 s"), "accelerating, 0-30 kt": ("1.65 s", "30 kt"),
            "accelerating, 60-135 kt": ("110 kt", "2.5 s", "21.8 s"), "accelerating, stable from": ("135 kt",),
            "accelerating, end": ("2 s", "0.7 s", "55 s", "23 s"), "nonaccelerating, 0-25 kt": ("25 kt", "2.5 s"),
            "nonaccelerating, 90-125 kt": ("1.5 s", "125 kt"), "nonaccelerating, stable from": ("160 kt",)}
    for where, parts in must.items():
        for part in parts:
            assert part in thesis[where], (where, part, thesis[where])


def _section_v_matrix(dv, u0, w0, theta0):
    """The Section V equations (thesis lines 1103, 1119, 1133; theta_dot = q) as a state matrix,
    states (u, w, q, theta), worked out here: the Z equation solved for w_dot, and w_dot put into
    the M equation's M_wdot term."""
    c, s = math.cos(theta0), math.sin(theta0)
    Xrow = np.array([dv.Xu, dv.Xw, -w0, -G * c])
    Wrow = np.array([dv.Zu, dv.Zw, dv.Zq + u0, -G * s]) / (1.0 - dv.Zwdot)
    Mrow = np.array([dv.Mu, dv.Mw, dv.Mq, 0.0]) + dv.Mwdot * Wrow
    return np.array([Xrow, Wrow, Mrow, [0.0, 0.0, 1.0, 0.0]])


def test_hover_statement_is_the_section_v_roots(data, acc, rows):
    """The model's hover statement from the roots of the thesis's Section V equations, solved here
    with numpy.linalg.eigvals at the hover point's derivatives (about the CG, theta_0 = 6 deg,
    u_0 = w_0 = 0): like the thesis (line 1229) one unstable real root and one unstable pair, and
    their times to double, ln 2 / Re s, are the row's (printed to 0.1 s) and the derived form's
    numbers of ``form_effects`` (to 1e-6: two eigen-solutions of one 4x4 matrix, well separated
    roots, agree to about 1e-10)."""
    p = acc[0]
    assert p.V_kts == pytest.approx(0.0, abs=1e-9)
    lam = np.linalg.eigvals(_section_v_matrix(p.body_cg, p.state.u_fps, p.state.w_fps, math.radians(p.theta_deg)))
    real_up = [x.real for x in lam if abs(x.imag) < 1e-9 and x.real > 0]
    osc_up = [x.real for x in lam if x.imag > 1e-9 and x.real > 0]
    assert len(real_up) == 1 and len(osc_up) == 1, lam
    t_real, t_osc = math.log(2) / real_up[0], math.log(2) / osc_up[0]
    hover = dict((a, c) for a, _, c in rows)["accelerating, hover"]
    assert hover == f"unstable real {t_real:.1f} s; unstable oscillatory {t_osc:.1f} s"
    eff = S.form_effects(data, acc)
    derived = eff[eff.variant == "derived"].iloc[0]
    assert derived["hover: unstable real root, time to double"] == pytest.approx(t_real, rel=1e-6)
    assert derived["hover: unstable oscillation, time to double"] == pytest.approx(t_osc, rel=1e-6)


def test_hover_mw_is_the_intake_term(data):
    """In the hover (V = 0) Section IV's M_w is its first term alone, (l_N + h)(w_a/g)/I_yy
    (thesis line 994: every other term carries rho V; the derivatives of F_I are zero): with the
    thesis's 370 lbf/s (line 1973), the CG at 61.75 in, the intake 60 in ahead of the apex and
    I_yy = 23,640 slug ft^2, 0.004936 1/(ft s). Tolerance 1e-4 relative: the numbers are the model's
    as typed, and only the air flow's conversion to slugs could differ (by 1.5e-6 with JSBSim's
    g); a second term, or the intake's arm from the apex instead of the CG, would be off by
    percent."""
    want = (X_CG_IN - X_INTAKE_IN) / 12.0 * (WA_95 / G) / IYY
    assert S.mw_cg_near(data, 0.0) == pytest.approx(want, rel=1e-4)


def test_hover_mw_with_the_cg_at_the_aft_end_of_the_thesis_range(data):
    """``cg_mac`` moves the CG to that fraction of the MAC: at the aft end of the thesis's range,
    0.145 MAC (thesis line 286), the hover's M_w is the intake term with the longer arm, the CG at
    x_LE(MAC) + 0.145 MAC worked out from App. A's planform (MAC = (2/3) c_r (1 + l + l^2)/(1 + l),
    x_LE = (b/6)(1 + 2l)/(1 + l) tan Lambda_LE, b = sqrt(A S)). 1e-4 relative, as above (the
    XML's span, 22.81 ft for 22.809, moves x_LE by 0.003 in: 2e-5 of the arm)."""
    b_in = math.sqrt(A_W * S_W) * 12.0
    mac = 2.0 / 3.0 * C_R * (1 + LAMBDA + LAMBDA ** 2) / (1 + LAMBDA)
    x_le = b_in / 6.0 * (1 + 2 * LAMBDA) / (1 + LAMBDA) * TAN_LE
    x_cg = x_le + 0.145 * mac
    want = (x_cg - X_INTAKE_IN) / 12.0 * (WA_95 / G) / IYY
    assert S.mw_cg_near(data, 0.0, cg_mac=0.145) == pytest.approx(want, rel=1e-4)


def _point(V, *modes):
    return SimpleNamespace(V_kts=V, modes=[SimpleNamespace(re=re, t_double_s=math.log(2) / re if re > 0 else math.inf,
                                                           label=label, period_s=per) for re, label, per in modes])


def test_worst_root_is_the_fastest_growing_in_the_window():
    """The rule on points made up here: among the unstable roots (Re > 0) of the points inside
    [lo, hi] kt (ends included), the one with the shortest time to double, ln 2 / Re, as
    (t2, V, label, period); a faster root outside the window and stable roots are ignored; None
    where nothing in the window is unstable."""
    pts = [_point(0.0, (0.5, "unstable real", None)),
           _point(30.0, (0.1, "unstable real", None), (-0.3, "stable real", None)),
           _point(60.0, (0.2, "unstable oscillatory", 20.0)),
           _point(90.0, (-0.05, "phugoid", 40.0))]
    assert S.worst_root(pts, 30.0, 90.0) == pytest.approx((math.log(2) / 0.2, 60.0, "unstable oscillatory", 20.0))
    t2, V, label, period = S.worst_root(pts, 0.0, 30.0)
    assert (t2, V, label, period) == (pytest.approx(math.log(2) / 0.5), 0.0, "unstable real", None)
    assert S.worst_root(pts, 61.0, 200.0) is None


def test_form_variants_are_the_forms_then_each_erratum(data):
    """The variants: the derived, printed and Fortran forms, then the Fortran form with each
    erratum of pyanalysis.thesis.forms.ERRATA alone taken derived; each erratum so named is an
    entry of docs/errata.md (``**E<k>.``), and ``skip`` leaves one out (the nonaccelerating rows
    leave out E33)."""
    from conftest import REPO_ROOT
    errata = (REPO_ROOT / "docs" / "errata.md").read_text()
    v = S.form_variants()
    assert [x[:2] for x in v[:3]] == [("derived", "derived"), ("printed", "printed"), ("fortran", "fortran")]
    assert all(x[2] == () for x in v[:3])
    for label, form, exact in v[3:]:
        (eid,) = exact
        assert label == f"fortran, {eid} derived" and form == "fortran"
        assert f"**{eid}." in errata, eid
    assert [x[0] for x in S.form_variants(skip=("E33",))] == [x[0] for x in v if x[0] != "fortran, E33 derived"]


def test_nonaccelerating_rows_in_every_variant(data):
    """``nonaccelerating_form_rows``: one entry per variant (E33, the reference shift the
    nonaccelerating rows leave out, skipped), each the four nonaccelerating statements with the
    thesis's words (160 kt, thesis line 1251)."""
    out = S.nonaccelerating_form_rows(data)
    assert [label for label, _ in out] == [x[0] for x in S.form_variants(skip=("E33",))]
    for label, rs in out:
        assert [w for w, _, _ in rs] == ["nonaccelerating, 0-25 kt", "nonaccelerating, 90-125 kt",
                                         "nonaccelerating, stable from", "nonaccelerating, end"], label
        assert rs[2][1] == "about 160 kt"


def test_bookkeeping_columns_are_the_rows_of_each_set(data, acc):
    """Bookkeeping: ``section_vi_columns`` with a port given is ``section_vi_rows`` of that data
    set and form, column by column."""
    from pyanalysis.thesis.transition_programs import nonaccelerating
    ports = {"accelerating": acc, "nonaccelerating": nonaccelerating(data)}
    cols = S.section_vi_columns([("a", data, "derived"), ("b", data, "fortran")], {id(data): ports})
    assert cols[0] == S.section_vi_rows(data, points=ports)
    assert cols[1] == S.section_vi_rows(data, form="fortran", points=ports)


def test_an_unknown_form_is_refused(data, acc):
    """Bad input: a form that is not one of the closed form's gives an InputError naming the three."""
    with pytest.raises(InputError, match="derived, printed, fortran"):
        S.section_vi_rows(data, ("accelerating",), form="exact", points={"accelerating": acc})


def test_an_unknown_transition_is_refused(data):
    """Bad input: a transition that is neither ``accelerating`` nor ``nonaccelerating`` should be
    refused with a ValueError naming the two."""
    with pytest.raises(ValueError, match="nonaccelerating"):
        S.section_vi_rows(data, ("accelerated",))
