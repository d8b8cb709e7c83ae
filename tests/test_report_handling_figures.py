"""pyanalysis.report.handling_figures: handling_qualities.png, the modes against MIL-F-8785C's
level bands, drawn from a handling_qualities.csv table made here by hand."""


def test_level_bands_only_where_a_level_applies(tmp_path, monkeypatch):
    """Issue 27, item 8: the level bands are shaded over the speeds where the clause gives a
    level and nowhere else: the short-period damping judged from 0 to 200 kt is shaded over
    0-200 kt; the Dutch-roll damping judged at V_con (200 kt) only is a strip at 200 kt; a clause
    with no level anywhere gets no band and says so. Every title fits inside the figure."""
    import numpy as np
    import pandas as pd

    import matplotlib.pyplot as plt
    from pyanalysis.report import handling_figures
    speeds = np.linspace(0.0, 200.0, 11)
    rows = []
    for v in speeds:
        rows.append(dict(transition="accelerating", source="jsbsim", sas=False, V_kts=v, value=0.5, level=1.0,
                         criterion="MIL-F-8785C 3.2.2.1.2 zeta_sp (-)"))
        rows.append(dict(transition="accelerating", source="jsbsim", sas=False, V_kts=v, value=0.1,
                         level=1.0 if v == 200.0 else np.nan, criterion="MIL-F-8785C 3.3.1.1 zeta_d (-)"))
        rows.append(dict(transition="accelerating", source="jsbsim", sas=False, V_kts=v, value=1.0, level=np.nan,
                         criterion="MIL-F-8785C 3.3.1.2 tau_R (s), roll-mode time constant"))
    figs = []
    real_subplots = plt.subplots

    def keep(*a, **k):
        fig, axes = real_subplots(*a, **k)
        figs.append((fig, axes))
        return fig, axes
    monkeypatch.setattr(plt, "subplots", keep)
    handling_figures.hq_figure(pd.DataFrame(rows), tmp_path / "hq.png")
    fig, axes = figs[0]

    def shaded_x(ax):
        xs = [p.get_paths()[0].vertices[:, 0] for p in ax.collections if p.get_paths()]
        return (min(x.min() for x in xs), max(x.max() for x in xs)) if xs else None
    assert shaded_x(axes[0][0]) == (0.0, 200.0)
    lo, hi = shaded_x(axes[1][0])
    assert 195.0 < lo < 200.0 < hi < 205.0  # a strip of 1.5 % of the 200 kt range either side
    assert shaded_x(axes[1][2]) is None
    assert "no level applies" in [t.get_text() for t in axes[1][2].texts]
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    canvas = FigureCanvasAgg(fig)  # the figure was saved and closed: a canvas to measure on
    canvas.draw()
    width = fig.bbox.width
    for ax in axes.flat:
        box = ax.title.get_window_extent(canvas.get_renderer())
        assert 0.0 <= box.x0 and box.x1 <= width, ax.get_title()
    plt.close(fig)
