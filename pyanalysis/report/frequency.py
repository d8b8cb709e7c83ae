"""Frequency responses and doublets of the linear models beside the nonlinear FDM: tables and figures.

* ``frequency_response.csv`` and ``bode.png``: the Bode magnitude [dB] and phase [deg]
  against frequency [rad/s] of each transfer it is given (q per in of stick, p per unit of
  aileron at chosen speeds: :func:`frequency_table`, :func:`bode_figure`);
* ``doublets.csv`` and ``doublets.png``: a doublet's response of JSBSim and of the linear
  model, side by side, a panel per speed and input (:func:`doublet_table`,
  :func:`doublet_figure`).

It evaluates and formats the systems and histories it is given (python-control's
``frequency_response``) and flies nothing: the histories are
:func:`pyanalysis.fdm.responses.doublet_response`'s and
:func:`~pyanalysis.fdm.responses.linear_doublet_response`'s. In the CSV contract of
:mod:`pyanalysis.report.csvfile` (``#`` unit lines, round-off as 0, a ``point`` id that joins
``linear_models.csv``). The figures are drawn as :mod:`pyanalysis.report.lateral_tables`'s: pyplot
imported when one is drawn, the project's style inside :func:`matplotlib.rc_context`, saved
and closed by :func:`pyanalysis.report.plots.save_figure`.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .csvfile import write_csv
from ..errors import InputError

if TYPE_CHECKING:  # pandas is imported where a table is made
    import pandas as pd

__all__ = ["CHANNELS", "FREQUENCY_UNITS", "DOUBLET_UNITS", "PEAK_UNITS", "frequency_table", "doublet_table",
           "doublet_peaks", "bode_figure", "doublet_figure", "write_frequency"]

CHANNELS = {("stick_in", "q_rad_sec"): ("q / stick", "rad/s per in", "stick", "in"),
            ("aileron_norm", "p_rad_sec"): ("p / aileron", "rad/s per unit", "aileron", "(normalized)"),
            ("rudder_norm", "r_rad_sec"): ("r / rudder", "rad/s per unit", "rudder", "(normalized)")}
"""(input, output) -> the transfer's label, its unit, the input's short name and unit, for
the figures' titles and labels (inputs and outputs as the linear models name them)."""

FREQUENCY_UNITS = {
    "point": "id of the linearization point (as in linear_models.csv)",
    "V_kts": "kt (the point's true airspeed)",
    "input": "stick_in (in, positive forward) | aileron_norm (fcs/aileron-cmd-norm, -1 to 1, positive right roll)",
    "output": "q_rad_sec (pitch rate, rad/s) | p_rad_sec (roll rate, rad/s), body axes",
    "omega_rad_sec": "rad/s",
    "magnitude_db": "dB: 20 log10 |output/input|, of rad/s per in (q/stick_in) or rad/s per unit (p/aileron_norm)",
    "phase_deg": "deg, unwrapped along frequency from its value in (-180, 180] at the lowest frequency "
                 "(an unstable pole turns it up by 90 deg where a stable one turns it down)",
}
"""Column units of frequency_response.csv."""

DOUBLET_UNITS = {
    "point": FREQUENCY_UNITS["point"], "V_kts": FREQUENCY_UNITS["V_kts"], "input": FREQUENCY_UNITS["input"],
    "model": "jsbsim (the nonlinear FDM: the doublet's flight minus the undisturbed one, stick fixed, holds off) | "
             "linear (the point's linear model, the same doublet held over each frame)",
    "t_s": "s from the doublet's start",
    "input_value": "the input's perturbation from the point's: in (stick_in) | normalized (aileron_norm); "
                   "JSBSim's rows read back from its FCS",
    "output": FREQUENCY_UNITS["output"],
    "output_value": "rad/s, the output's perturbation from the undisturbed flight",
}
"""Column units of doublets.csv."""

PEAK_UNITS = {
    "point": FREQUENCY_UNITS["point"], "V_kts": FREQUENCY_UNITS["V_kts"], "input": FREQUENCY_UNITS["input"],
    "output": FREQUENCY_UNITS["output"],
    "peak_jsbsim": "rad/s, the output's largest excursion (signed) over the record, JSBSim",
    "peak_linear": "rad/s, the same of the linear model",
    "t_peak_jsbsim_s": "s, when JSBSim's peak is reached",
    "difference_pct": "%, (|peak_jsbsim| - |peak_linear|) / |peak_linear|: JSBSim's peak larger where positive",
}
"""Columns of :func:`doublet_peaks`."""


def frequency_table(transfers, omega) -> "pd.DataFrame":
    """frequency_response.csv rows: each transfer's magnitude and phase at each frequency.

    Parameters
    ----------
    transfers : sequence of dict
        Each with ``point``, ``V_kts`` [kt], ``input``, ``output`` (names) and ``system``, a
        single-input, single-output python-control system (``control.StateSpace`` or
        ``TransferFunction``), continuous time, from ``input`` to ``output``.
    omega : array_like
        Frequencies [rad/s], increasing.

    Returns
    -------
    pandas.DataFrame
        Columns :data:`FREQUENCY_UNITS`: 20 log10 |G(j omega)| [dB] and the phase of
        G(j omega) [deg], one row per transfer and frequency.

    Notes
    -----
    The phase is unwrapped along frequency (``numpy.unwrap``: no jump over 180 deg between
    neighbouring frequencies) from its principal value, in (-180, 180], at the lowest
    frequency: a lag that grows past 180 deg is drawn as it grows (-270 deg for three
    poles), not folded back. An unstable pole adds +90 deg of phase across its frequency
    where a stable one takes 90 deg away, so two models with the same high-frequency
    behaviour (q per in of stick, a negative gain over s) may end 360 deg apart, one with
    an unstable pair below. Frequencies must be dense enough that the phase moves less
    than 180 deg between neighbours (a lightly damped pair needs several points across
    its resonance).
    """
    import control
    import pandas as pd

    omega = np.asarray(omega, dtype=float)
    if omega.ndim != 1 or not len(omega) or np.any(omega <= 0) or np.any(np.diff(omega) <= 0):
        raise InputError("frequencies must be positive and increasing")
    frames = []
    for tr in transfers:
        sys = tr["system"]
        if sys.ninputs != 1 or sys.noutputs != 1:
            raise InputError(f"{tr['output']}/{tr['input']}: not a single-input, single-output system")
        g = np.asarray(control.frequency_response(sys, omega).complex, dtype=complex).reshape(-1)
        phase = np.unwrap(np.angle(g))  # from the principal value at the first frequency
        with np.errstate(divide="ignore"):
            mag = 20.0 * np.log10(np.abs(g))
        frames.append(pd.DataFrame({"point": tr["point"], "V_kts": float(tr["V_kts"]), "input": tr["input"],
                                    "output": tr["output"], "omega_rad_sec": omega, "magnitude_db": mag,
                                    "phase_deg": np.degrees(phase)}))
    return pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(columns=list(FREQUENCY_UNITS))


def doublet_table(doublets) -> "pd.DataFrame":
    """doublets.csv rows: JSBSim's and the linear model's response, one row per model and time.

    Parameters
    ----------
    doublets : sequence of dict
        Each with ``point``, ``V_kts`` [kt], ``input``, ``output`` (names), ``t`` [s],
        ``u_jsbsim`` and ``u_linear`` (the input's perturbation at each time, in its unit:
        what JSBSim applied, what the linear model was given), ``jsbsim`` and ``linear``
        (the output's perturbation at each time, in its unit).

    Returns
    -------
    pandas.DataFrame
        Columns :data:`DOUBLET_UNITS`.
    """
    import pandas as pd

    frames = []
    for d in doublets:
        t = np.asarray(d["t"], dtype=float)
        for model in ("jsbsim", "linear"):
            frames.append(pd.DataFrame({"point": d["point"], "V_kts": float(d["V_kts"]), "input": d["input"],
                                        "model": model, "t_s": t, "input_value": np.asarray(d[f"u_{model}"], float),
                                        "output": d["output"], "output_value": np.asarray(d[model], float)}))
    return pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(columns=list(DOUBLET_UNITS))


def doublet_peaks(table: "pd.DataFrame") -> "pd.DataFrame":
    """Each doublet's peak, JSBSim against the linear model.

    Parameters
    ----------
    table : pandas.DataFrame
        :func:`doublet_table` (or doublets.csv read back).

    Returns
    -------
    pandas.DataFrame
        Columns :data:`PEAK_UNITS`: the output's largest excursion of each model, signed (the
        value at the largest magnitude), and their magnitudes' difference relative to the linear one [%].
    """
    import pandas as pd

    rows = []
    for (point, inp, out), g in table.groupby(["point", "input", "output"], sort=False):
        peak = {}
        for model in ("jsbsim", "linear"):
            m = g[g.model == model]
            i = int(np.argmax(np.abs(m.output_value.to_numpy())))
            peak[model] = (float(m.output_value.iloc[i]), float(m.t_s.iloc[i]))
        (pj, tj), (pl, _) = peak["jsbsim"], peak["linear"]
        rows.append({"point": point, "V_kts": float(g.V_kts.iloc[0]), "input": inp, "output": out,
                     "peak_jsbsim": pj, "peak_linear": pl, "t_peak_jsbsim_s": tj,
                     "difference_pct": 100.0 * (abs(pj) - abs(pl)) / abs(pl)})
    return pd.DataFrame(rows, columns=list(PEAK_UNITS))


def _speed_label(V_kts: float) -> str:
    return f"{V_kts:.0f} kt"


def _channels(table) -> list:
    seen = list(dict.fromkeys(zip(table["input"], table["output"])))
    return [c for c in CHANNELS if c in seen] + [c for c in seen if c not in CHANNELS]


def _label(channel) -> tuple:
    inp, out = channel
    return CHANNELS.get(channel, (f"{out} / {inp}", "output per input", inp, "input unit"))


def _in_style(draw, *args) -> Path:
    """``draw(plt, *args)`` inside the project's figure style (:data:`pyanalysis.report.plots.STYLE`):
    matplotlib and the figures' module imported here, when a figure is drawn."""
    import matplotlib
    import matplotlib.pyplot as plt

    from .plots import STYLE
    with matplotlib.rc_context(STYLE):
        return draw(plt, *args)


def bode_figure(table: "pd.DataFrame", path: Path | str, title: str) -> Path:
    """The Bode plots: a column per transfer (magnitude above, phase below) against
    frequency, a line per speed.

    Parameters
    ----------
    table : pandas.DataFrame
        :func:`frequency_table`.
    path : path
        The PNG to write.
    title : str
        The figure's title (names the data set and the transition).
    """
    return _in_style(_bode_figure, table, path, title)


def _bode_figure(plt, table, path, title):
    from matplotlib.ticker import MaxNLocator, NullLocator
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
    from .plots import save_figure
    return save_figure(fig, path, dpi=100, pil_kwargs={"compress_level": 1})


def doublet_figure(table: "pd.DataFrame", path: Path | str, title: str) -> Path:
    """The doublets: a row per speed, a column per input, JSBSim's response and the
    linear model's against time.

    Parameters
    ----------
    table : pandas.DataFrame
        :func:`doublet_table`.
    path : path
        The PNG to write.
    title : str
        The figure's title (names the data set and the transition).
    """
    return _in_style(_doublet_figure, table, path, title)


_MODEL_STYLE = {"jsbsim": dict(color="k", lw=1.4, ls="-", label="JSBSim (nonlinear)"),
                "linear": dict(color="C3", lw=1.2, ls="--", label="linear model")}


def _doublet_figure(plt, table, path, title):
    from matplotlib.ticker import MaxNLocator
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
    from .plots import save_figure
    return save_figure(fig, path, dpi=100, pil_kwargs={"compress_level": 1})


def write_frequency(frequency: "pd.DataFrame", doublets: "pd.DataFrame", out: Path | str, title: str,
                    figures: bool = True) -> list:
    """Write ``frequency_response.csv`` and ``doublets.csv`` into ``out``, and with ``figures``
    ``bode.png`` and ``doublets.png`` into ``out/figures``.

    Parameters
    ----------
    frequency : pandas.DataFrame
        :func:`frequency_table`.
    doublets : pandas.DataFrame
        :func:`doublet_table`.
    out : path
        The output folder.
    title : str
        What the results are of (data set, transition), for the files' titles.
    figures : bool
        Draw the figures too.

    Returns
    -------
    list of pathlib.Path
        The files written.
    """
    out = Path(out)
    files = [write_csv(frequency, out / "frequency_response.csv", FREQUENCY_UNITS,
                       f"{title}: frequency responses of the linear models (body axes about the CG, stick fixed)"),
             write_csv(doublets, out / "doublets.csv", DOUBLET_UNITS,
                       f"{title}: doublets, the nonlinear FDM and the linear model")]
    if figures:
        files.append(bode_figure(frequency, out / "figures" / "bode.png", f"{title}: Bode plots of the linear models"))
        files.append(doublet_figure(doublets, out / "figures" / "doublets.png",
                                    f"{title}: doublets, JSBSim against the linear model"))
    return files
