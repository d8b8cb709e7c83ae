"""pyanalysis.units: g and the knot, against their definitions and an independent library.

Expected values come from the definitions themselves, typed here: the international knot,
1852 m per 3600 s; the international foot, 0.3048 m (so 12 in of 0.0254 m); standard gravity,
9.80665 m/s^2 (the CGPM's 1901 value); and from scipy.constants, a library that does not read
pyanalysis. The thesis's own g, 32.2 ft/s^2 (thesis line 159), is the third source.

The module has no functions, only constants, so there is no bad input to refuse.
"""

import math

import pytest
import scipy.constants as sc

from pyanalysis.units import G_FPS2, IN_PER_FT, KTS_TO_FPS

FT_M = 0.3048          # international foot, m (definition)
KNOT_M_S = 1852.0 / 3600.0  # international knot, m/s (definition: one nautical mile, 1852 m, per hour)
G0_M_S2 = 9.80665      # standard gravity, m/s^2 (definition)
INCH_M = 0.0254        # international inch, m (definition)
THESIS_G = 32.2        # thesis line 159: "g acceleration of gravity, 32.2 ft/sec"

# A conversion that is a quotient of exact definitions is only off by the doubles' round-off:
# a few units of 2.2e-16 relative. 1e-14 is fifty times that and still a million times smaller
# than any misprint of a digit.
EXACT = 1e-14


def test_knot_is_1852_m_per_hour_in_feet():
    """KTS_TO_FPS against 1852 m / 3600 s / 0.3048 m per ft, and against scipy.constants'
    knot and foot (1.687810 ft/s). Round-off only (EXACT)."""
    want = KNOT_M_S / FT_M
    assert KTS_TO_FPS == pytest.approx(want, rel=EXACT)
    assert KTS_TO_FPS == pytest.approx(sc.knot / sc.foot, rel=EXACT)
    assert KTS_TO_FPS == pytest.approx(1.6878098571, rel=1e-10)  # the value worked by hand to 11 figures


def test_a_round_trip_through_knots_is_the_identity():
    """100 kt to ft/s and back, and 250 kt (the thesis's RPM_250 speed, line 93) to m/s:
    the conversion and its inverse compose to the identity within round-off."""
    assert (100.0 * KTS_TO_FPS) / KTS_TO_FPS == pytest.approx(100.0, rel=EXACT)
    assert 250.0 * KTS_TO_FPS * FT_M == pytest.approx(250.0 * 1852.0 / 3600.0, rel=EXACT)


def test_g_is_standard_gravity_to_the_digits_typed():
    """G_FPS2 = 32.174 is 9.80665 / 0.3048 = 32.17405 ft/s^2 rounded: it can differ from the
    definition by at most half a unit of its last typed digit, 5e-4 ft/s^2 (the tolerance is
    that rounding, nothing more). scipy.constants' g over its foot gives the same."""
    exact = G0_M_S2 / FT_M
    assert abs(G_FPS2 - exact) <= 5e-4, (G_FPS2, exact)
    assert abs(G_FPS2 - sc.g / sc.foot) <= 5e-4
    # and it is the value rounded, not merely near it: the next figure would give 32.1741
    assert round(exact, 3) == G_FPS2


def test_g_is_the_thesis_g_to_its_printed_digits():
    """The thesis prints g = 32.2 ft/s^2 (line 159; its programs divide by 32.2): standard
    gravity to its three figures, |32.174 - 32.2| within half a unit of the last, 0.05."""
    assert abs(G_FPS2 - THESIS_G) <= 0.05


def test_inches_per_foot_is_the_ratio_of_the_definitions():
    """IN_PER_FT = 0.3048 m / 0.0254 m = 12 (round-off only), scipy's foot over its inch too."""
    assert IN_PER_FT == pytest.approx(FT_M / INCH_M, rel=EXACT)
    assert IN_PER_FT == pytest.approx(sc.foot / sc.inch, rel=EXACT)
    assert math.isclose(IN_PER_FT, 12.0, rel_tol=0.0, abs_tol=0.0)


def test_the_thesis_line_quoted_is_on_its_line():
    """Bookkeeping: the thesis text quoted above is on line 159 of the thesis file."""
    from conftest import thesis_lines
    line = thesis_lines()[159 - 1]
    assert "32.2 ft/sec" in line, line
