"""pyanalysis.report.lateral_tables: a transition's lateral CSV files."""

import pandas as pd
import pytest

from pyanalysis.comparison import fly_accelerating
from pyanalysis.report.lateral_tables import write_lateral


@pytest.fixture(scope="module")
def accel():
    return fly_accelerating(fglin_above_kts=None)


def test_lateral_csvs(accel, tmp_path):
    d, r = write_lateral(accel.points, tmp_path, "test")
    der = pd.read_csv(d, comment="#")
    assert list(der.columns[:4]) == ["point", "V_kts", "source", "frame"]
    assert {"Yv", "Yp", "Yr", "Lv", "Lp", "Lr", "Nv", "Np", "Nr"} <= set(der.columns)
    assert len(der) == len(accel.points)
    p = accel.points[-1]
    assert der.Lp.iloc[-1] == pytest.approx(p.lateral["jsbsim"][0].Lp, rel=1e-5)
    roots = pd.read_csv(r, comment="#")
    assert set(roots.plane) == {"lateral"} and len(roots) == 4 * len(accel.points)
    header = d.read_text().splitlines()
    assert any(line.startswith("# Lp: 1/s") for line in header)
