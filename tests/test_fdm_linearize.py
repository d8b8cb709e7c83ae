"""pyanalysis.fdm.linearize: the FDM's derivatives by central differences (issue: from
stability to control).

The control derivatives (the B matrix) against the thesis's force model along both
transitions and against hand formulas in the hover; the stability derivatives at level
trims, in the thesis's equations of motion, against JSBSim's own FGLinearization and
against the nonlinear response.
"""

import math
from dataclasses import replace

import numpy as np
import pytest
from scipy.linalg import expm

from pyanalysis.derivatives import CONTROLS
from pyanalysis.fdm.fglinearization import REFERENCE_NOZZLE_DEG, jsbsim_longitudinal_A
from pyanalysis.fdm.linearize import control_derivatives, linearize
from pyanalysis.fdm.trim import level_trim
from pyanalysis.model import FlightState, aircraft_data, apply_state, load_fdm
from pyanalysis.stability import state_matrix
from pyanalysis.units import IN_PER_FT


@pytest.fixture(scope="module")
def steady(steady_coarse):
    """This file's nonaccelerating transition: the 50 ft/s one (tests/conftest.py)."""
    return steady_coarse


# The 2 %. Both differentiate the same physics (the XML's gearing, bleed, thrust
# and downwash laws; pyanalysis.thesis.forces) by the same stencil, so they agree to the
# differences' round-off unless a step straddles a table breakpoint, where each averages
# the two slopes alike. The floor, 1e-3 of the largest magnitude of that derivative along
# the transition, is where a derivative crossing zero counts as zero.
RTOL, FLOOR = 0.02, 1e-3


@pytest.mark.parametrize("which", ["accelerating", "steady"])
def test_jsbsim_control_derivatives_equal_the_force_models(request, which):
    tr = request.getfixturevalue(which)
    j = np.array([p.controls["jsbsim"].matrix() for p in tr.points])
    c = np.array([p.controls["closed_form"].matrix() for p in tr.points])
    scale = np.max(np.abs(c), axis=0)
    bad = np.argwhere(np.abs(j - c) > RTOL * np.abs(c) + FLOOR * scale)
    assert len(tr.points) >= 5
    assert not len(bad), [(f"{tr.points[i].V_kts:.0f} kt", "XZM"[r], list(CONTROLS)[k], j[i, r, k], c[i, r, k])
                          for i, r, k in bad]


@pytest.mark.parametrize("which", ["accelerating", "steady"])
def test_control_derivatives_of_both_pipelines_agree_to_round_off_bookkeeping(request, which):
    """Bookkeeping: the two pipelines evaluate the same data with the same stencil, so
    they agree far inside the issue's 2 % (seen: 9e-9 at worst): 1e-6 of each derivative
    (floor 1e-6 of its largest magnitude), so that a 1 % difference in either is caught."""
    tr = request.getfixturevalue(which)
    j = np.array([p.controls["jsbsim"].matrix() for p in tr.points])
    c = np.array([p.controls["closed_form"].matrix() for p in tr.points])
    scale = np.max(np.abs(c), axis=0)
    assert np.all(np.abs(j - c) <= 1e-6 * np.abs(c) + 1e-6 * scale)


def test_hover_control_derivatives_by_hand(fdm, data):
    """In the hover (no dynamic pressure, so no tail force) the B matrix is the thrust
    vector's rotation, the intake force and the puffers:

    * M per in of stick: the puffer moment's slope on Fig. 11's segment from -1.4 in
      (zero moment) to 1 in (-12,000 ft lbf): the Fortran's ``MR=-(LS+1.4)*C7`` and its
      ``MR=-12000.`` at LS = 1 (thesis lines 2015, 2039), times the bleed relative to 95 %
      RPM's, 1 here (95 % RPM, nozzles above 20 deg: thesis Sec. III);
    * X, Z per deg of nozzle: d/d delta of (T1 + T2)(cos delta, -sin delta) and of the
      intake force F_I = F_I,h delta/delta_h acting up the local vertical.

    Tolerance 1e-6 relative: the differences' truncation error on smooth functions.
    """
    s = FlightState(theta_deg=6.0, nozzle_deg=84.0, stick_in=-0.5, rpm_pct=95.0)
    c = control_derivatives(fdm, s, data)
    apply_state(fdm, s)
    T = fdm["propulsion/pegasus/thrust-cold-lbf"] + fdm["propulsion/pegasus/thrust-hot-lbf"]
    dFI = fdm["propulsion/pegasus/intake-force-hover-lbf"] / fdm["propulsion/pegasus/intake-force-hover-nozzle-deg"]
    delta, th = math.radians(84.0), math.radians(6.0)
    m = data.mass_slug
    assert c.M["stick_in"] == pytest.approx(-12000.0 / (1.0 + 1.4) / data.Iyy_slug_ft2, rel=1e-6)
    assert c.X["nozzle_deg"] == pytest.approx((-T * math.sin(delta) * math.pi / 180 - dFI * math.sin(th)) / m,
                                              rel=1e-6)
    assert c.Z["nozzle_deg"] == pytest.approx((-T * math.cos(delta) * math.pi / 180 + dFI * math.cos(th)) / m,
                                              rel=1e-6)
    # The tail puffer makes the nose-down moment (stick forward of -1.4 in), blowing down:
    # its force up is the moment over its arm from the CG.
    arm_ft = (data.stations_in["tail_puffer"] - data.x_cg_in) / IN_PER_FT
    assert c.Z["stick_in"] == pytest.approx(c.M["stick_in"] * data.Iyy_slug_ft2 / arm_ft / m, rel=1e-6)


# --- against JSBSim's own linearizer and the nonlinear FDM, on level trims --------------


@pytest.fixture(scope="module")
def lfdm():
    return load_fdm()


@pytest.fixture(scope="module")
def level(lfdm):
    d = aircraft_data(lfdm)
    out = {}
    for V in (100.0, 150.0, 200.0):
        s = level_trim(lfdm, V, REFERENCE_NOZZLE_DEG[V])
        der = linearize(lfdm, s, d)
        A = state_matrix(der, s.u_fps, s.w_fps, math.radians(s.theta_deg), g=lfdm["accelerations/gravity-ft_sec2"])
        out[V] = (s, der, A)
    return out


def _pairs(ev):
    ev = np.asarray(ev)
    return sorted(ev[ev.imag > 0], key=abs)  # phugoid, short period


STALE = pytest.mark.xfail(strict=True, raises=AssertionError, reason=(
    "JSBSim's FGLinearization takes d(alphadot)/dVt from a run in which the Pegasus thrust still has the previous "
    "trial's airspeed (systems run before FGAuxiliary): 10 % off at 100 kt, where the jets carry over half the "
    "weight; it moves the phugoid by 7 % (test_stale_alphadot_entry_explains_100kt)"))


@pytest.mark.parametrize("V,mode", [(100.0, "short period"), pytest.param(100.0, "phugoid", marks=STALE),
                                    (150.0, "short period"), (150.0, "phugoid"),
                                    (200.0, "short period"), (200.0, "phugoid")])
def test_eigenvalues_match_fglinearization(lfdm, level, V, mode):
    """The project's linearization in the thesis's equations of motion and JSBSim's
    FGLinearization (its A converted to (u, w, q, theta), with the downwash-lag terms it
    cannot see added) give the same roots within 5 % (the issue's bar)."""
    s, _, A = level[V]
    Aj, _ = jsbsim_longitudinal_A(lfdm, s, downwash_lag=True)
    i = 0 if mode == "phugoid" else 1
    ours, theirs = _pairs(np.linalg.eigvals(A))[i], _pairs(np.linalg.eigvals(Aj))[i]
    assert abs(ours - theirs) <= 0.05 * abs(theirs), f"{mode} at {V:.0f} kt: ours {ours:.4f}, FGLinearization {theirs:.4f}"


def test_stale_alphadot_entry_explains_100kt(lfdm, level):
    """At 100 kt, replacing FGLinearization's d(alphadot)/dVt by a central difference of the
    FDM's own alphadot brings its phugoid within 1 % of the project's."""
    s, der, _ = level[100.0]
    _, info = jsbsim_longitudinal_A(lfdm, s, downwash_lag=False)
    A = info.A_va_static.copy()
    h = 1e-3

    def adot(V):
        apply_state(lfdm, replace(s, u_fps=V * math.cos(s.alpha_rad), w_fps=V * math.sin(s.alpha_rad)))
        u, w = lfdm["velocities/u-fps"], lfdm["velocities/w-fps"]
        return (u * lfdm["accelerations/wdot-ft_sec2"] - w * lfdm["accelerations/udot-ft_sec2"]) / (u * u + w * w)

    own = (adot(s.V_fps + h) - adot(s.V_fps - h)) / (2 * h)
    assert abs(A[1, 0] - own) > 0.05 * abs(own)  # the stale entry really is off
    A[1, 0] = own
    static = replace(der, Zwdot=0.0, Mwdot=0.0)  # FGLinearization's A has no downwash lag
    ours = state_matrix(static, s.u_fps, s.w_fps, math.radians(s.theta_deg), g=lfdm["accelerations/gravity-ft_sec2"])
    p_ours, p_fixed = _pairs(np.linalg.eigvals(ours))[0], _pairs(np.linalg.eigvals(A))[0]
    assert abs(p_ours - p_fixed) <= 0.01 * abs(p_fixed), (p_ours, p_fixed)


@pytest.mark.parametrize("V", [100.0, 150.0, 200.0])
def test_linear_model_follows_nonlinear_response(lfdm, level, V):
    """A 1 ft/s step in w from the level trim: over 2 s the linear model x(t) = expm(A t) x0
    follows JSBSim's nonlinear response in w and q within 5 % of the peak response (the
    issue's bar; what is left is the nonlinearity, X_q and F_I's attitude coupling, which the
    thesis's equations of motion leave out)."""
    s, _, A = level[V]
    apply_state(lfdm, replace(s, w_fps=s.w_fps + 1.0))
    t, w, q = [], [], []
    while lfdm["simulation/sim-time-sec"] < 2.0:
        lfdm.run()
        t.append(lfdm["simulation/sim-time-sec"])
        w.append(lfdm["velocities/w-fps"] - s.w_fps)
        q.append(lfdm["velocities/q-rad_sec"])
    lin = np.array([expm(A * ti) @ np.array([0.0, 1.0, 0.0, 0.0]) for ti in t])
    w, q = np.array(w), np.array(q)
    assert np.max(np.abs(lin[:, 1] - w)) <= 0.05 * np.max(np.abs(w))
    assert np.max(np.abs(lin[:, 2] - q)) <= 0.05 * np.max(np.abs(q))
