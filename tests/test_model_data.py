"""pyanalysis.model.data: the aircraft's scalar data read from the loaded model, and the
quantities derived from them.

Expected values come from outside the module:

* the thesis (AFIT GAM/AE/68-11, ../shared/thesis/GAM-AE-68-11-winters-1968.txt, each number
  with its line; test_thesis_quotes_are_on_their_lines checks the quotes): the wing's area,
  aspect ratio, chords, sweep and incidence, the body length, the Pegasus's static thrusts, the
  hover intake force, Fig. 11's zero;
* the planform formulas of a straight-tapered wing (MAC = 2/3 c_r (1 + l + l^2)/(1 + l), its
  spanwise station b/6 (1 + 2 l)/(1 + l)), the span sqrt(A S), and the hover moment balance of
  docs/data-provenance.md, each written out here;
* docs/data-provenance.md's estimates (k_y = 0.36 L/2, the CG at 0.12 MAC, 50 in between the
  nozzle pairs), where the thesis gives no number.

Tolerances: the XML types derived numbers rounded (b 22.81 for 22.809 ft, I_yy 23,640 for
23,639 slug ft^2, stations to 0.01 in): REL = 2e-4 is four times the largest of those
roundings (0.005 %), and 0.02 in on a station twice its rounding. Pure arithmetic on the
module's own inputs (a round trip) is held to 1e-12.
"""

import math
from dataclasses import FrozenInstanceError

import pytest

from conftest import quotes_off_their_lines, thesis_lines
from pyanalysis.errors import ModelFileError
from pyanalysis.model import jsbsim_root
from pyanalysis.model.data import (AircraftData, neutral_stick_in, nozzles_from_hover_balance,
                                   with_pitch_radius_of_gyration)

REL = 2e-4  # the module docstring's argument
STATION_IN = 0.02

S_W = 186.0          # thesis line 1474: "(132.1/186)", wing area, ft^2
A_W = 2.797          # thesis line 1494: "(1.4)(2.797)(.765)", aspect ratio
C_R, C_T = 140.0, 56.0   # thesis line 1484: "56 / 140 = .4", root and tip chords, in
TAN_LE = 0.84        # thesis line 1496: "(2.1)(2.797)(0.84)", tan of the leading-edge sweep
I_W_DEG = 1.75       # thesis line 1725: "constant incidence of 1.75"
L_BODY_IN = 509.92   # thesis line 1589: "509.92}{74}", body length, in
T1_0, T2_0 = 6450.0, 7500.0   # thesis lines 1971 "T1=6450.+C1*V", 1991 "T2=7500.+C5*V": static, 95 %, lbf
F_I0 = 200.0         # thesis line 418: "about 200 lbf", the hover intake force
NEUTRAL_STICK_IN = -1.4  # thesis line 2015: "MR=- (LS+1.4)*C7": Fig. 11's zero
CG_RANGE = (0.095, 0.145)  # thesis line 286: "from 0.095 to 0.145" of the MAC

G0 = 32.174          # standard gravity, ft/s^2 (9.80665 / 0.3048, rounded; test_units.py)
W_LB = 13000.0       # provenance "weight W": estimate
K_Y = 0.36           # provenance "I_yy": k_y = 0.36 L/2
CG_MAC = 0.12        # provenance "CG x (h)": 0.12 MAC
NOZZLE_SPACING_IN = 50.0  # provenance "cold (front) nozzles": h_T2 - h_T1 = 50 in
X_INTAKE_IN = -60.0  # provenance "intake": 60 in ahead of the apex

THESIS_QUOTES = {1474: "(132.1/186)", 1494: "(2.797)", 1484: "56 / 140 = .4", 1496: "(0.84)",
                 1725: "constant incidence of 1.75", 1589: "509.92}{74}", 1971: "T1=6450.+C1*V",
                 1991: "T2=7500.+C5*V", 418: "about 200 lbf", 2015: "(LS+1.4)", 286: "from 0.095 to 0.145"}

# The planform, worked from the thesis's numbers
LAMBDA = C_T / C_R
B_FT = math.sqrt(A_W * S_W)                                           # 22.809 ft
MAC_IN = 2.0 / 3.0 * C_R * (1 + LAMBDA + LAMBDA**2) / (1 + LAMBDA)    # 104.0 in
MAC_LE_IN = B_FT * 12.0 / 6.0 * (1 + 2 * LAMBDA) / (1 + LAMBDA) * TAN_LE  # 49.27 in aft of the apex


def _balance_residual(d: AircraftData) -> float:
    """The provenance's hover balance at 95 %, nozzles vertical, puffers at zero, with the
    thesis's thrusts and intake force typed above: T1 (h - h_T1) + T2 (h - h_T2) - F_I (h - x_I)
    [lbf in]; zero when the nozzles stand where the balance puts them."""
    st = d.stations_in
    return T1_0 * (d.x_cg_in - st["cold_nozzle"]) + T2_0 * (d.x_cg_in - st["hot_nozzle"]) \
        - F_I0 * (d.x_cg_in - st["intake"])


# --- aircraft_data against the thesis ---------------------------------------------------------------

def test_the_wing_is_the_thesis_planform(data):
    """S_w = 186 ft^2 (line 1474), b = sqrt(A S) = 22.809 ft (A from line 1494), MAC = 104.0 in
    from the chords (line 1484), i_w = 1.75 deg (line 1725)."""
    assert data.S_w_ft2 == pytest.approx(S_W, rel=REL)
    assert data.b_ft == pytest.approx(B_FT, rel=REL)
    assert data.c_bar_ft * 12.0 == pytest.approx(MAC_IN, rel=REL)
    assert data.i_w_rad == pytest.approx(math.radians(I_W_DEG), rel=REL)


def test_the_mass_is_the_weight_over_g(data):
    """mass = W / g0 with the provenance's 13,000 lb (JSBSim's lbs to slugs is standard gravity)."""
    assert data.weight_lbf == pytest.approx(W_LB, rel=REL)
    assert data.mass_slug == pytest.approx(W_LB / G0, rel=REL)


def test_the_macs_leading_edge_is_the_planforms(data):
    """mac_leading_edge_x_in: the MAC lies b/6 (1 + 2 l)/(1 + l) outboard, that times tan(sweep)
    aft of the apex: 49.27 in with the thesis's numbers."""
    assert data.mac_leading_edge_x_in == pytest.approx(MAC_LE_IN, abs=STATION_IN)


@pytest.mark.parametrize("fraction", [0.0, CG_RANGE[0], CG_MAC, CG_RANGE[1], 1.0])
def test_a_mac_fraction_is_a_station(data, fraction):
    """x_at_mac_fraction(f) = MAC leading edge + f MAC (the thesis's CG range is such fractions,
    line 286); at the provenance's 0.12 it is the model's CG, 61.75 in."""
    assert data.x_at_mac_fraction(fraction) == pytest.approx(MAC_LE_IN + fraction * MAC_IN, abs=STATION_IN)
    if fraction == CG_MAC:
        assert data.x_cg_in == pytest.approx(MAC_LE_IN + CG_MAC * MAC_IN, abs=STATION_IN)


def test_the_pitch_radius_of_gyration_is_the_provenances(data):
    """pitch_radius_of_gyration_ratio = sqrt(I_yy/m) / (L/2) is the provenance's k_y = 0.36
    of half the thesis's body length (line 1589), and I_yy = m (0.36 L/2)^2 = 23,639 slug ft^2."""
    assert data.pitch_radius_of_gyration_ratio == pytest.approx(K_Y, rel=REL)
    assert data.Iyy_slug_ft2 == pytest.approx(W_LB / G0 * (K_Y * L_BODY_IN / 24.0) ** 2, rel=REL)


def test_the_nozzles_stand_where_the_hover_balance_puts_them(data):
    """The model's nozzle stations satisfy the provenance's balance with the thesis's T1, T2 and
    F_I: the residual moment is under 0.02 in of either station times the thrust that moves it
    (the XML's 0.01 in rounding, doubled), and the pairs are 50 in apart."""
    assert abs(_balance_residual(data)) <= STATION_IN * (T1_0 + T2_0)
    assert data.stations_in["hot_nozzle"] - data.stations_in["cold_nozzle"] == pytest.approx(NOZZLE_SPACING_IN,
                                                                                            abs=STATION_IN)


def test_neutral_stick_is_fig11s_zero():
    """neutral_stick_in(): the stick where the puffers' moment is zero, Fig. 11's intercept
    -1.4 in (M_R = (l_s + 1.4) C_2, line 2015); it is a breakpoint, so exact to round-off."""
    assert neutral_stick_in() == pytest.approx(NEUTRAL_STICK_IN, abs=1e-12)


# --- The derivations, analytic --------------------------------------------------------------------

@pytest.mark.parametrize("spacing_in", [40.0, 50.0, 60.0])
def test_nozzles_from_hover_balance_solves_the_balance(data, spacing_in):
    """nozzles_from_hover_balance(d, s): the stations it returns make the balance written above
    vanish (to round-off of lbf in sums of 1e6: 1e-6) and lie s apart; nothing else changes."""
    moved = nozzles_from_hover_balance(data, spacing_in)
    assert _balance_residual(moved) == pytest.approx(0.0, abs=1e-6)
    assert moved.stations_in["hot_nozzle"] - moved.stations_in["cold_nozzle"] == pytest.approx(spacing_in, abs=1e-12)
    assert {k: v for k, v in moved.stations_in.items() if "nozzle" not in k} == \
        {k: v for k, v in data.stations_in.items() if "nozzle" not in k}
    assert moved.x_cg_in == data.x_cg_in and moved.Iyy_slug_ft2 == data.Iyy_slug_ft2


def test_the_nozzles_move_with_the_cg_as_the_balance_says(data):
    """Move the CG 5 in aft: the balance's solution, worked by hand, moves the cold station by
    5 (T1 + T2 - F_I)/(T1 + T2) in (d h_T1/d h from the balance, with x_I fixed)."""
    from dataclasses import replace
    a = nozzles_from_hover_balance(data, NOZZLE_SPACING_IN)
    b = nozzles_from_hover_balance(replace(data, x_cg_in=data.x_cg_in + 5.0), NOZZLE_SPACING_IN)
    want = 5.0 * (T1_0 + T2_0 - F_I0) / (T1_0 + T2_0)
    assert b.stations_in["cold_nozzle"] - a.stations_in["cold_nozzle"] == pytest.approx(want, abs=1e-9)


@pytest.mark.parametrize("ratio", [0.34, 0.36, 0.38, 0.5])
def test_with_pitch_radius_of_gyration_sets_iyy(data, ratio):
    """with_pitch_radius_of_gyration(d, r): I_yy = m (r L/2)^2 with the thesis's L (line 1589),
    and the ratio read back is r (a round trip, 1e-12); the mass is not touched."""
    d = with_pitch_radius_of_gyration(data, ratio)
    assert d.Iyy_slug_ft2 == pytest.approx(data.mass_slug * (ratio * L_BODY_IN / 24.0) ** 2, rel=REL)
    assert d.pitch_radius_of_gyration_ratio == pytest.approx(ratio, rel=1e-12)
    assert d.mass_slug == data.mass_slug


def test_the_data_are_read_from_the_root_and_immutable(data):
    """aircraft_data records the root it read (the package's here) and the type is frozen, so
    a session-wide fixture cannot be changed by a test."""
    assert data.root == jsbsim_root()
    with pytest.raises(FrozenInstanceError):
        data.x_cg_in = 0.0


# --- Bad input ---------------------------------------------------------------------------------------

def test_an_unknown_constant_is_a_key_error(data):
    """prop() of a name aircraft_data did not read: KeyError naming it."""
    with pytest.raises(KeyError, match="aero/no-such-constant"):
        data.prop("aero/no-such-constant")


def test_neutral_stick_of_a_folder_that_is_not_a_model(tmp_path):
    """neutral_stick_in(root) of a folder without the model: ModelFileError naming the file."""
    with pytest.raises(ModelFileError, match="cannot be read"):
        neutral_stick_in(tmp_path)


# --- The citations --------------------------------------------------------------------------------------

def test_thesis_quotes_are_on_their_lines():
    """Bookkeeping: every thesis line this file cites holds the text quoted for it."""
    bad = quotes_off_their_lines(thesis_lines(), THESIS_QUOTES)
    assert not bad, bad
