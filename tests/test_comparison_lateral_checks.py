"""pyanalysis.comparison.lateral_checks: the lateral-directional checks of docs/validation.md.

What is checked, and where each expectation comes from:

* the rule for where N_v changes sign (linear between the points either side), on samples made
  up here, worked by hand;
* (slow: :func:`lateral_results` flies the accelerating transition, trims the nonaccelerating one
  and flies the hover disturbances, about 3.5 s) the hover's side-force and yawing derivatives are
  the intake momentum drag's alone, -m_a/m and -m_a l_i/I_z with the thesis's air flow (thesis line
  1973) and the estimated stations (no airspeed: no fin, body or wing); Fisher's remark (thesis line
  1269: "laterally unstable at low speeds") as a statement about the result; the sign change of
  N_v lies between the table's points of opposite sign;
* bad input: an unknown data set, refused before anything is flown.
"""

from __future__ import annotations

import re

import pytest

from pyanalysis.comparison import lateral_checks as L
from pyanalysis.errors import InputError

from conftest import quotes_off_their_lines, thesis_lines

THESIS_QUOTES = {
    1269: "I. A. Fisher has indicated that the P-1127 is laterally unstable at low speeds (Ref 8:4)",
    1973: "WA=370.",
}
G = 32.174            # standard gravity (pyanalysis.units): the model's slug
WA_95 = 370.0         # thesis line 1973: intake air flow at 95 % and V = 0, lbf/s
W_LB = 13000.0        # docs/data-provenance.md "weight W"
X_CG_IN = 61.75       # aircraft/P1127/P1127.xml CG: 0.12 MAC (docs/data-provenance.md)
X_INTAKE_IN = -60.0   # docs/data-provenance.md "intake": l_N = 60 in ahead of the apex
IZZ = 27760.0         # aircraft/P1127/P1127.xml <izz>


def test_thesis_quotes_are_on_their_lines():
    """Every thesis line this file cites holds the text quoted for it (whitespace-normalised)."""
    bad = quotes_off_their_lines(thesis_lines(), THESIS_QUOTES)
    assert not bad, bad


def test_sign_change_is_linear_between_the_points_either_side():
    """Where a quantity sampled at (V, y) first goes from negative to positive: linear between
    the two points either side, worked by hand (-0.001 at 60 kt, +0.003 at 80 kt: 60 + 20/4 =
    65 kt); a change from positive to negative is not one; none at all says so."""
    assert L._sign_change([(40.0, -0.002), (60.0, -0.001), (80.0, 0.003), (100.0, -0.001)]) == "65 kt"
    assert L._sign_change([(0.0, 0.004), (50.0, -0.002)]) == "no speed of the transition"
    assert L._sign_change([(0.0, -0.004), (50.0, 0.0)]) == "50 kt"   # reaching zero counts


def test_an_unknown_data_set_is_refused_before_flying():
    """Bad input: a data set that is not one of the model's gives an InputError naming the three,
    at once (nothing is flown first)."""
    with pytest.raises(InputError, match="independent, reconstructed, reconstructed-fortran"):
        L.lateral_results("reconstructed-derived")


@pytest.fixture(scope="module")
def results():
    return L.lateral_results()


@pytest.mark.slow
def test_the_hover_s_side_derivatives_are_the_intake_s(results):
    """In the hover (no airspeed: no fin, body or wing force) the side force and the yawing
    moment in sideslip are the intake momentum drag's, -m_a v at the intake (thesis Sec. IV's
    F_w, carried along body y): Y_v = -m_a/m, N_v = -m_a l_i/I_z, m_a = 370 lbf/s / g (thesis line
    1973), l_i from the CG (61.75 in) to the intake (60 in ahead of the apex), m = 13,000 lb / g,
    I_z = 27,760 slug ft^2. Tolerance 1e-3 relative: JSBSim's central differences (v stepped by
    0.01 ft/s) also see the fin's and body's (rho/2)|v| v, of order 1e-4 of the intake's at that
    step; an arm from the apex, or a missing term, is off by half."""
    V, nozzle, ld, roots = results["table"][0]
    assert V == pytest.approx(0.0, abs=1e-6) and nozzle == pytest.approx(84.0)
    m_a = WA_95 / G
    assert ld.Yv == pytest.approx(-m_a / (W_LB / G), rel=1e-3)
    assert ld.Nv == pytest.approx(-m_a * (X_CG_IN - X_INTAKE_IN) / 12.0 / IZZ, rel=1e-3)
    assert results["nv_terms"]["l_i_ft"] == pytest.approx((X_CG_IN - X_INTAKE_IN) / 12.0, rel=1e-12)


@pytest.mark.slow
def test_fishers_low_speed_instability(results):
    """Fisher (thesis line 1269): "laterally unstable at low speeds". The hover has an unstable
    lateral root (the table's own, and ``unstable_kts`` starts at 0 kt, as ``worst_low`` is
    positive); every unstable point is slower than the speed from which every root is stable, and
    that speed is reached (the section reports the instability as a low-speed one)."""
    V, _, _, roots = results["table"][0]
    assert max(lam.real for lam, _ in roots) > 0
    assert results["unstable_kts"][0] == pytest.approx(0.0, abs=1e-6)
    assert results["worst_low"][0] > 0 and results["worst_low"][1] < 30.0
    stable_from = float(re.match(r"(\d+) kt", results["stable_from"]["accelerating"]).group(1))
    assert max(results["unstable_kts"]) < stable_from
    assert results["n_points"] >= len(results["table"]) == len(L.SECTION_SPEEDS_KTS)


@pytest.mark.slow
def test_nv_changes_sign_between_table_points_of_opposite_sign(results):
    """The accelerating transition's N_v sign change (``cross``) lies between the section's
    tabulated speeds where N_v is negative below and positive above (the intake's destabilizing
    term at low speed, the fin's stabilizing one wing-borne). And N_v at 200 kt taken term by term
    (``nv_terms``) has as its total the table's N_v there (bookkeeping: the same FDM at the same
    state, nothing switched off; 1e-6 for the central differences' round-off)."""
    cross = float(re.match(r"(\d+) kt", results["cross"]["accelerating"]).group(1))
    below = [ld.Nv for V, _, ld, _ in results["table"] if V < cross - 1]
    above = [ld.Nv for V, _, ld, _ in results["table"] if V > cross + 1]
    assert below and above
    assert below[-1] < 0 < above[0]
    assert results["nv_terms"]["total"] == pytest.approx(
        [ld.Nv for V, _, ld, _ in results["table"] if abs(V - 200.0) < 1][0], rel=1e-6)
