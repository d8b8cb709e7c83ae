"""The lateral-directional section of docs/validation.md, formatted.

Writes the section from :func:`pyanalysis.comparison.lateral_checks.lateral_results` (the flown
and trimmed transitions, N_v term by term, the 200 kt pair's shape, the hover
disturbances): the model's derivatives and roots, whether it reproduces Fisher's low-speed
instability ("the P-1127 is laterally unstable at low speeds", Recommendations, Ref 8:4)
and where it does not, and what the published record says.
"""

from __future__ import annotations

import numpy as np

__all__ = ["lateral_section"]


def _roots_text(roots) -> str:
    parts = []
    for lam, name in roots:
        if lam.imag < 0:
            continue
        parts.append(f"{name.replace('_', ' ')} {lam.real:+.3f}" + (f" +- {lam.imag:.3f}j" if lam.imag > 0 else ""))
    return "; ".join(parts)


def _g(x) -> str:
    """A derivative as the table prints it: the central differences' noise (below 1e-12
    1/s, or 1e-6 of the column at 200 kt) as 0."""
    return f"{x:.3g}" if abs(x) > 1e-6 * 0.05 else "0"


def lateral_section(r: dict) -> str:
    """The markdown of the lateral-directional section.

    Parameters
    ----------
    r : dict
        :func:`pyanalysis.comparison.lateral_checks.lateral_results`.
    """
    dataset, runs, stable_from, cross, worst_low = r["dataset"], r["runs"], r["stable_from"], r["cross"], r["worst_low"]
    rows = [f"| {V:.0f} | {noz:.1f} | {_g(ld.Yv)} | {_g(ld.Lv)} | {_g(ld.Lp)} | {_g(ld.Nv)} | {_g(ld.Nr)} | "
            f"{_roots_text(roots)} |" for V, noz, ld, roots in r["table"]]
    terms = r["nv_terms"]
    nv = {1.0: terms["total"], 2.0: terms["fin_doubled"]}
    l_i, nv_intake, nv_fin, nv_body = terms["l_i_ft"], terms["intake"], terms["fin"], terms["body"]
    shape = ""
    if r["pair200"] is not None:
        lam, phi_beta, r_turn, dutch = r["pair200"]
        kind = ("a Dutch roll: sideslip and yaw against the weathercock stiffness, with the bank the "
                "anhedral and the fin's height add" if dutch else
                "a coupled roll-spiral oscillation, which a directionally unstable aircraft has in place of a "
                "Dutch roll")
        shape = (f"At 200 kt the oscillatory pair ({lam.real:+.3f} +- {lam.imag:.3f}j 1/s, period "
                 f"{2 * np.pi / lam.imag:.1f} s) has |phi/beta| = {phi_beta:.1f} and a yaw rate {r_turn:.1f} times "
                 f"the turn rate of its bank, (g/V) phi: {kind}. The table names the pair by that shape "
                 "(`pyanalysis.fdm.lateral_linearize.classify_lateral`): a Dutch roll where its sideslip's yaw rate, "
                 "omega |beta|, is at least its bank's turn rate, (g/V) |phi|, else a roll-spiral "
                 "oscillation.\n\n")

    return f"""
## Lateral-directional ({dataset} data set)

The thesis is longitudinal; its only lateral statement is Fisher's: "the P-1127 is
laterally unstable at low speeds" (Recommendations, thesis line 1269; Ref 8:4). The lateral model
(`aircraft/P1127/P1127-aerodynamics.xml`, docs/data-provenance.md "Lateral-directional
model") is Datcom on estimated fin and control geometry, with the intake momentum drag
along the free stream and the puffers on the pitch puffers' bleed law; JSBSim's side
force and moments equal the Datcom build-up written out again to 1e-13
(`tests/test_xml_lateral_datcom.py`). Along the accelerating transition flown in JSBSim
(body axes about the CG; Y per unit mass, L and N per I_x, I_z; roots of the (v, p, r,
phi) matrix, 1/s):

| V kt | nozzle deg | Yv | Lv | Lp | Nv | Nr | lateral roots |
|---|---|---|---|---|---|---|---|
{chr(10).join(rows)}

**Fisher's low-speed instability: {"reproduced, and at low speed only" if stable_from["accelerating"] != "no speed of the transition" else "reproduced, but not its speed dependence"}.** Below
30 kt every point has an unstable lateral root (worst {worst_low[0]:+.3f} 1/s, time to
double {np.log(2) / worst_low[0]:.1f} s, at {worst_low[1]:.0f} kt). In the hover the motion is a slow
oscillation of sideslip, yaw and bank: the intake momentum drag yaws the nose away
from the relative wind (N_v = -m_a l_i / I_z = {nv_intake:.4f} 1/(ft s), l_i = {l_i:.2f} ft from the CG
to the intake), and at the 6 deg attitude a body-axis yaw rate tilts the bank
(phidot = p + r tan theta), which turns the thrust into sideslip; nothing in the hover
damps roll (no roll damping without airspeed). Without the lateral hold a 20 kt
crosswind hover passes 20 deg of bank after {runs['free_t20']:.1f} s.
The model is laterally unstable at {len(r['unstable_kts'])} of the accelerating transition's
{r['n_points']} points, every one below {max(r['unstable_kts']):.0f} kt, and every root is stable from
{stable_from["accelerating"]}. The directional stiffness changes sign on the way: N_v, negative in the hover
(the intake's), is zero at {cross["accelerating"]} on the accelerating transition and at
{cross["nonaccelerating"]} on the nonaccelerating one (every root of the latter stable from
{stable_from["nonaccelerating"]}), and at 200 kt it is {nv[1.0]:+.4f} 1/(ft s). The fin is Datcom's panel, the
exposed fin carried to the body centreline with the body depth under it (Sec. 5.3.1.1; issue 17: the
first model applied the formula to the exposed panel and was weathercock-unstable at every speed, N_v
-0.0043 1/(ft s) at 200 kt); Digital Datcom on a deck written from the XML checks it (the next
section). Of the classical approximations at 200 kt (`tests/test_fdm_lateral_linearize.py`) the spiral
(-E/D of the Routh discriminant) and the two-degree-of-freedom Dutch roll (within 30 %) hold; the
roll subsidence as L_p and the Dutch roll with the roll residualized do not, and are strict xfails:
both assume the roll separated from the Dutch roll, and with Datcom's roll damping (7.1.2.2, issue
25) |L_p| is below the Dutch roll's frequency, so the two modes couple.

{shape}**What the published record says about the P.1127's directional stability** (qualitative
only: no C_n_beta, Dutch roll frequency or damping of the P.1127, Kestrel or first-generation
Harrier was found in any source searched, NASA TN D-6826, AGARD-R-577 and AFFDL-TR-70-88
included). Three independent statements place the weathercock instability at low speed:

- D. M. McGregor, NAE Ottawa, "A flight investigation of various stability augmentation
  systems for a jet-lift V/STOL aircraft (Hawker-Siddeley P1127) using an airborne
  simulator", Feb. 1968, DTIC AD0675766 (abstract): its "main emphasis was placed on
  overcoming the directional divergence due to the unstable weathercock stability that
  occurs at low airspeeds"; a lateral accelerometer through the yaw reaction controls made
  it acceptable. (A helicopter airborne simulator: it flew the low speeds only.)
- NASA, the 1/6-scale free-flight model of the P.1127 (a ducted fan, so with intake flow),
  NTRS 19980227431 (abstract): "In both the transition and normal forward flight conditions
  the lateral motions of the model were difficult to control at high angles of attack,
  apparently because of low directional stability at small angles of sideslip."
- J. Farley, "The Harrier Development Story", RAeS Munich lecture, May 2000
  (harrier.org.uk), as quoted on PPRuNe: the Harrier's yaw autostabiliser through the yaw
  reaction controls was developed for "mid transition where intake momentum drag makes the
  aircraft directionally unstable".

The model agrees where they speak: weathercock-unstable at low speed, through the intake
momentum drag, and held there by a yaw reaction control; weathercock-stable wing-borne, where none
reports a divergence. At 200 kt its N_v of {nv[1.0]:+.4f} 1/(ft s) is, term by term (each switched
off in turn): the fin {nv_fin:+.4f}, the body {nv_body:+.4f}, the intake momentum drag and the wing
{nv[1.0] - nv_fin - nv_body:+.4f} (the intake alone {nv_intake:+.4f}). Where N_v crosses zero follows from
the estimates (fin area, body depth under the fin, the body's K_N); it was not chosen from words such
as "low airspeeds" and "mid transition", which would set the answer, not estimate it. Doubling the fin
area would move N_v at 200 kt to {nv[2.0]:+.4f} 1/(ft s).

**The lateral hold** (wings level and heading, `systems/P1127-lateral-hold.xml`) flies
what the open-loop aircraft does not: a 30 s hover from a 5 deg bank is back within
0.5 deg in {runs['settle_0.5']:.1f} s and 0.25 deg in {runs['settle_0.25']:.1f} s; a 20 kt
crosswind hover holds the bank within {runs['xwind_phi']:.1f} deg and the heading within
{runs['xwind_psi']:.1f} deg (the aircraft drifts downwind with the attitude held), and its
height moves by {runs['xwind_climb']:+.0f} ft in 30 s (the attitude hold holds attitude, not
height). Appendix A's lift, drag and tail lift take the dynamic pressure of the flow in
the plane of symmetry (JSBSim's aero/qbarUW-psf, equal to qbar at beta = 0: the
cross-flow principle), and the Pegasus thrust and air-flow laws the speed in that plane
(the intakes face forward and recover the ram of the flight direction), so a side wind
adds neither lift nor ram thrust; it acts through the side force, the fin and the intake
momentum drag (with both read at the full airspeed the hover would climb about 250 ft
in those 30 s).
The accelerating-transition script engages the hold; it flies out
lateral stick and pedal pulses (`tests/test_xml_lateral_hold.py`), and in symmetric flight
it leaves the longitudinal results as they were (to 1e-6, a regression bound).
"""
