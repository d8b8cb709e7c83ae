"""Writing the project's CSV files: ``#`` lines with the title and each column's unit, then the
table; round-off written as 0. One module, so that every table's writer (the longitudinal
:mod:`pyanalysis.report.export`, the lateral :mod:`pyanalysis.report.lateral_tables`) uses it.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # pandas is imported where a table is made, not on import
    import pandas as pd

__all__ = ["ROUND_OFF", "ROUND_OFF_ABS", "OUTLIER_FACTOR", "round_off_scale", "units_for", "check_writable",
           "write_csv"]

ROUND_OFF = 1e-9
"""Values smaller than this fraction of their column's largest magnitude are
written as 0: the noise of the central differences (about 1e-9 of a column's
scale: steps of 1e-2 ft/s on forces of 1e4 lbf known to 1e-12) and of sums that
cancel."""

ROUND_OFF_ABS = 1e-12
"""Values smaller than this in magnitude are written as 0 whatever their column
(a column that is round-off throughout, such as the steady transition's climb
angle, 1e-14 deg): no physical quantity of these tables is that small."""


def units_for(df: "pd.DataFrame", units: dict) -> dict:
    """``units`` with the ``source`` column's description naming only the sources present.

    Parameters
    ----------
    df : pandas.DataFrame
        A derivatives.csv or roots.csv frame.
    units : dict
        :data:`UNITS` or :data:`ROOT_UNITS`.
    """
    out = dict(units)
    if "source" in df.columns and len(df):
        present = [s for s in ("jsbsim", "closed_form", "fglinearization", "hawker_siddeley")
                   if s in set(df["source"])]
        described = {s.split(" (")[0].strip(): s for s in units["source"].split(" | ")}
        out["source"] = " | ".join(described.get(s, s) for s in present)
        if "hawker_siddeley" not in present:  # no word of rows the file does not have
            out = {k: re.sub(r"; hawker_siddeley rows:.*$| \(empty for hawker_siddeley[^)]*\)", "", v)
                   for k, v in out.items()}
    return out


OUTLIER_FACTOR = 1e6
"""A value more than this times its column's median magnitude is no scale for the column's
round-off (a departed flight's 1e105 ft, say): it is written as it is, and the rest keep
theirs (issue 21, D2)."""


def round_off_scale(v: np.ndarray) -> float:
    """The magnitude a column's round-off is judged against: its largest finite magnitude,
    leaving out values beyond :data:`OUTLIER_FACTOR` times the median of its nonzero ones.

    Parameters
    ----------
    v : numpy.ndarray
        The column's values.
    """
    a = np.abs(v[np.isfinite(v)])  # inf (a stable mode's time to double) is no scale
    a = a[a > 0]
    if not a.size:
        return 0.0
    return float(np.max(a[a <= OUTLIER_FACTOR * np.median(a)]))


def _clean(df: "pd.DataFrame") -> "pd.DataFrame":
    """-0 and round-off (below :data:`ROUND_OFF` of the column's largest magnitude, or
    :data:`ROUND_OFF_ABS`) as 0."""
    import pandas as pd  # here: a tool checks its output folder (check_writable) before it pays for pandas
    out = df.copy()
    for col in out.columns:
        if pd.api.types.is_float_dtype(out[col]):
            v = out[col].to_numpy(dtype=float)
            scale = round_off_scale(v)
            v = np.where(np.abs(v) <= max(ROUND_OFF * scale, ROUND_OFF_ABS), 0.0, v) + 0.0  # -0.0 -> 0.0
            out[col] = v
    return out


def check_writable(path: Path | str) -> Path:
    """Check, before any work, that ``path`` is (or can be made) a writable folder.

    Parameters
    ----------
    path : path
        Output folder; created if missing.

    Raises
    ------
    OSError
        With the path and the reason, if it is a file or cannot be created or written.
    """
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise NotADirectoryError(20, "not a folder", str(path))
    path.mkdir(parents=True, exist_ok=True)
    probe = path / ".write-test"
    probe.write_text("")
    probe.unlink()
    return path


def write_csv(df: "pd.DataFrame", path: Path | str, units: dict, title: str, notes: tuple = ()) -> Path:
    """Write ``df`` with ``#`` lines giving the title, each column's unit and notes.

    Parameters
    ----------
    df : pandas.DataFrame
    path : path
    units : dict
        Column -> unit (or description); every column of ``df`` must have one.
    title : str
    notes : tuple of str
        Further ``#`` lines.

    Raises
    ------
    ValueError
        If a column has no unit.
    """
    missing = [c for c in df.columns if c not in units]
    if missing:
        raise ValueError(f"no unit for column(s) {missing}")
    if "source" in units:
        units = units_for(df, units)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w") as f:
        f.write(f"# {title}\n")
        for col in df.columns:
            f.write(f"# {col}: {units[col]}\n")
        for note in notes:
            f.write(f"# {note}\n")
        _clean(df).to_csv(f, index=False, float_format="%.6g")
    return path


