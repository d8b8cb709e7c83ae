"""Physical constants and unit conversions, each typed once.

The P.1127's own numbers are not here: they live in the JSBSim XML
(:mod:`pyanalysis.model`). These are the physics and unit facts the
analysis needs besides.
"""

from __future__ import annotations

__all__ = ["G_FPS2", "KTS_TO_FPS", "IN_PER_FT"]

G_FPS2 = 32.174
"""Standard gravity [ft/s^2] (9.80665 m/s^2). The thesis's programs use 32.2."""

KTS_TO_FPS = 1852.0 / 3600.0 / 0.3048
"""Knots to ft/s (1 kt = 1852/3600 m/s, 1 ft = 0.3048 m): 1.68781 ft/s."""

IN_PER_FT = 12.0
"""Inches per foot (stations are in inches, arms in feet)."""
