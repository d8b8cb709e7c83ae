"""Bode plots of the linear models and stick and aileron doublets flown in JSBSim beside them.

Entry point for pyanalysis.cli.frequency_response; `python scripts/frequency_response.py --help` lists the options.
"""

import sys
from pathlib import Path

# This checkout's package, even beside an install from another checkout.
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from pyanalysis.cli.frequency_response import cli  # noqa: E402

if __name__ == "__main__":
    sys.exit(cli())
