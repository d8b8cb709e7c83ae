"""pyanalysis.studies.runner: running a study (issue 11), its execution, resumption and physics.

The executor and resumption tests compare the runner with itself (bookkeeping,
and named so); the CG test checks the derivatives against the thesis's shift
of the moment reference (App. C's H1, the lever arm of Z_w), an analytic
result written out here, not called from the package.
"""

import os
import re
import signal
import subprocess
import sys
import time
from dataclasses import replace

import numpy as np
import pytest

from conftest import REPO_ROOT, SMALL_STUDY as SMALL, write_file as _write
from pyanalysis.studies.runner import read_table, run_study
from pyanalysis.studies.spec import load_study, parse_study


SCRIPT = REPO_ROOT / "scripts" / "design_study.py"



@pytest.mark.slow
def test_bookkeeping_local_pool_and_dask_cluster_give_the_same_table(tmp_path):
    """A 64-sample study on the local pool (2 workers) and on a Dask LocalCluster started
    here (2 worker processes, 1 thread each): byte-identical tables."""
    distributed = pytest.importorskip("distributed")
    study = parse_study(SMALL.format(n=64))
    local = run_study(study, tmp_path / "local", workers=2, progress=False)
    assert local[0].evaluated == 64 and local[0].executor == "local"
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                                  silence_logs=40) as cluster:
        dask = run_study(study, tmp_path / "dask", scheduler=cluster.scheduler_address, progress=False)
    assert dask[0].evaluated == 64 and dask[0].executor.startswith("tcp://")
    a, b = (tmp_path / x / "table.csv" for x in ("local", "dask"))
    assert a.read_bytes() == b.read_bytes()
    t = read_table(a)
    assert len(t) == 64 and list(t["sample"]) == list(range(64)) and (t.status == "ok").all()


def _stored_ids(path):
    lines = [ln for ln in path.read_text().splitlines() if ln and not ln.startswith("#")][1:]
    return [int(ln.split(",", 1)[0]) for ln in lines if ln.count(",") == lines[0].count(",")] if lines else []


@pytest.mark.slow
def test_a_killed_study_resumes_without_redoing_finished_samples(tmp_path):
    """Kill the command (SIGKILL to its process group, pool workers and all) once some
    batches are stored; the rerun evaluates exactly the samples not stored, the stored
    rows are kept as they were, and the table equals an uninterrupted run's (bookkeeping)."""
    n = 160
    study_file = _write(tmp_path, SMALL.format(n=n))
    out = tmp_path / "killed"
    cmd = [sys.executable, str(SCRIPT), str(study_file), "--out", str(out), "--workers", "2", "--quiet",
           "--no-figures"]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True)
    results = out / "results.csv"
    deadline = time.monotonic() + 60
    try:
        while time.monotonic() < deadline and proc.poll() is None:
            if results.exists() and len(_stored_ids(results)) >= 20:
                break
            time.sleep(0.02)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
        proc.communicate(timeout=30)
    assert proc.returncode == -signal.SIGKILL, "the study finished before it could be killed: make it longer"
    before = _stored_ids(results)
    assert 20 <= len(before) < n and len(set(before)) == len(before)
    kept = {ln.split(",", 1)[0]: ln for ln in results.read_text().splitlines()
            if ln and ln[0].isdigit() and ln.count(",") > 5}

    rerun = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert rerun.returncode == 0, rerun.stderr
    m = re.search(r"main: (\d+) samples, (\d+) already stored, (\d+) evaluated", rerun.stdout)
    assert m, rerun.stdout
    total, stored, evaluated = map(int, m.groups())
    # a line cut short by the kill is dropped and evaluated again; whole lines are not
    assert total == n and stored >= len(before) - 1 and stored + evaluated == n
    table = read_table(out / "table.csv")
    assert list(table["sample"]) == list(range(n))
    final = {ln.split(",", 1)[0]: ln for ln in (out / "table.csv").read_text().splitlines() if ln[:1].isdigit()}
    for sid, line in kept.items():
        if line.count(",") == final[sid].count(","):
            assert final[sid] == line
    clean = tmp_path / "clean"
    run_study(load_study(study_file), clean, workers=2, progress=False)
    assert (clean / "table.csv").read_bytes() == (out / "table.csv").read_bytes()


def test_limit_stops_and_the_rerun_evaluates_only_the_rest(tmp_path):
    """A planned interruption (--limit): 10 evaluated, then the other 22, none twice (bookkeeping)."""
    study = parse_study(SMALL.format(n=32))
    first = run_study(study, tmp_path, workers=1, progress=False, limit=10)[0]
    assert (first.stored_before, first.evaluated) == (0, 10) and not (tmp_path / "table.csv").exists()
    second = run_study(study, tmp_path, workers=1, progress=False)[0]
    assert (second.stored_before, second.evaluated) == (10, 22)
    assert list(read_table(tmp_path / "table.csv")["sample"]) == list(range(32))


def test_bookkeeping_one_input_grid_reproduces_the_thesis_port(tmp_path, data):
    """A 1-input grid over the CG station gives, at each value, the outputs of
    pyanalysis.thesis.transition_programs.accelerating on the aircraft with that CG (the same
    program called twice: bookkeeping of the catalogue and the interpolation)."""
    from pyanalysis.thesis.transition_programs import accelerating
    values = [data.x_cg_in - 5.0, data.x_cg_in, data.x_cg_in + 5.0]
    study = parse_study(f"""
[study]
sampling = "grid"
[inputs]
cg_x_in = {{ values = {values} }}
[outputs]
names = ["worst_t_double_s", "end_V_kts"]
derivatives = ["Mw", "Zw"]
axes = ["cg"]
at_kts = [100]
""")
    run_study(study, tmp_path, workers=1, progress=False)
    t = read_table(tmp_path / "table.csv")
    for x, (_, row) in zip(values, t.iterrows()):
        pts = accelerating(replace(data, x_cg_in=x))
        V = [p.V_kts for p in pts]
        t2 = min(m.t_double_s for p in pts for m in p.modes if m.re > 0)
        assert row.cg_x_in == x
        assert row.worst_t_double_s == t2 and row.end_V_kts == pts[-1].V_kts
        assert row["Mw_cg@100kt"] == pytest.approx(np.interp(100.0, V, [p.body_cg.Mw for p in pts]), rel=1e-12)


def test_bookkeeping_form_reaches_the_thesis_port(tmp_path, data):
    """``form = "fortran"`` evaluates the Appendix B port in that form (the same program, called
    twice: bookkeeping of the option's path); the default study's hash is unchanged by the
    option (a study written before forms resumes)."""
    from pyanalysis.thesis.transition_programs import accelerating
    text = """
[study]
sampling = "grid"
{form}
[inputs]
cg_x_in = {{ values = [61.75] }}
[outputs]
names = ["worst_t_double_s"]
"""
    study = parse_study(text.format(form='form = "fortran"'))
    assert study.fingerprint() != parse_study(text.format(form="")).fingerprint()
    assert parse_study(text.format(form="")).fingerprint() == \
        parse_study(text.format(form='form = "derived"')).fingerprint()
    run_study(study, tmp_path, workers=1, progress=False)
    row = read_table(tmp_path / "table.csv").iloc[0]
    pts = accelerating(replace(data, x_cg_in=61.75), form="fortran")
    assert row.worst_t_double_s == min(m.t_double_s for p in pts for m in p.modes if m.re > 0)


def test_Mw_about_the_CG_moves_with_the_CG_as_the_reference_shift_predicts(tmp_path, data):
    """Moving the CG aft by dx moves the moment reference: M_w(CG) = M_w(a.c.) - (m/I_yy)(h - h_nWB) Z_w
    (the thesis's H1 shift, App. C; Babister), so at a given speed

        dM_w(CG) = -(m/I_yy) Z_w dx

    destabilizing (Z_w < 0). The CG move also changes the trim (stick, tail incidence) and so
    the transition's alpha a little; M_w about the a.c. is then not exactly the same at both
    CGs. Tolerance 5 % of the predicted change: the trim moves the tail's incidence, not its
    lift slope, and alpha by a few tenths of a degree, which changes M_w(a.c.) by a few per
    cent of this shift at the speeds where the wing-body and tail dominate (100-150 kt)."""
    dx_in = 12.0
    study = parse_study(f"""
[study]
sampling = "grid"
[inputs]
cg_x_in = {{ values = [{data.x_cg_in - dx_in / 2}, {data.x_cg_in + dx_in / 2}] }}
[outputs]
derivatives = ["Mw", "Zw"]
axes = ["cg"]
at_kts = [100, 150]
""")
    run_study(study, tmp_path, workers=1, progress=False)
    fwd, aft = (r for _, r in read_table(tmp_path / "table.csv").iterrows())
    k = data.mass_slug / data.Iyy_slug_ft2
    for V in (100, 150):
        Zw = 0.5 * (fwd[f"Zw_cg@{V}kt"] + aft[f"Zw_cg@{V}kt"])
        predicted = -k * Zw * dx_in / 12.0
        got = aft[f"Mw_cg@{V}kt"] - fwd[f"Mw_cg@{V}kt"]
        assert predicted > 0 and got > 0, "an aft CG must destabilize M_w"
        assert got == pytest.approx(predicted, rel=0.05), \
            f"V={V} kt: dMw {got:.5g}, predicted {predicted:.5g}, rel. error {(got - predicted) / predicted:+.2%}"


def test_bookkeeping_jsbsim_mode_at_the_data_set_reproduces_fly_accelerating(tmp_path):
    """transition = "jsbsim" with the intake at the data set's station (the nozzles fixed where
    the XML has them) gives fly_accelerating's linearized M_w at 100 kt (the same flight and
    linearization, called through the study runner); a moved intake gives a different one."""
    from pyanalysis.comparison import fly_accelerating
    study = parse_study("""
[study]
transition = "jsbsim"
sampling = "grid"
nozzles = "fixed"
[inputs]
intake_x_in = { values = [-60.0, -90.0] }
[outputs]
names = ["end_V_kts"]
derivatives = ["Mw"]
axes = ["cg"]
at_kts = [100]
""")
    run_study(study, tmp_path, workers=1, progress=False)
    nominal, moved = (r for _, r in read_table(tmp_path / "table.csv").iterrows())
    pts = fly_accelerating(fglin_above_kts=None).points
    V = [p.V_kts for p in pts]
    expected = np.interp(100.0, V, [p.derivs[("jsbsim", "body_cg")].Mw for p in pts])
    assert nominal["Mw_cg@100kt"] == pytest.approx(expected, rel=1e-12)
    assert moved["Mw_cg@100kt"] != pytest.approx(expected, rel=1e-3)


def test_local_pool_is_capped_at_the_cores_and_the_samples(tmp_path, capsys):
    """Issue 27, item 1: --workers 64 (or 100 000) on 2 samples started thousands of processes.
    The pool is at most min(cores, samples), and the run says so when it caps a request."""
    from pyanalysis.studies.runner import default_workers, local_workers
    cores = default_workers()
    assert local_workers(100000, 2) == min(cores, 2)
    assert local_workers(None, 1000) == cores
    assert local_workers(64, 0) == 1
    r = run_study(parse_study(SMALL.format(n=2)), tmp_path, workers=64, progress=False)[0]
    assert r.workers == min(cores, 2) and r.evaluated == 2
    assert f"64 workers requested, {min(cores, 2)} started" in capsys.readouterr().err


def test_study_json_is_strict_json(tmp_path):
    """Issue 27, item 9: study.json had bare NaN, which is
    not JSON (the unused mean and sd of a uniform input). Every non-finite number is null; a
    strict parser reads the file."""
    import json
    run_study(parse_study(SMALL.format(n=2)), tmp_path, workers=1, progress=False)
    text = (tmp_path / "study.json").read_text()
    json.loads(text, parse_constant=lambda c: (_ for _ in ()).throw(ValueError(f"non-JSON constant {c}")))
