"""Trim the P.1127 in the hover at 500 ft in JSBSim, then fly with the attitude hold.

Entry point for pyanalysis.cli.hover; `python scripts/hover.py --help` lists the options.
"""

import sys
from pathlib import Path

# This checkout's package, even beside an install from another checkout.
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from pyanalysis.cli.hover import cli  # noqa: E402

if __name__ == "__main__":
    sys.exit(cli())
