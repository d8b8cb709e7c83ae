"""pyanalysis.model.state: a flight state, loading the model, putting JSBSim at a state.

Expected values come from outside the module:

* the definitions: the knot (1852 m/h) and the foot (0.3048 m), u = V cos(alpha),
  w = V sin(alpha), V = |(u, v, w)|, alpha = atan2(w, u), sin(beta) = v/V;
* JSBSim itself, reading back what apply_state asked for (its own ``velocities/*``,
  ``attitude/*``, ``aero/alpha-deg``, ``aero/beta-deg`` and the FCS's ``fcs/rpm-cmd-pct``,
  which systems/P1127-fcs.xml computes as 50 + 50 throttle: the map throttle_norm inverts);
* the documented limits: the nozzle actuator's 0 to 98.5 deg (README), and a body's moments
  of inertia, each at most the sum of the other two (I_zz = int (x^2 + y^2) dm <= I_xx + I_yy).

Tolerances: JSBSim stores the initial conditions in doubles and converts them through its
frames (body to local and back): 1e-9 relative (a few hundred ulps) covers the round trip and
is far below any unit or sign error. Arithmetic on typed definitions: 1e-12.
"""

import math

import numpy as np
import pytest

from pyanalysis.errors import InputError, ModelFileError
from pyanalysis.model import jsbsim_root
from pyanalysis.model.state import (FlightState, apply_state, check_mass_properties, jsbsim_load, load_fdm,
                                    throttle_norm)

KT_FPS = 1852.0 / 3600.0 / 0.3048   # the international knot in ft/s, from the definitions
ROUND_TRIP = 1e-9                   # the module docstring's argument
NOZZLE_TRAVEL_DEG = (0.0, 98.5)     # README: the nozzle lever 0 deg aft to 98.5 deg (braking stop)

STATE = FlightState(u_fps=150.0, w_fps=12.0, theta_deg=4.0, q_rad_sec=0.05, h_ft=1200.0, nozzle_deg=40.0,
                    stick_in=0.5, rpm_pct=90.0, flaps=0.0, v_fps=5.0, p_rad_sec=0.02, r_rad_sec=-0.03,
                    phi_deg=3.0)


# --- throttle_norm, FlightState ----------------------------------------------------------------------

@pytest.mark.parametrize("rpm_pct,want", [(50.0, 0.0), (75.0, 0.5), (95.0, 0.9), (100.0, 1.0)])
def test_throttle_norm_inverts_the_fcs_map(rpm_pct, want):
    """systems/P1127-fcs.xml's rpm command is 50 + 50 throttle: throttle_norm(N) = (N - 50)/50."""
    assert throttle_norm(rpm_pct) == pytest.approx(want, abs=1e-12)


@pytest.mark.parametrize("rpm_pct", [55.0, 88.0, 95.0])
def test_the_fcs_commands_the_rpm_asked_for(fdm, rpm_pct):
    """Through JSBSim: apply_state sets the throttle from throttle_norm, and the FCS's own
    ``fcs/rpm-cmd-pct`` (its XML's formula, not throttle_norm) is the RPM asked for."""
    apply_state(fdm, FlightState(rpm_pct=rpm_pct))
    assert fdm["fcs/rpm-cmd-pct"] == pytest.approx(rpm_pct, rel=ROUND_TRIP)


@pytest.mark.parametrize("V_kts,alpha_deg", [(100.0, 5.0), (20.0, -30.0), (250.0, 0.0)])
def test_from_airspeed_resolves_the_knots(V_kts, alpha_deg):
    """from_airspeed: u = V cos(alpha), w = V sin(alpha) with V = V_kts x 1852/3600/0.3048 ft/s;
    V_fps and alpha_rad give them back; other fields pass through."""
    s = FlightState.from_airspeed(V_kts, alpha_deg, theta_deg=2.0)
    V, a = V_kts * KT_FPS, math.radians(alpha_deg)
    assert (s.u_fps, s.w_fps) == pytest.approx((V * math.cos(a), V * math.sin(a)), rel=1e-12, abs=1e-12)
    assert s.V_fps == pytest.approx(V, rel=1e-12)
    assert s.alpha_rad == pytest.approx(a, abs=1e-12)
    assert s.theta_deg == 2.0


def test_airspeed_and_alpha_of_a_state():
    """V_fps = sqrt(u^2 + v^2 + w^2) (the 12-4-3 triple: 13 ft/s); alpha = atan2(w, u), so a
    state flying backwards (u < 0) has |alpha| > 90 deg; at rest alpha is 0 (as JSBSim takes it)."""
    assert FlightState(u_fps=12.0, v_fps=4.0, w_fps=3.0).V_fps == pytest.approx(13.0, rel=1e-15)
    assert FlightState(u_fps=-10.0, w_fps=10.0).alpha_rad == pytest.approx(3 * math.pi / 4, abs=1e-12)
    assert FlightState().alpha_rad == 0.0
    assert FlightState().V_fps == 0.0


def test_each_state_has_its_own_extra():
    """``extra`` is a fresh dict per state (a shared default would leak properties between them)."""
    a, b = FlightState(), FlightState()
    a.extra["x"] = 1.0
    assert b.extra == {}


# --- apply_state, read back from JSBSim ---------------------------------------------------------------

def test_apply_state_puts_jsbsim_at_the_state(fdm):
    """JSBSim's own velocities, rates, attitude and altitude are the state's (no wind: the aero
    velocities are the body's), its alpha is atan2(w, u) and its beta asin(v/V); the nozzles stand
    where commanded (no rate limit at t = 0) and the stick is passed on; the clock is at 0."""
    apply_state(fdm, STATE)
    s = STATE
    read = {"velocities/u-aero-fps": s.u_fps, "velocities/v-aero-fps": s.v_fps, "velocities/w-aero-fps": s.w_fps,
            "velocities/p-rad_sec": s.p_rad_sec, "velocities/q-rad_sec": s.q_rad_sec,
            "velocities/r-rad_sec": s.r_rad_sec, "attitude/theta-deg": s.theta_deg, "attitude/phi-deg": s.phi_deg,
            "position/h-sl-ft": s.h_ft, "fcs/nozzle-pos-deg": s.nozzle_deg, "fcs/stick-pos-in": s.stick_in,
            "aero/alpha-deg": math.degrees(math.atan2(s.w_fps, s.u_fps)),
            "aero/beta-deg": math.degrees(math.asin(s.v_fps / math.sqrt(s.u_fps**2 + s.v_fps**2 + s.w_fps**2)))}
    got = {k: fdm[k] for k in read}
    assert got == pytest.approx(read, rel=ROUND_TRIP, abs=1e-12)
    assert fdm["simulation/sim-time-sec"] == 0.0


def test_the_state_does_not_depend_on_what_was_run_before(fdm):
    """apply_state resets the FDM first: the forces and accelerations at a state are the same on
    a fresh model and on one that has just been flown elsewhere (bookkeeping of reset: the
    module compared with itself on two histories; exact to round-off, 1e-9)."""
    keys = ("forces/fbx-total-lbs", "forces/fbz-total-lbs", "moments/m-total-lbsft", "accelerations/qdot-rad_sec2")
    apply_state(fdm, STATE)
    fresh = [fdm[k] for k in keys]
    apply_state(fdm, FlightState(u_fps=300.0, theta_deg=0.0, nozzle_deg=0.0, stick_in=-3.0))
    for _ in range(60):
        fdm.run()
    apply_state(fdm, STATE)
    assert [fdm[k] for k in keys] == pytest.approx(fresh, rel=ROUND_TRIP, abs=1e-9)


def test_extra_properties_are_set(fdm):
    """``extra`` sets any property before the evaluation: the tail's a_T set to 0 takes the
    tail out (the key-number tests' tail-off run). At 250 ft/s, 500 ft, alpha 0 and the stick at
    0 (i_t = 0.0611 rad, Fig. 10) the tail's moment is about qbar S_T a_T i_t l_t = 73 x 43.8 x
    3.26 x 0.0611 x 22.3 = 14,000 ft lbf: the moment must change by more than 1,000."""
    s = FlightState(u_fps=250.0, theta_deg=2.0, nozzle_deg=0.0, flaps=0.0)
    apply_state(fdm, s)
    on = fdm["moments/m-total-lbsft"]
    fdm2 = load_fdm()
    apply_state(fdm2, FlightState(**{**vars(s), "extra": {"aero/a-t-per-rad": 0.0}}))
    assert fdm2["aero/a-t-per-rad"] == 0.0
    assert abs(fdm2["moments/m-total-lbsft"] - on) > 1000.0


# --- Bad input ----------------------------------------------------------------------------------------

@pytest.mark.parametrize("nozzle_deg", [-0.5, 98.6, 120.0, float("nan")])
def test_a_nozzle_angle_outside_the_travel_is_refused(fdm, nozzle_deg):
    """Outside the actuator's 0 to 98.5 deg (or not a number): InputError (a ValueError) naming
    the angle and the travel, before JSBSim is touched."""
    with pytest.raises(InputError, match="outside the actuator's 0 to 98.5 deg"):
        apply_state(fdm, FlightState(nozzle_deg=nozzle_deg))


@pytest.mark.parametrize("nozzle_deg", NOZZLE_TRAVEL_DEG)
def test_the_ends_of_the_travel_are_accepted(fdm, nozzle_deg):
    """The ends themselves are inside the travel, and the nozzles stand at them."""
    apply_state(fdm, FlightState(nozzle_deg=nozzle_deg))
    assert fdm["fcs/nozzle-pos-deg"] == pytest.approx(nozzle_deg, abs=1e-12)


def test_an_unknown_data_set_is_refused():
    """load_fdm(dataset=...) of a name not in the registry: InputError naming the known ones."""
    with pytest.raises(InputError, match="unknown data set 'guessed'.*independent"):
        load_fdm(dataset="guessed")


def test_a_root_without_the_model_is_one_line_naming_it(tmp_path):
    """load_fdm(root) of an empty folder: ModelFileError, one line, naming the aircraft and root."""
    with pytest.raises(ModelFileError) as e:
        load_fdm(root=tmp_path)
    msg = str(e.value)
    assert "\n" not in msg and "P1127" in msg and str(tmp_path) in msg, msg


def test_jsbsim_load_translates_a_failed_load():
    """jsbsim_load: a loader that returns False (JSBSim's way) is a ModelFileError naming what
    was loaded; one that raises is one too, with the exception's text on one line."""
    with pytest.raises(ModelFileError, match="JSBSim could not load the thing$"):
        jsbsim_load(lambda: False, what="the thing")

    def boom():
        raise RuntimeError("bad\n  element at line 7")
    with pytest.raises(ModelFileError, match="could not load the thing: bad element at line 7"):
        jsbsim_load(boom, what="the thing")


def test_jsbsim_load_of_an_aircraft_not_there():
    """Through JSBSim: loading an aircraft the root lacks is one ModelFileError line."""
    import jsbsim
    exec_ = jsbsim.FGFDMExec(str(jsbsim_root()))
    exec_.set_debug_level(0)
    with pytest.raises(ModelFileError) as e:
        jsbsim_load(exec_.load_model, "NoSuchAircraft", what="the aircraft NoSuchAircraft")
    assert "\n" not in str(e.value) and "NoSuchAircraft" in str(e.value)


def _masses(weight=13000.0, ixx=4120.0, iyy=23640.0, izz=27760.0):
    """A stand-in for a loaded FDM: check_mass_properties reads only these properties."""
    return {"inertia/weight-lbs": weight, "inertia/ixx-slugs_ft2": ixx, "inertia/iyy-slugs_ft2": iyy,
            "inertia/izz-slugs_ft2": izz}


@pytest.mark.parametrize("masses,match", [
    (_masses(weight=-10.0), "weight is -10 lbf, not positive"),
    (_masses(weight=float("nan")), "weight is nan lbf"),
    (_masses(ixx=0.0), "I_xx is 0 slug ft\\^2, not positive"),
    (_masses(izz=27760.0 * 1.01), "I_zz = .* is more than the other two together"),
    (_masses(ixx=60000.0), "I_xx = .* is more than the other two together"),
], ids=["negative weight", "nan weight", "zero I_xx", "I_zz over I_xx + I_yy", "I_xx over the others"])
def test_mass_properties_no_body_has_are_refused(masses, match):
    """A body's weight and moments of inertia are positive and each moment at most the sum of the
    other two (the triangle inequality of int (y^2 + z^2) dm and the others): ModelFileError
    naming the quantity. 1 % over the sum is a thousand times the 1e-5 the check allows for
    the reconstructed data sets' six figures."""
    with pytest.raises(ModelFileError, match=match):
        check_mass_properties(masses, "the aircraft X")


def test_a_flat_body_passes_the_check(fdm):
    """Equality, I_zz = I_xx + I_yy, is a flat body's (the model's data): accepted, and so are
    the model's own loaded mass properties."""
    check_mass_properties(_masses(ixx=4120.0, iyy=23640.0, izz=4120.0 + 23640.0), "a flat body")
    check_mass_properties(fdm, "the P.1127")
    ixx, iyy, izz = (fdm[f"inertia/i{a}{a}-slugs_ft2"] for a in "xyz")
    assert izz <= (ixx + iyy) * (1 + 1e-5) and np.all(np.array([ixx, iyy, izz]) > 0)
