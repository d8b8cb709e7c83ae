"""pyanalysis.report.lateral_figures: the lateral roots' figure from a lateral_roots.csv table."""

import pandas as pd

from pyanalysis.report.lateral_tables import LATERAL_ROOT_UNITS
from pyanalysis.report.lateral_figures import lateral_roots_figure


def test_the_figure_is_written_from_a_table_of_every_mode(tmp_path):
    """A table with a Dutch roll pair, the two real modes and a low-speed root gives a PNG."""
    rows = [dict(point=0, V_kts=20.0, source="jsbsim", plane="lateral", re=0.1, im=0.0, mode_name="roll"),
            dict(point=1, V_kts=200.0, source="jsbsim", plane="lateral", re=-0.2, im=1.5, mode_name="dutch_roll"),
            dict(point=1, V_kts=200.0, source="jsbsim", plane="lateral", re=-0.2, im=-1.5, mode_name="dutch_roll"),
            dict(point=1, V_kts=200.0, source="jsbsim", plane="lateral", re=-2.0, im=0.0, mode_name="roll_subsidence"),
            dict(point=1, V_kts=200.0, source="jsbsim", plane="lateral", re=0.01, im=0.0, mode_name="spiral")]
    roots = pd.DataFrame(rows, columns=list(LATERAL_ROOT_UNITS))
    path = lateral_roots_figure(roots, tmp_path / "lateral_roots.png", "test")
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
