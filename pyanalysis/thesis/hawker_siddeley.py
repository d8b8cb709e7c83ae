"""Hawker Siddeley's derivatives of the accelerating transition: the thesis's Table I.

Table I (GAM/AE/68-11, Sec. IV, "Hawker Siddeley Derivatives") gives Hawker
Siddeley's dimensional derivatives at 50-200 kt, in wind axes and, converted
by the thesis, in body axes, both about the wing-body aerodynamic centre. It is
transcribed as printed in ``data/table1_hawker_siddeley.csv`` (package data;
its header says how). It is the held-out test of the model: never a fit target.
"""

from __future__ import annotations

import csv
from functools import lru_cache
from importlib import resources

__all__ = ["load_table1", "table1_speeds_kts", "TABLE1_FILE"]

TABLE1_FILE = "table1_hawker_siddeley.csv"


def _open():
    return resources.files("pyanalysis.thesis").joinpath("data", TABLE1_FILE).open()


@lru_cache(maxsize=1)
def _table():
    import pandas as pd  # imported here: a flight that needs only the speeds need not pay for it

    with _open() as f:
        return pd.read_csv(f, comment="#")


def load_table1():
    """Table I as transcribed.

    Returns
    -------
    pandas.DataFrame
        One row per speed: ``V_kts`` [kt], ``alpha_deg`` [deg], the printed
        ``sin_alpha``, ``cos_alpha``, ``sin2_alpha``; wind-axis columns ``*_w``
        (``Xu_w ... Mq_w``) and body-axis columns ``*_b`` (``Xu_b ... Mw_b``);
        units 1/s for X, Z and M_q, 1/(ft s) for M_u, M_w; ``note``.
    """
    return _table().copy()


def table1_speeds_kts() -> tuple[float, ...]:
    """The airspeeds [kt] of Table I's rows (50, 75, ... 200)."""
    with _open() as f:
        rows = csv.DictReader(line for line in f if not line.startswith("#"))
        return tuple(float(r["V_kts"]) for r in rows)
