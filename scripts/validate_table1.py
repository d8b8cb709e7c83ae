"""Write docs/validation.md: the closed-form derivatives against Hawker Siddeley's Table I.

Entry point for pyanalysis.cli.validate_table1; `python scripts/validate_table1.py --help` lists the options.
"""

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
# This checkout's package, even beside an install from another checkout.
sys.path.insert(0, str(ROOT))

from pyanalysis.cli import run  # noqa: E402
from pyanalysis.cli.validate_table1 import PROG, main  # noqa: E402

if __name__ == "__main__":
    sys.exit(run(lambda: main(default_out=ROOT / "docs" / "validation.md"), PROG))
