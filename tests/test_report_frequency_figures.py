"""pyanalysis.report.frequency_figures: the figures draw what the tables hold (the Bode table of
systems whose frequency response is known in closed form, and a doublet table), and
write_figures writes both PNGs, and only them, into figures/."""

import numpy as np
import pandas as pd

from pyanalysis.report import frequency as fr
from pyanalysis.report import frequency_figures as ff
from test_report_frequency import CASES, _doublets, _table


def _capture(monkeypatch):
    """Keep the figure save_figure is given (and write it as usual)."""
    kept, save = [], ff.save_figure

    def keep(fig, path, **kw):
        kept.append([(ax.get_title(), [(ln.get_xdata(), ln.get_ydata()) for ln in ax.get_lines()])
                     for ax in fig.axes])
        return save(fig, path, **kw)
    monkeypatch.setattr(ff, "save_figure", keep)
    return kept


def test_bode_figure_draws_the_table(tmp_path, monkeypatch):
    """A line per speed in each column, magnitude above and phase below, the table's values."""
    kept = _capture(monkeypatch)
    t = pd.concat([_table(CASES["second order"][0], V_kts=120.0, point=3),
                   _table(CASES["first order"][0], V_kts=200.0, point=5),
                   _table(CASES["third order"][0], "aileron_norm", "p_rad_sec", V_kts=120.0, point=3)],
                  ignore_index=True)
    path = ff.bode_figure(t, tmp_path / "figures" / "bode.png", "test")
    assert path.is_file() and path.stat().st_size > 0
    (axes,) = kept
    mag_q, mag_p, ph_q, ph_p = axes  # subplots row by row
    assert "q / stick (rad/s per in)" in mag_q[0] and "p / aileron (rad/s per unit)" in mag_p[0]
    q = t[t.output == "q_rad_sec"]
    for (x, y), point in zip(mag_q[1], (3, 5)):
        assert np.array_equal(y, q[q.point == point].magnitude_db.to_numpy())
    for (x, y), point in zip(ph_q[1], (3, 5)):
        assert np.array_equal(y, q[q.point == point].phase_deg.to_numpy())
    (x, y), = ph_p[1]
    assert np.array_equal(y, t[t.output == "p_rad_sec"].phase_deg.to_numpy())


def test_doublet_figure_draws_the_table(tmp_path, monkeypatch):
    kept = _capture(monkeypatch)
    table = fr.doublet_table(_doublets())
    ff.doublet_figure(table, tmp_path / "doublets.png", "test")
    (axes,) = kept
    (title_q, lines_q), (title_p, lines_p) = axes
    assert title_q.startswith("120 kt: stick doublet \u00b10.1 in") and title_p.startswith("120 kt: aileron")
    q = table[table.output == "q_rad_sec"]
    assert np.array_equal(lines_q[0][1], q[q.model == "jsbsim"].output_value.to_numpy())
    assert np.array_equal(lines_q[1][1], q[q.model == "linear"].output_value.to_numpy())


def test_write_figures_writes_both_into_figures(tmp_path):
    files = ff.write_figures(_table(CASES["second order"][0]), fr.doublet_table(_doublets()), tmp_path, "test")
    assert [str(f.relative_to(tmp_path)) for f in files] == ["figures/bode.png", "figures/doublets.png"]
    assert sorted(p.name for p in tmp_path.rglob("*") if p.is_file()) == ["bode.png", "doublets.png"]
    assert all(f.stat().st_size > 0 for f in files)
