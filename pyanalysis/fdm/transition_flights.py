"""The P.1127's transitions flown and trimmed in the JSBSim FDM, with linearizations.

* :func:`fly_accelerating` runs ``scripts/accel_transition.xml`` (the thesis's
  accelerating transition: 95 % RPM, attitude hold 6 deg, nozzles retracting at
  3.5 deg/s from the hover) and samples the trajectory; at every 10 kt, at
  each Table I speed and at the end (the nozzles at 0 deg) it linearizes the FDM
  about the instantaneous state,
  quasi-steadily as the thesis does (q and alphadot taken as zero: "the forces
  and moments are assumed to be those that would be on the vehicle in
  unaccelerated flight at the same point", Appendix B).
* :func:`fly_steady` trims the FDM in level flight at alpha 6 deg for V = 0, 10,
  20 ... ft/s (the nonaccelerating transition of Appendix C) for RPM, nozzle
  angle and stick, until the nozzles reach 0 deg, and linearizes each point.

The FDM's own sources only: JSBSim's linearization (and, on request, its
FGLinearization), the lateral one, the roots about the CG
(:mod:`pyanalysis.stability`). Other sources at the same states (the thesis's
closed form) are the caller's to ask for, through ``sources``: the comparison
layer above both pipelines does (:mod:`pyanalysis.comparison`).
"""

from __future__ import annotations

import functools
import os
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ..errors import InputError, ModelError, TrimError
from ..model import (AircraftData, FlightState, aircraft_data, apply_state, throttle_norm, hover_nozzle_deg, jsbsim_root, load_fdm, neutral_stick_in,
                     nozzle_range_deg, root_of, script_path)
from ..model.datasets import script_with_dataset
from ..model.state import check_mass_properties, jsbsim_load
from ..stability import roots
from ..units import KTS_TO_FPS
from .lateral_linearize import lateral_control_matrix, lateral_derivatives, lateral_modes
from .fglinearization import CrossCheck, jsbsim_longitudinal_A
from .linearize import control_derivatives, linearize_at
from .trim import state_at, trim

if TYPE_CHECKING:  # pandas is imported where the timeseries is first made into a table
    import pandas as pd

__all__ = ["SamplePoint", "Transition", "fly_accelerating", "fly_steady", "fly_states", "fly_script", "linearize_point",
           "TIMESERIES", "TIMESERIES_UNITS", "DV_RANGE_FPS", "MAXIMUM_RATE_DPS", "DEPARTURE_ATTITUDE_DEG",
           "DEPARTURE_HEIGHT_FT", "PITCH_CONTROLS", "TransitionInputError", "check_transition", "minimum_rate_dps",
           "script_end_s"]

TIMESERIES = {
    "t_s": "simulation/sim-time-sec", "V_kts": "velocities/vtrue-kts", "alpha_deg": "aero/alpha-deg",
    "gamma_deg": "flight-path/gamma-deg", "theta_deg": "attitude/theta-deg", "nozzle_deg": "fcs/nozzle-pos-deg",
    "rpm_pct": "propulsion/pegasus/rpm-pct", "stick_in": "fcs/stick-pos-in",
    "tail_incidence_deg": "fcs/tail-incidence-deg", "rcs_moment_lbft": "rcs/moment-lbft",
    "thrust_cold_lbf": "propulsion/pegasus/thrust-cold-lbf", "thrust_hot_lbf": "propulsion/pegasus/thrust-hot-lbf",
    "h_ft": "position/h-sl-ft", "q_deg_sec": "velocities/q-rad_sec", "airfoils_flying": "aero/airfoils-flying",
}
"""timeseries.csv columns and the JSBSim properties behind them (q in rad/s, converted)."""
TIMESERIES_UNITS = {
    "t_s": "s", "V_kts": "kt", "alpha_deg": "deg", "gamma_deg": "deg", "theta_deg": "deg", "nozzle_deg": "deg",
    "rpm_pct": "% of maximum engine speed", "stick_in": "in, positive forward", "tail_incidence_deg": "deg",
    "rcs_moment_lbft": "ft lbf, nose up", "thrust_cold_lbf": "lbf", "thrust_hot_lbf": "lbf", "h_ft": "ft",
    "q_deg_sec": "deg/s",
    "airfoils_flying": "1: alpha in the airfoils' linear lift range | 0: stalled, no wing or tail lift (App. B)",
}
"""Units of the timeseries.csv columns, for the CSV header."""


@dataclass
class SamplePoint:
    """A linearization point: the state and the derivatives and roots of each source.

    Attributes
    ----------
    point_id : int
        Index of the point along its transition (joins the rows of every source).
    target_kts : float
        The speed [kt] the point was taken at (a multiple of the sampling step, or
        a Table I speed); the state's own airspeed is within one time step of it.
    state : FlightState
    derivs : dict
        (source, axes) -> Derivatives; sources ``jsbsim`` and ``closed_form``,
        axes ``body_cg`` and ``body_ac``.
    roots : dict
        source -> complex roots about the CG [1/s].
    fglin : ndarray or None
        JSBSim FGLinearization's eigenvalues [1/s], if taken.
    controls : dict
        source -> :class:`~pyanalysis.derivatives.ControlDerivatives` (body axes, CG):
        the B matrix of each source.
    lateral : dict
        source -> (LateralDerivatives, [(root, mode name), ...]): the lateral-directional
        linearization (:mod:`pyanalysis.fdm.lateral_linearize`), body axes about the CG.
    lateral_controls : dict
        source -> (4, 2) lateral B matrix (:func:`pyanalysis.fdm.lateral_linearize.lateral_control_matrix`).
    gravity_fps2 : float
        JSBSim's gravity at the point [ft/s^2], which the lateral roots are found with.
    """

    point_id: int
    target_kts: float
    state: FlightState
    derivs: dict
    roots: dict
    fglin: np.ndarray | None = None
    controls: dict = field(default_factory=dict)
    lateral: dict = field(default_factory=dict)
    lateral_controls: dict = field(default_factory=dict)
    gravity_fps2: float = float("nan")

    @property
    def V_kts(self) -> float:
        """True airspeed [kt]."""
        return self.state.V_fps / KTS_TO_FPS

    @property
    def alpha_deg(self) -> float:
        """Angle of attack [deg]."""
        return float(np.degrees(self.state.alpha_rad))

    @property
    def theta_deg(self) -> float:
        """Pitch attitude [deg]."""
        return self.state.theta_deg

    @property
    def nozzle_deg(self) -> float:
        """Nozzle angle [deg]."""
        return self.state.nozzle_deg

    def root_sets(self) -> dict:
        """source -> roots, with ``fglinearization`` where it was taken."""
        sets = dict(self.roots)
        if self.fglin is not None:
            sets["fglinearization"] = self.fglin
        return sets


@dataclass
class Transition:
    """A transition flown or trimmed in JSBSim.

    Attributes
    ----------
    name : str
        ``accelerating`` or ``nonaccelerating``.
    samples : list of dict
        The flight's samples, one dict a time step, keyed by the columns of
        :data:`TIMESERIES` (units :data:`TIMESERIES_UNITS`): plain values, so a transition
        flown in a worker process comes back without pandas.
    timeseries : pandas.DataFrame
        ``samples`` as a table, made on first use (pandas is imported then).
    points : list of SamplePoint
    cross_check : CrossCheck or None
        The FGLinearization cross-check running in the background, if asked for;
        ``cross_check.attach(points)`` collects it.
    dataset : str
        The data set flown (``independent`` or ``reconstructed``).
    pitch_control : str
        ``hold`` (the attitude hold) or ``sas``; ``trim`` for the trimmed transition.
    theta_ref_deg : float or None
        The attitude held [deg] by a flown transition; None for the trimmed one.
    root : Path or None
        The JSBSim root flown: the package's model, or a user's edited copy (``--root``).
    """

    name: str
    samples: list = field(default_factory=list)
    points: list = field(default_factory=list)
    cross_check: "CrossCheck | None" = None
    dataset: str = "independent"
    pitch_control: str = "trim"
    theta_ref_deg: float | None = None
    root: Path | None = None

    @functools.cached_property
    def timeseries(self) -> "pd.DataFrame":
        """``samples`` as a :class:`pandas.DataFrame` (columns :data:`TIMESERIES`)."""
        import pandas as pd
        return pd.DataFrame(self.samples)


def _snapshot(fdm) -> dict:
    row = {k: fdm[p] for k, p in TIMESERIES.items()}
    row["q_deg_sec"] = np.degrees(row["q_deg_sec"])
    return row


def _state_of(fdm) -> FlightState:
    """The FDM's current state as a FlightState with the controls frozen (q = 0: quasi-steady)."""
    return FlightState(u_fps=fdm["velocities/u-aero-fps"], w_fps=fdm["velocities/w-aero-fps"],
                       theta_deg=fdm["attitude/theta-deg"], q_rad_sec=0.0, h_ft=fdm["position/h-sl-ft"],
                       nozzle_deg=float(np.clip(fdm["fcs/nozzle-pos-deg"], *nozzle_range_deg(root_of(fdm)))),
                       stick_in=fdm["fcs/stick-pos-in"], rpm_pct=fdm["fcs/rpm-cmd-pct"],
                       flaps=fdm["fcs/flap-cmd-norm"], downwash_schedule=int(round(fdm["aero/downwash-schedule"])))


def linearize_point(fdm, d: AircraftData, state: FlightState, point_id: int, target_kts: float,
                    fglin: bool, sources: dict | None = None) -> SamplePoint:
    """Linearize the FDM at a state, and evaluate the closed form there: one :class:`SamplePoint`.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded P.1127; left at the state.
    d : AircraftData
        Its data.
    state : FlightState
        The point.
    point_id : int
        Its index along the transition.
    target_kts : float
        The speed it was taken at [kt].
    fglin : bool
        Whether JSBSim's FGLinearization is to be taken there (by the caller's cross-check).
    sources : dict, optional
        Other sources to evaluate at the state: name -> callable ``(state, d, rho, refs)``
        returning ``({axes: Derivatives}, ControlDerivatives)``, ``refs`` the moment references
        ``{axes: (x_in, z_in)}`` (:mod:`pyanalysis.comparison` passes the thesis's closed form).

    Returns
    -------
    SamplePoint
    """
    apply_state(fdm, state)
    rho = fdm["atmosphere/rho-slugs_ft3"]
    theta0 = np.radians(state.theta_deg)
    refs = {"body_cg": (d.x_cg_in, d.z_cg_in), "body_ac": (d.x_ac_in, d.z_ac_in)}
    derivs = {("jsbsim", axes): dv for axes, dv in linearize_at(fdm, state, d, refs).items()}
    controls = {"jsbsim": control_derivatives(fdm, state, d)}
    for name, source in (sources or {}).items():
        dv, cd = source(state, d, rho, refs)
        derivs.update({(name, axes): v for axes, v in dv.items()})
        controls[name] = cd
    rts = {source: roots(derivs[(source, "body_cg")], state.u_fps, state.w_fps, theta0)
           for source in ("jsbsim", *(sources or {}))}
    # Lateral-directional, additive: its steps leave the longitudinal state untouched, and
    # the FDM is left at the point.
    lat_d = lateral_derivatives(fdm, state)
    g_point = fdm["accelerations/gravity-ft_sec2"]
    lateral = {"jsbsim": (lat_d, lateral_modes(lat_d, state, g_point))}
    eig = None
    if fglin:
        A, _ = jsbsim_longitudinal_A(fdm, state, downwash_lag=True)
        eig = np.sort_complex(np.linalg.eigvals(A))
        apply_state(fdm, state)
    return SamplePoint(point_id=point_id, target_kts=target_kts, state=state, derivs=derivs, roots=rts, fglin=eig,
                       controls=controls, lateral=lateral,
                       lateral_controls={"jsbsim": lateral_control_matrix(fdm, state)}, gravity_fps2=g_point)


@functools.lru_cache(maxsize=None)
def script_end_s() -> float:
    """End time [s] of ``scripts/accel_transition.xml``'s run: the longest transition it
    flies (it stops earlier, when the nozzles reach 0 deg). The script is the package's,
    whatever root flies it (:func:`pyanalysis.model.script_path`).
    """
    return float(ET.parse(script_path("accel_transition.xml")).getroot().find("run").get("end"))


MAXIMUM_RATE_DPS = 90.0
"""The fastest nozzle rate [deg/s] accepted: the model's nozzle drive, its actuator's
default rate ``fcs/nozzle-rate-dps`` (an estimate, docs/data-provenance.md; a test checks
the two agree): faster, the script would command a rate the actuator does not have."""

def minimum_rate_dps(theta_deg: float = 6.0, nozzle0_deg: float | None = None,
                     root: Path | str | None = None) -> float:
    """The slowest nozzle rate [deg/s] the script completes within its end time.

    Parameters
    ----------
    theta_deg : float
        Attitude [deg] (sets the hover angle).
    nozzle0_deg : float, optional
        Start angle [deg]; default the hover angle.
    root : path, optional
        The JSBSim root (its engine offset sets the hover angle); default the package's model.
    """
    start = hover_nozzle_deg(theta_deg, root=root) if nozzle0_deg is None else nozzle0_deg
    return start / script_end_s()


class TransitionInputError(InputError):
    """A nozzle rate or start angle the accelerating transition cannot be flown at;
    :attr:`argument` names which (``"rate_dps"`` or ``"nozzle0_deg"``), for a tool's option."""

    def __init__(self, message: str, argument: str):
        super().__init__(message)
        self.argument = argument


def check_transition(rate_dps: float, nozzle0_deg: float | None = None, theta_deg: float = 6.0,
                     root: Path | str | None = None) -> None:
    """The one check of the accelerating transition's nozzle rate and start angle (issue 28:
    the tool and :func:`fly_accelerating` checked them in two places with two messages).

    Parameters
    ----------
    rate_dps : float
        Nozzle retraction rate [deg/s]: positive, at most :data:`MAXIMUM_RATE_DPS`, at least
        :func:`minimum_rate_dps` (the script's end time bounds the flight).
    nozzle0_deg : float, optional
        Start angle [deg], within the actuator's travel and more than one frame's retraction
        above its aft stop; default the hover angle.
    theta_deg : float
        The attitude held [deg] (sets the hover angle).
    root : path, optional
        The JSBSim root (its travel and engine offset); default the package's model.

    Raises
    ------
    TransitionInputError
        Naming the value, the limit and the argument.
    """
    if not rate_dps > 0:
        raise TransitionInputError(f"{rate_dps:g} deg/s: the nozzle rate must be positive", "rate_dps")
    if rate_dps > MAXIMUM_RATE_DPS:
        raise TransitionInputError(f"{rate_dps:g} deg/s is above {MAXIMUM_RATE_DPS:g} deg/s, the nozzle drive's rate",
                                   "rate_dps")
    lo, hi = nozzle_range_deg(root)
    if nozzle0_deg is not None and not lo <= nozzle0_deg <= hi:
        raise TransitionInputError(f"{nozzle0_deg:g} deg is outside the actuator's {lo:g} to {hi:g} deg", "nozzle0_deg")
    start = hover_nozzle_deg(theta_deg, root=root) if nozzle0_deg is None else nozzle0_deg
    frame_deg = rate_dps / 120.0  # what the nozzles retract in one of JSBSim's frames
    if start - lo < frame_deg:
        raise TransitionInputError(f"{start:g} deg: the nozzles are already aft (less than one frame's "
                                   f"{frame_deg:.3g} deg to retract at {rate_dps:g} deg/s)", "nozzle0_deg")
    slowest = minimum_rate_dps(theta_deg, nozzle0_deg, root)
    if rate_dps < slowest:
        raise TransitionInputError(f"{rate_dps:g} deg/s is too slow: from {start:g} deg the script (end time "
                                   f"{script_end_s():g} s) needs at least {slowest:.3g} deg/s", "rate_dps")


def fly_script(rate_dps: float = 3.5, rpm_pct: float = 95.0, theta_deg: float = 6.0,
               nozzle0_deg: float | None = None, every_kts: float = 10.0, also_at_kts=(), progress=None,
               root: Path | str | None = None, dataset: str = "independent", pitch_control: str = "hold",
               out_dir: Path | None = None, properties: dict | None = None) -> tuple[list, list]:
    """Fly ``scripts/accel_transition.xml`` in a fresh JSBSim: the one flight of the
    accelerating transition, for every caller (:func:`fly_accelerating`, the studies).

    Loads the script (with ``dataset``'s aircraft), sets its ``transition/*`` parameters
    and ``properties``, puts the nozzles at the start angle at the initial condition (where
    the actuator has no rate limit) and flies it to its end (:func:`fly_states`). The
    arguments are not checked here: :func:`fly_accelerating` checks them.

    Parameters
    ----------
    rate_dps, rpm_pct, theta_deg, nozzle0_deg, every_kts, also_at_kts, progress, root, dataset, pitch_control, out_dir
        As :func:`fly_accelerating`.
    properties : dict, optional
        JSBSim property -> value, set on the loaded model before the initial condition runs
        (a study's stations and inputs, :func:`pyanalysis.studies.inputs.jsbsim_properties`).

    Returns
    -------
    rows, states : list
        As :func:`fly_states`.
    """
    import jsbsim

    root = jsbsim_root() if root is None else Path(root)
    start = hover_nozzle_deg(theta_deg, root=root) if nozzle0_deg is None else nozzle0_deg
    os.environ.setdefault("JSBSIM_DEBUG", "0")
    fdm = jsbsim.FGFDMExec(str(root))
    fdm.set_debug_level(0)
    # JSBSim opens the script's output file when it loads the script: point it
    # into out_dir, or into a scratch folder, never the working tree.
    with tempfile.TemporaryDirectory(prefix="p1127-script-") as scratch:
        target = Path(scratch if out_dir is None else out_dir)
        target.mkdir(parents=True, exist_ok=True)
        fdm.set_output_path(str(target.resolve()))
        # The package's script whatever the root: JSBSim takes its aircraft (and the
        # aircraft's hover500 initialization) from the root's aircraft/, so a user's root
        # needs no scripts/ of its own.
        script = script_path("accel_transition.xml")
        if dataset != "independent":  # the same script with this data set's aircraft
            text = script_with_dataset(script.read_text(), dataset)
            script = Path(scratch) / f"accel_transition_{dataset}.xml"
            script.write_text(text)
        jsbsim_load(fdm.load_script, str(script), what=f"the script {script.name} with the aircraft of {root}")
        if out_dir is None:
            fdm.disable_output()
        for name, value in (properties or {}).items():
            fdm[name] = value
        fdm["transition/nozzle-rate-dps"] = rate_dps
        fdm["transition/rpm-pct"] = rpm_pct
        fdm["transition/theta-ref-deg"] = theta_deg
        fdm["transition/nozzle-start-deg"] = -1.0 if nozzle0_deg is None else nozzle0_deg
        fdm["transition/pitch-control"] = PITCH_CONTROLS[pitch_control]
        # The script's start event commands the start angle only once it runs; put the
        # nozzles there at the initial condition, where the actuator has no rate limit.
        fdm["fcs/nozzle-cmd-deg"] = start
        # The start event fires in the first frame, after run_ic has computed the accelerations
        # that frame integrates: its controls are set here as well (the script's <run> sets them
        # for its default parameters), so that the flight and its t = 0 row start with them, not
        # with stick 0 and the RCS at -7000 ft lbf (issue 27, item 8).
        fdm["fcs/throttle-cmd-norm"] = throttle_norm(rpm_pct)
        fdm["ap/theta-ref-deg"] = theta_deg
        hold = pitch_control == "hold"
        fdm["fcs/stick-cmd-in"] = fdm["transition/stick-start-in"] if hold else 0.0
        fdm["ap/attitude-hold-engage"] = float(hold)
        fdm["sas/engage"] = float(not hold)
        fdm.run_ic()
        check_mass_properties(fdm, f"the aircraft of {root}")
        rows, states = fly_states(fdm, every_kts, progress, theta_deg,
                                  "the attitude hold" if pitch_control == "hold" else "the SAS", also_at_kts)
        fdm = None  # closes JSBSim's output file before the scratch folder goes
    return rows, states


def fly_accelerating(out_dir: Path | None = None, rate_dps: float = 3.5, rpm_pct: float = 95.0,
                     theta_deg: float = 6.0, nozzle0_deg: float | None = None, every_kts: float = 10.0,
                     fglin_above_kts: float | None = None, fglin_background: bool = False,
                     progress=None, root: Path | str | None = None,
                     dataset: str = "independent", pitch_control: str = "hold",
                     fglin_every_kts: float | None = None, also_at_kts=(), sources: dict | None = None) -> Transition:
    """Fly the accelerating transition in JSBSim (``scripts/accel_transition.xml``).

    Parameters
    ----------
    out_dir : path, optional
        Where JSBSim's own CSV output of the script goes (default: not written).
    rate_dps : float
        Nozzle retraction rate [deg/s], at least :func:`minimum_rate_dps`.
    rpm_pct : float
        Engine speed [% of maximum].
    theta_deg : float
        Held attitude [deg].
    nozzle0_deg : float, optional
        Starting nozzle angle [deg]; default the hover angle (thrust vertical).
    every_kts : float
        Linearize at every multiple of this speed [kt] (and at ``also_at_kts``)
        that the transition reaches.
    fglin_above_kts : float or None
        Take JSBSim's FGLinearization as a cross-check above this speed [kt] (the CLI's
        ``--cross-check`` takes 30); None, the default, leaves it out (as the CLI does by
        default: it costs some 10 times the flight, issue 27).
    fglin_background : bool
        Start the cross-check in the background (:class:`CrossCheck`) as soon as the
        flight is flown, and return it pending as ``Transition.cross_check``.
    fglin_every_kts : float, optional
        Take the cross-check only at the points whose speed is a multiple of this [kt] or
        one of ``also_at_kts``; default every point above ``fglin_above_kts``.
    also_at_kts : sequence of float
        Further speeds [kt] to linearize at (the comparison layer passes Table I's).
    sources : dict, optional
        Other sources at each point (:func:`linearize_point`).
    progress : callable, optional
        Called with a line of progress text (e.g. :class:`pyanalysis.cli.progress.Progress`).
    root : path, optional
        JSBSim root holding ``aircraft/``, ``engine/``, ``systems/``; default the model
        shipped in the package. The script is the package's (:func:`pyanalysis.model.script_path`),
        flown with the root's aircraft.
    dataset : {"independent", "reconstructed", "reconstructed-fortran"}
        The data set flown (:func:`pyanalysis.model.load_fdm`): the script is flown with
        that data set's aircraft.
    pitch_control : {"hold", "sas"}
        Who holds the attitude: the attitude hold (the thesis's pilot), or the SAS with
        its attitude command (``systems/P1127-sas.xml``, :mod:`pyanalysis.handling.sas`).

    Returns
    -------
    Transition

    Raises
    ------
    ModelError
        For a rate that is not positive or too slow to finish within the script's
        end time, or a start angle outside the nozzle travel.
    """
    root = jsbsim_root() if root is None else Path(root)
    if pitch_control not in PITCH_CONTROLS:
        raise InputError(f"pitch control must be one of {', '.join(PITCH_CONTROLS)}, got {pitch_control!r}")
    check_transition(rate_dps, nozzle0_deg, theta_deg, root)
    rows, states = fly_script(rate_dps=rate_dps, rpm_pct=rpm_pct, theta_deg=theta_deg, nozzle0_deg=nozzle0_deg,
                              every_kts=every_kts, also_at_kts=also_at_kts, progress=progress, root=root,
                              dataset=dataset, pitch_control=pitch_control, out_dir=out_dir)

    def checked(state, target_kts):
        if fglin_above_kts is None or not state.V_fps / KTS_TO_FPS > fglin_above_kts:
            return False
        return fglin_every_kts is None or target_kts in tuple(also_at_kts) or \
            abs(target_kts / fglin_every_kts - round(target_kts / fglin_every_kts)) < 1e-9

    # JSBSim's own linearizer, 25 times the cost of the rest, starts first.
    cross_check = CrossCheck({i: s for i, (t, s) in enumerate(states) if checked(s, t)}, root, dataset=dataset) \
        if fglin_background else None
    lin = load_fdm(root, dataset=dataset)
    d = aircraft_data(lin)
    tr = Transition("accelerating", rows, cross_check=cross_check, dataset=dataset,
                    pitch_control=pitch_control, theta_ref_deg=theta_deg, root=root_of(lin))
    for i, (target_kts, state) in enumerate(states):
        if progress:
            progress(f"linearizing {i + 1}/{len(states)} at {target_kts:.0f} kt")
        tr.points.append(linearize_point(lin, d, state, i, target_kts,
                                         fglin=checked(state, target_kts) and not fglin_background, sources=sources))
    return tr


PITCH_CONTROLS = {"hold": 0, "sas": 1}
"""Pitch control of the flown transition -> scripts/accel_transition.xml's transition/pitch-control."""

DEPARTURE_ATTITUDE_DEG = 20.0
"""How far [deg] the attitude may leave the held one before the flight counts as a
departure: the hold keeps the P.1127 within about 1 deg on the thesis's transition;
20 deg off, it has lost control and the transition is no longer the thesis's."""

DEPARTURE_HEIGHT_FT = 50.0
"""The height [ft above sea level, the ground here] below which the transition has
flown into the ground (it starts in the hover at 500 ft)."""


def _departed(fdm, theta_ref_deg: float, controller: str = "the attitude hold") -> str | None:
    """Why the flight has left the transition, or None."""
    theta, h = fdm["attitude/theta-deg"], fdm["position/h-sl-ft"]
    if not (np.isfinite(theta) and np.isfinite(h) and np.isfinite(fdm["velocities/vtrue-kts"])):
        return "the state is no longer finite"
    if abs(theta - theta_ref_deg) > DEPARTURE_ATTITUDE_DEG:
        return (f"{controller} lost control: attitude {theta:.0f} deg, {DEPARTURE_ATTITUDE_DEG:g} deg or more "
                f"from the held {theta_ref_deg:g} deg")
    if h < DEPARTURE_HEIGHT_FT:
        return f"the aircraft came down to {h:.0f} ft (from the hover at 500 ft)"
    return None


def _flown(fdm, theta_ref_deg: float) -> str:
    """What was flown and what flies, for a departure's message (issue 27, item 9: it read "a
    slower nozzle rate or a lower start angle than this model can fly", the wrong way for a start
    at 30 deg, which departs for starting too low)."""
    hover = hover_nozzle_deg(theta_ref_deg, root=root_of(fdm))
    start = fdm["transition/nozzle-start-deg"]
    start = hover if start < 0.0 else start
    flown = f"flown from a start angle of {start:.3g} deg at {fdm['transition/nozzle-rate-dps']:.3g} deg/s"
    if start < hover - 1.0:
        # From the hover angle the shipped model completes the transition at every rate from
        # 0.3 deg/s (the lateral hold holds the drift): its departures start below it, too little lift.
        return f"{flown}; start nearer the hover angle, {hover:.3g} deg"
    return f"{flown}, the hover angle: this model does not fly it"


def fly_states(fdm, every_kts: float, progress, theta_ref_deg: float = 6.0,
               controller: str = "the attitude hold", also_at_kts=()) -> tuple[list, list]:
    """Run the loaded accelerating-transition script to its end.

    The one flight loop: :func:`fly_accelerating` and the studies
    (:mod:`pyanalysis.studies.runner`) fly through it.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        With the script loaded and its initial condition run.
    every_kts : float
        Speed step of the sampled states [kt].
    progress : callable or None
        Called with a line of progress text (e.g. :class:`pyanalysis.cli.progress.Progress`).
    theta_ref_deg : float
        The attitude held [deg], for the departure check.
    controller : str
        What holds it, for the departure message.
    also_at_kts : sequence of float
        Further speeds [kt] to sample at.

    Returns
    -------
    rows : list
        The time series, every 0.1 s (:data:`TIMESERIES` columns).
    states : list of (float, FlightState)
        The target speed [kt] and the state at each target reached.

    Raises
    ------
    pyanalysis.errors.ModelError
        If the flight departs (:func:`_departed`) or the script ends first.
    """
    targets = sorted(set(np.arange(0.0, 1000.0, every_kts)) | set(also_at_kts))
    rows, states, n = [], [], 0
    steps_per_sample = max(1, int(round(0.1 / fdm.get_delta_t())))
    while True:
        why = _departed(fdm, theta_ref_deg, controller)
        if why:
            raise ModelError(f"the accelerating transition departed at t = {fdm['simulation/sim-time-sec']:.1f} s, "
                             f"V = {fdm['velocities/vtrue-kts']:.0f} kt: {why} ({_flown(fdm, theta_ref_deg)})")
        if n % steps_per_sample == 0:
            rows.append(_snapshot(fdm))
        V = fdm["velocities/vtrue-kts"]
        while targets and V >= targets[0] - 1e-9:
            states.append((targets.pop(0), _state_of(fdm)))
        if fdm["fcs/nozzle-pos-deg"] <= 0.0 and fdm["simulation/sim-time-sec"] > 0:
            if n % steps_per_sample:
                rows.append(_snapshot(fdm))
            # The end of the transition, the nozzles aft: wing-borne flight, where the
            # conventional criteria apply (pyanalysis.handling.criteria: V_con).
            states.append((float(V), _state_of(fdm)))
            return rows, states
        if not fdm.run():
            raise ModelError("the accelerating-transition script ended before the nozzles reached 0 deg")
        n += 1
        if progress and n % 120 == 0:
            progress(f"flying, t = {fdm['simulation/sim-time-sec']:.0f} s, V = {V:.0f} kt")


DV_RANGE_FPS = (1.0, 50.0)
"""Speed steps [ft/s] :func:`fly_steady` accepts: at least 1 ft/s (at most
V_max / 1 = 600 trims), at most 50 ft/s (about ten points over the transition)."""


def fly_steady(dV_fps: float = 10.0, alpha_deg: float = 6.0, h_ft: float = 500.0, fglin_above_kts: float = 30.0,
               progress=None, root: Path | str | None = None,
               V_max_fps: float = 600.0, dataset: str = "independent", sources: dict | None = None) -> Transition:
    """The nonaccelerating transition trimmed in JSBSim (thesis App. C).

    Level flight at ``alpha_deg``, V = 0, dV, 2 dV ... ft/s, trimmed for RPM, nozzle
    angle and stick, until the nozzles reach 0 deg (the first speed whose trim needs
    them below 0), each point linearized.

    Parameters
    ----------
    dV_fps : float
        Speed step [ft/s], within :data:`DV_RANGE_FPS` (thesis 10).
    alpha_deg : float
        Angle of attack and attitude [deg] (thesis 6).
    h_ft : float
        Altitude [ft].
    fglin_above_kts : float
        Take JSBSim's FGLinearization as a cross-check above this speed [kt].
    progress : callable, optional
    root : path, optional
        JSBSim root; default the model shipped in the package.
    V_max_fps : float
        Give up above this speed [ft/s] if the nozzles have not reached 0 deg.
    dataset : {"independent", "reconstructed", "reconstructed-fortran"}
        The data set (:func:`pyanalysis.model.load_fdm`).
    sources : dict, optional
        Other sources at each point (:func:`linearize_point`).

    Returns
    -------
    Transition

    Raises
    ------
    ModelError
        For a step outside :data:`DV_RANGE_FPS`; TrimError if a trim fails.
    """
    lo, hi = DV_RANGE_FPS
    if not lo <= dV_fps <= hi:
        raise InputError(f"speed step must be within {lo:g} to {hi:g} ft/s, got {dV_fps:g} ft/s")
    fdm = load_fdm(root, dataset=dataset)
    d = aircraft_data(fdm)
    tr = Transition("nonaccelerating", dataset=dataset, root=root_of(fdm))
    guess = dict(rpm_pct=90.0, nozzle_deg=hover_nozzle_deg(alpha_deg, root=root), stick_in=neutral_stick_in(root))
    rows, nozzles, speeds = [], [], []

    def add(t):
        s = t.state
        apply_state(fdm, s)
        row = _snapshot(fdm)
        row["t_s"] = np.nan
        row["trim_residual_max"] = float(np.max(np.abs(t.residuals)))
        rows.append(row)
        tr.points.append(linearize_point(fdm, d, s, len(tr.points), s.V_fps / KTS_TO_FPS,
                                         fglin=s.V_fps / KTS_TO_FPS > fglin_above_kts, sources=sources))

    def trim_at(V, guess):
        try:
            t = trim(fdm, state_at(V, 0.0, alpha_deg, h_ft=h_ft, flaps=1.0, downwash_schedule=1, **guess))
        except TrimError:
            return None
        return t if t.controls["nozzle_deg"] > 1e-6 else None

    for V in np.arange(0.0, V_max_fps + dV_fps / 2, dV_fps):
        # Wing-borne once the nozzle angle the trend asks for is below 0 deg: past
        # that speed no trim at this alpha exists (the lift alone exceeds the weight).
        if len(nozzles) >= 2 and 2 * nozzles[-1] - nozzles[-2] <= 0.0:
            break
        if progress:
            progress(f"trimming at {V:.0f} ft/s")
        state = state_at(V, 0.0, alpha_deg, h_ft=h_ft, flaps=1.0, downwash_schedule=1, **guess)
        try:
            t = trim(fdm, state)
        except TrimError as e:
            # The nozzles would have to go below 0 deg, or (with a coarse step) no trim at
            # this alpha exists so far past the end: either way the end lies before V,
            # and the secant steps below find it from the last two trims.
            if e.limits_hit.get("nozzle_deg") == "min" or len(nozzles) >= 2:
                break
            raise
        if t.controls["nozzle_deg"] <= 1e-6:
            break
        guess = t.controls
        nozzles.append(t.controls["nozzle_deg"])
        speeds.append(V)
        add(t)
    else:
        raise ModelError(f"the nozzles did not reach 0 deg by {V_max_fps:g} ft/s")
    # The end of the transition: the speed at which the trimmed nozzle angle reaches
    # 0 deg, by secant steps on the speed (a trim past it does not exist).
    if len(nozzles) >= 2:
        (V0, n0), (V1, n1) = (speeds[-2], nozzles[-2]), (speeds[-1], nozzles[-1])
        last = None
        for _ in range(20):
            if n1 < 0.05:
                break
            Vt = V1 + 0.999 * n1 * (V1 - V0) / (n0 - n1)
            t = trim_at(Vt, guess)
            while t is None and Vt - V1 > 1e-3:
                Vt = 0.5 * (V1 + Vt)
                t = trim_at(Vt, guess)
            if t is None:
                break
            guess = t.controls
            (V0, n0), (V1, n1) = (V1, n1), (Vt, t.controls["nozzle_deg"])
            last = t
        if last is not None:
            add(last)
    tr.samples = rows
    end = tr.timeseries.nozzle_deg.iloc[-1]
    if end > 0.05:
        raise ModelError(f"the nonaccelerating transition stopped at {tr.timeseries.V_kts.iloc[-1]:.1f} kt with the "
                         f"nozzles at {end:.2f} deg: no trim found closer to the end (try a smaller --dv)")
    return tr
