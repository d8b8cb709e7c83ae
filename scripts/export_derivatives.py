"""Export the thesis's closed-form derivatives and roots along a transition as CSV.

Usage:
  python scripts/export_derivatives.py --transition accelerating --out derivatives.csv
  python scripts/export_derivatives.py --transition nonaccelerating --out steady.csv --roots roots.csv
"""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from pyanalysis.cli import OneLineParser, positive, run  # noqa: E402
from pyanalysis.export import ROOT_UNITS, UNITS, derivative_table, root_table, write_csv  # noqa: E402
from pyanalysis.model import aircraft_data, load_fdm  # noqa: E402
from pyanalysis.transitions import accelerating, nonaccelerating  # noqa: E402


def main(argv=None) -> int:
    ap = OneLineParser(prog="export_derivatives.py",
                 description="Closed-form derivatives (thesis Sec. IV) and roots (Sec. V) along the thesis's "
                             "accelerating (App. B) or nonaccelerating (App. C) transition, as CSV.")
    ap.add_argument("--transition", required=True, choices=["accelerating", "nonaccelerating"])
    ap.add_argument("--out", required=True, type=Path, help="derivatives CSV to write")
    ap.add_argument("--roots", type=Path, help="also write the roots to this CSV")
    ap.add_argument("--dt", type=positive("--dt"), default=1.0, help="accelerating: Euler step, s (thesis 1 s)")
    ap.add_argument("--rate", type=positive("--rate"), default=3.5,
                    help="accelerating: nozzle rate, deg/s (thesis 3.5)")
    ap.add_argument("--dv", type=positive("--dv"), default=10.0, help="nonaccelerating: speed step, ft/s (thesis 10)")
    args = ap.parse_args(argv)
    d = aircraft_data(load_fdm())
    pts = (accelerating(d, rate_dps=args.rate, dt=args.dt) if args.transition == "accelerating"
           else nonaccelerating(d, dV_fps=args.dv))
    title = f"P.1127 {args.transition} transition, closed-form derivatives (GAM/AE/68-11 Sec. IV)"
    write_csv(derivative_table(pts), args.out, UNITS, title)
    print(f"wrote {args.out} ({len(pts)} points)")
    if args.roots:
        write_csv(root_table(pts), args.roots, ROOT_UNITS, title.replace("derivatives", "roots about the CG"))
        print(f"wrote {args.roots}")
    return 0


if __name__ == "__main__":
    sys.exit(run(main, "export_derivatives.py"))
