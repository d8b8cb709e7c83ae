"""pyanalysis.fdm.disturbances: the hover flown through a released bank and a 20 kt crosswind,
with and without the lateral hold (``hover_disturbances``, the lateral section of
docs/validation.md).

The module models no turbulence or gust (no MIL-F-8785C Dryden or von Karman spectra, no
discrete gust): its disturbances are a bank released from 5 deg and a steady crosswind, so the
expected values come from the documented design and modelling decisions they exercise, worked
here, and from the definitions of the quantities it returns:

* docs/data-provenance.md, "speeds off the plane of symmetry": the thrust and air-flow laws
  read the in-plane speed sqrt(u^2 + w^2), so a side wind adds no ram thrust; "with the full
  airspeed instead, a 20 kt crosswind hover gains about 300 lbf of ram thrust and climbs about
  250 ft in 30 s". The climb in the crosswind is to stay under a tenth of that, 25 ft (what
  30 lbf of unwanted thrust would climb): the decision undone fails it tenfold.
* docs/data-provenance.md, the yaw puffer and the lateral hold: the crosswind's yawing moment
  is the intake momentum's, m_a V l_i (the fin, aft of the CG, weathercocks the other way, so
  this is an upper bound), about half the yaw puffers' 8,000 ft lbf, so the hold is not
  saturated; the hold makes a yaw pair at 1 rad/s, damping 0.8. A step moment d/I_zz on such a
  pair peaks at d/(I_zz w^2) (1 + exp(-pi z/sqrt(1 - z^2))) (its overshoot worked below); the
  hold's integral (corner 0.31 rad/s) only lowers it. With W_a = 370 lbf/s (thesis line 1973),
  V = 20 kt, l_i = 10.15 ft, I_zz = 27,760 slug ft^2 that bound is 8.1 deg of heading.
* The lateral hold's purpose (its docstring and the function's): with it the crosswind bank
  stays a fraction of the 20 deg the free aircraft passes.
* The definitions in hover_disturbances' docstring: the last time above 0.25 deg is no earlier
  than the last above 0.5 deg; times lie within the 30 s flights; NaN means never.

One call flies three 30 s hovers and a trim (about 1.7 s): made once for the file.
"""

import math

import numpy as np
import pytest

from pyanalysis.fdm.disturbances import hover_disturbances
from pyanalysis.model import load_fdm

KT_FPS = 1852.0 / 3600.0 / 0.3048
G0 = 32.174
WA = 370.0              # thesis line 1973: "WA=370.", intake air flow at 95 %, V <= 100 ft/s (an upper bound at 92 %)
L_I_FT = 10.15          # provenance: the intake 10.15 ft ahead of the CG (intake momentum along y)
IZZ = 27760.0           # provenance: I_zz = I_xx + I_yy, slug ft^2
YAW_MAX = 8000.0        # provenance: rcs/yaw-moment-max-lbft
W_YAW, Z_YAW = 1.0, 0.8  # provenance: the lateral hold's yaw pair, rad/s and damping
CLIMB_ALTERNATIVE_FT = 250.0  # provenance: the climb in 30 s if the thrust read the full airspeed
FLIGHT_S = 30.0


@pytest.fixture(scope="module")
def flown():
    fdm = load_fdm()
    return fdm, hover_disturbances(fdm)


def test_the_wind_is_calm_again_afterwards(flown):
    """Documented: the FDM's wind is set back to calm after each flight."""
    fdm, _ = flown
    assert fdm["atmosphere/wind-east-fps"] == 0.0 and fdm["atmosphere/wind-north-fps"] == 0.0


def test_the_returned_quantities_are_as_defined(flown):
    """Every key, each finite (free_t20 may be NaN: never); the settle times are ordered (a bank
    of 0.5 deg or more is also 0.25 deg or more) and lie within the flight; free_t20 too."""
    _, r = flown
    assert set(r) == {"settle_0.5", "settle_0.25", "xwind_phi", "xwind_psi", "xwind_climb", "free_t20"}
    assert 0.0 <= r["settle_0.5"] <= r["settle_0.25"] <= FLIGHT_S
    assert np.isnan(r["free_t20"]) or 0.0 < r["free_t20"] <= FLIGHT_S
    assert all(math.isfinite(r[k]) for k in ("settle_0.5", "settle_0.25", "xwind_phi", "xwind_psi", "xwind_climb"))


def test_a_side_wind_adds_no_ram_thrust(flown):
    """The crosswind hover climbs under 25 ft in 30 s, a tenth of the 250 ft the provenance
    gives for thrust that read the full airspeed (module docstring)."""
    _, r = flown
    assert abs(r["xwind_climb"]) < CLIMB_ALTERNATIVE_FT / 10.0, r["xwind_climb"]


def test_the_heading_hold_takes_the_intake_momentum_moment(flown):
    """The heading excursion in the crosswind stays within the yaw pair's response to the intake
    momentum moment (module docstring): d = m_a V l_i, under the puffers' 8,000 ft lbf, and
    psi_max <= d/(I_zz w^2) (1 + overshoot) = 8.1 deg."""
    _, r = flown
    d = WA / G0 * 20.0 * KT_FPS * L_I_FT
    assert d < YAW_MAX  # the premise: not saturated (about half)
    overshoot = math.exp(-math.pi * Z_YAW / math.sqrt(1.0 - Z_YAW**2))
    bound_deg = math.degrees(d / (IZZ * W_YAW**2) * (1.0 + overshoot))
    assert r["xwind_psi"] <= bound_deg, (r["xwind_psi"], bound_deg)


def test_the_lateral_hold_keeps_the_crosswind_bank_small(flown):
    """Without the lateral hold the crosswind rolls the hover past 20 deg; with it the largest
    bank is under a tenth of that (its integral removes the steady bank error, provenance)."""
    _, r = flown
    assert math.isfinite(r["free_t20"])
    assert r["xwind_phi"] < 2.0, r["xwind_phi"]
