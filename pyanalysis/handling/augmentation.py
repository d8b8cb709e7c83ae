"""The aircraft with all of its augmentation, judged: closed-loop roots along a transition,
and the hover's attitude bandwidth and phase delay in each axis.

The loops are the XML's (``systems/P1127-sas.xml``, ``P1127-lateral-sas.xml``,
``P1127-vertical-sas.xml``) with the gains JSBSim's tables and functions give at the point:

* longitudinal, states (u, w, q, theta, xi, zeta): the pitch SAS with its trim
  feedforward's speed feedback (:func:`pyanalysis.handling.levels.sas_gains`), the attitude
  command's integral xi of theta - theta_cmd, and the vertical-speed command's engine speed
  ``rpm = weight (-K_p h_dot + K_i zeta)``, zeta the integral of -h_dot (the height error),
  weighted as the XML blends it with the nozzle angle (left out where the weight is 0); the
  linearized h_dot = u sin(theta0) - w cos(theta0) + (u0 cos(theta0) + w0 sin(theta0)) theta.
  The feedforward's own change with attitude and speed is left out (at the hover its slope
  in attitude is nil: the thrust is vertical there);
* lateral, states (v, p, r, phi, psi, int e_phi, int e_psi) or without the heading where
  the heading hold is off (:func:`pyanalysis.handling.lateral_sas.closed_loop_matrix`).

:func:`hover_bandwidth` is ADS-33's definition applied to the attitude answer to the pilot's
input in each axis (pitch attitude to the stick, bank to the lateral stick, heading to the
pedals), computed with python-control's frequency response and one frame of JSBSim's
120 Hz (a first-order Pade delay): the phase bandwidth (phase -135 deg), the gain bandwidth
(gain 6 dB above its value at the -180 deg frequency) and the phase delay
tau_p = -(phase(2 omega_180) + 180 deg) / (2 omega_180). No V/STOL criterion is readable
here (MIL-F-83300 and ADS-33's limits are not), so they are reported without a level.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..fdm.envelope import aft_end
from ..fdm.lateral_linearize import classify_lateral, lateral_matrix
from ..model import apply_state
from ..stability import state_matrix
from .criteria import assess_lateral
from .lateral_sas import GAIN_PROPERTIES, closed_loop_matrix
from .levels import sas_gains
from .statespace import input_matrix

__all__ = ["FRAME_S", "longitudinal_closed_loop", "lateral_closed_loop", "augmented_roots",
           "lateral_levels_augmented", "summary", "Bandwidth", "bandwidth_of", "hover_bandwidth"]

FRAME_S = 1.0 / 120.0
"""One frame of JSBSim's rate [s]: the delay of a sampled loop, in the bandwidth."""



def _at(fdm, state):
    """Put the FDM at ``state`` with the augmentation engaged (apply_state resets the switches)."""
    apply_state(fdm, state)
    for k in ("sas/engage", "sas/lateral-engage", "sas/vertical-engage"):
        fdm[k] = 1.0
    fdm.run_ic()


def longitudinal_closed_loop(point, fdm) -> np.ndarray:
    """The longitudinal state matrix with the pitch SAS, its integrator and the vertical-speed
    command (module docstring), on JSBSim's derivatives at ``point``.

    Parameters
    ----------
    point : pyanalysis.fdm.transition_flights.SamplePoint
    fdm : jsbsim.FGFDMExec
        A loaded P.1127 (left at the point).

    Returns
    -------
    numpy.ndarray
        (6, 6), or (5, 5) where the vertical-speed command is blended out.
    """
    s = point.state
    th = math.radians(s.theta_deg)
    d = point.derivs[("jsbsim", "body_cg")]
    A0 = state_matrix(d, s.u_fps, s.w_fps, th)
    B = input_matrix(d, point.controls["jsbsim"])
    Kq, Kt, Ku, Kw = sas_gains(fdm, s)
    _at(fdm, s)
    Ki = fdm["sas/ki-in_per_rad_sec"]
    weight, kp, ki = fdm["sas/vertical-weight"], fdm["sas/kp-vs-pct_per_fps"], fdm["sas/ki-vs-pct_per_ft"]
    b, b_rpm = B[:, 0], B[:, 2]
    A = np.zeros((6, 6))
    A[:4, :4] = A0 + np.outer(b, [Ku, Kw, Kq, Kt])
    A[:4, 4] = b * Ki
    A[4, 3] = 1.0
    hdot = np.array([math.sin(th), -math.cos(th), 0.0, s.u_fps * math.cos(th) + s.w_fps * math.sin(th)])
    A[:4, :4] += weight * kp * np.outer(b_rpm, -hdot)
    A[:4, 5] = weight * ki * b_rpm
    A[5, :4] = -hdot
    return A if weight > 0.0 else A[:5, :5]


def lateral_closed_loop(point, fdm) -> np.ndarray:
    """The lateral state matrix with the roll and yaw SAS, the gains JSBSim's tables give at
    ``point`` (:func:`pyanalysis.handling.lateral_sas.closed_loop_matrix`).

    Parameters
    ----------
    point : pyanalysis.fdm.transition_flights.SamplePoint
        With JSBSim's lateral derivatives and control matrix.
    fdm : jsbsim.FGFDMExec
    """
    s = point.state
    th = math.radians(s.theta_deg)
    ld, _ = point.lateral["jsbsim"]
    A = lateral_matrix(ld, s.u_fps, s.w_fps, th, point.gravity_fps2)
    _at(fdm, s)
    gains = {k: fdm[p] for k, p in GAIN_PROPERTIES.items()}
    return closed_loop_matrix(A, point.lateral_controls["jsbsim"], gains, th, s.u_fps, s.w_fps, point.gravity_fps2)


def augmented_roots(transition, fdm) -> list:
    """At every point of a transition, the roots of both augmented loops.

    Parameters
    ----------
    transition : pyanalysis.fdm.transition_flights.Transition
    fdm : jsbsim.FGFDMExec

    Returns
    -------
    list of dict
        ``V_kts``, ``longitudinal`` and ``lateral`` (arrays of roots [1/s]).
    """
    return [{"V_kts": p.V_kts, "longitudinal": np.linalg.eigvals(longitudinal_closed_loop(p, fdm)),
             "lateral": np.linalg.eigvals(lateral_closed_loop(p, fdm))} for p in transition.points]


def lateral_levels_augmented(point, fdm, in_scope: bool) -> list:
    """MIL-F-8785C's lateral clauses (:func:`pyanalysis.handling.criteria.assess_lateral`) on
    the loop with the roll and yaw SAS.

    Parameters
    ----------
    point : pyanalysis.fdm.transition_flights.SamplePoint
    fdm : jsbsim.FGFDMExec
    in_scope : bool
        At or above V_con.
    """
    A = lateral_closed_loop(point, fdm)
    named = classify_lateral(A, point.V_kts)
    dr = [lam for lam, name in named if name == "dutch_roll" and lam.imag > 0]
    phi_beta = float("nan")
    if dr and in_scope:
        lam, vec = np.linalg.eig(A)
        v = vec[:, int(np.argmin(np.abs(lam - dr[0])))]
        phi_beta = float(abs(v[3]) * point.state.V_fps / abs(v[0]))
    return assess_lateral(named, phi_beta, in_scope)


@dataclass(frozen=True)
class Bandwidth:
    """ADS-33's bandwidth and phase delay of one attitude answer.

    Attributes
    ----------
    axis : str
    phase_rad_s, gain_rad_s : float
        The phase and gain bandwidths [rad/s] (NaN where the answer never reaches the phase).
    bandwidth_rad_s : float
        The lesser.
    phase_delay_s : float
        tau_p [s].
    """

    axis: str
    phase_rad_s: float
    gain_rad_s: float
    bandwidth_rad_s: float
    phase_delay_s: float


def bandwidth_of(sys, axis: str, omega=None) -> Bandwidth:
    """Bandwidth and phase delay of a SISO python-control system (its attitude per input).

    Parameters
    ----------
    sys : control.LTI
        One input, one output.
    axis : str
    omega : array, optional
        Frequencies [rad/s] (default 0.01 to 100, 4000 points).
    """
    import control
    w = np.logspace(-2, 2, 4000) if omega is None else np.asarray(omega)
    mag, phase, w = control.frequency_response(sys, w)
    mag, phase = np.squeeze(mag), np.unwrap(np.squeeze(phase))
    # a type-0 attitude command starts near 0 deg; a rate command (heading) near -90 deg
    phase_deg = np.degrees(phase)
    phase_deg -= 360.0 * np.round(phase_deg[0] / 360.0)
    db = 20.0 * np.log10(mag)

    def cross(level):
        i = np.flatnonzero((phase_deg[:-1] > level) & (phase_deg[1:] <= level))
        if not len(i):
            return float("nan")
        k = i[0]
        return float(np.exp(np.interp(level, [phase_deg[k + 1], phase_deg[k]], [np.log(w[k + 1]), np.log(w[k])])))

    w135, w180 = cross(-135.0), cross(-180.0)
    if math.isnan(w180):
        gain_bw, tau = float("nan"), float("nan")
    else:
        db180 = float(np.interp(np.log(w180), np.log(w), db))
        j = np.flatnonzero(db <= db180 + 6.0)
        j = j[w[j] < w180]
        gain_bw = float(w[j[0]]) if len(j) else float("nan")
        ph2 = float(np.interp(np.log(2.0 * w180), np.log(w), phase_deg))
        tau = -math.radians(ph2 + 180.0) / (2.0 * w180)
    bw = float(np.nanmin([w135, gain_bw])) if not (math.isnan(w135) and math.isnan(gain_bw)) else float("nan")
    return Bandwidth(axis, w135, gain_bw, bw, tau)


def hover_bandwidth(point, fdm) -> list:
    """The hover's attitude bandwidth and phase delay, pitch, roll and yaw, with the
    augmentation, each answer to the pilot's normalized input through one frame's delay.

    Parameters
    ----------
    point : pyanalysis.fdm.transition_flights.SamplePoint
        The hover (JSBSim's derivatives, longitudinal and lateral).
    fdm : jsbsim.FGFDMExec

    Returns
    -------
    list of Bandwidth
    """
    import control
    delay = control.tf(*control.pade(FRAME_S, 1))
    out = []
    # pitch: theta_cmd = theta_ref - theta_per_stick * stick; the stick's SAS column enters
    # through K_theta and the integral (states u, w, q, theta, xi[, zeta])
    A = longitudinal_closed_loop(point, fdm)
    d = point.derivs[("jsbsim", "body_cg")]
    b = input_matrix(d, point.controls["jsbsim"])[:, 0]
    Kt = fdm["sas/ktheta-in_per_rad"]  # the integral's gain acts inside A; the stick enters xi's rate
    per_stick = math.radians(fdm["sas/theta-per-stick-deg"])
    Bp = np.zeros((A.shape[0], 1))
    Bp[:4, 0] = b * Kt * per_stick
    Bp[4, 0] = per_stick
    Cp = np.zeros((1, A.shape[0]))
    Cp[0, 3] = 1.0
    sys = control.ss(A, Bp, Cp, 0.0) * delay
    out.append(bandwidth_of(-sys, "pitch"))   # forward stick is nose down: the answer to aft stick
    # roll: phi_cmd = bank_per_stick * stick; yaw: r_cmd = -yaw_rate_per_pedal * pedal. Each
    # input moves the stick and pedals directly (the SAS's error terms), the pedals also
    # through the lateral acceleration the stick makes (the algebraic loop of
    # closed_loop_matrix, solved the same way).
    AL = lateral_closed_loop(point, fdm)
    BL = point.lateral_controls["jsbsim"]
    g = {k: fdm[p] for k, p in GAIN_PROPERTIES.items()}
    n = AL.shape[0]
    # heading itself, psi_dot = r / cos(theta), as a state beside e_psi (equal to it with no input)
    A8 = np.zeros((n + 1, n + 1))
    A8[:n, :n] = AL
    A8[n, 2] = 1.0 / math.cos(math.radians(point.state.theta_deg))

    def through_controls(stick_u: float, pedal_u: float) -> np.ndarray:
        pedal = (pedal_u + g["Kay"] * BL[0, 0] * stick_u) / (1.0 - g["Kay"] * BL[0, 1])
        col = np.zeros(n + 1)
        col[:4] = BL[:, 0] * stick_u + BL[:, 1] * pedal
        return col

    per_bank = math.radians(fdm["sas/bank-per-stick-deg"])
    Br = through_controls(g["Kphi"] * per_bank, 0.0)   # stick = -K_phi (phi - phi_cmd) - ...
    Br[5] = -per_bank                                   # d/dt int e_phi = phi - phi_cmd
    Cr = np.zeros((1, n + 1))
    Cr[0, 3] = 1.0
    out.append(bandwidth_of(control.ss(A8, Br[:, None], Cr, 0.0) * delay, "roll"))
    per_pedal = math.radians(fdm["sas/yaw-rate-per-pedal-dps"])
    # pedal input u: r_cmd = -per_pedal u; the pedals' K_r (r - r_cmd) gains K_r per_pedal u;
    # d e_psi/dt = psi_dot - r_cmd gains per_pedal u. A right pedal (u < 0) turns nose right.
    By = through_controls(0.0, g["Kr"] * per_pedal)
    if n == 7:
        By[4] = per_pedal
    Cy = np.zeros((1, n + 1))
    Cy[0, n] = 1.0
    out.append(bandwidth_of(-control.ss(A8, By[:, None], Cy, 0.0) * delay, "yaw"))
    return out


def summary(accelerating, nonaccelerating, fdm) -> tuple:
    """What docs/handling-qualities.md reports of the augmentation
    (:func:`pyanalysis.report.handling_page.augmentation_section`'s arguments).

    Parameters
    ----------
    accelerating, nonaccelerating : pyanalysis.fdm.transition_flights.Transition
        Flown and trimmed in JSBSim (the hover first in the accelerating one).
    fdm : jsbsim.FGFDMExec

    Returns
    -------
    tuple
        (roots by transition name, the hover's bandwidths, (V_con, lateral levels) by name).
    """
    trs = {"accelerating": accelerating, "nonaccelerating": nonaccelerating}
    roots = {name: augmented_roots(tr, fdm) for name, tr in trs.items()}
    levels = {}
    for name, tr in trs.items():
        end = aft_end(tr, fdm)[0]
        levels[name] = (end.V_kts, lateral_levels_augmented(end, fdm, True))
    return roots, hover_bandwidth(accelerating.points[0], fdm), levels
