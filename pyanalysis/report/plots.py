"""Figures of a transition in the style of the thesis (GAM/AE/68-11, Figs. 15-42).

The functions read the project's CSV tables as :class:`pandas.DataFrame`
(``pandas.read_csv(path, comment="#")``), write PNG files into an output
folder (created if needed) and return the list of paths written:

* :func:`performance_figures` -- nozzle angle, angle of attack and climb angle
  against speed (thesis Figs. 15-18), from ``timeseries.csv``;
* :func:`derivative_figures` -- one figure per derivative against speed, a line
  per source (thesis Figs. 19-26 about the wing-body a.c., 27-36 about the CG),
  from ``derivatives.csv``;
* :func:`root_figures` -- the stability roots in the complex plane, one figure
  per speed band (thesis Figs. 37-42), from ``roots.csv``;
* :func:`all_figures` -- the three together.

Missing data never raises, except a missing *required* column
(:class:`ValueError` naming it): rows with non-finite values are dropped, a
source with no finite value of a derivative is left out of that figure, and a
figure with nothing to show is still written, with a "no data" note, so the
set of file names depends only on the arguments.

The module selects matplotlib's non-interactive Agg backend before importing
pyplot and closes every figure it opens.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Iterable, Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from .axes import DERIVATIVES  # noqa: E402

__all__ = [
    "PERFORMANCE_REQUIRED",
    "DERIVATIVE_REQUIRED",
    "ROOT_REQUIRED",
    "DERIVATIVE_LABELS",
    "DERIVATIVE_UNITS",
    "THESIS_FIGURES",
    "performance_figures",
    "derivative_figures",
    "root_figures",
    "all_figures",
]

PERFORMANCE_REQUIRED = ("V_kts", "nozzle_deg", "alpha_deg", "gamma_deg")
"""Columns :func:`performance_figures` needs in the time series."""

DERIVATIVE_REQUIRED = ("V_kts", "source", "axes")
"""Columns :func:`derivative_figures` needs; derivative columns are optional."""

ROOT_REQUIRED = ("V_kts", "re", "im")
"""Columns :func:`root_figures` needs; ``source`` is optional."""

DERIVATIVE_LABELS = {
    "Xu": r"$X_u$", "Xw": r"$X_w$", "Zu": r"$Z_u$", "Zw": r"$Z_w$", "Zwdot": r"$Z_{\dot w}$",
    "Zq": r"$Z_q$", "Mu": r"$M_u$", "Mw": r"$M_w$", "Mwdot": r"$M_{\dot w}$", "Mq": r"$M_q$",
}
"""Mathtext symbol of each derivative."""

DERIVATIVE_UNITS = {
    "Xu": "1/s", "Xw": "1/s", "Zu": "1/s", "Zw": "1/s", "Zwdot": "dimensionless",
    "Zq": "ft/s per rad/s", "Mu": "1/(ft s)", "Mw": "1/(ft s)", "Mwdot": "1/ft", "Mq": "1/s",
}
"""Units of the derivatives, as in ``derivatives.csv``."""

THESIS_FIGURES = {
    "body_ac": {"Xu": 19, "Xw": 20, "Zu": 21, "Zw": 22, "Mu": 23, "Mw": 24, "Mwdot": 25, "Mq": 26},
    "body_cg": {"Xu": 27, "Xw": 28, "Zu": 29, "Zw": 30, "Zwdot": 31, "Zq": 32, "Mu": 33, "Mw": 34,
                "Mwdot": 35, "Mq": 36},
}
"""Thesis figure number of each derivative, by axes (Figs. 19-26 compare with
Hawker Siddeley about the wing-body a.c.; Figs. 27-36 are about the CG)."""

_AXES_TEXT = {
    "body_cg": "body axes, moment reference at the CG",
    "body_ac": "body axes, moment reference at the wing-body a.c.",
    "wind_ac": "wind axes, moment reference at the wing-body a.c.",
}

_SOURCE_STYLE = {
    "jsbsim": dict(color="C0", linestyle="-", marker="", label="JSBSim"),
    "closed_form": dict(color="C1", linestyle="--", marker="", label="closed form (thesis Sec. IV)"),
    "hawker_siddeley": dict(color="k", linestyle="none", marker="o", markersize=6,
                            markerfacecolor="none", label="Hawker Siddeley (Table I)"),
}
_SOURCE_ORDER = ("jsbsim", "closed_form", "hawker_siddeley")
_ROOT_MARKERS = {"jsbsim": "o", "closed_form": "^", "hawker_siddeley": "s"}
_EXTRA_MARKERS = ("D", "v", "P", "X", "*", "<", ">")

# Thesis root figures for the speed bands it used.
_ROOT_FIGURE_SETS = {
    (30.0,): ("accelerating transition", (37, 38)),
    (25.0, 90.0, 125.0): ("nonaccelerating transition", (39, 40, 41, 42)),
}

_V_LABEL = "Airspeed V (kt)"


# --------------------------------------------------------------------------- helpers

def _require(df: pd.DataFrame, columns: Iterable[str], what: str) -> None:
    """Raise ValueError naming the first required column missing from ``df``."""
    if not isinstance(df, pd.DataFrame):
        raise TypeError(f"{what}: expected a pandas DataFrame, got {type(df).__name__}")
    missing = [c for c in columns if c not in df.columns]
    if missing:
        raise ValueError(f"{what}: missing required column(s) {', '.join(repr(c) for c in missing)}; "
                         f"has {list(df.columns)}")


def _numeric(s: pd.Series) -> np.ndarray:
    return pd.to_numeric(s, errors="coerce").to_numpy(dtype=float)


def _slug(text: str) -> str:
    return re.sub(r"[^a-z0-9]+", "_", text.lower()).strip("_")


def _out(out_dir: Path | str) -> Path:
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    return out


def _no_data(ax, text: str = "no data") -> None:
    ax.text(0.5, 0.5, text, transform=ax.transAxes, ha="center", va="center", color="0.4")


def _save(fig, path: Path) -> Path:
    try:
        fig.savefig(path, dpi=110)
    finally:
        plt.close(fig)
    return path


def _layout(fig) -> None:
    # Fixed margins (room for a two-line title): tight_layout costs a draw per figure.
    fig.subplots_adjust(left=0.15, right=0.96, bottom=0.12, top=0.86)


def _fmt(v: float) -> str:
    return f"{v:g}"


# --------------------------------------------------------------------------- performance

_PERFORMANCE = (
    # column, file stem, y label, title, thesis figures
    ("nozzle_deg", "nozzle_vs_speed", r"Nozzle angle $\delta_j$ (deg from aft)", "Nozzle angle",
     "cf. thesis Figs. 15 (accelerating), 16 (nonaccelerating)"),
    ("alpha_deg", "alpha_vs_speed", r"Angle of attack $\alpha$ (deg)", "Angle of attack",
     "cf. thesis Fig. 17"),
    ("gamma_deg", "climb_angle_vs_speed", r"Climb angle $\gamma$ (deg)", "Angle of climb",
     "cf. thesis Fig. 18"),
)


def performance_figures(timeseries: pd.DataFrame, out_dir: Path | str,
                        title_prefix: str = "") -> list[Path]:
    """Plot the transition's performance against speed (thesis Figs. 15-18).

    Parameters
    ----------
    timeseries : pandas.DataFrame
        The transition time series (``timeseries.csv``). Needs the columns
        :data:`PERFORMANCE_REQUIRED` (``V_kts``, ``nozzle_deg``,
        ``alpha_deg``, ``gamma_deg``); ``t_s``, if present, orders the points
        in time. Rows with non-finite values are skipped per figure.
    out_dir : path-like
        Folder for the PNG files; created if needed.
    title_prefix : str, optional
        Text put before each title (e.g. ``"Accelerating transition"``). If
        given, its lower-case slug also prefixes the file names, so two
        transitions can share a folder.

    Returns
    -------
    list of pathlib.Path
        ``[<prefix_>nozzle_vs_speed.png, <prefix_>alpha_vs_speed.png,
        <prefix_>climb_angle_vs_speed.png]`` in ``out_dir``.

    Raises
    ------
    ValueError
        If a required column is missing (the message names it).
    """
    _require(timeseries, PERFORMANCE_REQUIRED, "timeseries")
    out = _out(out_dir)
    ts = timeseries
    if "t_s" in ts.columns:
        ts = ts.assign(_t=_numeric(ts["t_s"])).sort_values("_t", kind="stable")
    stem_prefix = f"{_slug(title_prefix)}_" if _slug(title_prefix) else ""
    title_lead = f"{title_prefix.strip()}: " if title_prefix.strip() else ""
    v = _numeric(ts["V_kts"])
    paths = []
    for col, stem, ylabel, title, cite in _PERFORMANCE:
        y = _numeric(ts[col])
        ok = np.isfinite(v) & np.isfinite(y)
        fig, ax = plt.subplots(figsize=(6.4, 4.4))
        if ok.any():
            ax.plot(v[ok], y[ok], "-", color="C0", marker="." if ok.sum() < 3 else "",
                    label="JSBSim transition")
            ax.legend(loc="best", fontsize="small")
        else:
            _no_data(ax)
        if col == "gamma_deg":
            ax.axhline(0.0, color="0.6", linewidth=0.8)
        ax.set_xlabel(_V_LABEL)
        ax.set_ylabel(ylabel)
        ax.set_title(f"{title_lead}{title}\n({cite})", fontsize="medium")
        ax.grid(True, alpha=0.3)
        _layout(fig)
        paths.append(_save(fig, out / f"{stem_prefix}{stem}.png"))
    return paths


# --------------------------------------------------------------------------- derivatives

def _derivative_title(name: str, axes: str) -> str:
    text = f"{DERIVATIVE_LABELS[name]}, {_AXES_TEXT.get(axes, axes)}"
    fig_no = THESIS_FIGURES.get(axes, {}).get(name)
    if fig_no is not None:
        kind = "comparison with Hawker Siddeley" if axes == "body_ac" else "at the CG"
        text += f"\n(cf. thesis Fig. {fig_no}, {kind})"
    return text


def derivative_figures(derivatives: pd.DataFrame, out_dir: Path | str,
                       axes: str = "body_ac") -> list[Path]:
    """Plot each longitudinal derivative against speed, a line per source.

    JSBSim's derivatives are drawn solid, the closed-form (thesis Sec. IV)
    ones dashed and Hawker Siddeley's (Table I) as markers only; any other
    source gets a dotted line. A source with no finite value of a derivative
    is left out of that figure; a derivative with no data at all still gets
    its file, with a "no data" note.

    Parameters
    ----------
    derivatives : pandas.DataFrame
        ``derivatives.csv``: needs :data:`DERIVATIVE_REQUIRED` (``V_kts``,
        ``source``, ``axes``); the derivative columns ``Xu`` ... ``Mq`` are
        optional.
    out_dir : path-like
        Folder for the PNG files; created if needed.
    axes : str, optional
        Which axes' rows to plot: ``"body_ac"`` (default; thesis Figs. 19-26),
        ``"body_cg"`` (Figs. 27-36) or ``"wind_ac"``.

    Returns
    -------
    list of pathlib.Path
        ``derivative_<axes>_<name>.png`` for each name of
        :data:`pyanalysis.axes.DERIVATIVES`, in that order.

    Raises
    ------
    ValueError
        If a required column is missing (the message names it).
    """
    _require(derivatives, DERIVATIVE_REQUIRED, "derivatives")
    out = _out(out_dir)
    rows = derivatives[derivatives["axes"].astype(str) == axes]
    v_all = _numeric(rows["V_kts"])
    present = [str(s) for s in pd.unique(rows["source"].astype(str))]
    sources = [s for s in _SOURCE_ORDER if s in present] + sorted(s for s in present if s not in _SOURCE_ORDER)
    paths = []
    for name in DERIVATIVES:
        fig, ax = plt.subplots(figsize=(6.4, 4.4))
        drawn = 0
        if name in rows.columns:
            y_all = _numeric(rows[name])
            for k, src in enumerate(sources):
                sel = (rows["source"].astype(str) == src).to_numpy()
                ok = sel & np.isfinite(v_all) & np.isfinite(y_all)
                if not ok.any():
                    continue
                order = np.argsort(v_all[ok], kind="stable")
                x, y = v_all[ok][order], y_all[ok][order]
                style = dict(_SOURCE_STYLE.get(src, dict(color=f"C{2 + k % 8}", linestyle=":", marker="",
                                                         label=src)))
                if style["linestyle"] != "none" and len(x) < 3:
                    style["marker"] = "."
                ax.plot(x, y, **style)
                drawn += 1
        if drawn:
            ax.legend(loc="best", fontsize="small")
        else:
            _no_data(ax, f"no finite {name} data ({axes})")
        ax.axhline(0.0, color="0.6", linewidth=0.8)
        ax.set_xlabel(_V_LABEL)
        ax.set_ylabel(f"{DERIVATIVE_LABELS[name]} ({DERIVATIVE_UNITS[name]})")
        ax.set_title(_derivative_title(name, axes), fontsize="medium")
        ax.grid(True, alpha=0.3)
        _layout(fig)
        paths.append(_save(fig, out / f"derivative_{_slug(axes)}_{name}.png"))
    return paths


# --------------------------------------------------------------------------- roots

def _bands(split_kts: Sequence[float]) -> list[tuple[float, float]]:
    edges = sorted({float(s) for s in split_kts if np.isfinite(s)})
    lows = [-np.inf] + edges
    highs = edges + [np.inf]
    return list(zip(lows, highs))


def _band_text(lo: float, hi: float, vmin: float) -> tuple[str, str]:
    """(label for the title, file-name part) of a speed band."""
    if np.isinf(hi):
        lo_txt = _fmt(lo) if np.isfinite(lo) else "0"
        return f"{lo_txt}+ kt", f"{lo_txt}kt_up"
    lo_txt = _fmt(lo) if np.isfinite(lo) else ("0" if not (vmin < 0) else "below")
    if lo_txt == "below":
        return f"below {_fmt(hi)} kt", f"below_{_fmt(hi)}kt"
    return f"{lo_txt}-{_fmt(hi)} kt", f"{lo_txt}-{_fmt(hi)}kt"


def root_figures(roots: pd.DataFrame, out_dir: Path | str,
                 split_kts: Sequence[float] = (30.0,)) -> list[Path]:
    """Plot the stability roots in the complex plane, one figure per speed band.

    Every root is drawn (the thesis shows only the upper half plane; here
    both halves are plotted, the conjugates mirroring each other), coloured
    by speed with a colour bar, with a marker shape per source (JSBSim
    circles, closed form triangles). A band with no roots still gets its
    file, with a "no roots" note.

    Parameters
    ----------
    roots : pandas.DataFrame
        ``roots.csv``: needs :data:`ROOT_REQUIRED` (``V_kts``, ``re``,
        ``im``); ``source`` is optional. Rows with non-finite values are
        skipped.
    out_dir : path-like
        Folder for the PNG files; created if needed.
    split_kts : sequence of float, optional
        Speeds (kt) splitting the bands; a root at a split speed goes into
        the upper band. The default ``(30.0,)`` gives 0-30 kt and 30+ kt, as
        the thesis's Figs. 37-38 (accelerating transition);
        ``(25, 90, 125)`` gives the bands of Figs. 39-42 (nonaccelerating).

    Returns
    -------
    list of pathlib.Path
        ``roots_<lo>-<hi>kt.png`` per band and ``roots_<lo>kt_up.png`` for the
        last, e.g. ``roots_0-30kt.png``, ``roots_30kt_up.png``.

    Raises
    ------
    ValueError
        If a required column is missing (the message names it).
    """
    _require(roots, ROOT_REQUIRED, "roots")
    out = _out(out_dir)
    v = _numeric(roots["V_kts"])
    re_ = _numeric(roots["re"])
    im = _numeric(roots["im"])
    src = (roots["source"].astype(str).to_numpy() if "source" in roots.columns
           else np.full(len(roots), "roots", dtype=object))
    ok = np.isfinite(v) & np.isfinite(re_) & np.isfinite(im)
    vmin = float(np.min(v[ok])) if ok.any() else 0.0
    present = list(dict.fromkeys(src[ok]))
    sources = [s for s in _SOURCE_ORDER if s in present] + sorted(s for s in present if s not in _SOURCE_ORDER)
    extra = iter(_EXTRA_MARKERS * 4)
    markers = {s: _ROOT_MARKERS.get(s) or next(extra, "o") for s in sources}
    bands = _bands(split_kts)
    key = tuple(sorted({float(s) for s in split_kts if np.isfinite(s)}))
    thesis = _ROOT_FIGURE_SETS.get(key)
    paths = []
    for i, (lo, hi) in enumerate(bands):
        in_band = ok & (v >= lo) & (v < hi)
        label, stem = _band_text(lo, hi, vmin)
        fig, ax = plt.subplots(figsize=(6.8, 5.0))
        if in_band.any():
            vb = v[in_band]
            norm = matplotlib.colors.Normalize(vmin=float(vb.min()),
                                               vmax=float(vb.max()) if vb.max() > vb.min() else float(vb.min()) + 1.0)
            mappable = None
            for s in sources:
                sel = in_band & (src == s)
                if not sel.any():
                    continue
                mappable = ax.scatter(re_[sel], im[sel], c=v[sel], cmap="viridis", norm=norm,
                                      marker=markers[s], s=36, edgecolors="k", linewidths=0.4,
                                      label=_SOURCE_STYLE.get(s, {}).get("label", s))
            cb = fig.colorbar(mappable, ax=ax)
            cb.set_label(_V_LABEL)
            ax.legend(loc="best", fontsize="small")
        else:
            _no_data(ax, f"no roots at {label}")
        ax.axhline(0.0, color="0.5", linewidth=0.8)
        ax.axvline(0.0, color="0.5", linewidth=0.8)
        ax.set_xlabel("Real part (1/s)")
        ax.set_ylabel("Imaginary part (rad/s)")
        title = f"Stability roots, {label}"
        if thesis is not None:
            title += f"\n(cf. thesis Fig. {thesis[1][i]}, {thesis[0]})"
        ax.set_title(title, fontsize="medium")
        ax.grid(True, alpha=0.3)
        _layout(fig)
        paths.append(_save(fig, out / f"roots_{stem}.png"))
    return paths


# --------------------------------------------------------------------------- all

def all_figures(timeseries: pd.DataFrame | None, derivatives: pd.DataFrame | None,
                roots: pd.DataFrame | None, out_dir: Path | str) -> list[Path]:
    """Write the performance, derivative and root figures of a transition.

    Parameters
    ----------
    timeseries, derivatives, roots : pandas.DataFrame or None
        The three tables (see :func:`performance_figures`,
        :func:`derivative_figures`, :func:`root_figures`); ``None`` skips
        that group of figures.
    out_dir : path-like
        Folder for the PNG files; created if needed.

    Returns
    -------
    list of pathlib.Path
        The performance figures, then the derivative figures for each of
        ``body_cg``, ``body_ac``, ``wind_ac`` present in ``derivatives``
        (``body_ac`` and ``body_cg`` always, being the thesis's), then the
        root figures with the default 30 kt split.

    Raises
    ------
    ValueError
        If a table lacks a required column (the message names it).
    """
    paths: list[Path] = []
    if timeseries is not None:
        paths += performance_figures(timeseries, out_dir)
    if derivatives is not None:
        _require(derivatives, DERIVATIVE_REQUIRED, "derivatives")
        present = set(derivatives["axes"].astype(str))
        for axes in ("body_cg", "body_ac", "wind_ac"):
            if axes in present or axes in THESIS_FIGURES:
                paths += derivative_figures(derivatives, out_dir, axes=axes)
    if roots is not None:
        paths += root_figures(roots, out_dir)
    return paths
