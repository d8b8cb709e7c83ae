"""Handling qualities: the comparison of the flown transitions (as
:mod:`pyanalysis.handling.activity` measured them), docs/handling-qualities.md and the
README's block (the figure of the modes against the level boundaries:
:mod:`pyanalysis.report.handling_figures`). Formats only: nothing here flies.
"""

from __future__ import annotations


import pandas as pd

from ..handling.criteria import CLAUSES, LATERAL_CLAUSES, SCOPE_NOTE
from ..handling.levels import INTEGRATOR_CRITERION
from ..handling.sas import ATTITUDE_STIFFNESS, MARGINS

__all__ = ["level_summary", "level_text", "page",
           "readme_block",
           "README_MARKERS"]

README_MARKERS = ("<!-- handling-qualities:begin -->", "<!-- handling-qualities:end -->")
"""The README block :func:`readme_block` fills."""

def level_summary(table: pd.DataFrame, source: str = "jsbsim") -> pd.DataFrame:
    """The worst level of each clause over each transition, open loop and with the SAS, and
    the speeds where the SAS leaves a clause above Level 1.

    Parameters
    ----------
    table : pandas.DataFrame
        handling_qualities.csv rows.
    source : str
    """
    t = table[(table.source == source) & table["level"].notna()]
    rows = []
    for (name, criterion), g in t.groupby(["transition", "criterion"], sort=False):
        op, sas = g[~g.sas], g[g.sas]
        worse = sas[sas["level"] > 1].V_kts
        rows.append({"transition": name, "criterion": criterion,
                     "open loop": int(op["level"].max()) if len(op) else None,
                     "with SAS": int(sas["level"].max()),
                     "open loop Level 1 at": f"{int((op['level'] == 1).sum())} of {len(op)} points" if len(op) else "-",
                     "with SAS above Level 1 at": ", ".join(f"{v:.1f}" for v in worse) + " kt" if len(worse) else "-"})
    return pd.DataFrame(rows)


def _above_level_1(table: pd.DataFrame, sas_only: bool) -> str:
    """The accelerating transition's speeds [kt] where the SAS leaves 3.2.1.1 above Level 1:
    the SAS's four-state loop (``sas_only``) or the flown loop with the integrator."""
    t = table[(table.transition == "accelerating") & (table.source == "jsbsim") & table.sas & (table["level"] > 1)]
    flown = t.criterion == INTEGRATOR_CRITERION
    rows = t[~flown & t.criterion.str.contains("3.2.1.1")] if sas_only else t[flown]
    speeds = sorted(set(round(v, 1) for v in rows.V_kts))
    return ", ".join(f"{v:g}" for v in speeds) if speeds else "no point"


def level_text(n) -> str:
    """A level in words for the tables: ``1``-``3``, ``worse than 3`` (4), ``-`` (none).

    Parameters
    ----------
    n : int, float or None
        The level (NaN or None when not judged).
    """
    return "-" if n is None or n != n else "worse than 3" if n == 4 else str(int(n))


def readme_block(table: pd.DataFrame, flights: dict, figure: str = "docs/figures/handling_qualities.png") -> str:
    """The README's handling-qualities block: the open-loop and SAS levels and the flights.

    Parameters
    ----------
    table : pandas.DataFrame
        handling_qualities.csv rows of both transitions.
    flights : dict
        ``hold`` and ``sas`` -> :func:`pyanalysis.handling.activity.flight_metrics` of the accelerating transition;
        ``other_rates``: nozzle rate [deg/s] -> {``hold``, ``sas``} -> :func:`pyanalysis.handling.activity.flight_metrics`.
    figure : str
        The figure's path relative to the README.
    """
    s = level_summary(table)
    lines = ["| transition | clause | open loop | with SAS | SAS above Level 1 at |", "|---|---|---|---|---|"]
    for r in s.itertuples(index=False):
        lines.append(f"| {r.transition} | {r.criterion} | {level_text(r[2])} | {level_text(r[3])} | {r[5]} |")
    h, a = flights["hold"], flights["sas"]
    lines += ["", "Worst level over each transition's points (JSBSim's derivatives). n/alpha and CAP are judged "
              "only at V_con, the end of each transition (its last point, the nozzles at 0 deg). The "
              "accelerating transition flown in JSBSim:", "",
              "| pitch control | attitude error (deg) | RMS stick rate (in/s) | control activity (in/s) |",
              "|---|---|---|---|",
              f"| attitude hold (the thesis's pilot) | {h['theta_err_min_deg']:+.2f} / {h['theta_err_max_deg']:+.2f} "
              f"| {h['stick_rate_rms_in_s']:.3f} | {h['control_activity_rms_in_s']:.3f} |",
              f"| SAS and attitude command | {a['theta_err_min_deg']:+.2f} / {a['theta_err_max_deg']:+.2f} "
              f"| {a['stick_rate_rms_in_s']:.3f} | {a['control_activity_rms_in_s']:.3f} |", "",
              "The RMS stick rate is mostly the trim's drift through the transition, which both must follow; "
              "the control activity is the stick rate less its 2 s moving mean, what each controller adds.",
              "", "At other nozzle rates (off the trajectory the SAS was designed on), attitude error (deg):", "",
              "| nozzle rate (deg/s) | attitude hold | SAS and attitude command |", "|---|---|---|",
              *[f"| {rate:g} | {m['hold']['theta_err_min_deg']:+.2f} / {m['hold']['theta_err_max_deg']:+.2f} | "
                f"{m['sas']['theta_err_min_deg']:+.2f} / {m['sas']['theta_err_max_deg']:+.2f} |"
                for rate, m in sorted(flights.get("other_rates", {}).items())],
              "", f"![Handling qualities along the transitions]({figure})"]
    return "\n".join(lines)


def augmentation_section(roots: dict, bandwidths: list, levels: dict | None = None) -> str:
    """The section on the whole augmentation a pilot flies with (issue 26).

    Parameters
    ----------
    roots : dict
        Transition name -> :func:`pyanalysis.handling.augmentation.augmented_roots`.
    bandwidths : list of pyanalysis.handling.augmentation.Bandwidth
        The hover's, each axis.
    levels : dict, optional
        Transition name -> (V_con [kt], :func:`pyanalysis.handling.augmentation.lateral_levels_augmented`
        rows there).
    """
    lines = ["## The augmentation a pilot flies with", "",
             "In FlightGear (and any JSBSim front end) the pilot flies with the pitch SAS and attitude command, "
             "the roll and yaw SAS (`systems/P1127-lateral-sas.xml`, `pyanalysis.handling.lateral_sas`: bank and "
             "yaw-rate command, heading hold to 100 kt, lateral acceleration to the yaw controls) and the "
             "vertical-speed command (`systems/P1127-vertical-sas.xml`) all engaged. The loops closed together on "
             "JSBSim's linear models (`pyanalysis.handling.augmentation`: longitudinal states u, w, q, theta, the "
             "attitude integral and the height error; lateral v, p, r, phi, heading and the two integrals, the "
             "heading left out where its hold is off), the largest real part of any root along each transition "
             "(1/s):", "",
             "| transition | points | longitudinal, worst | at (kt) | lateral, worst | at (kt) |", "|---|---|---|---|---|---|"]
    for name, rows in roots.items():
        lo = max(rows, key=lambda r: r["longitudinal"].real.max())
        la = max(rows, key=lambda r: r["lateral"].real.max())
        lines.append(f"| {name} | {len(rows)} | {lo['longitudinal'].real.max():+.4f} | {lo['V_kts']:.0f} | "
                     f"{la['lateral'].real.max():+.4f} | {la['V_kts']:.0f} |")
    if levels:
        lines += ["", "MIL-F-8785C's lateral-directional clauses at V_con with the roll and yaw SAS (the roll attitude "
                  "loop couples roll and spiral into one oscillation, judged by 3.3.1.4; the roll-mode and spiral "
                  "clauses then give no level):", "",
                  "| transition | V_con (kt) | clause | value | level |", "|---|---|---|---|---|"]
        for name, (V_con, rows) in levels.items():
            for r in rows:
                lines.append(f"| {name} | {V_con:.0f} | {r['criterion']} | {r['value']:.3g} | "
                             f"{'-' if r['level'] is None else r['level']} |")
    lines += ["", "The hover's attitude bandwidth and phase delay (ADS-33's definitions: the phase bandwidth at "
              "-135 deg, the gain bandwidth 6 dB above the gain at -180 deg, the phase delay from the phase at "
              "twice the -180 deg frequency), each attitude's answer to the pilot's normalized input with one "
              "frame of JSBSim's 120 Hz, computed with python-control. No level: no V/STOL criterion is readable "
              "here.", "",
              "| axis | phase bandwidth (rad/s) | gain bandwidth (rad/s) | bandwidth (rad/s) | phase delay (s) |",
              "|---|---|---|---|---|"]
    for b in bandwidths:
        lines.append(f"| {b.axis} | {b.phase_rad_s:.2f} | {b.gain_rad_s:.2f} | {b.bandwidth_rad_s:.2f} | "
                     f"{b.phase_delay_s:.4f} |")
    return "\n".join(lines) + "\n"


def page(table: pd.DataFrame, flights: dict, schedule, held: dict,
         figure: str = "figures/handling_qualities.png", augmentation: str = "") -> str:
    """docs/handling-qualities.md.

    Parameters
    ----------
    table : pandas.DataFrame
        handling_qualities.csv rows of both transitions.
    flights : dict
        ``hold`` and ``sas`` -> :func:`pyanalysis.handling.activity.flight_metrics`.
    schedule : pyanalysis.handling.sas.GainSchedule
        The gains in systems/P1127-sas.xml (as designed).
    held : dict
        :func:`pyanalysis.handling.sas.attitude_held_growth` of the SAS-flown accelerating transition.
    figure : str
        The figure's path relative to the page.
    augmentation : str
        :func:`augmentation_section`'s text, appended.
    """
    out = ["# Handling qualities of the P.1127 in transition, open loop and with a pitch SAS", "",
           "Generated by `python scripts/handling_qualities.py --page`; do not edit by hand.", "",
           "## The criteria", "", "The P.1127 is Class IV; the transition is a terminal flight phase, Category C. "
           "Every clause implemented, with its limits (Level 1, 2, 3):", "",
           "| clause | quantity | Level 1 | Level 2 | Level 3 | the clause |", "|---|---|---|---|---|---|"]
    for c in CLAUSES + LATERAL_CLAUSES:
        lim = [f"{'' if lo is None else f'>= {lo:g}'}{', ' if lo is not None and hi is not None else ''}"
               f"{'' if hi is None else f'<= {hi:g}'}" or "-" for lo, hi in c.limits]
        lim = [x.replace(">= inf", "no divergence") for x in lim]
        out.append(f"| {c.paragraph} | {c.quantity} | {lim[0]} | {lim[1]} | {lim[2]} | {c.quote} |")
    out += ["", f"**Scope.** {SCOPE_NOTE}", "",
            "**Modes.** The four roots are paired by speed into an equivalent short period and phugoid "
            "(`pyanalysis.handling.criteria.equivalent_modes`); a pair of real roots of one sign has an "
            "equivalent damping ratio of 1 or more, one of opposite signs has none (an aperiodic divergence).", "",
            "## Levels, open loop and with the SAS", "", readme_block(table, flights, figure), "",
            "## Where the SAS leaves Level 1, and why", "",
            "Off the hover the accelerating transition climbs steeply (alpha in the table below); there a slow "
            f"speed mode diverges (3.2.1.1, Level 3): with the SAS's rate and attitude feedback alone, within the "
            f"attitude hold's gains, at {_above_level_1(table, sas_only=True)} kt; with the attitude command's "
            f"integrator too (the loop flown), at {_above_level_1(table, sas_only=False)} kt. These are frozen "
            "points of the transition's first seconds. Holding the attitude harder does not remove the divergence "
            "where the limit below stays positive: "
            "with the attitude held rigidly by the stick, the limit of infinite gains (the stick that keeps "
            "q_dot = 0 at theta = q = 0, whose own force, puffer thrust and tail lift, acts on u and w), the "
            "speed modes' largest real part is, by speed (1/s):", "",
            "| V (kt) | " + " | ".join(f"{v:g}" for v in held) + " |",
            "|---" * (len(held) + 1) + "|",
            "| alpha (deg) | " + " | ".join(f"{a:.0f}" for a, _ in held.values()) + " |",
            "| largest real part | " + " | ".join(f"{x:+.5f}" for _, x in held.values()) + " |", "",
            "A pitch SAS cannot remove a divergence that survives holding the attitude: that needs speed "
            "feedback, to the nozzles or the throttle.", "",
            "The criteria were read from MIL-F-8785C itself (5 Nov 1980; the EverySpec scan, as committed in "
            "github.com/TLmaK0/avl-editor, docs/MIL-F-8785C.pdf); Figure 3's floors were read off the drawing "
            "(about 3 %).", "",
            "## The SAS and attitude command", "",
            "`systems/P1127-sas.xml`, written by `python scripts/design_sas.py` (`pyanalysis.handling.sas`): "
            "stick = K_q q + K_theta (theta - theta_cmd) + the trim map + K_i times the integral of "
            "(theta - theta_cmd), through the pilot's gearing (Figs. 10 and 11). The trim map is the stick that "
            "zeroes JSBSim's pitching moment at the attitude and the design transition's angle of attack, 95 % "
            "RPM, flaps 50, against "
            "airspeed (0-260 kt) and nozzle angle (0-90 deg); scheduled with airspeed, its slope is a speed "
            "feedback to the stick, which the design and the levels include (none credited below 1 kt, where "
            "the airspeed is a cone). At each design point (the accelerating transition every 5 kt and at the "
            "Table I speeds) the gains are the smallest, relative to the attitude hold's and at most the hold's "
            f"(no more stick authority), with an attitude stiffness |M_stick| K_theta of at least "
            f"{ATTITUDE_STIFFNESS:g} rad/s^2 per rad, that meet the design margins at the point and at its "
            f"neighbours: zeta_sp {MARGINS['zeta_sp'][0]:g}-{MARGINS['zeta_sp'][1]:g}, omega_nsp at least "
            f"{MARGINS['omega_nsp_rad_s']:g} rad/s, zeta_p at least {MARGINS['zeta_p']:g}, every root's real part "
            f"at most {MARGINS['max_real_1_s']:g} 1/s; where none do, of the gains that meet the short period's "
            "margins, those that leave the slowest divergence. K_i puts the integrator's zero a factor 4 below the "
            "closed-loop short period. The design is on the independent data set; the reconstructed aircraft "
            "(docs/reconstruction.md) carries the same file, not redesigned.", "",
            "| V (kt) | K_q (in per rad/s) | K_theta (in per rad) | K_i (in per rad s) | margins |",
            "|---|---|---|---|---|"]
    for row in zip(schedule.V_kts, schedule.Kq_in_per_rad_sec, schedule.Ktheta_in_per_rad,
                   schedule.Ki_in_per_rad_sec, schedule.met or [""] * len(schedule.V_kts)):
        out.append("| " + " | ".join(f"{x:.3g}" if isinstance(x, float) else str(x) for x in row) + " |")
    out.append("")
    if augmentation:
        out += [augmentation]
    return "\n".join(out)
