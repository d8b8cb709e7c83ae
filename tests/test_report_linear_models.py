"""Issue 27, item 4: the linear models as files (pyanalysis.report.linear_models): A, B, C, D
at every point, longitudinal and lateral, as .npz, .mat and CSV, with names and units."""

import numpy as np
import pandas as pd
import pytest
from scipy.io import loadmat

from pyanalysis.handling.statespace import lateral_model_at, model_at
from pyanalysis.report.linear_models import write_linear_models


@pytest.fixture(scope="module")
def written(accelerating, tmp_path_factory):
    out = tmp_path_factory.mktemp("lm")
    write_linear_models(accelerating.points, out, "test")
    return out


def test_bookkeeping_the_files_hold_the_packages_models(accelerating, written):
    """Bookkeeping: the .npz's matrices are model_at's and lateral_model_at's (the
    python-control models), at every point, exactly."""
    d = np.load(written / "linear_models.npz")
    assert len(d["V_kts"]) == len(accelerating.points)
    for i, p in enumerate(accelerating.points):
        m, lat = model_at(p), lateral_model_at(p)
        for k, sys in (("long", m), ("lat", lat)):
            for M in "ABCD":
                np.testing.assert_array_equal(d[f"{k}_{M}"][i], getattr(sys, M))
    assert list(d["long_states"]) == ["u_fps", "w_fps", "q_rad_sec", "theta_rad"]
    assert list(d["long_input_units"]) == ["in", "deg", "%"]
    assert list(d["lat_inputs"]) == ["aileron_norm", "rudder_norm"]


def test_kinematic_rows_are_the_kinematics(accelerating, written):
    """What the equations of motion fix, whatever the aerodynamics: theta_dot = q in the
    longitudinal A; phi_dot = p + r tan(theta0) in the lateral A; C the identity, D nil."""
    d = np.load(written / "linear_models.npz")
    for i, p in enumerate(accelerating.points):
        np.testing.assert_allclose(d["long_A"][i][3], [0, 0, 1, 0], atol=1e-12)
        np.testing.assert_allclose(d["lat_A"][i][3], [0, 1, np.tan(np.radians(p.state.theta_deg)), 0], atol=1e-12)
        np.testing.assert_array_equal(d["long_C"][i], np.eye(4))
        assert not d["lat_D"][i].any()


def test_bookkeeping_mat_and_csv_hold_the_same_numbers(written):
    """Bookkeeping: MATLAB's file and the CSV (10 significant figures) against the .npz."""
    d = np.load(written / "linear_models.npz")
    m = loadmat(written / "linear_models.mat")
    for k in ("long_A", "long_B", "lat_A", "lat_B"):
        np.testing.assert_array_equal(m[k], d[k])
    t = pd.read_csv(written / "linear_models.csv", comment="#")
    a = t[(t.plane == "lat") & (t.matrix == "B") & (t.row == "p_rad_sec") & (t.column == "aileron_norm")]
    np.testing.assert_allclose(a["value"].to_numpy(), d["lat_B"][:, 1, 0], rtol=1e-9)
    assert len(t) == len(d["V_kts"]) * (16 + 12 + 16 + 12 + 16 + 8 + 16 + 8)


def test_two_runs_write_the_same_mat_file_byte_for_byte(accelerating, tmp_path):
    """The MAT-file carries no time of writing (scipy puts one in its header): the same points
    give the same bytes, so a run's manifest hashes are reproducible; scipy still reads it."""
    import time

    import scipy.io

    from pyanalysis.report.linear_models import write_linear_models
    a, b = tmp_path / "a", tmp_path / "b"
    a.mkdir(), b.mkdir()
    write_linear_models(accelerating.points, a, "t")
    time.sleep(1.1)  # scipy's header time is to the second
    write_linear_models(accelerating.points, b, "t")
    assert (a / "linear_models.mat").read_bytes() == (b / "linear_models.mat").read_bytes()
    assert scipy.io.loadmat(a / "linear_models.mat")["__header__"].startswith(b"MATLAB 5.0 MAT-file")
