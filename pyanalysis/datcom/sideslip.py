"""Datcom's derivatives in sideslip of the body, the wing and the wing-body (Datcom 4.2.1.1,
5.1.1.1, 5.1.2.1, 5.1.3.1, 5.2.1.1, 5.2.2.1, 5.2.3.1), subsonic, as Digital Datcom evaluates them.

Each function returns a coefficient per rad, on the model's S and b, in Datcom's (stability)
axes about the CG. The charts are :mod:`pyanalysis.datcom.charts`; the geometry
:class:`pyanalysis.datcom.geometry.Geometry`. Where Digital Datcom's evaluation departs from
what the method's equation says, the docstring says which one is followed and why; the list
is in docs/validation.md ("Datcom's methods").
"""

from __future__ import annotations

import math

from . import charts as ch
from .geometry import REFERENCE_STATIONS, Geometry
from ..errors import InputError

__all__ = ["beta_factor", "swept_mach_parameter", "body_kn", "body_krl", "cnbeta_body", "cybeta_body", "interference_ki", "cybeta_wing",
           "clbeta_per_cl", "clbeta_zero_lift", "cnbeta_wing_per_cl2", "PER_DEG"]

PER_DEG = 180.0 / math.pi
"""Datcom's charts are per degree of sideslip: times this, per rad."""


def beta_factor(mach: float) -> float:
    """beta = sqrt(1 - M^2), subsonic.

    Parameters
    ----------
    mach : float
        Mach number (subsonic).
    """
    if not 0.0 <= mach < 1.0:
        raise InputError(f"Mach {mach} is outside Datcom's subsonic methods (0 <= M < 1)")
    return math.sqrt(1.0 - mach * mach)


def swept_mach_parameter(g: Geometry, mach: float) -> tuple[float, float]:
    """The quarter-chord sweep L [rad] and B = sqrt(1 - M^2 cos^2 L), the Mach parameter of
    Datcom's compressibility factors of the swept wing (5.1.3.1, 7.1.2.1, 7.1.2.3, 7.1.3.2).

    Parameters
    ----------
    g : Geometry
        The model's geometry (:func:`pyanalysis.datcom.geometry.geometry`).
    mach : float
        Mach number (subsonic).
    """
    L = math.radians(g.sweep_c4_deg)
    return L, math.sqrt(1 - (mach * math.cos(L)) ** 2)


def body_kn(g: Geometry) -> float:
    """K_N, the empirical factor of the body's yawing moment in sideslip (Datcom Fig.
    5.2.3.1-8) at the body's l_B^2/S_Bs, the CG's x_m/l_B, sqrt(h_1/h_2) and h/w (1: circular
    sections), as Digital Datcom reads the chart's three stages.

    Parameters
    ----------
    g : Geometry
        The model's geometry (:func:`pyanalysis.datcom.geometry.geometry`).
    """
    l_B = g.body_length_ft
    h1, h2 = (g.depth_at_ft(f * l_B) for f in REFERENCE_STATIONS)
    p_a = ch.FIG_5_2_3_1_8A(l_B ** 2 / g.body_side_area_ft2, (g.x_cg_ft - g.nose_x_ft) / l_B)
    p_b = ch.FIG_5_2_3_1_8B(math.sqrt(h1 / h2), p_a)
    return ch.FIG_5_2_3_1_8C(1.0, p_b)


def body_krl(reynolds_length: float) -> float:
    """K_Rl, the Reynolds-number factor of the body's yawing moment (Datcom Fig. 5.2.3.1-9), as
    Digital Datcom fits the chart: 1 + ln(Re_l/10^6)/4.86, Re_l on the body length; held at 1
    below the chart's first value, Re_l = 10^6 (Digital Datcom extends the fit below it, where
    it falls under 1 and, at Re_l -> 0, without bound; the model flies through Re_l = 0 in the
    hover, where the body term vanishes with the dynamic pressure).

    Parameters
    ----------
    reynolds_length : float
        Reynolds number on the body length.
    """
    if reynolds_length <= 1e6:
        return 1.0
    return 1.0 + math.log(reynolds_length / 1e6) / 4.86


def cnbeta_body(g: Geometry, reynolds_length: float) -> float:
    """The body's C_n_beta [per rad], Datcom 5.2.3.1: -57.3 K_N K_Rl (S_Bs/S)(l_B/b).

    This is what Digital Datcom prints as the WING-BODY configuration's CNB (its BODY ALONE
    CNB is another quantity: -C_m_alpha,B c-bar/b, the body's pitch-yaw analogy).

    Parameters
    ----------
    g : Geometry
        The model's geometry (:func:`pyanalysis.datcom.geometry.geometry`).
    reynolds_length : float
        Reynolds number on the body length.
    """
    return (-PER_DEG * body_kn(g) * body_krl(reynolds_length) * g.body_side_area_ft2 / g.S_ft2
            * g.body_length_ft / g.b_ft)


def interference_ki(g: Geometry) -> float:
    """K_i, the wing-body interference factor of the body's side force (Datcom Fig. 5.2.1.1-6),
    at 2z/d, z the exposed root's quarter chord below the body centreline (a high wing:
    negative): the chart's two straight lines, 1 + 0.49 (2z/d) below, 1 - 0.85 (2z/d) above.

    Parameters
    ----------
    g : Geometry
        The model's geometry (:func:`pyanalysis.datcom.geometry.geometry`).
    """
    zeta = 2.0 * g.exposed_root_height_ft / g.body_width_at_wing_ft
    return 1.0 + 0.49 * zeta if zeta >= 0 else 1.0 - 0.85 * zeta


def cybeta_body(g: Geometry) -> float:
    """The body's side force in the wing's presence [per rad], Datcom 5.2.1.1:
    K_i (C_Y_beta)_B, (C_Y_beta)_B = -(C_N_alpha)_B = -2 (k_2 - k_1) S_0/S (Datcom 4.2.1.1;
    k_2 - k_1 from Fig. 4.2.1.1-20 at the fineness ratio).

    Parameters
    ----------
    g : Geometry
        The model's geometry (:func:`pyanalysis.datcom.geometry.geometry`).
    """
    k21 = ch.FIG_4_2_1_1_20(g.fineness_ratio)
    return -interference_ki(g) * 2.0 * k21 * g.body_s0_ft2 / g.S_ft2


def cybeta_wing(g: Geometry) -> float:
    """The wing's side force in sideslip [per rad], Datcom 5.1.1.1's dihedral term,
    -0.0001 |Gamma| per deg (Gamma in deg). Its C_L^2 term Digital Datcom leaves out of the
    wing-body (and it is under 0.001 per rad here): left out.

    Parameters
    ----------
    g : Geometry
        The model's geometry (:func:`pyanalysis.datcom.geometry.geometry`).
    """
    return -0.0001 * abs(g.dihedral_deg) * PER_DEG


def _mach_sweep(g: Geometry, mach: float) -> tuple[float, float]:
    c2 = math.cos(math.radians(g.sweep_c2_deg))
    return g.aspect_ratio / c2, mach * c2


def clbeta_per_cl(g: Geometry, mach: float) -> float:
    """The wing-body's C_l_beta per unit of its C_L [per rad], Datcom 5.1.2.1 with 5.2.2.1's
    fuselage factor: (C_l_beta/C_L)_Lambda_c/2 K_M_Lambda K_f + (C_l_beta/C_L)_A (Figs.
    5.1.2.1-27, -28a, -28b, 5.2.2.1-26; the planform's taper, not the exposed panel's, as
    Digital Datcom takes it).

    Parameters
    ----------
    g : Geometry
        The model's geometry (:func:`pyanalysis.datcom.geometry.geometry`).
    mach : float
        Mach number (subsonic).
    """
    a_cos, m_cos = _mach_sweep(g, mach)
    A = g.aspect_ratio
    sweep = ch.FIG_5_1_2_1_27(g.taper, A, abs(g.sweep_c2_deg)) * ch.FIG_5_1_2_1_28A(a_cos, m_cos) \
        * ch.FIG_5_2_2_1_26(a_cos, g.tip_half_chord_from_nose_ft / g.b_ft)
    return (sweep + ch.FIG_5_1_2_1_28B(g.taper, A)) * PER_DEG


def clbeta_zero_lift(g: Geometry, mach: float) -> float:
    """The wing-body's C_l_beta at zero lift [per rad]: the uniform dihedral, Gamma (C_l_beta/Gamma)
    K_M_Gamma (Datcom 5.1.2.1, Figs. 5.1.2.1-29 and -30a), the body-induced dihedral Gamma
    Delta C_l_beta/Gamma and the wing height (Delta C_l_beta)_z_w = 1.2 sqrt(A)(z_w/b)(2 d/b)
    (Datcom 5.2.2.1), d the body's width at the wing.

    Delta C_l_beta/Gamma = -0.0005 sqrt(A) (d/b)^2 per deg^2 as Digital Datcom evaluates it
    (its code takes sqrt(A); a reading of Datcom's equation with A would make the term 1.7
    times larger: docs/validation.md).

    Parameters
    ----------
    g : Geometry
        The model's geometry (:func:`pyanalysis.datcom.geometry.geometry`).
    mach : float
        Mach number (subsonic).
    """
    a_cos, m_cos = _mach_sweep(g, mach)
    A, gam, b = g.aspect_ratio, g.dihedral_deg, g.b_ft
    d = g.body_width_at_wing_ft
    dihedral = gam * ch.FIG_5_1_2_1_29(g.taper, abs(g.sweep_c2_deg), A) * ch.FIG_5_1_2_1_30A(a_cos, m_cos)
    body_dihedral = gam * -0.0005 * math.sqrt(A) * (d / b) ** 2
    height = 1.2 * math.sqrt(A) / PER_DEG * (g.root_height_ft / b) * (2 * d / b)
    return (dihedral + body_dihedral + height) * PER_DEG


def cnbeta_wing_per_cl2(g: Geometry, mach: float) -> float:
    """The wing's C_n_beta per unit of its C_L squared [per rad], Datcom 5.1.3.1 (eq.
    5.1.3.1-a), L = Lambda_c/4, x-bar the CG to the wing's a.c. over c-bar (aft positive):
    1/(4 pi A) - tan L/(pi A (A + 4 cos L)) (cos L - A/2 - A^2/(8 cos L) + 6 x-bar sin L/A),
    with its Mach factor. Digital Datcom evaluates it with another x-bar (the wing alone's
    C_m/C_N over c-bar in ft) and the exposed area, and leaves it out of the configuration's
    C_n_beta; the equation is followed here (it is under 0.01 per rad at the wing's C_L).

    Parameters
    ----------
    g : Geometry
        The model's geometry (:func:`pyanalysis.datcom.geometry.geometry`).
    mach : float
        Mach number (subsonic).
    """
    A = g.aspect_ratio
    L, B = swept_mach_parameter(g, mach)
    cL, sL, tL = math.cos(L), math.sin(L), math.tan(L)
    xbar = (g.wing_ac_x_ft - g.x_cg_ft) / g.cbar_ft
    low = 1 / (4 * math.pi * A) - tL / (math.pi * A * (A + 4 * cL)) * (cL - A / 2 - A * A / (8 * cL) + 6 * xbar * sL / A)
    f_m = (A + 4 * cL) / (A * B + 4 * cL) * (A * A * B * B + 4 * A * B * cL - 8 * cL * cL) / (A * A + 4 * A * cL - 8 * cL * cL)
    return f_m * low
