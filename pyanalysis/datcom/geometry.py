"""The P.1127's geometry as Datcom's lateral-directional methods take it, read from the XML.

One geometry: every length here is read from the model's declared properties, metrics and
force stations (aircraft/P1127/P1127.xml, P1127-aerodynamics.xml; their sources are in
docs/data-provenance.md), and everything Datcom needs besides is derived from them in one
place (:func:`geometry`), the Digital Datcom deck (:mod:`pyanalysis.datcom.digital`) included:

* the wing's exposed panel from the thesis's exposed area (App. A, S_e = 132.1 ft^2): its
  semispan, root chord and taper, and the body's width at the wing root, d = b - b_e (Digital
  Datcom's 2 (SSPN - SSPNE));
* the body from its depth profile (``geometry/fuselage-depth-in``, circular sections on the
  FDL, the equivalent diameter of App. A): its side area, the depths Datcom 5.2.3.1 reads, the
  cross-sections Datcom 4.2.1.1 reads, the depth under the fin;
* the fin as Datcom 5.3.1.1's panel carried to the body centreline (the aerodynamics' own
  ``aero/fin-panel-*`` functions), the tailplane from App. A's chords, area and sweep.

Frames: x aft of the wing apex, z up from the FDL, in inches, as the XML; Datcom's distances
are returned in feet (names say ``_ft``), its angles in degrees (``_deg``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ModelFileError
from ..model.files import xml_table
from ..units import IN_PER_FT

__all__ = ["Geometry", "geometry", "exposed_semispan_ft", "body_x0_ft", "REFERENCE_STATIONS"]

REFERENCE_STATIONS = (0.25, 0.75)
"""Fractions of the body length at which Datcom 5.2.3.1 reads the body depths h_1 and h_2."""


def exposed_semispan_ft(root_chord_ft: float, taper: float, semispan_ft: float, exposed_area_ft2: float) -> float:
    """Semispan [ft] of the exposed panel of a straight-tapered wing whose two exposed halves
    have ``exposed_area_ft2`` (solved by bisection on the panel's area outboard of its root).

    Parameters
    ----------
    root_chord_ft, taper, semispan_ft : float
        The wing carried to the centreline: its root chord [ft], taper ratio, semispan [ft].
    exposed_area_ft2 : float
        The exposed area of both panels [ft^2].
    """
    def area(y):
        c_y = root_chord_ft * (1 - (1 - taper) * y / semispan_ft)
        return (c_y + taper * root_chord_ft) * (semispan_ft - y)
    lo, hi = 0.0, semispan_ft
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if area(mid) > exposed_area_ft2 else (lo, mid)
    return semispan_ft - 0.5 * (lo + hi)


def body_x0_ft(x_ft: np.ndarray, area_ft2: np.ndarray) -> tuple[float, float]:
    """Datcom 4.2.1.1's stations on a body given by its cross-sections: x_1, where the area
    falls fastest (its slope at each station from the parabola through that station and its
    neighbours, one-sided at the ends, as Digital Datcom takes it), and x_0 = 0.378 l_B +
    0.527 x_1, where the flow ceases to be potential.

    Parameters
    ----------
    x_ft, area_ft2 : ndarray
        Stations from the nose [ft] and the cross-sections there [ft^2].

    Returns
    -------
    x1_ft, x0_ft : float
    """
    n = len(x_ft)
    slope = np.empty(n)
    for i in range(n):
        j = min(max(i, 1), n - 2) if i < n - 1 else None
        if j is None:  # the last station: the last interval's slope
            slope[i] = (area_ft2[-1] - area_ft2[-2]) / (x_ft[-1] - x_ft[-2])
            continue
        xs, ys = x_ft[j - 1:j + 2], area_ft2[j - 1:j + 2]
        c = np.polyfit(xs, ys, 2)
        slope[i] = 2 * c[0] * x_ft[i] + c[1]
    l_B = x_ft[-1] - x_ft[0]
    # "Falls" beyond the parabola fit's round-off (1e-12 of the largest area per foot): a
    # cylinder's slopes of -4e-16 are not a fall, and its x_1 is l_B.
    falls = slope.min() < -1e-12 * max(float(np.max(np.abs(area_ft2))), 1e-300) / max(float(l_B), 1e-300)
    x1 = float(x_ft[int(np.argmin(slope))] - x_ft[0]) if falls else float(l_B)
    return x1, 0.378 * l_B + 0.527 * x1


@dataclass(frozen=True)
class Geometry:
    """The geometry Datcom's lateral-directional methods read (ft, deg; see the module).

    Attributes
    ----------
    S_ft2, b_ft, cbar_ft : float
        Reference area, span and chord (App. A: S_w, b, c-bar).
    root_chord_ft, taper, tan_le : float
        The wing carried to the centreline: c_r, lambda, tan(Lambda_LE) (App. A).
    dihedral_deg, incidence_deg, thickness : float
        Gamma (negative: anhedral), i_w, t/c.
    kappa : float
        The section's c_l_alpha/(2 pi) (App. A: 6.60/(2 pi), K = 1.05), constant with Mach
        (c_l_alpha ~ 1/beta).
    exposed_semispan_ft, exposed_root_chord_ft : float
        The exposed panel (from App. A's S_e): b_e/2 and its root chord.
    body_width_at_wing_ft : float
        d = b - b_e, the body's width where the exposed wing starts.
    wing_height_ft : float
        The wing root chord plane's height above the FDL (Digital Datcom's ZW).
    wing_ac_x_ft : float
        The wing's (in the presence of the body) a.c., aft of the apex (App. A, x_ac/c_r = 0.6545).
    x_cg_ft, z_cg_ft : float
        The CG, aft of the apex and above the FDL.
    nose_x_ft, body_length_ft : float
        The body's nose station (aft of the apex: negative) and length l_B.
    body_x_ft, body_depth_ft : ndarray
        The profile: stations from the nose and depths (circular sections).
    htail_root_chord_ft, htail_tip_chord_ft, htail_area_ft2, htail_tan_half_chord, htail_kappa : float
        The tailplane (App. A): chords, area, tan(Lambda_c/2), c_l_alpha/(2 pi).
    htail_ac_x_ft, htail_ac_z_ft : float
        The tailplane's a.c.
    fin_area_ft2, fin_span_ft, fin_taper, fin_tan_le : float
        Datcom 5.3.1.1's panel to the body centreline: S_v, b_v, its taper, tan(Lambda_LE).
    fin_ac_x_ft, fin_ac_z_ft : float
        The panel's MAC quarter chord (the model's fin-side-force station).
    fin_exposed_span_ft, fin_exposed_root_chord_ft, fin_root_le_x_ft : float
        The exposed fin.
    aileron_eta, aileron_chord_fraction : tuple, float
        The ailerons' inboard and outboard ends as fractions of the semispan, and c_f/c.
    rudder_chord_fraction, rudder_span_fraction : float
        The rudder's c_f/c and its share of the exposed fin's span (from the exposed root).
    """

    S_ft2: float
    b_ft: float
    cbar_ft: float
    root_chord_ft: float
    taper: float
    tan_le: float
    dihedral_deg: float
    incidence_deg: float
    thickness: float
    kappa: float
    exposed_semispan_ft: float
    exposed_root_chord_ft: float
    body_width_at_wing_ft: float
    wing_height_ft: float
    wing_ac_x_ft: float
    x_cg_ft: float
    z_cg_ft: float
    nose_x_ft: float
    body_length_ft: float
    body_x_ft: np.ndarray
    body_depth_ft: np.ndarray
    htail_root_chord_ft: float
    htail_tip_chord_ft: float
    htail_area_ft2: float
    htail_tan_half_chord: float
    htail_kappa: float
    htail_ac_x_ft: float
    htail_ac_z_ft: float
    fin_area_ft2: float
    fin_span_ft: float
    fin_taper: float
    fin_tan_le: float
    fin_ac_x_ft: float
    fin_ac_z_ft: float
    fin_exposed_span_ft: float
    fin_exposed_root_chord_ft: float
    fin_root_le_x_ft: float
    aileron_eta: tuple
    aileron_chord_fraction: float
    rudder_chord_fraction: float
    rudder_span_fraction: float

    # --- the wing --------------------------------------------------------------------------
    @property
    def aspect_ratio(self) -> float:
        """A = b^2/S."""
        return self.b_ft ** 2 / self.S_ft2

    def tan_sweep(self, chord_fraction: float) -> float:
        """tan of the sweep of the wing's line at ``chord_fraction`` of the chord (Datcom 2.2.2-1).

        Parameters
        ----------
        chord_fraction : float
            The fraction of the chord whose line's sweep is meant (0 the leading edge, 0.25 the
            quarter chord).
        """
        return self.tan_le - 4.0 * chord_fraction / self.aspect_ratio * (1 - self.taper) / (1 + self.taper)

    @property
    def sweep_c4_deg(self) -> float:
        """Lambda_c/4 [deg] of the planform (34.5 deg; the thesis rounds it to 34)."""
        return math.degrees(math.atan(self.tan_sweep(0.25)))

    @property
    def sweep_c2_deg(self) -> float:
        """Lambda_c/2 [deg]."""
        return math.degrees(math.atan(self.tan_sweep(0.5)))

    @property
    def tip_chord_ft(self) -> float:
        return self.root_chord_ft * self.taper

    @property
    def exposed_taper(self) -> float:
        """The exposed panel's taper ratio c_t/c_re."""
        return self.tip_chord_ft / self.exposed_root_chord_ft

    @property
    def exposed_area_ft2(self) -> float:
        return (self.exposed_root_chord_ft + self.tip_chord_ft) * self.exposed_semispan_ft

    @property
    def exposed_aspect_ratio(self) -> float:
        """A_e = b_e^2/S_e."""
        return (2 * self.exposed_semispan_ft) ** 2 / self.exposed_area_ft2

    @property
    def exposed_mac_ft(self) -> float:
        """The exposed panel's mean aerodynamic chord."""
        lam = self.exposed_taper
        return 2.0 / 3.0 * self.exposed_root_chord_ft * (1 + lam + lam ** 2) / (1 + lam)

    @property
    def xbar_over_cbar(self) -> float:
        """x-bar/c-bar: the CG to the wing's a.c., aft positive, over the exposed MAC (Datcom
        7.1.2.3 and 7.1.3.3 as Digital Datcom normalizes it)."""
        return (self.wing_ac_x_ft - self.x_cg_ft) / self.exposed_mac_ft

    @property
    def wing_above_cg_ft(self) -> float:
        """z = the wing root chord plane above the CG (Datcom 7.1.2.2's dihedral factor)."""
        return self.wing_height_ft - self.z_cg_ft

    @property
    def le_offset_ft(self) -> float:
        """The exposed root's leading edge aft of the apex: (d/2) tan(Lambda_LE) cos(i_w)."""
        return 0.5 * self.body_width_at_wing_ft * self.tan_le * math.cos(math.radians(self.incidence_deg))

    @property
    def exposed_root_height_ft(self) -> float:
        """z of Datcom 5.2.1.1: the exposed root's quarter chord below the FDL (positive down),
        with the incidence and the anhedral's drop across the body's half-width."""
        i, g = math.radians(self.incidence_deg), math.radians(self.dihedral_deg)
        return (-self.wing_height_ft + (self.exposed_root_chord_ft / 4 + self.le_offset_ft) * math.sin(i)
                - 0.5 * self.body_width_at_wing_ft * math.tan(g))

    @property
    def root_height_ft(self) -> float:
        """z_w of Datcom 5.2.2.1: the root chord's quarter chord below the FDL (positive down)."""
        return -self.wing_height_ft + self.root_chord_ft / 4 * math.sin(math.radians(self.incidence_deg))

    @property
    def tip_half_chord_from_nose_ft(self) -> float:
        """l_f of Datcom 5.2.2.1: the nose to the half chord of the tip chord."""
        return (-self.nose_x_ft + self.le_offset_ft + self.exposed_semispan_ft * self.tan_le
                + self.tip_chord_ft / 2)

    # --- the body --------------------------------------------------------------------------
    def depth_at_ft(self, x_from_nose_ft: float) -> float:
        """The body's depth [ft] at a station from the nose (linear between profile points).

        Parameters
        ----------
        x_from_nose_ft : float
            Station aft of the nose [ft].
        """
        return float(np.interp(x_from_nose_ft, self.body_x_ft, self.body_depth_ft))

    @property
    def body_side_area_ft2(self) -> float:
        """S_Bs, the body's side projection: the profile's integral."""
        return float(np.trapezoid(self.body_depth_ft, self.body_x_ft))

    @property
    def body_max_depth_ft(self) -> float:
        """The largest depth (on a circular body also the largest width): 2 R_max."""
        return float(self.body_depth_ft.max())

    @property
    def body_areas_ft2(self) -> np.ndarray:
        return math.pi / 4 * self.body_depth_ft ** 2

    @property
    def fineness_ratio(self) -> float:
        """l_B/d, d the diameter of the largest cross-section."""
        return self.body_length_ft / self.body_max_depth_ft

    @property
    def body_s0_ft2(self) -> float:
        """S_0, the cross-section at Datcom 4.2.1.1's x_0 (:func:`body_x0_ft`)."""
        _, x0 = body_x0_ft(self.body_x_ft, self.body_areas_ft2)
        return float(np.interp(x0, self.body_x_ft, self.body_areas_ft2))

    @property
    def fin_root_depth_ft(self) -> float:
        """2 r_1: the body's depth under the exposed fin's root quarter chord."""
        x = self.fin_root_le_x_ft + self.fin_exposed_root_chord_ft / 4 - self.nose_x_ft
        return self.depth_at_ft(x)

    @property
    def wing_root_depth_ft(self) -> float:
        """The body's depth under the exposed wing root's quarter chord (to meet d)."""
        x = self.le_offset_ft + self.exposed_root_chord_ft / 4 - self.nose_x_ft
        return self.depth_at_ft(x)

    # --- the tailplane ---------------------------------------------------------------------
    @property
    def htail_semispan_ft(self) -> float:
        return self.htail_area_ft2 / (self.htail_root_chord_ft + self.htail_tip_chord_ft)

    @property
    def htail_aspect_ratio(self) -> float:
        return (2 * self.htail_semispan_ft) ** 2 / self.htail_area_ft2

    @property
    def htail_tan_le(self) -> float:
        return self.htail_tan_half_chord + (self.htail_root_chord_ft - self.htail_tip_chord_ft) / (2 * self.htail_semispan_ft)

    def htail_tan_sweep(self, chord_fraction: float) -> float:
        """tan of the sweep of the tailplane's line at ``chord_fraction`` of the chord.

        Parameters
        ----------
        chord_fraction : float
            The fraction of the chord whose line's sweep is meant.
        """
        lam = self.htail_tip_chord_ft / self.htail_root_chord_ft
        return self.htail_tan_le - 4.0 * chord_fraction / self.htail_aspect_ratio * (1 - lam) / (1 + lam)

    @property
    def htail_exposed_semispan_ft(self) -> float:
        """The exposed tailplane: outboard of the body's half-depth at its a.c."""
        return self.htail_semispan_ft - 0.5 * self.depth_at_ft(self.htail_ac_x_ft - self.nose_x_ft)

    @property
    def htail_exposed_taper(self) -> float:
        s, e = self.htail_semispan_ft, self.htail_exposed_semispan_ft
        c_root_e = self.htail_root_chord_ft - (self.htail_root_chord_ft - self.htail_tip_chord_ft) * (s - e) / s
        return self.htail_tip_chord_ft / c_root_e


def geometry(fdm) -> Geometry:
    """The model's geometry for Datcom's methods, from a loaded P.1127.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded P.1127 (:func:`pyanalysis.model.load_fdm`), after one evaluation.

    Returns
    -------
    Geometry

    Raises
    ------
    ModelFileError
        If the profile does not start at the nose or its stations do not increase.
    """
    fdm.run_ic()
    g = fdm.get_property_value
    ft = 1.0 / IN_PER_FT
    b = g("metrics/bw-ft")
    cr = g("geometry/wing-root-chord-in") * ft
    lam = g("geometry/wing-taper-ratio")
    sspne = exposed_semispan_ft(cr, lam, b / 2, g("geometry/wing-exposed-area-ft2"))
    c_re = cr * (1 - (1 - lam) * (b / 2 - sspne) / (b / 2))
    l_B = g("geometry/fuselage-length-in") * ft
    _, fr, depth = xml_table("geometry/fuselage-depth-in")
    if fr[0] != 0.0 or np.any(np.diff(fr) <= 0):
        raise ModelFileError("geometry/fuselage-depth-in: its stations must start at 0 (the nose) and increase")
    fin_cr_e = g("aero/fin-exposed-root-chord-in") * ft
    return Geometry(
        S_ft2=g("metrics/Sw-sqft"), b_ft=b, cbar_ft=g("metrics/cbarw-ft"), root_chord_ft=cr, taper=lam,
        tan_le=g("geometry/wing-tan-le-sweep"), dihedral_deg=g("geometry/wing-dihedral-deg"),
        incidence_deg=g("metrics/iw-deg"), thickness=g("geometry/wing-thickness-ratio"),
        kappa=g("aero/wing-section-lift-slope-per-rad") / (2 * math.pi), exposed_semispan_ft=sspne, exposed_root_chord_ft=c_re,
        body_width_at_wing_ft=b - 2 * sspne, wing_height_ft=g("geometry/wing-root-height-in") * ft,
        wing_ac_x_ft=g("geometry/wing-ac-x-over-root-chord") * cr,
        x_cg_ft=g("inertia/cg-x-in") * ft, z_cg_ft=g("inertia/cg-z-in") * ft,
        nose_x_ft=g("geometry/fuselage-nose-x-in") * ft, body_length_ft=l_B,
        body_x_ft=np.asarray(fr) * l_B, body_depth_ft=np.asarray(depth) * ft,
        htail_root_chord_ft=g("geometry/htail-root-chord-in") * ft, htail_tip_chord_ft=g("geometry/htail-tip-chord-in") * ft,
        htail_area_ft2=g("metrics/Sh-sqft"), htail_tan_half_chord=g("geometry/htail-tan-half-chord-sweep"),
        htail_kappa=g("aero/htail-section-lift-slope-per-rad") / (2 * math.pi),
        htail_ac_x_ft=g("external_reactions/tail-lift-z/location-x-in") * ft,
        htail_ac_z_ft=g("external_reactions/tail-lift-z/location-z-in") * ft,
        fin_area_ft2=g("aero/fin-panel-area-ft2"), fin_span_ft=g("aero/fin-panel-span-in") * ft,
        fin_taper=g("aero/fin-panel-taper-ratio"), fin_tan_le=g("aero/fin-tan-le-sweep"),
        fin_ac_x_ft=g("external_reactions/fin-side-force/location-x-in") * ft,
        fin_ac_z_ft=g("external_reactions/fin-side-force/location-z-in") * ft,
        fin_exposed_span_ft=g("geometry/fin-exposed-span-in") * ft, fin_exposed_root_chord_ft=fin_cr_e,
        fin_root_le_x_ft=g("geometry/fin-root-le-x-in") * ft,
        aileron_eta=(g("geometry/aileron-inboard-span-fraction"), g("geometry/aileron-outboard-span-fraction")),
        aileron_chord_fraction=g("geometry/aileron-chord-fraction"),
        rudder_chord_fraction=g("geometry/rudder-chord-fraction"),
        rudder_span_fraction=g("geometry/rudder-span-fraction"),
    )
