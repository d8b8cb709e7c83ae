"""``steady_transition.py``: the nonaccelerating transition trimmed in JSBSim, linearized, against the closed form.

Level flight at alpha 6 deg for V = 0, 10, 20 ... ft/s (GAM/AE/68-11, App. C):
the FDM is trimmed for engine speed, nozzle angle and stick at each speed until
the nozzles reach 0 deg, then linearized; the thesis's closed form is evaluated
at the same states. Writes timeseries.csv (one row per trim), derivatives.csv,
roots.csv, table1_comparison.md and figures to --out.
"""

from __future__ import annotations

import math
import time
from pathlib import Path

from . import OneLineParser, dataset_option, figures_option, model_root, path_arg, positive, root_label, root_option, run, writable_folder

PROG = "steady_transition.py"


def main(argv=None) -> int:
    """Run the command; returns the exit code.

    Parameters
    ----------
    argv : list of str, optional
        Arguments (default ``sys.argv[1:]``).
    """
    from ..fdm.transition_flights import DV_RANGE_FPS
    from ..model import declared

    dv_lo, dv_hi = DV_RANGE_FPS
    ap = OneLineParser(prog=PROG, description="Trim the P.1127's nonaccelerating transition (GAM/AE/68-11 "
                                              "App. C) in JSBSim, linearize each point, and compare with the "
                                              "thesis's closed form.")
    ap.add_argument("--out", type=path_arg("--out"), default=Path("out/steady_transition"),
                    help="output folder, created if needed (default out/steady_transition)")
    ap.add_argument("--dv", type=positive("--dv"), default=10.0,
                    help=f"speed step, ft/s (10), within {dv_lo:g}-{dv_hi:g}")
    ap.add_argument("--alpha", type=float, default=6.0,
                    help="angle of attack, deg (6); within the linear lift range with flaps 50")
    dataset_option(ap)
    figures_option(ap, "the figures into OUT/figures, embedded in report.html")
    root_option(ap)
    ap.add_argument("--quiet", action="store_true", help="no progress line")
    args = ap.parse_args(argv)
    args.root = model_root(ap, args.root, args.dataset)
    lo, hi = (math.degrees(declared(f"aero/alpha-{e}-flaps50-rad", args.root)) for e in ("min", "max"))
    if not lo <= args.alpha <= hi:
        ap.error(f"--alpha {args.alpha:g} deg is outside the linear lift range with flaps 50 ({lo:.2f} to {hi:.2f} deg)")
    if not dv_lo <= args.dv <= dv_hi:
        ap.error(f"--dv {args.dv:g} ft/s is outside {dv_lo:g} to {dv_hi:g} ft/s "
                 f"(the thesis steps 10 ft/s; a smaller step means more trims than the transition needs)")
    out = writable_folder(ap, "--out", args.out, keep=False)
    from . import staged
    stage = staged(out, PROG, vars(args))  # refused here, before the trims, if not this tool's

    import pandas as pd

    from ..fdm.transition_flights import TIMESERIES_UNITS
    from .progress import Progress
    from ..comparison import fly_steady
    from ..units import KTS_TO_FPS
    from ..model import load_fdm
    from ..report.export import (CONTROL_UNITS, HQ_UNITS, ROOT_UNITS, UNITS, control_table, derivative_table,
                                 hawker_siddeley_table, hq_table, root_table, table1_markdown, write_csv)

    t0 = time.perf_counter()
    progress = Progress(PROG, enabled=not args.quiet)
    tr = fly_steady(dV_fps=args.dv, alpha_deg=args.alpha, progress=progress, dataset=args.dataset, root=args.root)
    shown = out
    with stage as out:
        derivs = derivative_table(tr.points)
        roots = root_table(tr.points)
        units = dict(TIMESERIES_UNITS)
        units.update(t_s="s (empty: steady points)", trim_residual_max="largest |udot|, |wdot| "
                     "[ft/s^2] or |qdot| [rad/s^2] of the trim")
        write_csv(tr.timeseries, out / "timeseries.csv", units, f"P.1127 ({args.dataset} data set) nonaccelerating transition trimmed in JSBSim")
        write_csv(control_table(tr.points), out / "control_derivatives.csv", CONTROL_UNITS,
                  f"P.1127 ({args.dataset} data set) nonaccelerating transition: control derivatives")
        from ..handling.levels import transition_levels
        fdm = load_fdm(args.root, dataset=args.dataset)  # the SAS gains' and the aircraft's data
        hq = hq_table(transition_levels(tr, fdm))
        write_csv(hq, out / "handling_qualities.csv", HQ_UNITS,
                  f"P.1127 ({args.dataset} data set) nonaccelerating transition: MIL-F-8785C levels, open loop and "
                  "with the SAS")
        write_csv(derivs, out / "derivatives.csv", UNITS, f"P.1127 ({args.dataset} data set) nonaccelerating transition: derivatives")
        from ..model import aircraft_data
        from ..report.export import MODE_SHAPE_UNITS, NONDIMENSIONAL_UNITS, mode_shape_table, nondimensional_table
        write_csv(mode_shape_table(tr.points), out / "mode_shapes.csv", MODE_SHAPE_UNITS,
                  f"P.1127 ({args.dataset} data set) nonaccelerating transition: longitudinal mode shapes (theta = 1 rad)")
        write_csv(nondimensional_table(tr.points, aircraft_data(fdm)),
                  out / "derivatives_nondimensional.csv", NONDIMENSIONAL_UNITS,
                  f"P.1127 ({args.dataset} data set) nonaccelerating transition: the derivatives as coefficient derivatives")
        write_csv(root_table(tr.points, lateral=True), out / "roots.csv", ROOT_UNITS, f"P.1127 ({args.dataset} data set) nonaccelerating transition: roots about the CG")
        from ..report.lateral_tables import lateral_root_table, write_lateral
        write_lateral(tr.points, out, f"P.1127 ({args.dataset} data set) nonaccelerating transition")
        from ..report.linear_models import write_linear_models
        write_linear_models(tr.points, out, f"P.1127 ({args.dataset} data set) nonaccelerating transition")
        if args.figures:
            from ..report.lateral_figures import lateral_roots_figure
            lateral_roots_figure(lateral_root_table(tr.points), out / "figures" / "lateral_roots.png",
                                 f"P.1127 ({args.dataset} data set): lateral roots along the nonaccelerating transition (JSBSim)")
        # Table I is Hawker Siddeley's accelerating transition: beside this one's points at
        # the nearest speeds it compares two different flights (alpha 6 deg here).
        nearest = {float(v): min(tr.points, key=lambda p: abs(p.V_kts - v)) for v in pd.unique(
            hawker_siddeley_table().V_kts)}
        hs = hawker_siddeley_table()
        hs["point"] = [nearest[float(v)].point_id if abs(nearest[float(v)].V_kts - v) <= args.dv / KTS_TO_FPS else pd.NA
                       for v in hs.V_kts]
        table1_note = (f"Hawker Siddeley's Table I is of the accelerating transition; the points here are the "
                       f"nonaccelerating transition's nearest speeds (within one speed step), at alpha {args.alpha:g} deg.")
        (out / "table1_comparison.md").write_text(f"P.1127 ({args.dataset} data set). {table1_note}\n\n"
                                                  + table1_markdown(pd.concat([derivs, hs], ignore_index=True)) + "\n")
        if args.figures:
            progress("drawing figures")
            from ..report.plots import transition_figures
            transition_figures(tr.timeseries, pd.concat([derivs, hs], ignore_index=True), roots, out / "figures",
                               transition="nonaccelerating", dataset=args.dataset)
        ts = tr.timeseries
        js = roots[roots.source == "jsbsim"]
        unstable = js[js.re > 0]
        lines = [f"wing-borne at {ts.V_kts.iloc[-1]:.1f} kt (nozzles {ts.nozzle_deg.iloc[-1]:.1f} deg, "
                 f"{ts.rpm_pct.iloc[-1]:.1f} % RPM); {len(ts)} trims, largest residual {ts.trim_residual_max.max():.1e}"]
        if len(unstable):
            w = unstable.loc[unstable.t_double_s.idxmin()]
            lines.append(f"worst time to double amplitude {w.t_double_s:.2f} s at {w.V_kts:.0f} kt ({w['mode_name']})")
        progress("writing the report")
        from ..report.run_report import FIGURE_CAPTIONS, transition_report
        transition_report(out, f"P.1127 ({args.dataset} data set): the nonaccelerating transition trimmed in JSBSim",
                          {"tool": PROG, "data set": args.dataset, "speed step (ft/s)": args.dv,
                           "angle of attack (deg)": args.alpha, "closed form's form": "derived",
                           "figures": args.figures, "model root": root_label(args.root)},
                          [], "\n".join(lines), pd.concat([derivs, hs], ignore_index=True), roots, hq, table1_note,
                          figures=() if not args.figures else
                          tuple(f for f in FIGURE_CAPTIONS if f != "time_history.png"))  # no time: steady points
        progress.done()
        if root_label(args.root) != root_label(None):
            print(f"model: {root_label(args.root)}")
        print(f"data set: {args.dataset}")
        print("\n".join(lines))
    print(f"wrote {shown}/ (with report.html, report.md) in {time.perf_counter() - t0:.1f} s")
    return 0


def cli() -> int:
    """Console entry point."""
    return run(main, PROG)


if __name__ == "__main__":  # python -m pyanalysis.cli.NAME
    raise SystemExit(cli())
