"""Dimensional stability derivatives of the JSBSim FDM by central differences.

JSBSim's own linearizer is singular at zero airspeed and has no nozzle input
(``../shared/notes/jsbsim.md``), so the project linearizes on JSBSim's force
and moment evaluation: at a state (u, w, q, theta and the controls held), each
of u, w, q is stepped both ways and ``forces/fbx-total-lbs``,
``forces/fbz-total-lbs`` and ``moments/m-total-lbsft`` are read back after
``run_ic`` (:func:`pyanalysis.model.apply_state`). This works in the hover.

Method for the rate derivatives
-------------------------------
* Z_q, M_q: steps in the pitch rate q (``ic/q-rad_sec``).
* Z_wdot, M_wdot: the model's only wdot effect is the downwash lag of the tail
  lift, driven by alphadot. At an initial condition the model takes alphadot
  from ``aero/alphadot-ic-rad_sec`` (aircraft/P1127/P1127.xml), so wdot is
  stepped through it: alphadot = u wdot / V^2 (udot held at zero).
* At V = 0 the thrust law, in |V|, is a cone; the u derivatives there are taken
  forward (u > 0, a second-order one-sided difference), the branch the thesis
  takes (Sec. VI, hover Z_u).

The control derivatives (the B matrix) are the same differences in the pilot's
inputs: stick, nozzle angle and engine speed (:func:`control_derivatives`), each
set through the FCS as the pilot sets it, so through the Fig. 10 and 11 gearing,
the bleed law and the thrust law.

Moments are JSBSim's, about the CG; about another reference point (the
wing-body a.c. for Table I) the force derivatives' moments are added with the
package's one lever-arm formula (:func:`pyanalysis.derivatives.moment_about`),
from the same differences: one set of FDM evaluations serves every reference.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..derivatives import CONTROL_STEPS, CONTROLS, ControlDerivatives, Derivatives, moment_about, state_derivative
from ..model import AircraftData, FlightState, apply_state, control_travel, root_of
from ..units import IN_PER_FT

__all__ = ["STEPS", "body_forces", "difference_jacobian", "force_jacobian", "linearize", "linearize_at", "evaluations_per_point",
           "control_jacobian", "control_derivatives"]

STEPS = {"u_fps": 0.01, "w_fps": 0.01, "q_rad_sec": 1e-4, "wdot": 0.01}
"""Central-difference steps [ft/s, ft/s, rad/s, ft/s^2]: small enough that a
step rarely crosses a table breakpoint, large against double-precision noise
on forces of 1e4 lbf."""

_ALPHADOT_IC = "aero/alphadot-ic-rad_sec"


def body_forces(fdm, state: FlightState) -> np.ndarray:
    """X, Z [lbf] and M about the CG [ft lbf] from JSBSim at ``state``.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded P.1127.
    state : FlightState
    """
    apply_state(fdm, state)
    return np.array([fdm["forces/fbx-total-lbs"], fdm["forces/fbz-total-lbs"], fdm["moments/m-total-lbsft"]])


def difference_jacobian(forces, fdm, state: FlightState, steps: dict) -> np.ndarray:
    """The Jacobian of JSBSim's forces and moments in some FlightState fields, by central
    differences (one-sided at the end of a field's travel,
    :func:`~pyanalysis.derivatives.state_derivative`): the one difference loop of the
    longitudinal and lateral linearizations, in the states and in the pilot's inputs.

    Parameters
    ----------
    forces : callable
        ``forces(fdm, state) -> numpy.ndarray``, the forces and moments read from JSBSim
        (:func:`body_forces`, :func:`pyanalysis.fdm.lateral_linearize.lateral_forces`).
    fdm : jsbsim.FGFDMExec
        A loaded P.1127.
    state : FlightState
        The point; the fields not stepped are held.
    steps : dict
        field -> (step,) or (step, lower end, upper end) of its travel, in the field's unit.

    Returns
    -------
    numpy.ndarray
        (n forces, n fields): a column per field, per unit of it, in ``steps``' order. The
        FDM is left at the point.
    """
    cols = [state_derivative(lambda st: forces(fdm, st), state, name, *step) for name, step in steps.items()]
    apply_state(fdm, state)
    return np.column_stack(cols)


def evaluations_per_point() -> int:
    """FDM evaluations (run_ic) one linearization costs, whatever the number of
    moment references: two per step variable, and one to leave the FDM at the point."""
    return 2 * len(STEPS) + 1


def force_jacobian(fdm, state: FlightState) -> np.ndarray:
    """d(X, Z, M_cg)/d(u, w, q, wdot) of the FDM at ``state``, by central differences.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded P.1127.
    state : FlightState
        The point; its controls are held.

    Returns
    -------
    numpy.ndarray
        (3, 4): rows X [lbf], Z [lbf], M about the CG [ft lbf]; columns per ft/s of
        u and w, per rad/s of q, per ft/s^2 of wdot. The FDM is left at the point.
    """
    def diff(var, h):
        # In the hover the u difference is one-sided, forward: the |V| cone's forward branch.
        lo = 0.0 if var == "u_fps" and state.V_fps == 0.0 else -np.inf
        return state_derivative(lambda st: body_forces(fdm, st), state, var, h, lo)

    du, dw, dq = diff("u_fps", STEPS["u_fps"]), diff("w_fps", STEPS["w_fps"]), diff("q_rad_sec", STEPS["q_rad_sec"])
    V2 = state.u_fps**2 + state.w_fps**2
    k = state.u_fps / V2 if V2 > 0 else 0.0  # d(alphadot)/d(wdot)
    h = STEPS["wdot"]

    def with_adot(a):
        return replace(state, extra={**state.extra, _ALPHADOT_IC: a})

    dwdot = (body_forces(fdm, with_adot(k * h)) - body_forces(fdm, with_adot(-k * h))) / (2 * h)
    apply_state(fdm, state)  # leave the FDM at the point
    return np.column_stack([du, dw, dq, dwdot])


def _derivatives(J: np.ndarray, d: AircraftData, x_ref_in: float, z_ref_in: float) -> Derivatives:
    X, Z, M_cg = J
    M = M_cg + moment_about(X, Z, (x_ref_in - d.x_cg_in) / IN_PER_FT, (z_ref_in - d.z_cg_in) / IN_PER_FT)
    m, Iyy = d.mass_slug, d.Iyy_slug_ft2
    return Derivatives(Xu=X[0] / m, Xw=X[1] / m, Zu=Z[0] / m, Zw=Z[1] / m, Zwdot=Z[3] / m, Zq=Z[2] / m,
                       Mu=M[0] / Iyy, Mw=M[1] / Iyy, Mwdot=M[3] / Iyy, Mq=M[2] / Iyy)


def linearize_at(fdm, state: FlightState, d: AircraftData, refs: dict) -> dict:
    """Dimensional body-axis derivatives of the FDM at ``state``, about several references.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
    state : FlightState
        The point; its controls are held.
    d : AircraftData
        For the mass, I_yy and the CG (read from the same FDM).
    refs : dict
        name -> (x_ref_in, z_ref_in): moment references [in aft of the apex, in up
        from the FDL].

    Returns
    -------
    dict
        name -> :class:`~pyanalysis.derivatives.Derivatives`, from one set of FDM
        evaluations (:func:`force_jacobian`).
    """
    J = force_jacobian(fdm, state)
    return {name: _derivatives(J, d, x, z) for name, (x, z) in refs.items()}


def linearize(fdm, state: FlightState, d: AircraftData, x_ref_in: float | None = None,
              z_ref_in: float | None = None) -> Derivatives:
    """Dimensional body-axis derivatives of the FDM at ``state``.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
    state : FlightState
        The point; its controls are held.
    d : AircraftData
        For the mass, I_yy and the CG (read from the same FDM).
    x_ref_in, z_ref_in : float, optional
        Moment reference [in aft of the apex, in up from the FDL]; default the CG.

    Returns
    -------
    Derivatives
        Units as the thesis: Xu, Xw, Zu, Zw, Mq [1/s]; Zwdot [-]; Zq [ft/s per
        rad/s]; Mu, Mw [1/(ft s)]; Mwdot [1/ft].
    """
    x_ref = d.x_cg_in if x_ref_in is None else x_ref_in
    z_ref = d.z_cg_in if z_ref_in is None else z_ref_in
    return _derivatives(force_jacobian(fdm, state), d, x_ref, z_ref)


def control_jacobian(fdm, state: FlightState, inputs=tuple(CONTROLS)) -> np.ndarray:
    """d(X, Z, M_cg)/d(inputs) of the FDM at ``state``, by central differences
    (one-sided at the end of an input's travel, :func:`~pyanalysis.derivatives.state_derivative`).

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded P.1127.
    state : FlightState
        The point; the other inputs and the state are held.
    inputs : tuple of str
        Names from :data:`~pyanalysis.derivatives.CONTROLS` (FlightState fields).

    Returns
    -------
    numpy.ndarray
        (3, n): rows X [lbf], Z [lbf], M about the CG [ft lbf] per unit input (in,
        deg, %). The FDM is left at the point.
    """
    travel = control_travel(root_of(fdm))
    return difference_jacobian(body_forces, fdm, state, {name: (CONTROL_STEPS[name], *travel[name]) for name in inputs})


def control_derivatives(fdm, state: FlightState, d: AircraftData) -> ControlDerivatives:
    """The FDM's control derivatives at ``state``, body axes about the CG.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
    state : FlightState
        The point.
    d : AircraftData
        For the mass and I_yy (read from the same FDM).

    Returns
    -------
    ControlDerivatives
        X/m, Z/m [ft/s^2], M/I_yy [rad/s^2] per in of stick, deg of nozzle, % of RPM.
    """
    return ControlDerivatives.from_jacobian(control_jacobian(fdm, state), d.mass_slug, d.Iyy_slug_ft2)
