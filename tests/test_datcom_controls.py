"""pyanalysis.datcom.controls: Datcom's control derivatives of the ailerons and the rudder.

What is checked, and where each expectation comes from:

* the section's lift ratio: App. A's measured and theoretical slopes, 6.50 and 6.60 per rad
  (thesis lines 1417, 1415), capped at 1;
* the plain flap's section effectiveness at zero thickness and the full lift ratio: thin-airfoil
  theory, c_l_delta = 2 (pi - theta_f + sin theta_f), cos theta_f = 2 c_f/c - 1 (Glauert; the
  curve Datcom Fig. 6.1.1.1-39a starts from), worked out here at the model's aileron and rudder
  chords;
* K' (Fig. 6.1.1.1-40): 1 up to 10 deg, the same either way;
* the strip structure of Datcom 6.2.1.1 and 6.2.2.1 (the aileron as the difference of two
  controls carried to the tip): rolling moments of adjacent spans add, and an aileron that runs
  to the tip has Fig. 6.2.2.1-9's K itself; Datcom 6.1.5.1's rudder formula written out;
* bad input: a Mach number outside the subsonic methods.
"""

from __future__ import annotations

import math
from dataclasses import replace

import pytest

from pyanalysis.datcom import charts as ch
from pyanalysis.datcom import controls as C

from conftest import quotes_off_their_lines, thesis_lines

THESIS_QUOTES = {1415: "= 6.60", 1417: "c_{l\\alpha} \\text{ of 65-009} = 6.50"}
CLA_THEORY, CLA_MEASURED = 6.60, 6.50     # thesis lines 1415, 1417, per rad


def test_thesis_quotes_are_on_their_lines():
    """Every thesis line this file cites holds the text quoted for it (whitespace-normalised)."""
    bad = quotes_off_their_lines(thesis_lines(), THESIS_QUOTES)
    assert not bad, bad


@pytest.fixture(scope="module")
def geo():
    from pyanalysis.datcom import geometry
    from pyanalysis.model import load_fdm
    return geometry(load_fdm())


def test_section_lift_ratio_is_app_a_s_and_at_most_one():
    """The ratio Fig. 6.1.1.1-39b is entered with: App. A's measured NACA 65-009 slope over the
    theoretical one, 6.50/6.60 = 0.985; a measured slope above the theory is taken as the theory
    (the chart ends at 1). Exact arithmetic."""
    assert C.section_lift_ratio(CLA_MEASURED, CLA_THEORY) == pytest.approx(6.50 / 6.60, rel=1e-15)
    assert C.section_lift_ratio(6.70, CLA_THEORY) == 1.0


@pytest.mark.parametrize("which", ["aileron_chord_fraction", "rudder_chord_fraction"])
def test_thin_flap_effectiveness_is_thin_airfoil_theory(geo, which):
    """At zero thickness and the full lift ratio Datcom 6.1.1.1's c_l_delta is thin-airfoil
    theory's, 2 (pi - theta_f + sin theta_f) with cos theta_f = 2 c_f/c - 1 (worked out here), at
    the model's aileron (c_f/c 0.25) and rudder (0.30) chords. Tolerance 0.5 %: Fig. 6.1.1.1-39a is
    digitized to 0.01 per rad (0.3 % of 3.8-4.2) and drawn to its line width; a flap chord read as
    another (0.05 of c_f/c moves it by 8 %) fails. The effectiveness falls with the lift ratio
    (Fig. 6.1.1.1-39b: a real section loses more than its lift)."""
    cf = getattr(geo, which)
    theta = math.acos(2 * cf - 1)
    thin = 2 * (math.pi - theta + math.sin(theta))
    assert C.flap_effectiveness(0.0, cf, 1.0) == pytest.approx(thin, rel=5e-3)
    assert C.flap_effectiveness(0.0, cf, 0.9) < C.flap_effectiveness(0.0, cf, 1.0)


def test_large_deflection_factor_is_one_to_ten_degrees_and_even():
    """K' (Fig. 6.1.1.1-40): 1 up to 10 deg (the flap is linear there, the module's docs), below
    1 beyond, and the same for either sign of the deflection."""
    for d in (0.0, 5.0, 10.0):
        assert C.large_deflection(0.25, d) == 1.0
    assert C.large_deflection(0.25, 20.0) < 1.0
    assert C.large_deflection(0.25, -20.0) == C.large_deflection(0.25, 20.0)


def test_aileron_rolling_moments_of_adjacent_spans_add(geo):
    """Datcom 6.2.1.1 takes an aileron from eta_i to eta_o as the difference of two controls carried
    to the tip, so the rolling moment of eta_i to eta_m plus that of eta_m to eta_o is the whole
    aileron's (round-off), and an aileron of no span rolls nothing."""
    ratio = C.section_lift_ratio(CLA_MEASURED, CLA_THEORY)
    eta_i, eta_o = geo.aileron_eta
    mid = 0.5 * (eta_i + eta_o)
    whole = C.aileron_roll(geo, 0.2, ratio)
    parts = (C.aileron_roll(replace(geo, aileron_eta=(eta_i, mid)), 0.2, ratio)
             + C.aileron_roll(replace(geo, aileron_eta=(mid, eta_o)), 0.2, ratio))
    assert parts == pytest.approx(whole, rel=1e-12)
    assert whole > 0
    assert C.aileron_roll(replace(geo, aileron_eta=(eta_i, eta_i)), 0.2, ratio) == 0.0


def test_an_aileron_to_the_tip_has_fig_6_2_2_1_9_s_k(geo):
    """Fig. 6.2.2.1-9 gives K for a control from eta to the tip; the module's K_eff weights the K
    of the two controls whose difference the aileron is, so for an aileron that runs to the tip it
    is that K itself, at the planform's taper and aspect ratio (round-off)."""
    eta_i = geo.aileron_eta[0]
    g = replace(geo, aileron_eta=(eta_i, 1.0))
    assert C.aileron_yaw_factor(g, 0.2) == pytest.approx(ch.FIG_6_2_2_1_9(geo.taper, geo.aspect_ratio, eta_i),
                                                         rel=1e-12)


def test_rudder_side_force_is_datcom_6_1_5_1_s(geo):
    """Datcom 6.1.5.1 written out: (C_L_alpha)_v [(alpha_delta)_C_L/(alpha_delta)_c_l] (alpha_delta)_c_l
    K_b S_v/S, (alpha_delta)_c_l = c_l_delta/c_l_alpha of the section (c_l_alpha = 2 pi kappa), the
    three-dimensional ratio read from Fig. 6.1.4.1-14 at the fin's effective aspect ratio, with
    made-up fin inputs ((C_L_alpha)_v 2.5 per rad, A_v 1.8, K_b 0.7): round-off. It is linear in
    K_b and in (C_L_alpha)_v."""
    ratio = C.section_lift_ratio(CLA_MEASURED, CLA_THEORY)
    c_ld = C.flap_effectiveness(geo.thickness, geo.rudder_chord_fraction, ratio)
    alpha_d = c_ld / (2 * math.pi * geo.kappa)
    want = 2.5 * ch.FIG_6_1_4_1_14(-alpha_d, 1.8) * alpha_d * 0.7 * geo.fin_area_ft2 / geo.S_ft2
    assert C.rudder_side_force(geo, 2.5, 1.8, 0.7, ratio) == pytest.approx(want, rel=1e-12)
    assert C.rudder_side_force(geo, 5.0, 1.8, 0.35, ratio) == pytest.approx(want, rel=1e-12)


def test_a_supersonic_mach_number_is_refused(geo):
    """Bad input: the aileron methods are subsonic; M = 1 raises a ValueError saying so."""
    with pytest.raises(ValueError, match="subsonic"):
        C.aileron_roll(geo, 1.0, 1.0)
    with pytest.raises(ValueError, match="subsonic"):
        C.aileron_yaw_factor(geo, 1.1)
