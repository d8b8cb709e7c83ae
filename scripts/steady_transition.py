"""The P.1127's nonaccelerating transition trimmed in JSBSim, linearized, against the closed form.

Level flight at alpha 6 deg for V = 0, 10, 20 ... ft/s (GAM/AE/68-11, App. C):
the FDM is trimmed for engine speed, nozzle angle and stick at each speed until
the nozzles reach 0 deg, then linearized; the thesis's closed form is evaluated
at the same states. Writes timeseries.csv (one row per trim), derivatives.csv,
roots.csv and figures to --out.

Usage: python scripts/steady_transition.py [--out DIR] [--dv FPS] [--alpha DEG] [--no-figures]
"""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


from pyanalysis.cli import OneLineParser, positive, run  # noqa: E402
from pyanalysis.export import ROOT_UNITS, UNITS, write_csv  # noqa: E402
from pyanalysis.fdm_transitions import TIMESERIES_UNITS, Progress, fly_steady  # noqa: E402
from pyanalysis.model import declared  # noqa: E402

PROG = "steady_transition.py"


def main(argv=None) -> int:
    ap = OneLineParser(prog=PROG, description="Trim the P.1127's nonaccelerating transition (GAM/AE/68-11 "
                                              "App. C) in JSBSim, linearize each point, and compare with the "
                                              "thesis's closed form.")
    ap.add_argument("--out", type=Path, default=Path("out/steady_transition"), help="output folder")
    ap.add_argument("--dv", type=positive("--dv"), default=10.0, help="speed step, ft/s (10)")
    ap.add_argument("--alpha", type=float, default=6.0,
                    help="angle of attack, deg (6); within the linear lift range with flaps 50")
    ap.add_argument("--no-figures", action="store_true", help="skip the figures")
    ap.add_argument("--quiet", action="store_true", help="no progress line")
    args = ap.parse_args(argv)
    lo, hi = (math.degrees(declared(f"aero/alpha-{e}-flaps50-rad")) for e in ("min", "max"))
    if not lo <= args.alpha <= hi:
        ap.error(f"--alpha {args.alpha:g} deg is outside the linear lift range with flaps 50 ({lo:.1f} to {hi:.1f} deg)")

    t0 = time.perf_counter()
    progress = Progress(PROG, enabled=not args.quiet)
    tr = fly_steady(dV_fps=args.dv, alpha_deg=args.alpha, progress=progress)
    derivs, roots = tr.derivative_table(), tr.root_table()
    out = args.out
    out.mkdir(parents=True, exist_ok=True)
    units = dict(TIMESERIES_UNITS)
    units.update(t_s="s (empty: steady points)", trim_residual_max="largest |udot|, |wdot| "
                 "[ft/s^2] or |qdot| [rad/s^2] of the trim")
    write_csv(tr.timeseries, out / "timeseries.csv", units, "P.1127 nonaccelerating transition trimmed in JSBSim")
    write_csv(derivs, out / "derivatives.csv", UNITS, "P.1127 nonaccelerating transition: derivatives")
    write_csv(roots, out / "roots.csv", ROOT_UNITS, "P.1127 nonaccelerating transition: roots about the CG")
    if not args.no_figures:
        progress("drawing figures")
        from pyanalysis.plots import derivative_figures, performance_figures, root_figures
        ts = tr.timeseries.copy()
        performance_figures(ts, out / "figures", title_prefix="nonaccelerating transition")
        for axes in ("body_cg", "body_ac"):
            derivative_figures(derivs, out / "figures", axes=axes)
        root_figures(roots, out / "figures", split_kts=(25.0, 90.0, 125.0))
    progress.done()
    ts = tr.timeseries
    js = roots[roots.source == "jsbsim"]
    unstable = js[js.re > 0]
    print(f"wing-borne at {ts.V_kts.iloc[-1]:.1f} kt (nozzles {ts.nozzle_deg.iloc[-1]:.1f} deg, "
          f"{ts.rpm_pct.iloc[-1]:.1f} % RPM); {len(ts)} trims, largest residual {ts.trim_residual_max.max():.1e}")
    if len(unstable):
        w = unstable.loc[unstable.t_double_s.idxmin()]
        print(f"worst time to double amplitude {w.t_double_s:.2f} s at {w.V_kts:.0f} kt ({w['mode']})")
    print(f"wrote {out}/ in {time.perf_counter() - t0:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(run(main, PROG))
