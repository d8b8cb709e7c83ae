"""The lateral-directional tables of a transition: ``lateral_derivatives.csv`` and
``lateral_roots.csv`` (their figure: :mod:`pyanalysis.report.lateral_figures`).

In the CSV contract of :mod:`pyanalysis.report.export` (``#`` unit lines above the
header, round-off written as 0, a ``point`` id that joins the files). The lateral
roots carry a ``plane`` column (``lateral``) and join ``roots.csv``'s
longitudinal rows as one table.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from ..fdm.lateral_linearize import LATERAL_UNITS
from .csvfile import write_csv

__all__ = ["LATERAL_DERIVATIVE_UNITS", "LATERAL_ROOT_UNITS", "lateral_derivative_table", "lateral_root_table",
           "write_lateral"]

_DERIVS = ("Yv", "Yp", "Yr", "Lv", "Lp", "Lr", "Nv", "Np", "Nr", "Yphi")

LATERAL_DERIVATIVE_UNITS = {
    "point": "id of the linearization point (as in derivatives.csv)",
    "V_kts": "kt", "source": "jsbsim (central differences of JSBSim's side force, rolling and yawing moments)",
    "frame": "body_cg (body axes, moments about the CG)",
    **{k: LATERAL_UNITS[k] for k in _DERIVS},
}
"""Column units of lateral_derivatives.csv: Y per unit mass, L and N primed with I_xz
(I_xz = 0 in this model, so L/I_x and N/I_z)."""

LATERAL_ROOT_UNITS = {
    "point": "id of the linearization point (as in derivatives.csv)",
    "V_kts": "kt", "source": "jsbsim", "plane": "lateral (state v, p, r, phi)",
    "re": "1/s", "im": "rad/s",
    "t_double_s": "s, time to double amplitude (unstable roots)",
    "t_half_s": "s, time to half amplitude (stable roots)", "period_s": "s (oscillatory roots)",
    "mode_name": "dutch_roll | roll_spiral_oscillation (from 40 kt, a pair by its shape: Dutch roll where its sideslip's yaw rate omega |beta| is at least the turn rate of its bank (g/V) |phi|) | roll_subsidence | spiral (the fastest and slowest real roots); below: roll | yaw, neutral_ before a root slower than 1e-3 1/s, _oscillation after a pair",
}
"""Column units of lateral_roots.csv."""


def lateral_derivative_table(points) -> pd.DataFrame:
    """lateral_derivatives.csv rows: one per (point, source).

    Parameters
    ----------
    points : sequence of pyanalysis.fdm.transition_flights.SamplePoint
    """
    rows = [{"point": p.point_id, "V_kts": p.V_kts, "source": source, "frame": "body_cg",
             **{k: getattr(ld, k) for k in _DERIVS}}
            for p in points for source, (ld, _) in p.lateral.items()]
    return pd.DataFrame(rows, columns=list(LATERAL_DERIVATIVE_UNITS))


def lateral_root_table(points) -> pd.DataFrame:
    """lateral_roots.csv rows: one per root, a complex pair as two rows of one mode.

    Parameters
    ----------
    points : sequence of pyanalysis.fdm.transition_flights.SamplePoint
    """
    rows = []
    for p in points:
        for source, (_, roots) in p.lateral.items():
            for lam, name in roots:
                re, im = float(lam.real), float(lam.imag)
                rows.append({"point": p.point_id, "V_kts": p.V_kts, "source": source, "plane": "lateral",
                             "re": re, "im": im,
                             "t_double_s": np.log(2) / re if re > 0 else np.nan,
                             "t_half_s": np.log(2) / -re if re < 0 else np.nan,
                             "period_s": 2 * np.pi / abs(im) if im else np.nan, "mode_name": name})
    return pd.DataFrame(rows, columns=list(LATERAL_ROOT_UNITS))


def write_lateral(points, out: Path | str, title: str) -> tuple[Path, Path]:
    """Write ``lateral_derivatives.csv`` and ``lateral_roots.csv`` into ``out``.

    Parameters
    ----------
    points : sequence of pyanalysis.fdm.transition_flights.SamplePoint
    out : path
        Output folder.
    title : str
        What the tables are of (data set and transition), for their title lines.
    """
    out = Path(out)
    d = write_csv(lateral_derivative_table(points), out / "lateral_derivatives.csv", LATERAL_DERIVATIVE_UNITS,
                  f"{title}: lateral-directional derivatives")
    r = write_csv(lateral_root_table(points), out / "lateral_roots.csv", LATERAL_ROOT_UNITS,
                  f"{title}: lateral-directional roots about the CG")
    return d, r
