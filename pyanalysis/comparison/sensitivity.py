"""What the estimated inputs cost: the comparison with Table I
(:func:`pyanalysis.comparison.closed_form_at_table1.closed_form_at_table1`) re-evaluated with each estimate
of ``docs/data-provenance.md`` at an end of its plausible range (:data:`ESTIMATES`).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pandas as pd

from ..model import AircraftData, nozzles_from_hover_balance, with_pitch_radius_of_gyration
from ..units import IN_PER_FT
from .closed_form_at_table1 import closed_form_at_table1

__all__ = ["ESTIMATES", "APP_A_TAIL_SPAN_IN", "sensitivity"]

def _with_weight(d: AircraftData, W: float) -> AircraftData:
    return replace(d, weight_lbf=W, mass_slug=d.mass_slug * W / d.weight_lbf)


def _with_prop(d: AircraftData, name: str, value: float) -> AircraftData:
    return replace(d, props={**d.props, name: value})


def _with_station(d: AircraftData, key: str, x_in: float) -> AircraftData:
    return replace(d, stations_in={**d.stations_in, key: x_in})


APP_A_TAIL_SPAN_IN = 0.61 * 264.42
"""The tail span App. A's downwash estimate implies [in]: b_H/b_v = .61 with the vortex
span b_v = 264.42 in (thesis App. A, "b_v = 264.42 in", "b_H/b_v = .61"). An
alternative reading of the tail area, inconsistent with its A_T = 3.26
(docs/data-provenance.md): a sensitivity case, not model data."""


def _with_tail_span(d: AircraftData, span_in: float) -> AircraftData:
    """The tailplane with another span at the model's chords (App. A: 67 in and 21 in):
    S_T = span (c_r + c_t) / 2."""
    mean_chord_in = 0.5 * (d.prop("geometry/htail-root-chord-in") + d.prop("geometry/htail-tip-chord-in"))
    return replace(d, S_T_ft2=span_in * mean_chord_in / IN_PER_FT**2)


ESTIMATES = {
    # +-500 lb: +1000 would put the weight above the 95 % hover limit (about 13,760 lb),
    # where the accelerating transition cannot start from a hover.
    "weight -500 lb": lambda d: _with_weight(d, d.weight_lbf - 500.0),
    "weight +500 lb": lambda d: _with_weight(d, d.weight_lbf + 500.0),
    # a fighter's k_y / (L/2) is 0.34-0.38 (docs/data-provenance.md)
    "I_yy with k_y = 0.34 L/2": lambda d: with_pitch_radius_of_gyration(d, 0.34),
    "I_yy with k_y = 0.38 L/2": lambda d: with_pitch_radius_of_gyration(d, 0.38),
    "hot thrust slope C5 = 0": lambda d: _with_prop(d, "propulsion/pegasus/thrust-hot-speed-slope-lbf_fps", 0.0),
    "hot thrust slope C5 = 2.37 (least squares)": lambda d: _with_prop(
        d, "propulsion/pegasus/thrust-hot-speed-slope-lbf_fps", 2.37),
    "nozzle spacing 40 in": lambda d: nozzles_from_hover_balance(d, 40.0),
    "nozzle spacing 60 in": lambda d: nozzles_from_hover_balance(d, 60.0),
    "intake 20 in further aft": lambda d: _with_station(d, "intake", d.stations_in["intake"] + 20.0),
    "tail area from App. A's b_H/b_v (49.3 ft^2)": lambda d: _with_tail_span(d, APP_A_TAIL_SPAN_IN),
    "tail a.c. 12 in forward": lambda d: _with_station(d, "tail_ac", d.stations_in["tail_ac"] - 12.0),
}
"""Each estimated input of docs/data-provenance.md at an end of its plausible range."""


def sensitivity(d: AircraftData, names=("Xu", "Zw", "Mq", "Xw", "Zu", "Mu", "Mw")) -> pd.DataFrame:
    """What each estimated input costs at the Table I rows.

    Parameters
    ----------
    d : AircraftData
    names : sequence of str
        Derivatives to report.

    Returns
    -------
    pandas.DataFrame
        Rows the estimates of :data:`ESTIMATES`, columns ``names``: the largest change
        over the Table I rows of each derivative (body axes, a.c.) when one estimate
        moves to an end of its range, relative to the derivative's largest magnitude
        over the rows (so that a derivative crossing zero, as M_w does, gives a
        meaningful figure).
    """
    base = closed_form_at_table1(d)
    out = {}
    for label, change in ESTIMATES.items():
        alt = closed_form_at_table1(change(d))
        out[label] = {k: float(np.max(np.abs(alt[f"{k}_b"] - base[f"{k}_b"])) / np.max(np.abs(base[f"{k}_b"])))
                      for k in names}
    return pd.DataFrame(out).T
