"""Datcom's roll- and yaw-rate derivatives of the wing and of the tails (Datcom 7.1.2.1-3,
7.1.3.2-3, 7.4.2.2), subsonic, as Digital Datcom evaluates them.

Each is per rad of p b/(2V) or r b/(2V), in Datcom's (stability) axes about the CG, on the
model's S and b. The wing's terms that scale with its lift are given per unit C_L (or C_L^2)
of the wing alone, the factor the model multiplies by its own lift (App. A) in flight; the
charts are :mod:`pyanalysis.datcom.charts`.

Digital Datcom's choices followed (docs/validation.md, "Datcom's methods"): the exposed
panel's taper ratio in the wing charts of 7.1.2 and 7.1.3.3, the exposed panel's aspect ratio
and taper in 7.1.3.2, x-bar over the exposed panel's MAC. The fin's rate terms (7.4.2.1-3,
7.4.3.2-3) are the fin's side force at its own station in the local sidewash (the model's
``fin-side-force``), so they are not here.
"""

from __future__ import annotations

import math

from . import charts as ch
from .geometry import Geometry
from .sideslip import beta_factor, swept_mach_parameter

__all__ = ["sweep_beta_deg", "clp_zero_lift", "dihedral_factor", "clp_drag_per_cl2", "clp_htail", "cyp_per_cl",
           "cyp_dihedral", "cnp_per_cl", "clr_per_cl", "clr_dihedral", "cnr_per_cl2", "cnr_per_cd0"]


def sweep_beta_deg(tan_c4: float, mach: float) -> float:
    """Lambda_beta = atan(tan(Lambda_c/4)/beta) [deg], the compressible sweep of the charts.

    Parameters
    ----------
    tan_c4 : float
        tan(Lambda_c/4).
    mach : float
        Mach number (subsonic).
    """
    return math.degrees(math.atan(tan_c4 / beta_factor(mach)))


def clp_zero_lift(g: Geometry, mach: float, dihedral: bool = True) -> float:
    """The wing's roll damping at C_L = 0 [per rad], Datcom 7.1.2.2: (beta C_l_p/kappa)(kappa/beta)
    (Fig. 7.1.2.2-20 at beta A/kappa, Lambda_beta and the exposed taper), times the dihedral
    factor (:func:`dihedral_factor`) unless ``dihedral`` is False.

    Parameters
    ----------
    g : Geometry
        The model's geometry (:func:`pyanalysis.datcom.geometry.geometry`).
    mach : float
        Mach number (subsonic).
    dihedral : bool
        Include the dihedral factor.
    """
    beta = beta_factor(mach)
    lam_b = sweep_beta_deg(g.tan_sweep(0.25), mach)
    value = ch.FIG_7_1_2_2_20(g.exposed_taper, beta * g.aspect_ratio / g.kappa, lam_b) * g.kappa / beta
    return value * (dihedral_factor(g) if dihedral else 1.0)


def dihedral_factor(g: Geometry) -> float:
    """(C_l_p)_Gamma/(C_l_p)_Gamma=0 = 1 - 4 (z/b) sin Gamma + 12 (z/b)^2 sin^2 Gamma (Datcom
    7.1.2.2), z the wing root chord plane above the CG.

    Parameters
    ----------
    g : Geometry
        The model's geometry (:func:`pyanalysis.datcom.geometry.geometry`).
    """
    zb, s = g.wing_above_cg_ft / g.b_ft, math.sin(math.radians(g.dihedral_deg))
    return 1.0 - 4.0 * zb * s + 12.0 * zb * zb * s * s


def clp_drag_per_cl2(g: Geometry) -> float:
    """(Delta C_l_p)_drag/C_L^2 [per rad], Datcom 7.1.2.2, Fig. 7.1.2.2-24 at Lambda_c/4 and A; the
    term is this times the wing's C_L^2, less its zero-lift drag over 8.

    Parameters
    ----------
    g : Geometry
        The model's geometry (:func:`pyanalysis.datcom.geometry.geometry`).
    """
    return ch.FIG_7_1_2_2_24(g.sweep_c4_deg, g.aspect_ratio)


def clp_htail(g: Geometry, mach: float) -> float:
    """The tailplane's roll damping on the wing's S and b [per rad], Datcom 7.4.2.2: half its own
    (7.1.2.2 on the tailplane at zero lift) times (S_h/S)(b_h/b)^2, halved as Digital Datcom
    halves it when b_w/b_h >= 1.5.

    Parameters
    ----------
    g : Geometry
        The model's geometry (:func:`pyanalysis.datcom.geometry.geometry`).
    mach : float
        Mach number (subsonic).
    """
    beta = beta_factor(mach)
    A_h = g.htail_aspect_ratio
    lam_e = g.htail_exposed_taper
    clp = ch.FIG_7_1_2_2_20(lam_e, beta * A_h / g.htail_kappa, sweep_beta_deg(g.htail_tan_sweep(0.25), mach)) \
        * g.htail_kappa / beta
    b_h = 2 * g.htail_semispan_ft
    share = (0.5 if g.b_ft / b_h >= 1.5 else 1.0)
    return share * clp * g.htail_area_ft2 / g.S_ft2 * (b_h / g.b_ft) ** 2


def _compressibility(A: float, B: float, cL: float, which: str, tL: float = 0.0) -> float:
    if which == "Yp":
        return (A + 4 * cL) / (A * B + 4 * cL) * (A * B + cL) / (A + cL)
    if which == "np":
        return ((A + 4 * cL) / (A * B + 4 * cL) * (A * B + 0.5 * (A * B + cL) * tL * tL)
                / (A + 0.5 * (A + cL) * tL * tL))
    raise ValueError(which)


def cyp_per_cl(g: Geometry, mach: float) -> float:
    """The wing's C_Y_p per unit C_L at small lift [per rad], Datcom 7.1.2.1: (C_Y_p/C_L) at C_L = 0,
    M = 0 (the three stages of Fig. 7.1.2.1-9: A, Lambda_c/4, the exposed taper) times its Mach
    factor (A + 4 cos L)/(A B + 4 cos L) (A B + cos L)/(A + cos L), B = sqrt(1 - M^2 cos^2 L).
    The empirical factor K that multiplies it is the model's (its drag polar).

    Parameters
    ----------
    g : Geometry
        The model's geometry (:func:`pyanalysis.datcom.geometry.geometry`).
    mach : float
        Mach number (subsonic).
    """
    A = g.aspect_ratio
    L, B = swept_mach_parameter(g, mach)
    u1 = ch.FIG_7_1_2_1_9A(A)
    u2 = ch.FIG_7_1_2_1_9B(g.sweep_c4_deg, u1)
    low = ch.FIG_7_1_2_1_9C(g.exposed_taper, u2)
    return _compressibility(A, B, math.cos(L), "Yp") * low


def cyp_dihedral(g: Geometry, mach: float) -> float:
    """The wing's C_Y_p from its dihedral [per rad], Datcom 7.1.2.1: 3 sin Gamma (1 - 4 (z/b) sin
    Gamma)(C_l_p)_Gamma=0,C_L=0.

    Parameters
    ----------
    g : Geometry
        The model's geometry (:func:`pyanalysis.datcom.geometry.geometry`).
    mach : float
        Mach number (subsonic).
    """
    s = math.sin(math.radians(g.dihedral_deg))
    return 3.0 * s * (1.0 - 4.0 * g.wing_above_cg_ft / g.b_ft * s) * clp_zero_lift(g, mach, dihedral=False)


def cnp_per_cl(g: Geometry, mach: float) -> float:
    """The wing's C_n_p per unit C_L [per rad], Datcom 7.1.2.3: (C_n_p/C_L) at C_L = 0, M = 0,
    -(1/6) [A + 6 (A + cos L)(x-bar tan L/A + tan^2 L/12)]/(A + 4 cos L) (x-bar over the exposed
    MAC), times its Mach factor. The term (K - 1) C_l_p tan(alpha - alpha_0) is the model's (it
    vanishes where its drag polar gives K = 1).

    Parameters
    ----------
    g : Geometry
        The model's geometry (:func:`pyanalysis.datcom.geometry.geometry`).
    mach : float
        Mach number (subsonic).
    """
    A = g.aspect_ratio
    L, B = swept_mach_parameter(g, mach)
    cL, tL = math.cos(L), math.tan(L)
    x = g.xbar_over_cbar
    low = -(A + 6 * (A + cL) * (x * tL / A + tL * tL / 12)) / (6 * (A + 4 * cL))
    return _compressibility(A, B, cL, "np", tL) * low


def clr_per_cl(g: Geometry, mach: float) -> float:
    """The wing's C_l_r per unit C_L [per rad], Datcom 7.1.3.2: (C_l_r/C_L) at C_L = 0, M = 0 from
    Fig. 7.1.3.2-10 (its first stage at the exposed panel's A and taper, then the sweep line at
    Lambda_c/4), times its Mach factor (the exposed A).

    Parameters
    ----------
    g : Geometry
        The model's geometry (:func:`pyanalysis.datcom.geometry.geometry`).
    mach : float
        Mach number (subsonic).
    """
    A = g.exposed_aspect_ratio
    L, B = swept_mach_parameter(g, mach)
    cL, tL = math.cos(L), math.tan(L)
    u = ch.FIG_7_1_3_2_10A(g.exposed_taper, A)
    low = ch.FIG_7_1_3_2_10B(0.0, g.sweep_c4_deg) + ch.FIG_7_1_3_2_10B(1.0, g.sweep_c4_deg) * u
    num = 1 + A * (1 - B * B) / (2 * B * (A * B + 2 * cL)) + (A * B + 2 * cL) / (A * B + 4 * cL) * tL * tL / 8
    den = 1 + (A + 2 * cL) / (A + 4 * cL) * tL * tL / 8
    return num / den * low


def clr_dihedral(g: Geometry) -> float:
    """The wing's C_l_r from its dihedral [per rad], Datcom 7.1.3.2: Gamma pi A sin L/(12 (A + 4 cos
    L)), Gamma in rad, the exposed A.

    Parameters
    ----------
    g : Geometry
        The model's geometry (:func:`pyanalysis.datcom.geometry.geometry`).
    """
    A = g.exposed_aspect_ratio
    L = math.radians(g.sweep_c4_deg)
    return math.radians(g.dihedral_deg) * math.pi * A * math.sin(L) / (12 * (A + 4 * math.cos(L)))


def cnr_per_cl2(g: Geometry) -> float:
    """The wing's C_n_r per unit C_L^2 [per rad], Datcom 7.1.3.3, Fig. 7.1.3.3-6 (its first stage at
    x-bar/c-bar, Lambda_c/4 and A, then the exposed taper).

    Parameters
    ----------
    g : Geometry
        The model's geometry (:func:`pyanalysis.datcom.geometry.geometry`).
    """
    u6 = ch.FIG_7_1_3_3_6(g.xbar_over_cbar, g.sweep_c4_deg, g.aspect_ratio)
    return ch.FIG_7_1_3_3_6D(g.exposed_taper, u6)


def cnr_per_cd0(g: Geometry) -> float:
    """The wing's C_n_r per unit of its profile drag [per rad], Datcom 7.1.3.3, Fig. 7.1.3.3-7 at
    x-bar/c-bar, |Lambda_c/4| and A; the profile drag is the wing's C_D less C_L^2/(pi A).

    Parameters
    ----------
    g : Geometry
        The model's geometry (:func:`pyanalysis.datcom.geometry.geometry`).
    """
    return ch.FIG_7_1_3_3_7(g.xbar_over_cbar, abs(g.sweep_c4_deg), g.aspect_ratio)
