"""pyanalysis.thesis.forces: the Section IV force model, against the thesis's printed force
equations evaluated by hand here.

Section IV (thesis lines 697-705) prints the body-axis forces and moment

    X = -F_W sin(theta_0) - F_I sin(theta_0) + L_WB sin(alpha) - D_WB cos(alpha)
        + L_T sin(alpha_t) + (T1 + T2) cos(delta_j + theta_0T) - F_u cos(theta_0)
    Z =  F_W cos(theta_0) + F_I cos(theta_0) - L_WB cos(alpha) - L_T cos(alpha_t) - D_WB sin(alpha)
        - F_u sin(theta_0) - F_R1 - F_R2 - (T1 + T2) sin(delta_j + theta_0T)
    M = -F_R1 (h_R1 - h) + F_R2 (h_R2 + h) + (F_W - F_I) cos(theta_0)(l_N + h) - F_u sin(theta_0)(l_N + h)
        + [...] z_e + (L_WB cos(alpha) + D_WB sin(alpha))(h - h_nWB) + (D_WB cos(alpha) - L_WB sin(alpha)) z_WB
        + sin(delta_j + theta_0T) [T1 (h - h_T1) + T2 (h - h_T2)]
        - cos(alpha_t) [L_T (h_T - h) + D_T z] + sin(alpha_t) [D_T (h_T - h) + L_T z_T]

and Sec. III/App. A-C the laws of each force. Each test puts :func:`evaluate` at a state where
only a few terms act and evaluates those terms by hand, with the thesis's numbers typed with
their lines (test_thesis_quotes_are_on_their_lines checks the quotes). Where the thesis gives
no number (the CG, the stations and heights, C5, theta_0T, all estimates of
docs/data-provenance.md) the aircraft's data (the ``data`` fixture, read from the XML) are the
input, as they are forces.py's. Two printed signs are taken as docs/errata.md decides: E2 (the
intake's -F_u sin(theta_0) Z force ahead of the CG pitches the nose up: +F_u sin(theta_0)(l_N + h))
and E3 (heights up: -L_T sin(alpha_t) z_T); the states chosen keep E1's F_W at zero (level
flight: the flow's earth-vertical speed w_z = 0, or V = 0).

Tolerance: the XML holds the thesis's numbers as typed, except the tail area it derives
(S_T 43.83 ft^2 for the planform's 43.829, 0.002 %); REL = 1e-4 of the sum of the magnitudes
of the terms compared is five times that rounding and under any single term's share: the
smallest, the tail's z_T moment in the level-flight M (E3's term), is 0.22 % of its sum, twenty
times REL, so a term dropped or a sign flipped fails. Analytic identities (a cross product, a
segment's slope) are held to round-off.
"""

import math

import numpy as np
import pytest

from conftest import quotes_off_their_lines, thesis_lines
from pyanalysis.errors import InputError
from pyanalysis.model import FlightState
from pyanalysis.thesis.forces import Component, evaluate, pegasus, table, table_slope

REL = 1e-4  # the module docstring's argument
RHO = 0.0023769  # slug/ft^3, ISA sea level: an input of evaluate, any value would do

S_W = 186.0          # thesis line 1474: "(132.1/186)", wing area, ft^2
C_R, C_T = 140.0, 56.0   # thesis line 1484: "56 / 140 = .4", wing root and tip chords, in
A_TAIL = 3.26        # thesis line 1735: "A = 3.26", tail aspect ratio
C_RT, C_TT = 67.0, 21.0  # thesis line 1789: "21}{67}", tail root and tip chords, in
A_WB50 = 3.30        # thesis line 1937: "AWB=3.30", wing-body lift slope, flaps 50, per rad
CL0_50 = 0.331       # thesis line 1935: "CLWB=ALPHA*AWB+0.331"
CD0_200 = 7.55e-3    # thesis line 1615: Table A-1, C_D0 x 10^3 = 7.55 at 200 ft/s
DCD_MIN = 0.060      # thesis line 1679: "= .054 + .00625 = .060", the 50 deg flaps' Delta C_Dmin
CDI_50_AW4 = 0.0064  # thesis line 1702: Table A-3, C_Di = .0064 at alpha_w = 4 deg (flaps 50)
CM_AC_50 = -0.0753   # thesis line 1936: "CMO=-0.0753", the flap moment about the a.c.
A_T = 3.26           # thesis line 1741: "C_{L\alpha} = 3.26", tail lift slope per rad
DEDA_CONV = 0.39     # thesis line 1962: d eps/d alpha with the nozzles aft (eps_0 = 0 there, line 1961)
I_T_STICK0 = 0.0611  # thesis line 2035: "ETA=C9*LS+0.0611", tail incidence at zero stick, rad
FIG10 = ((-5.0, -0.0786), (-2.0, 0.0), (0.0, 0.0611), (1.6, 0.1133))  # thesis lines 2030, 2016, 2035, 2044
FIG11 = {-5.0: 16200.0, -1.4: 0.0, 1.0: -12000.0, 1.6: -19000.0}      # thesis lines 2028, 2015, 2039, 2043
I_W_DEG = 1.75       # thesis line 1725: "constant incidence of 1.75"
T1_0, T2_0 = 6450.0, 7500.0   # thesis lines 1971 "T1=6450.+C1*V", 1991 "T2=7500.+C5*V"
T1_AT = {100.0: 7100.0, 200.0: 7520.0, 300.0: 7500.0}  # thesis lines 1977, 1986, 1989: the cold stream's segments
T95 = 13950.0        # thesis line 686: "13,950", the gross thrust at 95 %, V = 0
RPM_SPAN = 0.45      # thesis line 2448: "RPMX=0.95-((13950.-TT)*0.45)/13950." (E10)
WA_95, WA_0 = 370.0, 315.0  # thesis lines 1973 "WA=370." (95 %, V <= 100), 2425 "WA=315.+(T1*(1.+K))*C60"
F_I0 = 200.0         # thesis line 418: "about 200 lbf" in the hover
BLEED_RPM = 2.14     # thesis line 462: "w_b = w_{bMAX} [1 - 2.14(1 - N_F/N_{Fd})]"
BLEED_95 = 0.893     # thesis line 638: "[1 - 2.14 (.05)] = .893 w_{bMAX}"
FULL_BLEED_DEG = 20.0  # thesis line 460: "20° or greater"
G0 = 32.174          # standard gravity, ft/s^2 (test_units.py): the air flow's mass, as the model's

THESIS_QUOTES = {
    697: "X &= -F_W \\sin\\theta_0 - F_I \\sin\\theta_0 + L_{WB} \\sin\\alpha - D_{WB} \\cos\\alpha",
    698: "&L_T \\sin\\alpha_t + (T_1 + T_2) \\cos(\\delta_j + \\theta_{0T}) - F_u \\cos\\theta_0",
    699: "Z &= F_W \\cos\\theta_0 + F_I \\cos\\theta_0 - L_{WB} \\cos\\alpha - L_T \\cos\\alpha_t - D_{WB} \\sin\\alpha",
    700: "F_u \\sin\\theta_0 - F_{R1} - F_{R2} - (T_1 + T_2) \\sin(\\delta_j + \\theta_{0T})",
    701: "M &= -F_{R1}(h_{R1} - h) + F_{R2}(h_{R2} + h)",
    703: "(h - h_{nWB}) + (D_{WB} \\cos\\alpha - L_{WB} \\sin\\alpha) z_{WB}",
    704: "\\sin(\\delta_j + \\theta_{0T}) [T_1(h - h_{T1}) + T_2(h - h_{T2})]",
    1474: "(132.1/186)", 1484: "56 / 140 = .4", 1735: "A = 3.26", 1789: "21}{67}", 1937: "AWB=3.30",
    1935: "CLWB=ALPHA*AWB+0.331", 1615: "7.55", 1679: "= .060", 1702: ".0698 .237 .0064", 1936: "CMO=-0.0753",
    1741: "C_{L\\alpha} = 3.26", 1962: "ALPHAT=(1.-(0.39+(0.61/0.523)*DELJ))*ALPHA", 1961: "EPI=(DELJ/0.523)*EPIO",
    2030: "-0.0786", 2016: "ETA=(LS+2.)*C8", 2035: "ETA=C9*LS+0.0611", 2044: ".1133", 2028: "16200.",
    2015: "(LS+1.4)", 2039: "MR=-12000.", 2043: "MR=-19000.", 1725: "constant incidence of 1.75",
    1971: "T1=6450.+C1*V", 1991: "T2=7500.+C5*V", 1977: "T1=7100.", 1986: "T1=7520.", 1989: "T1=7500.",
    686: "13,950", 2448: "RPMX=0.95-((13950.-TT)*0.45)/13950.", 1973: "WA=370.", 2425: "WA=315.",
    418: "about 200 lbf", 462: "2.14(1 - N_F/N_{Fd})", 638: "= .893 w_{bMAX}", 460: "20° or greater",
    1966: "FI=(DELJ/1.57)*FIO",
}

S_T = A_TAIL * ((C_RT + C_TT) / 2.0) ** 2 / 144.0   # b_T = A c_avg, S_T = b_T c_avg: 43.829 ft^2
MAC_FT = 2.0 / 3.0 * C_R * (1 + C_T / C_R + (C_T / C_R) ** 2) / (1 + C_T / C_R) / 12.0  # 8.667 ft


def _check(got, terms, what):
    """``got`` against the sum of ``terms``, within REL of the sum of their magnitudes (and 1e-6,
    in lbf or ft lbf, where the sum is zero: round-off on forces of 1e4 is 1e-12)."""
    want, scale = sum(terms), sum(abs(t) for t in terms)
    assert abs(got - want) <= max(REL * scale, 1e-6), f"{what}: forces.py {got:.6g}, by hand {want:.6g} (terms {terms})"


def _level(V, alpha_deg, **kw):
    """Level flight: the flight path horizontal, theta_0 = alpha, so w_z = 0 and F_W = 0."""
    a = math.radians(alpha_deg)
    return FlightState(u_fps=V * math.cos(a), w_fps=V * math.sin(a), theta_deg=alpha_deg, **kw)


def _air_flow(T_total):
    """Air flow [lbf/s] by the provenance's law through App. C's statement 600 and App. B's 370:
    linear in the gross thrust from 315 at zero to 370 at 13,950 lbf (C60 = 55/13,950)."""
    return WA_0 + (WA_95 - WA_0) * T_total / T95


# --- The hover: thrust, intake force ----------------------------------------------------------------

@pytest.mark.parametrize("nozzle_deg,theta_deg", [(90.0, 0.0), (60.0, 10.0), (30.0, -5.0)])
def test_hover_forces_are_the_printed_x_and_z(data, nozzle_deg, theta_deg):
    """V = 0, 95 %, stick at Fig. 11's zero: only the thrust and F_I act. Printed X and Z with
    F_W = F_u = 0, no aerodynamics, F_R = 0: X = -F_I sin(theta_0) + (T1 + T2) cos(delta_j +
    theta_0T), Z = F_I cos(theta_0) - (T1 + T2) sin(delta_j + theta_0T), T1, T2 the static 6450
    and 7500 lbf, F_I = 200 delta_j/90 lbf (lines 418, 1966)."""
    f = evaluate(FlightState(theta_deg=theta_deg, nozzle_deg=nozzle_deg, stick_in=-1.4, rpm_pct=95.0), data, RHO)
    th, d = math.radians(theta_deg), math.radians(nozzle_deg + data.prop("propulsion/pegasus/engine-offset-deg"))
    F_I = F_I0 * nozzle_deg / 90.0
    _check(f.X, [-F_I * math.sin(th), (T1_0 + T2_0) * math.cos(d)], "X")
    _check(f.Z, [F_I * math.cos(th), -(T1_0 + T2_0) * math.sin(d)], "Z")
    cold = f.component("cold nozzles")
    _check(cold.X, [T1_0 * math.cos(d)], "cold X")
    _check(cold.Z, [-T1_0 * math.sin(d)], "cold Z")


@pytest.mark.parametrize("nozzle_deg,theta_deg", [(60.0, 10.0), (45.0, 0.0)])
def test_hover_moment_is_the_printed_m(data, nozzle_deg, theta_deg):
    """The printed M at V = 0, F_R = 0: sin(delta_j + theta_0T) [T1 (h - h_T1) + T2 (h - h_T2)]
    - F_I cos(theta_0)(l_N + h) + [-F_I sin(theta_0)] z_e, arms in ft from the aircraft's
    stations (l_N + h = h - x_intake). The model's nozzles and intake lie on the CG's height, so
    z_e = 0 and the thrust's X components have no arm (checked). Away from 90 deg the two
    terms do not cancel (at 90 deg the nozzles were placed to balance them)."""
    assert data.heights_in["cold_nozzle"] == data.heights_in["hot_nozzle"] == data.heights_in["intake"] == data.z_cg_in
    f = evaluate(FlightState(theta_deg=theta_deg, nozzle_deg=nozzle_deg, stick_in=-1.4, rpm_pct=95.0), data, RHO)
    d = math.radians(nozzle_deg + data.prop("propulsion/pegasus/engine-offset-deg"))
    h, st = data.x_cg_in, data.stations_in
    thrust = math.sin(d) * (T1_0 * (h - st["cold_nozzle"]) + T2_0 * (h - st["hot_nozzle"])) / 12.0
    intake = -F_I0 * nozzle_deg / 90.0 * math.cos(math.radians(theta_deg)) * (h - st["intake"]) / 12.0
    _check(f.M(data.x_cg_in, data.z_cg_in), [thrust, intake], "hover M about the CG")


# --- The puffers ---------------------------------------------------------------------------------------

@pytest.mark.parametrize("stick_in,rpm_pct,nozzle_deg", [(1.0, 95.0, 84.0), (-5.0, 95.0, 84.0),
                                                        (1.6, 88.0, 10.0), (-5.0, 90.0, 40.0)])
def test_puffer_force_is_the_moment_over_its_arm(data, stick_in, rpm_pct, nozzle_deg):
    """M_R = Fig. 11's moment x (C_b / 0.893) x the nozzle factor (lines 648, 460): C_b = 1 -
    2.14 (1 - N/100) (line 462), full bleed from 20 deg. The force is M_R over the arm, F_R1 =
    -M_R/(h_R1 - h) aft for a nose-down moment, F_R2 = M_R/(h + h_R2) ahead for a nose-up one
    (line 528; the printed M's -F_R1 (h_R1 - h) + F_R2 (h_R2 + h)); it acts up (-F_R in Z), and
    its moment about the CG is M_R."""
    f = evaluate(FlightState(theta_deg=6.0, nozzle_deg=nozzle_deg, stick_in=stick_in, rpm_pct=rpm_pct), data, RHO)
    c_b = 1.0 - BLEED_RPM * (1.0 - rpm_pct / 100.0)
    M_R = FIG11[stick_in] * c_b / BLEED_95 * min(1.0, nozzle_deg / FULL_BLEED_DEG)
    h, st = data.x_cg_in, data.stations_in
    F_R1 = max(-M_R, 0.0) / ((st["tail_puffer"] - h) / 12.0)
    F_R2 = max(M_R, 0.0) / ((h - st["nose_puffer"]) / 12.0)
    _check(f.parts["M_R"], [M_R], "M_R")
    tail_p, nose_p = f.component("tail puffer"), f.component("nose puffer")
    _check(tail_p.Z, [-F_R1], "tail puffer Z")
    _check(nose_p.Z, [-F_R2], "nose puffer Z")
    _check(tail_p.moment(h, data.z_cg_in) + nose_p.moment(h, data.z_cg_in), [-F_R1 * (st["tail_puffer"] - h) / 12.0,
                                                                            F_R2 * (h - st["nose_puffer"]) / 12.0],
           "the puffers' moment about the CG")


def test_no_bleed_with_the_nozzles_aft(data):
    """Bleed decreases linearly to zero at 0 deg of nozzle (line 460): no puffer force at 0 deg."""
    f = evaluate(FlightState(u_fps=300.0, theta_deg=0.0, nozzle_deg=0.0, stick_in=1.6), data, RHO)
    assert f.parts["M_R"] == 0.0 and f.component("tail puffer").Z == 0.0 and f.component("nose puffer").Z == 0.0


# --- The airfoils ----------------------------------------------------------------------------------------

def test_wing_body_lift_and_drag_are_app_a(data):
    """Flaps 50, 200 ft/s, alpha_w = 4 deg (alpha = 4 - 1.75 deg, Table A-3's row): C_L = 0.331 +
    3.30 alpha (the Fortran's CLWB), C_D = C_D0(200) + Delta C_Dmin + C_Di(4 deg) = 0.00755 +
    0.060 + 0.0064; the wing-body component is the printed L_WB sin(alpha) - D_WB cos(alpha) and
    -L_WB cos(alpha) - D_WB sin(alpha), and the flap moment the couple qbar S c_bar C_Mac (-0.0753)."""
    alpha_deg = 4.0 - I_W_DEG
    f = evaluate(_level(200.0, alpha_deg, nozzle_deg=0.0, flaps=1.0), data, RHO)
    a = math.radians(alpha_deg)
    qbar = 0.5 * RHO * 200.0**2
    L = qbar * S_W * (CL0_50 + A_WB50 * a)
    D = qbar * S_W * (CD0_200 + DCD_MIN + CDI_50_AW4)
    wb = f.component("wing-body")
    _check(wb.X, [L * math.sin(a), -D * math.cos(a)], "wing-body X")
    _check(wb.Z, [-L * math.cos(a), -D * math.sin(a)], "wing-body Z")
    _check(f.component("flap moment").couple, [qbar * S_W * MAC_FT * CM_AC_50], "flap moment M_0")


def test_tail_lift_is_qbar_st_at_alpha_t_resolved_with_alpha_t(data):
    """Nozzles aft: eps_0 = 0 (line 1961 at delta_j = 0), d eps/d alpha = 0.39 (line 1962); the
    stick at 0: i_t = 0.0611 rad (Fig. 10, line 2035). alpha_t = 0.61 alpha + 0.0611, L_T = qbar
    S_T a_T alpha_t (S_T from the tail planform, lines 1735, 1789; a_T line 1741), and the
    printed + L_T sin(alpha_t) in X, - L_T cos(alpha_t) in Z."""
    alpha_deg, V = 4.0, 250.0
    f = evaluate(_level(V, alpha_deg, nozzle_deg=0.0, stick_in=0.0, flaps=1.0), data, RHO)
    alpha_t = (1 - DEDA_CONV) * math.radians(alpha_deg) + I_T_STICK0
    L_T = 0.5 * RHO * V**2 * S_T * A_T * alpha_t
    tail = f.component("tail")
    assert f.alpha_t == pytest.approx(alpha_t, rel=1e-12)
    _check(tail.X, [L_T * math.sin(alpha_t)], "tail X")
    _check(tail.Z, [-L_T * math.cos(alpha_t)], "tail Z")


def test_level_flight_totals_are_the_printed_equations(data):
    """Every term at once, flaps 50, 200 ft/s, alpha_w = 4 deg, level (F_W = 0), nozzles aft (no
    F_I, no bleed), stick 0, 95 %: the printed X, Z and M about the CG, term by term (E2, E3 as the
    module docstring says). T1 = 7520 lbf at 200 ft/s (line 1986), T2 = 7500 + C5 V (line 1991,
    C5 the provenance's estimate), the air flow linear in thrust (315 to 370 lbf/s), F_u =
    (W_a/g) V; heights up: the wing-body a.c. z_WB and the tail's z_T above the CG."""
    V, alpha_deg = 200.0, 4.0 - I_W_DEG
    f = evaluate(_level(V, alpha_deg, nozzle_deg=0.0, stick_in=0.0, flaps=1.0, rpm_pct=95.0), data, RHO)
    a = th = math.radians(alpha_deg)
    qbar = 0.5 * RHO * V**2
    L = qbar * S_W * (CL0_50 + A_WB50 * a)
    D = qbar * S_W * (CD0_200 + DCD_MIN + CDI_50_AW4)
    alpha_t = (1 - DEDA_CONV) * a + I_T_STICK0
    L_T = qbar * S_T * A_T * alpha_t
    T = T1_AT[200.0] + T2_0 + data.prop("propulsion/pegasus/thrust-hot-speed-slope-lbf_fps") * V
    d = math.radians(data.prop("propulsion/pegasus/engine-offset-deg"))
    F_u = _air_flow(T) / G0 * V
    h, z = data.x_cg_in, data.z_cg_in
    l_N = (h - data.stations_in["intake"]) / 12.0
    z_WB, z_T = (data.z_ac_in - z) / 12.0, (data.heights_in["tail_ac"] - z) / 12.0
    l_T = (data.x_tail_ac_in - h) / 12.0
    _check(f.X, [L * math.sin(a), -D * math.cos(a), L_T * math.sin(alpha_t), T * math.cos(d), -F_u * math.cos(th)], "X")
    _check(f.Z, [-L * math.cos(a), -L_T * math.cos(alpha_t), -D * math.sin(a), -F_u * math.sin(th),
                 -T * math.sin(d)], "Z")
    M0 = qbar * S_W * MAC_FT * CM_AC_50
    _check(f.M(h, z), [F_u * math.sin(th) * l_N,                                    # E2
                       (L * math.cos(a) + D * math.sin(a)) * (h - data.x_ac_in) / 12.0,
                       (D * math.cos(a) - L * math.sin(a)) * z_WB,
                       math.sin(d) * T * 0.0,                                        # nozzles aft: sin(0) = 0
                       -math.cos(alpha_t) * L_T * l_T, -math.sin(alpha_t) * L_T * z_T,  # E3
                       M0], "M about the CG")


# --- The Pegasus ----------------------------------------------------------------------------------------

@pytest.mark.parametrize("V,T1", [(0.0, T1_0), *T1_AT.items()], ids=["0fps", "100fps", "200fps", "300fps"])
def test_pegasus_at_95_percent_is_app_bs_thrust(data, V, T1):
    """pegasus(V, 95): T1 at the ends of App. B's cold segments (6450, 7100, 7520, 7500 lbf at 0,
    100, 200, 300 ft/s), T2 = 7500 + C5 V, and the air flow 370 lbf/s at V = 0 (line 1973)."""
    T1_got, T2_got, W_a = pegasus(V, 95.0, data)
    C5 = data.prop("propulsion/pegasus/thrust-hot-speed-slope-lbf_fps")
    _check(T1_got, [T1], "T1")
    _check(T2_got, [T2_0 + C5 * V], "T2")
    if V == 0.0:
        _check(W_a, [WA_95], "air flow at 95 %, V = 0")


@pytest.mark.parametrize("rpm_pct", [50.0, 70.0, 85.0, 100.0])
def test_pegasus_follows_the_rpm_law(data, rpm_pct):
    """Static: the gross thrust by Sec. III's law with E10's span, T = 13,950 (1 - (0.95 - N)/0.45)
    (line 2448 solved for T), zero at 50 %; the streams in App. B's ratio 7500/6450 (the
    provenance's decision, E11); the air flow 315 lbf/s at zero thrust (line 2425), linear to 370."""
    T1, T2, W_a = pegasus(0.0, rpm_pct, data)
    T = T95 * (1.0 - (0.95 - rpm_pct / 100.0) / RPM_SPAN)
    _check(T1 + T2, [T], "T1 + T2")
    _check(T1, [T * T1_0 / (T1_0 + T2_0)], "T1")
    _check(W_a, [_air_flow(T)], "air flow")
    if rpm_pct == 50.0:
        assert T1 == pytest.approx(0.0, abs=1e-9) and W_a == pytest.approx(WA_0, rel=1e-12)


# --- table, table_slope, Component ------------------------------------------------------------------------

def test_table_is_fig10_with_its_ends_held():
    """table(): Fig. 10's points (lines 2030, 2016, 2035, 2044) and, beyond the stick's stops,
    the tailplane's -10 and +12 deg held (5 decimals in the XML: 1e-5 rad)."""
    for stick, it in FIG10:
        assert table("fcs/tail-incidence-rad", stick) == pytest.approx(it, abs=1e-12)
    assert table("fcs/tail-incidence-rad", -20.0) == pytest.approx(math.radians(-10.0), abs=1e-5)
    assert table("fcs/tail-incidence-rad", 20.0) == pytest.approx(math.radians(12.0), abs=1e-5)


def test_table_slope_is_the_segments_and_the_mean_at_a_breakpoint():
    """table_slope(): inside a segment its slope, worked from Fig. 10's points: 0.0611/2 rad/in on
    -2..0 and (0.1133 - 0.0611)/1.6 on 0..1.6; at the breakpoint 0 the mean of the two (the
    documented central difference); 0 beyond the ends. A central difference over 2e-7 in of a
    straight line is exact to about 1e-16 x 0.1/1e-7 = 1e-10 relative: 1e-6 allowed."""
    s1 = (FIG10[2][1] - FIG10[1][1]) / (FIG10[2][0] - FIG10[1][0])
    s2 = (FIG10[3][1] - FIG10[2][1]) / (FIG10[3][0] - FIG10[2][0])
    assert table_slope("fcs/tail-incidence-rad", -1.0) == pytest.approx(s1, rel=1e-6)
    assert table_slope("fcs/tail-incidence-rad", 0.8) == pytest.approx(s2, rel=1e-6)
    assert table_slope("fcs/tail-incidence-rad", 0.0) == pytest.approx((s1 + s2) / 2, rel=1e-6)
    assert table_slope("fcs/tail-incidence-rad", 10.0) == pytest.approx(0.0, abs=1e-9)


@pytest.mark.parametrize("X,Z,x_in,z_in", [(0.0, -1000.0, 350.0, 0.0), (500.0, 0.0, 60.0, 24.0),
                                           (-300.0, 800.0, -60.0, -10.0)])
def test_component_moment_is_the_cross_product(X, Z, x_in, z_in):
    """Component.moment about a point is r x F (numpy.cross) in body axes, x forward and z down,
    r from the point to the station: stations are inches aft of the apex and heights inches up,
    so r = (-(x - x_ref), 0, -(z - z_ref))/12 ft; plus the couple."""
    x_ref, z_ref = 61.75, 0.0
    c = Component("test", x_in, z_in, X=X, Z=Z, couple=123.0)
    r = np.array([-(x_in - x_ref), 0.0, -(z_in - z_ref)]) / 12.0
    want = float(np.cross(r, np.array([X, 0.0, Z]))[1]) + 123.0
    assert c.moment(x_ref, z_ref) == pytest.approx(want, rel=1e-12, abs=1e-9)


# --- Bad input ---------------------------------------------------------------------------------------------

def test_an_unknown_table_is_an_input_error():
    """table()/table_slope() of a name the model lacks: InputError (pyanalysis.model.xml_table)."""
    with pytest.raises(InputError, match="no table named"):
        table("aero/no-such-table", 0.0)
    with pytest.raises(InputError, match="no table named"):
        table_slope("aero/no-such-table", 0.0)


def test_an_unknown_component_is_a_clear_error(data):
    """ForceModel.component of a name that is not one of its components: a KeyError/InputError
    naming it, as every other lookup of the package does."""
    f = evaluate(FlightState(), data, RHO)
    with pytest.raises((KeyError, InputError)):
        f.component("canard")


# --- The citations ---------------------------------------------------------------------------------------

def test_thesis_quotes_are_on_their_lines():
    """Bookkeeping: every thesis line this file cites holds the text quoted for it."""
    bad = quotes_off_their_lines(thesis_lines(), THESIS_QUOTES)
    assert not bad, bad
