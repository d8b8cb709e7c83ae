"""``export_derivatives.py``: the thesis's closed-form derivatives and roots along a transition, as CSV.

The thesis's own transition programs (Apps. B and C, ported onto the model's
data, :mod:`pyanalysis.thesis.transition_programs`), not the FDM.
"""

from __future__ import annotations

from pathlib import Path

from . import OneLineParser, dataset_option, form_option, model_root, path_arg, positive, root_label, root_option, run, writable_folder

PROG = "export_derivatives.py"

DT_RANGE_S = (0.05, 1.0)
"""Euler steps [s] accepted: the thesis's 1 s, or finer down to 0.05 s (the port has
converged there: halving 0.25 s moves the end speed by under half what 1 -> 0.25 s did)."""


def main(argv=None) -> int:
    """Run the command; returns the exit code.

    Parameters
    ----------
    argv : list of str, optional
        Arguments (default ``sys.argv[1:]``).
    """
    ap = OneLineParser(prog=PROG,
                       description="Closed-form derivatives (thesis Sec. IV) and roots (Sec. V) along the thesis's "
                                   "accelerating (App. B) or nonaccelerating (App. C) transition, as CSV.")
    ap.add_argument("--transition", required=True, choices=["accelerating", "nonaccelerating"])
    ap.add_argument("--out", required=True, type=path_arg("--out"), help="derivatives CSV to write")
    ap.add_argument("--roots", type=path_arg("--roots"), help="also write the roots to this CSV")
    ap.add_argument("--dt", type=positive("--dt"),
                    help="accelerating only: Euler step, s (thesis 1 s, the default), 0.05 to 1")
    ap.add_argument("--rate", type=positive("--rate"),
                    help="accelerating only: nozzle rate, deg/s (thesis 3.5, the default), as accel_transition.py accepts")
    ap.add_argument("--dv", type=positive("--dv"),
                    help="nonaccelerating only: speed step, ft/s (thesis 10, the default), 1 to 50")
    dataset_option(ap)
    form_option(ap)
    root_option(ap)
    args = ap.parse_args(argv)
    args.root = model_root(ap, args.root, args.dataset)
    # An option of the other transition would be ignored, and the file would not be what was asked.
    other = {"accelerating": ("--dv",), "nonaccelerating": ("--dt", "--rate")}[args.transition]
    given = [o for o in other if getattr(args, o[2:]) is not None]
    if given:
        ap.error(f"{', '.join(given)} appl{'ies' if len(given) == 1 else 'y'} to the "
                 f"{'nonaccelerating' if args.transition == 'accelerating' else 'accelerating'} transition only, "
                 f"not the {args.transition} one")
    from ..fdm.transition_flights import DV_RANGE_FPS, MAXIMUM_RATE_DPS, minimum_rate_dps
    limits = {"--dt": (args.dt, DT_RANGE_S, "s"), "--rate": (args.rate, (minimum_rate_dps(root=args.root), MAXIMUM_RATE_DPS), "deg/s"),
              "--dv": (args.dv, DV_RANGE_FPS, "ft/s")}
    for option, (value, (lo, hi), unit) in limits.items():
        if value is not None and not lo <= value <= hi:
            ap.error(f"{option} {value:g} {unit} is outside {lo:.3g} to {hi:.3g} {unit}")
    # only what was given: the rest are the thesis's, the transition functions' defaults
    kwargs = {k: v for k, v in (("rate_dps", args.rate), ("dt", args.dt), ("dV_fps", args.dv)) if v is not None}
    kwargs["form"] = args.form
    if args.roots is not None and args.roots.resolve() == args.out.resolve():
        ap.error(f"--out and --roots are the same file, {args.out}: the roots would overwrite the derivatives")
    for option, path in (("--out", args.out), ("--roots", args.roots)):
        if path is not None:
            if path.is_dir():
                ap.error(f"{option} {path}: is a folder, not a file")
            writable_folder(ap, option, path.parent if str(path.parent) else Path("."), file=path)

    from ..model import aircraft_data, load_fdm
    from ..report.export import ROOT_UNITS, UNITS, derivative_table, root_table, with_form, write_csv
    from ..thesis.transition_programs import accelerating, nonaccelerating

    d = aircraft_data(load_fdm(args.root, dataset=args.dataset))  # its root's tables too (AircraftData.root)
    pts = (accelerating if args.transition == "accelerating" else nonaccelerating)(d, **kwargs)
    title = (f"P.1127 ({args.dataset} data set) {args.transition} transition, closed-form derivatives "
             f"(GAM/AE/68-11 Sec. IV, {args.form} form)")
    if root_label(args.root) != root_label(None):
        title += f"; model: {root_label(args.root)}"
        print(f"model: {root_label(args.root)}")
    write_csv(derivative_table(pts), args.out, with_form(UNITS, args.form), title)
    import sys
    from ..fdm.envelope import speed_warning
    from ..thesis.transition_programs import end_warning
    for warning in (speed_warning(max(p.V_kts for p in pts)) if pts else None, end_warning(pts, d)):
        if warning:
            print(f"{PROG}: warning: {warning}", file=sys.stderr)
    print(f"wrote {args.out} ({len(pts)} points)")
    if args.roots:
        write_csv(root_table(pts), args.roots, with_form(ROOT_UNITS, args.form),
                  title.replace("derivatives", "roots about the CG"))
        print(f"wrote {args.roots}")
    return 0


def cli() -> int:
    """Console entry point."""
    return run(main, PROG)


if __name__ == "__main__":  # python -m pyanalysis.cli.NAME
    raise SystemExit(cli())
