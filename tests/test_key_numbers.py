"""Every key number of the model seen by a physics test whose expected value comes from outside
the code (issue 28, item 1; docs/data-provenance.md, "Key numbers").

Each test puts JSBSim at states (``pyanalysis.load_fdm``, ``apply_state``) and reads what
JSBSim computes there -- the total forces and moments on the airframe
(``forces/fb*-total-lbs``, ``moments/*-total-lbsft``), the pitch acceleration, the wing-body's
lift and drag (``forces/fwz-aero-lbs``, ``forces/fwx-aero-lbs``: JSBSim reports them as
positive lift and drag) -- and compares it with a value worked out here by hand from numbers
typed from their sources:

* the thesis, AFIT GAM/AE/68-11 (Winters, 1968), ../shared/thesis/GAM-AE-68-11-winters-1968.txt,
  each number with its line (``# thesis line N``; test_thesis_quotes_are_on_their_lines checks
  that the quoted text is on that line);
* Datcom's equations (the fin), with the chart readings the provenance page records;
* for the estimates, the reasoning docs/data-provenance.md gives for them (a hover moment
  balance, a radius of gyration, a station measured from the nose), redone here.

Nothing expected is read from the XML or computed by pyanalysis. Where the model follows a
decision of docs/errata.md rather than a printed number (E5, E6, E9, E10, E12, E14), the
expected value follows the decision, and the test says so.

Each test isolates its number by a difference that leaves everything else as it was: a stick
step in the hover moves only the puffers (no airspeed: no tail lift); a stick step with the
nozzles aft moves only the tail (no bleed: no puffers); the tail on minus the tail off
(``aero/a-t-per-rad`` set to 0 in a second FDM, the wind tunnel's tail-off run) is the tail's
own force; flaps 50 minus flaps up at zero wing incidence is Delta C_Dmin alone.

Tolerance. Unless a test says otherwise, REL = 0.3 %, argued before any result was seen: the
expected values are the model's documented relations evaluated on typed numbers, so they
differ from JSBSim's only by round-off and by the XML's rounding of derived numbers (S_T 43.83
for 43.829 ft^2, the tail a.c. 328.9 for 328.91 in, the CG 61.75 for 61.747 in, I_yy 23,640
for 23,639 slug ft^2, the tail puffer 350 for 349.92 in, the wing tips +-136.9 for +-136.85 in,
C5 2.374 for 2.3745 lbf/(ft/s)), each under 0.05 %. A 3 % change of any key number
(tools/mutation_check.py) must fail: each test states the smallest change a mutation makes in
what it checks, at least 1 %, so 0.3 % is six times the largest rounding and under a third of
the smallest mutation effect.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import pyanalysis
from pyanalysis import FlightState, apply_state

from conftest import quotes_off_their_lines, thesis_lines

REL = 3e-3  # the module docstring's argument

# --- Thesis numbers (line of ../shared/thesis/GAM-AE-68-11-winters-1968.txt) --------------------

S_W = 186.0          # thesis line 1474: "(132.1/186)", wing area, ft^2
A_W = 2.797          # thesis line 1494: "(1.4)(2.797)(.765)", wing aspect ratio
C_R, C_T = 140.0, 56.0   # thesis line 1484: "56 / 140 = .4", wing root and tip chords, in
TAN_LE = 0.84        # thesis line 1496: "(2.1)(2.797)(0.84)", tan of the leading-edge sweep
I_W_DEG = 1.75       # thesis line 1725: "constant incidence of 1.75"
L_BODY_IN = 509.92   # thesis line 1589: "509.92}{74}", body length l_B, in
D_BODY_IN = 74.0     # thesis line 1589: equivalent body diameter, in
L_NOSE_IN = 144.0    # thesis line 1755: "-.5(144)", the Datcom nose length, in: the nose is 144 in ahead of the apex
CG_RANGE = (0.095, 0.145)  # thesis line 286: "from 0.095 to 0.145", CG range, fraction of the MAC
A_TAIL = 3.26        # thesis line 1735: "A = 3.26", tail aspect ratio
C_RT, C_TT = 67.0, 21.0    # thesis line 1789: "21}{67}", tail root and tip chords, in
L_WT_FT = 16.663     # thesis line 1809: "16.663}{11.41}", wing-tip quarter chord to tail quarter chord, ft
A_T = 3.26           # thesis line 1741: "C_{L\alpha} = 3.26", tail lift-curve slope, per rad (Fortran AT=3.26, line 1938)
A_WB0 = 3.35         # thesis line 1476: "a_{WB} = 3.35", wing-body lift-curve slope flaps up, per rad
A_WB50 = 3.30        # thesis line 1937: "AWB=3.30", flaps 50 (App. A line 1532: "= 3.30")
CL0_50 = 0.331       # thesis line 1935: "CLWB=ALPHA*AWB+0.331"
ALPHA_MAX_50 = 0.2090  # thesis line 1922: "IF(ALPHA.LE.0.2090.AND.ALPHA.GE.-0.1395)", the linear range flaps 50
DCD_MIN = 0.060      # thesis line 1679: "= .054 + .00625 = .060", Delta C_Dmin of the 50 deg flaps
CD0_200 = 7.55e-3    # thesis line 1615: Table A-1, C_D0 x 10^3 = 7.55 at 200 ft/s
EPS_MAX_DEG = 10.0   # thesis line 387: "approximately 10", the maximum downwash, deg
DEDA_CONV = 0.39     # thesis line 1962: "ALPHAT=(1.-(0.39+(0.61/0.523)*DELJ))*ALPHA", conventional d eps/d alpha
T1_0, T2_0 = 6450.0, 7500.0   # thesis lines 1971 "T1=6450.+C1*V", 1991 "T2=7500.+C5*V": 95 %, V = 0, lbf
T1_100, T1_200, T1_300 = 7100.0, 7520.0, 7500.0  # thesis lines 1977, 1986, 1989: the cold segments' ends
T95 = 13950.0        # thesis line 686: T.95 = 13,950 lbf
RPM_SPAN = 0.45      # thesis line 2448: "RPMX=0.95-((13950.-TT)*0.45)/13950." (E10: 0.45, not line 684's .47)
RPM_SPEED = (0.08, 423.0)  # thesis line 2449: "RPMV=RPMX-(0.08*V)/423.", the RPM law at constant thrust
WA_95 = 370.0        # thesis line 1973: "WA=370.", intake air flow at 95 % and V = 0, lbf/s
WA_0 = 315.0         # thesis line 2425: "600 WA=315.+(T1*(1.+K))*C60", the air flow at zero thrust (App. C), lbf/s
F_I0 = 200.0         # thesis line 418: "about 200 lbf", jet-induced intake force in the hover
BLEED_RPM = 2.14     # thesis line 462: "w_b = w_{bMAX} [1 - 2.14(1 - N_F/N_{Fd})]"
FULL_BLEED_DEG = 20.0  # thesis line 460: "20° or greater", full bleed from this nozzle angle
# Fig. 11 as the Fortran linearises it (stick in, moment ft lbf, nose up positive), through
# every printed point (E12): thesis line 2028 (-5 in: "16200."), 2015 (-1.4 in: "(LS+1.4)"),
# 2039 (1 in: "-12000."), 2043 (1.6 in: "-19000."); saturated beyond.
FIG11 = ((-5.0, 16200.0), (-1.4, 0.0), (1.0, -12000.0), (1.6, -19000.0))
# Fig. 10's gearing as the Fortran linearises it (stick in, tail incidence rad): thesis line
# 2030 (-5 in: "-0.0786"), 2016 (-2 in: "(LS+2.)*C8", i_t = 0), 2035 (0 in: "0.0611"), 2044
# (1.6 in: ".1133").
FIG10 = ((-5.0, -0.0786), (-2.0, 0.0), (0.0, 0.0611), (1.6, 0.1133))

THESIS_QUOTES = {  # line: text that must be on it (whitespace-normalised)
    1474: "(132.1/186)", 1494: "(2.797)", 1484: "56 / 140 = .4", 1496: "(0.84)",
    1725: "constant incidence of 1.75", 1589: "509.92}{74}", 1755: "-.5(144)",
    286: "from 0.095 to 0.145", 1735: "A = 3.26", 1789: "21}{67}", 1809: "16.663}{11.41}",
    1741: "C_{L\\alpha} = 3.26", 1938: "AT=3.26", 1476: "a_{WB} = 3.35", 1937: "AWB=3.30",
    1532: "= 3.30", 1935: "CLWB=ALPHA*AWB+0.331", 1922: "IF(ALPHA.LE.0.2090.AND.ALPHA.GE.-0.1395)",
    1679: "= .060", 1615: "7.55", 387: "approximately 10",
    1962: "ALPHAT=(1.-(0.39+(0.61/0.523)*DELJ))*ALPHA", 1971: "T1=6450.+C1*V", 1991: "T2=7500.+C5*V",
    1977: "T1=7100.", 1986: "T1=7520.", 1989: "T1=7500.", 686: "13,950",
    2448: "RPMX=0.95-((13950.-TT)*0.45)/13950.", 2449: "RPMV=RPMX-(0.08*V)/423.",
    1973: "WA=370.", 2425: "WA=315.", 418: "about 200 lbf", 462: "2.14(1 - N_F/N_{Fd})",
    460: "20° or greater", 2028: "16200.", 2015: "(LS+1.4)", 2039: "MR=-12000.", 2043: "MR=-19000.",
    2030: "-0.0786", 2016: "ETA=(LS+2.)*C8", 2035: "ETA=C9*LS+0.0611", 2044: ".1133",
    1958: "EPI=(0.5+0.5*((1.046-DELJ)/0.523))*EPIO", 1959: "ALPHAT=(0.5-((1.046-DELJ)/0.523)*0.5)*ALPHA",
    1961: "EPI=(DELJ/0.523)*EPIO", 1949: "ZERO FROM DELJ= 90 DEG", 2349: "EPI=(1.57-DELJ)/0.523*EPIO",
    2350: "ALPHAT=(DELJ-1.046)/0.523*ALPHA", 2352: "EPI=EPIO", 2360: "ALPHAT=(1.-(0.39+(0.61/0.523)*DELJ))*ALPHA",
    1966: "FI=(DELJ/1.57)*FIO", 648: "M_{RNF} = (C_b/0.893) M_R .95",
}

# --- Estimates, redone from the reasoning docs/data-provenance.md gives ---------------------------

G0 = 32.174          # standard gravity, ft/s^2: the weight's mass (JSBSim's and the provenance's)
W_LB = 13000.0       # provenance "weight W": estimate from the thesis's reported transition
K_Y = 0.36           # provenance "I_yy": k_y = 0.36 L/2, a fighter's radius of gyration
CG_MAC = 0.12        # provenance "CG x (h)": 0.12 MAC, the middle of line 286's range
NOZZLE_SPACING_IN = 50.0  # provenance "cold (front) nozzles": h_T2 - h_T1 = 50 in
X_INTAKE_IN = -60.0  # provenance "intake": l_N = 60 in ahead of the apex
Z_TAIL_IN = 12.0     # provenance "tail a.c. height z_T": +12 in
X_NOSE_PUFFER_IN = -L_NOSE_IN + 14.0   # provenance "nose puffer h_R2": 14 in aft of the nose
X_TAIL_PUFFER_IN = 366.0 - 16.0        # provenance "tail puffer h_R1": 16 in ahead of the body's end, -144 + 509.92 = 366 in
ROLL_MOMENT_MAX = 5000.0   # provenance "rcs/roll-moment-max-lbft": estimate, ft lbf per unit stick
YAW_MOMENT_MAX = 8000.0    # provenance "rcs/yaw-moment-max-lbft": estimate, ft lbf per unit pedal

# The geometry the estimates stand on, from the thesis's planform:
LAMBDA = C_T / C_R
B_IN = math.sqrt(A_W * S_W) * 12.0                                   # span, 273.71 in
MAC_IN = 2.0 / 3.0 * C_R * (1 + LAMBDA + LAMBDA**2) / (1 + LAMBDA)   # 104.0 in
MAC_LE_IN = B_IN / 6.0 * (1 + 2 * LAMBDA) / (1 + LAMBDA) * TAN_LE    # 49.27 in aft of the apex
X_CG_IN = MAC_LE_IN + CG_MAC * MAC_IN                                # 61.75 in
X_TAIL_IN = B_IN / 2.0 * TAN_LE + C_T / 4.0 + L_WT_FT * 12.0         # tail a.c., 328.91 in
S_T = A_TAIL * ((C_RT + C_TT) / 2.0) ** 2 / 144.0                    # b_T = A_T c_avg; S_T = b_T c_avg: 43.829 ft^2
IYY = W_LB / G0 * (K_Y * L_BODY_IN / 2.0 / 12.0) ** 2                # 23,639 slug ft^2
# The nozzle stations: provenance's hover balance at 95 %, nozzles vertical, puffers at zero,
# T1 (h - h_T1) + T2 (h - h_T2) = F_I (l_N + h), with h_T2 = h_T1 + 50 in, solved for h_T1.
X_COLD_IN = X_CG_IN - (F_I0 * (X_CG_IN - X_INTAKE_IN) + T2_0 * NOZZLE_SPACING_IN) / (T1_0 + T2_0)
X_HOT_IN = X_COLD_IN + NOZZLE_SPACING_IN
L_T_FT = (X_TAIL_IN - X_CG_IN) / 12.0        # tail arm
H_T_FT = Z_TAIL_IN / 12.0                    # tail a.c. above the CG (on the FDL)
L_I_FT = (X_CG_IN - X_INTAKE_IN) / 12.0      # intake ahead of the CG


def _t1_95(V):
    """T1 at 95 %, lbf (App. B, lines 1971-1989): segments through 6450, 7100, 7520, 7500 lbf at
    0, 100, 200, 300 ft/s, slopes C1-C3 by continuity, C4 = C3 beyond (E9; the provenance)."""
    pts = ((0.0, T1_0), (100.0, T1_100), (200.0, T1_200), (300.0, T1_300))
    if V >= 300.0:
        return T1_300 + (T1_300 - T1_200) / 100.0 * (V - 300.0)
    return float(np.interp(V, *zip(*pts)))


def _c5():
    """C5, lbf/(ft/s): the provenance's estimate. Sec. III's RPM law at constant thrust (line
    2449) with dT/dN = T.95/0.45 is a total gross thrust T.95 + s V at constant RPM,
    s = 0.08 T.95/(0.45 x 423); C5 makes the cold stream plus a linear hot one fit it by least
    squares over 0-423 ft/s: C5 = s - (int dT1 V dV)/(int V^2 dV)."""
    s = RPM_SPEED[0] * T95 / (RPM_SPAN * RPM_SPEED[1])
    V = np.linspace(0.0, RPM_SPEED[1], 42301)
    dT1 = np.array([_t1_95(v) for v in V]) - T1_0
    return s - float(np.sum(dT1 * V) / np.sum(V * V))


C5 = _c5()


def _t95(V):
    """Gross thrust T1 + T2 at 95 %, lbf."""
    return _t1_95(V) + T2_0 + C5 * V


def _table(points, x):
    """Piecewise linear through ``points``, held beyond the ends (as the Fortran saturates)."""
    xs, ys = zip(*points)
    return float(np.interp(x, xs, ys))


def _bleed_scale(rpm_pct, nozzle_deg):
    """The puffers' moment over Fig. 11's: C_b/0.893 (line 648) times the nozzle factor (line 460)."""
    def c_b(n):
        return 1.0 - BLEED_RPM * (1.0 - n / 100.0)
    return c_b(rpm_pct) * min(1.0, nozzle_deg / FULL_BLEED_DEG) / c_b(95.0)


# --- JSBSim -------------------------------------------------------------------------------------

_READ = {"X": "forces/fbx-total-lbs", "Y": "forces/fby-total-lbs", "Z": "forces/fbz-total-lbs",
         "L": "moments/l-total-lbsft", "M": "moments/m-total-lbsft", "N": "moments/n-total-lbsft",
         "qdot": "accelerations/qdot-rad_sec2", "lift": "forces/fwz-aero-lbs", "drag": "forces/fwx-aero-lbs",
         "qbar": "aero/qbar-psf", "rho": "atmosphere/rho-slugs_ft3"}


def _at(fdm, **state):
    """JSBSim's totals at a state (FlightState's fields)."""
    apply_state(fdm, FlightState(**state))
    return {k: fdm[p] for k, p in _READ.items()}


def _hover(**kw):
    """The hover at 500 ft, V = 0, wings level, nozzles vertical, 95 %, stick at Fig. 11's zero."""
    return {"theta_deg": 0.0, "nozzle_deg": 90.0, "stick_in": -1.4, "rpm_pct": 95.0, **kw}


def _level(V_fps, alpha_deg, **kw):
    a = math.radians(alpha_deg)
    return {"u_fps": V_fps * math.cos(a), "w_fps": V_fps * math.sin(a), "theta_deg": alpha_deg, **kw}


def _check(got, want, what, rel=REL, abs_=0.0):
    err = abs(got - want)
    ok = err <= max(rel * abs(want), abs_)
    assert ok, (f"{what}: JSBSim {got:.6g}, expected {want:.6g}, error {got - want:+.4g}"
                + (f" ({(got - want) / want:+.3%})" if want else ""))


# --- I_yy ---------------------------------------------------------------------------------------

@pytest.mark.parametrize("stick_in", [1.0, 1.6, -5.0, -3.0])
def test_pitch_acceleration_of_a_puffer_moment_is_moment_over_Iyy(fdm, stick_in):
    """In the hover a stick step changes only the puffers' moment, which is Fig. 11's (the
    model keeps M_R as Fig. 11 gives it, E14): delta q_dot = M_R / I_yy, I_yy = m (0.36 L/2)^2
    (the provenance's estimate, L from line 1589). A 3 % change of I_yy moves q_dot by 2.9-3.1 %."""
    base, step = _at(fdm, **_hover()), _at(fdm, **_hover(stick_in=stick_in))
    M_R = _table(FIG11, stick_in)
    _check(step["M"] - base["M"], M_R, "pitching moment of the stick step (Fig. 11)")
    _check(step["qdot"] - base["qdot"], M_R / IYY, "q_dot of the stick step = M_R / I_yy")


# --- The pitch puffers' arms ----------------------------------------------------------------------

@pytest.mark.parametrize("stick_in,rpm_pct,nozzle_deg", [(1.0, 95.0, 90.0), (-5.0, 95.0, 90.0),
                                                        (1.6, 88.0, 90.0), (-3.0, 95.0, 10.0)])
def test_puffer_force_of_a_hover_stick_step_is_moment_over_arm(fdm, stick_in, rpm_pct, nozzle_deg):
    """A stick step in the hover changes the vertical force by the puffer force (both puffers
    blow down, their forces act up), the moment over its arm from the CG (E14): nose-up moments
    from the nose puffer at h_R2, nose-down ones from the tail puffer at h_R1, the moment scaled
    by the bleed law (lines 460, 462, 648). No airspeed: the tail incidence the stick also moves
    makes no lift. A 3 % change of the nose station moves its force by 2.0 %, of the tail
    station by 3.5 %."""
    base = _at(fdm, **_hover(rpm_pct=rpm_pct, nozzle_deg=nozzle_deg))
    step = _at(fdm, **_hover(rpm_pct=rpm_pct, nozzle_deg=nozzle_deg, stick_in=stick_in))
    M_R = _table(FIG11, stick_in) * _bleed_scale(rpm_pct, nozzle_deg)
    arm_ft = ((X_CG_IN - X_NOSE_PUFFER_IN) if M_R > 0 else (X_TAIL_PUFFER_IN - X_CG_IN)) / 12.0
    _check(step["Z"] - base["Z"], -abs(M_R) / arm_ft, "vertical force of the stick step = -|M_R|/arm")
    _check(step["M"] - base["M"], M_R, "pitching moment of the stick step = M_R")
    assert step["X"] - base["X"] == pytest.approx(0.0, abs=1e-6)


# --- The tail: S_T, a_T, the tail arm -------------------------------------------------------------

def _tail_force(qbar, alpha_t):
    """The tail lift L_T = qbar S_T a_T alpha_t (Sec. III; q = 0, no alphadot) at the tail a.c.,
    resolved with alpha_t (thesis Sec. IV's X and Z equations, E30): body X = L_T sin(alpha_t),
    Z = -L_T cos(alpha_t); about the CG M = -L_T (l_t cos(alpha_t) + h_t sin(alpha_t))."""
    L = qbar * S_T * A_T * alpha_t
    return {"X": L * math.sin(alpha_t), "Z": -L * math.cos(alpha_t),
            "M": -L * (L_T_FT * math.cos(alpha_t) + H_T_FT * math.sin(alpha_t))}


@pytest.mark.parametrize("V_fps,alpha_deg,sticks", [(340.0, 2.0, (0.2, 1.2)), (250.0, 6.0, (-1.8, -0.2))],
                         ids=["340fps-a2-stick0.2to1.2", "250fps-a6-stick-1.8to-0.2"])
def test_tail_force_of_a_stick_step_with_the_nozzles_aft(fdm, V_fps, alpha_deg, sticks):
    """Nozzles aft: no bleed (line 460), no puffers, no downwash but the conventional
    d eps/d alpha = 0.39 (line 1962; eps_0 = 0). A stick step moves only the tail incidence,
    along Fig. 10's gearing (one segment of it), and the forces and moment change by the tail
    lift's: qbar S_T a_T delta(alpha_t) at the tail a.c., l_t from the CG. S_T or a_T 3 % moves
    the forces and the moment by 3 %; the tail station 3 % moves the moment by 3.7 %."""
    a = math.radians(alpha_deg)
    got = [_at(fdm, **_level(V_fps, alpha_deg, nozzle_deg=0.0, stick_in=s)) for s in sticks]
    want = [_tail_force(g["qbar"], (1 - DEDA_CONV) * a + _table(FIG10, s)) for g, s in zip(got, sticks)]
    for k in ("X", "Z", "M"):
        _check(got[1][k] - got[0][k], want[1][k] - want[0][k], f"{k} of the stick step (tail lift)")


def _downwash(schedule, nozzle_deg):
    """eps_0 [rad] and d eps/d alpha of the Fortran's schedules (breakpoints 30, 60, 90 deg, E4).
    Accelerating (App. B, lines 1949, 1958-1962): eps_0/eps_max = delta_j/30 to 30 deg, 1 to 0.5
    from 30 to 60, 0 above; d eps/d alpha = 0.39 + 0.61 delta_j/30 to 30, 1 to 0.5 from 30 to
    60, 0 above (E5: the comment's 0, not statement 22's ALPHAT=0). Nonaccelerating (App. C,
    lines 2349-2360): eps_0/eps_max = delta_j/30 to 30 (E6: to zero, not the 0.1 floor), 1 from
    30 to 60, (90 - delta_j)/30 above; d eps/d alpha the same below 30, 1 to 60, (90 - delta_j)/30."""
    d = nozzle_deg
    if d <= 30.0:
        e, deda = d / 30.0, DEDA_CONV + (1 - DEDA_CONV) * d / 30.0
    elif schedule == 0:
        e = deda = (1.0 - 0.5 * (d - 30.0) / 30.0) if d <= 60.0 else 0.0
    else:
        e = deda = 1.0 if d <= 60.0 else max(0.0, (90.0 - d) / 30.0)
    return math.radians(EPS_MAX_DEG) * e, deda


# (schedule, nozzle, alpha, stick): each downwash number moves alpha_t by at least 1 % at one of
# them (ids say which): eps_max at 15, 45, 60 (4-7.5 %); 0.39 at 0 (1.9 %); the accelerating
# tables' 0.5 at 60 deg at 60 (eps_0 6 %, d eps/d alpha 4.8 %); the nonaccelerating tables' 1.0
# at 60 deg at 75 (6 %, 4.8 %) and at 45 (2.3 %, 1.8 %); 75 deg accelerating checks E5.
DOWNWASH_CASES = [(0, 0.0, 8.0, -2.0), (0, 15.0, 4.0, -2.0), (0, 45.0, 4.0, 0.0), (0, 60.0, 8.0, 0.0),
                  (0, 75.0, 4.0, -2.0), (1, 15.0, 4.0, -2.0), (1, 45.0, 8.0, 0.0), (1, 75.0, 8.0, 0.0)]


@pytest.mark.parametrize("schedule,nozzle_deg,alpha_deg,stick_in", DOWNWASH_CASES,
                         ids=[f"{'acc' if c[0] == 0 else 'steady'}-noz{c[1]:g}-a{c[2]:g}" for c in DOWNWASH_CASES])
def test_tail_on_minus_tail_off_is_the_tail_lift_in_the_downwash(fdm, schedule, nozzle_deg, alpha_deg, stick_in):
    """The tail's own forces and moment, the tail on minus the tail off (the same state in a
    second FDM with a_T = 0: nothing else of the model reads a_T), against the tail lift at
    alpha_t = (1 - d eps/d alpha) alpha + i_t - eps_0 with the thesis's downwash schedules
    (Fig. 10's i_t; eps_max 10 deg, line 387). Sees S_T, a_T, the tail arm and the schedules."""
    state = _level(250.0, alpha_deg, nozzle_deg=nozzle_deg, stick_in=stick_in, downwash_schedule=schedule)
    on = _at(fdm, **state)
    off = _at(pyanalysis.load_fdm(), **state, extra={"aero/a-t-per-rad": 0.0})
    eps0, deda = _downwash(schedule, nozzle_deg)
    alpha_t = (1 - deda) * math.radians(alpha_deg) + _table(FIG10, stick_in) - eps0
    want = _tail_force(on["qbar"], alpha_t)
    for k in ("X", "Z", "M"):
        _check(on[k] - off[k], want[k], f"tail {k} (alpha_t {math.degrees(alpha_t):.3f} deg)")


# --- Wing-body: a_WB, Delta C_Dmin ---------------------------------------------------------------

@pytest.mark.parametrize("flaps", [1.0, 0.0], ids=["flaps50", "flaps-up"])
def test_wing_body_lift_slope(fdm, flaps):
    """JSBSim's wing-body lift between alpha = -4 and 8 deg (inside both linear ranges) at
    250 ft/s: qbar S_w a_WB delta(alpha) with App. A's a_WB (3.30 flaps 50, 3.35 up); and the
    lift at 4 deg, qbar S_w C_L with C_L = 0.331 + a_WB alpha flaps 50 (the Fortran's CLWB) and
    a_WB (alpha + i_w) flaps up (Sec. III). A 3 % change of a_WB moves the difference by 3 %."""
    a_wb = A_WB50 if flaps else A_WB0
    lo, hi, mid = (_at(fdm, **_level(250.0, a, flaps=flaps)) for a in (-4.0, 8.0, 4.0))
    _check(hi["lift"] - lo["lift"], hi["qbar"] * S_W * a_wb * math.radians(12.0), "lift difference, -4 to 8 deg")
    cl = CL0_50 + a_wb * math.radians(4.0) if flaps else a_wb * math.radians(4.0 + I_W_DEG)
    _check(mid["lift"], mid["qbar"] * S_W * cl, "lift at 4 deg")


def test_flap_drag_increment_is_delta_cd_min(fdm):
    """At zero wing incidence (alpha = -i_w) both induced-drag tables (A-2, A-3) are 0, so the
    50 deg flaps add Delta C_Dmin = 0.060 (App. A) alone: D(flaps 50) - D(up) = 0.060 qbar S_w;
    at 200 ft/s the flaps-50 drag is qbar S_w (C_D0 + 0.060), C_D0 = 0.00755 (Table A-1). A 3 %
    change of Delta C_Dmin moves the increment by 3 % (the whole drag by 2.7 %)."""
    state = _level(200.0, -I_W_DEG)
    up, down = _at(fdm, **state, flaps=0.0), _at(fdm, **state, flaps=1.0)
    _check(down["drag"] - up["drag"], DCD_MIN * down["qbar"] * S_W, "drag of the 50 deg flaps")
    _check(down["drag"], (CD0_200 + DCD_MIN) * down["qbar"] * S_W, "drag, flaps 50, 200 ft/s")


# --- The nozzle stations: the hover moment balance -------------------------------------------------

@pytest.mark.parametrize("nozzle_deg,theta_deg", [(90.0, 0.0), (90.0, 6.0), (60.0, 0.0), (30.0, 10.0)])
def test_hover_pitching_moment_of_the_two_thrusts(fdm, nozzle_deg, theta_deg):
    """Hover, 95 %, puffers at zero: M = sin(delta_j) [T1 (h - h_T1) + T2 (h - h_T2)] - F_I
    cos(theta) (h - x_I), F_I = 200 delta_j/90 lbf (line 1966) down the local vertical at the
    intake, with the stations of the provenance's balance (which makes M = 0 at 90 deg and
    theta = 0). Absolute tolerance 20 ft lbf: the XML's stations (33.12, 83.12 in) and CG
    (61.75 in) round the balance's by under 0.01 in, under 4 ft lbf; a 3 % change of the cold
    station moves M by 534 sin(delta_j) ft lbf (267 at 30 deg), of the hot one by 1558 sin(delta_j)."""
    got = _at(fdm, **_hover(nozzle_deg=nozzle_deg, theta_deg=theta_deg))
    d = math.radians(nozzle_deg)
    thrusts = T1_0 * (X_CG_IN - X_COLD_IN) + T2_0 * (X_CG_IN - X_HOT_IN)
    intake = F_I0 * nozzle_deg / 90.0 * math.cos(math.radians(theta_deg)) * (X_CG_IN - X_INTAKE_IN)
    _check(got["M"], (math.sin(d) * thrusts - intake) / 12.0, "hover pitching moment", rel=0.0, abs_=20.0)


# --- The thrust slopes ----------------------------------------------------------------------------

def test_hover_thrust_at_95_percent(fdm):
    """Hover, 95 %, nozzles vertical, wings level: Z = -(T1 + T2) + F_I = -13,950 + 200 lbf
    (lines 1971, 1991, 418). A 3 % change of T1 (T2) at V = 0 moves Z by 1.4 % (1.6 %)."""
    got = _at(fdm, **_hover())
    _check(got["Z"], -(T1_0 + T2_0) + F_I0, "hover vertical force")


@pytest.mark.parametrize("rpm_pct", [85.0, 90.0, 100.0])
def test_hover_thrust_against_rpm(fdm, rpm_pct):
    """Sec. III's law (T.95 - T)/T.95 = (0.95 - N)/0.45 (E10): in the hover the vertical force
    changes by the thrust's change, -13,950 (N - 0.95)/0.45 lbf; F_I and the puffers (stick at
    Fig. 11's zero) do not move. A 3 % change of 0.45 moves it by 2.9-3.1 %."""
    base, got = _at(fdm, **_hover()), _at(fdm, **_hover(rpm_pct=rpm_pct))
    _check(got["Z"] - base["Z"], -T95 * (rpm_pct / 100.0 - 0.95) / RPM_SPAN, "vertical force change with RPM")


@pytest.mark.parametrize("V_fps", [200.0, 400.0])
def test_thrust_gain_with_speed(fdm, V_fps):
    """The thrust's gain with speed at 95 %, T(V) - T(0) = dT1(V) + C5 V (App. B's cold segments
    and the provenance's C5), isolated by a double difference: the nozzles from 62 to 98.5 deg
    (both above 60: no downwash in either; stick at Fig. 11's zero) turn the thrust, and only
    the thrust's x force changes by T (cos 98.5 - cos 62); the same turn at V = 0 takes out
    F_I's. alpha = theta = 0. A 3 % change of C5 moves the gain by 1.4 % at 400 ft/s, of the
    cold stream's 200 ft/s point (1070 lbf over the static) by 2.1 % at 200 ft/s."""
    def turn(V):
        a, b = (_at(fdm, u_fps=V, theta_deg=0.0, nozzle_deg=n, stick_in=-1.4, rpm_pct=95.0) for n in (62.0, 98.5))
        return b["X"] - a["X"]
    dcos = math.cos(math.radians(98.5)) - math.cos(math.radians(62.0))
    _check(turn(V_fps) - turn(0.0), (_t95(V_fps) - _t95(0.0)) * dcos, f"thrust gain to {V_fps:g} ft/s, x force")


# --- The intake station -----------------------------------------------------------------------------

@pytest.mark.parametrize("theta_deg", [20.0, 40.0])
def test_jet_induced_intake_force_at_attitude_in_the_hover(fdm, theta_deg):
    """F_I (200 lbf, nozzles vertical) acts down the local vertical at the intake (Sec. III
    resolves it with theta_0); the thrusts are body-fixed. Pitching the hovering aircraft to
    theta changes X by -F_I sin(theta), Z by F_I (cos(theta) - 1) and M by -F_I (cos(theta) - 1)
    (h - x_I). A 3 % change of the intake station moves the moment by 1.5 %."""
    base, got = _at(fdm, **_hover()), _at(fdm, **_hover(theta_deg=theta_deg))
    th = math.radians(theta_deg)
    _check(got["X"] - base["X"], -F_I0 * math.sin(th), "X of F_I")
    _check(got["Z"] - base["Z"], F_I0 * (math.cos(th) - 1), "Z of F_I")
    _check(got["M"] - base["M"], -F_I0 * (math.cos(th) - 1) * L_I_FT, "M of F_I")


def test_intake_momentum_in_a_hover_yaw_rate(fdm):
    """Hovering with a yaw rate r, the intake (l_i ahead of the CG) moves sideways at r l_i, and
    its momentum drag -m_a r l_i (m_a = 370/g slug/s, line 1973) acts there: Y = -m_a l_i r and
    N = -m_a l_i^2 r. Nothing else yaws at V = 0 (the fin and the wing-body's rate terms are
    (rho V/2) terms). A 3 % change of the station moves Y by 1.5 %, N by 3.0 %."""
    r = 0.2
    got = _at(fdm, **_hover(r_rad_sec=r))
    m_a = WA_95 / G0
    _check(got["Y"], -m_a * L_I_FT * r, "side force of the intake momentum")
    _check(got["N"], -m_a * L_I_FT**2 * r, "yawing moment of the intake momentum")


# --- The fin ----------------------------------------------------------------------------------------

# The fin as the provenance gives it (estimates, Datcom chart readings) and Datcom 5.3.1.1 on it.
FIN = dict(S_e=26.0,        # provenance geometry/fin-exposed-area-ft2: estimate, ft^2
           b_e=60.0,        # geometry/fin-exposed-span-in: estimate, in
           taper=0.35,      # geometry/fin-exposed-taper-ratio: estimate
           sweep_c2=40.0,   # geometry/fin-half-chord-sweep-deg: estimate, deg
           depth=46.0,      # geometry/fuselage-depth-at-fin-in: 2 r_1, measured (FlightGear's GR.3), in
           k_body=1.63,     # aero/fin-aspect-ratio-body-factor: Fig. 5.3.1.1-22a
           k_tail=1.105,    # aero/fin-aspect-ratio-tailplane-factor: Fig. 5.3.1.1-22b
           K_H=0.917,       # aero/fin-tailplane-kh: Fig. 5.3.1.1-22c
           z_root=30.0,     # geometry/wing-root-height-in: estimate, in above the FDL
           ac_x=304.24, ac_z=33.72)  # fin a.c.: the panel's MAC quarter chord (provenance), in


def _fin_side_force_per_fps():
    """-dY_fin/dv, lbf per ft/s of sideslip velocity per unit rho V/2: k a_v (1 + d sigma/d beta)
    eta_v S_v (Datcom 5.3.1.1, eq. 5.3.1.1-a), on the panel carried to the body centreline."""
    f = FIN
    r1 = f["depth"] / 2.0
    c_re = 2.0 * f["S_e"] * 144.0 / (f["b_e"] * (1.0 + f["taper"]))
    c_r = c_re + c_re * (1.0 - f["taper"]) / f["b_e"] * r1
    b_v = f["b_e"] + r1
    S_v = (c_r + f["taper"] * c_re) / 2.0 * b_v / 144.0
    A_eff = f["k_body"] * (b_v / 12.0) ** 2 / S_v * (1.0 + f["K_H"] * (f["k_tail"] - 1.0))   # eq. 5.3.1.1-c
    t2 = math.tan(math.radians(f["sweep_c2"])) ** 2
    a_v = 2 * math.pi * A_eff / (2.0 + math.sqrt(A_eff**2 * (1.0 + t2) + 4.0))             # eq. 4.1.3.2-a
    k = min(1.0, max(0.75, 0.75 + (b_v / f["depth"] - 2.0) / 6.0))                           # Fig. 5.3.1.1-22d
    sweep_c4 = math.atan(TAN_LE - (1 - LAMBDA) / (A_W * (1 + LAMBDA)))
    sidewash = (0.724 + 3.06 * (S_v / S_W) / (1 + math.cos(sweep_c4))                       # eq. 5.3.1.1-b
                - 0.4 * f["z_root"] / D_BODY_IN + 0.009 * A_W)
    return k * a_v * sidewash * S_v


def test_fin_side_force_in_a_yaw_rate(fdm):
    """At 300 ft/s, alpha = 0, beta = 0, a yaw rate r: the fin sees the side velocity -r l_p
    (Datcom 7.4.2.1's sidewash, alpha = 0), the intake -r l_i; the wing-body's side force has
    no r term (C_Y_beta, C_Y_p with p_s = r sin(alpha) = 0). Y = k a_v (1 + d sigma/d beta)
    eta_v S_v (rho V/2) l_p r - m_a l_i r, m_a from App. C's air-flow law at this thrust. A 3 %
    change of the fin's area moves its force by 2.3 %, Y by 1.9 %."""
    V, r = 300.0, 0.1
    got = _at(fdm, u_fps=V, theta_deg=0.0, nozzle_deg=0.0, stick_in=-1.4, rpm_pct=95.0, r_rad_sec=r)
    l_p = (FIN["ac_x"] - X_CG_IN) / 12.0
    m_a = (WA_0 + (WA_95 - WA_0) * _t95(V) / T95) / G0
    want = _fin_side_force_per_fps() * 0.5 * got["rho"] * V * l_p * r - m_a * L_I_FT * r
    _check(got["Y"], want, "side force in a yaw rate (fin + intake)")


# --- The roll and yaw puffers -------------------------------------------------------------------------

@pytest.mark.parametrize("pedal", [0.5, -1.0])
def test_tail_yaw_puffer_force_in_the_hover(fdm, pedal):
    """The tail valve's force is the yaw moment (the provenance's 8000 ft lbf per unit pedal,
    positive pedal nose left) over its arm from the CG, blowing sideways at h_R1: in the hover
    Y = 8000 pedal / l_R1, N = -8000 pedal. A 3 % change of the valve's station moves Y by 3.5 %."""
    base, got = _at(fdm, **_hover()), _at(fdm, **_hover(rudder_norm=pedal))
    arm = (X_TAIL_PUFFER_IN - X_CG_IN) / 12.0
    _check(got["Y"] - base["Y"], YAW_MOMENT_MAX * pedal / arm, "side force of the yaw puffer")
    _check(got["N"] - base["N"], -YAW_MOMENT_MAX * pedal, "yawing moment of the yaw puffer")


def test_wing_tip_puffer_force_in_the_hover(fdm):
    """The wing-tip puffers are a couple, roll moment 5000 ft lbf per unit stick (the
    provenance): the roll moment is L_R and the net force nothing, wherever the tips are. Their
    station shows only in the force each tip makes, L_R over the tip-to-tip distance, the span
    b = sqrt(A S_w) (lines 1474, 1494): the force JSBSim applies at each tip, rcs/tip-puffer-
    force-lbf, is read (no total sees it). A 3 % change of the tips' y moves it by 2.9 %."""
    stick = 0.6
    base, got = _at(fdm, **_hover()), _at(fdm, **_hover(aileron_norm=stick))
    _check(got["L"] - base["L"], ROLL_MOMENT_MAX * stick, "roll moment of the tip puffers")
    assert got["Z"] - base["Z"] == pytest.approx(0.0, abs=1e-6)
    _check(fdm["rcs/tip-puffer-force-lbf"], ROLL_MOMENT_MAX * stick / (B_IN / 12.0), "force at each tip")


# --- The citations ------------------------------------------------------------------------------------


def test_thesis_quotes_are_on_their_lines():
    """Every thesis line this file cites holds the text quoted for it."""
    bad = quotes_off_their_lines(thesis_lines(), THESIS_QUOTES)
    assert not bad, bad


def test_the_estimates_are_what_the_provenance_says():
    """The derived numbers above are the provenance's (each to its printed digits), so that the
    tests' expected values and the page cannot part: S_T 43.83 ft^2, I_yy 23,640 slug ft^2,
    CG 61.75 in, tail a.c. 328.9 in, stations 33.12 and 83.12 in, C5 2.374 lbf/(ft/s), and the
    CG inside the thesis's range."""
    assert S_T == pytest.approx(43.83, abs=0.005)
    assert IYY == pytest.approx(23640.0, abs=5.0)
    assert X_CG_IN == pytest.approx(61.75, abs=0.005)
    assert X_TAIL_IN == pytest.approx(328.9, abs=0.05)
    assert (X_COLD_IN, X_HOT_IN) == pytest.approx((33.12, 83.12), abs=0.005)
    assert C5 == pytest.approx(2.374, abs=0.0005)
    assert CG_RANGE[0] < CG_MAC < CG_RANGE[1]
    assert ALPHA_MAX_50 > math.radians(8.0)  # the lift tests' 8 deg is in the linear range
