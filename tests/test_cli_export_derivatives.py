"""pyanalysis.cli.export_derivatives (``scripts/export_derivatives.py``): the thesis ports'
steps within clear limits, the other transition's options refused, and the warnings a port's
transition earns (past the model's speed range, ending stalled).
"""

import pytest

from pyanalysis.cli import export_derivatives

from conftest import exit_code


@pytest.mark.parametrize("argv,option", [
    (["--transition", "accelerating", "--dt", "1e-5"], "--dt"),
    (["--transition", "accelerating", "--dt", "1e9"], "--dt"),
    (["--transition", "accelerating", "--rate", "0.01"], "--rate"),
    (["--transition", "accelerating", "--rate", "1e9"], "--rate"),
    (["--transition", "nonaccelerating", "--dv", "0.001"], "--dv"),
], ids=lambda a: " ".join(a) if isinstance(a, list) else a)
def test_export_derivatives_ranges(argv, option, capsys):
    """The thesis ports' steps have the same clear limits as the FDM scripts (--dt 1e-5 and
    --dv 0.001 used to run without bound; --dt 1e9 wrote V = 1e9 kt)."""
    code, lines = exit_code(export_derivatives.main, [*argv, "--out", "x.csv"], capsys)
    assert code == 2 and len(lines) == 1 and option in lines[0], lines


@pytest.mark.parametrize("argv,option", [
    (["--transition", "nonaccelerating", "--rate", "90"], "--rate"),
    (["--transition", "nonaccelerating", "--dt", "0.05"], "--dt"),
    (["--transition", "accelerating", "--dv", "50"], "--dv"),
], ids=lambda a: " ".join(a) if isinstance(a, list) else a)
def test_export_derivatives_refuses_the_other_transitions_options(argv, option, capsys):
    """An option of the other transition used to be accepted and ignored (the file was
    byte-identical to the default's)."""
    code, lines = exit_code(export_derivatives.main, [*argv, "--out", "x.csv"], capsys)
    assert code == 2 and len(lines) == 1 and option in lines[0] and "only" in lines[0], lines


def test_export_derivatives_warns_past_the_models_speed_range(tmp_path, capsys):
    """The thesis port at 0.28 deg/s reaches about 395 kt: the same warning as the FDM tool's."""
    assert export_derivatives.main(["--transition", "accelerating", "--rate", "0.28",
                                    "--out", str(tmp_path / "d.csv")]) == 0
    err = capsys.readouterr().err
    assert "warning" in err and "beyond 300 kt" in err, err


def test_a_port_transition_that_ends_stalled_says_so(tmp_path, capsys):
    """Issue 21, D7: the thesis port at 20 deg/s reaches 0 deg of nozzle near 63 kt with alpha
    near 30 deg, past the airfoils' linear range (App. B); the file was written with no word.
    The thesis's 3.5 deg/s ends wing-borne and says nothing."""
    assert export_derivatives.main(["--transition", "accelerating", "--rate", "20",
                                    "--out", str(tmp_path / "d.csv")]) == 0
    warn = [ln for ln in capsys.readouterr().err.splitlines() if "warning" in ln]
    assert len(warn) == 1 and "ends stalled" in warn[0], warn
    assert export_derivatives.main(["--transition", "accelerating", "--out", str(tmp_path / "e.csv")]) == 0
    assert "warning" not in capsys.readouterr().err
