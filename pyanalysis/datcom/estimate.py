"""The P.1127's lateral-directional Datcom estimates, and the block of the XML that carries them.

:func:`estimates` evaluates every method of :mod:`~pyanalysis.datcom.sideslip`,
:mod:`~pyanalysis.datcom.rates` and :mod:`~pyanalysis.datcom.controls` on the model's geometry
(:func:`pyanalysis.datcom.geometry.geometry`): constants, and tables against Mach where a
chart reads it (its beta). :func:`xml_block` writes them as the generated block of
aircraft/P1127/P1127-aerodynamics.xml, between ``<!-- datcom:begin -->`` and
``<!-- datcom:end -->``; the hand-written functions around it multiply them by the model's own
lift, drag, Reynolds number and rates (App. A's lift and drag govern, as the thesis's
longitudinal does). ``python -m pyanalysis datcom-xml`` rewrites the block;
``tests/test_datcom_estimate.py`` checks that the committed block is this module's.
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import InputError, ModelFileError
from ..model.files import jsbsim_root, xml_table
from ..model.state import load_fdm
from . import controls, rates, sideslip
from .geometry import Geometry, geometry

__all__ = ["MACH_GRID", "Estimates", "estimates", "xml_block", "write_xml", "empirical_k", "BEGIN", "END"]

MACH_GRID = (0.0, 0.1, 0.2, 0.3, 0.4, 0.5)
"""Mach numbers the Mach-dependent estimates are tabulated at (the model flies to about M 0.36;
JSBSim holds the end values beyond)."""

BEGIN, END = "<!-- datcom:begin", "<!-- datcom:end -->"


@dataclass(frozen=True)
class Estimates:
    """The estimates, per rad, Datcom's (stability) axes, on S and b (see :func:`estimates`)."""

    constants: dict
    """name -> (value, description)."""
    mach_tables: dict
    """name -> (values at MACH_GRID, description)."""
    other_tables: dict
    """name -> (independent property, breakpoints, values, description)."""


def empirical_k(alpha_w_deg: np.ndarray, cl: np.ndarray, cdi: np.ndarray, aspect_ratio: float) -> tuple:
    """Datcom 7.1.2.1 and 7.1.2.3's empirical factor K on a tabulated drag polar:
    [d(C_L tan a')/da - d(C_D - C_D0)/da]/[d(C_L tan a')/da - d(C_L^2/(pi A))/da], a' the angle
    from zero lift, on each segment of the table (the polar is linear between its points, as
    JSBSim reads it), at the segment's middle. 1 where the induced drag is C_L^2/(pi A) at both
    ends of a segment (leading-edge suction kept): App. A's Tables A-2 and A-3 inside
    |alpha_w| <= 6 deg; 1 also where the lift is nil (Digital Datcom's rule).

    Parameters
    ----------
    alpha_w_deg, cl, cdi : ndarray
        The polar: wing angle [deg] from zero lift, lift coefficient, induced (lift-dependent)
        drag coefficient.
    aspect_ratio : float

    Returns
    -------
    alpha_mid_deg, k : ndarray
        The segments' middles and K there.
    """
    a = np.radians(np.asarray(alpha_w_deg, dtype=float))
    cl, cdi = np.asarray(cl, dtype=float), np.asarray(cdi, dtype=float)
    mid = 0.5 * (a[1:] + a[:-1])
    da = np.diff(a)
    slope_cl = np.diff(cl) / da
    cl_mid = 0.5 * (cl[1:] + cl[:-1])
    d_cdi = np.diff(cdi) / da
    d_ell = np.diff(cl * cl) / da / (math.pi * aspect_ratio)
    d_lift = slope_cl * np.tan(mid) + cl_mid / np.cos(mid) ** 2
    elliptic = np.isclose(cdi, cl * cl / (math.pi * aspect_ratio), rtol=0.02, atol=2e-4)
    k = np.where(elliptic[1:] & elliptic[:-1], 1.0, (d_lift - d_cdi) / (d_lift - d_ell))
    k = np.where(np.abs(cl_mid) < 1e-9, 1.0, k)
    return np.degrees(mid), k


def _polar_k(fdm, flaps: int) -> tuple[np.ndarray, np.ndarray]:
    """K on App. A's polar (Table A-2, flaps up; A-3, flaps 50), with the tables' own lift
    coefficient, a_WB alpha_w (their C_L column), so that the polar is one polar."""
    name = "aero/cdi-wb-flaps0" if flaps == 0 else "aero/cdi-wb-flaps50"
    _, aw, cdi = xml_table(name)
    g = fdm.get_property_value
    a_wb = g("aero/a-wb-flaps0-per-rad") if flaps == 0 else g("aero/a-wb-flaps50-per-rad")
    A = g("metrics/bw-ft") ** 2 / g("metrics/Sw-sqft")
    return empirical_k(aw, a_wb * np.radians(aw), cdi, A)


def estimates(g: Geometry, fdm) -> Estimates:
    """Every Datcom estimate the model's lateral-directional aerodynamics read.

    Parameters
    ----------
    g : Geometry
        The model's geometry.
    fdm : jsbsim.FGFDMExec
        The loaded model (its App. A drag polar and the fin's Datcom 5.3.1.1 build-up).
    """
    f = fdm.get_property_value
    lift_ratio = controls.section_lift_ratio(f("aero/section-lift-slope-measured-per-rad"),
                                             f("aero/wing-section-lift-slope-per-rad"))
    c = {
        "geometry/fuselage-depth-at-fin-in": (g.fin_root_depth_ft * 12.0, "2 r_1, the body's depth under the exposed fin's root quarter chord: the depth profile there (Datcom 5.3.1.1)"),
        "geometry/wing-root-body-width-in": (g.body_width_at_wing_ft * 12.0, "d = b - b_e, the body's width at the exposed wing root: the span less the exposed span of App. A's S_e = 132.1 ft^2 (Digital Datcom's 2 (SSPN - SSPNE)); the depth profile has it at the root's quarter chord"),
        "aero/datcom/body-kn": (sideslip.body_kn(g), "K_N, Fig. 5.2.3.1-8 at l_B^2/S_Bs, x_m/l_B (the CG), sqrt(h_1/h_2) of the depth profile, h/w = 1"),
        "aero/datcom/body-side-area-ft2": (g.body_side_area_ft2, "S_Bs, the depth profile's side area"),
        "aero/datcom/Cnbeta-body-per-krl": (sideslip.cnbeta_body(g, 1e6), "(C_n_beta)_B/K_Rl = -57.3 K_N (S_Bs/S)(l_B/b), per rad (Datcom 5.2.3.1)"),
        "aero/datcom/CYbeta-body": (sideslip.cybeta_body(g), "K_i (C_Y_beta)_B = -K_i 2 (k_2 - k_1) S_0/S, per rad (Datcom 5.2.1.1, Fig. 5.2.1.1-6; 4.2.1.1, Fig. 4.2.1.1-20; S_0 at x_0 of the depth profile)"),
        "aero/datcom/CYbeta-wing": (sideslip.cybeta_wing(g), "-0.0001 |Gamma| per deg, per rad (Datcom 5.1.1.1)"),
        "aero/datcom/Clp-drag-per-CL2": (rates.clp_drag_per_cl2(g), "(Delta C_l_p)_drag/C_L^2, per rad (Datcom 7.1.2.2, Fig. 7.1.2.2-24)"),
        "aero/datcom/Clr-dihedral": (rates.clr_dihedral(g), "Gamma pi A sin L/(12 (A + 4 cos L)), per rad (Datcom 7.1.3.2)"),
        "aero/datcom/Cnr-per-CL2": (rates.cnr_per_cl2(g), "C_n_r/C_L^2, per rad (Datcom 7.1.3.3, Fig. 7.1.3.3-6)"),
        "aero/datcom/Cnr-per-CD0": (rates.cnr_per_cd0(g), "C_n_r/C_D0, per rad (Datcom 7.1.3.3, Fig. 7.1.3.3-7)"),
        "aero/datcom/CYdr": (controls.rudder_side_force(g, f("aero/fin-lift-slope-per-rad"), f("aero/fin-aspect-ratio"),
                                                        f("aero/lateral/rudder-span-factor"), lift_ratio),
                             "C_Y_delta_r, per rad (Datcom 6.1.5.1; Fig. 6.1.4.1-14; the section by 6.1.1.1)"),
    }
    m = {}
    for name, fn, desc in (
            ("aero/datcom/Clbeta-per-CL", lambda M: sideslip.clbeta_per_cl(g, M), "C_l_beta per unit wing-body C_L, per rad (Datcom 5.1.2.1, 5.2.2.1)"),
            ("aero/datcom/Clbeta-zero-lift", lambda M: sideslip.clbeta_zero_lift(g, M), "C_l_beta at zero lift: dihedral, body-induced dihedral, wing height, per rad (Datcom 5.1.2.1, 5.2.2.1)"),
            ("aero/datcom/Cnbeta-wing-per-CL2", lambda M: sideslip.cnbeta_wing_per_cl2(g, M), "(C_n_beta)_W/C_L^2, per rad (Datcom 5.1.3.1)"),
            ("aero/datcom/Clp-zero-lift", lambda M: rates.clp_zero_lift(g, M), "C_l_p at C_L = 0 with the dihedral factor, per rad (Datcom 7.1.2.2, Fig. 7.1.2.2-20)"),
            ("aero/datcom/Clp-htail", lambda M: rates.clp_htail(g, M), "the tailplane's share of C_l_p, per rad (Datcom 7.4.2.2)"),
            ("aero/datcom/CYp-per-CL", lambda M: rates.cyp_per_cl(g, M), "(C_Y_p/C_L) at small lift, per rad (Datcom 7.1.2.1, Fig. 7.1.2.1-9)"),
            ("aero/datcom/CYp-dihedral", lambda M: rates.cyp_dihedral(g, M), "(Delta C_Y_p)_Gamma, per rad (Datcom 7.1.2.1)"),
            ("aero/datcom/Cnp-per-CL", lambda M: rates.cnp_per_cl(g, M), "(C_n_p/C_L), per rad (Datcom 7.1.2.3)"),
            ("aero/datcom/Clr-per-CL", lambda M: rates.clr_per_cl(g, M), "(C_l_r/C_L), per rad (Datcom 7.1.3.2, Fig. 7.1.3.2-10)"),
            ("aero/datcom/Clda", lambda M: controls.aileron_roll(g, M, lift_ratio), "C_l_delta_a at small deflection, per rad of each aileron (Datcom 6.2.1.1, Figs. 6.1.1.1-39, 6.2.1.1-23)"),
            ("aero/datcom/Cnda-per-CL", lambda M: controls.aileron_yaw_factor(g, M), "K_eff = C_n_delta_a/(C_L C_l_delta_a) (Datcom 6.2.2.1, Fig. 6.2.2.1-9)")):
        m[name] = (np.array([fn(M) for M in MACH_GRID]), desc)
    o = {}
    for flaps in (0, 50):
        aw, k = _polar_k(fdm, flaps)
        o[f"aero/datcom/k-empirical-flaps{flaps}"] = ("aero/alpha-wing-deg", aw, k, f"K, the empirical factor of Datcom 7.1.2.1 and 7.1.2.3 on App. A's drag polar (Table A-{2 if flaps == 0 else 3}), flaps {flaps}, at the middles of the table's segments (1 where its induced drag is C_L^2/(pi A))")
    re_l = np.array([m * 10.0 ** e for e in range(6, 10) for m in (1.0, 1.5, 2.0, 3.0, 5.0, 7.0)][:-5])
    o["aero/datcom/body-krl"] = ("aero/lateral/body-reynolds", re_l, np.array([sideslip.body_krl(r) for r in re_l]),
                                 "K_Rl, Fig. 5.2.3.1-9 as Digital Datcom fits it, 1 + ln(Re_l/10^6)/4.86, against the body's Reynolds number, held at 1 below the chart's 10^6 (linear between the points, within 0.6 % of the fit)")
    deflections = np.array([0.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0, 23.0, 27.0, 30.0])
    for name, cf, prop in (("aileron", g.aileron_chord_fraction, "aero/lateral/aileron-deflection-abs-deg"),
                           ("rudder", g.rudder_chord_fraction, "aero/lateral/rudder-deflection-abs-deg")):
        o[f"aero/datcom/{name}-k-prime"] = (prop, deflections, np.array([controls.large_deflection(cf, d) for d in deflections]),
                                             f"K', the {name}'s effectiveness at large deflection (Fig. 6.1.1.1-40 at its c_f/c)")
    return Estimates(constants=c, mach_tables=m, other_tables=o)


def _num(v: float) -> str:
    return f"{v:.6g}"


def xml_block(est: Estimates) -> str:
    """The generated block's text (between and including its markers).

    Parameters
    ----------
    est : Estimates
        From :func:`estimates`.
    """
    out = [f"{BEGIN} generated by python -m pyanalysis datcom-xml (pyanalysis.datcom.estimate): do not edit -->"]
    for name, (v, desc) in est.constants.items():
        out.append(f' <!-- {desc} -->')
        out.append(f' <property value="{_num(v)}">{name}</property>')
    for name, (vals, desc) in est.mach_tables.items():
        rows = "\n".join(f"     {M:.1f}  {_num(v)}" for M, v in zip(MACH_GRID, vals))
        out.append(f' <function name="{name}">\n  <description>{desc}, against Mach</description>\n  <table>\n'
                   f'   <independentVar lookup="row">velocities/mach</independentVar>\n   <tableData>\n{rows}\n'
                   f'   </tableData>\n  </table>\n </function>')
    for name, (prop, xs, vals, desc) in est.other_tables.items():
        rows = "\n".join(f"     {x:.6g}  {_num(v)}" for x, v in zip(xs, vals))
        out.append(f' <function name="{name}">\n  <description>{desc}</description>\n  <table>\n'
                   f'   <independentVar lookup="row">{prop}</independentVar>\n   <tableData>\n{rows}\n'
                   f'   </tableData>\n  </table>\n </function>')
    out.append(f" {END}")
    return "\n".join(out)


def write_xml(block: str, path: Path | str) -> bool:
    """Replace the generated block of the aerodynamics file at ``path``; True if it changed.

    Raises
    ------
    pyanalysis.errors.ModelFileError
        If the file has no (or more than one) block.

    Parameters
    ----------
    block : str
        The block's text (:func:`xml_block`).
    path : path
        The aerodynamics file.
    """
    path = Path(path)
    text = path.read_text()
    pattern = re.compile(re.escape(BEGIN) + r".*?" + re.escape(END), re.S)
    if len(pattern.findall(text)) != 1:
        raise ModelFileError(f"{path}: no single generated Datcom block ({BEGIN} ... {END})")
    new = pattern.sub(lambda _: block.strip(), text)
    if new == text:
        return False
    path.write_text(new)
    return True


def regenerate(xml: Path | str | None = None, rounds: int = 3) -> tuple[Path, bool]:
    """Rewrite the generated block of the aerodynamics file until it is its own estimate (the
    fin's panel reads the depth under the fin the block declares: two rounds settle it).

    Parameters
    ----------
    xml : path, optional
        The aerodynamics file; default the checkout's ``aircraft/P1127/P1127-aerodynamics.xml``.
    rounds : int
        At most this many rewrites.

    Returns
    -------
    path, changed : Path, bool

    Raises
    ------
    pyanalysis.errors.InputError
        If the file is not writable, or is an installed package's copy.
    pyanalysis.errors.ModelFileError
        If the block does not settle.
    """
    path = Path(xml) if xml is not None else jsbsim_root() / "aircraft" / "P1127" / "P1127-aerodynamics.xml"
    path = path.resolve()
    if "site-packages" in path.parts or not os.access(path, os.W_OK):
        raise InputError(f"{path}: not a writable checkout's aerodynamics file (use a checkout, or --xml)")
    root = path.parents[2]
    changed = False
    for _ in range(rounds):
        fdm = load_fdm(root=root)
        if not write_xml(xml_block(estimates(geometry(fdm), fdm)), path):
            return path, changed
        changed = True
    raise ModelFileError(f"{path}: the generated Datcom block did not settle in {rounds} rounds")
