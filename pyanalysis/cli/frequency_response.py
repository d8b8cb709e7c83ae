"""``frequency_response.py``: Bode plots of the linear models and a doublet of JSBSim beside them.

Flies the accelerating transition (scripts/accel_transition.xml, as ``accel_transition.py``)
with linearization points at exactly the chosen speeds; at each, draws the Bode plots of
q per in of stick and p per unit of aileron of the point's linear models
(:func:`pyanalysis.report.linear_models.linear_models`, through python-control), and flies
a stick doublet and an aileron doublet in JSBSim about the point's state, stick fixed and
the holds off (:func:`pyanalysis.fdm.responses.doublet_response`), beside the same doublet
through the linear model. Writes frequency_response.csv, doublets.csv and
figures/bode.png, figures/doublets.png to --out.
"""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

from . import (OneLineParser, figures_option, model_root, path_arg, positive, root_label, root_option, run,
               writable_folder)

PROG = "frequency_response.py"

SPEEDS_KTS = (40.0, 120.0, 200.0)
"""Default speeds [kt]: the jet-borne end of the transition (nozzles at 55 deg), its middle
(31 deg) and near its end (10 deg)."""

STICK_AMPLITUDE_IN = 0.1
"""Default stick doublet [in]: within one segment of the tailplane's (Fig. 10) and the pitch
puffers' (Fig. 11) gearing at each default speed (the nearest breakpoint is 0.2 in from
the stick at 200 kt), so that the input the FDM applies is the linear model's."""

AILERON_AMPLITUDE = 0.05
"""Default aileron doublet [-, of fcs/aileron-cmd-norm's -1 to 1]: 0.75 deg of aileron and a
twentieth of the roll puffers' moment, both linear in the stick."""

HALF_PERIOD_S = 0.5
"""Each half of the doublets [s]. A doublet of halves T has the spectrum 4 A sin^2(omega T / 2) / omega,
largest at omega = 2.33 / T (4.7 rad/s) and above half that from 1.5 to 8.3 rad/s: across the
wing-borne short period (3 rad/s at 200 kt), Dutch roll (1.2-1.7 rad/s) and roll subsidence
(1.3-1.6 1/s). The accelerating flight gains about 11 ft/s in each half."""

DURATION_S = 3.0
"""Length of the doublet flights [s]: the doublet and 2 s after it."""

OMEGA_DECADES = (-2.0, 2.0)
"""The Bode plots' frequencies: 10**-2 to 10**2 rad/s, below the phugoid to above the controls' reach."""

OMEGA_PER_DECADE = 50
"""Frequencies per decade (a lightly damped pair gets several across its resonance)."""

_DOUBLETS = (("stick_in", "q_rad_sec", "long"), ("aileron_norm", "p_rad_sec", "lat"))
"""(input, output, plane of the linear models) of each doublet and Bode plot."""


def _speed(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--speeds must be numbers in kt, got {text!r}") from None
    if not (math.isfinite(v) and v >= 0.0):
        raise argparse.ArgumentTypeError(f"--speeds must be finite and not negative, got {text}")
    return v


def parser() -> OneLineParser:
    """The command's argument parser."""
    ap = OneLineParser(prog=PROG, description="Bode plots (q/stick, p/aileron) of the P.1127's linear models along "
                                              "the accelerating transition, and stick and aileron doublets flown in "
                                              "JSBSim beside the linear models'.")
    ap.add_argument("--speeds", type=_speed, nargs="+", default=list(SPEEDS_KTS), metavar="KT",
                    help="airspeeds, kt, each one the accelerating transition reaches (from 0 to its end, "
                         "about 236 kt) (default 40 120 200)")
    ap.add_argument("--out", type=path_arg("--out"), default=Path("out/frequency_response"),
                    help="output folder, created if needed (default out/frequency_response)")
    ap.add_argument("--amplitude-stick", type=positive("--amplitude-stick"), default=STICK_AMPLITUDE_IN,
                    metavar="IN", help=f"stick doublet, in, forward first (default {STICK_AMPLITUDE_IN:g}: small, "
                                       "within one segment of the gearing tables)")
    ap.add_argument("--amplitude-aileron", type=positive("--amplitude-aileron"), default=AILERON_AMPLITUDE,
                    metavar="UNIT", help=f"aileron doublet, of the lateral stick's -1 to 1, right first "
                                         f"(default {AILERON_AMPLITUDE:g}; at most 1)")
    root_option(ap)
    figures_option(ap, "OUT/figures/bode.png and OUT/figures/doublets.png")
    ap.add_argument("--quiet", action="store_true", help="no progress line")
    return ap


def _systems(lm: dict, i: int) -> dict:
    """The point's longitudinal and lateral linear models as python-control systems."""
    import control
    return {plane: control.ss(lm[f"{plane}_A"][i], lm[f"{plane}_B"][i], lm[f"{plane}_C"][i], lm[f"{plane}_D"][i],
                              states=list(lm[f"{plane}_states"]), inputs=list(lm[f"{plane}_inputs"]),
                              outputs=list(lm[f"{plane}_states"]))
            for plane in ("long", "lat")}


def _siso(sys, input_name: str, output_name: str):
    import control
    j, k = list(sys.input_labels).index(input_name), list(sys.output_labels).index(output_name)
    return control.ss(sys.A, sys.B[:, [j]], sys.C[[k], :], sys.D[[k]][:, [j]])


def summary(peaks) -> str:
    """The printed summary: at each speed, each doublet's peak from JSBSim and from the
    linear model and their difference.

    Parameters
    ----------
    peaks : pandas.DataFrame
        :func:`pyanalysis.report.frequency.doublet_peaks`.
    """
    lines = ["doublet peaks, JSBSim against the linear model (stick fixed, the holds off):"]
    for V, g in peaks.groupby("V_kts", sort=False):
        parts = [f"{r.output.split('_')[0]} {r.peak_jsbsim:+.4g} against {r.peak_linear:+.4g} rad/s "
                 f"({r.difference_pct:+.1f} %)" for r in g.itertuples()]
        lines.append(f"  {V:5.0f} kt: " + "; ".join(parts))
    return "\n".join(lines)


def _refusal(by_target: dict, speeds, amplitude_stick: float, end_kts: float, root=None) -> str | None:
    """Why the flown transition cannot serve the options, in one line, or None."""
    missing = [v for v in speeds if v not in by_target]
    if missing:
        return (f"--speeds {' '.join(f'{v:g}' for v in missing)} kt: the accelerating transition reaches "
                f"0 to {math.floor(end_kts * 10) / 10:.1f} kt")
    from ..model import stick_range_in
    lo, hi = stick_range_in(root)
    for v in speeds:
        s = by_target[v].state.stick_in
        if not (lo <= s - amplitude_stick and s + amplitude_stick <= hi):
            return (f"--amplitude-stick {amplitude_stick:g} in: at {v:g} kt the stick stands at {s:+.3f} in, and "
                    f"the doublet would leave its travel ({lo:g} to {hi:g} in)")
    return None


def _breakpoint_warnings(by_target: dict, speeds, amplitude_stick: float, root=None) -> list:
    """A line for each speed where the stick doublet crosses a breakpoint of the tailplane's
    (Fig. 10) or the pitch puffers' (Fig. 11) gearing: there JSBSim's input is not the
    linear model's (the slope changes), and the two are not expected to agree."""
    import numpy as np

    from ..model import xml_table
    x = np.unique(np.concatenate([xml_table(n, root)[1] for n in ("fcs/tail-incidence-rad", "rcs/moment-ref-lbft")]))
    lines = []
    for v in speeds:
        s = by_target[v].state.stick_in
        crossed = x[np.abs(x - s) < amplitude_stick]
        if len(crossed):
            lines.append(f"at {v:g} kt the stick doublet ({s:+.3f} in +-{amplitude_stick:g} in) crosses the gearing's "
                         f"breakpoint at {', '.join(f'{b:g}' for b in crossed)} in: JSBSim's input is not linear there")
    return lines


def _flights(speeds, amplitude: dict, progress, root=None) -> tuple:
    """The JSBSim half of the run, numpy and JSBSim only (:func:`main` runs it in a forked
    process): the transition, and at each speed the nonlinear doublets.

    Returns
    -------
    end_kts : float
        The transition's last speed [kt].
    points : dict
        Target speed [kt] -> SamplePoint, every point of the transition.
    flights : dict or None
        (speed, input) -> ``doublet_response``'s (t, u, x); None if :func:`_refusal` refuses.
    """
    from ..fdm.responses import doublet_response
    from ..fdm.transition_flights import fly_accelerating
    from ..model import load_fdm

    tr = fly_accelerating(fglin_above_kts=None, also_at_kts=tuple(speeds), progress=progress, root=root)
    end_kts = tr.points[-1].V_kts
    by_target = {float(p.target_kts): p for p in tr.points}
    if _refusal(by_target, speeds, amplitude["stick_in"], end_kts, root):
        return end_kts, by_target, None
    fdm = load_fdm(root)
    flights = {}
    for v in speeds:
        progress(f"doublets at {v:g} kt")
        for name, _, _ in _DOUBLETS:
            flights[(v, name)] = doublet_response(fdm, by_target[v].state, name, amplitude[name], HALF_PERIOD_S,
                                                  DURATION_S)
    return end_kts, by_target, flights


def main(argv=None) -> int:
    """Run the command; returns the exit code.

    Parameters
    ----------
    argv : list of str, optional
        Arguments (default ``sys.argv[1:]``).
    """
    ap = parser()
    args = ap.parse_args(argv)
    if args.amplitude_aileron > 1.0:
        ap.error(f"--amplitude-aileron {args.amplitude_aileron:g} is above 1, the lateral stick's travel")
    speeds = sorted(set(args.speeds))
    args.root = model_root(ap, args.root)
    out = writable_folder(ap, "--out", args.out, keep=False)
    from . import staged
    stage = staged(out, PROG, vars(args))  # refused here, before the flight, if not this tool's

    from . import forked
    from .progress import Progress

    t0 = time.perf_counter()
    progress = Progress(PROG, enabled=not args.quiet)
    amplitude = {"stick_in": args.amplitude_stick, "aileron_norm": args.amplitude_aileron}
    # JSBSim's flights in a forked process while this one imports python-control (2 s of
    # scipy.signal), pandas and matplotlib: the two are the run's critical path.
    wait = forked.start(_flights, speeds=speeds, amplitude=amplitude, progress=progress, root=args.root)
    import numpy as np

    from ..fdm.responses import DOUBLET_STATES, linear_doublet_response
    from ..report.frequency import doublet_peaks, doublet_table, frequency_table, write_frequency
    from ..report.linear_models import linear_models
    import control  # noqa: F401
    if args.figures:
        from ..report.frequency_figures import write_figures  # and matplotlib, while the flights fly
    end_kts, by_target, flights = wait()
    why = _refusal(by_target, speeds, args.amplitude_stick, end_kts, args.root)
    if why:
        progress.done()
        ap.error(why)
    points = [by_target[v] for v in speeds]
    warnings = _breakpoint_warnings(by_target, speeds, args.amplitude_stick, args.root)
    lm = linear_models(points)
    omega = np.logspace(*OMEGA_DECADES, int(OMEGA_PER_DECADE * (OMEGA_DECADES[1] - OMEGA_DECADES[0])) + 1)
    transfers, doublets = [], []
    for i, (v, p) in enumerate(zip(speeds, points)):
        systems = _systems(lm, i)
        for name, output, plane in _DOUBLETS:
            key = dict(point=p.point_id, V_kts=p.V_kts, input=name, output=output)
            transfers.append({**key, "system": _siso(systems[plane], name, output)})
            t, u, x = flights[(v, name)]
            u_lin, y = linear_doublet_response(systems[plane], name, amplitude[name], HALF_PERIOD_S, t)
            doublets.append({**key, "t": t, "u_jsbsim": u, "u_linear": u_lin,
                             "jsbsim": x[:, list(DOUBLET_STATES).index(output)],
                             "linear": y[:, list(systems[plane].output_labels).index(output)]})
    frequency, table = frequency_table(transfers, omega), doublet_table(doublets)
    peaks = doublet_peaks(table)
    ds = "P.1127 (independent data set) accelerating transition" + (
        "" if root_label(args.root) == root_label(None) else f", model {args.root}")
    with stage as work:
        write_frequency(frequency, table, work, ds)
        if args.figures:
            progress("drawing figures")
            write_figures(frequency, table, work, ds)
    progress.done()
    import sys
    for warning in warnings:
        print(f"{PROG}: warning: {warning}", file=sys.stderr)
    if root_label(args.root) != root_label(None):
        print(f"model: {root_label(args.root)}")
    print(f"accelerating transition flown to {end_kts:.1f} kt; doublets of {args.amplitude_stick:g} in of stick and "
          f"{args.amplitude_aileron:g} of aileron, {HALF_PERIOD_S:g} s each way, over {DURATION_S:g} s")
    print(summary(peaks))
    print(f"wrote {out}/ (frequency_response.csv, doublets.csv"
          f"{', figures/bode.png, figures/doublets.png' if args.figures else ''}) in {time.perf_counter() - t0:.1f} s")
    return 0


def cli() -> int:
    """Console entry point."""
    return run(main, PROG)


if __name__ == "__main__":  # python -m pyanalysis.cli.NAME
    raise SystemExit(cli())
