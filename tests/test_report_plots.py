"""pyanalysis.report.plots: five multi-panel PNGs per transition, captions citing the right thesis figures.

One rendered set is shared by the file tests (module-scoped fixture); the caption and
axis-limit tests build figures without saving them or call the pure caption functions.
"""

import struct

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import pytest

from pyanalysis.derivatives import DERIVATIVES, UNITS
from pyanalysis.report import plots
from pyanalysis.report.plots import (ANGLE_FLAT_HALF_RANGE_DEG, FILE_NAMES, LOW_SPEED_KTS, thesis_caption,
                                     thesis_figure, transition_figures)

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
HS_SPEEDS = (50.0, 75.0, 100.0, 125.0, 150.0, 175.0, 200.0)


# --------------------------------------------------------------------------- synthetic tables

def _timeseries(n=120, accelerating=True):
    """A transition's time series; the accelerating one has the hover's meaningless
    alpha = -81 deg, gamma = +87 deg at 0.1 kt."""
    v = np.linspace(0.0, 230.0, n)
    v[1] = 0.1
    alpha = np.where(v > 30, 3.0 - 0.01 * (v - 100) ** 2 / 50, -5.0 + v / 10)
    gamma = 3.0 + v / 100
    if accelerating:
        alpha[1], gamma[1] = -81.0, 87.0
    t = np.linspace(0.0, 24.0, n) if accelerating else np.full(n, np.nan)
    return pd.DataFrame({"t_s": t, "V_kts": v, "alpha_deg": alpha, "gamma_deg": gamma, "theta_deg": 6.0,
                         "nozzle_deg": np.linspace(84.0, 0.0, n), "rpm_pct": 95.0, "h_ft": 500.0})


def _derivatives(n=10):
    """derivatives.csv: jsbsim and closed_form at n points in 3 axes, Hawker Siddeley at
    the Table I speeds in body_ac and wind_ac (no Zwdot, Zq, Mwdot)."""
    rows = []
    for p, v in enumerate(np.linspace(0.0, 230.0, n)):
        for source, f in (("jsbsim", 1.0), ("closed_form", 1.05)):
            for k, axes in enumerate(plots.DERIVATIVE_AXES):
                vals = {name: -f * 0.01 * (i + 1) * (1.0 + v / 100.0) * (1.0 + 0.1 * k)
                        for i, name in enumerate(DERIVATIVES)}
                rows.append({"point": p, "V_kts": v, "alpha_deg": 0.0, "theta_deg": 6.0,
                             "nozzle_deg": 84.0 - v / 3, "source": source, "frame": axes, **vals})
    for v in HS_SPEEDS:
        for axes in ("body_ac", "wind_ac"):
            vals = {name: -0.011 * (i + 1) * (1.0 + v / 100.0) for i, name in enumerate(DERIVATIVES)}
            vals.update(Zwdot=np.nan, Zq=np.nan, Mwdot=np.nan)
            rows.append({"point": pd.NA, "V_kts": v, "alpha_deg": 2.0, "theta_deg": np.nan, "nozzle_deg": np.nan,
                         "source": "hawker_siddeley", "frame": axes, **vals})
    return pd.DataFrame(rows)


def _roots(speeds=(0.0, 10.0, 20.0, 40.0, 60.0, 100.0, 130.0, 200.0)):
    rows = []
    for p, v in enumerate(speeds):
        for source in ("jsbsim", "closed_form", "fglinearization"):
            for re_, im in ((-0.5, 0.0), (-1.2 - v / 200, 0.0), (0.1 - v / 1000, 0.3), (0.1 - v / 1000, -0.3)):
                rows.append({"point": p, "V_kts": v, "source": source, "re": re_, "im": im,
                             "t_double_s": np.nan, "t_half_s": np.nan, "period_s": np.nan, "mode_name": ""})
    return pd.DataFrame(rows)


def _assert_png(path, min_bytes=5000):
    data = path.read_bytes()
    assert data[:8] == PNG_SIGNATURE, path
    assert len(data) > min_bytes, (path, len(data))
    width, height = struct.unpack(">II", data[16:24])      # IHDR
    assert width >= 800 and height >= 300, (path, width, height)


def _titles(fig):
    return [ax.get_title(loc="right") for ax in fig.axes if ax.get_visible() and ax.get_title(loc="right")]


@pytest.fixture(scope="module")
def rendered(tmp_path_factory):
    out = tmp_path_factory.mktemp("figures") / "accelerating"
    return out, transition_figures(_timeseries(), _derivatives(), _roots(), out, transition="accelerating")


@pytest.fixture
def closing():
    """Figures built by a test, closed after it."""
    figs = []
    yield figs.append
    for fig in figs:
        plt.close(fig)


# --------------------------------------------------------------------------- files

def test_five_valid_pngs_in_order(rendered):
    out, paths = rendered
    assert [p.name for p in paths] == list(FILE_NAMES) == [
        "performance.png", "derivatives_body_ac.png", "derivatives_body_cg.png", "derivatives_wind_ac.png",
        "roots.png"]
    assert all(p.parent == out for p in paths)
    assert sorted(f.name for f in out.iterdir()) == sorted(FILE_NAMES)     # nothing else (no per-derivative files)
    for p in paths:
        _assert_png(p)


def test_every_figure_is_closed(rendered):
    assert plt.get_fignums() == []


def test_nonaccelerating_transition_writes_the_same_files(tmp_path):
    ts = _timeseries(accelerating=False)
    ts["gamma_deg"] = 1e-14 * np.random.default_rng(1).standard_normal(len(ts))
    paths = transition_figures(ts, _derivatives(n=4), _roots(), tmp_path, transition="nonaccelerating")
    assert [p.name for p in paths] == list(FILE_NAMES)
    for p in paths:
        _assert_png(p)
    assert plt.get_fignums() == []


@pytest.mark.parametrize("table, column", [("timeseries", "gamma_deg"), ("derivatives", "frame"),
                                           ("roots", "im")])
def test_missing_required_column_raises_before_drawing(tmp_path, table, column):
    tables = {"timeseries": _timeseries(10), "derivatives": _derivatives(3), "roots": _roots((0.0, 50.0))}
    tables[table] = tables[table].drop(columns=[column])
    with pytest.raises(ValueError, match=f"{table}: missing required column.*'{column}'"):
        transition_figures(tables["timeseries"], tables["derivatives"], tables["roots"], tmp_path / "f")
    assert not (tmp_path / "f").exists()          # checked before anything is drawn


@pytest.mark.parametrize("transition", ["steady", "Accelerating", ""])
def test_unknown_transition_raises(tmp_path, transition):
    with pytest.raises(ValueError, match="transition must be one of 'accelerating', 'nonaccelerating'"):
        transition_figures(None, None, None, tmp_path, transition=transition)
    with pytest.raises(ValueError, match="transition"):
        thesis_figure(transition, "body_cg", "Xu")


def test_empty_tables_still_write_the_figures(tmp_path):
    # the building blocks of transition_figures (one derivative figure, to keep the test fast)
    paths = (plots.performance_figures(_timeseries().iloc[:0], tmp_path, "nonaccelerating")
             + plots.derivative_figures(_derivatives().iloc[:0], tmp_path, "nonaccelerating", axes=("wind_ac",))
             + plots.root_figures(_roots().iloc[:0], tmp_path, "nonaccelerating"))
    assert [p.name for p in paths] == ["performance.png", "derivatives_wind_ac.png", "roots.png"]
    for p in paths:
        _assert_png(p, min_bytes=2000)
    assert plt.get_fignums() == []


def test_none_skips_a_group(tmp_path):
    paths = transition_figures(None, None, _roots(), tmp_path)
    assert [p.name for p in paths] == ["roots.png"]


def test_all_nan_source_still_writes_and_keeps_the_others(tmp_path, closing):
    der = _derivatives()
    der.loc[der["source"] == "jsbsim", list(DERIVATIVES)] = np.nan
    der = der.drop(columns=["Mq"])                    # a derivative column may be missing altogether
    paths = plots.derivative_figures(der, tmp_path, axes=("body_ac",))
    assert [p.name for p in paths] == ["derivatives_body_ac.png"]
    _assert_png(paths[0])
    fig = plots._derivative_figure(der, "body_ac", "accelerating")
    closing(fig)
    panels = dict(zip(DERIVATIVES, fig.axes))
    labels = lambda ax: sorted(l.get_label() for l in ax.lines if not l.get_label().startswith("_"))  # noqa: E731
    assert labels(panels["Xu"]) == ["Hawker Siddeley (Table I)", "closed form (thesis Sec. IV)"]
    assert labels(panels["Zwdot"]) == ["closed form (thesis Sec. IV)"]   # Hawker Siddeley gave none
    assert labels(panels["Mq"]) == []
    assert any("no finite Mq data" in t.get_text() for t in panels["Mq"].texts)


def test_line_styles_per_source(closing):
    fig = plots._derivative_figure(_derivatives(), "body_ac", "accelerating")
    closing(fig)
    style = {l.get_label(): (l.get_linestyle(), l.get_marker(), l.get_markerfacecolor())
             for l in fig.axes[0].lines if not l.get_label().startswith("_")}
    assert style["JSBSim"][0] == "-"
    assert style["closed form (thesis Sec. IV)"][0] == "--"
    assert style["Hawker Siddeley (Table I)"] == ("None", "o", "none")
    other = _derivatives(3).assign(source="wind_tunnel")
    fig2 = plots._derivative_figure(other, "body_ac", "accelerating")
    closing(fig2)
    assert [l.get_linestyle() for l in fig2.axes[0].lines if l.get_label() == "wind_tunnel"] == [":"]


def test_axis_labels_use_the_package_units(closing):
    fig = plots._derivative_figure(_derivatives(3), "body_cg", "accelerating")
    closing(fig)
    for name, ax in zip(DERIVATIVES, fig.axes):
        assert ax.get_ylabel().endswith(f"({UNITS[name]})"), name
    assert not hasattr(plots, "DERIVATIVE_UNITS")     # one copy of the units, in pyanalysis.derivatives


# --------------------------------------------------------------------------- captions

ACCEL_BODY_AC = {"Xu": 19, "Xw": 20, "Zu": 21, "Zw": 22, "Mu": 23, "Mw": 24, "Mwdot": 25, "Mq": 26}
BODY_CG = {"Xu": 27, "Xw": 28, "Zu": 29, "Zw": 30, "Zwdot": 31, "Zq": 32, "Mu": 33, "Mw": 34, "Mwdot": 35, "Mq": 36}


@pytest.mark.parametrize("transition, group, key, figure", [
    ("accelerating", "performance", "nozzle_deg", 15),
    ("nonaccelerating", "performance", "nozzle_deg", 16),
    ("accelerating", "performance", "alpha_deg", 17),
    ("accelerating", "performance", "gamma_deg", 18),
    ("nonaccelerating", "performance", "alpha_deg", None),
    ("nonaccelerating", "performance", "gamma_deg", None),
    *[("accelerating", "body_ac", k, ACCEL_BODY_AC.get(k)) for k in DERIVATIVES],
    *[("nonaccelerating", "body_ac", k, None) for k in DERIVATIVES],
    *[(tr, "body_cg", k, BODY_CG[k]) for tr in ("accelerating", "nonaccelerating") for k in DERIVATIVES],
    *[(tr, "wind_ac", k, None) for tr in ("accelerating", "nonaccelerating") for k in DERIVATIVES],
    ("accelerating", "roots", 0, 37), ("accelerating", "roots", 1, 38),
    ("nonaccelerating", "roots", 0, 39), ("nonaccelerating", "roots", 1, 40),
    ("nonaccelerating", "roots", 2, 41), ("nonaccelerating", "roots", 3, 42),
])
def test_thesis_figure_mapping(transition, group, key, figure):
    assert thesis_figure(transition, group, key) == figure
    caption = thesis_caption(transition, group, key)
    assert caption.startswith(f"cf. thesis Fig. {figure}") if figure else caption == "no thesis figure"


def test_body_ac_captions_by_transition(closing):
    der = _derivatives(3)
    acc = plots._derivative_figure(der, "body_ac", "accelerating")
    non = plots._derivative_figure(der, "body_ac", "nonaccelerating")
    closing(acc), closing(non)
    assert _titles(acc) == [f"cf. thesis Fig. {ACCEL_BODY_AC[k]}" if k in ACCEL_BODY_AC else "no thesis figure"
                            for k in DERIVATIVES]
    assert "Figs. 19-26" in acc._suptitle.get_text() and "Hawker Siddeley" in acc._suptitle.get_text()
    # the nonaccelerating transition must not claim the accelerating one's Hawker Siddeley comparison
    assert _titles(non) == ["no thesis figure"] * len(DERIVATIVES)
    assert non._suptitle.get_text().startswith("Nonaccelerating transition")
    assert "no thesis figure" in non._suptitle.get_text()


def test_body_cg_captions_cite_figs_27_to_36_for_both(closing):
    for transition in ("accelerating", "nonaccelerating"):
        fig = plots._derivative_figure(_derivatives(3), "body_cg", transition)
        closing(fig)
        assert _titles(fig) == [f"cf. thesis Fig. {BODY_CG[k]}" for k in DERIVATIVES]


def test_performance_captions_by_transition(closing):
    acc = plots._performance_figure(_timeseries(20), "accelerating")
    non = plots._performance_figure(_timeseries(20, accelerating=False), "nonaccelerating")
    closing(acc), closing(non)
    assert _titles(acc) == ["Nozzle angle (cf. thesis Fig. 15)", "Angle of attack (cf. thesis Fig. 17)",
                            "Angle of climb (cf. thesis Fig. 18)"]
    assert _titles(non) == ["Nozzle angle (cf. thesis Fig. 16)", "Angle of attack (no thesis figure)",
                            "Angle of climb (no thesis figure)"]


@pytest.mark.parametrize("transition, expected", [
    ("accelerating", ["0-30 kt (cf. thesis Fig. 37)", "30+ kt (cf. thesis Fig. 38, 30-135 kt)"]),
    ("nonaccelerating", ["0-25 kt (cf. thesis Fig. 39)", "25-90 kt (cf. thesis Fig. 40)",
                         "90-125 kt (cf. thesis Fig. 41)", "125+ kt (cf. thesis Fig. 42)"]),
])
def test_root_bands_and_captions(closing, transition, expected):
    fig = plots._roots_figure(_roots(), transition)
    closing(fig)
    assert _titles(fig) == expected
    panels = [ax for ax in fig.axes if ax.get_title(loc="right")]
    # a root at a split speed goes into the faster band; 130 kt is in the last band of both
    n_offsets = [sum(len(c.get_offsets()) for c in ax.collections) for ax in panels]
    assert sum(n_offsets) == len(_roots())
    assert n_offsets[-1] >= 12 * 2            # 130 and 200 kt, 3 sources x 4 roots each


# --------------------------------------------------------------------------- axis limits

def test_alpha_and_gamma_ranges_ignore_the_hover_points(closing):
    ts = _timeseries()
    assert (ts.alpha_deg == -81.0).any() and (ts.gamma_deg == 87.0).any()
    fig = plots._performance_figure(ts, "accelerating")
    closing(fig)
    _, alpha_ax, gamma_ax = fig.axes
    lo, hi = alpha_ax.get_ylim()
    assert lo > -81.0
    fast = ts[ts.V_kts > LOW_SPEED_KTS]
    assert lo <= fast.alpha_deg.min() and hi >= fast.alpha_deg.max()
    assert gamma_ax.get_ylim()[1] < 87.0
    for ax in (alpha_ax, gamma_ax):
        assert any(f"drawn from V > {LOW_SPEED_KTS:g} kt" in t.get_text() for t in ax.texts)
    # the meaningless hover angles are not drawn (a vertical spike at V = 0 otherwise)
    assert -81.0 not in alpha_ax.lines[0].get_ydata()
    assert np.all(alpha_ax.lines[0].get_xdata() > LOW_SPEED_KTS)


def test_constant_climb_angle_is_not_plotted_as_noise(closing):
    ts = _timeseries(accelerating=False)
    ts["gamma_deg"] = 1e-14 * np.random.default_rng(0).random(len(ts))
    fig = plots._performance_figure(ts, "nonaccelerating")
    closing(fig)
    lo, hi = fig.axes[2].get_ylim()
    assert lo == pytest.approx(-ANGLE_FLAT_HALF_RANGE_DEG) and hi == pytest.approx(ANGLE_FLAT_HALF_RANGE_DEG)
    # the steady transition (t_s NaN) is drawn in order of speed
    x = fig.axes[0].lines[0].get_xdata()
    assert np.all(np.diff(x) >= 0)


def test_constant_derivative_is_not_plotted_as_noise(closing):
    der = _derivatives(6)
    der["Zwdot"] = 1e-16 * np.random.default_rng(0).random(len(der)) - 2e-3
    fig = plots._derivative_figure(der, "body_cg", "accelerating")
    closing(fig)
    lo, hi = dict(zip(DERIVATIVES, fig.axes))["Zwdot"].get_ylim()
    assert 0.5 * (lo + hi) == pytest.approx(-2e-3)
    assert hi - lo == pytest.approx(2 * 1e-3)        # half-range: a tenth of the value, at least 1e-3


def test_figure_titles_name_the_data_set(closing):
    """Given a data set, the figure titles name it (every output names its own); passed to the
    figures explicitly (issue 28, item 3: it reached them through a ContextVar)."""
    fig = plots._performance_figure(_timeseries(), "accelerating", dataset="reconstructed")
    closing(fig)
    assert "(reconstructed data set)" in fig._suptitle.get_text()
    fig2 = plots._performance_figure(_timeseries(), "accelerating")
    closing(fig2)
    assert "data set" not in fig2._suptitle.get_text()


# --------------------------------------------------------------------------- time histories

def test_time_history_draws_what_is_there_against_time_with_units():
    """Issue 21: a panel per quantity present (the synthetic series has V, h, theta, alpha,
    nozzle), each with its unit; theta = 6 deg and h = 500 ft throughout are drawn as
    constant and say so, not as an axis of round-off; alpha is left out near V = 0."""
    units = {"V_kts": "kt", "h_ft": "ft", "theta_deg": "deg", "alpha_deg": "deg", "nozzle_deg": "deg"}
    fig = plots._time_history_figure(_timeseries(), units, "t")
    try:
        shown = [ax for ax in fig.axes if ax.get_visible()]
        titles = [ax.get_title(loc="right") for ax in shown]
        assert titles == ["Airspeed V", "Altitude h", "Pitch attitude theta", "Angle of attack alpha", "Nozzle angle"]
        assert [ax.get_ylabel() for ax in shown] == ["(kt)", "(ft)", "(deg)", "(deg)", "(deg)"]
        notes = {ax.get_title(loc="right"): " ".join(t.get_text() for t in ax.texts) for ax in shown}
        assert "constant to within" in notes["Pitch attitude theta"] and "constant" in notes["Altitude h"]
        assert "constant" not in notes["Airspeed V"]
        lo, hi = shown[2].get_ylim()
        assert lo < 6.0 < hi and hi - lo == pytest.approx(0.2)  # 10 x the 0.01 deg resolution each side
        alpha = shown[3].lines[0].get_ydata()
        assert np.isnan(alpha[1])  # 0.1 kt: the meaningless -81 deg is not drawn
        assert {ax.get_xlabel() for ax in shown[-3:]} == {"Time t (s)"}
    finally:
        plt.close(fig)


def test_time_history_needs_time(tmp_path):
    with pytest.raises(ValueError, match="t_s"):
        plots.time_history_figure(_timeseries().drop(columns="t_s"), tmp_path / "x.png", {}, "t")
    with pytest.raises(ValueError, match="none of the columns"):
        plots.time_history_figure(pd.DataFrame({"t_s": [0.0, 1.0]}), tmp_path / "x.png", {}, "t")


def test_the_stall_switch_is_shaded_where_the_flight_had_its_airfoils_stalled():
    """Issue 21: the App. B switch (the derivatives jump between the 20 and 30 kt points) was
    not marked. The speeds of timeseries.csv's airfoils_flying = 0 samples, in time order, are
    shaded on every derivative panel and named in the legend; a flight without the column
    shades nothing."""
    ts = _timeseries()
    ts["airfoils_flying"] = (ts.V_kts > 25.0).astype(int)
    spans = plots.stalled_spans_kts(ts)
    stalled_v = ts.V_kts[ts.V_kts <= 25.0]
    assert spans == [(stalled_v.min(), stalled_v.max())]
    assert plots.stalled_spans_kts(ts.drop(columns="airfoils_flying")) == []
    grid = plots._DerivativeGrid()
    try:
        fig = grid.draw(_derivatives(), "body_ac", "accelerating", spans)
        for ax in grid.panels.values():
            (span,) = ax.patches
            x0, x1 = span.get_extents().x0, span.get_extents().x1  # display units: compare in data
            lo, hi = ax.transData.inverted().transform([[x0, 0], [x1, 0]])[:, 0]
            assert (lo, hi) == pytest.approx(spans[0])
        assert "airfoils stalled (App. B: no lift)" in [t.get_text() for t in fig.legends[0].get_texts()]
    finally:
        plt.close(grid.fig)


def test_importing_the_figures_leaves_the_users_backend_alone():
    """Issue 18: report/plots.py called matplotlib.use("Agg") on import, switching a notebook's
    backend; the command-line tools choose Agg (pyanalysis.cli.run), the library does not."""
    import os
    import subprocess
    import sys
    code = ("import matplotlib; matplotlib.use('svg'); import pyanalysis.report.plots, pyanalysis.report.lateral_tables, "
            "pyanalysis.studies.figures; print(matplotlib.get_backend())")
    env = {k: v for k, v in os.environ.items() if k != "MPLBACKEND"}
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=60)
    assert r.returncode == 0 and r.stdout.strip() == "svg", r.stderr


# --------------------------------------------------------------------------- issue 27, item 8

def test_root_colour_bar_is_linear_in_speed_from_zero(closing):
    """The colour bar: equal steps of colour are equal steps of speed, from 0 kt to the fastest
    root's speed (it was piecewise, each speed band an equal share)."""
    from matplotlib.colors import Normalize
    fig = plots._roots_figure(_roots(), "accelerating")
    closing(fig)
    bar = [ax for ax in fig.axes if ax.get_ylabel() == "Airspeed V (kt)"]
    assert len(bar) == 1
    norm = bar[0]._colorbar.mappable.norm
    assert type(norm) is Normalize and (norm.vmin, norm.vmax) == (0.0, 200.0)
    assert norm(50.0) == pytest.approx(0.25) and norm(150.0) == pytest.approx(0.75)


def test_squeezed_slow_roots_get_a_panel_of_their_own(closing):
    """A short period reaching 4 rad/s beside a phugoid of 0.05 rad/s: the fastest band gets a
    panel near the origin that holds the phugoid's roots, square, within 15 % of its extent."""
    rows = []
    for p, v in enumerate((40.0, 100.0, 200.0)):
        for re_, im in ((-1.0, 4.0), (-1.0, -4.0), (-0.01, 0.05), (-0.01, -0.05), (-0.03, 0.0)):
            rows.append({"point": p, "V_kts": v, "source": "jsbsim", "re": re_, "im": im})
    fig = plots._roots_figure(pd.DataFrame(rows), "accelerating")
    closing(fig)
    titles = _titles(fig)
    assert titles[-1] == "30+ kt near the origin: the phugoid and the slow real roots"
    zoom = [ax for ax in fig.axes if ax.get_title(loc="right") == titles[-1]][0]
    half = zoom.get_xlim()[1]
    assert zoom.get_xlim() == (-half, half) and zoom.get_ylim() == (-half, half)
    assert half == pytest.approx(0.05 * 1.15)  # the phugoid's 0.05 rad/s and the 15 % margin


def test_closed_form_roots_are_hollow_behind_jsbsims(closing):
    """Where the sources agree each marker still shows: JSBSim's filled on top, the closed
    form's hollow and larger behind (the closed form's hid JSBSim's)."""
    fig = plots._roots_figure(_roots(), "accelerating")
    closing(fig)
    ax = [a for a in fig.axes if a.get_title(loc="right").startswith("30+")][0]
    by_z = sorted(ax.collections, key=lambda c: c.get_zorder())
    top = by_z[-1]
    assert len(top.get_facecolors()) and top.get_facecolors()[0][3] == 1.0  # filled: JSBSim
    hollow = [c for c in ax.collections if len(c.get_facecolors()) == 0]
    assert hollow and all(c.get_zorder() < top.get_zorder() for c in hollow)
    assert all(c.get_sizes()[0] > top.get_sizes()[0] for c in hollow)


def test_panel_titles_stand_clear_of_the_axis_offset(closing):
    """A y axis drawn with an offset ("1e-3", top left) and its panel's title (right) do not
    overlap (they collided on the derivative figures)."""
    d = _derivatives()
    d["Mwdot"] = 1e-4 * (1.0 + np.linspace(0.0, 1.0, len(d)))  # of order 1e-4 1/ft, as flown
    fig = plots._derivative_figure(d, "body_cg", "accelerating")
    closing(fig)
    fig.canvas.draw()
    r = fig.canvas.get_renderer()
    checked = 0
    for ax in fig.axes:
        off = ax.yaxis.get_offset_text()
        if off.get_text() and ax.get_title(loc="right"):
            assert not off.get_window_extent(r).overlaps(ax._right_title.get_window_extent(r)), ax.get_title(loc="right")
            checked += 1
    assert checked >= 1
