"""Figures of a transition in the manner of the thesis (GAM/AE/68-11, Figs. 15-42).

:func:`transition_figures` draws a transition as five multi-panel figures
from the project's CSV tables, read as :class:`pandas.DataFrame`
(``pandas.read_csv(path, comment="#")``):

* ``performance.png`` -- nozzle angle, angle of attack and climb angle against
  airspeed (thesis Figs. 15-18), from ``timeseries.csv``;
* ``derivatives_body_ac.png``, ``derivatives_body_cg.png``,
  ``derivatives_wind_ac.png`` -- a 2 x 5 grid, one panel per derivative of
  :data:`pyanalysis.derivatives.DERIVATIVES` against airspeed, a line per
  source (thesis Figs. 19-26 about the wing-body a.c., 27-36 about the CG),
  from ``derivatives.csv``;
* ``roots.png`` -- the stability roots in the complex plane, one panel per
  speed band of the thesis (Figs. 37-38 accelerating, 39-42
  nonaccelerating), from ``roots.csv``.

:func:`performance_figures`, :func:`derivative_figures` and
:func:`root_figures` write one group each. Every panel's title cites the
thesis figure it corresponds to *for that transition*, or says "no thesis
figure" (:func:`thesis_figure`, :func:`thesis_caption`); the figure's title
says which thesis figures it compares with and why some panels have none.

Missing data never raises, except a missing *required* column
(:class:`ValueError` naming it) and an unknown transition: rows with
non-finite values are dropped, a source with no finite value of a derivative
is left out of that panel, and a panel with nothing to show gets a "no data"
note; the files are written whatever the data, so the set of file names
depends only on the arguments.

The figures are drawn for speed (the five take well under a second): few
figures, fixed margins (``subplots_adjust``, no ``tight_layout``), titles at a
fixed position, at most about five ticks an axis and none outside the view,
one legend per figure, one line per source per panel, the derivative figure
built once and redrawn for each axes system, unhinted text and fast PNG
compression, at :data:`DPI` dots per inch. The module selects matplotlib's
non-interactive Agg backend before importing pyplot, sets its style only
inside :func:`matplotlib.rc_context`, and closes every figure it opens.
"""

from __future__ import annotations

import functools
from pathlib import Path
from typing import Iterable, Sequence

import matplotlib
# No matplotlib.use() here: importing the library leaves the user's backend alone (a notebook
# keeps its own); the command-line tools choose Agg (pyanalysis.cli.run), and figures are
# only ever saved to files, never shown.
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.cm import ScalarMappable
from matplotlib.colors import Normalize
from matplotlib.lines import Line2D
from matplotlib.ticker import FixedLocator, MaxNLocator  # noqa: E402
from matplotlib.transforms import ScaledTranslation  # noqa: E402

from ..derivatives import DERIVATIVES, UNITS  # noqa: E402
from ..errors import InputError

__all__ = [
    "STYLE",
    "styled",
    "TRANSITIONS",
    "PERFORMANCE_REQUIRED",
    "DERIVATIVE_REQUIRED",
    "ROOT_REQUIRED",
    "DERIVATIVE_AXES",
    "DERIVATIVE_LABELS",
    "ROOT_BANDS_KTS",
    "LOW_SPEED_KTS",
    "ANGLE_FLAT_TOL_DEG",
    "ANGLE_FLAT_HALF_RANGE_DEG",
    "DERIVATIVE_FLAT_TOL",
    "DPI",
    "FILE_NAMES",
    "thesis_figure",
    "thesis_caption",
    "transition_figures",
    "performance_figures",
    "derivative_figures",
    "root_figures",
    "forms_figure",
]

TRANSITIONS = ("accelerating", "nonaccelerating")
"""The thesis's transitions: ``accelerating`` (Appendix B: constant attitude
and RPM, nozzles retracting) and ``nonaccelerating`` (Appendix C: steady
level flight at each speed)."""

PERFORMANCE_REQUIRED = ("V_kts", "nozzle_deg", "alpha_deg", "gamma_deg")
"""Columns the time series needs; ``t_s``, if present and finite, orders the points."""

DERIVATIVE_REQUIRED = ("V_kts", "source", "frame")
"""Columns ``derivatives.csv`` needs; the derivative columns are optional."""

ROOT_REQUIRED = ("V_kts", "re", "im")
"""Columns ``roots.csv`` needs; ``source`` is optional."""

DERIVATIVE_AXES = ("body_ac", "body_cg", "wind_ac")
"""The axes of ``derivatives.csv``, in the order their figures are written."""

FILE_NAMES = ("performance.png", "derivatives_body_ac.png", "derivatives_body_cg.png",
              "derivatives_wind_ac.png", "roots.png")
"""The files :func:`transition_figures` writes, in the order it returns them."""

DERIVATIVE_LABELS = {
    "Xu": r"$X_u$", "Xw": r"$X_w$", "Zu": r"$Z_u$", "Zw": r"$Z_w$", "Zwdot": r"$Z_{\dot w}$",
    "Zq": r"$Z_q$", "Mu": r"$M_u$", "Mw": r"$M_w$", "Mwdot": r"$M_{\dot w}$", "Mq": r"$M_q$",
}
"""Mathtext symbol of each derivative (units: :data:`pyanalysis.derivatives.UNITS`)."""

ROOT_BANDS_KTS = {"accelerating": (30.0,), "nonaccelerating": (25.0, 90.0, 125.0)}
"""Speeds [kt] splitting the root panels, as the thesis's Figs. 37-38
(0-30, 30+ kt) and 39-42 (0-25, 25-90, 90-125, 125+ kt). A root at a split
speed goes into the faster band."""

LOW_SPEED_KTS = 5.0
"""Airspeed [kt] at and below which angle of attack and climb angle do not set
the y range of their panels.

Both are angles of the velocity vector (alpha from w/u, gamma from the
vertical and horizontal speeds). Near V = 0 they are ratios of two velocity
components that are both nearly zero, hence meaningless: at 0.1 kt the
accelerating transition has alpha = -81 deg and gamma = +87 deg, which would
squash the rest of the transition into a few pixels. Those points are still
drawn (clipped), the y limits come from the points faster than this, and the
panel says so."""

ANGLE_FLAT_TOL_DEG = 1e-3
"""Data span [deg] below which an angle panel is taken as constant.

The steady transition's climb angle is 0 up to round-off (1e-14 deg), and
trimmed angles are constant up to the trim tolerance. Autoscaling such data
fills the axis with noise; a span below a thousandth of a degree is not a
variation anyone reads off a plot of a transition. Such a panel is centred on
the mean with a half-range of :data:`ANGLE_FLAT_HALF_RANGE_DEG`."""

ANGLE_FLAT_HALF_RANGE_DEG = 1.0
"""Half-range [deg] of the y axis of an angle panel whose data are constant
(see :data:`ANGLE_FLAT_TOL_DEG`)."""

DERIVATIVE_FLAT_TOL = 1e-12
"""Data span, in the derivative's own unit, below which a derivative panel is
taken as constant (e.g. a Z_wdot that is zero up to round-off everywhere).

The derivatives are at most of order 10, so their round-off is below 1e-13
(and ``derivatives.csv`` writes values below 1e-12 of a column's largest as
0), while the smallest genuine variation along a transition (M_u, M_wdot, of
order 1e-4 in 1/(ft s) and 1/ft) is above 1e-7. Such a panel is centred on
the value with a half-range of a tenth of its magnitude, at least 1e-3."""

DPI = 100
"""Resolution of the PNG files [dots per inch]."""

# Style, applied only inside rc_context: unhinted text renders faster (the Agg
# backend rasterises every glyph in Python); small values get a x10^n offset
# instead of long tick labels that collide with the axis labels.
STYLE = {"text.hinting": "no_hinting", "axes.formatter.limits": (-3, 4), "font.size": 9.0,
          "axes.titlesize": "small", "axes.labelsize": "medium", "legend.fontsize": "small"}
# zlib level 1: a third of the default's encoding time, files a few per cent larger.
_SAVE_KW = dict(dpi=DPI, pil_kwargs={"compress_level": 1})

_PERFORMANCE_PANELS = (
    # column, y label, title (plain Unicode: a mathtext label costs a parse per figure)
    ("nozzle_deg", "Nozzle angle \u03b4j (deg from aft)", "Nozzle angle"),
    ("alpha_deg", "Angle of attack \u03b1 (deg)", "Angle of attack"),
    ("gamma_deg", "Climb angle \u03b3 (deg)", "Angle of climb"),
)
_VELOCITY_ANGLES = {"alpha_deg": "\u03b1", "gamma_deg": "\u03b3"}

# Thesis figures by transition, group and key (time-series column, derivative
# name, or index of the speed band). A key missing here has no thesis figure.
_BODY_AC = {"Xu": 19, "Xw": 20, "Zu": 21, "Zw": 22, "Mu": 23, "Mw": 24, "Mwdot": 25, "Mq": 26}
_BODY_CG = {"Xu": 27, "Xw": 28, "Zu": 29, "Zw": 30, "Zwdot": 31, "Zq": 32, "Mu": 33, "Mw": 34,
            "Mwdot": 35, "Mq": 36}
_THESIS_FIGURES = {
    "accelerating": {
        "performance": {"nozzle_deg": 15, "alpha_deg": 17, "gamma_deg": 18},
        "body_ac": _BODY_AC,       # the comparison with Hawker Siddeley
        "body_cg": _BODY_CG,       # Figs. 27-36 show both transitions
        "wind_ac": {},
        "roots": {0: 37, 1: 38},
    },
    "nonaccelerating": {
        "performance": {"nozzle_deg": 16},
        "body_ac": {},
        "body_cg": _BODY_CG,
        "wind_ac": {},
        "roots": {0: 39, 1: 40, 2: 41, 3: 42},
    },
}
_THESIS_BANDS = {37: "0-30 kt", 38: "30-135 kt", 39: "0-25 kt", 40: "25-90 kt", 41: "90-125 kt", 42: "125+ kt"}

_AXES_TEXT = {
    "body_cg": "body axes, moments about the CG",
    "body_ac": "body axes, moments about the wing-body a.c.",
    "wind_ac": "wind axes, moments about the wing-body a.c.",
}

_SOURCE_STYLE = {
    "jsbsim": dict(color="C0", linestyle="-", marker="", label="JSBSim"),
    "closed_form": dict(color="C1", linestyle="--", marker="", label="closed form (thesis Sec. IV)"),
    "hawker_siddeley": dict(color="k", linestyle="none", marker="o", markersize=5,
                            markerfacecolor="none", label="Hawker Siddeley (Table I)"),
}
_SOURCE_LABELS = {"fglinearization": "JSBSim FGLinearization"}
_SOURCE_ORDER = ("jsbsim", "closed_form", "hawker_siddeley", "fglinearization")
# Root markers: (marker, size, zorder). JSBSim's filled circles on top; the closed form's larger
# hollow triangles and FGLinearization's hollow squares around them, so that where the sources
# agree each marker still shows (issue 27, item 8: the closed form's hid JSBSim's).
_ROOT_MARKERS = {"jsbsim": ("o", 20, 3.2), "closed_form": ("^", 60, 3.0), "fglinearization": ("s", 70, 2.9),
                 "hawker_siddeley": ("D", 30, 3.1)}
_HOLLOW_SOURCES = {"closed_form", "fglinearization"}
_EXTRA_MARKERS = ("v", "P", "X", "*", "<", ">", "h")

_V_LABEL = "Airspeed V (kt)"
_NOTE = dict(fontsize="x-small", color="0.3",
             bbox=dict(facecolor="white", alpha=0.8, edgecolor="none", pad=1.0))


def styled(func):
    """Run ``func`` inside :func:`matplotlib.rc_context` with :data:`STYLE`: the decorator of
    every figure of the package's report (this module's and the ``*_figures`` modules').

    Parameters
    ----------
    func : callable
        A function that draws (and saves) a figure.
    """
    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        with matplotlib.rc_context(STYLE):
            return func(*args, **kwargs)
    return wrapper


# --------------------------------------------------------------------------- captions

def _check_transition(transition: str) -> str:
    if transition not in TRANSITIONS:
        raise InputError(f"transition must be one of {', '.join(map(repr, TRANSITIONS))}, got {transition!r}")
    return transition


def thesis_figure(transition: str, group: str, key) -> int | None:
    """The thesis figure a panel corresponds to, or None if the thesis has none.

    Parameters
    ----------
    transition : {"accelerating", "nonaccelerating"}
    group : {"performance", "body_ac", "body_cg", "wind_ac", "roots"}
        The figure: performance, a derivative figure by axes, or the roots.
    key : str or int
        The panel: a time-series column (``"nozzle_deg"``, ``"alpha_deg"``,
        ``"gamma_deg"``), a derivative name (``"Xu"`` ...), or the index of
        a speed band of :data:`ROOT_BANDS_KTS`.

    Returns
    -------
    int or None
        Figs. 15/16 nozzle angle (accelerating/nonaccelerating); 17 angle of
        attack and 18 climb angle (accelerating only); 19-26 the accelerating
        transition's derivatives against Hawker Siddeley's (body axes at the
        wing-body a.c.; none for Z_wdot, Z_q); 27-36 the derivatives about
        the CG (both transitions); 37-38 and 39-42 the roots by speed band.
        None for the wind axes, which the thesis does not plot.

    Raises
    ------
    ValueError
        If ``transition`` is not one of :data:`TRANSITIONS`.
    """
    return _THESIS_FIGURES[_check_transition(transition)].get(group, {}).get(key)


def thesis_caption(transition: str, group: str, key) -> str:
    """The note on a panel's title about its thesis figure (see :func:`thesis_figure`).

    Parameters
    ----------
    transition, group, key
        As for :func:`thesis_figure`.

    Returns
    -------
    str
        ``"cf. thesis Fig. N"`` (for a root panel whose band differs from the
        thesis's, with the thesis's band: ``"cf. thesis Fig. 38, 30-135
        kt"``), or ``"no thesis figure"``; the figure's title says why.

    Raises
    ------
    ValueError
        If ``transition`` is not one of :data:`TRANSITIONS`.
    """
    n = thesis_figure(transition, group, key)
    if n is None:
        return "no thesis figure"
    if group == "roots" and n == 38:
        return f"cf. thesis Fig. {n}, {_THESIS_BANDS[n]}"
    return f"cf. thesis Fig. {n}"


def _figure_caption(transition: str, group: str, dataset: str | None = None) -> str:
    """The title of a figure: the transition (and the data set, if named), what is plotted, the
    thesis figures."""
    lead = f"{_check_transition(transition).capitalize()} transition"
    if dataset:
        lead += f" ({dataset} data set)"
    if group == "performance":
        if transition == "accelerating":
            return f"{lead}: performance (cf. thesis Figs. 15, 17, 18)"
        return (f"{lead}: performance (cf. thesis Fig. 16; the thesis has no angle-of-attack or "
                f"climb-angle figure for this transition)")
    if group == "roots":
        figs = sorted(_THESIS_FIGURES[transition]["roots"].values())
        return f"{lead}: stability roots about the CG (cf. thesis Figs. {figs[0]}-{figs[-1]})"
    text = f"{lead}: derivatives, {_AXES_TEXT.get(group, group)}"
    if group == "body_cg":
        return text + " (cf. thesis Figs. 27-36, which show both transitions)"
    if group == "body_ac":
        if transition == "accelerating":
            return text + (" (cf. thesis Figs. 19-26, the comparison with Hawker Siddeley, "
                           "who gave no Z_wdot, Z_q)")
        return text + (" (no thesis figure: Figs. 19-26 compare the accelerating transition "
                       "with Hawker Siddeley)")
    return text + " (no thesis figure)"


# --------------------------------------------------------------------------- helpers

def _require(df: pd.DataFrame, columns: Iterable[str], what: str) -> None:
    """Raise ValueError naming the required columns missing from ``df``."""
    if not isinstance(df, pd.DataFrame):
        raise TypeError(f"{what}: expected a pandas DataFrame, got {type(df).__name__}")
    missing = [c for c in columns if c not in df.columns]
    if missing:
        raise InputError(f"{what}: missing required column(s) {', '.join(repr(c) for c in missing)}; "
                         f"has {list(df.columns)}")


def _numeric(s: pd.Series) -> np.ndarray:
    return pd.to_numeric(s, errors="coerce").to_numpy(dtype=float)


def _out(out_dir: Path | str) -> Path:
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    return out


def _no_data(ax, text: str = "no data"):
    return ax.text(0.5, 0.5, text, transform=ax.transAxes, ha="center", va="center", color="0.4")


def save_figure(fig, path: Path | str, **savefig_kw) -> Path:
    """Write ``fig`` to ``path``, its folder made if need be, and close it (also if
    writing fails): every figure of the project is saved through here.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    path : path
        The image file.
    **savefig_kw
        ``Figure.savefig``'s options; default the transition figures' (:data:`DPI`, fast PNG).
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    try:
        fig.savefig(path, **(savefig_kw or _SAVE_KW))
    finally:
        plt.close(fig)
    return path


def _title(ax, text: str) -> None:
    # A fixed title position: matplotlib's automatic one measures every axis's
    # tick labels at draw time, a large part of the cost of a panel.
    # On the right: a y axis's offset ("1e-3") sits at the top left.
    ax.set_title(text, y=1.0, pad=4.0, loc="right")


def _sources(present: Iterable[str]) -> list[str]:
    present = list(dict.fromkeys(present))
    return [s for s in _SOURCE_ORDER if s in present] + sorted(s for s in present if s not in _SOURCE_ORDER)


class _InViewLocator(MaxNLocator):
    """:class:`~matplotlib.ticker.MaxNLocator` without the ticks beyond the view limits.

    Matplotlib makes a tick (two marks, a grid line, two labels) for every
    location the locator returns, including the one or two beyond each end;
    ticks are most of the cost of drawing a panel.
    """

    def tick_values(self, vmin, vmax):
        locs = super().tick_values(vmin, vmax)
        lo, hi = sorted((vmin, vmax))
        eps = 1e-9 * (hi - lo)
        return locs[(locs >= lo - eps) & (locs <= hi + eps)]


def _lean_ticks(*axes, nx: int = 5, ny: int = 4) -> None:
    """At most ``nx``/``ny`` + 1 ticks on each axis, none outside the view."""
    for ax in axes:
        ax.xaxis.set_major_locator(_InViewLocator(nbins=nx, steps=[1, 2, 2.5, 5, 10]))
        ax.yaxis.set_major_locator(_InViewLocator(nbins=ny, steps=[1, 2, 2.5, 5, 10]))


def _fixed_axis_labels(*axes, x_pt: float = 17.0, y_pt: float = 36.0) -> None:
    """Put the axis labels a fixed distance (points) from the axes.

    Matplotlib otherwise places them at every draw by measuring all the tick
    labels (of every axes sharing the axis); with at most about five short
    tick labels (see ``axes.formatter.limits`` in the style) a fixed distance
    fits.
    """
    for ax in axes:
        dpi_trans = ax.figure.dpi_scale_trans
        ax.xaxis.set_label_coords(0.5, 0.0, transform=ax.transAxes + ScaledTranslation(0, -x_pt / 72, dpi_trans))
        ax.yaxis.set_label_coords(0.0, 0.5, transform=ax.transAxes + ScaledTranslation(-y_pt / 72, 0, dpi_trans))


def _flat_limits(y: np.ndarray, tol: float, half_range: float | None = None) -> tuple[float, float] | None:
    """y limits centred on ``y`` if its span is below ``tol``, else None.

    ``half_range`` defaults to a tenth of the value's magnitude, at least 1e-3.
    """
    if y.size == 0:
        return None
    lo, hi = float(np.min(y)), float(np.max(y))
    if hi - lo >= tol:
        return None
    c = 0.5 * (lo + hi)
    if abs(c) < tol:
        c = 0.0
    h = half_range if half_range is not None else max(0.1 * abs(c), 1e-3)
    return c - h, c + h


def _span_limits(y: np.ndarray, margin: float = 0.05) -> tuple[float, float]:
    lo, hi = float(np.min(y)), float(np.max(y))
    pad = margin * (hi - lo)
    return lo - pad, hi + pad


# --------------------------------------------------------------------------- performance

@styled
def _performance_figure(timeseries: pd.DataFrame, transition: str, dataset: str | None = None):
    """Build (not save) the performance figure; the caller closes it."""
    _require(timeseries, PERFORMANCE_REQUIRED, "timeseries")
    _check_transition(transition)
    ts = timeseries
    v = _numeric(ts["V_kts"])
    t = _numeric(ts["t_s"]) if "t_s" in ts.columns else np.full(len(ts), np.nan)
    # Time order if there is a time; the steady transition (t_s NaN) in speed order.
    order = np.argsort(t, kind="stable") if np.isfinite(t).any() else np.argsort(v, kind="stable")
    v = v[order]
    fig, axs = plt.subplots(1, 3, figsize=(13.0, 3.9), dpi=DPI)
    fig.subplots_adjust(left=0.055, right=0.99, bottom=0.13, top=0.83, wspace=0.24)
    fig.suptitle(_figure_caption(transition, "performance", dataset), x=0.01, ha="left", fontsize="medium")
    for ax, (col, ylabel, title) in zip(axs, _PERFORMANCE_PANELS):
        y = _numeric(ts[col])[order]
        ok = np.isfinite(v) & np.isfinite(y)
        if col == "gamma_deg":
            ax.axhline(0.0, color="0.6", linewidth=0.8)
        if ok.any():
            sel, note, drawn = ok, None, ok
            if col in _VELOCITY_ANGLES:
                fast = ok & (v > LOW_SPEED_KTS)
                if fast.any() and (ok & ~fast).any():
                    # not drawn below the speed: a vertical spike of meaningless angles
                    sel = drawn = fast
                    note = (f"{_VELOCITY_ANGLES[col]} undefined near V = 0; "
                            f"drawn from V > {LOW_SPEED_KTS:g} kt")
            ax.plot(v[drawn], y[drawn], "-", color="C0", marker="." if drawn.sum() < 60 else "", markersize=4)
            lim = _flat_limits(y[sel], ANGLE_FLAT_TOL_DEG, ANGLE_FLAT_HALF_RANGE_DEG)
            if lim is None and sel is not ok:
                lim = _span_limits(y[sel])
            if lim is not None:
                ax.set_ylim(*lim)
            if note is not None:
                # In the right-hand corner (top or bottom) away from the faster half's data.
                lo, hi = lim if lim is not None else (float(np.min(y[sel])), float(np.max(y[sel])))
                xr = v[sel] >= 0.5 * (np.min(v[sel]) + np.max(v[sel]))
                frac = (np.median(y[sel][xr]) - lo) / (hi - lo) if hi > lo else 0.5
                top = frac < 0.5
                ax.text(0.98, 0.97 if top else 0.03, note, transform=ax.transAxes, ha="right",
                        va="top" if top else "bottom", **_NOTE)
        else:
            _no_data(ax)
        ax.set_xlabel(_V_LABEL)
        ax.set_ylabel(ylabel)
        _title(ax, f"{title} ({thesis_caption(transition, 'performance', col)})")
        ax.grid(True, alpha=0.3)
    _lean_ticks(*axs)
    _fixed_axis_labels(*axs, y_pt=30.0)
    return fig


@styled
def performance_figures(timeseries: pd.DataFrame, out_dir: Path | str,
                        transition: str = "accelerating", dataset: str | None = None) -> list[Path]:
    """Plot nozzle angle, angle of attack and climb angle against speed (thesis Figs. 15-18).

    One figure of three panels. The angle-of-attack and climb-angle panels
    take their y range from the points faster than :data:`LOW_SPEED_KTS`
    (those angles are undefined near V = 0), and a panel whose data span is
    below :data:`ANGLE_FLAT_TOL_DEG` is centred on its value (half-range
    :data:`ANGLE_FLAT_HALF_RANGE_DEG`) instead of magnifying round-off.

    Parameters
    ----------
    timeseries : pandas.DataFrame
        The transition's time series (``timeseries.csv``). Needs the columns
        :data:`PERFORMANCE_REQUIRED`; ``t_s``, if present with finite values,
        orders the points in time, otherwise (the nonaccelerating transition,
        ``t_s`` NaN) they are drawn in order of speed. Rows with non-finite
        values are skipped per panel.
    out_dir : path-like
        Folder for the PNG file; created if needed.
    transition : {"accelerating", "nonaccelerating"}, optional
        Which transition the data are; sets the captions.

    dataset : str, optional
        The data set the figures are of (``independent``, ``reconstructed``, ...), named in
        their titles; default none named.
    Returns
    -------
    list of pathlib.Path
        ``[out_dir / "performance.png"]``.

    Raises
    ------
    ValueError
        If a required column is missing (the message names it), or
        ``transition`` is unknown.
    """
    fig = _performance_figure(timeseries, transition, dataset)
    return [save_figure(fig, _out(out_dir) / FILE_NAMES[0])]


# --------------------------------------------------------------------------- derivatives

def stalled_spans_kts(timeseries: pd.DataFrame | None) -> list:
    """The airspeed spans [kt] over which the flight had its airfoils stalled (App. B: outside
    the linear lift range they give no lift, so the derivatives jump where a span ends), from
    ``timeseries.csv``'s ``airfoils_flying``, in time order; [] without that column.

    Parameters
    ----------
    timeseries : pandas.DataFrame or None
    """
    if timeseries is None or "airfoils_flying" not in timeseries.columns:
        return []
    ts = timeseries.sort_values("t_s", kind="stable") if "t_s" in timeseries.columns and \
        np.isfinite(_numeric(timeseries["t_s"])).any() else timeseries.sort_values("V_kts", kind="stable")
    return _runs(_numeric(ts["V_kts"]), _numeric(ts["airfoils_flying"]) < 0.5)


def _runs(x: np.ndarray, mask: np.ndarray) -> list:
    """(min, max) of ``x`` over each run of consecutive True in ``mask``."""
    spans, start = [], None
    for k in range(len(x) + 1):
        if k < len(x) and mask[k]:
            start = k if start is None else start
        elif start is not None:
            spans.append((float(np.min(x[start:k])), float(np.max(x[start:k]))))
            start = None
    return spans


_STALLED_STYLE = dict(color="0.85", alpha=0.6, linewidth=0, zorder=0)
_STALLED_LABEL = "airfoils stalled (App. B: no lift)"


class _DerivativeGrid:
    """The 2 x 5 derivative figure, built once and redrawn for each axes system.

    Reusing the figure keeps its panels, their tick artists and the
    renderer's text caches, so the second and third figures cost about half
    the first. :meth:`draw` removes what the previous call added (lines,
    notes, legend) and rescales every panel. The caller closes :attr:`fig`.
    """

    @styled
    def __init__(self):
        # Not sharex: sharing makes every limit change visit all the siblings;
        # draw() sets one x range on all.
        self.fig, axs = plt.subplots(2, 5, figsize=(15.0, 6.0), dpi=DPI)
        self.fig.subplots_adjust(left=0.045, right=0.99, bottom=0.085, top=0.855, wspace=0.36, hspace=0.26)
        self.panels = dict(zip(DERIVATIVES, axs.flat))
        for name, ax in self.panels.items():
            ax.axhline(0.0, color="0.6", linewidth=0.8)
            ax.set_ylabel(f"{DERIVATIVE_LABELS[name]} ({UNITS[name]})")
            ax.grid(True, alpha=0.3)
        for ax in axs[0]:
            ax.tick_params(labelbottom=False)
        self.fig.supxlabel(_V_LABEL, y=0.01, fontsize="medium")
        _lean_ticks(*axs.flat)
        _fixed_axis_labels(*axs.flat, y_pt=40.0)
        self._added: list = []

    @styled
    def draw(self, derivatives: pd.DataFrame, axes: str, transition: str, stalled_kts=(), dataset: str | None = None):
        """Draw the rows of ``derivatives`` in ``axes``, ``stalled_kts`` spans shaded; returns :attr:`fig`."""
        _require(derivatives, DERIVATIVE_REQUIRED, "derivatives")
        _check_transition(transition)
        for artist in self._added:
            artist.remove()
        self._added = []
        rows = derivatives[derivatives["frame"].astype(str).to_numpy() == axes]
        v = _numeric(rows["V_kts"])
        src = rows["source"].astype(str).to_numpy()
        sources = _sources(src)
        masks = {s: (src == s) & np.isfinite(v) for s in sources}
        self.fig.suptitle(_figure_caption(transition, axes, dataset), x=0.01, ha="left", fontsize="medium")
        handles: dict[str, Line2D] = {}
        drawn: dict[str, list] = {}
        drawn_x: dict[str, list] = {}
        for name, ax in self.panels.items():
            drawn[name], drawn_x[name] = [], []
            y_all = _numeric(rows[name]) if name in rows.columns else np.full(len(rows), np.nan)
            finite = np.isfinite(y_all)
            for k, s in enumerate(sources):
                ok = masks[s] & finite
                if not ok.any():
                    continue
                order = np.argsort(v[ok], kind="stable")
                x, y = v[ok][order], y_all[ok][order]
                style = dict(_SOURCE_STYLE.get(s) or dict(color=f"C{2 + k % 8}", linestyle=":", marker="",
                                                          label=_SOURCE_LABELS.get(s, s)))
                if style["linestyle"] != "none" and len(x) < 3:
                    style["marker"] = "."
                (line,) = ax.plot(x, y, **style)
                self._added.append(line)
                handles.setdefault(s, line)
                drawn[name].append(y)
                drawn_x[name].append(x)
            if not drawn[name]:
                self._added.append(_no_data(ax, f"no finite {name} data"))
            for lo, hi in stalled_kts:
                span = ax.axvspan(lo, hi, **_STALLED_STYLE)
                self._added.append(span)
                handles.setdefault("stalled", span)
            _title(ax, thesis_caption(transition, axes, name))
        xs = [x for name in drawn_x for x in drawn_x[name]]
        xs = np.concatenate(xs) if xs else np.array([0.0, 1.0])
        xlim = _span_limits(xs) if np.ptp(xs) > 0 else (xs[0] - 1.0, xs[0] + 1.0)
        for ax in self.panels.values():
            ax.set_autoscaley_on(True)
            ax.relim()
            ax.autoscale_view(scalex=False)
            ax.set_xlim(*xlim)
        for name, ax in self.panels.items():
            lim = _flat_limits(np.concatenate(drawn[name]), DERIVATIVE_FLAT_TOL) if drawn[name] else None
            if lim is not None:
                ax.set_ylim(*lim)
        if handles:
            keep = [s for s in sources if s in handles] + (["stalled"] if "stalled" in handles else [])
            labels = [_STALLED_LABEL if s == "stalled" else handles[s].get_label() for s in keep]
            self._added.append(self.fig.legend([handles[s] for s in keep], labels,
                                               loc="upper right", bbox_to_anchor=(0.99, 0.96), ncol=len(keep),
                                               frameon=False))
        return self.fig

    @styled
    def save(self, path: Path) -> Path:
        """Write the figure as drawn to ``path``."""
        self.fig.savefig(path, **_SAVE_KW)
        return path


def _derivative_figure(derivatives: pd.DataFrame, axes: str, transition: str, dataset: str | None = None):
    """Build (not save) the derivative figure of one axes; the caller closes it."""
    _require(derivatives, DERIVATIVE_REQUIRED, "derivatives")
    _check_transition(transition)
    grid = _DerivativeGrid()
    try:
        return grid.draw(derivatives, axes, transition, dataset=dataset)
    except BaseException:
        plt.close(grid.fig)
        raise


def derivative_figures(derivatives: pd.DataFrame, out_dir: Path | str, transition: str = "accelerating",
                       axes: Sequence[str] = DERIVATIVE_AXES, stalled_kts: Sequence = (),
                       dataset: str | None = None) -> list[Path]:
    """Plot the ten longitudinal derivatives against speed, a figure per axes system.

    Each figure is a 2 x 5 grid, one panel per name of
    :data:`pyanalysis.derivatives.DERIVATIVES` (units
    :data:`pyanalysis.derivatives.UNITS`), a line per source: JSBSim solid,
    the closed form (thesis Sec. IV) dashed, Hawker Siddeley (Table I) open
    markers only, any other source dotted. A source with no finite value of
    a derivative is left out of that panel; a panel with no data says so. A
    panel whose data span is below :data:`DERIVATIVE_FLAT_TOL` is centred on
    its value.

    Parameters
    ----------
    derivatives : pandas.DataFrame
        ``derivatives.csv``: needs :data:`DERIVATIVE_REQUIRED` (``V_kts``,
        ``source``, ``axes``); the derivative columns ``Xu`` ... ``Mq`` are
        optional.
    out_dir : path-like
        Folder for the PNG files; created if needed.
    transition : {"accelerating", "nonaccelerating"}, optional
        Which transition the data are; sets the captions (Figs. 19-26 only
        for the accelerating transition, 27-36 for both).
    axes : sequence of str, optional
        Which axes systems to draw, default :data:`DERIVATIVE_AXES`; a figure
        is written for each even if the table has no row in it.
    stalled_kts : sequence of (float, float), optional
        Airspeed spans [kt] shaded as the airfoils stalled (:func:`stalled_spans_kts`).

    dataset : str, optional
        The data set the figures are of (``independent``, ``reconstructed``, ...), named in
        their titles; default none named.
    Returns
    -------
    list of pathlib.Path
        ``derivatives_<axes>.png`` for each of ``axes``, in that order.

    Raises
    ------
    ValueError
        If a required column is missing (the message names it), or
        ``transition`` is unknown.
    """
    _require(derivatives, DERIVATIVE_REQUIRED, "derivatives")
    _check_transition(transition)
    out = _out(out_dir)
    grid = _DerivativeGrid()
    try:
        paths = []
        for a in axes:
            grid.draw(derivatives, a, transition, stalled_kts, dataset=dataset)
            paths.append(grid.save(out / f"derivatives_{a}.png"))
    finally:
        plt.close(grid.fig)
    return paths


# --------------------------------------------------------------------------- roots

def _bands(split_kts: Sequence[float]) -> list[tuple[float, float]]:
    edges = sorted({float(s) for s in split_kts if np.isfinite(s)})
    return list(zip([-np.inf] + edges, edges + [np.inf]))


def _band_label(lo: float, hi: float) -> str:
    lo_txt = f"{lo:g}" if np.isfinite(lo) else "0"
    return f"{lo_txt}+ kt" if np.isinf(hi) else f"{lo_txt}-{hi:g} kt"


def _speed_norm(v: np.ndarray) -> tuple[Normalize, np.ndarray]:
    """A linear colour scale of speed shared by the root panels, from 0 kt, and its colour-bar
    ticks (issue 27, item 8: a piecewise scale, each band an equal share, read as 0, 10, 20, 30,
    100, 200 kt evenly spaced, which no reader expects of a colour bar)."""
    hi = max(float(np.max(v)) if v.size else 1.0, 1.0)
    return Normalize(vmin=0.0, vmax=hi), MaxNLocator(nbins=5, steps=[1, 2, 2.5, 5, 10]).tick_values(0.0, hi)


SLOW_FRACTION = 0.12
"""A band's roots within this fraction of its largest magnitude (the phugoid, the slow real
roots) get an inset of their own when they are squeezed there: in the 30+ kt band the
short period reaches 4 rad/s and the phugoid's 0.3 rad/s is a cluster at the origin."""


def _slow_extent(re_: np.ndarray, im: np.ndarray) -> float | None:
    """Half the side of a square view on a band's slow roots, or None if none are squeezed
    (fewer than 3 within :data:`SLOW_FRACTION` of the largest magnitude, or no faster root)."""
    mag = np.hypot(re_, im)
    if mag.size == 0 or not mag.max() > 0:
        return None
    slow = mag < SLOW_FRACTION * mag.max()
    if slow.sum() < 3 or slow.all():
        return None
    return 1.15 * max(float(np.abs(re_[slow]).max()), float(np.abs(im[slow]).max()), 1e-3)


def _root_scatter(ax, re_, im, v, norm, marker, size, z, hollow: bool):
    """Roots coloured by speed: filled, or hollow with the speed's colour on the edge."""
    if hollow:
        return ax.scatter(re_, im, s=size, marker=marker, facecolors="none",
                          edgecolors=plt.get_cmap("viridis")(norm(v)), linewidths=1.0, zorder=z)
    return ax.scatter(re_, im, c=v, cmap="viridis", norm=norm, marker=marker, s=size, edgecolors="k",
                      linewidths=0.3, zorder=z)


@styled
def _roots_figure(roots: pd.DataFrame, transition: str, dataset: str | None = None):
    """Build (not save) the roots figure; the caller closes it."""
    _require(roots, ROOT_REQUIRED, "roots")
    _check_transition(transition)
    v, re_, im = (_numeric(roots[c]) for c in ("V_kts", "re", "im"))
    src = (roots["source"].astype(str).to_numpy() if "source" in roots.columns
           else np.full(len(roots), "roots", dtype=object))
    ok = np.isfinite(v) & np.isfinite(re_) & np.isfinite(im)
    sources = _sources(src[ok])
    extra = iter(_EXTRA_MARKERS * 4)
    markers = {s: _ROOT_MARKERS.get(s) or (next(extra, "o"), 26, 3.3) for s in sources}
    splits = ROOT_BANDS_KTS[transition]
    bands = _bands(splits)
    # A panel per band, and one on the fastest band's slow roots when they are squeezed there
    # (issue 27, item 8: the phugoid cluster was unreadable): (label, band index, half side).
    panels = [(_band_label(lo, hi), i, None) for i, (lo, hi) in enumerate(bands)]
    lo, hi = bands[-1]
    last = ok & (v >= lo) & (v < hi)
    zoom = _slow_extent(re_[last], im[last])
    if zoom is not None:
        panels.append((f"{_band_label(lo, hi)} near the origin", len(bands) - 1, zoom))
    ncols = 3 if len(panels) == 3 else 2
    nrows = -(-len(panels) // ncols)
    height = 4.0 * nrows + 0.9
    fig, axs = plt.subplots(nrows, ncols, figsize=(6.0 * ncols, height), squeeze=False, dpi=DPI)
    fig.subplots_adjust(left=0.07 * 2 / ncols, right=1.0 - 0.115 * 2 / ncols, bottom=0.55 / height,
                        top=1.0 - 0.8 / height, wspace=0.22, hspace=0.32)
    fig.suptitle(_figure_caption(transition, "roots", dataset), x=0.01, ha="left", fontsize="medium")
    norm, cticks = _speed_norm(v[ok])
    mappable = None
    for (label, i, half), ax in zip(panels, axs.flat):
        lo, hi = bands[i]
        in_band = ok & (v >= lo) & (v < hi)
        for s in sources:
            sel = in_band & (src == s)
            if sel.any():
                marker, size, z = markers[s]
                mappable = _root_scatter(ax, re_[sel], im[sel], v[sel], norm, marker, size, z,
                                         hollow=s in _HOLLOW_SOURCES)
        if not in_band.any():
            _no_data(ax, f"no roots at {label}")
        ax.axhline(0.0, color="0.5", linewidth=0.8)
        ax.axvline(0.0, color="0.5", linewidth=0.8)
        ax.set_xlabel("Real part (1/s)")
        ax.set_ylabel("Imaginary part (rad/s)")
        if half is None:
            _title(ax, f"{label} ({thesis_caption(transition, 'roots', i)})")
        else:
            ax.set_xlim(-half, half)
            ax.set_ylim(-half, half)
            _title(ax, f"{label}: the phugoid and the slow real roots")
        ax.grid(True, alpha=0.3)
    for ax in list(axs.flat)[len(panels):]:
        ax.set_visible(False)
    _lean_ticks(*axs.flat)
    _fixed_axis_labels(*axs.flat, y_pt=32.0)
    if mappable is not None:
        sp = fig.subplotpars
        cbar = fig.colorbar(ScalarMappable(norm=norm, cmap="viridis"),
                            cax=fig.add_axes([sp.right + 0.04 / ncols, sp.bottom, 0.03 / ncols, sp.top - sp.bottom]))
        cbar.set_label(_V_LABEL)
        cbar.set_ticks(FixedLocator(cticks))
        handles = [Line2D([], [], linestyle="none", marker=markers[s][0], markersize=4 if s == "jsbsim" else 7,
                          color="0.45", markeredgecolor="0.45" if s in _HOLLOW_SOURCES else "k",
                          markerfacecolor="none" if s in _HOLLOW_SOURCES else "0.6", markeredgewidth=0.8,
                          label=_SOURCE_STYLE.get(s, {}).get("label") or _SOURCE_LABELS.get(s, s)) for s in sources]
        fig.legend(handles=handles, loc="upper right", bbox_to_anchor=(0.99, 1.0 - 0.28 / height),
                   ncol=len(handles), frameon=False)
    return fig


@styled
def root_figures(roots: pd.DataFrame, out_dir: Path | str, transition: str = "accelerating",
                 dataset: str | None = None) -> list[Path]:
    """Plot the stability roots in the complex plane, a panel per speed band.

    The bands are the thesis's (:data:`ROOT_BANDS_KTS`): 0-30 and 30+ kt for
    the accelerating transition (Figs. 37-38), 0-25, 25-90, 90-125 and 125+
    kt for the nonaccelerating one (Figs. 39-42). Every root is drawn (the
    thesis shows only the upper half plane; here the conjugates mirror each
    other), coloured by speed on one colour scale shared by the panels (one
    colour bar; each band gets an equal share of the colour map), with a
    marker per source (JSBSim circles, closed form triangles, FGLinearization
    squares). A band with no roots says so.

    Parameters
    ----------
    roots : pandas.DataFrame
        ``roots.csv``: needs :data:`ROOT_REQUIRED` (``V_kts``, ``re``,
        ``im``); ``source`` is optional. Rows with non-finite values are
        skipped.
    out_dir : path-like
        Folder for the PNG file; created if needed.
    transition : {"accelerating", "nonaccelerating"}, optional
        Which transition the data are; sets the bands and captions.

    dataset : str, optional
        The data set the figures are of (``independent``, ``reconstructed``, ...), named in
        their titles; default none named.
    Returns
    -------
    list of pathlib.Path
        ``[out_dir / "roots.png"]``.

    Raises
    ------
    ValueError
        If a required column is missing (the message names it), or
        ``transition`` is unknown.
    """
    fig = _roots_figure(roots, transition, dataset)
    return [save_figure(fig, _out(out_dir) / FILE_NAMES[-1])]


# --------------------------------------------------------------------------- all

def transition_figures(timeseries: pd.DataFrame | None, derivatives: pd.DataFrame | None,
                       roots: pd.DataFrame | None, out_dir: Path | str,
                       transition: str = "accelerating", dataset: str | None = None) -> list[Path]:
    """Write the five figures of a transition (:data:`FILE_NAMES`).

    Parameters
    ----------
    timeseries, derivatives, roots : pandas.DataFrame or None
        ``timeseries.csv``, ``derivatives.csv``, ``roots.csv`` (see
        :func:`performance_figures`, :func:`derivative_figures`,
        :func:`root_figures`); ``None`` skips that group of figures. An
        empty table still gets its figures, with "no data" notes.
    out_dir : path-like
        Folder for the PNG files; created if needed.
    transition : {"accelerating", "nonaccelerating"}, optional
        Which transition the tables are; sets the captions and root bands.

    dataset : str, optional
        The data set the figures are of (``independent``, ``reconstructed``, ...), named in
        their titles; default none named.
    Returns
    -------
    list of pathlib.Path
        In this order: ``performance.png``, ``derivatives_body_ac.png``,
        ``derivatives_body_cg.png``, ``derivatives_wind_ac.png``,
        ``roots.png`` (less any group skipped).

    Raises
    ------
    ValueError
        If ``transition`` is unknown or a table lacks a required column (the
        message names it); both are checked before anything is drawn.
    """
    _check_transition(transition)
    for df, cols, what in ((timeseries, PERFORMANCE_REQUIRED, "timeseries"),
                           (derivatives, DERIVATIVE_REQUIRED, "derivatives"),
                           (roots, ROOT_REQUIRED, "roots")):
        if df is not None:
            _require(df, cols, what)
    paths: list[Path] = []
    if timeseries is not None:
        paths += performance_figures(timeseries, out_dir, transition, dataset)
    if derivatives is not None:
        paths += derivative_figures(derivatives, out_dir, transition, stalled_kts=stalled_spans_kts(timeseries),
                                    dataset=dataset)
    if roots is not None:
        paths += root_figures(roots, out_dir, transition, dataset)
    return paths


# --------------------------------------------------------------------------- time histories

TIME_HISTORY_PANELS = (
    (("V_kts",), "Airspeed V", 0.1), (("h_ft",), "Altitude h", 0.1), (("theta_deg",), "Pitch attitude theta", 0.01),
    (("q_deg_sec",), "Pitch rate q", 0.01), (("alpha_deg",), "Angle of attack alpha", 0.01),
    (("u_fps", "w_fps"), "Body velocities u, w", 0.01), (("nozzle_deg",), "Nozzle angle", 0.01),
    (("stick_in",), "Stick", 0.001), (("tail_incidence_deg",), "Tail incidence i_t", 0.01),
    (("rcs_moment_lbft",), "Reaction-control moment", 1.0),
    (("thrust_cold_lbf", "thrust_hot_lbf"), "Nozzle thrusts, cold and hot", 1.0),
)
"""The panels of :func:`time_history_figure`: the columns of each (those present are drawn),
its title and its resolution (in the column's unit: a change smaller is not worth an axis, so a
panel that varies less is drawn as constant, centred on its value, and says so, instead of
magnifying round-off); a panel none of whose columns is present is left out."""

_TIME_HISTORY_LEGEND = {"u_fps": "u (body x, forward)", "w_fps": "w (body z, down)",
                        "thrust_cold_lbf": "cold (front nozzles)", "thrust_hot_lbf": "hot (rear nozzles)"}


@styled
def _time_history_figure(timeseries: pd.DataFrame, units: dict, title: str):
    """Build (not save) the time-history figure; the caller closes it."""
    _require(timeseries, ("t_s",), "timeseries")
    panels = [p for p in TIME_HISTORY_PANELS if any(c in timeseries.columns for c in p[0])]
    if not panels:
        raise InputError(f"timeseries has none of the columns of a time history "
                         f"({', '.join(c for cols, _, _ in TIME_HISTORY_PANELS for c in cols)})")
    t = _numeric(timeseries["t_s"])
    ncols = 3
    nrows = -(-len(panels) // ncols)
    fig, axs = plt.subplots(nrows, ncols, figsize=(13.0, 2.5 * nrows + 0.6), dpi=DPI, sharex=True, squeeze=False)
    fig.subplots_adjust(left=0.06, right=0.99, bottom=0.45 / (2.5 * nrows + 0.6), top=1.0 - 0.75 / (2.5 * nrows + 0.6),
                        wspace=0.26,
                        hspace=0.32)
    fig.suptitle(title, x=0.01, ha="left", fontsize="medium")
    slow = (_numeric(timeseries["V_kts"]) <= LOW_SPEED_KTS) if "V_kts" in timeseries.columns else np.zeros(len(t), bool)
    stalled = (_runs(t, _numeric(timeseries["airfoils_flying"]) < 0.5) if "airfoils_flying" in timeseries.columns
               else [])
    if stalled:
        fig.text(0.99, 1.0 - 0.3 / (2.5 * nrows + 0.6), f"shaded: {_STALLED_LABEL}", ha="right", va="top",
                 fontsize="small", color="0.3")
    for ax, (cols, name, resolution) in zip(axs.flat, panels):
        present = [c for c in cols if c in timeseries.columns]
        drawn = []
        for i, c in enumerate(present):
            y = _numeric(timeseries[c]).copy()
            if c == "alpha_deg":
                y[slow] = np.nan
            ax.plot(t, y, color=f"C{i}", label=_TIME_HISTORY_LEGEND.get(c, c) if len(present) > 1 else None)
            drawn.append(y[np.isfinite(y)])
        for lo, hi in stalled:
            ax.axvspan(lo, hi, **_STALLED_STYLE)
        y = np.concatenate(drawn)
        unit = units.get(present[0], "")
        lim = _flat_limits(y, resolution, 10.0 * resolution)
        if lim is not None:
            ax.set_ylim(*lim)
            ax.text(0.02, 0.97, f"constant to within {resolution:g} {unit.split(',')[0]}", transform=ax.transAxes,
                    ha="left", va="top", **_NOTE)
        ax.ticklabel_format(axis="y", useOffset=False)
        if c == "alpha_deg" and slow.any():
            ax.text(0.98, 0.03, f"drawn where V > {LOW_SPEED_KTS:g} kt", transform=ax.transAxes, ha="right",
                    va="bottom", **_NOTE)
        if len(present) > 1:
            ax.legend(loc="best", fontsize="x-small")
        ax.set_ylabel(f"({unit})" if unit else "")
        _title(ax, name)
        ax.grid(True, alpha=0.3)
    for ax in axs[-1]:
        ax.set_xlabel("Time t (s)")
    for ax in list(axs.flat)[len(panels):]:
        ax.set_visible(False)
    for k in range(len(panels), nrows * ncols):  # the panel above an empty one carries the time axis
        above = k - ncols
        if above >= 0:
            axs.flat[above].set_xlabel("Time t (s)")
            axs.flat[above].xaxis.set_tick_params(labelbottom=True)
    _lean_ticks(*axs.flat[:len(panels)])
    return fig


@styled
def time_history_figure(timeseries: pd.DataFrame, path: Path | str, units: dict, title: str) -> Path:
    """Plot a flight's time history: each quantity of :data:`TIME_HISTORY_PANELS` present in
    ``timeseries`` against time, three panels a row, its unit on its axis (issue 21).

    Angle of attack is drawn only where V > :data:`LOW_SPEED_KTS` when the airspeed is known
    (it is undefined near V = 0, as in :func:`performance_figures`).

    Parameters
    ----------
    timeseries : pandas.DataFrame
        ``timeseries.csv`` of the flown transition or of the hover; needs ``t_s`` [s].
    path : path-like
        The PNG file.
    units : dict
        Column -> unit, as the CSV's header (``TIMESERIES_UNITS``, the hover's ``COLUMNS``).
    title : str
        The figure's title.

    Returns
    -------
    pathlib.Path

    Raises
    ------
    ValueError
        If ``t_s`` is missing or no panel's column is present.
    """
    return save_figure(_time_history_figure(timeseries, units, title), path)


_FORM_STYLE = {
    "jsbsim": dict(color="C0", linestyle="-", linewidth=2.0, label="JSBSim (flown / trimmed)"),
    "derived": dict(color="C1", linestyle="--", label="closed form, derived"),
    "printed": dict(color="C2", linestyle=":", label="closed form, Sec. IV printed"),
    "fortran": dict(color="C3", linestyle="-.", label="closed form, App. B Fortran"),
}


@styled
def forms_figure(curves: dict, path: Path | str, title: str = "") -> Path:
    """The FDM beside the closed form's forms along both transitions: M_w about the CG and
    the largest real part of the roots against airspeed.

    Parameters
    ----------
    curves : dict
        transition (``accelerating``, ``nonaccelerating``) -> {source: (V_kts, Mw [1/(ft s)],
        max_re [1/s])}, sources ``jsbsim``, ``derived``, ``printed``, ``fortran``.
    path : path
        The PNG file.
    title : str
        The figure's title.

    Returns
    -------
    pathlib.Path
    """
    fig, axes = plt.subplots(2, 2, figsize=(10.0, 6.5), sharex="col")
    for j, transition in enumerate(("accelerating", "nonaccelerating")):
        for source, (V, Mw, re) in curves.get(transition, {}).items():
            style = _FORM_STYLE.get(source, dict(label=source))
            axes[0, j].plot(V, Mw, **style)
            axes[1, j].plot(V, re, **style)
        axes[0, j].axhline(0.0, color="0.6", linewidth=0.6)
        axes[1, j].axhline(0.0, color="0.6", linewidth=0.6)
        _title(axes[0, j], f"{transition} transition: M_w about the CG")
        _title(axes[1, j], f"{transition} transition: largest real part of the roots")
        axes[0, j].set_ylabel("M_w (1/(ft s))")
        axes[1, j].set_ylabel("max Re s (1/s); > 0 unstable")
        axes[1, j].set_xlabel("True airspeed (kt)")
    axes[0, 0].legend(loc="best")
    if title:
        fig.suptitle(title, fontsize="medium")
    fig.subplots_adjust(left=0.08, right=0.98, bottom=0.08, top=0.90 if title else 0.95, hspace=0.25, wspace=0.25)
    return save_figure(fig, path)
