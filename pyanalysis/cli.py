"""Command-line plumbing shared by the scripts: one-line errors, exit codes.

Bad arguments exit 2 with one line (``prog: error: ...``), never a usage dump
or a traceback; a model error (a trim that does not converge, a state outside
the model's range) exits 1 with one line naming it.
"""

from __future__ import annotations

import argparse
import math
import sys

from .model import ModelError
from .trim import TrimError

__all__ = ["OneLineParser", "positive", "run"]


class OneLineParser(argparse.ArgumentParser):
    """argparse with a one-line error and exit code 2."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message}\n")


def positive(name: str):
    """An argparse type: a float > 0, with a one-line error naming the option."""
    def parse(text):
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be a number, got {text!r}")
        if not (v > 0 and math.isfinite(v)):
            raise argparse.ArgumentTypeError(f"{name} must be a positive finite number, got {text}")
        return v
    return parse


def run(main, prog: str) -> int:
    """Call ``main()``; model and trim errors become one line on stderr and exit code 1."""
    try:
        return main()
    except (ModelError, TrimError) as e:
        print(f"{prog}: {e}", file=sys.stderr)
        return 1
    except OSError as e:  # an output folder that cannot be written, say
        print(f"{prog}: {e.strerror or e}: {e.filename or ''}".rstrip(": "), file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"{prog}: interrupted", file=sys.stderr)
        return 130
