"""pyanalysis.datcom.rates: Datcom's roll- and yaw-rate derivatives of the wing and the tails.

What is checked, and where each expectation comes from:

* the closed-form pieces written out here: the compressible sweep Lambda_beta (atan(tan/beta)),
  Datcom 7.1.2.2's dihedral factor 1 - 4 (z/b) sin G + 12 (z/b)^2 sin^2 G with App. A's anhedral
  (thesis line 286) and the wing root's height, 7.1.2.1's dihedral term of C_Y_p, 7.1.2.3's
  C_n_p/C_L at M = 0, 7.1.3.2's dihedral term of C_l_r and its Mach factor;
* the wing's C_l_r (7.1.3.2), fed Digital Datcom's own wing lift, against its WING ALONE line of
  the stored output (tests/data/datcom/datcom.out), at alpha 0 and 4 deg;
* bad input: a Mach number outside the subsonic methods.
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from pyanalysis.datcom import rates as R

from conftest import quotes_off_their_lines, thesis_lines

OUT = Path(__file__).resolve().parent / "data" / "datcom" / "datcom.out"
OUT_QUOTES = {  # WING ALONE, M 0.2 (datcom.out lines), per deg
    204: "0.200     500.00     222.88",
    208: "0.0    0.006    0.060",        # alpha 0: C_D, C_L
    210: "4.0    0.016    0.206",        # alpha 4: C_D, C_L
    222: "0.200     500.00     222.88",
    227: "0.00    3.116E-02   -1.062E-02       NDM          NDM       -4.422E-03    3.165E-03   -3.499E-05   "
         "-4.298E-05    8.777E-05",
    229: "4.00                                                        -4.749E-03    4.057E-03   -9.462E-05   "
         "-8.511E-05    8.563E-04",
}
DD_WING = {0.0: (0.060, 8.777E-05), 4.0: (0.206, 8.563E-04)}   # alpha: (C_L, CLR per deg), lines 208-229
THESIS_QUOTES = {286: "The wings have a large anhedral angle, 12°", 1494: "(2.797)", 1474: "(132.1/186)"}
GAMMA_DEG = -12.0      # thesis line 286: an anhedral
B_FT = math.sqrt(2.797 * 186.0)   # thesis lines 1494, 1474: b = sqrt(A S)
Z_WING_IN = 30.0       # aircraft/P1127/P1127.xml geometry/wing-root-height-in (the CG is on the FDL)
PER_RAD = 180.0 / math.pi


def test_thesis_and_output_quotes_are_on_their_lines():
    """Every line of the thesis and of the stored Digital Datcom output this file types a number
    from holds it (whitespace-normalised); lines 204-229 are the WING ALONE configuration's."""
    out = OUT.read_text().splitlines()
    assert not quotes_off_their_lines(out, OUT_QUOTES)
    assert "WING ALONE CONFIGURATION" in out[196] and "WING ALONE CONFIGURATION" in out[214]
    bad = quotes_off_their_lines(thesis_lines(), THESIS_QUOTES)
    assert not bad, bad


@pytest.fixture(scope="module")
def geo():
    from pyanalysis.datcom import geometry
    from pyanalysis.model import load_fdm
    return geometry(load_fdm())


def test_compressible_sweep_and_the_subsonic_range(geo):
    """Lambda_beta = atan(tan(Lambda_c/4)/beta), beta = sqrt(1 - M^2), worked out here at M 0 and
    0.3; a Mach number of 1 or more is refused with a ValueError (the methods are subsonic)."""
    t = geo.tan_sweep(0.25)
    assert R.sweep_beta_deg(t, 0.0) == pytest.approx(math.degrees(math.atan(t)), rel=1e-15)
    assert R.sweep_beta_deg(t, 0.3) == pytest.approx(math.degrees(math.atan(t / math.sqrt(1 - 0.09))), rel=1e-15)
    with pytest.raises(ValueError, match="subsonic"):
        R.clp_zero_lift(geo, 1.2)


def test_dihedral_factor_is_datcom_7_1_2_2_s(geo):
    """(C_l_p)_G/(C_l_p)_G=0 = 1 - 4 (z/b) sin G + 12 (z/b)^2 sin^2 G (Datcom 7.1.2.2), z the wing
    root chord plane's 30 in above the CG, b = sqrt(A S) from App. A, G = -12 deg: worked out here
    (1e-4 relative: the XML's span, 22.81 ft for 22.809, moves z/b by 6e-5). The roll damping with
    it is the roll damping without it times the factor (round-off)."""
    zb, s = Z_WING_IN / 12.0 / B_FT, math.sin(math.radians(GAMMA_DEG))
    want = 1 - 4 * zb * s + 12 * zb * zb * s * s
    assert R.dihedral_factor(geo) == pytest.approx(want, rel=1e-4)
    for m in (0.0, 0.2):
        assert R.clp_zero_lift(geo, m) == pytest.approx(R.clp_zero_lift(geo, m, dihedral=False) * want, rel=1e-4)


def test_cyp_dihedral_term_is_datcom_7_1_2_1_s(geo):
    """Datcom 7.1.2.1's dihedral term, 3 sin G (1 - 4 (z/b) sin G)(C_l_p)_G=0,C_L=0, written out with
    the anhedral, z and b as above (1e-4, the span's rounding). With an anhedral (sin G < 0) and a
    negative roll damping it is positive."""
    zb, s = Z_WING_IN / 12.0 / B_FT, math.sin(math.radians(GAMMA_DEG))
    for m in (0.0, 0.3):
        want = 3 * s * (1 - 4 * zb * s) * R.clp_zero_lift(geo, m, dihedral=False)
        assert R.cyp_dihedral(geo, m) == pytest.approx(want, rel=1e-4)
        assert R.cyp_dihedral(geo, m) > 0


def test_cnp_per_cl_at_zero_mach_is_datcom_7_1_2_3_s(geo):
    """Datcom 7.1.2.3 at M = 0 (its Mach factor is then 1): (C_n_p/C_L) = -(1/6) [A + 6 (A + cos L)
    (x-bar tan L/A + tan^2 L/12)]/(A + 4 cos L), L = Lambda_c/4, x-bar the CG to the wing's a.c.
    over the exposed MAC (the normalization the module follows, Digital Datcom's), written out on
    the model's geometry. Round-off only."""
    A, L = geo.aspect_ratio, math.radians(geo.sweep_c4_deg)
    x = (geo.wing_ac_x_ft - geo.x_cg_ft) / geo.exposed_mac_ft
    want = -(A + 6 * (A + math.cos(L)) * (x * math.tan(L) / A + math.tan(L) ** 2 / 12)) / (6 * (A + 4 * math.cos(L)))
    assert R.cnp_per_cl(geo, 0.0) == pytest.approx(want, rel=1e-12)


def test_clr_dihedral_term_and_mach_factor_are_datcom_7_1_3_2_s(geo):
    """Datcom 7.1.3.2: the dihedral term G pi A sin L/(12 (A + 4 cos L)) (G in rad, A the exposed
    panel's), and the Mach factor of C_l_r/C_L, written out here:
    [1 + A(1 - B^2)/(2B(AB + 2 cos L)) + (AB + 2 cos L)/(AB + 4 cos L) tan^2 L/8] /
    [1 + (A + 2 cos L)/(A + 4 cos L) tan^2 L/8], B = sqrt(1 - M^2 cos^2 L), at M 0.3. Round-off."""
    A, L = geo.exposed_aspect_ratio, math.radians(geo.sweep_c4_deg)
    c, t = math.cos(L), math.tan(L)
    dihedral = math.radians(GAMMA_DEG) * math.pi * A * math.sin(L) / (12 * (A + 4 * c))
    assert R.clr_dihedral(geo) == pytest.approx(dihedral, rel=1e-12)
    B = math.sqrt(1 - (0.3 * c) ** 2)
    f = (1 + A * (1 - B * B) / (2 * B * (A * B + 2 * c)) + (A * B + 2 * c) / (A * B + 4 * c) * t * t / 8) / \
        (1 + (A + 2 * c) / (A + 4 * c) * t * t / 8)
    assert R.clr_per_cl(geo, 0.3) == pytest.approx(f * R.clr_per_cl(geo, 0.0), rel=1e-12)


@pytest.mark.parametrize("alpha", [0.0, 4.0])
def test_wing_clr_with_digital_datcoms_lift_is_its_wing_alone_line(geo, alpha):
    """Datcom 7.1.3.2 for the wing, C_L (C_l_r/C_L) + the dihedral term, fed Digital Datcom's own
    wing-alone C_L (datcom.out lines 208, 210), against its WING ALONE CLR at M 0.2 (lines 227,
    229), per rad. Tolerance 1.6e-4 per rad: C_L is printed to three decimals (0.0005), times
    C_l_r/C_L of 0.30 per rad, 1.5e-4; CLR itself to four figures (under 3e-6 per rad); the
    dihedral term alone is -0.013 per rad, so a sign or factor in it fails."""
    cl, clr_per_deg = DD_WING[alpha]
    got = cl * R.clr_per_cl(geo, 0.2) + R.clr_dihedral(geo)
    assert got == pytest.approx(clr_per_deg * PER_RAD, abs=1.6e-4)
