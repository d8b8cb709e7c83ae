"""``python scripts/design_sas.py``: design the pitch SAS and write its gains into the XML.

Flies the accelerating transition with the attitude hold, designs the SAS and attitude
command on its linear models (:mod:`pyanalysis.handling.sas`) and writes
``systems/P1127-sas.xml``: the checkout's, or with ``--root DIR`` the one of DIR's model
it was designed on.
"""

from __future__ import annotations

import argparse
import time

from . import OneLineParser, installed_copy, model_root, path_arg, root_label, root_option, run, writable_file

PROG = "design_sas.py"

DESIGN_EVERY_KTS = 5.0
"""Design points every 5 kt of the accelerating transition (and at the Table I speeds)."""


def parser() -> argparse.ArgumentParser:
    """The command line."""
    p = OneLineParser(prog=PROG, description="Design the pitch SAS and attitude command on the linear models of "
                      "the accelerating transition and write their gains into systems/P1127-sas.xml.")
    p.add_argument("--xml", type=path_arg("--xml"), default=None,
                   help="where to write the system (default: systems/P1127-sas.xml of this checkout's model, "
                        "or of --root's)")
    root_option(p)
    return p


def main(argv=None) -> int:
    """Run the tool.

    Parameters
    ----------
    argv : list of str, optional
        Arguments (default: sys.argv).
    """
    ap = parser()
    args = ap.parse_args(argv)
    args.root = model_root(ap, args.root)
    from ..model import aircraft_data, jsbsim_root, load_fdm
    from ..comparison import fly_accelerating
    from ..handling.sas import SAS_XML, design, write_xml

    # designed on --root's model, the schedule is that model's: into its own systems/ by default
    path = args.xml or ((args.root or jsbsim_root()) / SAS_XML).resolve()
    if args.xml is None and installed_copy(path):
        ap.error(f"the model here is an installed copy ({path}): give --xml FILE, the installed package is not "
                 "edited (a checkout's default is its own systems/P1127-sas.xml)")
    writable_file(ap, "--xml", path)  # before the 13 s of design, not after
    t0 = time.perf_counter()
    tr = fly_accelerating(fglin_above_kts=None, pitch_control="hold", every_kts=DESIGN_EVERY_KTS, root=args.root)
    fdm = load_fdm(args.root)
    schedule = design(tr, fdm, aircraft_data(fdm))
    write_xml(schedule, path, args.root)
    if root_label(args.root) != root_label(None):
        print(f"model: {root_label(args.root)}")
    for V, met in zip(schedule.V_kts, schedule.met):
        if met != "all":
            print(f"{V:g} kt: {'a divergence is left, no gains stabilize it' if met != 'point' else 'margins met at the point, not at both neighbours'}")
    print(f"wrote {path}: {len(schedule.V_kts)} breakpoints, {schedule.V_kts[0]:g}-{schedule.V_kts[-1]:g} kt, "
          f"in {time.perf_counter() - t0:.1f} s")
    return 0


def cli() -> int:
    """Console entry point."""
    return run(main, PROG)


if __name__ == "__main__":  # python -m pyanalysis.cli.NAME
    raise SystemExit(cli())
