"""``accel_transition.py``: the accelerating transition flown in JSBSim, linearized, against the thesis.

Flies scripts/accel_transition.xml (hover at 500 ft, 95 % RPM, attitude hold
6 deg, nozzles retracting at 3.5 deg/s), linearizes the FDM at every 10 kt and
at each Table I speed it reaches, evaluates the thesis's closed form at the same
states, and writes timeseries.csv, derivatives.csv, control_derivatives.csv,
handling_qualities.csv, roots.csv, table1_comparison.md and figures to --out.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from . import OneLineParser, dataset_option, figures_option, model_root, path_arg, positive, root_label, root_option, run, writable_folder

PROG = "accel_transition.py"

FGLIN_EVERY_KTS = 20.0
"""The FGLinearization cross-check every 20 kt above 30 kt and at the Table I speeds (15
points on the default transition): at every 10 kt it is most of the job's time (87 ms a point)."""


def summary(tr, derivs, roots) -> str:
    """The printed summary: end of the transition, maximum alpha, the FGLinearization
    cross-check, the worst instability and where the roots turn stable.

    Parameters
    ----------
    tr : pyanalysis.fdm.transition_flights.Transition
    derivs, roots : pandas.DataFrame
        derivatives.csv and roots.csv.
    """
    import numpy as np

    ts = tr.timeseries
    end = ts.iloc[-1]
    flying = ts[ts.t_s > 0]
    amax = flying.loc[flying.alpha_deg.idxmax()]
    js = roots[roots.source == "jsbsim"]
    unstable = js[js.re > 0]
    lines = [f"end of transition (nozzles at 0 deg): t = {end.t_s:.1f} s, V = {end.V_kts:.1f} kt, "
             f"alpha = {end.alpha_deg:.2f} deg, climb angle = {end.gamma_deg:.2f} deg",
             f"maximum alpha {amax.alpha_deg:.2f} deg at {amax.V_kts:.0f} kt (t = {amax.t_s:.1f} s)"]
    fg = roots[roots.source == "fglinearization"]
    if len(fg):
        from itertools import permutations

        from ..fdm.lateral_linearize import NEUTRAL_PER_SEC

        def lam(r, point):
            rows = r[(r.point == point) & (r.plane == "longitudinal")] if "plane" in r else r[r.point == point]
            return (rows.re + 1j * rows.im).to_numpy()

        V = js.groupby("point").V_kts.first()
        per_point, flips, n = [], 0, 0
        for point in sorted(set(fg.point)):
            x, y = lam(js, point), lam(fg, point)
            if len(x) != len(y) or not len(x):
                continue
            # every root against its partner, the pairing of least total distance (four roots:
            # 24 orders; scipy's assignment solver would cost its 0.4 s import to the main job)
            y = y[list(min(permutations(range(len(y))), key=lambda o: np.abs(x - y[list(o)]).sum()))]
            per_point.append((float(np.max(np.abs(x - y) / np.abs(x).max())), V[point]))
            # differ in stability: one unstable, the other stable, each beyond the neutral band
            # (1e-3 1/s: a time to double or half of over 690 s)
            flips += int(np.sum((x.real * y.real < 0) & (np.abs(x.real) > NEUTRAL_PER_SEC)
                                & (np.abs(y.real) > NEUTRAL_PER_SEC)))
            n += len(x)
        if per_point:
            err = np.array([e for e, _ in per_point])
            lines.append(f"FGLinearization cross-check above 30 kt ({len(per_point)} points): every root within "
                         f"{np.median(err):.1%} (median point), {err.max():.1%} (worst, "
                         f"{per_point[int(err.argmax())][1]:.0f} kt) of the fastest root's magnitude; {flips} of {n} "
                         f"differ in stability (beyond {NEUTRAL_PER_SEC:g} 1/s either side of neutral)")
            lines.append("  what differs: the thesis's equations of motion leave out X_q and the turn of F_I with the "
                         "attitude (it acts down the local vertical), and one entry of FGLinearization's is stale "
                         "(d(alpha_dot)/dVt; pyanalysis.fdm.fglinearization): the last two largest where the jets "
                         "carry the most weight")
    if len(unstable):
        worst = unstable.loc[unstable.t_double_s.idxmin()]
        lines.append(f"worst time to double amplitude {worst.t_double_s:.2f} s at {worst.V_kts:.0f} kt "
                     f"({worst['mode_name']}; the airframe's roots, stick fixed)")
        speeds = np.sort(js.V_kts.unique())
        bad = np.sort(unstable.V_kts.unique())
        stable_from = speeds[speeds > bad.max()]
        lines.append(f"every root stable from {stable_from.min():.0f} kt" if len(stable_from)
                     else "an unstable root remains at the end of the transition")
    else:
        lines.append("every root stable at every linearization point")
    return "\n".join(lines)


def parser() -> OneLineParser:
    """The command's argument parser (its limits read from the model's XML)."""
    from ..fdm.transition_flights import minimum_rate_dps
    from ..model import nozzle_range_deg

    lo, hi = nozzle_range_deg()
    ap = OneLineParser(prog=PROG, description="Fly the P.1127's accelerating transition (GAM/AE/68-11 App. B) in "
                                              "JSBSim, linearize it, and compare with the thesis's closed form "
                                              "and Hawker Siddeley's Table I.")
    ap.add_argument("--out", type=path_arg("--out"), default=Path("out/accel_transition"),
                    help="output folder, created if needed (default out/accel_transition)")
    ap.add_argument("--rate", type=positive("--rate"), default=3.5,
                    help="nozzle retraction rate, deg/s (3.5); at most 90 (the nozzle drive), at least the start angle over the "
                         f"script's end time ({minimum_rate_dps():.2f} deg/s from the hover angle); a slow "
                         "transition the attitude hold cannot fly stops with one line (exit 1)")
    ap.add_argument("--nozzle0", type=float, default=None,
                    help=f"start nozzle angle, deg, within the actuator's travel ({lo:g}-{hi:g}; "
                         "default: the hover angle, thrust vertical)")
    dataset_option(ap)
    ap.add_argument("--pitch-control", choices=["hold", "sas"], default="hold",
                    help="who holds the attitude: the attitude hold, the thesis's pilot (default), or the pitch "
                         "SAS with its attitude command (systems/P1127-sas.xml, docs/handling-qualities.md)")
    ap.add_argument("--cross-check", action=argparse.BooleanOptionalAction, default=False,
                    help="also take JSBSim's own FGLinearization above 30 kt, every 20 kt and at the Table I "
                         "speeds (the fglinearization rows of roots.csv): off by default, it is several times "
                         "the cost of the rest of the run")
    figures_option(ap, "the figures into OUT/figures, embedded in report.html")
    root_option(ap)
    ap.add_argument("--quiet", action="store_true", help="no progress line")
    return ap


def main(argv=None) -> int:
    """Run the command; returns the exit code.

    Parameters
    ----------
    argv : list of str, optional
        Arguments (default ``sys.argv[1:]``).
    """
    from ..fdm.transition_flights import TransitionInputError, check_transition

    ap = parser()
    args = ap.parse_args(argv)
    args.root = model_root(ap, args.root, args.dataset)
    try:
        check_transition(args.rate, args.nozzle0, root=args.root)
    except TransitionInputError as e:
        ap.error(f"{ {'rate_dps': '--rate', 'nozzle0_deg': '--nozzle0'}[e.argument]} {e}")
    out = writable_folder(ap, "--out", args.out, keep=False)
    from . import staged
    stage = staged(out, PROG, vars(args))  # refused here, before the flight, if not this tool's

    from ..comparison import fly_accelerating
    from . import forked
    from .progress import Progress

    t0 = time.perf_counter()
    progress = Progress(PROG, enabled=not args.quiet)
    flight = dict(rate_dps=args.rate, nozzle0_deg=args.nozzle0, progress=progress, dataset=args.dataset,
                  pitch_control=args.pitch_control, root=args.root)
    if args.cross_check:
        # JSBSim's own linearizer runs in the background while the tables and figures
        # are made; its roots join roots.csv.
        tr = fly_accelerating(fglin_above_kts=30.0, fglin_background=True, fglin_every_kts=FGLIN_EVERY_KTS, **flight)
        from ..model import load_fdm
        fdm = load_fdm(args.root, dataset=args.dataset)  # the SAS gains', the envelope check's, the aircraft's data
    else:
        # The flight in a forked process while this one imports pandas and the tables'
        # modules: the two are the run's critical path (pyanalysis.cli.forked).
        wait = forked.start(fly_accelerating, fglin_above_kts=None, **flight)
        import pandas  # noqa: F401
        from ..fdm.envelope import envelope_warnings  # noqa: F401
        from ..handling import levels  # noqa: F401
        from ..report import export, lateral_tables, run_report  # noqa: F401
        from ..model import load_fdm
        fdm = load_fdm(args.root, dataset=args.dataset)  # the SAS gains' and the envelope check's, while waiting
        if args.figures:  # matplotlib's import, about as long as the flight, inherited by the forked writer
            from ..report import lateral_figures, plots  # noqa: F401
        tr = wait()
    import gc
    collecting = gc.isenabled()
    if not args.figures:  # the tables make short-lived objects, no cycles worth a collection's 0.05 s
        gc.disable()     # (matplotlib's figures do make cycles: collected as usual)
    try:
        with stage as work:
            return _write(args, work, tr, progress, t0, fdm, shown=out)
    finally:
        if collecting:
            gc.enable()


def _write_flight(args, out, tr, ds: str, aircraft) -> None:
    """The outputs that need the flight and its points only, not the derivative, root and
    handling tables: timeseries.csv, control_derivatives.csv, derivatives_nondimensional.csv,
    mode_shapes.csv, the lateral tables and, with ``--figures``, the time history and the
    lateral roots. :func:`_write` runs this in a second process beside its own tables, and
    hands it the flown aircraft's data (``aircraft``, :func:`pyanalysis.model.aircraft_data`)."""
    from ..fdm.transition_flights import TIMESERIES_UNITS
    from ..report.export import (CONTROL_UNITS, MODE_SHAPE_UNITS, NONDIMENSIONAL_UNITS, control_table,
                                 mode_shape_table, nondimensional_table, write_csv)
    from ..report.lateral_tables import lateral_root_table, write_lateral

    write_csv(tr.timeseries, out / "timeseries.csv", TIMESERIES_UNITS, f"{ds} accelerating transition in JSBSim")
    write_csv(control_table(tr.points), out / "control_derivatives.csv", CONTROL_UNITS,
              f"{ds} accelerating transition: control derivatives")
    write_csv(nondimensional_table(tr.points, aircraft),
              out / "derivatives_nondimensional.csv", NONDIMENSIONAL_UNITS,
              f"{ds} accelerating transition: the derivatives as coefficient derivatives")
    write_csv(mode_shape_table(tr.points), out / "mode_shapes.csv", MODE_SHAPE_UNITS,
              f"{ds} accelerating transition: longitudinal mode shapes (theta = 1 rad)")
    write_lateral(tr.points, out, f"{ds} accelerating transition")
    from ..report.linear_models import write_linear_models
    write_linear_models(tr.points, out, f"{ds} accelerating transition")
    if args.figures:  # the figures that need no derivative table: about half the drawing
        from ..report.lateral_figures import lateral_roots_figure
        from ..report.plots import performance_figures, time_history_figure
        lateral_roots_figure(lateral_root_table(tr.points), out / "figures" / "lateral_roots.png",
                             f"{ds}: lateral roots along the accelerating transition (JSBSim)")
        time_history_figure(tr.timeseries, out / "figures" / "time_history.png", TIMESERIES_UNITS,
                            f"{ds}: the accelerating transition flown in JSBSim ({args.rate:g} deg/s, "
                            f"{args.pitch_control}), against time")
        performance_figures(tr.timeseries, out / "figures", transition="accelerating", dataset=args.dataset)


def _write(args, out, tr, progress, t0, fdm, shown=None) -> int:
    """The outputs of a flown transition (:func:`main`'s second half): the flight's own
    tables in a forked process (:func:`_write_flight`), the derivative, root and handling
    tables, the figures from them and the report here (:func:`_write_rest`). If this process
    fails or is interrupted the forked writer is stopped, so that nothing of the run is written
    after its partial folder is removed (:class:`pyanalysis.cli.staged`)."""
    from . import forked
    from ..model import aircraft_data

    ds = f"P.1127 ({args.dataset} data set)"
    flight_tables = forked.start(_write_flight, args=args, out=out, tr=tr, ds=ds, aircraft=aircraft_data(fdm))
    try:
        return _write_rest(args, out, tr, progress, t0, fdm, shown, ds, flight_tables)
    except BaseException:
        flight_tables.cancel()  # no file of this run's written after its folder is removed
        raise


def _write_rest(args, out, tr, progress, t0, fdm, shown, ds, flight_tables) -> int:
    """:func:`_write`'s tables, figures and report, beside the forked ``flight_tables``."""
    import pandas as pd

    from ..report.export import (HQ_UNITS, HS_NOTE, ROOT_UNITS, UNITS, derivative_table, hawker_siddeley_table,
                                 hq_table, root_table, table1_markdown, write_csv)
    derivs = pd.concat([derivative_table(tr.points), hawker_siddeley_table(tr.points)], ignore_index=True)
    from ..handling.levels import transition_levels
    hq = hq_table(transition_levels(tr, fdm))
    write_csv(hq, out / "handling_qualities.csv", HQ_UNITS,
              f"{ds} accelerating transition ({args.pitch_control}): MIL-F-8785C levels, open loop and with the SAS")
    write_csv(derivs, out / "derivatives.csv", UNITS, f"{ds} accelerating transition: derivatives",
              notes=(HS_NOTE,))
    (out / "table1_comparison.md").write_text(f"{ds}, JSBSim flown, beside Hawker Siddeley's Table I.\n\n"
                                              + table1_markdown(derivs) + "\n")
    if args.figures:
        progress("drawing figures")
        from ..report.plots import derivative_figures, stalled_spans_kts
        derivative_figures(derivs, out / "figures", transition="accelerating",
                           stalled_kts=stalled_spans_kts(tr.timeseries), dataset=args.dataset)
    if tr.cross_check is not None:
        progress("FGLinearization cross-check")
        tr.cross_check.attach(tr.points)
    roots = root_table(tr.points)
    write_csv(root_table(tr.points, lateral=True), out / "roots.csv", ROOT_UNITS, f"{ds} accelerating transition: roots about the CG")
    if args.figures:
        from ..report.plots import root_figures
        root_figures(roots, out / "figures", transition="accelerating", dataset=args.dataset)  # with the cross-check's
    from ..fdm.envelope import envelope_warnings
    from ..report.run_report import FIGURE_CAPTIONS, transition_report
    warnings = envelope_warnings(tr, fdm)
    text = summary(tr, derivs, roots)
    flight_tables()  # its figures are in the report
    progress("writing the report")
    transition_report(out, f"{ds}: the accelerating transition flown in JSBSim",
                      {"tool": PROG, "data set": args.dataset, "nozzle rate (deg/s)": args.rate,
                       "start nozzle angle (deg)": "the hover trim's" if args.nozzle0 is None else args.nozzle0, "pitch control": args.pitch_control,
                       "closed form's form": "derived", "FGLinearization cross-check": args.cross_check,
                       "figures": args.figures, "model root": root_label(args.root)},
                      warnings, text, derivs, roots, hq, figures=tuple(FIGURE_CAPTIONS) if args.figures else ())
    progress.done()
    for warning in warnings:
        print(f"{PROG}: warning: {warning}", file=sys.stderr)
    if root_label(args.root) != root_label(None):
        print(f"model: {root_label(args.root)}")
    print(f"data set: {args.dataset}; pitch control: {args.pitch_control}")
    print(text)
    print(f"wrote {shown or out}/ (timeseries.csv, derivatives.csv, control_derivatives.csv, handling_qualities.csv, roots.csv, "
          f"derivatives_nondimensional.csv, mode_shapes.csv, lateral_derivatives.csv, lateral_roots.csv, linear_models.npz/.mat/.csv, table1_comparison.md, report.html, "
          f"report.md"
          f"{', figures/' if args.figures else ''}) in {time.perf_counter() - t0:.1f} s")
    return 0


def cli() -> int:
    """Console entry point."""
    return run(main, PROG)


if __name__ == "__main__":  # python -m pyanalysis.cli.NAME
    raise SystemExit(cli())
