"""The package's exceptions, in one place.

Every error a user can cause (a state outside the model's range, a trim that
does not converge, a bad argument) is one of these; the command-line tools
turn them into one line on stderr and a non-zero exit (:mod:`pyanalysis.cli`).
"""

from __future__ import annotations

__all__ = ["ModelError", "TrimError"]


class ModelError(RuntimeError):
    """The JSBSim model could not be loaded, or a request of it is invalid."""


class TrimError(ModelError):
    """A trim did not converge; the message names the residuals and the limits hit."""
