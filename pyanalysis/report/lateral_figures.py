"""The figure of a transition's lateral-directional roots, ``figures/lateral_roots.png``.

Drawn from ``lateral_roots.csv``'s table (:func:`pyanalysis.report.lateral_tables.lateral_root_table`)
in the conventions of :mod:`pyanalysis.report.plots`: its style (:func:`~pyanalysis.report.plots.styled`),
fixed margins, fixed legend places, saved by
:func:`pyanalysis.report.plots.save_figure`. Only the tools drawing figures import this module
(the tables' :mod:`pyanalysis.report.lateral_tables` does not), so the tables import without
matplotlib.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import pandas as pd

from .plots import save_figure, styled

__all__ = ["lateral_roots_figure"]

_COLORS = {"dutch_roll": "C0", "roll_spiral_oscillation": "C3", "roll_subsidence": "C1", "spiral": "C2"}


@styled
def lateral_roots_figure(roots: pd.DataFrame, path: Path | str, title: str) -> Path:
    """The lateral roots along a transition: real parts and the oscillatory modes' frequency
    against airspeed, with time to double of the most unstable root.

    Parameters
    ----------
    roots : pandas.DataFrame
        :func:`pyanalysis.report.lateral_tables.lateral_root_table`.
    path : path
        The PNG to write.
    title : str
        The figure's title (names the data set and the transition).
    """
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    fig.subplots_adjust(left=0.08, right=0.98, bottom=0.13, top=0.84, wspace=0.25)  # no layout engine: cheaper
    roots = roots[roots.im >= 0]
    groups = [(m, roots[roots["mode_name"] == m], "o", c, m.replace("_", " ")) for m, c in _COLORS.items()]
    groups.append(("low", roots[~roots["mode_name"].isin(list(_COLORS))], "x", "0.4", "below 40 kt (roll, yaw modes)"))
    for _, g, marker, color, label in groups:
        if len(g):
            ax1.plot(g.V_kts, g.re, marker, color=color, ms=4, label=label)
        osc = g[g.im > 0]
        if len(osc):
            ax2.plot(osc.V_kts, osc.im, marker, color=color, ms=4, label=label)
    ax1.axhline(0.0, color="k", lw=0.8)
    ax1.set_xlabel("Airspeed V (kt)")
    ax1.set_ylabel("Real part (1/s; > 0 unstable)")
    ax1.legend(fontsize=7, loc="lower left")  # a fixed place: "best" searches every point
    ax1.set_title("lateral roots: real parts")
    ax2.set_xlabel("Airspeed V (kt)")
    ax2.set_ylabel("Damped frequency (rad/s)")
    ax2.set_title("oscillatory lateral modes")
    if ax2.has_data():
        ax2.legend(fontsize=7, loc="upper left")
    fig.suptitle(title, fontsize=10)
    return save_figure(fig, path, dpi=100, pil_kwargs={"compress_level": 1})
