"""A flight state of the P.1127, and putting the JSBSim FDM at it.

Conventions: body axes x forward, z down; angles in names say their unit
(``_deg``, ``_rad``); speeds in ft/s unless named ``_kts``.
"""

from __future__ import annotations

import ctypes
import os
import re
import sys
import tempfile
import threading
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import InputError, ModelFileError
from ..units import KTS_TO_FPS
from .datasets import aircraft_name
from .files import jsbsim_root, nozzle_range_deg, root_of

__all__ = ["FlightState", "load_fdm", "apply_state", "throttle_norm"]


def throttle_norm(rpm_pct: float) -> float:
    """The standard throttle ``fcs/throttle-cmd-norm`` that commands an engine speed.

    The FCS maps the lever linearly over the Sec. III thrust law's range,
    ``fcs/rpm-cmd-pct = 50 + 50 fcs/throttle-cmd-norm`` (``systems/P1127-fcs.xml``).

    Parameters
    ----------
    rpm_pct : float
        Engine speed [% of maximum], 50 to 100.

    Examples
    --------
    The transition's 95 % RPM is nine tenths of the lever:

    >>> throttle_norm(95.0)
    0.9
    """
    return (rpm_pct - 50.0) / 50.0


@dataclass
class FlightState:
    """A flight state and the pilot's controls.

    The longitudinal state (u, w, q, theta) is the thesis's; the lateral one (v, p,
    r, phi) defaults to 0, the plane of symmetry, so that a longitudinal state is
    what it always was.

    Parameters
    ----------
    u_fps, w_fps : float
        Body-axis airspeed components [ft/s] (no wind: ground speed too).
    theta_deg : float
        Pitch attitude theta_0 [deg].
    q_rad_sec : float
        Pitch rate [rad/s].
    h_ft : float
        Altitude above sea level [ft].
    nozzle_deg : float
        Nozzle angle delta_j [deg], 0 (aft) to the actuator's limit (NOZZLE_RANGE_DEG).
    stick_in : float
        Pilot's stick [in], positive forward.
    rpm_pct : float
        Engine speed [% of maximum].
    flaps : float
        0 flaps up, 1 flaps down 50 deg.
    downwash_schedule : int
        0 accelerating transition (Appendix B), 1 nonaccelerating (Appendix C).
    attitude_hold : bool
        Engage the attitude hold (systems/P1127-attitude-hold.xml).
    theta_ref_deg : float or None
        Attitude the hold holds [deg]; None keeps the model's default.
    extra : dict
        Further properties to set, name -> value.
    v_fps : float
        Body-axis side velocity [ft/s] (no wind: sideslip sin(beta) = v/V).
    p_rad_sec, r_rad_sec : float
        Roll and yaw rates [rad/s].
    phi_deg : float
        Bank angle [deg].
    aileron_norm : float
        Lateral stick, JSBSim's ``fcs/aileron-cmd-norm`` (-1 to 1, positive right roll).
    rudder_norm : float
        Pedals, JSBSim's ``fcs/rudder-cmd-norm`` (-1 to 1, positive trailing edge left).
    lateral_hold : bool
        Engage the lateral hold (systems/P1127-lateral-hold.xml).
    """

    u_fps: float = 0.0
    w_fps: float = 0.0
    theta_deg: float = 6.0
    q_rad_sec: float = 0.0
    h_ft: float = 500.0
    nozzle_deg: float = 84.0
    stick_in: float = 0.0
    rpm_pct: float = 95.0
    flaps: float = 1.0
    downwash_schedule: int = 0
    attitude_hold: bool = False
    theta_ref_deg: float | None = None
    extra: dict = field(default_factory=dict)
    v_fps: float = 0.0
    p_rad_sec: float = 0.0
    r_rad_sec: float = 0.0
    phi_deg: float = 0.0
    aileron_norm: float = 0.0
    rudder_norm: float = 0.0
    lateral_hold: bool = False

    @classmethod
    def from_airspeed(cls, V_kts: float, alpha_deg: float, **kw) -> "FlightState":
        """State at true airspeed ``V_kts`` [kt] and angle of attack ``alpha_deg`` [deg].

        Examples
        --------
        >>> s = FlightState.from_airspeed(100.0, 5.0, theta_deg=5.0)
        >>> round(float(s.u_fps), 2), round(float(s.w_fps), 2), round(s.V_fps / KTS_TO_FPS, 9)
        (168.14, 14.71, 100.0)
        """
        V = V_kts * KTS_TO_FPS
        a = np.radians(alpha_deg)
        return cls(u_fps=V * np.cos(a), w_fps=V * np.sin(a), **kw)

    @property
    def V_fps(self) -> float:
        """True airspeed [ft/s] (with v; in the plane of symmetry sqrt(u^2 + w^2))."""
        return float(np.sqrt(self.u_fps**2 + self.v_fps**2 + self.w_fps**2))

    @property
    def alpha_rad(self) -> float:
        """Angle of attack [rad] (0 at zero airspeed, as JSBSim takes it)."""
        return float(np.arctan2(self.w_fps, self.u_fps)) if self.V_fps > 0 else 0.0


def jsbsim_load(load, *args, what: str) -> None:
    """Call one of JSBSim's loaders (``load_model``, ``load_script``), its failures one
    :class:`~pyanalysis.errors.ModelFileError` line naming the file and JSBSim's line: the one
    place JSBSim's loading errors are translated.

    Parameters
    ----------
    load : callable
        ``fdm.load_model`` or ``fdm.load_script``.
    *args
        Its arguments.
    what : str
        What is being loaded, for the message.

    Notes
    -----
    JSBSim prints why a load failed on the process's own stdout (a file it cannot open, the
    line that names it) and returns False, whatever its debug level: a broken model in a
    user's ``--root`` printed a dozen lines around the tool's one. Its output during the
    load is caught at the file-descriptor level and, if the load fails, becomes the
    message's end; a load that succeeds has it passed on unchanged.
    """
    try:
        with _jsbsim_output() as said:
            ok = load(*args)
    except Exception as e:  # JSBSim raises its own LogExceptionError (and others) with file and line
        text = " ".join(str(e).split())
        raise ModelFileError(f"JSBSim could not load {what}: {text}{_where_got(text, load)}") from None
    if not ok:
        lines = list(dict.fromkeys(" ".join(ln.split()) for ln in said[0].splitlines() if ln.strip()))
        raise ModelFileError(f"JSBSim could not load {what}" + (f": {'; '.join(lines)}" if lines else ""))
    if said[0]:
        sys.stdout.write(said[0])


def _where_got(text: str, load) -> str:
    """Where in the model's XML JSBSim's "Expecting a numeric ... but got: X" comes from (issue
    27, item 9: its non-number errors name neither file nor line): each line of the loaded
    root's XML where X stands alone as an element's text or an attribute's value, as
    " (at FILE:LINE, ...)", or "" if X is not found."""
    m = re.search(r"but got: (.+)$", text)
    root = getattr(getattr(load, "__self__", None), "get_root_dir", None)
    if not m or root is None:
        return ""
    token, base = m.group(1).strip(), Path(str(root()))
    pattern = re.compile(rf"(>\s*{re.escape(token)}\s*<|=\s*[\"']{re.escape(token)}[\"'])")
    found = [f"{path.relative_to(base)}:{n}" for folder in ("aircraft", "systems", "engine")
             for path in sorted((base / folder).rglob("*.xml"))
             for n, line in enumerate(path.read_text(errors="replace").splitlines(), 1) if pattern.search(line)]
    return f" (at {', '.join(found[:3])})" if found else ""


class _jsbsim_output:
    """Catch what C++ writes on file descriptors 1 and 2 (JSBSim's messages) while the
    block runs; ``said[0]`` holds it afterwards. The descriptors are the process's: one
    block at a time (a Dask worker's threads may load models at once)."""

    _lock = threading.Lock()

    def __enter__(self) -> list:
        self.said, self.saved, self.file = [""], [], None
        self._lock.acquire()
        try:
            sys.stdout.flush()
            sys.stderr.flush()
            self.file = tempfile.TemporaryFile(mode="w+b")
            self.saved = [os.dup(1), os.dup(2)]
        except (OSError, ValueError):  # no descriptors 1 and 2 to catch (a daemon's): JSBSim's say goes as it will
            for saved in self.saved:
                os.close(saved)
            if self.file is not None:
                self.file.close()
            self.saved = []
            return self.said
        os.dup2(self.file.fileno(), 1)
        os.dup2(self.file.fileno(), 2)
        return self.said

    def __exit__(self, *exc) -> bool:
        if not self.saved:
            self._lock.release()
            return False
        try:
            ctypes.CDLL(None).fflush(None)  # C stdio's buffer (std::cout's, synced) into the file
        finally:
            for fd, saved in zip((1, 2), self.saved):
                os.dup2(saved, fd)
                os.close(saved)
            self._lock.release()
        self.file.seek(0)
        self.said[0] = self.file.read().decode(errors="replace")
        self.file.close()
        return False


def load_fdm(root: Path | str | None = None, dt: float = 1.0 / 120.0, dataset: str = "independent"):
    """Load the P.1127 into a new, silent JSBSim executive.

    Parameters
    ----------
    root : path, optional
        JSBSim root directory holding ``aircraft/``, ``engine/``, ``systems/`` (a user's
        edited copy of the model, say); default the model shipped in the package
        (:func:`jsbsim_root`).
    dt : float
        Integration time step [s].
    dataset : {"independent", "reconstructed", "reconstructed-fortran"}
        Which data set of the P.1127: the independent estimates (aircraft ``P1127``,
        docs/data-provenance.md) or the reconstruction from the thesis's reported
        transition (``P1127-reconstructed``, docs/reconstruction.md).

    Returns
    -------
    jsbsim.FGFDMExec
    """
    os.environ.setdefault("JSBSIM_DEBUG", "0")
    import jsbsim
    aircraft = aircraft_name(dataset)
    root = jsbsim_root() if root is None else Path(root)
    fdm = jsbsim.FGFDMExec(str(root))
    fdm.set_debug_level(0)
    fdm.set_aircraft_path("aircraft")
    fdm.set_engine_path("engine")
    fdm.set_systems_path("systems")
    jsbsim_load(fdm.load_model, aircraft, what=f"the aircraft {aircraft} from {root}")
    fdm.set_dt(dt)
    # Mass properties (CG, inertia) exist only once the model has run.
    apply_state(fdm, FlightState())
    check_mass_properties(fdm, f"the aircraft {aircraft} from {root}")
    return fdm


def check_mass_properties(fdm, what: str) -> None:
    """Refuse mass properties no body has (issue 27, item 9: a negative empty weight loaded, and
    the flight's crash was blamed on the nozzle rate): the weight and the moments of inertia
    positive, and each moment of inertia at most the sum of the other two (I_zz = integral of
    x^2 + y^2 dm, at most that of y^2 + z^2 plus that of x^2 + z^2).

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded model, run once (its mass properties are computed).
    what : str
        What was loaded, for the message.

    Raises
    ------
    ModelFileError
        Naming the quantity, its value and the XML element that sets it.
    """
    weight = fdm["inertia/weight-lbs"]
    if not weight > 0.0:
        raise ModelFileError(f"{what}: the weight is {weight:g} lbf, not positive (<mass_balance>: "
                             "<emptywt> and the point masses)")
    moments = {axis: fdm[f"inertia/i{axis}{axis}-slugs_ft2"] for axis in ("x", "y", "z")}
    for axis, value in moments.items():
        if not value > 0.0:
            raise ModelFileError(f"{what}: I_{axis}{axis} is {value:g} slug ft^2, not positive "
                                 f"(<mass_balance> <i{axis}{axis}>)")
    for axis, value in moments.items():
        others = sum(v for a, v in moments.items() if a != axis)
        # Equality is a flat body's (the P.1127's data: I_zz = I_xx + I_yy); the reconstructed data
        # sets write 6 significant figures, each within 5e-6 of its value: 1e-5 covers the three.
        if value > others * (1.0 + 1e-5):
            raise ModelFileError(f"{what}: I_{axis}{axis} = {value:g} slug ft^2 is more than the other two together "
                                 f"({others:g}): no body has it (<mass_balance>)")


def apply_state(fdm, state: FlightState) -> None:
    """Put the FDM at ``state`` and evaluate it once (JSBSim ``run_ic``).

    The FDM is first reset, so that integrators, declared properties and the
    nozzle actuator start afresh; the nozzle actuator applies no rate limit at
    sim time 0, so the nozzles stand where they are commanded. Properties set
    through ``state.extra`` stay set for later calls (set them back if needed).

    To fly from the state (``fdm.run()`` after this), call it twice: JSBSim's
    ``run_ic`` seeds the Adams-Bashforth integrators' past derivatives with the
    accelerations it holds, those of the last state evaluated before, and the
    first steps of a flight then depend on what was run before
    (:mod:`pyanalysis.fdm.responses`). After this
    call ``forces/fbx-total-lbs``, ``moments/m-total-lbsft``,
    ``accelerations/udot-ft_sec2`` and the rest describe ``state``.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded P.1127 (:func:`load_fdm`).
    state : FlightState
        The state and controls to put it at.

    Raises
    ------
    pyanalysis.errors.InputError
        If the nozzle angle is outside the actuator's travel (a ValueError).
    """
    lo, hi = nozzle_range_deg(root_of(fdm))
    if not lo <= state.nozzle_deg <= hi:
        raise InputError(f"nozzle angle {state.nozzle_deg:g} deg is outside the actuator's {lo:g} to {hi:g} deg")
    fdm.reset_to_initial_conditions(0)
    # Equator and prime meridian, as in aircraft/P1127/hover500.xml: gravity
    # varies with latitude by about 0.5 %, enough to matter in a hover.
    fdm["ic/lat-geod-deg"] = 0.0
    fdm["ic/long-gc-deg"] = 0.0
    fdm["ic/h-sl-ft"] = state.h_ft
    fdm["ic/u-fps"] = state.u_fps
    fdm["ic/v-fps"] = state.v_fps
    fdm["ic/w-fps"] = state.w_fps
    fdm["ic/theta-deg"] = state.theta_deg
    fdm["ic/phi-deg"] = state.phi_deg
    fdm["ic/psi-true-deg"] = 0.0
    fdm["ic/p-rad_sec"] = state.p_rad_sec
    fdm["ic/q-rad_sec"] = state.q_rad_sec
    fdm["ic/r-rad_sec"] = state.r_rad_sec
    fdm["fcs/nozzle-cmd-deg"] = state.nozzle_deg
    fdm["fcs/stick-cmd-in"] = state.stick_in
    fdm["fcs/throttle-cmd-norm"] = throttle_norm(state.rpm_pct)
    fdm["fcs/flap-cmd-norm"] = state.flaps
    fdm["aero/downwash-schedule"] = state.downwash_schedule
    fdm["ap/attitude-hold-engage"] = 1.0 if state.attitude_hold else 0.0
    fdm["fcs/aileron-cmd-norm"] = state.aileron_norm
    fdm["fcs/rudder-cmd-norm"] = state.rudder_norm
    fdm["ap/lateral-hold-engage"] = 1.0 if state.lateral_hold else 0.0
    if state.theta_ref_deg is not None:
        fdm["ap/theta-ref-deg"] = state.theta_ref_deg
    for name, value in state.extra.items():
        fdm[name] = value
    fdm.run_ic()
