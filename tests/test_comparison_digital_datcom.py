"""pyanalysis.comparison.digital_datcom: every derivative Digital Datcom prints, beside the model's.

What is checked, and where each expectation comes from:

* the ``datcom`` column is Digital Datcom's stored output for the model's deck
  (tests/data/datcom/datcom.out, tests/data/datcom/README.md), the values typed here from their
  lines of that file (checked to be on them) and turned from per degree into per rad;
* the longitudinal ``model`` column is the thesis's airframe as App. A and Sec. IV give it,
  worked out here from typed thesis numbers: C_L_alpha = a_WB + a_T (S_T/S)(1 - d eps/d alpha),
  C_m_alpha about the CG with h_nWB = 68 in, the tail's C_L_q, C_m_q and the downwash lag with
  the thesis's (1 - d eps/d alpha) (docs/errata.md E23);
* issue 25's bound (``BAND``: 10 % or 0.01 per rad) on rows made up here;
* the rows Digital Datcom prints once (at alpha 0) appear once per Mach number;
* bad input: text that is not Digital Datcom's output.

(The lateral ``model`` column against Digital Datcom is tests/test_source_digital_datcom.py's.)
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from pyanalysis.comparison import digital_datcom as D

from conftest import quotes_off_their_lines, thesis_lines

OUT = Path(__file__).resolve().parent / "data" / "datcom" / "datcom.out"
PER_RAD = 180.0 / math.pi

# Digital Datcom's output, WING-BODY-VERTICAL TAIL-HORIZONTAL TAIL, M 0.2 (datcom.out lines), per deg
OUT_QUOTES = {
    515: "0.200     500.00     222.88",   # the flight condition of the next lines: M 0.2, 500 ft
    519: "0.0    0.017    0.053    0.0323   0.053    0.017    0.614    5.619E-02   -7.167E-03   -1.017E-02    "
         "2.860E-03   -8.528E-04",
    521: "4.0    0.023    0.281    0.0046   0.282    0.004    0.016    5.796E-02   -6.742E-03",
    545: "0.00    1.153E-01   -8.381E-02     5.643E-02   -1.489E-01   -4.565E-03    3.165E-03   -3.499E-05   "
         "-1.059E-02    1.554E-03",
    547: "4.00                               6.372E-02   -1.682E-01   -4.850E-03    4.891E-03   -8.389E-04   "
         "-1.078E-02    1.589E-03",
    1017: "0.0         3.778E-04   1.889E-04  -1.889E-04  -3.778E-04",   # CN at (delta_L - delta_R) = -20..20
    1028: "10.0           -10.0           2.0145E-02",                    # (CL)ROLL at delta_L = 10 deg
}
DD_M02 = {  # (term, alpha) -> per deg, from the lines above
    ("CLA", 0.0): 5.619E-02, ("CMA", 0.0): -7.167E-03, ("CYB", 0.0): -1.017E-02, ("CNB", 0.0): 2.860E-03,
    ("CLB", 0.0): -8.528E-04, ("CLA", 4.0): 5.796E-02, ("CMA", 4.0): -6.742E-03,
    ("CLQ", 0.0): 1.153E-01, ("CMQ", 0.0): -8.381E-02, ("CLAD", 0.0): 5.643E-02, ("CMAD", 0.0): -1.489E-01,
    ("CLP", 0.0): -4.565E-03, ("CYP", 0.0): 3.165E-03, ("CNP", 0.0): -3.499E-05, ("CNR", 0.0): -1.059E-02,
    ("CLR", 0.0): 1.554E-03, ("CLP", 4.0): -4.850E-03, ("CYP", 4.0): 4.891E-03, ("CNP", 4.0): -8.389E-04,
    ("CNR", 4.0): -1.078E-02, ("CLR", 4.0): 1.589E-03,
}
CN_20_ALPHA0 = -3.778E-04     # line 1017: CN at (delta_L - delta_R) = 20 deg, alpha 0: 10 deg each
CL_ROLL_10 = 2.0145E-02       # line 1028: (CL)ROLL at delta_L = 10, delta_R = -10 deg

THESIS_QUOTES = {
    1476: "a_{WB} = 3.35",                      # wing-body lift-curve slope, flaps up, per rad
    1741: "C_{L\\alpha} = 3.26",                # tail lift-curve slope, per rad
    1735: "A = 3.26",                           # tail aspect ratio
    1789: "\\frac{21}{67}",                     # tail chords, in
    1962: "ALPHAT=(1.-(0.39+(0.61/0.523)*DELJ))*ALPHA",   # the conventional d eps/d alpha = 0.39
    1783: "h_{nWB} 68 in",                      # the wing-body a.c., in aft of the apex
    1474: "(132.1/186)", 1494: "(2.797)", 1484: "56 / 140 = .4", 1496: "(0.84)",
    1809: "16.663}{11.41}",                     # wing-tip quarter chord to tail quarter chord, ft
}
S_W, A_W, C_R, LAMBDA, TAN_LE = 186.0, 2.797, 140.0, 0.4, 0.84
A_WB, A_T, A_TAIL, DEDA, H_NWB_IN = 3.35, 3.26, 3.26, 0.39, 68.0
C_RT, C_TT, L_WT_FT = 67.0, 21.0, 16.663
X_CG_IN = 61.75       # aircraft/P1127/P1127.xml CG: 0.12 MAC (docs/data-provenance.md)

# the geometry the thesis's numbers give (as tests/test_key_numbers.py works it out)
_B_IN = math.sqrt(A_W * S_W) * 12.0
MAC_IN = 2.0 / 3.0 * C_R * (1 + LAMBDA + LAMBDA ** 2) / (1 + LAMBDA)
S_T = A_TAIL * ((C_RT + C_TT) / 2.0) ** 2 / 144.0
X_TAIL_IN = _B_IN / 2.0 * TAN_LE + C_R * LAMBDA / 4.0 + L_WT_FT * 12.0

REL = 3e-3
"""The XML's rounding of the derived numbers it carries (S_T 43.83 for 43.829, the tail a.c.
328.9 for 328.91 in, the CG 61.75 for 61.747 in: 0.05 % of the wing's 6.25 in arm in C_m_alpha)
is under 0.05 %; 0.3 % is six times that, and a term left out or a factor (1 - d eps/d alpha)
too many moves a value by 10 % or more."""


def test_thesis_quotes_are_on_their_lines():
    """Every thesis line this file cites holds the text quoted for it (whitespace-normalised)."""
    bad = quotes_off_their_lines(thesis_lines(), THESIS_QUOTES)
    assert not bad, bad


def test_output_quotes_are_on_their_lines():
    """Every line of the stored Digital Datcom output this file types a value from holds it, and
    lines 519-547 are the whole aircraft's (the configuration named above them)."""
    lines = OUT.read_text().splitlines()
    norm = lambda s: " ".join(s.split())  # noqa: E731
    bad = {n: lines[n - 1] for n, q in OUT_QUOTES.items() if norm(q) not in norm(lines[n - 1])}
    assert not bad, bad
    assert "WING-BODY-VERTICAL TAIL-HORIZONTAL TAIL CONFIGURATION" in lines[507]
    assert "WING-BODY-VERTICAL TAIL-HORIZONTAL TAIL CONFIGURATION" in lines[532]


@pytest.fixture(scope="module")
def rows(data):
    return D.datcom_table(data, OUT.read_text())


def _row(rows, term, mach, alpha):
    (r,) = [x for x in rows if x.term == term and x.mach == mach and x.alpha_deg == alpha]
    return r


def test_the_datcom_column_is_digital_datcoms_output(rows):
    """At M 0.2 every derivative's ``datcom`` value is the stored output's, typed above, per rad
    (times 180/pi); the ailerons per rad of each aileron's deflection, 10 deg each way: (CL)ROLL
    and CN at (delta_L - delta_R) = 20 deg over 10 deg in rad. Exact: a unit conversion."""
    for (term, alpha), per_deg in DD_M02.items():
        assert _row(rows, term, 0.2, alpha).datcom == pytest.approx(per_deg * PER_RAD, rel=1e-12), (term, alpha)
    assert _row(rows, "CLDA", 0.2, 0.0).datcom == pytest.approx(CL_ROLL_10 / math.radians(10.0), rel=1e-12)
    assert _row(rows, "CNDA", 0.2, 0.0).datcom == pytest.approx(CN_20_ALPHA0 / math.radians(10.0), rel=1e-12)


def test_the_longitudinal_model_column_is_app_a_and_section_iv(rows):
    """The longitudinal ``model`` values, worked out here from the thesis's numbers (typed with
    their lines) at Digital Datcom's condition (flaps up, nozzles aft: App. B's conventional
    d eps/d alpha = 0.39), per rad, about the CG, on S_w and c-bar: the tail's share
    a_T S_T/S with S_T = A_T c_avg^2 (A_T 3.26, chords 67 and 21 in), its arm from the CG to the
    tail a.c. (b/2 tan Lambda_LE + c_t/4 + 16.663 ft from the apex), and
    C_L_alpha = a_WB + tail (1 - e'), C_m_alpha = -a_WB (h_nWB - h)/c-bar - tail (1 - e') l_t/c-bar,
    C_L_q = 2 tail l_t/c-bar, C_m_q = -C_L_q l_t/c-bar, C_L_alphadot = C_L_q e' (1 - e') (the
    thesis's lag, E23), C_m_alphadot = -C_L_alphadot l_t/c-bar. ``REL`` says why 0.3 %."""
    tail = A_T * S_T / S_W
    l_t, cbar = (X_TAIL_IN - X_CG_IN) / 12.0, MAC_IN / 12.0
    clq = 2 * tail * l_t / cbar
    clad = clq * DEDA * (1 - DEDA)
    want = {"CLA": A_WB + tail * (1 - DEDA),
            "CMA": -A_WB * (H_NWB_IN - X_CG_IN) / MAC_IN - tail * (1 - DEDA) * l_t / cbar,
            "CLQ": clq, "CMQ": -clq * l_t / cbar, "CLAD": clad, "CMAD": -clad * l_t / cbar}
    for term, w in want.items():
        for r in (x for x in rows if x.term == term):
            assert not r.lateral
            assert r.model == pytest.approx(w, rel=REL), (term, r.mach, r.alpha_deg, r.model, w)


def test_band_is_issue_25s_bound_on_rows_made_up_here():
    """``within_band``: |model - datcom| <= max(10 % of |datcom|, 0.01 per rad) (issue 25), on
    either side of both limits."""
    assert D.BAND == (0.10, 0.01)

    def row(model, datcom):
        return D.DatcomRow("CLP", "7.1.2.2", 0.2, 0.0, model, datcom, True)
    assert row(1.099, 1.0).within_band and row(0.901, 1.0).within_band
    assert not row(1.101, 1.0).within_band and not row(0.899, 1.0).within_band
    assert row(0.059, 0.05).within_band and row(-0.0099, 0.0).within_band   # 0.01 per rad governs
    assert not row(0.061, 0.05).within_band and not row(-0.0101, 0.0).within_band


def test_the_rows_are_every_term_at_every_printed_condition(rows):
    """One row per derivative and flight condition Digital Datcom prints for the whole aircraft:
    M 0.2 and 0.3, alpha 0 and 4 deg, except C_Y_beta, C_n_beta and the pitch rate and lag
    derivatives, which it prints on the alpha 0 line only (datcom.out lines 519-521 and 545-547:
    blank at alpha 4, or not read there); each row with its cause (``CAUSES``) and Datcom sections,
    lateral exactly for the lateral-directional terms."""
    from pyanalysis.datcom.digital import LATERAL_TERMS
    once = {"CYB", "CNB", "CLQ", "CMQ", "CLAD", "CMAD"}
    terms = list(LATERAL_TERMS) + ["CLA", "CMA", "CLQ", "CMQ", "CLAD", "CMAD"]
    want = [(t, m, a) for t in terms for m in (0.2, 0.3) for a in (0.0, 4.0) if not (t in once and a == 4.0)]
    assert [(r.term, r.mach, r.alpha_deg) for r in rows] == want
    for r in rows:
        assert r.cause == D.CAUSES[r.term] and r.sections
        assert r.lateral == (r.term in LATERAL_TERMS)


def test_text_that_is_not_digital_datcoms_output_is_refused(data):
    """Bad input: a file that is not Digital Datcom's output (here a deck's first line) should
    be refused with a ValueError saying that its whole-aircraft block is missing."""
    with pytest.raises(ValueError, match="WING-BODY-VERTICAL TAIL-HORIZONTAL TAIL"):
        D.datcom_table(data, " $FLTCON NMACH=2.0$\n")
