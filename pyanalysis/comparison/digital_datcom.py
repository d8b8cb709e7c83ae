"""The model beside Digital Datcom's output for its deck: every derivative the program prints.

:func:`datcom_table` pairs each static and dynamic derivative Digital Datcom prints for the whole
aircraft (the WING-BODY-VERTICAL TAIL-HORIZONTAL TAIL configuration; the ailerons from the second
case), at M 0.2 and 0.3 and alpha 0 and 4 deg, with the model's (the lateral-directional ones
from JSBSim at the same flight condition, :func:`pyanalysis.datcom.digital.model_coefficients`;
the longitudinal ones the thesis's App. A and Sec. IV as the model has them), and says why they
differ. The longitudinal differences are named, not removed: App. A governs the longitudinal.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..datcom.digital import LATERAL_TERMS, model_coefficients, read_output
from ..errors import InputError
from ..model import load_fdm

__all__ = ["DatcomRow", "datcom_table", "CAUSES", "BAND"]

BAND = (0.10, 0.01)
"""Issue 25's bound on the lateral-directional derivatives: 10 % or 0.01 per rad, the larger."""

_FULL = "WING-BODY-VERTICAL TAIL-HORIZONTAL TAIL"
_VELOCITY = {0.2: 222.88, 0.3: 334.32}  # the output's VELOCITY at 500 ft [ft/s]

CAUSES = {
    "CYB": "the same methods (5.2.1.1 and 5.1.1.1, to 0.1 % on the WING-BODY line; 5.3.1.1): the fin's chart "
           "readings typed to three figures and its section lift slope",
    "CNB": "5.2.3.1 on the same geometry (the WING-BODY line, to 0.2 %) and the fin as C_Y_beta; the wing's 5.1.3.1 "
           "term, which Digital Datcom leaves out of the total",
    "CLB": "the sweep and aspect-ratio terms times C_L_WB: App. A's, 3.35 (alpha + i_w), against Digital Datcom's "
           "own wing-body lift (the method with its C_L gives its CLB to 0.0005)",
    "CLP": "kappa: App. A's section lift slope, 6.60 per rad (K = 1.05), against Digital Datcom's 5.67 for the "
           "NACA 0008 (Fig. 7.1.2.2-20 at beta A/kappa; with its kappa the method gives its CLP to 3 %)",
    "CYP": "K: App. A's drag polar, elliptic at small lift (K = 1), against Digital Datcom's own (K = 0.6); kappa "
           "in the dihedral term",
    "CNP": "K, as C_Y_p; x-bar: App. A's wing a.c. (0.6545 c_r) against Digital Datcom's; the fin's term (7.4.2.3) "
           "the same method",
    "CNR": "the fin's 7.4.3.3, the same method (2 % on the VERTICAL TAIL line); the wing's profile-drag term on "
           "App. A's polar and a.c.",
    "CLR": "the wing's C_L, App. A's share of C_L_WB, against Digital Datcom's wing alone; the fin the same method",
    "CLDA": "the section: kappa (as C_l_p) and its lift correction, App. A's 6.50/6.60 against Digital Datcom's "
            "reading of Fig. 4.1.1.2-8a (log10 of the Reynolds number, no trailing-edge angle); with its section "
            "the method gives its (CL)ROLL to 0.5 %",
    "CNDA": "as C_l_delta_a, and the wing's C_L (App. A's share); K_eff to 0.5 %",
    "CLA": "App. A's wing-body a_WB, 3.35 (its Datcom 4.3.1.2 by hand), against the program's; the tail's downwash "
           "gradient, App. B's conventional 0.39 against Digital Datcom's own 0.85-0.95 for the unpowered airframe",
    "CMA": "the wing-body a.c.: App. A's h_nWB, 68 in (4.3.2.1), against the program's, near the CG; the tail's "
           "downwash as C_L_alpha",
    "CLQ": "the thesis keeps the tail's alone (Sec. IV, Z_q); Digital Datcom adds the wing's and the body's",
    "CMQ": "as C_L_q; Digital Datcom's total is positive, its body term (+51 per rad) outweighing the tail's: the "
           "thesis has no body term",
    "CLAD": "the thesis's downwash lag with its (1 - d eps/d alpha) factor (errata E23) and App. B's 0.39, against "
            "Digital Datcom's own downwash",
    "CMAD": "as C_L_alphadot",
}
"""Why the model's value differs from Digital Datcom's, by derivative."""

_SECTIONS = {"CYB": "5.2.1.1, 5.3.1.1", "CNB": "5.2.3.1, 5.3.1.1", "CLB": "5.1.2.1, 5.2.2.1, 5.3.1.1",
             "CLP": "7.1.2.2, 7.4.2.2", "CYP": "7.1.2.1, 7.4.2.1", "CNP": "7.1.2.3, 7.4.2.3",
             "CNR": "7.1.3.3, 7.4.3.3", "CLR": "7.1.3.2, 7.4.3.2", "CLDA": "6.2.1.1", "CNDA": "6.2.2.1",
             "CLA": "4.5.1.1", "CMA": "4.5.2.1", "CLQ": "7.4.1.1", "CMQ": "7.4.1.2", "CLAD": "7.4.4.1",
             "CMAD": "7.4.4.2"}


@dataclass(frozen=True)
class DatcomRow:
    """One derivative at one flight condition, per rad."""

    term: str
    sections: str
    mach: float
    alpha_deg: float
    model: float
    datcom: float
    lateral: bool

    @property
    def within_band(self) -> bool:
        """Within :data:`BAND` (applied to every row; issue 25's bound is on the lateral ones)."""
        return abs(self.model - self.datcom) <= max(BAND[0] * abs(self.datcom), BAND[1])

    @property
    def cause(self) -> str:
        return CAUSES[self.term]


def _longitudinal(d) -> dict:
    """The thesis's longitudinal derivatives of the airframe at Digital Datcom's flight condition
    (flaps up, nozzles aft: the conventional downwash), per rad, about the CG, on S_w and c-bar:
    App. A's a_WB and a_T, the tail's arm from the CG, Sec. IV's rate and lag terms."""
    S, cbar = d.S_w_ft2, d.c_bar_ft
    a_t, S_T = d.prop("aero/a-t-per-rad"), d.S_T_ft2
    l_t = (d.x_tail_ac_in - d.x_cg_in) / 12.0
    deda = d.prop("aero/downwash-deda-conventional")
    a_wb = d.prop("aero/a-wb-flaps0-per-rad")
    tail = a_t * S_T / S
    cla = a_wb + tail * (1 - deda)
    cma = -a_wb * (d.x_ac_in - d.x_cg_in) / (12.0 * cbar) - tail * (1 - deda) * l_t / cbar
    clq = 2 * tail * l_t / cbar
    clad = clq * deda * (1 - deda)
    return {"CLA": cla, "CMA": cma, "CLQ": clq, "CMQ": -clq * l_t / cbar, "CLAD": clad, "CMAD": -clad * l_t / cbar}


def datcom_table(d, output: str) -> list[DatcomRow]:
    """Every derivative Digital Datcom prints for the whole aircraft, beside the model's.

    Parameters
    ----------
    d : AircraftData
        The independent data set.
    output : str
        Digital Datcom's output for the model's deck (:func:`pyanalysis.datcom.digital.deck`).

    Returns
    -------
    list of DatcomRow
        By derivative, then Mach, then alpha; the derivatives Digital Datcom prints at alpha 0
        only (C_Y_beta, C_n_beta and the rate and lag derivatives of pitch) at alpha 0 only.
    """
    r = read_output(output)
    if _FULL not in r["static"] or _FULL not in r["dynamic"]:
        raise InputError(f"not Digital Datcom's output of the whole aircraft: no {_FULL} block")
    R = 180.0 / math.pi
    fdm = load_fdm()
    lon = _longitudinal(d)
    rows = []
    cases = [(m, a) for m in (0.2, 0.3) for a in (0.0, 4.0)]
    model = {(m, a): model_coefficients(fdm, _VELOCITY[m], a) for m, a in cases}
    for term in LATERAL_TERMS + tuple(lon):
        for m, a in cases:
            st, dy = r["static"][_FULL][m], r["dynamic"][_FULL][m]
            once = term in ("CYB", "CNB", "CLQ", "CMQ", "CLAD", "CMAD")
            if once and a != 0.0:
                continue
            if term == "CLDA":
                dd = r["aileron_roll"][m][10.0] / math.radians(10.0)
            elif term == "CNDA":
                dd = r["aileron_yaw"][m][a][20.0] / math.radians(10.0)
            elif term in ("CYB", "CNB", "CLB", "CLA", "CMA"):
                dd = st[a][term] * R
            else:
                dd = dy[a][term] * R
            mine = model[(m, a)][term] if term in LATERAL_TERMS else lon[term]
            rows.append(DatcomRow(term, _SECTIONS[term], m, a, mine, dd, term in LATERAL_TERMS))
    return rows
