"""A Digital Datcom input deck written from the JSBSim model, and Digital Datcom's output read back.

Digital Datcom (the USAF's automated Datcom, Rev. Jan 96) is the field's own
implementation of the Datcom methods the model's aerodynamics cite. It is the
independent check of them: :func:`deck` writes its input from the model's XML
(so the deck cannot drift from the model), and :func:`read_output` reads the
derivatives it prints. The program is not part of the project; its output for
the deck is stored as reference data (``tests/data/datcom/``, with the deck's
hash and the program's revision), and ``tests/test_source_digital_datcom.py`` compares the
model with it.

The deck is the model's one geometry (:func:`pyanalysis.datcom.geometry.geometry`): the wing's
exposed semispan from App. A's S_e, the body's profile, the fin's panel to the centreline with
the profile's depth under the fin.

The deck's frame: x aft from the nose, z up from the FDL (the body centreline),
ft. Geometry, all from the XML (docs/data-provenance.md):

* body: the depth profile ``geometry/fuselage-depth-in`` (circular sections on the FDL);
* wing: App. A's planform (root chord, taper, tan of the leading-edge sweep, span),
  its exposed area (hence the exposed semispan), incidence, anhedral, t/c, root height;
* tailplane: App. A's chords and half-chord sweep, its area, the a.c. station;
* fin: the exposed panel carried to the body centreline, as the aerodynamics take
  it (Datcom 5.3.1.1: ``aero/fin-panel-*``);
* ailerons (a second case, ``$ASYFLP``): their span and chord fractions.
"""

from __future__ import annotations

import math
import re

import numpy as np

from ..model.files import xml_table
from ..model.state import FlightState, apply_state, load_fdm
from ..units import KTS_TO_FPS
from .geometry import geometry

__all__ = ["deck", "read_output", "model_coefficients", "LATERAL_TERMS", "DECK_MACHS", "DECK_ALPHAS_DEG", "DECK_ALT_FT", "AILERON_DEFLECTIONS_DEG"]

DECK_MACHS = (0.2, 0.3)
"""Mach numbers of the deck: the transition's wing-borne end (about 130-200 kt at 500 ft)."""

DECK_ALPHAS_DEG = (0.0, 2.0, 4.0, 6.0, 8.0)
"""Angles of attack of the deck [deg]: the linear range of App. A's wing-body (stall 15.4 deg)."""

DECK_ALT_FT = 500.0
"""Altitude [ft] (the transitions fly at 500 ft)."""

AILERON_DEFLECTIONS_DEG = (-10.0, -5.0, 5.0, 10.0)
"""Left aileron deflections of the ``$ASYFLP`` case [deg]; the right one is the opposite."""

_FT = 12.0


def _num(v: float) -> str:
    s = f"{v:.6g}"
    return s if ("." in s or "e" in s) else s + ".0"


def _namelist(name: str, items) -> str:
    """A namelist of ``(variable, value or list)`` pairs, wrapped within Datcom's 80 columns."""
    parts = []
    for var, val in items:
        if isinstance(val, bool):
            parts.append(f"{var}={'.TRUE.' if val else '.FALSE.'}")
        elif isinstance(val, (list, tuple)):
            parts.append(f"{var}(1)=" + ",".join(_num(v) for v in val))
        else:
            parts.append(f"{var}={_num(val)}")
    lines, line = [], f" ${name} "
    tokens = []
    for p in parts:  # split long arrays at commas too
        tokens += [t + "," for t in p.split(",")]
    tokens[-1] = tokens[-1][:-1] + "$"
    for t in tokens:
        if len(line) + len(t) > 79:
            lines.append(line)
            line = "  "
        line += t
    lines.append(line)
    return "\n".join(lines)


def _naca(surface: str, t_over_c: float) -> str:
    return f"NACA-{surface}-4-00{round(100 * t_over_c):02d}"


def _mac(root: float, taper: float, semispan: float) -> tuple:
    """(MAC, its spanwise station) of a straight-tapered panel."""
    mac = (2.0 / 3.0) * root * (1 + taper + taper**2) / (1 + taper)
    ybar = semispan / 3.0 * (1 + 2 * taper) / (1 + taper)
    return mac, ybar


def deck(fdm=None, case_id: str = "P1127") -> str:
    """The Digital Datcom input deck of the model.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec, optional
        A loaded P.1127 (:func:`pyanalysis.model.load_fdm`); default the independent data set.
    case_id : str
        The deck's CASEID.

    Returns
    -------
    str
        Two cases: the configuration build-up with the dynamic derivatives (``BUILD``,
        ``DAMP``), then the ailerons (``$ASYFLP``, plain flap).
    """
    if fdm is None:
        fdm = load_fdm()
    fdm.run_ic()
    g = fdm.get_property_value
    nose = g("geometry/fuselage-nose-x-in")

    def X(x_in):  # deck station [ft] of an x [in aft of the apex]
        return (x_in - nose) / _FT

    l_b = g("geometry/fuselage-length-in")
    _, fr, depth = xml_table("geometry/fuselage-depth-in")

    def radius_at(x_in):
        return 0.5 * float(np.interp((x_in - nose) / l_b, fr, depth)) / _FT

    S = g("metrics/Sw-sqft")
    b = g("metrics/bw-ft")
    # wing (App. A)
    cr = g("geometry/wing-root-chord-in") / _FT
    lam = g("geometry/wing-taper-ratio")
    sspne = geometry(fdm).exposed_semispan_ft
    # tailplane (App. A): span from its area and chords; a.c. at the model's tail station
    hr, ht = g("geometry/htail-root-chord-in") / _FT, g("geometry/htail-tip-chord-in") / _FT
    S_T = g("metrics/Sh-sqft")
    h_semi = S_T / (hr + ht)
    tan_le_h = g("geometry/htail-tan-half-chord-sweep") + (hr - ht) / (2 * h_semi)
    hmac, hybar = _mac(hr, ht / hr, h_semi)
    x_tail_ac = g("external_reactions/tail-lift-z/location-x-in")
    xh = X(x_tail_ac) - hybar * tan_le_h - hmac / 4
    # fin: the panel to the body centreline (P1127-aerodynamics.xml)
    r1 = 0.5 * g("geometry/fuselage-depth-at-fin-in")
    tan_le_v = g("aero/fin-tan-le-sweep")
    xv = X(g("geometry/fin-root-le-x-in") - r1 * tan_le_v)
    stations = [f * l_b for f in fr]
    fltcon = _namelist("FLTCON", [("NMACH", float(len(DECK_MACHS))), ("MACH", list(DECK_MACHS)),
                                  ("NALPHA", float(len(DECK_ALPHAS_DEG))), ("ALSCHD", list(DECK_ALPHAS_DEG)),
                                  ("NALT", float(len(DECK_MACHS))), ("ALT", [DECK_ALT_FT] * len(DECK_MACHS))])
    optins = _namelist("OPTINS", [("SREF", S), ("CBARR", g("metrics/cbarw-ft")), ("BLREF", b)])
    synths = _namelist("SYNTHS", [
        ("XCG", X(g("inertia/cg-x-in"))), ("ZCG", g("inertia/cg-z-in") / _FT),
        ("XW", X(0.0)), ("ZW", g("geometry/wing-root-height-in") / _FT), ("ALIW", g("metrics/iw-deg")),
        ("XH", xh), ("ZH", g("external_reactions/tail-lift-z/location-z-in") / _FT), ("ALIH", 0.0),
        ("XV", xv), ("ZV", 0.0), ("VERTUP", True)])
    body = _namelist("BODY", [("NX", float(len(fr))), ("X", [s / _FT for s in stations]),
                              ("R", [0.5 * dd / _FT for dd in depth])])
    wing = _namelist("WGPLNF", [("CHRDR", cr), ("CHRDTP", cr * lam), ("SSPN", b / 2), ("SSPNE", sspne),
                                ("SAVSI", math.degrees(math.atan(g("geometry/wing-tan-le-sweep")))),
                                ("CHSTAT", 0.0), ("TWISTA", 0.0), ("DHDADI", g("geometry/wing-dihedral-deg")),
                                ("TYPE", 1.0)])
    htail = _namelist("HTPLNF", [("CHRDR", hr), ("CHRDTP", ht), ("SSPN", h_semi),
                                 ("SSPNE", h_semi - radius_at(x_tail_ac)),
                                 ("SAVSI", math.degrees(math.atan(tan_le_h))), ("CHSTAT", 0.0), ("TWISTA", 0.0),
                                 ("DHDADI", 0.0), ("TYPE", 1.0)])
    vtail = _namelist("VTPLNF", [("CHRDR", g("aero/fin-panel-root-chord-in") / _FT),
                                 ("CHRDTP", g("geometry/fin-exposed-taper-ratio")
                                  * g("aero/fin-exposed-root-chord-in") / _FT),
                                 ("SSPN", g("aero/fin-panel-span-in") / _FT),
                                 ("SSPNE", g("geometry/fin-exposed-span-in") / _FT),
                                 ("SAVSI", math.degrees(math.atan(tan_le_v))), ("CHSTAT", 0.0), ("TYPE", 1.0)])
    # ailerons: plain flaps over their span fractions of the semispan, chord fraction of the local chord
    eta_i, eta_o = g("geometry/aileron-inboard-span-fraction"), g("geometry/aileron-outboard-span-fraction")
    cf = g("geometry/aileron-chord-fraction")

    def chord(eta):
        return cr * (1 - (1 - lam) * eta)

    left = list(AILERON_DEFLECTIONS_DEG)
    asyflp = _namelist("ASYFLP", [("STYPE", 4.0), ("NDELTA", float(len(left))), ("DELTAL", left),
                                  ("DELTAR", [-v for v in left]), ("SPANFI", eta_i * b / 2),
                                  ("SPANFO", eta_o * b / 2), ("CHRDFI", cf * chord(eta_i)),
                                  ("CHRDFO", cf * chord(eta_o))])
    t_w, t_h = g("geometry/wing-thickness-ratio"), g("geometry/htail-thickness-ratio")
    # Digital Datcom reads no comment cards: the deck's provenance is its CASEIDs and the stored README.
    case1 = [fltcon, optins, synths, body, wing, _naca("W", t_w), htail, _naca("H", t_h), vtail,
             _naca("V", t_w), f"CASEID {case_id} CONFIGURATION BUILD-UP (pyanalysis.model.datcom)", "BUILD",
             "DAMP", "NEXT CASE"]
    case2 = [fltcon, optins, synths, body, wing, _naca("W", t_w), asyflp, f"CASEID {case_id} AILERONS"]
    return "\n".join(case1 + case2) + "\n"


_STATIC = ("ALPHA", "CD", "CL", "CM", "CN", "CA", "XCP", "CLA", "CMA", "CYB", "CNB", "CLB")
_DYNAMIC = ("ALPHA", "CLQ", "CMQ", "CLAD", "CMAD", "CLP", "CYP", "CNP", "CNR", "CLR")
_FLOAT = re.compile(r"^[-+]?\d*\.?\d+(?:[eE][-+]?\d+)?$")
_MACH = re.compile(r"^0\s+(\d\.\d{3})\s+[-\d.]+\s")


def _centres(header: str, names) -> list:
    pos, out = 0, []
    for n in names:
        i = header.index(n, pos)
        out.append(i + len(n) / 2)
        pos = i + len(n)
    return out


def _cells(line: str, names, centres) -> dict:
    """A row's numbers, each assigned to the header column nearest it (blank cells absent)."""
    out = {}
    for m in re.finditer(r"\S+", line):
        if _FLOAT.match(m.group(0)):
            c = (m.start() + m.end()) / 2
            out[names[int(np.argmin([abs(c - x) for x in centres]))]] = float(m.group(0))
    return out


def read_output(text: str) -> dict:
    """The derivatives Digital Datcom prints, per degree as it prints them.

    Parameters
    ----------
    text : str
        Its ``datcom.out``.

    Returns
    -------
    dict
        ``"static"`` and ``"dynamic"``: ``{configuration: {mach: {alpha_deg: {column: value}}}}``,
        configurations by Datcom's names (``BODY ALONE``, ``BODY-VERTICAL TAIL``,
        ``WING-BODY-VERTICAL TAIL-HORIZONTAL TAIL`` ...); ``"aileron_roll"``: ``{mach:
        {delta_left_deg: (CL)ROLL}}``; ``"aileron_yaw"``: ``{mach: {alpha_deg: {(delta_left -
        delta_right) deg: CN}}}``.
    """
    out = {"static": {}, "dynamic": {}, "aileron_roll": {}, "aileron_yaw": {}}
    kind = config = mach = table = None
    for ln in text.splitlines():
        s = ln.strip()
        if ln.startswith("1"):
            table = None
        if "CHARACTERISTICS AT ANGLE OF ATTACK AND IN SIDESLIP" in s:
            kind, config = "static", None
        elif s == "DYNAMIC DERIVATIVES":
            kind, config = "dynamic", None
        elif "CHARACTERISTICS OF HIGH LIFT AND CONTROL DEVICES" in s:
            kind, config = "control", None
        elif s.endswith("CONFIGURATION") and config is None and kind:
            config = s.replace("DATCOM ", "").replace(" CONFIGURATION", "")
        elif (m := _MACH.match(ln)) and kind:
            mach = float(m.group(1))
        elif kind in ("static", "dynamic") and "ALPHA" in s and ("CLB" in s or "CLR" in s):
            names = _STATIC if kind == "static" else _DYNAMIC
            table = (names, _centres(ln, names))
        elif kind == "control" and s.startswith("0(DELTAL-DELTAR)="):
            table = ("yaw", [float(v) for v in s.split("=", 1)[1].split()])
        elif kind == "control" and "(CL)ROLL" in s:
            table = ("roll", None)
        elif table and s:
            tok = s.split()
            if not all(_FLOAT.match(t) or t == "NDM" or set(t) == {"*"} for t in tok):
                continue
            if table[0] == "roll" and len(tok) == 3:
                out["aileron_roll"].setdefault(mach, {})[float(tok[0])] = float(tok[2])
            elif table[0] == "yaw" and len(tok) == len(table[1]) + 1:
                out["aileron_yaw"].setdefault(mach, {})[float(tok[0])] = dict(zip(table[1], map(float, tok[1:])))
            elif table[0] in (_STATIC, _DYNAMIC) and config:
                row = _cells(ln, *table)
                if "ALPHA" in row:
                    a = row.pop("ALPHA")
                    out[kind].setdefault(config, {}).setdefault(mach, {}).setdefault(a, {}).update(row)
    return out


LATERAL_TERMS = ("CYB", "CNB", "CLB", "CLP", "CYP", "CNP", "CNR", "CLR", "CLDA", "CNDA")
"""The lateral-directional derivatives Digital Datcom prints (its column names; CLDA, CNDA the
ailerons' per rad of each aileron's deflection)."""


def model_coefficients(fdm, velocity_fps: float, alpha_deg: float) -> dict:
    """The model's lateral-directional derivatives at one of Digital Datcom's flight conditions
    (500 ft, flaps up, nozzles aft, level flight), as Digital Datcom defines them: per rad, its
    stability axes about the CG, on S_w and b, the whole aircraft without the intake's momentum
    drag (which Datcom does not have) and the puffers.

    The wing-body's and tailplane's are JSBSim's ``aero/coefficient/`` properties at that state;
    the fin's follow from its side-force slope, JSBSim's ``-k a_v (1 + d sigma/d beta) eta_v
    S_v/S_w`` (Datcom 5.3.1.1), and its a.c. aft of and above the CG, l_p and z_p, through the
    sidewash its force sees (``aero/fin-sideslip-flow-fps``): in sideslip and at the stability
    axes' rates, (z_s, l_s) = (z_p cos a - l_p sin a, l_p cos a + z_p sin a).

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded P.1127; its state is set.
    velocity_fps : float
        The output's VELOCITY [ft/s].
    alpha_deg : float
        Angle of attack [deg] (the attitude equal to it: level flight).

    Returns
    -------
    dict
        :data:`LATERAL_TERMS` -> value, and ``fin``: the fin's share of each, ``CYR``: the
        whole aircraft's C_Y_r (Datcom 7.4.3.1's fin term; Digital Datcom prints none).
    """
    apply_state(fdm, FlightState.from_airspeed(velocity_fps / KTS_TO_FPS, alpha_deg, theta_deg=alpha_deg,
                                               nozzle_deg=0.0, stick_in=0.0, rpm_pct=60.0, flaps=0.0, h_ft=500.0))
    g = fdm.get_property_value
    S, b = g("metrics/Sw-sqft"), g("metrics/bw-ft")
    cy_v = -g("aero/fin-k") * g("aero/fin-lift-slope-per-rad") * g("aero/fin-sidewash-factor") \
        * g("aero/fin-panel-area-ft2") / S
    l_p = (g("external_reactions/fin-side-force/location-x-in") - g("inertia/cg-x-in")) / 12.0
    z_p = (g("external_reactions/fin-side-force/location-z-in") - g("inertia/cg-z-in")) / 12.0
    a = math.radians(alpha_deg)
    z_s, l_s = z_p * math.cos(a) - l_p * math.sin(a), l_p * math.cos(a) + z_p * math.sin(a)
    fin = {"CYB": cy_v, "CNB": -cy_v * l_s / b, "CLB": cy_v * z_s / b,
           "CYP": 2 * (z_s - z_p) / b * cy_v, "CLP": 2 * z_s * (z_s - z_p) / b ** 2 * cy_v,
           "CNP": -2 * l_s * (z_s - z_p) / b ** 2 * cy_v, "CLR": -2 * l_s * z_s / b ** 2 * cy_v,
           "CNR": 2 * l_s ** 2 / b ** 2 * cy_v, "CLDA": 0.0, "CNDA": 0.0}
    c = {k.split("/")[-1]: g(k) for k in fdm.query_property_catalog("aero/coefficient/").split() if "/" in k}
    wb = {"CYB": c["CYbeta"], "CNB": c["Cnbeta"], "CLB": c["Clbeta"], "CYP": c["CYp"], "CLP": c["Clp"],
          "CNP": c["Cnp"], "CLR": c["Clr"], "CNR": c["Cnr"], "CLDA": c["Clda"], "CNDA": c["Cnda"]}
    out = {k: wb[k] + fin[k] for k in LATERAL_TERMS}
    out["fin"] = fin
    out["wing_body"] = wb
    out["CYR"] = -2 * l_s / b * cy_v
    return out
