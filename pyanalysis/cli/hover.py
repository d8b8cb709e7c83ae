"""``hover.py``: trim the P.1127 in the hover at 500 ft in JSBSim, then fly with the attitude hold."""

from __future__ import annotations

from pathlib import Path

from . import OneLineParser, dataset_option, figures_option, model_root, path_arg, positive, root_label, root_option, run, writable_folder

PROG = "hover.py"

MAX_DURATION_S = 600.0
"""The longest hover flown [s]: ten minutes, 72,000 steps of 1/120 s (the attitude hold's
behaviour is settled well within the 30 s default)."""

COLUMNS = {
    "t_s": ("simulation/sim-time-sec", "s"), "h_ft": ("position/h-sl-ft", "ft"),
    "theta_deg": ("attitude/theta-deg", "deg"), "u_fps": ("velocities/u-fps", "ft/s, body x forward"),
    "w_fps": ("velocities/w-fps", "ft/s, body z down"), "stick_in": ("fcs/stick-pos-in", "in, positive forward"),
    "rcs_moment_lbft": ("rcs/moment-lbft", "ft lbf, nose up"),
    "thrust_cold_lbf": ("propulsion/pegasus/thrust-cold-lbf", "lbf, cold (front) nozzles, less the bleed's cost"),
    "thrust_hot_lbf": ("propulsion/pegasus/thrust-hot-lbf", "lbf, hot (rear) nozzles"),
}
"""timeseries.csv columns: the JSBSim property behind each and its unit."""


DEPARTURE_ATTITUDE_DEG = 20.0
"""How far [deg] the attitude may leave the held 6 deg before the hover counts as departed
(as the flown transition's, :data:`pyanalysis.fdm.transition_flights.DEPARTURE_ATTITUDE_DEG`)."""


def hover_departure(row: dict) -> str | None:
    """Why a hover sample is a departure, or None: a non-finite value, the attitude more than
    :data:`DEPARTURE_ATTITUDE_DEG` from the held 6 deg, or the aircraft on the ground.

    Parameters
    ----------
    row : dict
        A sample of :data:`COLUMNS`.
    """
    import math
    bad = [k for k, v in row.items() if not math.isfinite(v)]
    if bad:
        return f"{', '.join(bad)} not finite"
    if abs(row["theta_deg"] - 6.0) > DEPARTURE_ATTITUDE_DEG:
        return f"attitude {row['theta_deg']:.1f} deg, more than {DEPARTURE_ATTITUDE_DEG:g} deg from the held 6 deg"
    if row["h_ft"] <= 0.0:
        return f"height {row['h_ft']:.0f} ft"
    return None


def main(argv=None) -> int:
    """Run the command; returns the exit code.

    Parameters
    ----------
    argv : list of str, optional
        Arguments (default ``sys.argv[1:]``).
    """
    ap = OneLineParser(prog=PROG, description="Trim the P.1127 in the hover and fly it with the attitude hold.")
    ap.add_argument("--duration", type=positive("--duration"), default=30.0,
                    help="flight time after the trim, s (default 30, at most 600)")
    ap.add_argument("--out", type=path_arg("--out"), default=Path("out/hover"),
                    help="output folder, created if needed (default out/hover)")
    dataset_option(ap)
    figures_option(ap, "OUT/figures/time_history.png")
    root_option(ap)
    args = ap.parse_args(argv)
    args.root = model_root(ap, args.root, args.dataset)
    if args.duration > MAX_DURATION_S:
        ap.error(f"--duration {args.duration:g} s is above {MAX_DURATION_S:g} s")
    out = writable_folder(ap, "--out", args.out, keep=False)
    from . import staged
    stage = staged(out, PROG, vars(args))  # refused here, before the flight, if not this tool's

    from dataclasses import replace

    import pandas as pd

    from ..fdm.trim import trim
    from ..model import hover_nozzle_deg
    from ..model import FlightState, apply_state, load_fdm, neutral_stick_in
    from ..report.export import write_csv

    fdm = load_fdm(args.root, dataset=args.dataset)
    hover = trim(fdm, FlightState(h_ft=500.0, theta_deg=6.0, nozzle_deg=hover_nozzle_deg(6.0, root=args.root),
                                  rpm_pct=92.0, stick_in=neutral_stick_in(args.root)))
    c = hover.controls
    if root_label(args.root) != root_label(None):
        print(f"model: {root_label(args.root)}")
    thrust = fdm["propulsion/pegasus/thrust-cold-lbf"] + fdm["propulsion/pegasus/thrust-hot-lbf"]  # trim leaves it there
    print(f"hover trim at 500 ft, attitude 6 deg: {c['rpm_pct']:.2f} % RPM, nozzles {c['nozzle_deg']:.2f} deg, "
          f"stick {c['stick_in']:+.3f} in, thrust {thrust:.0f} lbf for a weight of {fdm['inertia/weight-lbs']:.0f} lbf "
          f"(residuals {max(abs(hover.residuals)):.1e})")

    apply_state(fdm, replace(hover.state, attitude_hold=True, theta_ref_deg=6.0))
    rows, departed = [], None
    while fdm["simulation/sim-time-sec"] < args.duration:
        fdm.run()
        row = {k: fdm[p] for k, (p, _) in COLUMNS.items()}
        departed = hover_departure(row)
        if departed:
            break
        rows.append(row)
    title = f"P.1127 ({args.dataset} data set) hover at 500 ft with the attitude hold, JSBSim"
    if departed:
        title += f" (departed at t = {row['t_s']:.2f} s: {departed}; the flight up to then)"
    units = {k: u for k, (_, u) in COLUMNS.items()}
    with stage as work:
        write_csv(pd.DataFrame(rows), work / "timeseries.csv", units, title)
        if rows and args.figures:
            from ..report.plots import time_history_figure
            time_history_figure(pd.DataFrame(rows), work / "figures" / "time_history.png", units, title)
    path = out / "timeseries.csv"
    if departed:
        from ..errors import ModelError
        raise ModelError(f"the hover departed at t = {row['t_s']:.2f} s: {departed} (the attitude hold holds "
                         f"attitude, not position; wrote the flight up to then to {path})")
    # JSBSim steps at 120 Hz: the flight ends at the first step at or past --duration
    print(f"after {fdm['simulation/sim-time-sec']:.3f} s: h = {fdm['position/h-sl-ft']:.1f} ft, "
          f"theta = {fdm['attitude/theta-deg']:.2f} deg; wrote {path}"
          f"{'' if not args.figures else ' and ' + str(out / 'figures' / 'time_history.png')}")
    return 0


def cli() -> int:
    """Console entry point."""
    return run(main, PROG)


if __name__ == "__main__":  # python -m pyanalysis.cli.NAME
    raise SystemExit(cli())
