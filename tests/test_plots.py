"""pyanalysis.plots: the figures are written as valid PNGs from small synthetic tables."""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from pyanalysis.axes import DERIVATIVES
from pyanalysis.plots import all_figures, derivative_figures, performance_figures, root_figures

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def _timeseries():
    t = np.linspace(0.0, 20.0, 6)
    v = np.array([0.0, 10.0, 30.0, 60.0, 100.0, 140.0])
    return pd.DataFrame({
        "t_s": t, "V_kts": v, "alpha_deg": [0.0, -8.0, -5.0, 2.0, 5.0, 6.0],
        "gamma_deg": [0.0, 1.0, 2.0, 3.0, 2.0, np.nan], "theta_deg": 5.0,
        "nozzle_deg": [90.0, 80.0, 55.0, 40.0, 20.0, 0.0], "rpm_pct": 95.0, "stick_in": 0.0,
        "tail_incidence_deg": -2.0, "rcs_moment_lbft": 0.0, "thrust_cold_lbf": 6000.0,
        "thrust_hot_lbf": 6500.0, "h_ft": 500.0,
    })


def _derivatives():
    rows = []
    for v in (0.0, 50.0, 100.0, 150.0, 200.0):
        for source in ("jsbsim", "closed_form", "hawker_siddeley"):
            if source == "hawker_siddeley" and v < 50.0:
                continue
            for k, axes in enumerate(("body_cg", "body_ac", "wind_ac")):
                vals = {name: -0.01 * (i + 1) * (1.0 + v / 100.0) * (1.0 + 0.1 * k)
                        for i, name in enumerate(DERIVATIVES)}
                if source == "closed_form":
                    vals = {n: 1.1 * x for n, x in vals.items()}
                if source == "hawker_siddeley":
                    vals["Zwdot"] = vals["Zq"] = np.nan       # Hawker gave none
                rows.append({"V_kts": v, "alpha_deg": 0.0, "theta_deg": 0.0, "nozzle_deg": 90.0 - v / 3,
                             "source": source, "axes": axes, **vals})
    return pd.DataFrame(rows)


def _roots():
    rows = []
    for v in (0.0, 20.0, 60.0, 110.0):
        for source in ("jsbsim", "closed_form"):
            for re_, im in ((-0.5, 0.0), (-1.2, 0.0), (0.1 + v / 1000, 0.3), (0.1 + v / 1000, -0.3)):
                rows.append({"V_kts": v, "source": source, "re": re_, "im": im,
                             "t_double_s": np.nan, "t_half_s": np.nan, "period_s": np.nan, "mode": ""})
    return pd.DataFrame(rows)


def _assert_png(path: Path):
    assert path.is_file(), path
    data = path.read_bytes()
    assert len(data) > len(PNG_SIGNATURE), path
    assert data[:8] == PNG_SIGNATURE, path


def test_all_figures_writes_valid_pngs(tmp_path):
    paths = all_figures(_timeseries(), _derivatives(), _roots(), tmp_path / "figs")
    expected = ["nozzle_vs_speed.png", "alpha_vs_speed.png", "climb_angle_vs_speed.png",
                "roots_0-30kt.png", "roots_30kt_up.png"]
    expected += [f"derivative_{axes}_{name}.png" for axes in ("body_cg", "body_ac", "wind_ac")
                 for name in DERIVATIVES]
    names = [p.name for p in paths]
    assert sorted(names) == sorted(expected)
    for name in expected:
        _assert_png(tmp_path / "figs" / name)


def test_title_prefix_prefixes_file_names(tmp_path):
    paths = performance_figures(_timeseries(), tmp_path, title_prefix="Accelerating transition")
    assert [p.name for p in paths] == ["accelerating_transition_nozzle_vs_speed.png",
                                       "accelerating_transition_alpha_vs_speed.png",
                                       "accelerating_transition_climb_angle_vs_speed.png"]


@pytest.mark.parametrize("func, frame, column", [
    (performance_figures, _timeseries, "gamma_deg"),
    (derivative_figures, _derivatives, "axes"),
    (root_figures, _roots, "im"),
])
def test_missing_required_column_raises(tmp_path, func, frame, column):
    df = frame().drop(columns=[column])
    with pytest.raises(ValueError, match=column):
        func(df, tmp_path)


def test_missing_optional_columns_do_not_raise(tmp_path):
    ts = _timeseries()[["V_kts", "nozzle_deg", "alpha_deg", "gamma_deg"]]
    der = _derivatives().drop(columns=["Mq", "alpha_deg", "theta_deg", "nozzle_deg"])
    ro = _roots()[["V_kts", "re", "im"]]
    paths = (performance_figures(ts, tmp_path) + derivative_figures(der, tmp_path, axes="body_ac")
             + root_figures(ro, tmp_path))
    for p in paths:
        _assert_png(p)
    assert tmp_path / "derivative_body_ac_Mq.png" in paths


def test_all_nan_source_still_writes_figure(tmp_path):
    der = _derivatives()
    der.loc[der["source"] == "jsbsim", list(DERIVATIVES)] = np.nan
    paths = derivative_figures(der, tmp_path, axes="body_cg")
    assert [p.name for p in paths] == [f"derivative_body_cg_{n}.png" for n in DERIVATIVES]
    for p in paths:
        _assert_png(p)
    # Zwdot: JSBSim all NaN and Hawker Siddeley all NaN; only the closed form is left
    _assert_png(tmp_path / "derivative_body_cg_Zwdot.png")


def test_empty_tables_still_write_figures(tmp_path):
    ts = _timeseries().iloc[:0]
    der = _derivatives().iloc[:0]
    ro = _roots().iloc[:0]
    paths = (performance_figures(ts, tmp_path) + derivative_figures(der, tmp_path, axes="body_cg")
             + root_figures(ro, tmp_path))
    assert len(paths) == 3 + len(DERIVATIVES) + 2
    for p in paths:
        _assert_png(p)


def test_root_bands_of_the_nonaccelerating_transition(tmp_path):
    paths = root_figures(_roots(), tmp_path, split_kts=(25.0, 90.0, 125.0))
    assert [p.name for p in paths] == ["roots_0-25kt.png", "roots_25-90kt.png", "roots_90-125kt.png",
                                       "roots_125kt_up.png"]
    for p in paths:
        _assert_png(p)
