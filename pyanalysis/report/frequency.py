"""Frequency responses and doublets of the linear models beside the nonlinear FDM: the tables
(their figures: :mod:`pyanalysis.report.frequency_figures`).

* ``frequency_response.csv``: the Bode magnitude [dB] and phase [deg] against frequency
  [rad/s] of each transfer it is given (q per in of stick, p per unit of aileron at chosen
  speeds: :func:`frequency_table`);
* ``doublets.csv``: a doublet's response of JSBSim and of the linear model, side by side
  (:func:`doublet_table`, :func:`doublet_peaks`).

It evaluates and formats the systems and histories it is given (python-control's
``frequency_response``) and flies nothing: the histories are
:func:`pyanalysis.fdm.responses.doublet_response`'s and
:func:`~pyanalysis.fdm.responses.linear_doublet_response`'s. In the CSV contract of
:mod:`pyanalysis.report.csvfile` (``#`` unit lines, round-off as 0, a ``point`` id that joins
``linear_models.csv``).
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
           "doublet_peaks", "write_frequency"]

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


def write_frequency(frequency: "pd.DataFrame", doublets: "pd.DataFrame", out: Path | str, title: str) -> list:
    """Write ``frequency_response.csv`` and ``doublets.csv`` into ``out`` (their figures:
    :func:`pyanalysis.report.frequency_figures.write_figures`).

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

    Returns
    -------
    list of pathlib.Path
        The files written.
    """
    out = Path(out)
    return [write_csv(frequency, out / "frequency_response.csv", FREQUENCY_UNITS,
                      f"{title}: frequency responses of the linear models (body axes about the CG, stick fixed)"),
            write_csv(doublets, out / "doublets.csv", DOUBLET_UNITS,
                      f"{title}: doublets, the nonlinear FDM and the linear model")]
