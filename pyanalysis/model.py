"""The P.1127 JSBSim model: loading it, setting a flight state, reading its data.

Every number of the aircraft lives in the JSBSim XML (``aircraft/P1127/``,
``engine/``, ``systems/``). This module is how the rest of ``pyanalysis`` gets
at them: scalar data through the loaded FDM's properties, tables by parsing the
XML, so that nothing here types a P.1127 number a second time.

Conventions
-----------
Structural stations are inches aft of the wing apex (the thesis's ``h``
measures) and inches up from the fuselage datum line (FDL). Body axes are x
forward, z down. Angles in names say their unit (``_deg``, ``_rad``).
"""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import numpy as np

__all__ = [
    "REPO_ROOT",
    "NOZZLE_RANGE_DEG",
    "RPM_RANGE_PCT",
    "stick_range_in",
    "declared",
    "ModelError",
    "FlightState",
    "AircraftData",
    "load_fdm",
    "apply_state",
    "aircraft_data",
    "xml_table",
    "xml_files",
]

REPO_ROOT = Path(__file__).resolve().parents[1]
"""Repository root: JSBSim's root directory for this model."""

AIRCRAFT = "P1127"
KTS_TO_FPS = 1.6878098571011957
"""Knots to ft/s (1 kt = 1852/3600 m/s, 1 ft = 0.3048 m)."""

def _clip(component: str) -> tuple[float, float]:
    """The clipto limits of a flight-control component of systems/P1127-fcs.xml."""
    root = ET.parse(REPO_ROOT / "systems" / "P1127-fcs.xml").getroot()
    el = next(e for e in root.iter() if e.get("name") == component)
    return float(el.findtext("clipto/min")), float(el.findtext("clipto/max"))


NOZZLE_RANGE_DEG = _clip("fcs/nozzle-actuator")
"""Nozzle actuator travel [deg], read from systems/P1127-fcs.xml (0 to 98.5)."""
RPM_RANGE_PCT = _clip("propulsion/pegasus/rpm-pct")
"""Engine speed range [%], read from systems/P1127-fcs.xml (50 to 100)."""


class ModelError(RuntimeError):
    """The JSBSim model could not be loaded or a request of it is invalid."""


@dataclass
class FlightState:
    """A longitudinal flight state and the pilot's controls.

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

    @classmethod
    def from_airspeed(cls, V_kts: float, alpha_deg: float, **kw) -> "FlightState":
        """State at true airspeed ``V_kts`` [kt] and angle of attack ``alpha_deg`` [deg]."""
        V = V_kts * KTS_TO_FPS
        a = np.radians(alpha_deg)
        return cls(u_fps=V * np.cos(a), w_fps=V * np.sin(a), **kw)

    @property
    def V_fps(self) -> float:
        """True airspeed [ft/s]."""
        return float(np.hypot(self.u_fps, self.w_fps))

    @property
    def alpha_rad(self) -> float:
        """Angle of attack [rad] (0 at zero airspeed, as JSBSim takes it)."""
        return float(np.arctan2(self.w_fps, self.u_fps)) if self.V_fps > 0 else 0.0


def load_fdm(root: Path | str = REPO_ROOT, dt: float = 1.0 / 120.0):
    """Load the P.1127 into a new, silent JSBSim executive.

    Parameters
    ----------
    root : path
        JSBSim root directory holding ``aircraft/``, ``engine/``, ``systems/``.
    dt : float
        Integration time step [s].

    Returns
    -------
    jsbsim.FGFDMExec
    """
    os.environ.setdefault("JSBSIM_DEBUG", "0")
    import jsbsim

    fdm = jsbsim.FGFDMExec(str(root))
    fdm.set_debug_level(0)
    fdm.set_aircraft_path("aircraft")
    fdm.set_engine_path("engine")
    fdm.set_systems_path("systems")
    if not fdm.load_model(AIRCRAFT):
        raise ModelError(f"JSBSim could not load {AIRCRAFT} from {root}")
    fdm.set_dt(dt)
    # Mass properties (CG, inertia) exist only once the model has run.
    apply_state(fdm, FlightState())
    return fdm


def apply_state(fdm, state: FlightState) -> None:
    """Put the FDM at ``state`` and evaluate it once (JSBSim ``run_ic``).

    The FDM is first reset, so that integrators, declared properties and the
    nozzle actuator start afresh; the nozzle actuator applies no rate limit at
    sim time 0, so the nozzles stand where they are commanded. After this
    call ``forces/fbx-total-lbs``, ``moments/m-total-lbsft``,
    ``accelerations/udot-ft_sec2`` and the rest describe ``state``.
    """
    lo, hi = NOZZLE_RANGE_DEG
    if not lo <= state.nozzle_deg <= hi:
        raise ModelError(f"nozzle angle {state.nozzle_deg:g} deg is outside the actuator's {lo:g} to {hi:g} deg")
    fdm.reset_to_initial_conditions(0)
    # Equator and prime meridian, as in aircraft/P1127/hover500.xml: gravity
    # varies with latitude by about 0.5 %, enough to matter in a hover.
    fdm["ic/lat-geod-deg"] = 0.0
    fdm["ic/long-gc-deg"] = 0.0
    fdm["ic/h-sl-ft"] = state.h_ft
    fdm["ic/u-fps"] = state.u_fps
    fdm["ic/v-fps"] = 0.0
    fdm["ic/w-fps"] = state.w_fps
    fdm["ic/theta-deg"] = state.theta_deg
    fdm["ic/phi-deg"] = 0.0
    fdm["ic/psi-true-deg"] = 0.0
    fdm["ic/p-rad_sec"] = 0.0
    fdm["ic/q-rad_sec"] = state.q_rad_sec
    fdm["ic/r-rad_sec"] = 0.0
    fdm["fcs/nozzle-cmd-deg"] = state.nozzle_deg
    fdm["fcs/stick-cmd-in"] = state.stick_in
    fdm["fcs/rpm-cmd-pct"] = state.rpm_pct
    fdm["fcs/flap-cmd-norm"] = state.flaps
    fdm["aero/downwash-schedule"] = state.downwash_schedule
    fdm["ap/attitude-hold-engage"] = 1.0 if state.attitude_hold else 0.0
    if state.theta_ref_deg is not None:
        fdm["ap/theta-ref-deg"] = state.theta_ref_deg
    for name, value in state.extra.items():
        fdm[name] = value
    fdm.run_ic()


# Stations of the model's external forces (aircraft/P1127/P1127.xml), by role.
_STATIONS = {
    "cold_nozzle": "cold-nozzle-x",
    "hot_nozzle": "hot-nozzle-x",
    "intake": "intake-momentum-x",
    "nose_puffer": "nose-puffer",
    "tail_puffer": "tail-puffer",
    "tail_ac": "tail-lift-z",
}


@dataclass(frozen=True)
class AircraftData:
    """The P.1127's scalar data, read from the loaded model.

    Stations ``x_*_in`` are inches aft of the wing apex; heights ``z_*_in``
    inches above the FDL. The thesis's arms follow: h = x_cg_in, h_nWB =
    x_ac_in, h_T = x_tail_ac_in, h_T1 = x_cold_nozzle_in, h_T2 =
    x_hot_nozzle_in, l_N = -x_intake_in, h_R2 = -x_nose_puffer_in, h_R1 =
    x_tail_puffer_in.
    """

    S_w_ft2: float
    c_bar_ft: float
    b_ft: float
    S_T_ft2: float
    i_w_rad: float
    weight_lbf: float
    mass_slug: float
    Iyy_slug_ft2: float
    x_cg_in: float
    z_cg_in: float
    x_ac_in: float
    z_ac_in: float
    stations_in: dict
    heights_in: dict
    props: dict

    @property
    def x_tail_ac_in(self) -> float:
        return self.stations_in["tail_ac"]

    def prop(self, name: str) -> float:
        """A declared model constant by property name (e.g. ``aero/a-t-per-rad``)."""
        return self.props[name]


# Declared constants pyanalysis uses; their values live in the XML only.
_CONSTANTS = (
    "aero/a-wb-flaps0-per-rad", "aero/a-wb-flaps50-per-rad", "aero/cl0-flaps50",
    "aero/clmax-flaps0", "aero/clmax-flaps50", "aero/alpha-min-flaps50-rad",
    "aero/alpha-max-flaps50-rad", "aero/dcd-min-flaps50", "aero/cm-ac-flaps50", "aero/a-t-per-rad",
    "aero/downwash-eps-max-deg", "aero/downwash-deda-conventional",
    "propulsion/pegasus/thrust-cold-ref-static-lbf",
    "propulsion/pegasus/thrust-hot-ref-static-lbf",
    "propulsion/pegasus/thrust-hot-speed-slope-lbf_fps",
    "propulsion/pegasus/rpm-ref-pct", "propulsion/pegasus/rpm-span-zero-thrust",
    "propulsion/pegasus/engine-offset-deg",
    "propulsion/pegasus/airflow-zero-thrust-lbs_sec",
    "propulsion/pegasus/airflow-ref-static-lbs_sec",
    "propulsion/pegasus/intake-force-hover-lbf",
    "propulsion/pegasus/intake-force-hover-nozzle-deg",
    "propulsion/pegasus/g0-ft_sec2",
    "rcs/bleed-rpm-coefficient", "rcs/full-bleed-nozzle-deg", "rcs/reference-rpm-pct",
)


def aircraft_data(fdm) -> AircraftData:
    """Read the aircraft's scalar data from a loaded FDM (see :class:`AircraftData`)."""
    stations = {k: fdm[f"external_reactions/{v}/location-x-in"] for k, v in _STATIONS.items()}
    heights = {k: fdm[f"external_reactions/{v}/location-z-in"] for k, v in _STATIONS.items()}
    return AircraftData(
        S_w_ft2=fdm["metrics/Sw-sqft"],
        c_bar_ft=fdm["metrics/cbarw-ft"],
        b_ft=fdm["metrics/bw-ft"],
        S_T_ft2=fdm["metrics/Sh-sqft"],
        i_w_rad=fdm["metrics/iw-rad"],
        weight_lbf=fdm["inertia/weight-lbs"],
        mass_slug=fdm["inertia/mass-slugs"],
        Iyy_slug_ft2=fdm["inertia/iyy-slugs_ft2"],
        x_cg_in=fdm["inertia/cg-x-in"],
        z_cg_in=fdm["inertia/cg-z-in"],
        x_ac_in=fdm["metrics/aero-rp-x-in"],
        z_ac_in=fdm["metrics/aero-rp-z-in"],
        stations_in=stations,
        heights_in=heights,
        props={name: fdm[name] for name in _CONSTANTS},
    )


def xml_files(root: Path | str = REPO_ROOT) -> list[Path]:
    """The model's XML files that hold its data: the aircraft, its systems and the
    Pegasus system (engine/); not the zero-power placeholder engine and thruster."""
    root = Path(root)
    return sorted([root / "aircraft" / AIRCRAFT / f"{AIRCRAFT}.xml",
                   *(root / "systems").glob("*.xml"),
                   *(p for p in (root / "engine").glob("*.xml") if not p.name.startswith("placeholder"))])


@lru_cache(maxsize=None)
def _tables(root: str) -> dict:
    tables = {}
    for path in xml_files(root):
        for el in ET.parse(path).iter():
            if el.tag not in ("function", "fcs_function"):
                continue
            name = el.get("name")
            table = el.find(".//table")
            if name is None or table is None:
                continue
            rows = np.array(table.findtext("tableData").split(), dtype=float).reshape(-1, 2)
            var = table.findtext("independentVar").strip()
            tables[name] = (var, rows[:, 0].copy(), rows[:, 1].copy())
    return tables


def xml_table(name: str, root: Path | str = REPO_ROOT) -> tuple[str, np.ndarray, np.ndarray]:
    """A one-dimensional table of the model, by the name of its function.

    Returns
    -------
    independent_var : str
        The property the table reads.
    x, y : ndarray
        Breakpoints and values. JSBSim interpolates linearly between them and
        holds the end values outside (``numpy.interp`` does the same).
    """
    tables = _tables(str(Path(root).resolve()))
    if name not in tables:
        raise ModelError(f"no table named {name!r} in the model's XML")
    return tables[name]


def stick_range_in(root: Path | str = REPO_ROOT) -> tuple[float, float]:
    """Stick travel [in]: the ends of Fig. 10's gearing table, where the tailplane
    reaches its +12/-10 deg (systems/P1127-fcs.xml; beyond them JSBSim holds the ends)."""
    _, x, _ = xml_table("fcs/tail-incidence-rad", root)
    return float(x[0]), float(x[-1])


def declared(name: str, root: Path | str = REPO_ROOT) -> float:
    """The value of a property the model declares (``<property value="...">name``), read
    from the XML without loading JSBSim (for checking arguments before a run)."""
    for path in xml_files(root):
        for el in ET.parse(path).iter("property"):
            if (el.text or "").strip() == name and el.get("value") is not None:
                return float(el.get("value"))
    raise ModelError(f"the model declares no property {name!r}")
