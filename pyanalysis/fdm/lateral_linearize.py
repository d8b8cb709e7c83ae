"""Lateral-directional derivatives, state matrix and modes of the JSBSim FDM.

The same method as the longitudinal linearization (:mod:`pyanalysis.fdm.linearize`):
central differences of JSBSim's side force and rolling and yawing moments about the
CG (``forces/fby-total-lbs``, ``moments/l-total-lbsft``, ``moments/n-total-lbsft``),
each read after ``run_ic`` (:func:`pyanalysis.model.apply_state`), with v, p, r and
phi stepped both ways and every control held. It works in the hover, where JSBSim's
own linearizer is singular.

State (v, p, r, phi), body axes, about a reference flight with body speeds u0, w0
and attitude theta0 (Etkin & Reid, *Dynamics of Flight*, 3rd ed., eq. 4.9,19 with
the product of inertia eliminated, Sec. 4.10):

    vdot   = Y_v v + (Y_p + w0) p + (Y_r - u0) r + (g cos theta0 + Y_phi) phi
    pdot   = L'_v v + L'_p p + L'_r r + L'_phi phi
    rdot   = N'_v v + N'_p p + N'_r r + N'_phi phi
    phidot = p + tan(theta0) r

Y derivatives are per unit mass; L' and N' are the primed moment derivatives of
Etkin's Table 4.5, L'_x = (L_x/I_x + (I_xz/I_x) N_x/I_z) / (1 - I_xz^2/(I_x I_z)),
likewise N' (the model's I_xz is 0, so they are L_x/I_x and N_x/I_z). The phi
column carries what banking does besides gravity: the jet-induced intake force
F_I acts down the local vertical (aircraft/P1127/P1127.xml), so it tilts with the
aircraft as the weight does.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

import numpy as np

from ..model import FlightState, apply_state
from ..units import G_FPS2, KTS_TO_FPS
from .linearize import difference_jacobian

__all__ = ["LATERAL_CONTROLS", "lateral_control_matrix", "LATERAL_STEPS", "LateralDerivatives", "lateral_forces", "lateral_jacobian", "lateral_derivatives", "nv_terms",
           "lateral_matrix", "lateral_modes", "primed", "primed_moments", "classify_lateral", "CLASSICAL_ABOVE_KTS", "NEUTRAL_PER_SEC", "LATERAL_UNITS"]

LATERAL_STEPS = {"v_fps": 0.01, "p_rad_sec": 1e-4, "r_rad_sec": 1e-4, "phi_deg": 0.01}
"""Central-difference steps [ft/s, rad/s, rad/s, deg], as the longitudinal ones: small
against the tables' breakpoints, large against double-precision noise."""

CLASSICAL_ABOVE_KTS = 40.0
"""Speed [kt] from which the roots are named by the classical wing-borne modes (Dutch
roll, roll subsidence, spiral); below, by the motion each is made of (the hover's modes
are not the wing-borne ones)."""

NEUTRAL_PER_SEC = 1e-3
"""Real roots slower than this [1/s] (time constant above 1000 s) are named neutral."""

LATERAL_UNITS = {
    "Yv": "1/s", "Yp": "ft/s per rad/s", "Yr": "ft/s per rad/s", "Yphi": "ft/s^2 per rad (F_I, besides g)",
    "Lv": "1/(ft s)", "Lp": "1/s", "Lr": "1/s", "Nv": "1/(ft s)", "Np": "1/s", "Nr": "1/s",
}
"""Units of the :class:`LateralDerivatives` fields."""


@dataclass
class LateralDerivatives:
    """Dimensional lateral-directional derivatives, body axes, moments about the CG.

    Y derivatives are dY/dx / m; L and N are primed with the product of inertia
    (Etkin & Reid Table 4.5): with I_xz = 0, L/I_x and N/I_z.

    Attributes
    ----------
    Yv : float
        dY/dv / m [1/s].
    Yp, Yr : float
        dY/dp / m, dY/dr / m [ft/s per rad/s].
    Yphi : float
        dY/dphi / m [ft/s^2 per rad], gravity excluded (JSBSim's forces exclude it).
    Lv, Nv : float
        L'_v, N'_v [1/(ft s)] (rad/s^2 per ft/s).
    Lp, Lr, Np, Nr : float
        L'_p, L'_r, N'_p, N'_r [1/s].
    Lphi, Nphi : float
        L'_phi, N'_phi [1/s^2].
    """

    Yv: float = np.nan
    Yp: float = np.nan
    Yr: float = np.nan
    Yphi: float = np.nan
    Lv: float = np.nan
    Lp: float = np.nan
    Lr: float = np.nan
    Lphi: float = np.nan
    Nv: float = np.nan
    Np: float = np.nan
    Nr: float = np.nan
    Nphi: float = np.nan

    def as_dict(self) -> dict:
        """Field name -> value."""
        return {f.name: getattr(self, f.name) for f in fields(self)}


def lateral_forces(fdm, state: FlightState) -> np.ndarray:
    """Y [lbf], L and N about the CG [ft lbf] from JSBSim at ``state`` (body axes, no gravity).

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded P.1127.
    state : FlightState
    """
    apply_state(fdm, state)
    return np.array([fdm["forces/fby-total-lbs"], fdm["moments/l-total-lbsft"], fdm["moments/n-total-lbsft"]])


def lateral_jacobian(fdm, state: FlightState) -> np.ndarray:
    """d(Y, L, N)/d(v, p, r, phi) of the FDM at ``state``, by central differences.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded P.1127.
    state : FlightState
        The point; its controls are held.

    Returns
    -------
    numpy.ndarray
        (3, 4): rows Y [lbf], L, N [ft lbf]; columns per ft/s of v, per rad/s of p and r,
        per rad of phi. The FDM is left at the point.
    """
    per_unit = {"phi_deg": np.degrees(1.0)}  # phi is stepped in deg; the derivative is per rad
    J = difference_jacobian(lateral_forces, fdm, state, {var: (h,) for var, h in LATERAL_STEPS.items()})
    return J * np.array([per_unit.get(var, 1.0) for var in LATERAL_STEPS])


LATERAL_CONTROLS = {"aileron_norm": "lateral stick, fcs/aileron-cmd-norm (-1 to 1, positive right roll)",
                    "rudder_norm": "pedals, fcs/rudder-cmd-norm (-1 to 1, positive trailing edge left, nose left)"}
"""The lateral-directional control inputs (FlightState fields), JSBSim's standard pilot inputs."""

_LATERAL_CONTROL_STEP = 1e-3
"""Difference step of the lateral inputs (normalized): small against their travel of 2."""


def lateral_control_matrix(fdm, state: FlightState) -> np.ndarray:
    """The lateral B matrix: d(v_dot, p_dot, r_dot, phi_dot)/d(aileron, rudder) of the FDM.

    Central differences of JSBSim's Y, L and N in each input (one-sided at the end of its
    travel, :func:`pyanalysis.derivatives.state_derivative`), L and N primed with I_xz
    as the state matrix's (:func:`primed`): through the ailerons and rudder (their
    dynamic pressure) and the roll and yaw puffers (their bleed law).

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded P.1127.
    state : FlightState
        The point; everything else held.

    Returns
    -------
    numpy.ndarray
        (4, 2): rows v_dot [ft/s^2], p_dot, r_dot [rad/s^2], phi_dot (0) per unit input;
        columns :data:`LATERAL_CONTROLS`. The FDM is left at the point.
    """
    J = difference_jacobian(lateral_forces, fdm, state,
                            {name: (_LATERAL_CONTROL_STEP, -1.0, 1.0) for name in LATERAL_CONTROLS})
    m, Ixx, Izz, Ixz = _inertia(fdm)
    Y, L, N = J
    return np.array([Y / m, *primed_moments(L, N, Ixx, Izz, Ixz), np.zeros(len(LATERAL_CONTROLS))])


def _inertia(fdm) -> tuple[float, float, float, float]:
    return (fdm["inertia/mass-slugs"], fdm["inertia/ixx-slugs_ft2"], fdm["inertia/izz-slugs_ft2"],
            fdm["inertia/ixz-slugs_ft2"])


def primed_moments(L, N, Ixx: float, Izz: float, Ixz: float) -> tuple:
    """L' and N', the rolling and yawing accelerations of moments L and N with the product of
    inertia (Etkin & Reid Table 4.5): each axis's moment over its inertia, and the other's
    through I_xz, over 1 - I_xz^2/(I_x I_z).

    Parameters
    ----------
    L, N : float or numpy.ndarray
        Rolling and yawing moments [ft lbf] (or their derivatives).
    Ixx, Izz, Ixz : float
        Moments and product of inertia [slug ft^2] (I_xz = integral of x z dm, body axes).

    Returns
    -------
    L', N' : float or numpy.ndarray
        [rad/s^2] per unit of what L and N are per.
    """
    d = 1.0 - Ixz**2 / (Ixx * Izz)
    return (L / Ixx + (Ixz / Ixx) * N / Izz) / d, (N / Izz + (Ixz / Izz) * L / Ixx) / d


def primed(J: np.ndarray, mass_slug: float, Ixx: float, Izz: float, Ixz: float) -> LateralDerivatives:
    """The dimensional derivatives from a Jacobian, L and N primed with I_xz.

    Parameters
    ----------
    J : numpy.ndarray
        (3, 4) of :func:`lateral_jacobian`.
    mass_slug : float
        Mass [slug].
    Ixx, Izz, Ixz : float
        Moments and product of inertia [slug ft^2] (I_xz = integral of x z dm, body axes).
    """
    Y, L, N = J
    Lp_, Np_ = primed_moments(L, N, Ixx, Izz, Ixz)
    return LateralDerivatives(Yv=Y[0] / mass_slug, Yp=Y[1] / mass_slug, Yr=Y[2] / mass_slug, Yphi=Y[3] / mass_slug,
                              Lv=Lp_[0], Lp=Lp_[1], Lr=Lp_[2], Lphi=Lp_[3],
                              Nv=Np_[0], Np=Np_[1], Nr=Np_[2], Nphi=Np_[3])


def lateral_derivatives(fdm, state: FlightState) -> LateralDerivatives:
    """Lateral-directional derivatives of the FDM at ``state`` (body axes, about the CG).

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded P.1127.
    state : FlightState
        The point; its controls are held.
    """
    J = lateral_jacobian(fdm, state)
    return primed(J, *_inertia(fdm))


def lateral_matrix(ld: LateralDerivatives, u0_fps: float, w0_fps: float, theta0_rad: float,
                   g_fps2: float = G_FPS2) -> np.ndarray:
    """The lateral state matrix A, state (v [ft/s], p, r [rad/s], phi [rad]) (module docstring).

    Parameters
    ----------
    ld : LateralDerivatives
    u0_fps, w0_fps : float
        Reference body-axis speeds [ft/s].
    theta0_rad : float
        Reference attitude [rad].
    g_fps2 : float
        Gravity [ft/s^2] (JSBSim's ``accelerations/gravity-ft_sec2`` at the point).
    """
    return np.array([
        [ld.Yv, ld.Yp + w0_fps, ld.Yr - u0_fps, g_fps2 * np.cos(theta0_rad) + ld.Yphi],
        [ld.Lv, ld.Lp, ld.Lr, ld.Lphi],
        [ld.Nv, ld.Np, ld.Nr, ld.Nphi],
        [0.0, 1.0, np.tan(theta0_rad), 0.0],
    ])


def classify_lateral(A: np.ndarray, V_kts: float) -> list[tuple[complex, str]]:
    """The eigenvalues of A [1/s] with the name of each mode.

    From :data:`CLASSICAL_ABOVE_KTS` on: the fastest real root is the roll subsidence,
    the slowest the spiral, and the oscillatory pair is named by its shape. In a Dutch
    roll the nose swings about the flight path, so the yaw rate is the sideslip's, of
    amplitude omega |beta|; in a coupled roll-spiral oscillation the aircraft turns with
    its bank, at the rate (g/V) |phi|, with little sideslip. The pair is ``dutch_roll``
    where omega |beta| >= (g/V) |phi| (omega = |lambda|, beta = v/V, from its eigenvector),
    else ``roll_spiral_oscillation``. Below, a root is
    named by the rotation its eigenvector is mostly made of, ``roll`` (p, phi) or ``yaw``
    (r) (the side velocity follows from the bank there), ``neutral_`` before a root slower
    than :data:`NEUTRAL_PER_SEC` (the hover has no roll damping), ``_oscillation`` after a
    complex pair.

    Parameters
    ----------
    A : numpy.ndarray
        (4, 4) of :func:`lateral_matrix`, or a larger loop whose first four states are its
        (an augmented one, :func:`pyanalysis.handling.augmentation.lateral_closed_loop`): the
        names are read from that part of each eigenvector, the other roots among the real
        ones between the roll subsidence and the spiral (``lateral_real``).
    V_kts : float
        Airspeed [kt].
    """
    lam, vec = np.linalg.eig(A)
    order = np.argsort(-np.abs(lam.real) - 1e-9 * lam.imag)
    lam, vec = lam[order], vec[:4, order]
    n = len(lam)
    names = [""] * n
    real = [i for i in range(n) if abs(lam[i].imag) <= 1e-9 * max(1.0, abs(lam[i]))]
    if V_kts >= CLASSICAL_ABOVE_KTS:
        V_fps = V_kts * KTS_TO_FPS
        for i in range(n):
            if i not in real:
                x = np.abs(vec[:, i])
                sideslip_yaw, turn = abs(lam[i]) * x[0] / V_fps, G_FPS2 / V_fps * x[3]
                names[i] = "dutch_roll" if sideslip_yaw >= turn else "roll_spiral_oscillation"
        if real:
            names[real[0]] = "roll_subsidence"
        if len(real) > 1:
            names[real[-1]] = "spiral"
        for i in real[1:-1]:
            names[i] = "lateral_real"
    else:
        for i in range(n):
            x = np.abs(vec[:, i])
            parts = {"roll": max(x[1], x[3]), "yaw": x[2]}
            name = max(parts, key=parts.get)
            if i in real and abs(lam[i]) < NEUTRAL_PER_SEC:
                name = "neutral_" + name
            names[i] = name + ("" if i in real else "_oscillation")
    return list(zip(lam, names))


def lateral_modes(ld: LateralDerivatives, state: FlightState, g_fps2: float = G_FPS2) -> list[tuple[complex, str]]:
    """The lateral roots [1/s] at ``state`` and their names (:func:`classify_lateral`).

    Parameters
    ----------
    ld : LateralDerivatives
    state : FlightState
        The reference flight (u, w, theta).
    g_fps2 : float
        Gravity [ft/s^2].
    """
    A = lateral_matrix(ld, state.u_fps, state.w_fps, np.radians(state.theta_deg), g_fps2)
    return classify_lateral(A, state.V_fps / KTS_TO_FPS)


def nv_terms(fdm, state) -> dict:
    """N_v at ``state`` term by term, each contribution switched off in turn.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded P.1127.
    state : FlightState
        The point (its ``extra`` properties are replaced).

    Returns
    -------
    dict
        N_v [1/(ft s)]: ``total``; ``fin`` (the total less N_v with a fin of 1e-6 ft^2, which
        leaves its term at 4e-8 of itself); ``body`` (less N_v with the body's Datcom 5.2.3.1 term at 0);
        ``intake``, the intake momentum drag alone, -m_a l_i / I_z; ``l_i_ft``, the intake's
        arm from the CG [ft]; ``fin_doubled``, N_v with twice the fin's exposed area.
    """
    area = fdm["geometry/fin-exposed-area-ft2"]

    def nv(**extra):
        return lateral_derivatives(fdm, replace(state, extra=extra)).Nv
    total = nv(**{"geometry/fin-exposed-area-ft2": area})
    l_i = (fdm["inertia/cg-x-in"] - fdm["external_reactions/intake-momentum-y/location-x-in"]) / 12.0
    return {"total": total, "fin_doubled": nv(**{"geometry/fin-exposed-area-ft2": 2.0 * area}),
            "fin": total - nv(**{"geometry/fin-exposed-area-ft2": 1e-6}),
            "body": total - nv(**{"aero/datcom/Cnbeta-body-per-krl": 0.0}),
            "intake": -fdm["propulsion/pegasus/airflow-slugs_sec"] * l_i / fdm["inertia/izz-slugs_ft2"],
            "l_i_ft": l_i}
