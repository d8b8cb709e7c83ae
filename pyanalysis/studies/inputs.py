"""The inputs a study may vary: each name, its unit, and how a value is applied to the aircraft.

The thesis's third recommendation (GAM/AE/68-11, Sec. VI, "Recommendations")
names the design inputs: "the intake height, center of mass position, and
engine position". The estimated inputs of docs/data-provenance.md are the
uncertain ones; their bounds, with their sources, are those of
:data:`pyanalysis.identification.parameters.PARAMETERS`, reused here.

Every input acts on an :class:`~pyanalysis.model.AircraftData` (the data the
thesis's programs and the FDM's linearization read). They are applied in the
order of :data:`INPUTS` (the weight before the radius of gyration that sets
I_yy from the mass, the CG and intake before the nozzles that the hover balance
places behind them), as :func:`pyanalysis.identification.parameters.apply` does.

Nozzles. With ``nozzles = "hover_balance"`` (the default) the nozzle pair is
re-placed by the hover moment balance (:func:`pyanalysis.model.nozzles_from_hover_balance`)
whenever the study varies the CG, the intake station or the nozzle spacing,
as docs/data-provenance.md places them: the design keeps a hover the puffers
need not hold. ``engine_x_offset_in`` then moves the pair off that balance.
With ``nozzles = "fixed"`` the data set's stations stand and only the offset
moves them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Callable

from ..errors import InputError
from ..identification.parameters import PARAMETERS
from ..model import AircraftData, nozzles_from_hover_balance, with_pitch_radius_of_gyration
from ..model.data import STATION_FORCES

__all__ = ["Input", "INPUTS", "NOZZLE_PLACEMENTS", "apply_inputs", "nominal_values", "jsbsim_properties"]

NOZZLE_PLACEMENTS = ("hover_balance", "fixed")
"""How the nozzles are placed when the CG, intake or spacing move (module docstring)."""

_C5 = "propulsion/pegasus/thrust-hot-speed-slope-lbf_fps"
_C6 = "propulsion/pegasus/airflow-speed-slope-lbs_sec_fps"
_BALANCED = ("cg_mac", "intake_x_in", "nozzle_spacing_in")
"""Inputs that move the hover balance's nozzle stations."""


@dataclass(frozen=True)
class Input:
    """One input of the catalogue.

    Attributes
    ----------
    name : str
        The name a study file uses.
    unit : str
    description : str
        What it is, and where the thesis or the provenance names it.
    set : callable
        ``set(d, value) -> AircraftData``.
    nominal : callable
        ``nominal(d) -> float``: the data set's value.
    bounds : tuple of float or None
        Cited plausible range (the estimated inputs), for ``estimate = true``.
    bounds_source : str
        Where the bounds come from.
    jsbsim : bool
        Whether the input can be set on a loaded JSBSim model through its property tree
        (and survives the reset of every linearization point).
    limits : tuple of float
        The physically meaningful values (a study's range must lie inside), with
        ``limits_why``: outside them the model is not an aircraft (a negative weight, a
        CG off the chord), not merely an unlikely one.
    limits_why : str
    """

    name: str
    unit: str
    description: str
    set: Callable
    nominal: Callable
    bounds: tuple | None = None
    bounds_source: str = ""
    jsbsim: bool = False
    limits: tuple = (-math.inf, math.inf)
    limits_why: str = ""


def _estimate(name):
    p = next(p for p in PARAMETERS if p.name == name)
    return (p.lower, p.upper), p.bounds_source


def _weight(d, W):
    # I_yy keeps its radius of gyration (it scales with the mass), as identification.apply does
    return replace(d, weight_lbf=W, mass_slug=d.mass_slug * W / d.weight_lbf,
                   Iyy_slug_ft2=d.Iyy_slug_ft2 * W / d.weight_lbf)


def _with_station(d, keys, x_in=None, z_in=None):
    st, ht = dict(d.stations_in), dict(d.heights_in)
    for k in keys:
        if x_in is not None:
            st[k] = x_in(st[k]) if callable(x_in) else x_in
        if z_in is not None:
            ht[k] = z_in
    return replace(d, stations_in=st, heights_in=ht)


def _spacing(d):
    return d.stations_in["hot_nozzle"] - d.stations_in["cold_nozzle"]


_NOZZLES = ("cold_nozzle", "hot_nozzle")

INPUTS = (
    Input("weight_lbf", "lbf", "gross weight (estimate, docs/data-provenance.md); I_yy keeps its radius of gyration",
          _weight, lambda d: d.weight_lbf, *_estimate("weight_lbf")),
    Input("ky_ratio", "-", "pitch radius of gyration over half the fuselage length, sets I_yy (estimate)",
          with_pitch_radius_of_gyration, lambda d: d.pitch_radius_of_gyration_ratio, *_estimate("ky_ratio")),
    Input("cg_mac", "MAC", "CG station as a fraction of the MAC (Sec. II: 0.095-0.145); the thesis's "
          "'center of mass position'",
          lambda d, f: replace(d, x_cg_in=d.x_at_mac_fraction(f)),
          lambda d: (d.x_cg_in - d.mac_leading_edge_x_in) / (d.c_bar_ft * 12.0), *_estimate("cg_mac")),
    Input("cg_x_in", "in aft of the apex", "CG station h; only the CG moves (no nozzle re-placement): the "
          "moment reference shift of the derivatives",
          lambda d, x: replace(d, x_cg_in=x), lambda d: d.x_cg_in),
    Input("z_wb_in", "in above the FDL", "wing-body a.c. height (estimate)",
          lambda d, z: replace(d, z_ac_in=z), lambda d: d.z_ac_in, *_estimate("z_wb_in"), jsbsim=True),
    Input("intake_x_in", "in aft of the apex", "intake station, -l_N (estimate); the nozzles follow by the "
          "hover balance unless nozzles = 'fixed'",
          lambda d, x: _with_station(d, ("intake",), x_in=x), lambda d: d.stations_in["intake"],
          *_estimate("intake_x_in"), jsbsim=True),
    Input("intake_z_in", "in above the FDL", "intake height: the thesis's 'intake height' (Sec. VI); the "
          "intake momentum's X force pitches about the CG with it",
          lambda d, z: _with_station(d, ("intake",), z_in=z), lambda d: d.heights_in["intake"], jsbsim=True),
    Input("C5_lbf_fps", "lbf/(ft/s)", "hot-stream thrust slope with speed, C5 (estimate)",
          lambda d, v: replace(d, props={**d.props, _C5: v}), lambda d: d.prop(_C5), *_estimate("C5_lbf_fps")),
    Input("C6_lbs_fps", "(lbf/s)/(ft/s)", "intake air-flow slope with speed, App. B's lost C6 (estimate)",
          lambda d, v: replace(d, props={**d.props, _C6: v}), lambda d: d.prop(_C6), *_estimate("C6_lbs_fps")),
    Input("nozzle_spacing_in", "in", "h_T2 - h_T1 (estimate); with the hover balance the pair is placed about it",
          lambda d, s: replace(d, stations_in={**d.stations_in, "hot_nozzle": d.stations_in["cold_nozzle"] + s}),
          _spacing, *_estimate("nozzle_spacing_in"), jsbsim=True),
    Input("engine_x_offset_in", "in aft", "engine position: both nozzles moved aft of where they stand "
          "(after the hover balance); the thesis's 'engine position'",
          lambda d, dx: _with_station(d, _NOZZLES, x_in=lambda x: x + dx), lambda d: 0.0, jsbsim=True),
    Input("engine_z_in", "in above the FDL", "engine height: both nozzles' height",
          lambda d, z: _with_station(d, _NOZZLES, z_in=z), lambda d: d.heights_in["cold_nozzle"], jsbsim=True),
)
"""The catalogue, in the order of application."""

_FUSELAGE = (-144.0, 509.92 - 144.0)
"""The fuselage's extent [in aft of the apex]: the nose at -l_N = -144 in (App. A) to the
tail, l_B = 509.92 in behind it (App. A): stations beyond it are off the aircraft."""

_LIMITS = {
    "weight_lbf": ((1.0, math.inf), "a weight must be positive"),
    "ky_ratio": ((0.1, 1.0), "a radius of gyration between a tenth of and the whole half-length"),
    "cg_mac": ((0.0, 1.0), "the CG on the mean aerodynamic chord"),
    "cg_x_in": (_FUSELAGE, "the CG on the fuselage"),
    "z_wb_in": ((-74.0, 74.0), "within a fuselage diameter (74 in, App. A) of the datum line"),
    "intake_x_in": (_FUSELAGE, "the intake on the fuselage"),
    "intake_z_in": ((-74.0, 74.0), "within a fuselage diameter (74 in, App. A) of the datum line"),
    "C5_lbf_fps": ((0.0, math.inf), "ram raises the gross thrust: the slope is not negative"),
    "C6_lbs_fps": ((0.0, math.inf), "ram raises the air flow: the slope is not negative"),
    "nozzle_spacing_in": ((0.0, _FUSELAGE[1] - _FUSELAGE[0]), "the hot nozzles behind the cold, on the fuselage"),
    "engine_x_offset_in": ((-200.0, 200.0), "the nozzles moved by less than half the fuselage"),
    "engine_z_in": ((-74.0, 74.0), "within a fuselage diameter (74 in, App. A) of the datum line"),
}
INPUTS = tuple(replace(i, limits=_LIMITS[i.name][0], limits_why=_LIMITS[i.name][1]) for i in INPUTS)

BY_NAME = {i.name: i for i in INPUTS}


def nominal_values(d: AircraftData) -> dict:
    """The data set's value of every input.

    Parameters
    ----------
    d : AircraftData
    """
    return {i.name: float(i.nominal(d)) for i in INPUTS}


def apply_inputs(d: AircraftData, values: dict, nozzles: str = "hover_balance") -> AircraftData:
    """The aircraft with ``values`` in place of the data set's.

    Parameters
    ----------
    d : AircraftData
        The data set.
    values : dict
        Input name -> value, in the input's unit; inputs not given keep the data set's value.
    nozzles : {"hover_balance", "fixed"}
        Nozzle placement (module docstring).

    Returns
    -------
    AircraftData
    """
    unknown = set(values) - set(BY_NAME)
    if unknown:
        raise KeyError(f"unknown inputs {sorted(unknown)}")
    if nozzles not in NOZZLE_PLACEMENTS:
        raise InputError(f"unknown nozzle placement {nozzles!r}: {', '.join(NOZZLE_PLACEMENTS)}")
    for inp in INPUTS:
        if inp.name == "engine_x_offset_in" and nozzles == "hover_balance" and set(values) & set(_BALANCED):
            d = nozzles_from_hover_balance(d, _spacing(d))
        if inp.name in values:
            d = inp.set(d, float(values[inp.name]))
    return d


def jsbsim_properties(d: AircraftData) -> dict:
    """The JSBSim properties that carry what the jsbsim-mode inputs change: the external
    forces' locations (every force at a station) and the AERORP height.

    Parameters
    ----------
    d : AircraftData
        The aircraft with the inputs applied (:func:`apply_inputs`).

    Returns
    -------
    dict
        Property name -> value [in].
    """
    out = {"metrics/aero-rp-z-in": d.z_ac_in}
    for key, forces in STATION_FORCES.items():
        for f in forces:
            out[f"external_reactions/{f}/location-x-in"] = d.stations_in[key]
            out[f"external_reactions/{f}/location-z-in"] = d.heights_in[key]
    return out
