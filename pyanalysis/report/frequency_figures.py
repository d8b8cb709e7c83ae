"""The figures of :mod:`pyanalysis.report.frequency`'s tables: ``bode.png`` and ``doublets.png``.

* :func:`bode_figure`: the Bode magnitude [dB] and phase [deg] against frequency [rad/s], a
  column per transfer (q per in of stick, p per unit of aileron), a line per speed;
* :func:`doublet_figure`: a doublet's response of JSBSim and of the linear model, side by
  side, a panel per speed and input.

Drawn in the project's style (:func:`pyanalysis.report.plots.styled`), saved and closed by
:func:`pyanalysis.report.plots.save_figure`.
This module imports matplotlib: the tools import it only when they draw.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.ticker import MaxNLocator, NullLocator

from .frequency import CHANNELS
from .plots import save_figure, styled

__all__ = ["bode_figure", "doublet_figure", "write_figures"]


def _speed_label(V_kts: float) -> str:
    return f"{V_kts:.0f} kt"


def _channels(table) -> list:
    seen = list(dict.fromkeys(zip(table["input"], table["output"])))
    return [c for c in CHANNELS if c in seen] + [c for c in seen if c not in CHANNELS]


def _label(channel) -> tuple:
    inp, out = channel
    return CHANNELS.get(channel, (f"{out} / {inp}", "output per input", inp, "input unit"))


@styled
def bode_figure(table, path: Path | str, title: str) -> Path:
    """The Bode plots: a column per transfer (magnitude above, phase below) against
    frequency, a line per speed.

    Parameters
    ----------
    table : pandas.DataFrame
        :func:`pyanalysis.report.frequency.frequency_table`.
    path : path
        The PNG to write.
    title : str
        The figure's title (names the data set and the transition).
    """
    channels = _channels(table)
    n = max(1, len(channels))
    fig, axes = plt.subplots(2, n, figsize=(5.0 * n, 6.0), sharex="col", squeeze=False)
    fig.subplots_adjust(left=0.08, right=0.98, bottom=0.09, top=0.88, wspace=0.25, hspace=0.12)  # no layout engine
    points = list(dict.fromkeys(table.point))
    for j, channel in enumerate(channels):
        label, unit, _, _ = _label(channel)
        mag_ax, ph_ax = axes[0, j], axes[1, j]
        g = table[(table["input"] == channel[0]) & (table["output"] == channel[1])]
        for i, point in enumerate(points):
            s = g[g.point == point]
            if not len(s):
                continue
            kw = dict(color=f"C{i % 10}", lw=1.2, label=_speed_label(s.V_kts.iloc[0]))
            mag_ax.semilogx(s.omega_rad_sec, s.magnitude_db, **kw)
            ph_ax.semilogx(s.omega_rad_sec, s.phase_deg, **kw)
        mag_ax.set_title(f"{label} ({unit})", y=1.0, pad=4.0)
        mag_ax.set_ylabel("Magnitude (dB)")
        ph_ax.set_ylabel("Phase (deg)")
        ph_ax.set_xlabel("Frequency \u03c9 (rad/s)")
        for ax in (mag_ax, ph_ax):
            # the decades only, and five ticks up the side: the log axis's 32 minor ticks
            # were most of the figure's drawing time
            ax.xaxis.set_minor_locator(NullLocator())
            ax.yaxis.set_major_locator(MaxNLocator(5))
            ax.grid(True, which="major", lw=0.4, alpha=0.5)
        mag_ax.legend(loc="best")
    fig.suptitle(title, fontsize=10)
    return save_figure(fig, path, dpi=100, pil_kwargs={"compress_level": 1})


_MODEL_STYLE = {"jsbsim": dict(color="k", lw=1.4, ls="-", label="JSBSim (nonlinear)"),
                "linear": dict(color="C3", lw=1.2, ls="--", label="linear model")}


@styled
def doublet_figure(table, path: Path | str, title: str) -> Path:
    """The doublets: a row per speed, a column per input, JSBSim's response and the
    linear model's against time.

    Parameters
    ----------
    table : pandas.DataFrame
        :func:`pyanalysis.report.frequency.doublet_table`.
    path : path
        The PNG to write.
    title : str
        The figure's title (names the data set and the transition).
    """
    channels = _channels(table)
    points = list(dict.fromkeys(table.point))
    rows, cols = max(1, len(points)), max(1, len(channels))
    fig, axes = plt.subplots(rows, cols, figsize=(5.0 * cols, 2.4 * rows + 0.8), sharex=True, squeeze=False)
    fig.subplots_adjust(left=0.09, right=0.98, bottom=0.08 * 3 / (rows + 1), top=1.0 - 0.35 / (2.4 * rows + 0.8) - 0.04,
                        wspace=0.25, hspace=0.45)
    for i, point in enumerate(points):
        for j, channel in enumerate(channels):
            ax = axes[i, j]
            g = table[(table.point == point) & (table["input"] == channel[0]) & (table["output"] == channel[1])]
            label, _, short, in_unit = _label(channel)
            out = channel[1].split("_")[0]
            if not len(g):
                ax.text(0.5, 0.5, "no data", ha="center", va="center", transform=ax.transAxes)
                continue
            for model, style in _MODEL_STYLE.items():
                m = g[g.model == model]
                ax.plot(m.t_s, m.output_value, **style)
            u = g[g.model == "linear"]
            amplitude = float(np.max(np.abs(u.input_value)))
            ax.axhline(0.0, color="0.6", lw=0.6)
            ax.xaxis.set_major_locator(MaxNLocator(6))
            ax.yaxis.set_major_locator(MaxNLocator(5))
            ax.set_title(f"{_speed_label(g.V_kts.iloc[0])}: {short} doublet \u00b1{amplitude:g} {in_unit}, {out}",
                         y=1.0, pad=4.0)
            ax.set_ylabel(f"{out} (rad/s)")
            if i == rows - 1:
                ax.set_xlabel("t (s)")
            if i == 0 and j == 0:
                ax.legend(loc="best")
    fig.suptitle(title, fontsize=10)
    return save_figure(fig, path, dpi=100, pil_kwargs={"compress_level": 1})


def write_figures(frequency, doublets, out: Path | str, title: str) -> list:
    """Draw ``bode.png`` and ``doublets.png`` into ``out/figures``.

    Parameters
    ----------
    frequency : pandas.DataFrame
        :func:`pyanalysis.report.frequency.frequency_table`.
    doublets : pandas.DataFrame
        :func:`pyanalysis.report.frequency.doublet_table`.
    out : path
        The output folder.
    title : str
        What the results are of (data set, transition), for the figures' titles.

    Returns
    -------
    list of pathlib.Path
        The two PNG files.
    """
    out = Path(out)
    return [bode_figure(frequency, out / "figures" / "bode.png", f"{title}: Bode plots of the linear models"),
            doublet_figure(doublets, out / "figures" / "doublets.png",
                           f"{title}: doublets, JSBSim against the linear model")]
