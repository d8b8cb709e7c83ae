"""Hover the P.1127 in JSBSim: trim at 500 ft, then fly with the attitude hold.

Usage: python scripts/hover.py [--duration S] [--out DIR]
"""

from __future__ import annotations

import sys
from dataclasses import replace
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from pyanalysis.cli import OneLineParser, positive, run  # noqa: E402
from pyanalysis.model import FlightState, apply_state, load_fdm  # noqa: E402
from pyanalysis.trim import trim  # noqa: E402


def main(argv=None) -> int:
    ap = OneLineParser(prog="hover.py", description="Trim the P.1127 in the hover and fly it with the attitude hold.")
    ap.add_argument("--duration", type=positive("--duration"), default=30.0,
                    help="flight time after the trim, s (default 30)")
    ap.add_argument("--out", type=Path, default=Path("out/hover"),
                    help="output folder, created if needed (default out/hover)")
    args = ap.parse_args(argv)

    fdm = load_fdm()
    hover = trim(fdm, FlightState(h_ft=500.0, theta_deg=6.0, nozzle_deg=84.0, rpm_pct=92.0, stick_in=-1.4))
    c = hover.controls
    print(f"hover trim at 500 ft, attitude 6 deg: {c['rpm_pct']:.2f} % RPM, nozzles {c['nozzle_deg']:.2f} deg, "
          f"stick {c['stick_in']:+.3f} in (residuals {max(abs(hover.residuals)):.1e})")

    apply_state(fdm, replace(hover.state, attitude_hold=True, theta_ref_deg=6.0))
    args.out.mkdir(parents=True, exist_ok=True)
    path = args.out / "timeseries.csv"
    with path.open("w") as f:
        f.write("t_s,h_ft,theta_deg,u_fps,w_fps,stick_in,rcs_moment_lbft\n")
        while fdm["simulation/sim-time-sec"] < args.duration:
            fdm.run()
            f.write(",".join(f"{fdm[p]:.6g}" for p in (
                "simulation/sim-time-sec", "position/h-sl-ft", "attitude/theta-deg", "velocities/u-fps",
                "velocities/w-fps", "fcs/stick-pos-in", "rcs/moment-lbft")) + "\n")
    print(f"after {args.duration:g} s: h = {fdm['position/h-sl-ft']:.1f} ft, theta = {fdm['attitude/theta-deg']:.2f} deg; "
          f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(run(main, "hover.py"))
