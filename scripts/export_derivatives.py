"""The thesis's closed-form derivatives and roots along a transition, as CSV.

Entry point for pyanalysis.cli.export_derivatives; `python scripts/export_derivatives.py --help` lists the options.
"""

import sys
from pathlib import Path

# This checkout's package, even beside an install from another checkout.
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from pyanalysis.cli.export_derivatives import cli  # noqa: E402

if __name__ == "__main__":
    sys.exit(cli())
