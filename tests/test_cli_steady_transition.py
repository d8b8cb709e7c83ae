"""pyanalysis.cli.steady_transition (``scripts/steady_transition.py``): the speed step's limit,
and the files it writes (those the README promises; the data set named).
"""

import pytest

from pyanalysis.cli import steady_transition

from conftest import exit_code


@pytest.mark.parametrize("dv", ["0.001", "0.5", "500"])
def test_steady_speed_step_has_a_clear_limit(dv, capsys):
    """--dv 0.001 used to run without bound (600,000 trims): the step must lie within 1-50 ft/s."""
    code, lines = exit_code(steady_transition.main, ["--dv", dv, "--out", "x"], capsys)
    assert code == 2 and len(lines) == 1 and "--dv" in lines[0] and "1 to 50 ft/s" in lines[0], lines


def test_steady_transition_writes_what_the_readme_promises(tmp_path, capsys):
    """The nonaccelerating transition writes the same files as the accelerating one:
    table1_comparison.md (with a note that Table I is the accelerating transition's)."""
    assert steady_transition.main(["--out", str(tmp_path), "--dv", "50", "--no-figures", "--quiet"]) == 0
    for name in ("timeseries.csv", "derivatives.csv", "roots.csv", "table1_comparison.md", "report.html", "report.md"):
        assert (tmp_path / name).is_file(), name
    assert "accelerating transition" in (tmp_path / "table1_comparison.md").read_text()
    # its report says the same of its Table I comparison, and shows no figure it did not draw
    report = (tmp_path / "report.html").read_text()
    assert "nonaccelerating transition's nearest speeds" in report and "<img" not in report


def test_steady_transition_with_the_reconstructed_data_set(tmp_path, capsys):
    """steady_transition.py --dataset reconstructed writes the output contract, naming its data set."""
    import pandas as pd

    from pyanalysis.cli import steady_transition
    assert steady_transition.main(["--dataset", "reconstructed", "--out", str(tmp_path), "--dv", "50", "--quiet",
                                   "--no-figures"]) == 0
    assert "data set: reconstructed" in capsys.readouterr().out
    for name in ("timeseries.csv", "derivatives.csv", "roots.csv"):
        assert "(reconstructed data set)" in (tmp_path / name).read_text().splitlines()[0], name
        assert len(pd.read_csv(tmp_path / name, comment="#"))
