"""The accelerating transition flown in JSBSim, linearized, against the thesis.

Entry point for pyanalysis.cli.accel_transition; `python scripts/accel_transition.py --help` lists the options.
"""

import sys
from pathlib import Path

# This checkout's package, even beside an install from another checkout.
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from pyanalysis.cli.accel_transition import cli  # noqa: E402

if __name__ == "__main__":
    sys.exit(cli())
