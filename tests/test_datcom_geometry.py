"""pyanalysis.datcom.geometry: the geometry Datcom's lateral-directional methods read.

What is checked, and where each expectation comes from:

* the planform, body and tailplane against App. A's numbers, typed with their thesis lines, each
  to its printed digits (the wing's half-chord sweep .534 by eq. 2.2.2-1, Lambda_c/4 "34°", the
  tail's A/K [beta^2 + tan^2 Lambda_c/2]^(1/2) = 3.52, l_B/d = 509.92/74, S_e = 132.1 ft^2);
* every length :func:`geometry` reads from the XML against the XML read here independently with
  xml.etree (aircraft/P1127/P1127.xml, P1127-aerodynamics.xml), converted to ft;
* the derived quantities against their formulas worked out here: Datcom 2.2.2-1's sweep at the
  leading and trailing edges, Datcom 5.3.1.1's fin panel carried to the body centreline, the
  body's side area (numpy.trapezoid on the XML's profile), the exposed panel of a tapered wing and
  Datcom 4.2.1.1's x_0 on a body whose area never falls, solved by hand;
* bad input: a depth profile that does not start at the nose or does not increase.
"""

from __future__ import annotations

import importlib
import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from pyanalysis.errors import ModelFileError
from pyanalysis.model import jsbsim_root, load_fdm

from conftest import quotes_off_their_lines, thesis_lines

G = importlib.import_module("pyanalysis.datcom.geometry")  # the package's ``geometry`` is the function

THESIS_QUOTES = {
    1474: "(132.1/186)",            # S_e and S_w, ft^2
    1494: "(2.797)",                # A
    1484: "56 / 140 = .4",          # c_t, c_r [in], lambda
    1496: "(0.84)",                 # tan Lambda_LE
    1725: "constant incidence of 1.75",
    286: "The wings have a large anhedral angle, 12°",
    1415: "= 6.60",                 # the wing section's c_l_alpha, per rad
    1425: "K = c_{l\\alpha}/2\\pi = 1.05",
    1437: "\\tan \\Lambda_{c/2} = \\tan \\Lambda_0 - 4/A [1/2(1-\\lambda)/(1+\\lambda)] \\quad 2.2.2-1",
    1439: "\\tan \\Lambda_{c/2} = .534",
    1557: "\\Lambda_{c/4} = 34^\\circ",
    1589: "509.92}{74}",            # l_B / d
    1755: "-.5(144)",               # the nose l_N = 144 in ahead of the apex
    1769: "\\frac{x_{a.c.}}{c_r W(B)} = .6545",
    1789: "\\frac{21}{67}",         # the tail's chords, in
    1735: "A = 3.26",               # the tail's aspect ratio
    1733: "= 6.28 + .33 = 6.61",    # the tail section's c_l_alpha, per rad
    1739: "A/K [\\beta^2 + \\tan^2 \\Lambda_{c/2}] = 3.52",
}
S_W, S_E, A_W, C_R_IN, C_T_IN, TAN_LE = 186.0, 132.1, 2.797, 140.0, 56.0, 0.84
I_W_DEG, ANHEDRAL_DEG, CLA_WING, CLA_TAIL = 1.75, 12.0, 6.60, 6.61
L_B_IN, D_IN, L_NOSE_IN, XAC_OVER_CR = 509.92, 74.0, 144.0, 0.6545
C_RT_IN, C_TT_IN, A_TAIL, TAIL_SWEEP_PARAM = 67.0, 21.0, 3.26, 3.52

AIRCRAFT = jsbsim_root() / "aircraft" / "P1127" / "P1127.xml"
AERO = jsbsim_root() / "aircraft" / "P1127" / "P1127-aerodynamics.xml"


def test_thesis_quotes_are_on_their_lines():
    """Every thesis line this file cites holds the text quoted for it (whitespace-normalised)."""
    bad = quotes_off_their_lines(thesis_lines(), THESIS_QUOTES)
    assert not bad, bad


@pytest.fixture(scope="module")
def geo():
    return G.geometry(load_fdm())


def test_the_wing_is_app_a_s(geo):
    """The wing as App. A gives it: S 186 ft^2, A 2.797 (to the XML span's rounding, 22.81 ft for
    22.8087: 1.1e-4 in A, so 2e-4), c_r 140 in, lambda 0.4, tan Lambda_LE 0.84, i_w 1.75 deg, Gamma -12 deg (an
    anhedral), kappa = 6.60/(2 pi) (App. A's K = 1.05 to its two decimals), the wing's a.c. at
    0.6545 c_r (4.3.2.1-d), the MAC (2/3) c_r (1 + l + l^2)/(1 + l) = 104 in, and the exposed
    panels' area App. A's S_e = 132.1 ft^2 (the panel is solved for it: 1e-9)."""
    assert geo.S_ft2 == S_W
    assert geo.aspect_ratio == pytest.approx(A_W, rel=2e-4)
    assert geo.root_chord_ft == pytest.approx(C_R_IN / 12.0, rel=1e-12)
    assert geo.taper == pytest.approx(C_T_IN / C_R_IN, rel=1e-12)
    assert geo.tan_le == TAN_LE and geo.incidence_deg == I_W_DEG and geo.dihedral_deg == -ANHEDRAL_DEG
    assert geo.kappa == pytest.approx(CLA_WING / (2 * math.pi), rel=1e-12)
    assert round(geo.kappa, 2) == 1.05
    assert geo.wing_ac_x_ft == pytest.approx(XAC_OVER_CR * C_R_IN / 12.0, rel=1e-12)
    lam = C_T_IN / C_R_IN
    assert geo.cbar_ft * 12.0 == pytest.approx(2 / 3 * C_R_IN * (1 + lam + lam * lam) / (1 + lam), rel=1e-9)
    assert geo.exposed_area_ft2 == pytest.approx(S_E, rel=1e-9)


def test_the_sweeps_are_datcom_2_2_2_1_s(geo):
    """Datcom 2.2.2-1, tan Lambda_n = tan Lambda_LE - (4n/A)(1 - l)/(1 + l): at n = 0 the leading
    edge; at n = 1 the trailing edge, tan Lambda_TE = (b/2 tan Lambda_LE + c_t - c_r)/(b/2) by the
    planform's corners, to what the reference area leaves (the formula's A is b^2/S with App. A's
    S = 186 ft^2, the trapezoid (c_r + c_t) b/2 being 186.28: its term 4(1 - l)/(A(1 + l)) = 0.61
    is 0.15 % larger, 0.0009, so 0.0012); at n = 1/2 App. A's .534 (thesis line 1439, three decimals:
    5e-4); Lambda_c/4 App. A's 34 deg "from Hawker Siddeley" (line 1557, to the degree: 0.5 deg)."""
    assert geo.tan_sweep(0.0) == pytest.approx(TAN_LE, rel=1e-12)
    half_b = geo.b_ft / 2.0
    te = (half_b * TAN_LE + geo.tip_chord_ft - geo.root_chord_ft) / half_b
    assert geo.tan_sweep(1.0) == pytest.approx(te, abs=1.2e-3)
    assert geo.tan_sweep(0.5) == pytest.approx(0.534, abs=5e-4)
    assert math.tan(math.radians(geo.sweep_c2_deg)) == pytest.approx(geo.tan_sweep(0.5), rel=1e-12)
    assert geo.sweep_c4_deg == pytest.approx(34.0, abs=0.5)


def test_the_body_and_tailplane_are_app_a_s(geo):
    """The body: l_B = 509.92 in, the nose 144 in ahead of the apex, its largest depth App. A's
    equivalent diameter 74 in, so l_B/d = 509.92/74 (thesis line 1589). The tailplane: chords 67
    and 21 in, aspect ratio 4 S_h/(c_r + c_t)^2 = App. A's 3.26 (to the XML area's rounding,
    43.83 ft^2: 1e-4), kappa 6.61/(2 pi), and its half-chord sweep App. A's: A/K [1 + tan^2
    Lambda_c/2]^(1/2) = 3.52 (thesis line 1739, three figures: the 0.005 on 3.52 moves tan by
    0.0034)."""
    assert geo.body_length_ft == pytest.approx(L_B_IN / 12.0, rel=1e-12)
    assert geo.nose_x_ft == pytest.approx(-L_NOSE_IN / 12.0, rel=1e-12)
    assert geo.body_max_depth_ft == pytest.approx(D_IN / 12.0, rel=1e-12)
    assert geo.fineness_ratio == pytest.approx(L_B_IN / D_IN, rel=1e-12)
    assert (geo.htail_root_chord_ft, geo.htail_tip_chord_ft) == pytest.approx((C_RT_IN / 12.0, C_TT_IN / 12.0))
    assert geo.htail_aspect_ratio == pytest.approx(A_TAIL, rel=1e-4)
    assert geo.htail_kappa == pytest.approx(CLA_TAIL / (2 * math.pi), rel=1e-12)
    K = CLA_TAIL / (2 * math.pi)
    assert geo.htail_tan_half_chord == pytest.approx(math.sqrt((TAIL_SWEEP_PARAM * K / A_TAIL) ** 2 - 1.0), abs=0.004)


def _prop(root, name):
    for p in root.iter("property"):
        if (p.text or "").strip() == name and p.get("value") is not None:
            return float(p.get("value"))
    raise LookupError(name)


def _force_location(root, name):
    for f in root.iter("force"):
        if f.get("name") == name:
            loc = f.find("location")
            return float(loc.find("x").text), float(loc.find("z").text)
    raise LookupError(name)


def test_every_length_read_from_the_xml(geo):
    """What :func:`geometry` reads, against the XML read here with xml.etree: the lateral
    geometry (fin, ailerons, rudder, wing height), the CG, the tail and fin force stations, the
    depth profile (stations times l_B), each in ft. Exact: the same numbers, divided by 12."""
    ac, aero = ET.parse(AIRCRAFT).getroot(), ET.parse(AERO).getroot()
    ft = 1.0 / 12.0
    assert geo.fin_exposed_span_ft == pytest.approx(_prop(ac, "geometry/fin-exposed-span-in") * ft, rel=1e-12)
    assert geo.fin_root_le_x_ft == pytest.approx(_prop(ac, "geometry/fin-root-le-x-in") * ft, rel=1e-12)
    assert geo.wing_height_ft == pytest.approx(_prop(ac, "geometry/wing-root-height-in") * ft, rel=1e-12)
    assert geo.aileron_eta == (_prop(ac, "geometry/aileron-inboard-span-fraction"),
                               _prop(ac, "geometry/aileron-outboard-span-fraction"))
    assert geo.aileron_chord_fraction == _prop(ac, "geometry/aileron-chord-fraction")
    assert geo.rudder_chord_fraction == _prop(ac, "geometry/rudder-chord-fraction")
    assert geo.rudder_span_fraction == _prop(ac, "geometry/rudder-span-fraction")
    cg = ac.find("mass_balance/location")
    assert geo.x_cg_ft == pytest.approx(float(cg.find("x").text) * ft, rel=1e-12)
    assert geo.z_cg_ft == pytest.approx(float(cg.find("z").text) * ft, abs=1e-12)
    x, z = _force_location(ac, "tail-lift-z")
    assert (geo.htail_ac_x_ft, geo.htail_ac_z_ft) == pytest.approx((x * ft, z * ft), rel=1e-12)
    x, z = _force_location(ac, "fin-side-force")
    assert (geo.fin_ac_x_ft, geo.fin_ac_z_ft) == pytest.approx((x * ft, z * ft), rel=1e-12)
    fn = next(f for f in aero.iter("function") if f.get("name") == "geometry/fuselage-depth-in")
    table = np.array([[float(v) for v in row.split()] for row in fn.find("table/tableData").text.strip().splitlines()])
    assert geo.body_x_ft == pytest.approx(table[:, 0] * L_B_IN * ft, rel=1e-12)
    assert geo.body_depth_ft == pytest.approx(table[:, 1] * ft, rel=1e-12)
    # the body's side projection: the profile's integral (numpy's trapezoid on the XML's table)
    assert geo.body_side_area_ft2 == pytest.approx(np.trapezoid(table[:, 1] * ft, table[:, 0] * L_B_IN * ft), rel=1e-12)


def test_the_fin_panel_is_datcom_5_3_1_1_s(geo):
    """Datcom 5.3.1.1's fin: the exposed panel (span b_e, area S_e, taper l_e from the XML)
    carried to the body centreline, worked out here: r_1 half the body's depth under the exposed
    root's quarter chord, b_v = b_e + r_1, the exposed root chord c_e = 2 S_e/(b_e (1 + l_e)), the
    panel's root chord c_e + (c_e - l_e c_e) r_1/b_e (its edges carried on), S_v = (c_rv + c_t)
    b_v/2, taper c_t/c_rv. The XML carries 2 r_1 to six figures (46.0003 in): 1e-5."""
    ac = ET.parse(AIRCRAFT).getroot()
    b_e, S_e = _prop(ac, "geometry/fin-exposed-span-in") / 12.0, _prop(ac, "geometry/fin-exposed-area-ft2")
    lam_e = _prop(ac, "geometry/fin-exposed-taper-ratio")
    r1 = geo.fin_root_depth_ft / 2.0
    c_e = 2.0 * S_e / (b_e * (1.0 + lam_e))
    c_t = lam_e * c_e
    c_rv = c_e + (c_e - c_t) * r1 / b_e
    b_v = b_e + r1
    assert geo.fin_exposed_root_chord_ft == pytest.approx(c_e, rel=1e-9)
    assert geo.fin_span_ft == pytest.approx(b_v, rel=1e-5)
    assert geo.fin_area_ft2 == pytest.approx((c_rv + c_t) * b_v / 2.0, rel=1e-5)
    assert geo.fin_taper == pytest.approx(c_t / c_rv, rel=1e-5)


def test_exposed_semispan_of_a_tapered_panel():
    """A straight-tapered wing (c_r 10 ft, taper 0.5, semispan 10 ft): outboard of y_0 = 2 ft the
    chord is 10 (1 - 0.05 y_0) = 9 ft, so both exposed panels have (9 + 5)(10 - 2) = 112 ft^2, and
    112 ft^2 gives an exposed semispan of 8 ft (worked by hand). The bisection's 200 halvings:
    1e-12."""
    assert G.exposed_semispan_ft(10.0, 0.5, 10.0, 112.0) == pytest.approx(8.0, rel=1e-12)


def test_x0_of_a_body_whose_area_never_falls():
    """Datcom 4.2.1.1's x_1 is where the area falls fastest; on a cylinder it never falls, and x_1
    is then the body's length, so x_0 = 0.378 l_B + 0.527 l_B = 0.905 l_B (worked by hand)."""
    x = np.linspace(0.0, 12.0, 7)
    x1, x0 = G.body_x0_ft(x, np.full_like(x, 3.0))
    assert x1 == pytest.approx(12.0) and x0 == pytest.approx(0.905 * 12.0)


@pytest.mark.parametrize("stations", [[0.1, 0.5, 1.0], [0.0, 0.6, 0.5, 1.0]], ids=["not-at-the-nose", "decreasing"])
def test_a_profile_that_does_not_start_at_the_nose_and_increase_is_refused(monkeypatch, stations):
    """Bad input: a depth profile whose stations do not start at 0 (the nose) or do not increase
    is refused with a ModelFileError naming the table."""
    real = G.xml_table

    def fake(name, root=None):
        if name == "geometry/fuselage-depth-in":
            return "geometry/fuselage-station-fraction", np.array(stations), np.full(len(stations), 40.0)
        return real(name, root)
    monkeypatch.setattr(G, "xml_table", fake)
    with pytest.raises(ModelFileError, match="geometry/fuselage-depth-in"):
        G.geometry(load_fdm())
