"""pyanalysis.studies.inputs: the inputs a study may vary and how each is applied.

What is checked, and where each expectation comes from:

* the data set's values (``nominal_values``) are docs/data-provenance.md's estimates and the
  thesis's numbers, typed here, each to the XML's rounding; they and the estimates' cited bounds
  lie inside each input's physical limits;
* ``apply_inputs``: the weight keeps the radius of gyration (I_yy scales with W); a weight and a
  radius of gyration together give I_yy = m' (k_y L/2)^2 with the new mass (the documented order);
  the CG at a fraction of the MAC is x_LE(MAC) + f MAC from App. A's planform, and the nozzles
  then stand where the provenance's hover moment balance puts them, T1 (h - h_T1) + T2 (h - h_T2)
  = F_I (h - x_i), solved here with the thesis's 6450, 7500 and 200 lbf (thesis lines 1971, 1991,
  418); ``nozzles = "fixed"`` leaves them; the engine offset moves both after the balance;
* ``jsbsim_properties``: for the data set as it is, JSBSim's own values of those properties
  (the model loaded from the XML); and every force of the aircraft file at a moved station;
* bad input: an unknown input; an unknown nozzle placement.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import pytest

from pyanalysis.model import jsbsim_root
from pyanalysis.studies import inputs as I

from conftest import quotes_off_their_lines, thesis_lines

THESIS_QUOTES = {
    1971: "T1=6450.+C1*V", 1991: "T2=7500.+C5*V", 418: "about 200 lbf",
    286: "from 0.095 to 0.145", 1589: "509.92}{74}",
    1474: "(132.1/186)", 1494: "(2.797)", 1484: "56 / 140 = .4", 1496: "(0.84)",
}
T1_0, T2_0, F_I0 = 6450.0, 7500.0, 200.0           # thesis lines 1971, 1991 (95 %, V = 0), 418
S_W, A_W, C_R, LAMBDA, TAN_LE = 186.0, 2.797, 140.0, 0.4, 0.84
L_BODY_FT = 509.92 / 12.0                           # thesis line 1589
G0 = 32.174
_B_IN = math.sqrt(A_W * S_W) * 12.0
MAC_IN = 2.0 / 3.0 * C_R * (1 + LAMBDA + LAMBDA ** 2) / (1 + LAMBDA)
MAC_LE_IN = _B_IN / 6.0 * (1 + 2 * LAMBDA) / (1 + LAMBDA) * TAN_LE
# docs/data-provenance.md's estimates (the independent data set)
PROVENANCE = {"weight_lbf": (13000.0, 1e-9), "ky_ratio": (0.36, 3e-5), "cg_mac": (0.12, 4e-5),
              "cg_x_in": (61.75, 1e-9), "z_wb_in": (20.0, 1e-9), "intake_x_in": (-60.0, 1e-9),
              "intake_z_in": (0.0, 1e-9), "C5_lbf_fps": (2.374, 1e-12), "C6_lbs_fps": (0.0, 1e-12),
              "nozzle_spacing_in": (50.0, 1e-9), "engine_x_offset_in": (0.0, 0.0), "engine_z_in": (0.0, 1e-9)}
AIRCRAFT = jsbsim_root() / "aircraft" / "P1127" / "P1127.xml"


def test_thesis_quotes_are_on_their_lines():
    """Every thesis line this file cites holds the text quoted for it (whitespace-normalised)."""
    bad = quotes_off_their_lines(thesis_lines(), THESIS_QUOTES)
    assert not bad, bad


def test_nominal_values_are_the_provenance_estimates(data):
    """Every input's data-set value is docs/data-provenance.md's (weight 13,000 lb, k_y 0.36 L/2,
    the CG at 0.12 MAC = 61.75 in, the wing-body a.c. 20 in up, the intake 60 in ahead of the apex
    on the FDL, C5 2.374, C6 0, the nozzles 50 in apart on the FDL, no offset), to the XML's
    rounding: I_yy to four figures (k_y to 3e-5), the CG 61.75 in for 61.747 (4e-5 MAC)."""
    nom = I.nominal_values(data)
    assert set(nom) == set(PROVENANCE) == {i.name for i in I.INPUTS}
    for name, (want, tol) in PROVENANCE.items():
        assert nom[name] == pytest.approx(want, abs=tol), name


def test_values_and_bounds_lie_inside_the_physical_limits(data):
    """Each input's data-set value and, for the estimates, its cited bounds lie inside its
    physical limits (a study's range must; the limits say why); the CG's are the MAC and its
    bounds the thesis's range, 0.095-0.145 MAC (thesis line 286)."""
    nom = I.nominal_values(data)
    for i in I.INPUTS:
        lo, hi = i.limits
        assert lo <= nom[i.name] <= hi and i.limits_why, i.name
        if i.bounds is not None:
            assert lo <= i.bounds[0] < i.bounds[1] <= hi, i.name
    assert I.BY_NAME["cg_mac"].limits == (0.0, 1.0) and I.BY_NAME["cg_mac"].bounds == (0.095, 0.145)


def test_weight_keeps_the_radius_of_gyration(data):
    """A heavier aircraft keeps its radius of gyration: mass and I_yy both scale with W; given with
    k_y (applied after the weight), I_yy = m' (k_y L/2)^2 with the new mass (L = 509.92 in)."""
    d = I.apply_inputs(data, {"weight_lbf": 13500.0})
    assert d.mass_slug == pytest.approx(data.mass_slug * 13500.0 / 13000.0, rel=1e-12)
    assert d.Iyy_slug_ft2 == pytest.approx(data.Iyy_slug_ft2 * 13500.0 / 13000.0, rel=1e-12)
    d = I.apply_inputs(data, {"ky_ratio": 0.34, "weight_lbf": 13500.0})
    assert d.Iyy_slug_ft2 == pytest.approx(data.mass_slug * 13500.0 / 13000.0 * (0.34 * L_BODY_FT / 2) ** 2, rel=1e-12)


def _balanced_cold(x_cg, x_intake=-60.0, spacing=50.0):
    """docs/data-provenance.md's hover balance at 95 %, nozzles vertical, puffers at zero:
    T1 (h - h_T1) + T2 (h - h_T1 - s) = F_I (h - x_i), solved for h_T1."""
    return x_cg - (F_I0 * (x_cg - x_intake) + T2_0 * spacing) / (T1_0 + T2_0)


def test_the_cg_moves_on_the_mac_and_the_nozzles_follow_the_hover_balance(data):
    """The CG at the aft end of the thesis's range (0.145 MAC) stands at x_LE(MAC) + 0.145 MAC,
    worked out from App. A's planform (x_LE = (b/6)(1 + 2l)/(1 + l) tan Lambda_LE, MAC = (2/3) c_r
    (1 + l + l^2)/(1 + l)); with the default placement the nozzles are re-placed by the hover
    balance (solved here with the thesis's thrusts and intake force), 50 in apart as before. The
    XML's span, 22.81 ft for 22.8087, moves x_LE by 0.003 in: 0.005 in."""
    d = I.apply_inputs(data, {"cg_mac": 0.145})
    x_cg = MAC_LE_IN + 0.145 * MAC_IN
    assert d.x_cg_in == pytest.approx(x_cg, abs=5e-3)
    assert d.stations_in["cold_nozzle"] == pytest.approx(_balanced_cold(x_cg), abs=5e-3)
    assert d.stations_in["hot_nozzle"] - d.stations_in["cold_nozzle"] == pytest.approx(50.0, abs=1e-9)
    assert d.stations_in["intake"] == data.stations_in["intake"]


def test_fixed_nozzles_stay_and_the_engine_offset_moves_both(data):
    """``nozzles = "fixed"``: the CG moves, the nozzles stand where the data set has them. The
    engine offset moves both nozzles by itself, after the hover balance: with the intake 20 in aft
    and the engine 5 in aft, the cold nozzle is the balance's (intake at -40 in) plus 5 in."""
    d = I.apply_inputs(data, {"cg_mac": 0.145}, nozzles="fixed")
    assert d.stations_in["cold_nozzle"] == data.stations_in["cold_nozzle"]
    assert d.stations_in["hot_nozzle"] == data.stations_in["hot_nozzle"]
    d = I.apply_inputs(data, {"intake_x_in": -40.0, "engine_x_offset_in": 5.0})
    want = _balanced_cold(data.x_cg_in, x_intake=-40.0) + 5.0
    assert d.stations_in["cold_nozzle"] == pytest.approx(want, rel=1e-12)
    assert d.stations_in["hot_nozzle"] == pytest.approx(want + 50.0, rel=1e-12)


def test_jsbsim_properties_are_jsbsims_own_for_the_data_set(data, fdm):
    """For the data set as it is, every property ``jsbsim_properties`` sets has the value the
    loaded JSBSim model (read from the XML) already holds: the AERORP height and each intake and
    nozzle force's station. Exact (the same numbers)."""
    fdm.run_ic()
    props = I.jsbsim_properties(data)
    assert props and all(fdm[k] == pytest.approx(v, abs=1e-12) for k, v in props.items()), props


def test_every_force_at_a_moved_station_moves(data):
    """Every force of the aircraft file (read here with xml.etree) located at the intake's or a
    nozzle's station, on the plane of symmetry, is among those ``jsbsim_properties`` moves
    ("a station moved moves all of its forces")."""
    root = ET.parse(AIRCRAFT).getroot()
    props = I.jsbsim_properties(data)
    for key in ("intake", "cold_nozzle", "hot_nozzle"):
        x = data.stations_in[key]
        at = [f.get("name") for f in root.iter("force")
              if abs(float(f.find("location/x").text) - x) < 1e-6 and abs(float(f.find("location/y").text)) < 1e-9]
        assert at, key
        for name in at:
            assert f"external_reactions/{name}/location-x-in" in props, (key, name)


def test_an_unknown_input_is_refused(data):
    """Bad input: an input name not in the catalogue raises a KeyError naming it."""
    with pytest.raises(KeyError, match="intake_height_in"):
        I.apply_inputs(data, {"intake_height_in": 10.0})


def test_an_unknown_nozzle_placement_is_refused(data):
    """Bad input: a nozzle placement that is not one of ``NOZZLE_PLACEMENTS`` should be refused
    with a ValueError naming them."""
    with pytest.raises(ValueError, match="hover_balance"):
        I.apply_inputs(data, {"cg_mac": 0.145}, nozzles="hover-balance")
