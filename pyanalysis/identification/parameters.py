"""The free inputs of the reconstruction: the estimated numbers of the P.1127, with bounds.

Each parameter is an input of docs/data-provenance.md marked **estimate** (or
lost with the Fortran's data cards), with bounds from physics or public data,
cited. Thesis-given values stay fixed. A parameter vector is applied to the
independent data set (:class:`~pyanalysis.model.AircraftData`, read from the
XML) by :func:`apply`.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ..model import AircraftData, nozzles_from_hover_balance, with_pitch_radius_of_gyration

__all__ = ["Parameter", "PARAMETERS", "apply", "independent_values",
           "to_unit", "from_unit"]


@dataclass(frozen=True)
class Parameter:
    """One free input.

    Attributes
    ----------
    name : str
    unit : str
    lower, upper : float
        Bounds, in ``unit``.
    bounds_source : str
        Why the bounds are these (physics or public data, cited).
    """

    name: str
    unit: str
    lower: float
    upper: float
    bounds_source: str


PARAMETERS = (
    Parameter("weight_lbf", "lbf", 12400.0, 13760.0,
              "12,400 lb, the low end of the XV-6A take-off range (shared notes, p1127-data.md); 13,760 lb, "
              "the 95 % hover limit (13,950 lbf less F_I = 187 lbf at 84 deg): above it the aircraft could not "
              "'initially accelerate straight up' at 95 % RPM (Sec. III)"),
    Parameter("ky_ratio", "-", 0.34, 0.38,
              "a fighter's pitch radius of gyration, 0.34-0.38 of half the length (p1127-data.md)"),
    Parameter("cg_mac", "MAC", 0.095, 0.145,
              "the thesis's CG range 'approximately from 0.095 to 0.145 of the mean aerodynamic chord' (Sec. II)"),
    Parameter("nozzle_spacing_in", "in", 40.0, 60.0,
              "front nozzles on the fan casing, rear ones behind the turbine: about half the Pegasus's 98.8 in "
              "length, +-10 in (p1127-data.md; docs/data-provenance.md); the nozzles are placed by the hover "
              "moment balance"),
    Parameter("intake_x_in", "in aft of the apex", -100.0, -20.0,
              "the intake lies between the cockpit, about 100 in ahead of the wing apex (the nose at -144 in, "
              "App. A's l_N = 144 in), and the fan face just aft of the apex (docs/data-provenance.md)"),
    Parameter("C5_lbf_fps", "lbf/(ft/s)", 0.0, 2.42,
              "0: no hot-stream gain with speed; 2.42: the cold stream's gain over 0-423 ft/s (1025 lbf) over "
              "423 ft/s, since 'the cold jet thrust ... increases more rapidly with speed than does the hot jet "
              "thrust' (Sec. III)"),
    Parameter("C6_lbs_fps", "(lbf/s)/(ft/s)", 0.0, 0.11,
              "Fig. 14: at constant engine speed the air flow's variation with speed 'is very small and most of "
              "this is due to increased thrust' (Sec. IV): at most 10 % of 370 lbf/s over 100-423 ft/s"),
    Parameter("z_wb_in", "in above the FDL", 0.0, 37.0,
              "the wing-body a.c. height: between the FDL and the top of the 74 in (equivalent diameter) "
              "fuselage, where the high wing's root chord lies (docs/data-provenance.md)"),
)
"""The free parameters, in the order of the parameter vector."""

_C5 = "propulsion/pegasus/thrust-hot-speed-slope-lbf_fps"
_C6 = "propulsion/pegasus/airflow-speed-slope-lbs_sec_fps"


def independent_values(d: AircraftData) -> np.ndarray:
    """The independent data set's values of :data:`PARAMETERS`.

    Parameters
    ----------
    d : AircraftData
        The independent data set (the XML as it is).
    """
    return np.array([
        d.weight_lbf, d.pitch_radius_of_gyration_ratio,
        (d.x_cg_in - d.mac_leading_edge_x_in) / (d.c_bar_ft * 12.0),
        d.stations_in["hot_nozzle"] - d.stations_in["cold_nozzle"], d.stations_in["intake"],
        d.prop(_C5), d.prop(_C6), d.z_ac_in,
    ])


def apply(d: AircraftData, x) -> AircraftData:
    """The data set with the parameter vector ``x`` in place of the independent estimates.

    Parameters
    ----------
    d : AircraftData
        The independent data set.
    x : array_like
        Values of :data:`PARAMETERS`, in their units.

    Notes
    -----
    The weight moves the mass; the radius of gyration sets I_yy with the new mass;
    the CG moves the ballast-free CG station; the intake then the nozzles follow
    the provenance's derivations (:func:`pyanalysis.model.nozzles_from_hover_balance`).
    """
    W, ky, cg, spacing, intake, C5, C6, z_wb = (float(v) for v in x)
    out = replace(d, weight_lbf=W, mass_slug=d.mass_slug * W / d.weight_lbf,
                  x_cg_in=d.x_at_mac_fraction(cg), z_ac_in=z_wb,
                  stations_in={**d.stations_in, "intake": intake},
                  props={**d.props, _C5: C5, _C6: C6})
    return nozzles_from_hover_balance(with_pitch_radius_of_gyration(out, ky), spacing)


def _bounds() -> tuple[np.ndarray, np.ndarray]:
    return np.array([p.lower for p in PARAMETERS]), np.array([p.upper for p in PARAMETERS])


def to_unit(x) -> np.ndarray:
    """Parameter values to [0, 1] over their bounds.

    Parameters
    ----------
    x : array_like
    """
    lo, hi = _bounds()
    return (np.asarray(x, dtype=float) - lo) / (hi - lo)


def from_unit(z) -> np.ndarray:
    """[0, 1] over the bounds to parameter values.

    Parameters
    ----------
    z : array_like
    """
    lo, hi = _bounds()
    return lo + np.asarray(z, dtype=float) * (hi - lo)
