"""The longitudinal equations of Section V with their control inputs, as python-control models.

The thesis's stick-fixed equations (:func:`pyanalysis.stability.state_matrix`)
gain the pilot's inputs: with the control derivatives X_d, Z_d, M_d of each
input d (:class:`~pyanalysis.derivatives.ControlDerivatives`),

    u_dot = ... + X_d d
    (1 - Z_wdot) w_dot = ... + Z_d d
    q_dot = ... + M_wdot w_dot + M_d d

so the B matrix carries the w_dot coupling as the A matrix does: rows
X_d, Z_d / (1 - Z_wdot), M_d + M_wdot Z_d / (1 - Z_wdot), 0.
"""

from __future__ import annotations

import numpy as np

from ..derivatives import ControlDerivatives, Derivatives
from ..fdm.lateral_linearize import LATERAL_CONTROLS, lateral_matrix
from ..stability import state_matrix
from ..units import G_FPS2
from ..errors import InputError

__all__ = ["STATES", "STATE_UNITS", "input_matrix", "longitudinal_model", "model_at", "LATERAL_STATES",
           "LATERAL_STATE_UNITS", "lateral_model_at"]

STATES = ("u_fps", "w_fps", "q_rad_sec", "theta_rad")
"""State names of the models: perturbations of body-axis u, w [ft/s], pitch rate
[rad/s] and attitude [rad] from the reference flight."""

STATE_UNITS = {"u_fps": "ft/s", "w_fps": "ft/s", "q_rad_sec": "rad/s", "theta_rad": "rad"}
"""Unit of each state."""


def input_matrix(d: Derivatives, c: ControlDerivatives) -> np.ndarray:
    """The (4, n) B matrix of the Section V equations with control inputs.

    Parameters
    ----------
    d : Derivatives
        Body-axis derivatives about the CG (for Z_wdot, M_wdot).
    c : ControlDerivatives
        The control derivatives, same axes and reference.

    Returns
    -------
    numpy.ndarray
        Rows u_dot, w_dot, q_dot, theta_dot per unit input; columns ``c.inputs``.
    """
    X, Z, M = c.matrix()
    a = 1.0 - d.Zwdot
    zrow = Z / a
    return np.array([X, zrow, M + d.Mwdot * zrow, np.zeros_like(X)])


def longitudinal_model(d: Derivatives, c: ControlDerivatives, u0: float, w0: float, theta0_rad: float,
                       g: float = G_FPS2, name: str | None = None):
    """The linear longitudinal model as a ``control.StateSpace``.

    Parameters
    ----------
    d : Derivatives
        Body-axis derivatives about the CG.
    c : ControlDerivatives
        Control derivatives, same axes and reference.
    u0, w0 : float
        Reference body-axis airspeed [ft/s].
    theta0_rad : float
        Reference attitude [rad].
    g : float
        Gravity [ft/s^2].
    name : str, optional
        The system's name.

    Returns
    -------
    control.StateSpace
        States and outputs :data:`STATES`; inputs ``c.inputs`` (``stick_in`` [in,
        forward], ``nozzle_deg`` [deg], ``rpm_pct`` [%]). Its poles are the roots of the
        Section V quartic (:func:`pyanalysis.stability.roots`).
    """
    import control

    A = state_matrix(d, u0, w0, theta0_rad, g)
    B = input_matrix(d, c)
    return control.ss(A, B, np.eye(4), np.zeros((4, B.shape[1])), states=list(STATES), inputs=list(c.inputs),
                      outputs=list(STATES), name=name)


def model_at(point, source: str = "jsbsim", g: float = G_FPS2):
    """The linear model of a transition point.

    Parameters
    ----------
    point : pyanalysis.fdm.transition_flights.SamplePoint
        A linearized point (JSBSim flown or trimmed).
    source : {"jsbsim", "closed_form"}
        Whose derivatives.
    g : float
        Gravity [ft/s^2]; the default is the one roots.csv's roots are found with.

    Returns
    -------
    control.StateSpace
    """
    if source not in point.controls:
        raise InputError(f"no control derivatives of source {source!r} at point {point.point_id}; "
                         f"have {sorted(point.controls)}")
    s = point.state
    return longitudinal_model(point.derivs[(source, "body_cg")], point.controls[source], s.u_fps, s.w_fps,
                              np.radians(s.theta_deg), g, name=f"P1127 {point.V_kts:.0f} kt {source}")


LATERAL_STATES = ("v_fps", "p_rad_sec", "r_rad_sec", "phi_rad")
"""State names of the lateral models: side velocity [ft/s], roll and yaw rates [rad/s],
bank [rad] (:mod:`pyanalysis.fdm.lateral_linearize`)."""

LATERAL_STATE_UNITS = {"v_fps": "ft/s", "p_rad_sec": "rad/s", "r_rad_sec": "rad/s", "phi_rad": "rad"}
"""Their units."""


def lateral_model_at(point, g: float | None = None):
    """The lateral-directional linear model of a transition point, as a ``control.StateSpace``.

    Parameters
    ----------
    point : pyanalysis.fdm.transition_flights.SamplePoint
        A point of a JSBSim transition (its ``lateral`` and ``lateral_controls``).
    g : float, optional
        Gravity [ft/s^2]; default JSBSim's at the point (``point.gravity_fps2``), which
        lateral_roots.csv's roots are found with.

    Returns
    -------
    control.StateSpace
        States and outputs :data:`LATERAL_STATES`; inputs ``aileron_norm``, ``rudder_norm``
        (JSBSim's ``fcs/aileron-cmd-norm``, ``fcs/rudder-cmd-norm``). Its poles are the
        roots in lateral_roots.csv.
    """
    import control
    if "jsbsim" not in point.lateral or "jsbsim" not in point.lateral_controls:
        raise InputError(f"point {point.point_id} has no lateral linearization")
    ld, _ = point.lateral["jsbsim"]
    s = point.state
    g = point.gravity_fps2 if g is None else g
    A = lateral_matrix(ld, s.u_fps, s.w_fps, np.radians(s.theta_deg), g)
    B = point.lateral_controls["jsbsim"]
    return control.ss(A, B, np.eye(4), np.zeros((4, B.shape[1])), states=list(LATERAL_STATES),
                      inputs=list(LATERAL_CONTROLS), outputs=list(LATERAL_STATES),
                      name=f"P1127 lateral {point.V_kts:.0f} kt")
