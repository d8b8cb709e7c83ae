"""The P.1127's accelerating transition in JSBSim, linearized and compared with the thesis.

Flies scripts/accel_transition.xml (hover at 500 ft, 95 % RPM, attitude hold
6 deg, nozzles retracting at 3.5 deg/s), linearizes the FDM at every 10 kt and
at each Table I speed, evaluates the thesis's closed form at the same states,
and writes timeseries.csv, derivatives.csv, roots.csv and figures to --out.

Usage: python scripts/accel_transition.py [--out DIR] [--rate DPS] [--nozzle0 DEG] [--no-figures]
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from pyanalysis.cli import OneLineParser, positive, run  # noqa: E402
from pyanalysis.export import ROOT_UNITS, UNITS, hawker_siddeley_table, table1_markdown, write_csv  # noqa: E402
from pyanalysis.fdm_transitions import TIMESERIES_UNITS, Progress, fly_accelerating  # noqa: E402
from pyanalysis.model import NOZZLE_RANGE_DEG  # noqa: E402

PROG = "accel_transition.py"


def summary(tr, derivs: pd.DataFrame, roots: pd.DataFrame) -> str:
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
        def fastest(r):  # the fastest oscillatory mode's frequency at each speed, rad/s
            osc = r[r.im > 0]
            return pd.Series(np.hypot(osc.re, osc.im).to_numpy(), index=osc.V_kts).groupby(level=0).max()

        a, b = fastest(js), fastest(fg)
        common = a.index.intersection(b.index)
        if len(common):
            diff = np.abs(a[common] - b[common]) / b[common]
            lines.append(f"FGLinearization cross-check above 30 kt: fastest mode's frequency within "
                         f"{diff.median():.1%} (median), {diff.max():.1%} (worst, {diff.idxmax():.0f} kt)")
    if len(unstable):
        worst = unstable.loc[unstable.t_double_s.idxmin()]
        lines.append(f"worst time to double amplitude {worst.t_double_s:.2f} s at {worst.V_kts:.0f} kt ({worst['mode']})")
        speeds = np.sort(js.V_kts.unique())
        bad = np.sort(unstable.V_kts.unique())
        stable_from = speeds[speeds > bad.max()]
        lines.append(f"every root stable from {stable_from.min():.0f} kt" if len(stable_from)
                     else "an unstable root remains at the end of the transition")
    else:
        lines.append("every root stable at every linearization point")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = OneLineParser(prog=PROG, description="Fly the P.1127's accelerating transition (GAM/AE/68-11 App. B) in "
                                              "JSBSim, linearize it, and compare with the thesis's closed form "
                                              "and Hawker Siddeley's Table I.")
    ap.add_argument("--out", type=Path, default=Path("out/accel_transition"), help="output folder")
    ap.add_argument("--rate", type=positive("--rate"), default=3.5, help="nozzle retraction rate, deg/s (3.5)")
    ap.add_argument("--nozzle0", type=float, default=None,
                    help="start nozzle angle, deg, within the actuator's travel "
                         f"({NOZZLE_RANGE_DEG[0]:g}-{NOZZLE_RANGE_DEG[1]:g}; default: the hover angle, thrust vertical)")
    ap.add_argument("--no-figures", action="store_true", help="skip the figures")
    ap.add_argument("--quiet", action="store_true", help="no progress line")
    args = ap.parse_args(argv)
    lo, hi = NOZZLE_RANGE_DEG
    if args.nozzle0 is not None and not lo <= args.nozzle0 <= hi:
        ap.error(f"--nozzle0 {args.nozzle0:g} deg is outside the actuator's {lo:g} to {hi:g} deg")

    t0 = time.perf_counter()
    progress = Progress(PROG, enabled=not args.quiet)
    tr = fly_accelerating(rate_dps=args.rate, nozzle0_deg=args.nozzle0, progress=progress)
    derivs = pd.concat([tr.derivative_table(), hawker_siddeley_table()], ignore_index=True)
    roots = tr.root_table()
    out = args.out
    out.mkdir(parents=True, exist_ok=True)
    write_csv(tr.timeseries, out / "timeseries.csv", TIMESERIES_UNITS, "P.1127 accelerating transition in JSBSim")
    write_csv(derivs, out / "derivatives.csv", UNITS, "P.1127 accelerating transition: derivatives")
    write_csv(roots, out / "roots.csv", ROOT_UNITS, "P.1127 accelerating transition: roots about the CG")
    (out / "table1_comparison.md").write_text(table1_markdown(derivs) + "\n")
    if not args.no_figures:
        progress("drawing figures")
        from pyanalysis.plots import all_figures
        all_figures(tr.timeseries, derivs, roots, out / "figures")
    progress.done()
    print(summary(tr, derivs, roots))
    print(f"wrote {out}/ (timeseries.csv, derivatives.csv, roots.csv, table1_comparison.md"
          f"{'' if args.no_figures else ', figures/'}) in {time.perf_counter() - t0:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(run(main, PROG))
