"""The roll and yaw stability augmentation: its design on the lateral linear models, its gains in the XML.

Structure (``systems/P1127-lateral-sas.xml``), in the pilot's normalized lateral stick and pedals,
so through the same ailerons, rudder and roll and yaw puffers as the pilot
(``systems/P1127-lateral-fcs.xml``, ``systems/P1127-lateral-rcs.xml``):

* roll, an attitude command: ``stick = -(K_phi (phi - phi_cmd) + K_p p + K_iphi int(phi - phi_cmd))``,
  phi_cmd from the pilot's stick (:data:`BANK_AUTHORITY_DEG` for full stick);
* yaw, a heading hold at low speed and a yaw damper with lateral-acceleration feedback to the yaw
  controls (the NAE's P.1127 stability augmentation: its lateral accelerometer fed the yaw
  reaction control): ``pedals = K_psi e_psi + K_r (r - r_cmd) + K_ipsi int(e_psi) + K_ay a_y``,
  e_psi the heading error accumulated from the yaw rate less the pilot's yaw-rate command (the
  pedals, :data:`YAW_RATE_AUTHORITY_DPS` for full pedal), faded out between
  :data:`HEADING_HOLD_KTS`.

The design (:func:`design`) is per axis on the linear models (:mod:`pyanalysis.fdm.lateral_linearize`): at
each airspeed and nozzle angle of a grid the model's own control powers (L'_delta_a, N'_delta_r:
puffers and surfaces) and damping (L'_p, N'_r) place the roll attitude loop at
:data:`ROLL_POLES` and the heading loop at :data:`YAW_POLES`; the lateral acceleration feedback
raises the directional stiffness to :data:`NV_TARGET`; the integral gains put each integrator's
zero a factor :data:`INTEGRATOR_DECADE` below its loop. The schedule is tabulated against true
airspeed and nozzle angle, because the puffers' power follows the nozzles (their bleed). The
coupled loop is judged, with python-control, on both transitions (:mod:`pyanalysis.handling.levels`).
:func:`write_xml` writes the schedule (the XML itself: :mod:`pyanalysis.handling.sas_xml`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import ModelError
from ..fdm.lateral_linearize import lateral_control_matrix, lateral_derivatives
from ..model import FlightState
from .sas_xml import lateral_sas_system, write_system

__all__ = ["ROLL_POLES", "YAW_POLES", "NV_TARGET", "INTEGRATOR_DECADE", "HEADING_HOLD_KTS", "BANK_AUTHORITY_DEG",
           "YAW_RATE_AUTHORITY_DPS", "POWER_FLOOR", "GRID_V_KTS", "GRID_NOZZLE_DEG", "LateralSchedule", "axis_gains", "design",
           "write_xml", "LATERAL_SAS_XML", "GAIN_PROPERTIES", "gains_at", "closed_loop_matrix"]

ROLL_POLES = (2.5, 0.8)
"""(omega [rad/s], zeta) of the roll attitude loop: the lateral hold's hover pair, kept at every
speed (the coupled roll-spiral mode of MIL-F-8785C 3.3.1.4: zeta omega = 2.0 1/s, Level 1 from
0.5)."""

YAW_POLES = (1.0, 0.8)
"""(omega [rad/s], zeta) of the heading loop in the hover; above the heading hold's speeds the
yaw-rate gain keeps the damping term 2 zeta omega."""

NV_TARGET = 0.004
"""The least directional stiffness N'_v [1/(ft s)] the lateral-acceleration feedback makes up
to (where the airframe's is below it: the hover and the low-speed transition, where the intake's
momentum drag makes it negative), capped by :data:`KAY_MAX`."""

KAY_MAX = 0.5
"""The largest lateral-acceleration gain [pedal per ft/s^2]: 1 g of side acceleration would
take the whole pedal 16 times over; the cap keeps the hover's (where the side force per unit
sideslip is small) from asking for more yaw than the puffer has."""

INTEGRATOR_DECADE = 5.0
"""Each integral gain K_i = K omega/5: the integrator's zero a factor 5 below its loop."""

HEADING_HOLD_KTS = (60.0, 100.0)
"""The heading hold is full below the first airspeed [kt] and off above the second (wing-borne
the pilot turns by banking: the yaw damper and the lateral acceleration stay)."""

BANK_AUTHORITY_DEG = 30.0
"""Bank commanded by full lateral stick [deg]."""

YAW_RATE_AUTHORITY_DPS = 15.0
"""Yaw rate commanded by full pedal [deg/s] (positive pedal: nose left)."""

GRID_V_KTS = tuple(float(v) for v in np.arange(0.0, 261.0, 20.0))
"""The schedule's airspeeds [kt]."""

GRID_NOZZLE_DEG = (0.0, 10.0, 20.0)
"""The schedule's nozzle angles [deg]: the puffers' bleed ramps up to 20 deg and is full above
(systems/P1127-rcs.xml), so the lateral control powers do not change past 20 deg."""

POWER_FLOOR = 0.25
"""Where the control power is below this fraction of the hover's at full bleed (the nozzles aft
of 20 deg below about 100 kt: outside the flight envelope, no thrust lifts it), the gains are
designed for that fraction instead, so that they stay bounded (at 0 kt with the nozzles aft
the power is nil)."""

LATERAL_SAS_XML = "systems/P1127-lateral-sas.xml"
"""Where the schedule is written, relative to the JSBSim root."""

GAINS = ("Kphi", "Kp", "Kiphi", "Kpsi", "Kr", "Kipsi", "Kay")
"""The scheduled gains: per rad, per rad/s, per rad s (stick); per rad, per rad/s, per rad s,
per ft/s^2 (pedals)."""


@dataclass(frozen=True)
class LateralSchedule:
    """The lateral SAS's gains against true airspeed and nozzle angle.

    Attributes
    ----------
    V_kts, nozzle_deg : tuple
        The grid [kt], [deg].
    gains : dict
        :data:`GAINS` name -> tuple of rows (by airspeed) of values (by nozzle angle).
    """

    V_kts: tuple
    nozzle_deg: tuple
    gains: dict


def axis_gains(ld, B: np.ndarray, theta0_rad: float, V_kts: float, floor: tuple | None = None) -> dict:
    """The per-axis design rule at one point.

    Roll: p_dot = L'_p p + L'_da stick, stick = -(K_phi phi + K_p p), so
    s^2 + (K_p L'_da - L'_p) s + K_phi L'_da = 0 at :data:`ROLL_POLES`. Yaw: r_dot = N'_r r +
    N'_dr pedal, pedal = K_psi psi + K_r r, psi_dot = r/cos(theta), so s^2 - (N'_r + N'_dr K_r) s
    - N'_dr K_psi/cos(theta) = 0 at :data:`YAW_POLES` (the heading gain faded out wing-borne,
    :data:`HEADING_HOLD_KTS`). Lateral acceleration: a_y = Y_v v + ..., pedal K_ay a_y adds
    N'_dr K_ay Y_v to N'_v, up to :data:`NV_TARGET`.

    Parameters
    ----------
    ld : LateralDerivatives
        The point's (:func:`pyanalysis.fdm.lateral_linearize.lateral_derivatives`).
    B : numpy.ndarray
        (4, 2) its control matrix (:func:`pyanalysis.fdm.lateral_linearize.lateral_control_matrix`), per
        unit stick and pedal.
    theta0_rad : float
        The attitude.
    V_kts : float
        The airspeed (the heading hold's fade).
    floor : tuple, optional
        The least (L'_da, N'_dr) designed for (:data:`POWER_FLOOR`).

    Returns
    -------
    dict
        :data:`GAINS` -> value.
    """
    wr, zr = ROLL_POLES
    wy, zy = YAW_POLES
    Lda, Ndr = B[1, 0], B[2, 1]
    if Lda < 0 or Ndr > 0:
        raise ModelError(f"control powers of the wrong sign at {V_kts:.0f} kt: L'_da {Lda:.4g}, N'_dr {Ndr:.4g}")
    if floor is not None:
        Lda, Ndr = max(Lda, floor[0]), min(Ndr, floor[1])
    Kphi = wr * wr / Lda
    Kp = max(0.0, (2 * zr * wr + ld.Lp) / Lda)
    hold = float(np.interp(V_kts, HEADING_HOLD_KTS, (1.0, 0.0)))
    Kpsi = hold * -wy * wy * math.cos(theta0_rad) / Ndr
    Kr = max(0.0, -(2 * zy * wy + ld.Nr) / Ndr)
    Yv = ld.Yv
    Kay = 0.0
    if ld.Nv < NV_TARGET and Yv < 0:
        Kay = min(KAY_MAX, (NV_TARGET - ld.Nv) / (Ndr * Yv))
    return {"Kphi": Kphi, "Kp": Kp, "Kiphi": Kphi * wr / INTEGRATOR_DECADE, "Kpsi": Kpsi, "Kr": Kr,
            "Kipsi": Kpsi * wy / INTEGRATOR_DECADE, "Kay": Kay}


def _grid_state(V_kts: float, nozzle_deg: float):
    return FlightState.from_airspeed(V_kts, 6.0, theta_deg=6.0, nozzle_deg=nozzle_deg, rpm_pct=95.0, flaps=1.0,
                                     stick_in=-1.4)


def design(fdm) -> LateralSchedule:
    """Design the schedule on the model's linearizations over :data:`GRID_V_KTS` x
    :data:`GRID_NOZZLE_DEG` (level flight at 6 deg, 95 % RPM, flaps 50: the transitions').

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded P.1127 (its lateral SAS off, so that the pilot's inputs are the controls).

    Returns
    -------
    LateralSchedule
    """
    fdm["sas/lateral-engage"] = 0.0
    hover = lateral_control_matrix(fdm, _grid_state(0.0, GRID_NOZZLE_DEG[-1]))
    floor = (POWER_FLOOR * hover[1, 0], POWER_FLOOR * hover[2, 1])
    rows = {k: [] for k in GAINS}
    for V in GRID_V_KTS:
        row = {k: [] for k in GAINS}
        for n in GRID_NOZZLE_DEG:
            s = _grid_state(V, n)
            g = axis_gains(lateral_derivatives(fdm, s), lateral_control_matrix(fdm, s), math.radians(s.theta_deg), V,
                           floor)
            for k in GAINS:
                row[k].append(g[k])
        for k in GAINS:
            rows[k].append(tuple(row[k]))
    return LateralSchedule(GRID_V_KTS, GRID_NOZZLE_DEG, {k: tuple(v) for k, v in rows.items()})


def gains_at(schedule: LateralSchedule, V_kts: float, nozzle_deg: float) -> dict:
    """The gains JSBSim reads at a point: the tables' bilinear interpolation, held at the ends.

    Parameters
    ----------
    schedule : LateralSchedule
    V_kts, nozzle_deg : float
        True airspeed [kt] and nozzle angle [deg].
    """
    from scipy.interpolate import RegularGridInterpolator
    V = float(np.clip(V_kts, schedule.V_kts[0], schedule.V_kts[-1]))
    n = float(np.clip(nozzle_deg, schedule.nozzle_deg[0], schedule.nozzle_deg[-1]))
    return {k: float(RegularGridInterpolator((schedule.V_kts, schedule.nozzle_deg), np.array(v))([[V, n]])[0])
            for k, v in schedule.gains.items()}


def closed_loop_matrix(A: np.ndarray, B: np.ndarray, gains: dict, theta0_rad: float, u0_fps: float = 0.0,
                       w0_fps: float = 0.0, g_fps2: float = 32.174) -> np.ndarray:
    """The lateral state matrix with the SAS, states (v, p, r, phi, psi, int e_phi, int e_psi).

    Where the heading hold is off (K_psi = 0: above :data:`HEADING_HOLD_KTS`, where the XML
    also holds its integrals at 0) the heading and its integral are left out, states (v, p, r,
    phi, int e_phi): the heading is then the lateral set's neutral zero root, no mode.

    The lateral acceleration the SAS feeds back is the specific force a_y = v_dot + u0 r - w0 p
    - g cos(theta) phi (what an accelerometer reads: JSBSim's side force over the mass), so
    a_y = a0 x + b_ay u with a0, b_ay A's and B's v rows less the kinematic terms; with the pedal
    in b_ay the feedback is solved for the pedal (a loop algebraic in u).

    Parameters
    ----------
    A : numpy.ndarray
        (4, 4) open loop, states (v, p, r, phi) (:func:`pyanalysis.fdm.lateral_linearize.lateral_matrix`).
    B : numpy.ndarray
        (4, 2) per unit stick and pedal.
    gains : dict
        :data:`GAINS` -> value (:func:`gains_at`).
    theta0_rad : float
        The attitude (psi_dot = r/cos theta).
    u0_fps, w0_fps : float
        The reference body speeds.
    g_fps2 : float
        Gravity.

    Returns
    -------
    numpy.ndarray
        (7, 7), or (5, 5) without the heading hold; the pilot's commands nil.
    """
    k = gains
    n = 7
    Ac = np.zeros((n, n))
    Ac[:4, :4] = A
    Ac[4, 2] = 1.0 / math.cos(theta0_rad)
    Ac[5, 3] = 1.0
    Ac[6, 4] = 1.0
    kin = np.array([0.0, w0_fps, -u0_fps, g_fps2 * math.cos(theta0_rad)])  # A's v row's kinematic part
    ay = np.zeros(n)
    ay[:4] = A[0] - kin
    stick = np.zeros(n)
    stick[3], stick[1], stick[5] = -k["Kphi"], -k["Kp"], -k["Kiphi"]
    pedal = np.zeros(n)
    pedal[4], pedal[2], pedal[6] = k["Kpsi"], k["Kr"], k["Kipsi"]
    # pedal = pedal_x x + K_ay (ay x + B[0,0] stick + B[0,1] pedal)
    denom = 1.0 - k["Kay"] * B[0, 1]
    pedal = (pedal + k["Kay"] * (ay + B[0, 0] * stick)) / denom
    Ac[:4] += np.outer(B[:, 0], stick) + np.outer(B[:, 1], pedal)
    if k["Kpsi"] == 0.0 and k["Kipsi"] == 0.0:
        keep = [0, 1, 2, 3, 5]
        return Ac[np.ix_(keep, keep)]
    return Ac


_UNITS = {"Kphi": "stick per rad", "Kp": "stick per rad/s", "Kiphi": "stick per rad s", "Kpsi": "pedal per rad",
          "Kr": "pedal per rad/s", "Kipsi": "pedal per rad s", "Kay": "pedal per ft/s^2"}
GAIN_PROPERTIES = {"Kphi": "sas/kphi-norm_per_rad", "Kp": "sas/kp-norm_per_rad_sec", "Kiphi": "sas/kiphi-norm_per_rad_sec",
          "Kpsi": "sas/kpsi-norm_per_rad", "Kr": "sas/kr-norm_per_rad_sec", "Kipsi": "sas/kipsi-norm_per_rad_sec",
          "Kay": "sas/kay-norm_per_fps2"}
"""Each gain's JSBSim property."""


def write_xml(schedule: LateralSchedule, path: Path | str) -> Path:
    """Write the lateral SAS, with ``schedule``, as a JSBSim system
    (:func:`pyanalysis.handling.sas_xml.lateral_sas_system`).

    Parameters
    ----------
    schedule : LateralSchedule
    path : path
        The file (:data:`LATERAL_SAS_XML` of the JSBSim root).

    Returns
    -------
    pathlib.Path
        ``path``.
    """
    text = lateral_sas_system(
        schedule.V_kts, schedule.nozzle_deg,
        [(GAIN_PROPERTIES[k], schedule.gains[k], f"{k}, {_UNITS[k]}") for k in GAINS],
        heading_hold_kts=HEADING_HOLD_KTS, nv_target=NV_TARGET, roll_poles=ROLL_POLES, yaw_poles=YAW_POLES,
        integrator_decade=INTEGRATOR_DECADE, bank_authority_deg=BANK_AUTHORITY_DEG,
        yaw_rate_authority_dps=YAW_RATE_AUTHORITY_DPS)
    return write_system(text, path)
