"""pyanalysis.report.handling_page: docs/handling-qualities.md and the README's block are
current (stored copies; the flights are tests/conftest.py's fixtures)."""

from conftest import REPO_ROOT


def test_handling_page_and_readme_block_are_current(levels, hold, sas, schedule, accelerating, steady):
    """Stored copies: docs/handling-qualities.md and the README's block are what
    scripts/handling_qualities.py --page writes from this model."""
    from pyanalysis.handling.sas import attitude_held_growth
    from pyanalysis.cli.handling_qualities import flown_metrics
    from pyanalysis.handling.augmentation import summary
    from pyanalysis.model import load_fdm
    from pyanalysis.report.handling_page import README_MARKERS, augmentation_section, page, readme_block
    flights = flown_metrics(hold, sas)
    aug = augmentation_section(*summary(accelerating, steady, load_fdm()))
    readme = (REPO_ROOT / "README.md").read_text()
    begin, end = README_MARKERS
    assert readme.split(begin + "\n", 1)[1].split("\n" + end, 1)[0] == readme_block(levels, flights), \
        "run python scripts/handling_qualities.py --page"
    assert (REPO_ROOT / "docs" / "handling-qualities.md").read_text() == page(levels, flights, schedule, attitude_held_growth(sas.points),
                                                                          augmentation=aug), \
        "run python scripts/handling_qualities.py --page"


def test_level_bands_only_where_a_level_applies(tmp_path, monkeypatch):
    """Issue 27, item 8: the level bands are shaded over the speeds where the clause gives a
    level and nowhere else: the short-period damping judged from 0 to 200 kt is shaded over
    0-200 kt; the Dutch-roll damping judged at V_con (200 kt) only is a strip at 200 kt; a clause
    with no level anywhere gets no band and says so. Every title fits inside the figure."""
    import numpy as np
    import pandas as pd

    import matplotlib.pyplot as plt
    from pyanalysis.report import handling_page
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
    handling_page.hq_figure(pd.DataFrame(rows), tmp_path / "hq.png")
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
