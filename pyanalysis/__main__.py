"""``python -m pyanalysis``: facts about the installed package for shell use.

``python -m pyanalysis root`` prints the JSBSim root of the shipped model, so that
the ``jsbsim`` command line can fly it from anywhere::

    jsbsim --root "$(python -m pyanalysis root)" --script scripts/accel_transition.xml
"""

from __future__ import annotations

import argparse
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
    sub = ap.add_subparsers(dest="command", required=True, parser_class=argparse.ArgumentParser)
    sub.add_parser("root", help="print the JSBSim root directory of the model (for jsbsim --root)")
    sub.add_parser("version", help="print the package version")
    args = ap.parse_args(argv)
    if args.command == "root":
        from .model.files import jsbsim_root
        print(jsbsim_root())
    else:
        print(__version__)
    return 0


if __name__ == "__main__":
    from .cli import run
    sys.exit(run(main, "python -m pyanalysis"))
