"""The P.1127's scalar data, read from a loaded FDM, and quantities derived from it.

Every number comes from the JSBSim XML, through the loaded model's properties
(:func:`aircraft_data`) or its declared constants; nothing here types a P.1127
number a second time.

Stations ``x_*_in`` are inches aft of the wing apex (the thesis's ``h``
measures); heights ``z_*_in`` are inches up from the fuselage datum line.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from ..units import IN_PER_FT
from .files import root_of, xml_table

__all__ = ["AircraftData", "aircraft_data", "neutral_stick_in", "nozzles_from_hover_balance",
           "with_pitch_radius_of_gyration", "STATION_FORCES"]


# Stations of the model's external forces (aircraft/P1127/P1127.xml), by role.
_STATIONS = {
    "cold_nozzle": "cold-nozzle-x",
    "hot_nozzle": "hot-nozzle-x",
    "intake": "intake-momentum-x",
    "nose_puffer": "nose-puffer",
    "tail_puffer": "tail-puffer",
    "tail_ac": "tail-lift-z",
}

STATION_FORCES = {"intake": ("intake-momentum-x", "intake-momentum-z", "intake-momentum-y", "intake-jet-induced"),
                  "cold_nozzle": ("cold-nozzle-x", "cold-nozzle-z"), "hot_nozzle": ("hot-nozzle-x", "hot-nozzle-z")}
"""The JSBSim external forces acting at each station of :class:`AircraftData` that a data set or
a study moves (aircraft/P1127/P1127.xml): a station moved moves all of its forces."""


@dataclass(frozen=True)
class AircraftData:
    """The P.1127's scalar data, read from the loaded model.

    Stations ``x_*_in`` are inches aft of the wing apex; heights ``z_*_in``
    inches above the FDL. The thesis's arms follow: h = x_cg_in, h_nWB =
    x_ac_in, h_T = x_tail_ac_in, h_T1 = x_cold_nozzle_in, h_T2 =
    x_hot_nozzle_in, l_N = -x_intake_in, h_R2 = -x_nose_puffer_in, h_R1 =
    x_tail_puffer_in. ``root`` is the JSBSim root the data were read from (the model's
    tables, which the thesis's pipeline reads, are read from it too); None, the package's.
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
    root: Path | None = None

    @property
    def x_tail_ac_in(self) -> float:
        return self.stations_in["tail_ac"]

    def prop(self, name: str) -> float:
        """A declared model constant by property name.

        Parameters
        ----------
        name : str
            E.g. ``aero/a-t-per-rad``; one of the constants read by :func:`aircraft_data`.
        """
        return self.props[name]

    @property
    def mac_leading_edge_x_in(self) -> float:
        """Station of the MAC's leading edge [in aft of the apex]: the MAC lies
        (b/6)(1 + 2 lambda)/(1 + lambda) outboard, times tan(LE sweep) aft (App. A planform)."""
        lam = self.prop("geometry/wing-taper-ratio")
        y_mac_in = self.b_ft * IN_PER_FT / 6.0 * (1 + 2 * lam) / (1 + lam)
        return y_mac_in * self.prop("geometry/wing-tan-le-sweep")

    def x_at_mac_fraction(self, fraction: float) -> float:
        """Station [in aft of the apex] at a fraction of the MAC.

        Parameters
        ----------
        fraction : float
            Fraction of the MAC from its leading edge (the thesis's CG range is
            0.095-0.145, Sec. II).
        """
        return self.mac_leading_edge_x_in + fraction * self.c_bar_ft * IN_PER_FT

    @property
    def pitch_radius_of_gyration_ratio(self) -> float:
        """k_y / (L/2): the pitch radius of gyration sqrt(I_yy/m) over half the fuselage
        length (the I_yy estimate of docs/data-provenance.md is stated this way)."""
        half_length_ft = self.prop("geometry/fuselage-length-in") / IN_PER_FT / 2.0
        return float(np.sqrt(self.Iyy_slug_ft2 / self.mass_slug) / half_length_ft)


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
    "propulsion/pegasus/airflow-speed-slope-lbs_sec_fps",
    "propulsion/pegasus/intake-force-hover-lbf",
    "propulsion/pegasus/intake-force-hover-nozzle-deg",
    "propulsion/pegasus/g0-ft_sec2",
    "rcs/bleed-rpm-coefficient", "rcs/full-bleed-nozzle-deg", "rcs/reference-rpm-pct",
    "geometry/wing-taper-ratio", "geometry/wing-tan-le-sweep", "geometry/fuselage-length-in",
    "geometry/htail-root-chord-in", "geometry/htail-tip-chord-in",
)


def aircraft_data(fdm) -> AircraftData:
    """Read the aircraft's scalar data from a loaded FDM.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded P.1127 (:func:`pyanalysis.model.load_fdm`), after one evaluation
        (mass properties exist only once the model has run).

    Returns
    -------
    AircraftData
    """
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
        root=root_of(fdm),
    )


def neutral_stick_in(root: Path | str | None = None) -> float:
    """The stick [in] at which the reaction-control moment is zero: the intercept of
    Fig. 11 (the thesis's M_R = (l_s + 1.4) C_2, Sec. III), read from the table
    ``rcs/moment-ref-lbft``. A first guess for the moment trim.

    Parameters
    ----------
    root : path, optional
        A JSBSim root; default the package's model.
    """
    _, x, y = xml_table("rcs/moment-ref-lbft", root)
    order = np.argsort(y)
    return float(np.interp(0.0, y[order], x[order]))


def nozzles_from_hover_balance(d: AircraftData, spacing_in: float) -> AircraftData:
    """The nozzles placed as docs/data-provenance.md places them.

    The hover moment balance at 95 % RPM with the nozzles vertical and the puffers at
    zero, T1 (h - h_T1) + T2 (h - h_T2) = F_I (h - x_intake), with h_T2 = h_T1 + spacing.

    Parameters
    ----------
    d : AircraftData
    spacing_in : float
        h_T2 - h_T1 [in].
    """
    st = d.stations_in
    T1 = d.prop("propulsion/pegasus/thrust-cold-ref-static-lbf")
    T2 = d.prop("propulsion/pegasus/thrust-hot-ref-static-lbf")
    F_I = d.prop("propulsion/pegasus/intake-force-hover-lbf")
    ahead = (F_I * (d.x_cg_in - st["intake"]) + T2 * spacing_in) / (T1 + T2)
    x1 = d.x_cg_in - ahead
    return replace(d, stations_in={**st, "cold_nozzle": x1, "hot_nozzle": x1 + spacing_in})


def with_pitch_radius_of_gyration(d: AircraftData, ratio: float) -> AircraftData:
    """I_yy = m (k_y)^2 with k_y = ``ratio`` L/2, as docs/data-provenance.md estimates it.

    Parameters
    ----------
    d : AircraftData
    ratio : float
        k_y / (L/2), L the fuselage length (``geometry/fuselage-length-in``).
    """
    half_length_ft = d.prop("geometry/fuselage-length-in") / IN_PER_FT / 2.0
    return replace(d, Iyy_slug_ft2=d.mass_slug * (ratio * half_length_ft) ** 2)
