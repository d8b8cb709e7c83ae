"""The form of the thesis's closed form: derived exactly, as Section IV prints it, or as its Fortran computed it.

The thesis's derivative module exists three times over, and they differ:

* ``"derived"``: Section IV's force equations differentiated exactly, every
  force at its station, moments about the chosen reference
  (:func:`pyanalysis.thesis.closed_form.derivatives_from_model`). This is what
  the JSBSim model computes too, so it is the form the FDM is compared with.
* ``"printed"``: the final expressions Section IV prints, with their small-angle
  steps and dropped terms, and no height term in the moments ("for
  consistency", Sec. IV, M derivatives).
* ``"fortran"``: the statements of the Appendix B program (``XU = ...``,
  ``MUP = ...``, ``ZQ = ...``), which keep the wing's height times the drag
  derivatives (``CDMXU``, ``CDMXW``) but no other height term.

Where the forms differ, ``docs/errata.md`` lists the difference as an erratum
(E16-E24, E26, E32-E34); :data:`ERRATA` names the ones this module switches.
Each term can be taken in the derived form alone (``exact=("E24",)``), which
is how each erratum's effect on the roots is measured
(:func:`pyanalysis.comparison.section_vi.form_effects`).

What is not switched: the trim. The transition programs (Appendices B and C,
:mod:`pyanalysis.thesis.transition_programs`) solve the port's force model in every
form, so a form changes the derivatives and roots at the same flight
conditions, and nothing else. The thrust-slope terms and the rate terms' arms
are the same in every form.

All three take the same inputs at a point: the force model's values
(:func:`pyanalysis.thesis.forces.evaluate`: C_L, a_WB, C_D, a_D, C_LT, a_T,
d eps/d alpha, dT1/dV, dT2/dV, the intake flow) and the stations read from the
JSBSim model. Units as :class:`~pyanalysis.derivatives.Derivatives`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..derivatives import Derivatives, moment_about
from ..model import AircraftData
from ..units import IN_PER_FT
from .forces import ForceModel
from ..errors import InputError

__all__ = ["FORMS", "Form", "resolve_form", "ERRATA", "Erratum", "check_form", "section_iv_derivatives",
           "quartic_theta0"]

FORMS = ("derived", "printed", "fortran")
"""The forms of the closed form: exact (the default, the FDM's), Sec. IV as printed, App. B's Fortran."""


@dataclass(frozen=True)
class Form:
    """A form of the closed form, resolved once from its name (:func:`resolve_form`).

    The public functions take the name (a str of :data:`FORMS`) or a ``Form``; they resolve
    it once and pass the object down, so a point's several evaluations check nothing again.

    Attributes
    ----------
    name : str
        One of :data:`FORMS`.

    Examples
    --------
    >>> resolve_form("fortran")
    Form(name='fortran')
    >>> resolve_form("derived").derived, str(resolve_form("printed"))
    (True, 'printed')
    """

    name: str

    def __post_init__(self):
        if self.name not in FORMS:
            raise InputError(f"unknown closed-form form {self.name!r}: choose from {', '.join(FORMS)}")

    def __str__(self) -> str:
        return self.name

    @property
    def derived(self) -> bool:
        """Whether every term is taken derived exactly (the FDM's form)."""
        return self.name == "derived"


_FORM_OBJECTS = {name: Form(name) for name in FORMS}


def resolve_form(form) -> Form:
    """The :class:`Form` of ``form``, a name of :data:`FORMS` or a ``Form`` (returned as it is).

    Parameters
    ----------
    form : str or Form

    Returns
    -------
    Form

    Raises
    ------
    pyanalysis.errors.InputError
        If ``form`` is not a form, naming the forms.
    """
    if isinstance(form, Form):
        return form
    try:
        return _FORM_OBJECTS[form]
    except (KeyError, TypeError):
        raise InputError(f"unknown closed-form form {form!r}: choose from {', '.join(FORMS)}") from None


@dataclass(frozen=True)
class Erratum:
    """One place where the forms differ.

    Attributes
    ----------
    id : str
        The entry in ``docs/errata.md``.
    term : str
        What it touches.
    printed, fortran : str
        What Section IV prints and what the Appendix B program computes.
    """

    id: str
    term: str
    printed: str
    fortran: str


ERRATA = (
    Erratum("E16", "wing-body u terms of X_u, Z_u (and M_u)",
            "dC_L/du = dC_D/du = 0: no a_WB, a_D or C_D0(V) slope", "as printed"),
    Erratum("E17", "d(alpha)/dw in the w terms (wing-body and tail)", "1/V", "1/V"),
    Erratum("E18", "tail term of X_u", "C_LT [2 sin(a_t) cos(a) - (1-e') cos(a_t) sin(a) cos(a)]",
            "C_LT [2 sin(a_t) cos(a) - (1-e') cos(a_t) sin(a)]"),
    Erratum("E19", "tail term of Z_u (and M_u)", "C_LT [cos(a_t) cos(a) + (1-e') sin(a_t) sin(a) cos(a)], "
            "with the 2 in M_u", "C_LT [2 cos(a_t) cos(a) + (1-e') sin(a_t) sin(a) cos(a)]"),
    Erratum("E20", "flap moment in M_u, M_w", "rho V S c C_Mac cos(a); rho V S c C_Mac sin(a)",
            "rho V S c C_Mac; none in M_w"),
    Erratum("E22", "Z_q, M_q", "cos(a_t)/cos(a)", "no cosines"),
    Erratum("E23", "Z_wdot, M_wdot", "cos(a_t)/cos(a)", "no cosines"),
    Erratum("E24", "height terms of the moment derivatives", "none", "z_WB times the drag's X derivatives"),
    Erratum("E26", "the quartic", "theta_0 -> 0", "theta_0 -> 0"),
    Erratum("E32", "the intake flow's change with speed", "negligible: -w_a/g only", "-WA/32.2 only"),
    Erratum("E33", "the moment reference H1 away from the CG (Table I's a.c.)", "(l_N + h): the intake's arm "
            "about the CG", "H1 moves the reference along the FDL only: LN and ZWB stay the CG's"),
    Erratum("E34", "the drag's Z derivative in M_u", "(h - h_nWB) rho V S C_D sin(a) cos(a)/2", "none"),
)
"""The differences between the forms that :func:`section_iv_derivatives` switches, in ``docs/errata.md`` order."""

_IDS = tuple(e.id for e in ERRATA)


def check_form(form) -> str:
    """The name of ``form`` if it is one of :data:`FORMS` (or a :class:`Form`); else
    :class:`~pyanalysis.errors.InputError` (a ValueError) naming them (:func:`resolve_form`).

    Parameters
    ----------
    form : str or Form
    """
    return resolve_form(form).name


def _choices(form: Form, exact) -> dict:
    exact = tuple(exact)
    unknown = [e for e in exact if e not in _IDS]
    if unknown:
        raise InputError(f"unknown errata {unknown}: choose from {', '.join(_IDS)}")
    return {e: ("derived" if (form.derived or e in exact) else form.name) for e in _IDS}


def quartic_theta0(form, theta0_rad: float, exact=()) -> float:
    """The attitude the quartic is solved with: theta_0, or 0 where the form drops it (E26).

    Parameters
    ----------
    form : str or Form
        One of :data:`FORMS`.
    theta0_rad : float
        The reference attitude [rad].
    exact : sequence of str
        Errata taken in the derived form.

    Examples
    --------
    The programs' quartic is the theta_0 = 0 one (erratum E26), unless E26 is taken derived:

    >>> quartic_theta0("fortran", 0.1), quartic_theta0("fortran", 0.1, exact=["E26"])
    (0.0, 0.1)
    """
    return theta0_rad if _choices(resolve_form(form), exact)["E26"] == "derived" else 0.0


def section_iv_derivatives(fm: ForceModel, d: AircraftData, form, x_ref_in: float | None = None,
                           z_ref_in: float | None = None, exact=()) -> Derivatives:
    """Section IV's derivatives in a given form, term by term.

    Parameters
    ----------
    fm : ForceModel
        :func:`pyanalysis.thesis.forces.evaluate` at the reference condition.
    d : AircraftData
        The aircraft's data.
    form : {"derived", "printed", "fortran"} or Form
        The form of every term not listed in ``exact``.
    x_ref_in, z_ref_in : float, optional
        Moment reference [in aft of the apex, in up from the FDL]; default the CG.
        App. C's H1 moves it along the FDL only, so where E33 is not derived the
        height is the CG's whatever ``z_ref_in``.
    exact : sequence of str
        Errata (:data:`ERRATA` ids) whose terms are taken in the derived form.

    Returns
    -------
    Derivatives
        Body axes, about the reference. With every term derived it equals
        :func:`pyanalysis.thesis.closed_form.derivatives_from_model` to round-off
        (``tests/test_thesis_forms.py``).

    Notes
    -----
    With ``SR = rho V S/2`` and ``STR = rho V S_T/2`` as in App. B, the Fortran's
    statements are, for instance, ``CLXU = SR CLWB SA CA``, ``CDXU = SR CD (1 + CA^2)``,
    ``CLTXU = STR CLT (2 SAT CA - (1 - PEPIA) CAT SA)``, ``MCLU = CLZU (H1 - HNWB)``,
    ``CDMXU = ZWB CDXU``, ``ZQ = STR AT (H - HT)``. The derived terms are the
    product rule on L = qbar S C_L(alpha), D = qbar S C_D(alpha, V), L_T = qbar S_T
    a_T alpha_t with dV/du = cos(alpha), dV/dw = sin(alpha), V d(alpha)/du =
    -sin(alpha), V d(alpha)/dw = cos(alpha).
    """
    c = _choices(resolve_form(form), exact)
    x_ref = d.x_cg_in if x_ref_in is None else x_ref_in
    z_ref = d.z_cg_in if z_ref_in is None else z_ref_in
    if c["E33"] != "derived":  # the program's H1 moves the reference along the FDL only: ZWB stays the CG's
        z_ref = d.z_cg_in
    P = fm.parts
    V, a = fm.V, fm.alpha
    sa, ca = np.sin(a), np.cos(a)
    sat, cat = np.sin(fm.alpha_t), np.cos(fm.alpha_t)
    rho, S, S_T, cbar = fm.rho, d.S_w_ft2, d.S_T_ft2, d.c_bar_ft
    SR, STR = 0.5 * rho * V * S, 0.5 * rho * V * S_T
    qbar = 0.5 * rho * V**2
    CL, aWB, CD, aD, CDV = P["C_L"], P["C_La"], P["C_D"], P["C_Da"], P["C_DV"]
    CLT, aT, deda, CM = P["C_LT"], P["a_T"], P["deda"], P["C_M"]
    e = 1.0 - deda
    sd, cd = np.sin(P["delta"]), np.cos(P["delta"])

    # Force derivatives (lbf per ft/s) of each part: (X_u, Z_u, X_w, Z_w).
    # Wing-body lift and drag, apart (the Fortran treats their moments apart).
    def lift_drag(kind):
        if kind == "derived":
            out = {}
            for var, Vi, Vai in (("u", ca, -sa), ("w", sa, ca)):
                dL = 2 * SR * CL * Vi + SR * aWB * Vai  # dL/dvar: L_V V_i + L_alpha alpha_i
                dD = 2 * SR * CD * Vi + qbar * S * CDV * Vi + SR * aD * Vai
                out[var] = (dL * sa + SR * CL * ca * Vai, -dL * ca + SR * CL * sa * Vai,
                            -dD * ca + SR * CD * sa * Vai, -dD * sa - SR * CD * ca * Vai)
            return out
        return None

    ex = lift_drag("derived")
    # u terms: E16
    if c["E16"] == "derived":
        XLu, ZLu, XDu, ZDu = ex["u"]
    else:
        XLu, ZLu = SR * CL * sa * ca, -(1 + ca**2) * SR * CL
        XDu, ZDu = -SR * CD * (1 + ca**2), -SR * CD * sa * ca
    # w terms: E17 (V d(alpha)/dw = 1 in the thesis)
    if c["E17"] == "derived":
        XLw, ZLw, XDw, ZDw = ex["w"]
        k17 = ca
    else:
        XLw, ZLw = SR * (CL * (1 + sa**2) + aWB * sa), -SR * ca * (CL * sa + aWB)
        XDw, ZDw = -SR * ca * (aD + CD * sa), -SR * (sa * aD + CD * (1 + sa**2))
        k17 = 1.0

    # Tail (lift resolved with alpha_t, Sec. IV): X_u E18, Z_u E19, w terms E17.
    XTu = {"derived": STR * (2 * CLT * sat * ca - e * sa * (CLT * cat + aT * sat)),
           "printed": STR * CLT * (2 * sat * ca - e * cat * sa * ca),
           "fortran": STR * CLT * (2 * sat * ca - e * cat * sa)}[c["E18"]]
    ZTu_exact = -STR * (2 * CLT * cat * ca - e * sa * (aT * cat - CLT * sat))
    ZTu = {"derived": ZTu_exact,
           "printed": -STR * CLT * (cat * ca + e * sat * sa * ca),
           "fortran": -STR * CLT * (2 * cat * ca + e * sat * sa * ca)}[c["E19"]]
    # the printed M_u carries the 2 its Z_u lost (Sec. IV, M_u)
    ZTu_M = {"derived": ZTu_exact, "printed": -STR * CLT * (2 * cat * ca + e * sat * sa * ca),
             "fortran": ZTu}[c["E19"]]
    XTw = STR * (e * k17 * (CLT * cat + aT * sat) + 2 * CLT * sat * sa)
    ZTw = -STR * (e * k17 * (aT * cat - CLT * sat) + 2 * CLT * cat * sa)

    # Pegasus: the same in every form (TTVXU, TTVXW, TTVZU, TTVZW; MTTU, MTTV).
    T1V, T2V = P["T1_V"], P["T2_V"]

    # Intake momentum: -m_a (u, w); E32 the flow's speed slope.
    m_a = P["m_a"]
    u, w = fm.state.u_fps, fm.state.w_fps
    if c["E32"] == "derived":
        mV = P["m_a_V"]
        XIu, ZIu, XIw, ZIw = -m_a - u * mV * ca, -w * mV * ca, -u * mV * sa, -m_a - w * mV * sa
    else:
        XIu, ZIu, XIw, ZIw = -m_a, 0.0, 0.0, -m_a

    Xu = XLu + XDu + XTu + (T1V + T2V) * ca * cd + XIu
    Zu = ZLu + ZDu + ZTu - (T1V + T2V) * ca * sd + ZIu
    Xw = XLw + XDw + XTw + (T1V + T2V) * sa * cd + XIw
    Zw = ZLw + ZDw + ZTw - (T1V + T2V) * sa * sd + ZIw

    # Moments. x-arm: the Z derivatives times the distance aft; z-arm (E24): the X ones times the height.
    st, ht = d.stations_in, d.heights_in

    def dxdz(x_in, z_in):
        return (x_ref - x_in) / IN_PER_FT, (z_ref - z_in) / IN_PER_FT

    wb, tl = dxdz(d.x_ac_in, d.z_ac_in), dxdz(d.x_tail_ac_in, ht["tail_ac"])
    cold, hot = dxdz(st["cold_nozzle"], ht["cold_nozzle"]), dxdz(st["hot_nozzle"], ht["hot_nozzle"])
    intake = dxdz(st["intake"], ht["intake"])
    if c["E33"] != "derived":  # the Fortran's LN: the intake's arm about the CG whatever H1
        intake = ((d.x_cg_in - st["intake"]) / IN_PER_FT, intake[1])
    height = {"derived": 1.0, "printed": 0.0, "fortran": 0.0}[c["E24"]]
    drag_height = 0.0 if c["E24"] == "printed" else 1.0  # CDMXU, CDMXW

    def M(arm, X, Z, hfac=None):
        return moment_about(height * X if hfac is None else hfac * X, Z, arm[0], arm[1])

    ZDu_M = ZDu if c["E34"] == "derived" else 0.0
    Mu = (M(wb, XLu, ZLu) + M(wb, XDu, ZDu_M, drag_height) + M(tl, XTu, ZTu_M)
          + M(cold, T1V * ca * cd, -T1V * ca * sd) + M(hot, T2V * ca * cd, -T2V * ca * sd) + M(intake, XIu, ZIu))
    Mw = (M(wb, XLw, ZLw) + M(wb, XDw, ZDw, drag_height) + M(tl, XTw, ZTw)
          + M(cold, T1V * sa * cd, -T1V * sa * sd) + M(hot, T2V * sa * cd, -T2V * sa * sd) + M(intake, XIw, ZIw))
    # flap moment M_0 about the a.c. (E20)
    Mu += {"derived": 2 * SR * cbar * CM * ca, "printed": 2 * SR * cbar * CM * ca, "fortran": 2 * SR * cbar * CM}[c["E20"]]
    Mw += {"derived": 2 * SR * cbar * CM * sa, "printed": 2 * SR * cbar * CM * sa, "fortran": 0.0}[c["E20"]]

    # Rate terms, the tail's (Z_q E22, Z_wdot E23); their X parts only in the height terms.
    LT_wdot = fm.LT_adot_V * ca if V > 0 else 0.0
    Zq = {"derived": -cat * fm.LT_q, "printed": -cat / ca * fm.LT_q, "fortran": -fm.LT_q}[c["E22"]]
    Xq = sat * fm.LT_q
    Zwd = {"derived": -cat * LT_wdot, "printed": -cat / ca * fm.LT_adot_V if V > 0 else 0.0,
           "fortran": -fm.LT_adot_V if V > 0 else 0.0}[c["E23"]]
    Xwd = sat * LT_wdot
    Mq = M(tl, Xq, Zq)
    Mwd = M(tl, Xwd, Zwd)

    m, Iyy = d.mass_slug, d.Iyy_slug_ft2
    return Derivatives(Xu=Xu / m, Xw=Xw / m, Zu=Zu / m, Zw=Zw / m, Zwdot=Zwd / m, Zq=Zq / m,
                       Mu=Mu / Iyy, Mw=Mw / Iyy, Mwdot=Mwd / Iyy, Mq=Mq / Iyy)
