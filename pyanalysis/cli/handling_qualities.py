"""``handling_qualities.py``: the handling-qualities levels of both transitions, open loop and with the SAS."""

from __future__ import annotations

import time
from pathlib import Path

from . import OneLineParser, checkout_root, figures_option, model_root, path_arg, root_label, root_option, run, writable_folder

PROG = "handling_qualities.py"

SAS_EVERY_KTS = 2.5
"""The SAS-flown transition is judged every 2.5 kt: half its points lie between the
schedule's design points (every 5 kt), where the gains are interpolated."""


OTHER_RATES_DPS = (1.5, 7.0)
"""Nozzle rates [deg/s] the flown comparison adds to the thesis's 3.5."""


def flown_metrics(hold, sas, root=None) -> dict:
    """The flights :func:`pyanalysis.report.handling_page.readme_block` reports: the thesis's transition with each pitch
    control (``hold``, ``sas``, flown already), and :data:`OTHER_RATES_DPS` with both.

    Parameters
    ----------
    hold, sas : pyanalysis.fdm.transition_flights.Transition
        The accelerating transition at 3.5 deg/s with the attitude hold and with the SAS.
    root : path, optional
        The JSBSim root flown (``--root``); default the package's model.
    """
    from ..comparison import fly_accelerating
    from ..handling.activity import flight_metrics
    other = {r: {pc: flight_metrics(fly_accelerating(fglin_above_kts=None, pitch_control=pc, rate_dps=r, root=root))
                 for pc in ("hold", "sas")} for r in OTHER_RATES_DPS}
    return {"hold": flight_metrics(hold), "sas": flight_metrics(sas), "other_rates": other}


def main(argv=None) -> int:
    """Run the command; returns the exit code.

    Parameters
    ----------
    argv : list of str, optional
        Arguments (default ``sys.argv[1:]``).
    """
    ap = OneLineParser(prog=PROG, description="Fly the accelerating transition with the attitude hold and with "
                       "the SAS, trim the nonaccelerating one, and judge every point by MIL-F-8785C, open loop "
                       "and with the SAS: handling_qualities.csv, figures/handling_qualities.png.")
    ap.add_argument("--out", type=path_arg("--out"), default=Path("out/handling_qualities"),
                    help="output folder, created if needed (default out/handling_qualities)")
    ap.add_argument("--page", action="store_true",
                    help="also write docs/handling-qualities.md, its figure and the README's block in this checkout")
    figures_option(ap, "OUT/figures/handling_qualities.png")
    root_option(ap)
    ap.add_argument("--quiet", action="store_true", help="no progress on stderr")
    args = ap.parse_args(argv)
    if args.page and args.root is not None:
        ap.error(f"--root {args.root}: --page writes the shipped model's page, docs/handling-qualities.md: "
                 "give one or the other")
    args.root = model_root(ap, args.root)
    if args.page and not args.figures:
        ap.error("--page draws the page's figure: it cannot be given with --no-figures")
    if args.page and checkout_root() is None:
        # issue 27, item 3: an installed copy wrote site-packages/docs/ and then failed
        ap.error("--page writes a checkout's docs/ and README.md: run it from a checkout, not an installed copy")
    out = writable_folder(ap, "--out", args.out, keep=False)
    from . import staged
    stage = staged(out, PROG, vars(args))  # refused here, before the flights, if not this tool's

    import pandas as pd

    from .progress import Progress
    from ..comparison import fly_accelerating, fly_steady
    from ..model import load_fdm
    from ..report.export import HQ_UNITS, hq_table, write_csv
    from ..report.handling_page import level_summary
    if args.figures:
        from ..report.handling_figures import hq_figure

    t0 = time.perf_counter()
    progress = Progress(PROG, enabled=not args.quiet)
    progress("flying the accelerating transition with the attitude hold")
    hold = fly_accelerating(fglin_above_kts=None, pitch_control="hold", root=args.root)
    progress("flying the accelerating transition with the SAS")
    sas = fly_accelerating(fglin_above_kts=None, pitch_control="sas", every_kts=SAS_EVERY_KTS, root=args.root)
    progress("trimming the nonaccelerating transition")
    steady = fly_steady(fglin_above_kts=1e9, root=args.root)
    fdm = load_fdm(args.root)
    from ..handling.levels import transition_levels
    table = pd.concat([hq_table(transition_levels(sas, fdm)), hq_table(transition_levels(steady, fdm))],
                      ignore_index=True)
    flights = flown_metrics(hold, sas, args.root)
    progress.done()
    with stage as work:
        write_csv(table, work / "handling_qualities.csv", HQ_UNITS,
                  "P.1127 handling qualities, MIL-F-8785C Category C Class IV, open loop and with the pitch SAS")
        if args.figures:
            hq_figure(table, work / "figures" / "handling_qualities.png")
    from ..report.handling_page import level_text
    if root_label(args.root) != root_label(None):
        print(f"model: {root_label(args.root)}")
    summary = level_summary(table)
    for col in ("open loop", "with SAS"):
        summary[col] = summary[col].map(level_text)
    print(summary.to_string(index=False))
    for name in ("hold", "sas"):
        m = flights[name]
        print(f"accelerating transition, {name}: attitude error {m['theta_err_min_deg']:+.2f} / "
              f"{m['theta_err_max_deg']:+.2f} deg, RMS stick rate {m['stick_rate_rms_in_s']:.3f} in/s")
    if args.page:
        from ..handling.sas import attitude_held_growth
        _write_page(table, flights, fdm, attitude_held_growth(sas.points), hold, steady)
    print(f"wrote {out}/ (handling_qualities.csv{', figures/handling_qualities.png' if args.figures else ''}) in {time.perf_counter() - t0:.1f} s")
    return 0


def _write_page(table, flights, fdm, held, hold, steady) -> None:
    from ..errors import ModelError
    from ..comparison import fly_accelerating
    from ..handling.sas import design
    from ..model import aircraft_data, xml_table
    from ..report.handling_figures import hq_figure
    from ..report.handling_page import README_MARKERS, page, readme_block
    from .design_sas import DESIGN_EVERY_KTS

    repo = checkout_root()
    schedule = design(fly_accelerating(fglin_above_kts=None, every_kts=DESIGN_EVERY_KTS), fdm, aircraft_data(fdm))
    _, V, Kq = xml_table("sas/kq-in_per_rad_sec")
    if len(V) != len(schedule.V_kts) or max(abs(a - b) for a, b in zip(Kq, schedule.Kq_in_per_rad_sec)) > \
            1e-5 * max(schedule.Kq_in_per_rad_sec):
        raise ModelError("systems/P1127-sas.xml is not the design of this model: run scripts/design_sas.py first")
    docs = repo / "docs"
    hq_figure(table, docs / "figures" / "handling_qualities.png")
    from ..handling.augmentation import summary
    from ..report.handling_page import augmentation_section
    # the attitude hold's accelerating transition and the trimmed nonaccelerating one, flown above
    aug = augmentation_section(*summary(hold, steady, fdm))
    (docs / "handling-qualities.md").write_text(page(table, flights, schedule, held, augmentation=aug))
    readme = repo / "README.md"
    begin, end = README_MARKERS
    text = readme.read_text()
    if begin in text:
        head, rest = text.split(begin + "\n", 1)
        tail = rest.split(end, 1)[1]
        readme.write_text(f"{head}{begin}\n{readme_block(table, flights)}\n{end}{tail}")
        print(f"updated {readme}")
    print(f"wrote {docs / 'handling-qualities.md'} and {docs / 'figures' / 'handling_qualities.png'}")


def cli() -> int:
    """Console entry point."""
    return run(main, PROG)


if __name__ == "__main__":  # python -m pyanalysis.cli.NAME
    raise SystemExit(cli())
