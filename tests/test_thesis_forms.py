"""The forms of the thesis's closed form (pyanalysis.thesis.forms): derived, printed, Fortran.

The Fortran form is pinned against an evaluation of the Appendix B program typed
here from its listing (thesis lines 2145-2247: XU ... MQ, and the quartic A ... E),
not against a stored copy of the port's output. The evaluation takes the same
inputs as the port at the same trimmed point: the force model's coefficients at
that flight condition (C_L, a_WB, C_D, a_D, C_LT, a_T, d eps/d alpha, the thrust
slopes, the intake flow) and the stations of the JSBSim model; what is under test
is the equations. Two inputs the program types as constants are the model's here,
as in the port: g (the program's 32.2 ft/s^2, the model's 32.174: a constant, not
a form) and the mass W/g.

Both evaluations are double precision of the same expressions in another order:
they agree to round-off, about 1e-13 relative on a derivative; the quartic's
roots, well separated here, keep it within 1e-10. The bar is 1e-9.
"""

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from pyanalysis.thesis.closed_form import derivatives_from_model
from pyanalysis.thesis.forces import evaluate
from pyanalysis.thesis.forms import ERRATA, FORMS, section_iv_derivatives
from pyanalysis.thesis.transition_programs import accelerating, in_form, isa_density, nonaccelerating

REPO = Path(__file__).resolve().parents[1]
RTOL = 1e-9
NAMES = ("Xu", "Xw", "Zu", "Zw", "Zwdot", "Zq", "Mu", "Mw", "Mwdot", "Mq")


@pytest.fixture(scope="module")
def acc(data):
    return accelerating(data)


def _nearest(points, V_kts):
    return min(points, key=lambda p: abs(p.V_kts - V_kts))


def appendix_b(fm, d):
    """The derivatives and quartic of the Appendix B listing, statement by statement.

    Distances are the program's: from the wing apex, aft positive, in ft
    (H, HNWB, HT, HT1, HT2, LN the intake's arm about the CG, ZWB the wing-body's
    height above the CG); H1 = H, the CG.
    """
    P = fm.parts
    RHO = fm.rho / 2.0
    S, ST, CBAR = d.S_w_ft2, d.S_T_ft2, d.c_bar_ft
    V, ALPHA = fm.V, fm.alpha
    H = H1 = d.x_cg_in / 12.0
    HNWB, HT = d.x_ac_in / 12.0, d.x_tail_ac_in / 12.0
    HT1, HT2 = d.stations_in["cold_nozzle"] / 12.0, d.stations_in["hot_nozzle"] / 12.0
    LN = (d.x_cg_in - d.stations_in["intake"]) / 12.0
    ZWB = (d.z_ac_in - d.z_cg_in) / 12.0
    CLWB, AWB, CD, AD, CMO = P["C_L"], P["C_La"], P["C_D"], P["C_Da"], P["C_M"]
    AT, PEPIA, CLT = P["a_T"], P["deda"], P["C_LT"]
    T1V, T2V = P["T1_V"], P["T2_V"]
    TTV = T1V + T2V
    WA_G = P["m_a"]  # WA/32.2: the intake flow as a mass flow
    DELT = P["delta"]  # DELJ + THEOT
    ALPHT = fm.alpha_t  # ALPHAT + ETA - EPI
    SR, STR = RHO * S * V, RHO * ST * V
    CA, SA = math.cos(ALPHA), math.sin(ALPHA)
    SAT, CAT = math.sin(ALPHT), math.cos(ALPHT)
    M = d.mass_slug  # WEI/32.2

    CLXU = SR * CLWB * SA * CA
    CDXU = SR * CD * (1. + CA**2)
    CLTXU = STR * CLT * (2. * SAT * CA - (1. - PEPIA) * CAT * SA)
    TTVXU = TTV * CA * math.cos(DELT)
    XU = CLXU + CLTXU - CDXU - WA_G + TTVXU
    CLXW = SR * (CLWB * (1. + SA**2) + AWB * SA)
    CDXW = SR * CA * (AD + CD * SA)
    CLTXW = STR * ((1. - PEPIA) * (CLT * CAT + AT * SAT) + 2. * CLT * SAT * SA)
    TTVXW = TTV * SA * math.cos(DELT)
    XW = CLXW + CLTXW - CDXW + TTVXW
    CLZU = (1. + CA**2) * SR * CLWB
    CLTZU = STR * CLT * (2. * CAT * CA + (1. - PEPIA) * SAT * SA * CA)
    CDZU = SR * CD * SA * CA
    TTVZU = TTV * CA * math.sin(DELT)
    ZU = -CLZU - CDZU - TTVZU - CLTZU
    CLZW = SR * CA * (CLWB * SA + AWB)
    CLTZW = STR * ((1. - PEPIA) * (CAT * AT - CLT * SAT) + 2. * CLT * CAT * SA)
    CDZW = SR * (SA * AD + CD * (1. + SA**2))
    TTVZW = TTV * SA * math.sin(DELT)
    ZW = -WA_G - CLZW - CLTZW - CDZW - TTVZW
    ZQ = STR * AT * (H - HT)
    ZWDOT = RHO * ST * AT * (1. - PEPIA) * (H - HT) * PEPIA
    MCLU = CLZU * (H1 - HNWB)
    MCLTU = CLTZU * (H1 - HT)
    MTTU = CA * math.sin(DELT) * (T1V * (H1 - HT1) + T2V * (H1 - HT2))
    CMOU = 2. * SR * CMO * CBAR
    CDMXU = ZWB * CDXU
    MUP = MCLU + MCLTU + MTTU + CMOU + CDMXU
    MCLW = CLZW * (H1 - HNWB)
    MCLTW = CLTZW * (H1 - HT)
    MWAW = LN * WA_G
    MTTV = SA * math.sin(DELT) * (T1V * (H1 - HT1) + T2V * (H1 - HT2))
    CDMW = CDZW * (H1 - HNWB)
    CDMXW = ZWB * CDXW
    MWP = MCLW + MCLTW + MWAW + MTTV + CDMW + CDMXW
    MQ = ZQ * (HT - H1)
    MWDOT = ZWDOT * (HT - H1)
    I = d.Iyy_slug_ft2
    out = dict(Xu=XU / M, Xw=XW / M, Zu=ZU / M, Zw=ZW / M, Zwdot=ZWDOT / M, Zq=ZQ / M,
               Mu=MUP / I, Mw=MWP / I, Mwdot=MWDOT / I, Mq=MQ / I)

    XUM, XWM, ZUM, ZWM, ZWDOTM, ZQM = (out[k] for k in ("Xu", "Xw", "Zu", "Zw", "Zwdot", "Zq"))
    MUPM, MWPM, MWDOTM, MQM = (out[k] for k in ("Mu", "Mw", "Mwdot", "Mq"))
    G = 32.174
    WO, UO = V * SA, V * CA
    A = ZWDOTM - 1.
    B = XUM - ZWDOTM * (XUM + MQM) + ZWM + MQM + MWDOTM * (ZQM + UO)
    C = (XUM * (MQM * (ZWDOTM - 1.) - ZWM - MWDOTM * (ZQM + UO)) - ZWM * MQM + MWPM * (ZQM + UO)
         + ZUM * (XWM - WO * MWDOTM) + WO * MUPM * (ZWDOTM - 1.))
    D = (XUM * (ZWM * MQM - MWPM * (ZQM + UO)) - XWM * (ZUM * MQM - MUPM * (ZQM + UO))
         - G * (ZUM * MWDOTM - MUPM * (ZWDOTM - 1.)) - WO * (ZUM * MWPM - MUPM * ZWM))
    E = G * (MUPM * ZWM - ZUM * MWPM)
    return out, np.roots([A, B, C, D, E])


def test_fortran_form_is_appendix_b_statement_by_statement(data, acc):
    """At every point of the accelerating transition, each derivative of the Fortran form
    equals the listing's (points in the stalled range included, where the program's
    coefficients are zero or parasite drag only)."""
    rho = isa_density(500.0)
    bad = []
    for p in acc:
        fm = evaluate(p.state, data, rho)
        want, _ = appendix_b(fm, data)
        got = section_iv_derivatives(fm, data, "fortran").as_dict()
        for k in NAMES:
            if not math.isclose(got[k], want[k], rel_tol=RTOL, abs_tol=1e-15):
                bad.append(f"{p.V_kts:.0f} kt {k}: form {got[k]:.6g}, App. B {want[k]:.6g}")
    assert not bad, bad


def test_export_fortran_form_110kt_root_is_appendix_bs(data, acc, tmp_path):
    """``export_derivatives.py --transition accelerating --form fortran`` gives, at the
    point nearest 110 kt, the roots of App. B's quartic evaluated here; the unstable
    oscillation (the thesis's "worst at 110 kts", 2.5 s to double) is among them."""
    out, rts = tmp_path / "d.csv", tmp_path / "r.csv"
    subprocess.run([sys.executable, str(REPO / "scripts" / "export_derivatives.py"), "--transition", "accelerating",
                    "--form", "fortran", "--out", str(out), "--roots", str(rts)], check=True, capture_output=True)
    r = pd.read_csv(rts, comment="#")
    p = _nearest(acc, 110.0)
    here = r[r["point"] == p.point_id]
    _, want = appendix_b(evaluate(p.state, data, isa_density(500.0)), data)
    got = np.sort_complex(here["re"].to_numpy() + 1j * here["im"].to_numpy())
    want = np.sort_complex(want)
    # the CSV's 6 significant digits: half a unit of the 6th is at most 5e-6 relative
    assert np.allclose(got.real, want.real, rtol=5.01e-6, atol=0), (got, want)
    assert np.allclose(got.imag, want.imag, rtol=5.01e-6, atol=0), (got, want)
    osc = here[(here["re"] > 0) & (here["im"] > 0)]
    assert len(osc) == 1
    t2 = math.log(2) / osc["re"].iloc[0]
    assert t2 == pytest.approx(float(osc["t_double_s"].iloc[0]), rel=1e-5)


def test_every_term_derived_is_the_derived_form(data, acc):
    """Bookkeeping: with every erratum's term taken derived, the term-by-term evaluation
    equals the derived form's (the exact differentiation of each component), about the CG
    and the a.c., to round-off."""
    rho = isa_density(500.0)
    every = [e.id for e in ERRATA]
    for p in acc[::3]:
        fm = evaluate(p.state, data, rho)
        for ref in ((data.x_cg_in, data.z_cg_in), (data.x_ac_in, data.z_ac_in)):
            a = derivatives_from_model(fm, data, *ref).as_dict()
            b = section_iv_derivatives(fm, data, "fortran", *ref, exact=every).as_dict()
            for k in NAMES:
                assert b[k] == pytest.approx(a[k], rel=1e-9, abs=1e-14), (p.V_kts, k)


# Which derivatives each erratum can move (docs/errata.md): a switch that moves another is
# a bookkeeping error. E26 is the quartic's: it moves roots only.
MOVES = {"E16": {"Xu", "Zu", "Mu"}, "E17": {"Xw", "Zw", "Mw"}, "E18": {"Xu", "Mu"}, "E19": {"Zu", "Mu"},
         "E20": {"Mu", "Mw"}, "E22": {"Zq", "Mq"}, "E23": {"Zwdot", "Mwdot"}, "E24": {"Mu", "Mw", "Mq", "Mwdot"},
         "E26": set(), "E32": {"Xu", "Xw", "Zu", "Zw", "Mu", "Mw"}, "E33": {"Mu", "Mw"}, "E34": {"Mu"}}


@pytest.mark.parametrize("erratum", [e.id for e in ERRATA])
def test_each_erratum_moves_only_its_terms(data, acc, erratum):
    rho = isa_density(500.0)
    moved = set()
    for p in acc:
        fm = evaluate(p.state, data, rho)
        for ref in ((data.x_cg_in, data.z_cg_in), (data.x_ac_in, data.z_ac_in)):
            a = section_iv_derivatives(fm, data, "fortran", *ref).as_dict()
            b = section_iv_derivatives(fm, data, "fortran", *ref, exact=[erratum]).as_dict()
            moved |= {k for k in NAMES if not math.isclose(a[k], b[k], rel_tol=1e-12, abs_tol=1e-15)}
    assert moved <= MOVES[erratum]
    assert moved or erratum == "E26", f"{erratum} moves nothing"


def test_printed_form_drops_every_height_term(data, acc):
    """Sec. IV: "They include all terms with Z_e, Z_WB, D_T and Z_T" (line 1005): in the
    printed form the moment derivatives do not depend on the heights of the wing-body and
    tail a.c. (raising both by 10 in changes nothing), in the derived form they do."""
    from dataclasses import replace
    rho = isa_density(500.0)
    raised = replace(data, z_ac_in=data.z_ac_in + 10.0, heights_in={**data.heights_in,
                                                                      "tail_ac": data.heights_in["tail_ac"] + 10.0})
    p = _nearest(acc, 150.0)
    fm, fm_r = evaluate(p.state, data, rho), evaluate(p.state, raised, rho)
    pr, pr_r = (section_iv_derivatives(f, x, "printed").as_dict() for f, x in ((fm, data), (fm_r, raised)))
    dv, dv_r = derivatives_from_model(fm, data).as_dict(), derivatives_from_model(fm_r, raised).as_dict()
    for k in ("Mu", "Mw", "Mq"):
        assert pr_r[k] == pytest.approx(pr[k], rel=1e-12)
        assert dv_r[k] != pytest.approx(dv[k], rel=1e-4)


def test_forms_share_the_trim(data, acc):
    """The form changes the derivatives and roots at each point, not the flight conditions."""
    f = accelerating(data, form="fortran")
    assert [p.V_fps for p in f] == [p.V_fps for p in acc]
    assert [p.stick_in for p in f] == [p.stick_in for p in acc]
    again = in_form(f, data, "derived")
    assert all(np.array_equal(a.roots, b.roots) for a, b in zip(again, acc))


def test_unknown_form_is_refused(data):
    with pytest.raises(ValueError, match="choose from derived, printed, fortran"):
        accelerating(data, form="Fortran IV")
    with pytest.raises(ValueError, match="unknown errata"):
        section_iv_derivatives(evaluate(accelerating(data)[0].state, data, 0.00234), data, "fortran", exact=["E99"])


def test_nonaccelerating_in_every_form(data):
    pts = nonaccelerating(data, dV_fps=50.0)
    for form in FORMS:
        q = in_form(pts, data, form)
        assert all(x.form == form and len(x.roots) == 4 for x in q)


def test_a_form_is_resolved_once_into_its_object():
    """Issue 28: the form's name resolves to one Form object (a Form is returned as it is),
    check_form still gives the name, and a name that is not a form is an InputError naming
    the three."""
    from pyanalysis.errors import InputError
    from pyanalysis.thesis.forms import FORMS, Form, check_form, resolve_form
    for name in FORMS:
        f = resolve_form(name)
        assert isinstance(f, Form) and f.name == name and resolve_form(f) is f is resolve_form(name)
        assert check_form(name) == name == check_form(f) and f.derived == (name == "derived")
    for bad in ("exact", None, ["derived"]):
        with pytest.raises(InputError, match="derived, printed, fortran"):
            resolve_form(bad)
    with pytest.raises(InputError, match="derived, printed, fortran"):
        Form("exact")
