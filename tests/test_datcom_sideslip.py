"""pyanalysis.datcom.sideslip: Datcom's derivatives in sideslip of the body, the wing and the
wing-body.

What is checked, and where each expectation comes from:

* ``beta_factor`` and ``body_krl``: their formulas worked out here (sqrt(1 - M^2); Digital
  Datcom's fit of Fig. 5.2.3.1-9, 1 + ln(Re_l/10^6)/4.86, held at 1 below 10^6), and the clear
  error outside the subsonic methods;
* ``cnbeta_body`` against Digital Datcom's stored output for the model's deck
  (tests/data/datcom/datcom.out, the WING-BODY line, which holds Datcom 5.2.3.1's body term and
  nothing else), at the output's own Reynolds number, typed from its line;
* ``cybeta_wing``: Datcom 5.1.1.1's dihedral term, -0.0001 |Gamma| per deg, written out with
  App. A's 12 deg anhedral (thesis line 286), and against the WING ALONE line, which adds only the
  C_L^2 term the module leaves out;
* ``interference_ki``: Fig. 5.2.1.1-6's two straight lines written out, on the model's high wing
  and on the same wing moved below the body;
* ``cnbeta_wing_per_cl2``: eq. 5.1.3.1-a written out at M = 0 with App. A's planform, the CG and
  the wing's a.c. typed from their sources, and its Mach factor (eq. 5.1.3.1-b) written out.
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import pytest

from pyanalysis.datcom import sideslip as S

from conftest import quotes_off_their_lines, thesis_lines

OUT = Path(__file__).resolve().parent / "data" / "datcom" / "datcom.out"
OUT_QUOTES = {  # datcom.out line: text (the M 0.2 flight condition, then the alpha 0 rows), per deg
    204: "0.200     500.00     222.88   2.0783E+03     516.887     1.3944E+06",   # WING ALONE: Re per ft
    208: "0.0    0.006    0.060   -0.0143   0.060    0.006   -0.239    3.356E-02   -8.084E-03   -1.203E-03",
    318: "0.200     500.00     222.88   2.0783E+03     516.887     1.3944E+06",   # WING-BODY
    322: "0.0    0.015    0.070   -0.0134   0.070    0.015   -0.192    5.423E-02   -1.512E-03   -3.459E-03   "
         "-3.089E-03",
}
RE_PER_FT_M02 = 1.3944E+06     # lines 204, 318
CNB_WING_BODY = -3.089E-03     # line 322, per deg: Datcom 5.2.3.1's body term
CYB_WING_ALONE = -1.203E-03    # line 208, per deg: 5.1.1.1, the dihedral and C_L^2 terms
THESIS_QUOTES = {
    286: "The wings have a large anhedral angle, 12°",
    1494: "(2.797)", 1484: "56 / 140 = .4", 1496: "(0.84)",
    1769: "\\frac{x_{a.c.}}{c_r W(B)} = .6545",
}
A_W, C_R_IN, LAMBDA, TAN_LE, XAC_OVER_CR = 2.797, 140.0, 0.4, 0.84, 0.6545
X_CG_IN = 61.75       # aircraft/P1127/P1127.xml CG: 0.12 MAC (docs/data-provenance.md)
MAC_IN = 2.0 / 3.0 * C_R_IN * (1 + LAMBDA + LAMBDA ** 2) / (1 + LAMBDA)   # 104 in
PER_RAD = 180.0 / math.pi


def test_thesis_and_output_quotes_are_on_their_lines():
    """Every line of the thesis and of the stored Digital Datcom output this file types a number
    from holds it (whitespace-normalised)."""
    out = OUT.read_text().splitlines()
    assert not quotes_off_their_lines(out, OUT_QUOTES)
    assert "WING ALONE CONFIGURATION" in out[196] and "WING-BODY CONFIGURATION" in out[310]
    bad = quotes_off_their_lines(thesis_lines(), THESIS_QUOTES)
    assert not bad, bad


@pytest.fixture(scope="module")
def geo():
    from pyanalysis.datcom import geometry
    from pyanalysis.model import load_fdm
    return geometry(load_fdm())


def test_beta_factor_and_its_subsonic_range():
    """beta = sqrt(1 - M^2) (worked out here); Mach numbers outside Datcom's subsonic methods,
    0 <= M < 1, are refused with a ValueError saying so."""
    assert S.PER_DEG == pytest.approx(PER_RAD, rel=1e-15)
    for m in (0.0, 0.2, 0.6):
        assert S.beta_factor(m) == pytest.approx(math.sqrt(1 - m * m), rel=1e-15)
    for m in (1.0, 1.4, -0.1):
        with pytest.raises(ValueError, match="subsonic"):
            S.beta_factor(m)


def test_body_krl_is_digital_datcoms_fit():
    """K_Rl as Digital Datcom fits Fig. 5.2.3.1-9: 1 + ln(Re_l/10^6)/4.86 (at Re_l = 10^7:
    1 + ln(10)/4.86 = 1.4738), held at 1 at and below the chart's first value, Re_l = 10^6, so
    that it is continuous there and bounded in the hover (Re_l = 0)."""
    assert S.body_krl(1e7) == pytest.approx(1 + math.log(10.0) / 4.86, rel=1e-15)
    assert S.body_krl(0.0) == 1.0 and S.body_krl(1e6) == 1.0
    assert S.body_krl(1e6 * (1 + 1e-9)) == pytest.approx(1.0, abs=1e-9)


def test_body_cnbeta_is_digital_datcoms_wing_body_line(geo):
    """Datcom 5.2.3.1, -57.3 K_N K_Rl (S_Bs/S)(l_B/b), on the model's geometry at the output's
    Reynolds number (1.3944e6 per ft times l_B), against the WING-BODY line's CNB at M 0.2
    (datcom.out line 322: the body's 5.2.3.1 term and nothing else), per rad. Tolerance 0.5 %: the
    same method on the same geometry, Fig. 5.2.3.1-8's three stages read by two interpolators
    between the same digitized curves (the output prints four figures, 0.02 %); a K_N, S_Bs or
    K_Rl in error by a few per cent fails."""
    got = S.cnbeta_body(geo, RE_PER_FT_M02 * geo.body_length_ft)
    assert got == pytest.approx(CNB_WING_BODY * PER_RAD, rel=5e-3)


def test_wing_cybeta_is_datcom_5_1_1_1_s_dihedral_term(geo):
    """Datcom 5.1.1.1's dihedral term, (C_Y_beta)_Gamma = -0.0001 |Gamma| per deg, with App. A's
    12 deg anhedral (thesis line 286): -0.0012 per deg, per rad times 57.3 (round-off). Digital
    Datcom's WING ALONE line (datcom.out line 208) adds the C_L^2 term the module leaves out,
    "under 0.001 per rad here" (its docstring): within that of it."""
    want = -0.0001 * 12.0 * PER_RAD
    assert S.cybeta_wing(geo) == pytest.approx(want, rel=1e-12)
    assert S.cybeta_wing(geo) == pytest.approx(CYB_WING_ALONE * PER_RAD, abs=1e-3)


def test_interference_ki_is_fig_5_2_1_1_6_s_two_lines(geo):
    """Fig. 5.2.1.1-6 as two straight lines in 2z/d (z the exposed root's quarter chord below
    the body centreline, d the body's width at the wing): 1 - 0.85 (2z/d) for the model's high
    wing (2z/d < 0), and 1 + 0.49 (2z/d) for the same wing moved below the centreline; K_i > 1
    either way (the wing raises the body's side force). Round-off only."""
    zeta = 2 * geo.exposed_root_height_ft / geo.body_width_at_wing_ft
    assert zeta < 0
    assert S.interference_ki(geo) == pytest.approx(1 - 0.85 * zeta, rel=1e-15)
    low = replace(geo, wing_height_ft=-geo.wing_height_ft)
    zeta_low = 2 * low.exposed_root_height_ft / low.body_width_at_wing_ft
    assert zeta_low > 0
    assert S.interference_ki(low) == pytest.approx(1 + 0.49 * zeta_low, rel=1e-15)
    assert S.interference_ki(geo) > 1 and S.interference_ki(low) > 1


def test_wing_cnbeta_per_cl2_is_eq_5_1_3_1_a(geo):
    """Datcom eq. 5.1.3.1-a at M = 0, written out with App. A's planform (A 2.797; Lambda_c/4 from
    tan Lambda_LE 0.84 by eq. 2.2.2-1) and x-bar from the CG (61.75 in) to the wing's a.c.
    (0.6545 c_r) over c-bar (104 in):
    1/(4 pi A) - tan L/(pi A (A + 4 cos L)) (cos L - A/2 - A^2/(8 cos L) + 6 x-bar sin L/A).
    Tolerance 3e-4 relative: the XML's span (22.81 ft for 22.8087) moves A by 1.1e-4, and the
    expression, ratios of low powers of A, by at most a couple of times that. And its Mach factor,
    eq. 5.1.3.1-b written out, at M 0.3:
    (A + 4 cos L)/(AB + 4 cos L) (A^2 B^2 + 4AB cos L - 8 cos^2 L)/(A^2 + 4A cos L - 8 cos^2 L),
    B = sqrt(1 - M^2 cos^2 L), on the model's own A and sweep (round-off)."""
    tan_c4 = TAN_LE - 1.0 / A_W * (1 - LAMBDA) / (1 + LAMBDA)
    L = math.atan(tan_c4)
    c, s, t = math.cos(L), math.sin(L), tan_c4
    xbar = (XAC_OVER_CR * C_R_IN - X_CG_IN) / MAC_IN
    A = A_W
    want = 1 / (4 * math.pi * A) - t / (math.pi * A * (A + 4 * c)) * (c - A / 2 - A * A / (8 * c) + 6 * xbar * s / A)
    assert S.cnbeta_wing_per_cl2(geo, 0.0) == pytest.approx(want, rel=3e-4)
    A, L = geo.aspect_ratio, math.radians(geo.sweep_c4_deg)
    c = math.cos(L)
    B = math.sqrt(1 - (0.3 * c) ** 2)
    f = (A + 4 * c) / (A * B + 4 * c) * (A * A * B * B + 4 * A * B * c - 8 * c * c) / (A * A + 4 * A * c - 8 * c * c)
    assert S.cnbeta_wing_per_cl2(geo, 0.3) == pytest.approx(f * S.cnbeta_wing_per_cl2(geo, 0.0), rel=1e-12)
