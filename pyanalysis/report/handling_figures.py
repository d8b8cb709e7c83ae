"""``handling_qualities.png``: the modes along both transitions against MIL-F-8785C's level
boundaries (:func:`hq_figure`), for ``handling_qualities.csv``'s rows; the page and README
block around it: :mod:`pyanalysis.report.handling_page`. This module imports matplotlib: the
tools import it only when they draw.
"""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from .plots import save_figure

__all__ = ["hq_figure"]

_PANELS = (  # criterion, label, axis range, (lo, hi) of Levels 1, 2, 3 (the clauses' limits, clipped to the axis)
    ("MIL-F-8785C 3.2.2.1.2 zeta_sp (-)", "short-period damping \u03b6_sp", (-0.5, 2.5),
     ((0.35, 1.30), (0.25, 2.0), (0.15, 2.5))),
    ("MIL-F-8785C 3.2.2.1.1 omega_nsp (rad/s)", "short period \u03c9_nsp (rad/s)", (0.0, 8.0),
     ((0.87, 8.0), (0.6, 8.0), (0.6, 8.0))),
    ("MIL-F-8785C 3.2.1.2 zeta_p (-)", "phugoid damping \u03b6_p", (-1.0, 1.5),
     ((0.04, 1.5), (0.0, 1.5), (-1.0, 1.5))),
    ("MIL-F-8785C 3.2.1.1 T2 (s), time to double of an aperiodic divergence",
     "divergence rate ln2/T2 (1/s)", (-0.05, 0.3), ((-0.05, 0.0), (-0.05, 0.0), (-0.05, math.log(2) / 6.0))),
)

_LATERAL_PANELS = (  # as _PANELS: MIL-F-8785C 3.3.1 on JSBSim's lateral model, levels from V_con only
    ("MIL-F-8785C 3.3.1.1 zeta_d (-)", "Dutch roll damping \u03b6_d", (-0.5, 1.0),
     ((0.08, 1.0), (0.02, 1.0), (0.0, 1.0))),
    ("MIL-F-8785C 3.3.1.1 omega_nd (rad/s)", "Dutch roll \u03c9_nd (rad/s)", (0.0, 4.0),
     ((1.0, 4.0), (0.4, 4.0), (0.4, 4.0))),
    ("MIL-F-8785C 3.3.1.2 tau_R (s), roll-mode time constant", "roll-mode time constant \u03c4_R (s)", (0.0, 12.0),
     ((0.0, 1.0), (0.0, 1.4), (0.0, 10.0))),
    ("MIL-F-8785C 3.3.1.3 T2 (s), time to double of the spiral (bank)", "spiral divergence rate ln2/T2 (1/s)",
     (-0.05, 0.3), ((-0.05, math.log(2) / 12.0), (-0.05, math.log(2) / 8.0), (-0.05, math.log(2) / 4.0))),
)


def hq_figure(table: pd.DataFrame, path: Path | str, source: str = "jsbsim") -> Path:
    """The modes along both transitions against MIL-F-8785C's level boundaries.

    Parameters
    ----------
    table : pandas.DataFrame
        handling_qualities.csv rows of one or both transitions.
    path : path
        The PNG.
    source : str
        Whose derivatives.

    Returns
    -------
    pathlib.Path
    """
    transitions = [t for t in ("accelerating", "nonaccelerating") if t in set(table.transition)]
    fig, axes = plt.subplots(2 * len(transitions), len(_PANELS), figsize=(13, 6.0 * len(transitions)), squeeze=False)
    shades = ("#d8efd8", "#f6efcf", "#f6d9d0")
    for k, name in enumerate(transitions):
        t = table[(table.transition == name) & (table.source == source)]
        for row, panels, loops in ((axes[2 * k], _PANELS, (False, True)), (axes[2 * k + 1], _LATERAL_PANELS, (False,))):
            for ax, (criterion, label, (y0, y1), bands) in zip(row, panels):
                # The level bands only over the speeds where the clause gives a level (issue 27,
                # item 8: they were drawn where none applies, the lateral clauses below V_con).
                judged = t[(t.criterion == criterion) & t["level"].notna()].V_kts.to_numpy(dtype=float)
                if judged.size:
                    span = [judged.min(), judged.max()]
                    if span[1] - span[0] < 1.0:  # one speed (the lateral clauses: V_con only): a strip there
                        pad = 0.015 * float(np.ptp(t.V_kts.to_numpy(dtype=float)) or 100.0)
                        span = [span[0] - pad, span[1] + pad]
                        ax.text(0.98, 0.96, f"a level at {judged.min():.0f} kt (V_con) only", transform=ax.transAxes,
                                ha="right", va="top", fontsize="x-small", color="0.3")
                    ax.fill_between(span, y0, y1, color="0.88", zorder=0, lw=0, label="worse than Level 3")
                    for (lo, hi), colour, level in zip(reversed(bands), reversed(shades), (3, 2, 1)):
                        ax.fill_between(span, lo, hi, color=colour, zorder=0, lw=0, label=f"Level {level}")
                else:
                    ax.text(0.5, 0.5, "no level applies", transform=ax.transAxes, ha="center", color="0.4")
                for sas, style in ((False, dict(marker="o", ls="", mfc="none", color="0.35", label="open loop")),
                                   (True, dict(marker=".", ls="-", color="C0", label="with SAS"))):
                    if sas not in loops:
                        continue
                    rows = t[(t.criterion == criterion) & (t.sas == sas)].sort_values("V_kts")
                    v = rows.value.to_numpy(dtype=float)
                    if "T2" in criterion:
                        v = np.where(np.isinf(v), 0.0, math.log(2) / v)
                    ax.plot(rows.V_kts, np.clip(v, y0, y1), ms=4, **style)  # off-scale values on the edge
                ax.set_ylim(y0, y1)
                ax.set_title(f"{name}:\n{label}", fontsize=8.5)  # two lines: one was cut at the figure's edge
                ax.set_xlabel("Airspeed V (kt)")
    axes[0][0].legend(fontsize="x-small", loc="upper right")
    fig.suptitle("MIL-F-8785C Category C, Class IV, JSBSim's derivatives, open loop and with the pitch SAS: longitudinal "
                 "(below V_con standing in for MIL-F-83300,\nnot found) and lateral-directional (3.3.1: levels from "
                 "V_con only; the pitch SAS leaves the lateral model as it is). Off-scale values on the edge; "
                 "ln2/T2 = 0: no divergence", fontsize=9)
    fig.tight_layout()
    return save_figure(fig, path, dpi=100)
