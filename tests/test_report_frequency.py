"""pyanalysis.report.frequency: the Bode table of systems whose frequency response is known in
closed form, the doublets' table and peaks, and the CSV files with every column's unit (the
figures: tests/test_report_frequency_figures.py)."""

import control
import numpy as np
import pandas as pd
import pytest

from pyanalysis.report import frequency as fr

OMEGA = np.logspace(-2, 2, 201)


def _table(system, input_name="stick_in", output="q_rad_sec", point=0, V_kts=100.0):
    return fr.frequency_table([dict(point=point, V_kts=V_kts, input=input_name, output=output, system=system)], OMEGA)


# Closed forms (s = j omega): magnitude in dB and phase in deg.
def _first_order(K, tau):
    return 20 * np.log10(abs(K) / np.sqrt(1 + (OMEGA * tau) ** 2)), \
        np.degrees((np.pi if K < 0 else 0.0) - np.arctan(OMEGA * tau))


def _second_order(wn, zeta):
    r = OMEGA / wn
    return -10 * np.log10((1 - r**2) ** 2 + (2 * zeta * r) ** 2), -np.degrees(np.arctan2(2 * zeta * r, 1 - r**2))


CASES = {
    # K / (tau s + 1): -3.01 dB and -45 deg at 1/tau
    "first order": (control.tf([2.0], [0.5, 1.0]), _first_order(2.0, 0.5)),
    # a negative gain (q per in of stick is: forward stick, nose down) starts at +180 deg
    "negative first order": (control.tf([-3.0], [2.0, 1.0]), _first_order(-3.0, 2.0)),
    # wn^2 / (s^2 + 2 zeta wn s + wn^2): a short period of 3 rad/s, damping 0.35; -90 deg at wn
    "second order": (control.tf([9.0], [1.0, 2 * 0.35 * 3.0, 9.0]), _second_order(3.0, 0.35)),
    # 1 / (s + 1)^3, as a state space: the lag passes -180 deg and reaches -270, unwrapped
    "third order": (control.ss(control.tf([1.0], [1.0, 3.0, 3.0, 1.0])),
                    (-30 * np.log10(1 + OMEGA**2), -3 * np.degrees(np.arctan(OMEGA)))),  # 20 log10 (1 + w^2)^-1.5
}


@pytest.mark.parametrize("case", list(CASES))
def test_bode_table_is_the_closed_form(case):
    system, (mag_db, phase_deg) = CASES[case]
    t = _table(system)
    assert np.allclose(t.omega_rad_sec, OMEGA, rtol=0, atol=0)
    err_mag = np.max(np.abs(t.magnitude_db.to_numpy() - mag_db))
    err_ph = np.max(np.abs(t.phase_deg.to_numpy() - phase_deg))
    assert err_mag <= 1e-9 and err_ph <= 1e-9, (case, err_mag, err_ph)


def test_bode_table_refuses_what_it_cannot_tabulate():
    with pytest.raises(ValueError, match="single-input"):
        _table(control.ss(np.eye(2) * -1.0, np.eye(2), np.eye(2), np.zeros((2, 2))))
    with pytest.raises(ValueError, match="increasing"):
        fr.frequency_table([], OMEGA[::-1])


def _doublets():
    t = np.arange(361) / 120.0
    q = -0.01 * np.sin(np.pi * t)           # peak -0.01 at 0.5 s
    return [dict(point=3, V_kts=120.04, input="stick_in", output="q_rad_sec", t=t,
                 u_jsbsim=np.where(t < 0.5, 0.1, -0.1), u_linear=np.where(t < 0.5, 0.1, -0.1),
                 jsbsim=1.05 * q, linear=q),
            dict(point=3, V_kts=120.04, input="aileron_norm", output="p_rad_sec", t=t,
                 u_jsbsim=np.zeros_like(t), u_linear=np.zeros_like(t), jsbsim=0.02 * t * np.exp(-t),
                 linear=0.025 * t * np.exp(-t))]   # peak 0.02/e, 0.025/e at 1 s


def test_doublet_table_and_peaks():
    """Peaks signed, at their time, and their magnitudes' difference relative to the linear
    one (JSBSim's 5 % larger: +5 %)."""
    table = fr.doublet_table(_doublets())
    assert list(table.columns) == list(fr.DOUBLET_UNITS) and set(table.model) == {"jsbsim", "linear"}
    peaks = fr.doublet_peaks(table).set_index("output")
    q, p = peaks.loc["q_rad_sec"], peaks.loc["p_rad_sec"]
    assert q.peak_linear == pytest.approx(-0.01, rel=1e-12) and q.peak_jsbsim == pytest.approx(-0.0105, rel=1e-12)
    assert q.t_peak_jsbsim_s == pytest.approx(0.5) and q.difference_pct == pytest.approx(5.0, rel=1e-9)
    assert p.peak_jsbsim == pytest.approx(0.02 / np.e, rel=1e-12) and p.difference_pct == pytest.approx(-20.0, rel=1e-9)


def test_written_files_name_every_columns_unit(tmp_path):
    freq = _table(CASES["second order"][0])
    table = fr.doublet_table(_doublets())
    files = fr.write_frequency(freq, table, tmp_path, "test")
    assert sorted(str(f.relative_to(tmp_path)) for f in files) == ["doublets.csv", "frequency_response.csv"]
    for name, units in (("frequency_response.csv", fr.FREQUENCY_UNITS), ("doublets.csv", fr.DOUBLET_UNITS)):
        text = (tmp_path / name).read_text().splitlines()
        back = pd.read_csv(tmp_path / name, comment="#")
        assert list(back.columns) == list(units)
        for col in back.columns:
            assert f"# {col}: {units[col]}" in text, (name, col)
    back = pd.read_csv(tmp_path / "frequency_response.csv", comment="#")
    assert np.allclose(back.magnitude_db, freq.magnitude_db, rtol=1e-5, atol=1e-5)
    assert not (tmp_path / "figures").exists()
