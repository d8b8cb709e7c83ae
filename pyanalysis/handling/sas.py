"""The pitch stability augmentation: its design on the linear models, its gains in the XML.

Structure (``systems/P1127-sas.xml``), in the pilot's stick inches, positive forward,
through the same Fig. 10 tailplane and Fig. 11 puffer gearing as the pilot:

* the SAS, the inner loop: ``stick = K_q q + K_theta (theta - theta_cmd)``, pitch-rate and
  attitude feedback, the gains scheduled with true airspeed;
* the attitude command, the outer loop: ``theta_cmd`` from the pilot
  (``ap/theta-ref-deg``), the trim map (the stick that zeroes the pitching moment against
  airspeed and nozzle angle, :func:`trim_map`) as a feedforward, and a slow integral of
  the attitude error for what the map misses. Scheduled with airspeed, the feedforward is
  also a speed feedback to the stick (its slope, :func:`speed_feedback`); the design and
  the levels include it.

The design (:func:`design`) works on the python-control models of the accelerating
transition flown in JSBSim (:func:`pyanalysis.handling.statespace.model_at`): at each
point the gains are the smallest, relative to the attitude hold's, that give the
attitude stiffness :data:`ATTITUDE_STIFFNESS` and put every dynamic clause of :mod:`pyanalysis.handling.criteria` inside Level 1 with a margin
(:data:`MARGINS`), there and at the neighbouring points, with no more authority than the
attitude hold's; the integral gain puts the integrator's zero a factor 4 below the
closed-loop short period. :func:`write_xml` writes the schedule into ``systems/P1127-sas.xml``
(the XML itself: :mod:`pyanalysis.handling.sas_xml`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from ..errors import ModelError
from ..fdm.linearize import body_forces
from ..model import FlightState, control_travel, root_of
from ..units import KTS_TO_FPS
from .criteria import equivalent_modes
from .sas_xml import pitch_sas_system, write_system
from .statespace import model_at

__all__ = ["MARGINS", "GainSchedule", "closed_loop_matrix", "meets_margins", "design_point", "design",
           "write_xml", "SAS_XML", "THETA_PER_STICK_DEG", "gains_at", "ATTITUDE_STIFFNESS", "closed_loop_model", "speed_feedback",
           "trim_map", "map_at", "MAP_V_KTS", "MAP_NOZZLE_DEG", "HOVER_KTS", "attitude_held_growth"]

MARGINS = {"zeta_sp": (0.5, 1.0), "omega_nsp_rad_s": 1.0, "zeta_p": 0.1, "max_real_1_s": -0.001}
"""Design targets, inside MIL-F-8785C's Level 1 (Category C: zeta_sp 0.35-1.30, omega_nsp
at least 0.87 rad/s, zeta_p at least 0.04, no divergence) so that the schedule's
interpolation between design points and the nonlinear flight keep Level 1: zeta_sp
0.5-1.0, omega_nsp at least 1.0 rad/s, zeta_p at least 0.1 (or a non-oscillatory
phugoid), every root with real part at most -0.001 1/s (time to half at most 11.5 min)."""

ATTITUDE_STIFFNESS = 9.0
"""The least attitude stiffness of the SAS, |M_stick| K_theta [rad/s^2 per rad]: an
attitude command needs the SAS itself to hold the attitude, as a 3 rad/s spring, even where
the airframe's own short period already meets the margins (a design choice, not a clause:
with 1 and 4 rad/s^2 per rad the transition at 1.5 deg/s left the attitude by 6.6 and
1.5 deg; with 9, by 0.6 deg)."""

INTEGRATOR_DECADE = 4.0
"""The integral gain K_i = K_theta omega_nsp / 4: the integrator's zero a factor 4 below
the closed-loop short period, so that it trims without much changing the short period
(the levels judge the loop with it, :mod:`pyanalysis.handling.levels`)."""

THETA_PER_STICK_DEG = 20.0
"""Attitude commanded by the whole of the front end's stick or elevator trim, forward or aft
[deg]: with the SAS engaged the stick commands the attitude (from 6 deg, -14 to 26 deg), a
design choice that keeps the hover's 6 deg trim attitude and the transition's inside half
travel."""

SAS_XML = "systems/P1127-sas.xml"
"""Where the schedule is written, relative to the JSBSim root."""

_GRID = np.logspace(-1.0, 2.7, 75)
"""Candidate gains, 0.1 to 500 (in per rad/s, in per rad), 75 per decade-and-a-bit: the
attitude hold's 34 and 69 lie inside."""


@dataclass(frozen=True)
class GainSchedule:
    """The SAS and attitude-command gains against true airspeed, and the trim map.

    Attributes
    ----------
    V_kts : tuple
        Gain-schedule breakpoints [kt].
    Kq_in_per_rad_sec, Ktheta_in_per_rad, Ki_in_per_rad_sec : tuple
        Pitch-rate, attitude and integral gains [in of stick per rad/s, per rad, per rad s].
    met : tuple of str
        Which margins each breakpoint's gains meet (:func:`design_point`).
    map_V_kts, map_nozzle_deg : tuple
        The trim map's airspeeds [kt] and nozzle angles [deg].
    map_stick_in : tuple of tuple
        The trim feedforward [in], rows by airspeed, columns by nozzle angle
        (:func:`trim_map`).
    """

    V_kts: tuple
    Kq_in_per_rad_sec: tuple
    Ktheta_in_per_rad: tuple
    Ki_in_per_rad_sec: tuple
    met: tuple
    map_V_kts: tuple
    map_nozzle_deg: tuple
    map_stick_in: tuple


MAP_V_KTS = tuple(float(v) for v in np.arange(0.0, 261.0, 10.0))
"""The trim map's airspeeds [kt]: the transitions' range, every 10 kt."""

MAP_NOZZLE_DEG = tuple(float(n) for n in np.arange(0.0, 91.0, 5.0))
"""The trim map's nozzle angles [deg]: aft to past the hover angle, every 5 deg."""


def trim_map(fdm, alpha_of_V, theta_deg: float = 6.0, rpm_pct: float = 95.0, V_kts=MAP_V_KTS,
             nozzle_deg=MAP_NOZZLE_DEG):
    """The stick that zeroes JSBSim's pitching moment, over airspeed and nozzle angle.

    The pilot's trim map of the transition: at the attitude, the transition's engine
    speed, flaps 50 and the accelerating transition's downwash, q = 0, with the angle of
    attack the design transition has at that airspeed. Where no stick in the travel zeroes
    the moment, the end that comes closest. Against nozzle angle as well as airspeed, it
    trims a transition flown at another nozzle rate too (which reaches a speed at another
    nozzle angle); what it misses, the attitude loop and its integrator take.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded P.1127.
    alpha_of_V : callable
        Angle of attack [deg] against airspeed [kt].
    theta_deg, rpm_pct : float
        Attitude [deg] and engine speed [%].
    V_kts, nozzle_deg : sequence of float
        The map's breakpoints.

    Returns
    -------
    numpy.ndarray
        (len(V_kts), len(nozzle_deg)) stick [in].
    """
    from scipy.optimize import brentq
    lo, hi = control_travel(root_of(fdm))["stick_in"]
    out = np.empty((len(V_kts), len(nozzle_deg)))
    for i, V in enumerate(V_kts):
        for j, n in enumerate(nozzle_deg):
            s = FlightState.from_airspeed(V, float(alpha_of_V(V)), theta_deg=theta_deg, nozzle_deg=n,
                                          rpm_pct=rpm_pct, flaps=1.0, downwash_schedule=0)
            def M(x):
                return body_forces(fdm, replace(s, stick_in=x))[2]
            m_lo, m_hi = M(lo), M(hi)
            out[i, j] = brentq(M, lo, hi, xtol=1e-6) if m_lo * m_hi < 0 else (lo if abs(m_lo) < abs(m_hi) else hi)
    return out


def map_at(schedule: GainSchedule, V_kts: float, nozzle_deg: float) -> float:
    """The trim feedforward [in] at a point, interpolated as JSBSim's table does
    (bilinear, held at the edges).

    Parameters
    ----------
    schedule : GainSchedule
    V_kts, nozzle_deg : float
    """
    from scipy.interpolate import RegularGridInterpolator
    V = np.clip(V_kts, schedule.map_V_kts[0], schedule.map_V_kts[-1])
    n = np.clip(nozzle_deg, schedule.map_nozzle_deg[0], schedule.map_nozzle_deg[-1])
    f = RegularGridInterpolator((schedule.map_V_kts, schedule.map_nozzle_deg), np.array(schedule.map_stick_in))
    return float(f([[V, n]])[0])


def closed_loop_matrix(A: np.ndarray, b_stick: np.ndarray, Kq: float, Ktheta: float, Ku: float = 0.0,
                       Kw: float = 0.0) -> np.ndarray:
    """The state matrix with the SAS, ``A + b [K_u, K_w, K_q, K_theta]``.

    Parameters
    ----------
    A : numpy.ndarray
        (4, 4), states u, w, q, theta.
    b_stick : numpy.ndarray
        (4,) the stick column of B [per in].
    Kq, Ktheta : float
        Gains [in per rad/s, in per rad].
    Ku, Kw : float
        The speed feedback the trim feedforward makes [in per ft/s] (:func:`speed_feedback`).
    """
    return A + np.outer(b_stick, [Ku, Kw, Kq, Ktheta])


HOVER_KTS = 1.0
"""Below this airspeed [kt] the feedforward's speed feedback is not credited: about the
hover airspeed is |V|, a cone with no slope (the judgement is then the SAS's alone)."""


def speed_feedback(slope_in_per_kt: float, u0_fps: float, w0_fps: float) -> tuple:
    """(K_u, K_w) [in per ft/s]: the trim feedforward, scheduled with airspeed, is a speed
    feedback to the stick, d(trim)/dV (dV/du, dV/dw) = slope (u0/V, w0/V).

    Parameters
    ----------
    slope_in_per_kt : float
        d(feedforward)/dV at the point [in per kt] (the map's, or JSBSim's table's).
    u0_fps, w0_fps : float
        The reference airspeed's body components [ft/s]. Below :data:`HOVER_KTS`, (0, 0).
    """
    V = math.hypot(u0_fps, w0_fps)
    if V < HOVER_KTS * KTS_TO_FPS:
        return 0.0, 0.0
    k = slope_in_per_kt / KTS_TO_FPS
    return float(k * u0_fps / V), float(k * w0_fps / V)


def _map_slope(schedule_like, V_kts: float, nozzle_deg: float) -> float:
    h = 0.05  # kt: inside a cell, or across a breakpoint (then the two slopes' mean)
    lo = max(V_kts - h, 0.0)
    return (map_at(schedule_like, V_kts + h, nozzle_deg) - map_at(schedule_like, lo, nozzle_deg)) / (V_kts + h - lo)


def closed_loop_model(model, Kq: float, Ktheta: float, Ku: float = 0.0, Kw: float = 0.0):
    """The aircraft with the SAS as a python-control model: ``control.feedback`` of the
    stick channel through the static gain [0, 0, K_q, K_theta] (positive feedback: stick
    forward for a nose-up rate or attitude).

    Parameters
    ----------
    model : control.StateSpace
        :func:`pyanalysis.handling.statespace.model_at` (states u, w, q, theta; first
        input the stick).
    Kq, Ktheta : float
        Gains [in per rad/s, in per rad].
    Ku, Kw : float
        The feedforward's speed feedback [in per ft/s] (:func:`speed_feedback`).

    Returns
    -------
    control.StateSpace
        Input: the pilot's stick [in] on top of the SAS's; outputs the states.
    """
    import control

    K = control.ss([], [], [], [[Ku, Kw, Kq, Ktheta]])
    return control.feedback(model[:, 0], K, sign=1)


def meets_margins(roots, divergence: bool = True) -> bool:
    """Whether four roots meet :data:`MARGINS`.

    Parameters
    ----------
    roots : array_like
        [1/s].
    divergence : bool
        Check the real parts and the phugoid; False checks the short period only.
    """
    r = np.asarray(roots, dtype=complex)
    if divergence and np.max(r.real) > MARGINS["max_real_1_s"]:
        return False
    eq = equivalent_modes(r)
    sp, ph = eq["short period"], eq["phugoid"]
    lo, hi = MARGINS["zeta_sp"]
    if not (lo <= sp.zeta <= hi and sp.wn >= MARGINS["omega_nsp_rad_s"]):
        return False
    return bool(ph.zeta >= MARGINS["zeta_p"]) or not divergence


def design_point(models, Kq_ref: float, Ktheta_ref: float) -> tuple:
    """The smallest gains, relative to ``(Kq_ref, Ktheta_ref)``, that meet :data:`MARGINS`
    and :data:`ATTITUDE_STIFFNESS` on every one of ``models``.

    Parameters
    ----------
    models : sequence of (A, b_stick, Ku, Kw)
        (4, 4) open-loop state matrices with their (4,) stick columns and the feedforward's
        speed feedback there: the design point and its neighbours along the transition, so
        that the gains hold between points too.
    Kq_ref, Ktheta_ref : float
        The scale and the cap of each gain (the attitude hold's).

    Returns
    -------
    tuple
        (K_q, K_theta, closed-loop roots of the first model, met): the smallest gains, at
        most the attitude hold's (``Kq_ref``, ``Ktheta_ref``: no more stick authority), that
        meet every margin on every model (met ``"all"``); failing that, on the first model
        alone (``"point"``); failing that, of the gains that meet the short-period margins
        there, those that leave the slowest divergence (``"no divergence margin"``). None if
        not even that exists.
    """
    Kq, Kt = np.meshgrid(_GRID, _GRID, indexing="ij")
    Kq, Kt = Kq.ravel(), Kt.ravel()
    keep = (Kq <= Kq_ref * (1 + 1e-9)) & (Kt <= Ktheta_ref * (1 + 1e-9))  # no more authority than the hold's
    for _, b, _, _ in models:
        keep &= np.abs(b[2]) * Kt >= ATTITUDE_STIFFNESS
    Kq, Kt = Kq[keep], Kt[keep]
    eigs = []
    for A, b, Ku, Kw in models:
        K = np.stack([np.full_like(Kq, Ku), np.full_like(Kq, Kw), Kq, Kt], 1)
        eigs.append(np.linalg.eigvals(A[None] + b[None, :, None] * K[:, None, :]))
    order = np.argsort((Kq / Kq_ref) ** 2 + (Kt / Ktheta_ref) ** 2)
    for met, test in (("all", lambda i: all(meets_margins(e[i]) for e in eigs)),
                      ("point", lambda i: meets_margins(eigs[0][i]))):
        for i in order:
            if test(i):
                return float(Kq[i]), float(Kt[i]), eigs[0][i], met
    # No gains within the hold's authority meet every margin: of those that meet the
    # short period's, the ones that leave the slowest divergence.
    ok = [i for i in order if meets_margins(eigs[0][i], divergence=False)]
    if not ok:
        return None
    i = min(ok, key=lambda i: np.max(eigs[0][i].real))
    return float(Kq[i]), float(Kt[i]), eigs[0][i], "no divergence margin"


def design(transition, fdm, d) -> GainSchedule:
    """Design the schedule on a transition flown in JSBSim.

    Parameters
    ----------
    transition : pyanalysis.fdm.transition_flights.Transition
        The accelerating transition (flown with the attitude hold), its points linearized.
    fdm : jsbsim.FGFDMExec
        A loaded P.1127, for the attitude hold's gains and the trim map.
    d : AircraftData
        Its data.

    Returns
    -------
    GainSchedule

    Raises
    ------
    ValueError
        If at some point no gains meet the short-period margins.
    """
    Kq_ref = fdm["ap/kq-in_per_dps"] * 180.0 / math.pi
    Kt_ref = fdm["ap/kp-in_per_deg"] * 180.0 / math.pi
    points = sorted(transition.points, key=lambda p: p.V_kts)
    Va = np.array([p.V_kts for p in points])
    alpha = np.array([p.alpha_deg for p in points])
    stick = trim_map(fdm, lambda V: np.interp(V, Va, alpha))
    blank = GainSchedule((), (), (), (), (), MAP_V_KTS, MAP_NOZZLE_DEG, tuple(map(tuple, stick)))
    systems = [model_at(p) for p in points]
    models = []
    for p, m in zip(points, systems):
        slope = _map_slope(blank, p.V_kts, p.nozzle_deg)
        models.append((m.A, m.B[:, 0], *speed_feedback(slope, p.state.u_fps, p.state.w_fps)))
    rows = {}
    for i, p in enumerate(points):
        got = design_point([models[i]] + models[max(i - 1, 0):i] + models[i + 1:i + 2], Kq_ref, Kt_ref)
        if got is None:
            raise ModelError(f"no SAS gains meet the short-period margins at {p.V_kts:.0f} kt")
        Kq, Kt, eig, met = got
        # The chosen loop closed by python-control, as a user would: its poles are the grid's.
        cl = closed_loop_model(systems[i], Kq, Kt, *models[i][2:])
        if np.max(np.abs(np.sort_complex(cl.poles()) - np.sort_complex(eig))) > 1e-9 * max(1.0, np.max(np.abs(eig))):
            raise ModelError(f"the SAS design's closed loop at {p.V_kts:.0f} kt differs from python-control's "
                             "(an internal check of the design, not an input)")
        wn = equivalent_modes(eig)["short period"].wn
        rows.setdefault(round(p.V_kts, 1), (Kq, Kt, Kt * wn / INTEGRATOR_DECADE, met))
    V = sorted(rows)
    Kq, Kt, Ki, met = zip(*(rows[v] for v in V))
    return GainSchedule(tuple(V), *(tuple(float(x) for x in c) for c in (Kq, Kt, Ki)), met=tuple(met),
                        map_V_kts=MAP_V_KTS, map_nozzle_deg=MAP_NOZZLE_DEG, map_stick_in=tuple(map(tuple, stick)))


def gains_at(schedule: GainSchedule, V_kts: float) -> tuple:
    """(K_q, K_theta) at an airspeed, interpolated as JSBSim's tables do (linear, held
    at the ends).

    Parameters
    ----------
    schedule : GainSchedule
    V_kts : float
        True airspeed [kt].
    """
    return (float(np.interp(V_kts, schedule.V_kts, schedule.Kq_in_per_rad_sec)),
            float(np.interp(V_kts, schedule.V_kts, schedule.Ktheta_in_per_rad)))


def write_xml(schedule: GainSchedule, path: Path | str, root: Path | str | None = None) -> Path:
    """Write the SAS and attitude command, with ``schedule``, as a JSBSim system
    (:func:`pyanalysis.handling.sas_xml.pitch_sas_system`).

    Parameters
    ----------
    schedule : GainSchedule
    path : path
        The file (``systems/P1127-sas.xml`` of the JSBSim root).
    root : path, optional
        The JSBSim root the schedule was designed on (its stick travel bounds the
        integrator); default the package's model.

    Returns
    -------
    pathlib.Path
        ``path``.
    """
    text = pitch_sas_system(schedule, theta_per_stick_deg=THETA_PER_STICK_DEG,
                            stick_travel_in=control_travel(root)["stick_in"])
    return write_system(text, path)


def attitude_held_growth(points, below_kts: float = 15.0) -> dict:
    """The speed modes with the attitude held rigidly by the stick, the limit of infinite
    SAS gains: (alpha [deg], the largest real part [1/s] of A_uw - b_uw (M_u, M_w) / M_stick)
    at each point below ``below_kts`` (the stick that keeps q_dot = 0 at theta = q = 0).

    Parameters
    ----------
    points : sequence of SamplePoint
    below_kts : float
    """
    out = {}
    for p in points:
        if p.V_kts < below_kts:
            m = model_at(p)
            A, b = m.A, m.B[:, 0]
            out[round(p.V_kts, 1)] = (p.alpha_deg,
                                      float(np.linalg.eigvals(A[:2, :2] - np.outer(b[:2], A[2, :2]) / b[2]).real.max()))
    return out
