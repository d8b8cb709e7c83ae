"""pyanalysis.comparison.sensitivity: what each estimated input costs at Table I's rows.

Two of the estimates move the derivatives by a ratio that can be worked out by hand, and those
are the checks here (the others move the trim, and no closed result exists for them):

* the pitch inertia: I_yy = m (k_y L/2)^2 (docs/data-provenance.md, "I_yy"), so moving k_y
  changes every M derivative by the same ratio, I_yy / I_yy', and no X or Z derivative at all
  (I_yy is in the moment equation only, and the stick that balances the moment does not depend on
  it);
* App. A's other tail area: the span b_H = .61 b_v with b_v = 264.42 in (thesis lines 1823,
  1825) at the chords 67 and 21 in (thesis line 1789); M_q is the tail's alone (thesis line 1004)
  and proportional to S_T (thesis line 934), so it changes by S_T'/S_T - 1.

Bad input: a derivative name the table does not have.
"""

from __future__ import annotations

import pytest

from pyanalysis.comparison import sensitivity as S

from conftest import quotes_off_their_lines, thesis_lines

THESIS_QUOTES = {
    1823: "b_v = 264.42",            # App. A: the vortex span
    1825: "\\frac{b_H}{b_v} = .61",   # App. A: the tail span over it
    1789: "\\frac{21}{67}",           # App. A: the tail's tip and root chords, in
    1589: "509.92}{74}",              # App. A: the body length l_B, in
    1004: "For both M_q and $M_{\\dot{w}}$ only the tail contribution are considered",
    934: "S_T} a_T (h_T - h)",         # dZ/dq: proportional to the tail area
}

W_LB = 13000.0       # docs/data-provenance.md "weight W" (the XML's emptywt)
G0 = 32.174          # standard gravity, ft/s^2 (pyanalysis.units; JSBSim's)
L_BODY_FT = 509.92 / 12.0   # thesis line 1589
IYY_XML = 23640.0    # aircraft/P1127/P1127.xml <iyy>: the provenance's 0.36 L/2 to four figures
S_T_XML = 43.83      # aircraft/P1127/P1127.xml <htailarea>: A_T 3.26 and the chords 67, 21 in
TAIL_MEAN_CHORD_IN = (67.0 + 21.0) / 2.0   # thesis line 1789


def test_thesis_quotes_are_on_their_lines():
    """Every thesis line this file cites holds the text quoted for it (whitespace-normalised)."""
    bad = quotes_off_their_lines(thesis_lines(), THESIS_QUOTES)
    assert not bad, bad


@pytest.fixture(scope="module")
def table(data):
    return S.sensitivity(data)


def test_app_a_tail_span_and_area(data):
    """App. A's downwash estimate implies a tail span b_H = .61 x 264.42 in (thesis lines 1823,
    1825), and at App. A's chords (67 and 21 in, thesis line 1789) a tail area b_H (c_r + c_t)/2 =
    49.28 ft^2, the "49.3 ft^2" of the estimate's label. Exact arithmetic on typed numbers."""
    span = 0.61 * 264.42
    assert S.APP_A_TAIL_SPAN_IN == pytest.approx(span, rel=1e-12)
    label = "tail area from App. A's b_H/b_v (49.3 ft^2)"
    got = S.ESTIMATES[label](data).S_T_ft2
    assert got == pytest.approx(span * TAIL_MEAN_CHORD_IN / 144.0, rel=1e-12)
    assert round(got, 1) == 49.3


@pytest.mark.parametrize("k_y", [0.34, 0.38])
def test_pitch_inertia_scales_every_moment_derivative_alone(table, k_y):
    """I_yy = m (k_y L/2)^2 (docs/data-provenance.md; m = 13,000 lb / g, L = 509.92 in, thesis
    line 1589), so with k_y at an end of its range every M derivative is the old one times
    I_yy / I_yy' at every row: the table's relative change is |I_yy/I_yy' - 1|, worked out here
    from the XML's I_yy (23,640 slug ft^2), identical for M_u, M_w and M_q. The X and Z derivatives
    do not move at all (I_yy is in the moment equation only; the stick balancing the moment does
    not depend on it): 1e-12 absolute, round-off. The ratio to 1e-4 relative: the model's mass is
    JSBSim's, 13,000 lb over its g of 32.174049 ft/s^2 (its lbtoslug), 1.5e-6 from m worked with
    32.174 here, which moves I_yy'/I_yy by as much and its change of 0.12 by 1.5e-5 relative."""
    iyy_new = W_LB / G0 * (k_y * L_BODY_FT / 2.0) ** 2
    want = abs(IYY_XML / iyy_new - 1.0)
    row = table.loc[f"I_yy with k_y = {k_y:.2f} L/2"]
    for k in ("Mq", "Mu", "Mw"):
        assert row[k] == pytest.approx(want, rel=1e-4), k
    for k in ("Xu", "Xw", "Zu", "Zw"):
        assert row[k] == pytest.approx(0.0, abs=1e-12), k


def test_the_other_tail_area_moves_mq_by_the_area_ratio(table):
    """M_q is the tail's alone (thesis line 1004), dM/dq = (h_T - h) dZ/dq with dZ/dq proportional
    to S_T a_T (thesis line 934), so App. A's other tail area changes it by S_T'/S_T - 1 =
    49.285/43.83 - 1 = 0.1245. Tolerance 0.002: what the ratio leaves out is cos(alpha_t), which
    moves because the larger tail retrims the stick (a 12 % larger tail needs about 12 % less tail
    angle, Delta alpha_t ~ 0.12 alpha_t, so cos alpha_t changes by about 0.12 alpha_t^2, under
    0.0012 for alpha_t up to 0.1 rad); a wrong dependence on the area (none, or squared) would be
    off by 0.12 or more."""
    want = 0.61 * 264.42 * TAIL_MEAN_CHORD_IN / 144.0 / S_T_XML - 1.0
    got = table.loc["tail area from App. A's b_H/b_v (49.3 ft^2)", "Mq"]
    assert got == pytest.approx(want, abs=0.002)


def test_every_estimate_is_a_row_and_every_derivative_a_column(table):
    """Bookkeeping of the table's shape: one row per estimate of ``ESTIMATES`` in its order, the
    seven body-axis derivatives Table I gives as columns, each change finite and non-negative (a
    largest absolute change over a largest magnitude)."""
    assert list(table.index) == list(S.ESTIMATES)
    assert list(table.columns) == ["Xu", "Zw", "Mq", "Xw", "Zu", "Mu", "Mw"]
    assert (table.to_numpy() >= 0).all() and (table.to_numpy() < 10).all()


def test_an_unknown_derivative_is_refused(data):
    """Bad input: a derivative the closed form does not give (``Foo``) raises a KeyError naming
    it, before any table is returned."""
    with pytest.raises(KeyError, match="Foo"):
        S.sensitivity(data, names=("Foo",))
