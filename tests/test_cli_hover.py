"""pyanalysis.cli.hover (``scripts/hover.py``): the duration's limit, the time series with
every column's unit, and a departed hover an error (exit 1, the CSV up to the departure), by
the rules of hover_departure.
"""

import pandas as pd
import pytest

from pyanalysis.cli import hover

from conftest import exit_code


def test_hover_duration_has_a_limit(capsys):
    code, lines = exit_code(hover.main, ["--duration", "1e9", "--out", "x"], capsys)
    assert code == 2 and len(lines) == 1 and "--duration" in lines[0], lines


def test_hover_timeseries_has_units(tmp_path, capsys):
    """out/hover/timeseries.csv names every column's unit, as the other CSV files do."""
    assert hover.main(["--out", str(tmp_path), "--duration", "0.1"]) == 0
    head = [line for line in (tmp_path / "timeseries.csv").read_text().splitlines() if line.startswith("#")]
    df = pd.read_csv(tmp_path / "timeseries.csv", comment="#")
    for col in df.columns:
        assert any(line.startswith(f"# {col}: ") for line in head), col
    assert df.h_ft.iloc[-1] == pytest.approx(500.0, abs=1.0)


@pytest.mark.slow
def test_a_departed_hover_is_an_error_not_a_result(tmp_path, capsys):
    """Issue 21, D1: a ten-minute hover with the attitude hold drifts and departs (about
    250 s); the tool says so in one line and exits 1, and its CSV holds only the flight up to
    the departure, every value finite."""
    import numpy as np
    import pandas as pd

    from pyanalysis.cli import hover as tool
    from pyanalysis.cli import run
    rc = run(lambda: tool.main(["--duration", "600", "--out", str(tmp_path)]), "hover.py", exiting=False)
    err = [ln for ln in capsys.readouterr().err.splitlines() if ln.strip()]
    assert rc == 1 and len(err) == 1 and "departed at t =" in err[0], err
    t = pd.read_csv(tmp_path / "timeseries.csv", comment="#")
    assert np.isfinite(t.to_numpy()).all() and t.t_s.iloc[-1] < 600.0


def test_hover_departure_rules():
    from pyanalysis.cli.hover import hover_departure
    ok = {"t_s": 1.0, "h_ft": 500.0, "theta_deg": 6.0, "u_fps": 0.0, "w_fps": 0.0, "stick_in": -1.4,
          "rcs_moment_lbft": 0.0}
    assert hover_departure(ok) is None
    assert "not finite" in hover_departure({**ok, "u_fps": float("nan")})
    assert "attitude" in hover_departure({**ok, "theta_deg": 30.0})


def test_write_script_writes_the_trim_and_flies_nothing(tmp_path, capsys):
    """``--write-script PATH`` writes the generated scripts/hover.xml for the model's trim and
    stops: no output folder, no flight. Its typed controls are the printed trim's (92.42 % RPM
    is throttle (92.42 - 50) / 50 = 0.848, the FCS's lever law, systems/P1127-fcs.xml)."""
    import re
    path = tmp_path / "hover.xml"
    assert hover.main(["--write-script", str(path), "--out", str(tmp_path / "never")]) == 0
    printed = capsys.readouterr().out
    assert printed.splitlines()[-1] == f"wrote {path}" and not (tmp_path / "never").exists()
    rpm = float(re.search(r"([\d.]+) % RPM", printed).group(1))
    typed = float(re.search(r'throttle-cmd-norm" value="([\d.]+)"', path.read_text()).group(1))
    assert typed == pytest.approx((rpm - 50.0) / 50.0, abs=0.005 / 50.0)  # the print's 0.005 % RPM


def test_write_script_to_an_unwritable_place_is_one_line(capsys):
    code, lines = exit_code(hover.main, ["--write-script", "/proc/no/hover.xml"], capsys)
    assert code == 2 and len(lines) == 1 and "--write-script /proc/no/hover.xml" in lines[0]
