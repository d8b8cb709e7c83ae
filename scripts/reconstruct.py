"""Reconstruct the thesis's lost data card from its reported accelerating transition.

Entry point for pyanalysis.cli.reconstruct; `python scripts/reconstruct.py --help` lists the options.
"""

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
# This checkout's package, even beside an install from another checkout.
sys.path.insert(0, str(ROOT))

from pyanalysis.cli import run  # noqa: E402
from pyanalysis.cli.reconstruct import PROG, main  # noqa: E402

if __name__ == "__main__":
    sys.exit(run(lambda: main(default_docs=ROOT / "docs"), PROG))
