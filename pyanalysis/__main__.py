"""``python -m pyanalysis``: facts about the installed package for shell use.

``python -m pyanalysis root`` prints the JSBSim root of the shipped model, so that
the ``jsbsim`` command line can fly it from anywhere::

    jsbsim --root "$(python -m pyanalysis root)" --script scripts/accel_transition.xml

``python -m pyanalysis datcom-deck --out FILE`` writes the model's Digital Datcom input
deck from its XML (:mod:`pyanalysis.datcom.digital`); ``python -m pyanalysis datcom-xml``
rewrites the generated block of the aerodynamics XML, Datcom's charts read on the model's
geometry (:mod:`pyanalysis.datcom.estimate`). ``python -m pyanalysis lateral-sas``
designs the roll and yaw SAS on the model's lateral linearizations and writes
``systems/P1127-lateral-sas.xml`` (:mod:`pyanalysis.handling.lateral_sas`).
``python -m pyanalysis fg-aircraft [--out DIR]`` writes the FlightGear aircraft into DIR and
prints DIR, for ``fgfs --fg-aircraft=DIR --aircraft=P1127`` (:mod:`pyanalysis.flightgear`).
"""

from __future__ import annotations

import sys


def main(argv=None) -> int:
    """Run the command; returns the exit code.

    Parameters
    ----------
    argv : list of str, optional
        Arguments (default ``sys.argv[1:]``).
    """
    from .cli import OneLineParser

    from . import __version__

    ap = OneLineParser(prog="python -m pyanalysis", description="Facts about the installed P.1127 package.")
    ap.add_argument("--version", action="version", version=__version__)
    sub = ap.add_subparsers(dest="command", required=True, parser_class=OneLineParser)
    sub.add_parser("root", help="print the JSBSim root directory of the model (for jsbsim --root)")
    sub.add_parser("version", help="print the package version")
    dk = sub.add_parser("datcom-deck", help="write the Digital Datcom input deck of the model, from its XML")
    dk.add_argument("--out", required=True, help="the deck file to write")
    dk.add_argument("--dataset", choices=["independent", "reconstructed", "reconstructed-fortran"],
                    default="independent", help="the data set (default independent)")
    dx = sub.add_parser("datcom-xml", help="rewrite the generated Datcom block of the aerodynamics XML from the "
                                            "model's geometry (a checkout's aircraft/P1127/P1127-aerodynamics.xml)")
    dx.add_argument("--xml", default=None, help="the aerodynamics file (default the checkout's)")
    ls = sub.add_parser("lateral-sas", help="design the roll and yaw SAS on the model's lateral linear models and "
                                             "write its gains (a checkout's systems/P1127-lateral-sas.xml)")
    ls.add_argument("--xml", default=None, help="the file to write (default the checkout's)")
    fg = sub.add_parser("fg-aircraft", help="write the P.1127 as a FlightGear aircraft (P1127/ in FlightGear's "
                                            "layout) and print the folder to give fgfs as --fg-aircraft")
    fg.add_argument("--out", default=None, help="the folder (default ~/.local/share/pyanalysis/fg-aircraft)")
    args = ap.parse_args(argv)
    if args.command == "root":
        from .model.files import jsbsim_root
        print(jsbsim_root())
    elif args.command == "datcom-deck":
        from pathlib import Path
        out = Path(args.out)
        if out.is_dir():
            ap.error(f"--out {out}: is a folder, not a file")
        if not out.parent.is_dir():
            ap.error(f"--out {out}: its folder {out.parent} does not exist")
        from .datcom.digital import deck
        from .model.state import load_fdm
        out.write_text(deck(load_fdm(dataset=args.dataset)))
        print(f"wrote {out}")
    elif args.command == "datcom-xml":
        from .datcom.estimate import regenerate
        path, changed = regenerate(args.xml)
        print(f"{'rewrote' if changed else 'unchanged:'} {path}")
    elif args.command == "lateral-sas":
        from pathlib import Path
        from .handling.lateral_sas import LATERAL_SAS_XML, design, write_xml
        from .model.files import jsbsim_root
        from .model.state import load_fdm
        out = Path(args.xml) if args.xml else jsbsim_root() / LATERAL_SAS_XML
        if out.is_dir() or not out.parent.is_dir():
            ap.error(f"--xml {out}: {'is a folder' if out.is_dir() else 'its folder does not exist'}")
        print(f"wrote {write_xml(design(load_fdm()), out)}")
    elif args.command == "fg-aircraft":
        from .flightgear.aircraft import build
        print(build(args.out))
    else:
        print(__version__)
    return 0


if __name__ == "__main__":
    from .cli import run
    sys.exit(run(main, "python -m pyanalysis"))
