"""pyanalysis.report.csvfile: the CSV writer. Its round-off rule (-0, round-off and a column of
it written as 0; an outlier or inf no scale for the rest), the ``source`` description naming
only the sources present, and no column a pandas attribute.
"""

import numpy as np
import pandas as pd
import pytest

from pyanalysis.report.csvfile import ROUND_OFF, round_off_scale, write_csv
from pyanalysis.report.export import UNITS


def test_an_outlier_does_not_zero_the_column(tmp_path):
    """Issue 21, D2: one value of 1e105 (a departed flight) once set the column's round-off
    scale, and every normal value was written as 0. Now the normal values are kept, the
    outlier is written as it is, and real round-off (1e-12 of the scale) is still 0."""
    v = np.array([500.0, 501.5, 499.8, 1e105, 500.0 * ROUND_OFF * 1e-3])
    path = write_csv(pd.DataFrame({"h_ft": v}), tmp_path / "t.csv", {"h_ft": "ft"}, "test")
    got = pd.read_csv(path, comment="#").h_ft.to_numpy()
    assert got[:3] == pytest.approx(v[:3], rel=1e-6)
    assert got[3] == 1e105 and got[4] == 0.0


def test_round_off_scale_is_the_largest_normal_magnitude():
    assert round_off_scale(np.array([0.0, -3.0, 2.0, np.inf, np.nan])) == 3.0
    assert round_off_scale(np.array([1.0, 2.0, 3.0, 1e100])) == 3.0
    assert round_off_scale(np.array([0.0, np.nan])) == 0.0


def test_no_output_column_is_a_pandas_attribute():
    """Issue 21, D9: the columns `axes` and `mode` were DataFrame attributes, so
    ``d[d.axes == "body_ac"]`` compared pandas' axes list and returned an empty frame without
    error. No column any tool writes may shadow one (they are now `frame`, `mode_name`)."""
    import pandas as pd
    from pyanalysis.fdm.lateral_linearize import LATERAL_UNITS
    from pyanalysis.fdm.transition_flights import TIMESERIES_UNITS
    from pyanalysis.report.export import CONTROL_UNITS, HQ_UNITS, ROOT_UNITS, UNITS
    from pyanalysis.report.lateral_tables import LATERAL_DERIVATIVE_UNITS, LATERAL_ROOT_UNITS
    attributes = set(dir(pd.DataFrame))
    for units in (LATERAL_UNITS, TIMESERIES_UNITS, CONTROL_UNITS, HQ_UNITS, ROOT_UNITS, UNITS,
                  LATERAL_DERIVATIVE_UNITS, LATERAL_ROOT_UNITS):
        assert not attributes & set(units), attributes & set(units)


def test_a_column_of_round_off_is_written_as_zero(tmp_path):
    """A column that is round-off throughout (the steady climb angle, 1e-14 deg) and central-
    difference noise (1e-10 of a column's scale) are written as 0."""
    df = pd.DataFrame({"gamma_deg": [4e-15, -1e-14, 7e-15], "Mwdot": [-1.9e-15, -8e-4, 3e-4]})
    path = write_csv(df, tmp_path / "x.csv", {"gamma_deg": "deg", "Mwdot": "1/ft"}, "t")
    back = pd.read_csv(path, comment="#")
    assert back.gamma_deg.tolist() == [0.0, 0.0, 0.0]
    assert back.Mwdot.iloc[0] == 0.0 and back.Mwdot.iloc[1] == -8e-4


def test_headers_name_only_the_sources_present(tmp_path):
    df = pd.DataFrame({"source": ["jsbsim", "closed_form"], "V_kts": [1.0, 1.0]})
    path = write_csv(df, tmp_path / "d.csv", {"source": UNITS["source"], "V_kts": "kt"}, "t")
    line = next(l for l in path.read_text().splitlines() if l.startswith("# source:"))
    assert "jsbsim" in line and "closed_form" in line and "hawker_siddeley" not in line


def test_no_negative_zero_nor_round_off_is_written(tmp_path):
    """-0 and 1e-20 (round-off of sums that cancel) are written as 0."""
    df = pd.DataFrame({"a": [-0.0, 1e-20, 0.5, -2.0], "b": [1.0, -0.0, np.nan, 3.0]})
    path = write_csv(df, tmp_path / "x.csv", {"a": "-", "b": "-"}, "t")
    body = path.read_text().split("\n", 3)[3]
    assert "-0" not in body and "e-20" not in body
    back = pd.read_csv(path, comment="#")
    assert back.a.tolist()[:2] == [0.0, 0.0] and back.a.iloc[2] == 0.5


def test_an_infinite_value_does_not_zero_its_column(tmp_path):
    """inf (a stable mode's time to double) is written as inf and is no scale: the column's
    finite values are kept (they were all written as 0 when inf set the round-off scale)."""
    df = pd.DataFrame({"value": [float("inf"), 5.97, 0.35, 1e-14]})
    back = pd.read_csv(write_csv(df, tmp_path / "v.csv", {"value": "-"}, "t"), comment="#")
    assert back.value.tolist() == [float("inf"), 5.97, 0.35, 0.0]


def test_steady_derivatives_header_speaks_only_of_its_rows(tmp_path):
    """The nonaccelerating derivatives.csv has no hawker_siddeley rows; its header used to
    describe them."""
    df = pd.DataFrame({"point": [0], "source": ["jsbsim"], "theta_deg": [6.0]})
    path = write_csv(df, tmp_path / "d.csv", {k: UNITS[k] for k in df.columns}, "t")
    assert "hawker_siddeley" not in path.read_text()
