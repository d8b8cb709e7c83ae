"""Running a study: samples on a local process pool, or on a Dask cluster, into a resumable store.

Execution. Samples go out in batches (a task of several samples, so that a
~30 ms sample of the thesis's port is not swamped by the cost of a task) to a
:class:`concurrent.futures.ProcessPoolExecutor` with one worker per core (the
default), or, given a scheduler address (``--scheduler tcp://HOST:PORT`` or
the environment variable :data:`SCHEDULER_ENV`), to a
:class:`dask.distributed.Client`. Either way each worker process loads the
model's data once (:func:`_context`, cached per process) and reuses it for
every sample it evaluates (the local pool's forked workers inherit it from the
parent, which loads it before the pool starts); a sample's result depends on its inputs alone, so
the table is the same on any executor and in any order. On a Dask cluster the
workers import :func:`evaluate_batch` from ``pyanalysis``: install the same
version of this package (it carries the model) in the workers' environment.

The store. In the output folder, ``study.json`` fixes the study (its
fingerprint), ``samples.csv`` holds the design, and ``results.csv`` (and
``map_results.csv`` for a design map) gets one full-precision row per sample
as each batch finishes, flushed at once. A rerun reads what is stored, drops a
line cut short by a kill, and evaluates only the samples not yet there. When
every sample is stored, ``table.csv`` (``map.csv``) is the stored rows in
sample order. Every CSV starts with ``#`` lines naming each column's unit.

A sample whose transition fails (a departure, a trim out of travel) is stored
with its one-line reason in ``status`` and NaN outputs; it is not re-run.
"""

from __future__ import annotations

import json
import math
import multiprocessing as mp
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from ..errors import ModelError
from ..fdm.transition_flights import fly_script, linearize_point
from ..model import aircraft_data, load_fdm
from ..thesis.hawker_siddeley import table1_speeds_kts  # as the comparison's flights: Table I's speeds too
from ..thesis.transition_programs import accelerating
from .inputs import BY_NAME, apply_inputs, jsbsim_properties, nominal_values
from .outputs import evaluate_outputs, output_unit, track_of
from .sampling import design, map_design
from .spec import Study

__all__ = ["SCHEDULER_ENV", "RunReport", "run_study", "evaluate_batch", "read_table", "default_workers", "local_workers",
           "StoreError"]

SCHEDULER_ENV = "P1127_DASK_SCHEDULER"
"""Environment variable naming a Dask scheduler (``tcp://HOST:PORT``) when no ``--scheduler`` is given."""

_BATCH_S = 0.5
"""Target seconds of work per task: long enough that a task's overhead (pickling, a
round trip to the scheduler) is a few percent of it."""

_COST_S = {"thesis": 0.035, "jsbsim": 0.12}
"""Rough cost of one sample [s] on one core (benchmarks/bench_study.py), to size the batches."""


_UNTRIMMED_LBFT = 1.0
"""A moment left [ft lbf] above which a point of the thesis's port is untrimmed (the
stick at a stop): the bracketed solve leaves about 1e-7 ft lbf when it trims."""


class StoreError(RuntimeError):
    """An output folder that holds another study's results."""


@dataclass
class RunReport:
    """What one run did.

    Attributes
    ----------
    stage : str
        ``main`` or ``map``.
    total, stored_before, evaluated, failed : int
        Samples in the stage; already stored when the run began; evaluated by this run;
        of those stored now, how many failed.
    seconds : float
        Wall time of this run's evaluations.
    workers : int
    executor : str
        ``local`` or the scheduler's address.
    """

    stage: str
    total: int
    stored_before: int
    evaluated: int
    failed: int
    seconds: float
    workers: int
    executor: str


def default_workers() -> int:
    """The cores this process may use."""
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)


# ---------------------------------------------------------------- the worker side

_CONTEXTS: dict = {}


def _context(transition: str, dataset: str) -> dict:
    """The model's data, loaded once per worker process (and per data set)."""
    key = (transition, dataset)
    if key not in _CONTEXTS:
        fdm = load_fdm(dataset=dataset)
        _CONTEXTS[key] = {"d": aircraft_data(fdm), "fdm": fdm}
    return _CONTEXTS[key]


def _fly_jsbsim(d, ctx: dict, dataset: str) -> list:
    """The accelerating transition flown in JSBSim with ``d``'s stations set on the
    model through its property tree, then linearized.

    The worker's loaded model gives the aircraft data (:func:`_context`, once per
    worker); the two JSBSim executives, the script's and the linearization's, are
    made afresh for each sample (about 3 ms each, 10 % of a sample): a script reset
    and flown again differs from a fresh one by about 1e-5 ft/s, and a linearization
    executive reused over samples by about 1e-14 in M_w, and a sample must not
    depend on what its worker ran before (the tables on any executor are identical).
    """
    props = jsbsim_properties(d)
    _, states = fly_script(dataset=dataset, properties=props, also_at_kts=table1_speeds_kts())
    lin = load_fdm(dataset=dataset)
    for name, value in props.items():
        lin[name] = value
    return [linearize_point(lin, d, s, i, target, fglin=False) for i, (target, s) in enumerate(states)]


def _evaluate(study: Study, names: list, values, ctx: dict) -> dict:
    # inputs of the study that this stage does not vary (the design map's others) stand at
    # the data set's values, so that both stages place the nozzles alike
    vals = {n: v for n, v in nominal_values(ctx["d"]).items() if n in study.input_names}
    vals.update(zip(names, values))
    d = apply_inputs(ctx["d"], vals, study.nozzles)
    if study.transition == "thesis":
        points = accelerating(d, form=study.form)
        worst = max(points, key=lambda p: abs(p.moment_residual_lbft))
        if abs(worst.moment_residual_lbft) > _UNTRIMMED_LBFT:
            raise ModelError(f"the moment cannot be trimmed at {worst.V_kts:.0f} kt: "
                             f"{worst.moment_residual_lbft:.0f} ft lbf left with the stick at its stop")
        track = track_of(points, "closed_form")
    else:
        track = track_of(_fly_jsbsim(d, ctx, study.dataset), "jsbsim")
    return evaluate_outputs(track, study.outputs, study.window_kts)


def evaluate_batch(study: Study, names: list, batch: list) -> list:
    """Evaluate samples (in a worker).

    Parameters
    ----------
    study : Study
    names : list of str
        The input names of the columns of ``batch``'s values.
    batch : list of (int, sequence of float)
        Sample id and input values.

    Returns
    -------
    list of dict
        Per sample: ``sample``, the inputs, the outputs, ``status`` (``ok`` or the
        one-line reason it failed).
    """
    ctx = _context(study.transition, study.dataset)
    rows = []
    for sid, values in batch:
        row = {"sample": int(sid), **{n: float(v) for n, v in zip(names, values)}}
        try:
            row.update(_evaluate(study, names, values, ctx), status="ok")
        except (ModelError, ValueError, FloatingPointError, ArithmeticError) as e:
            row.update({o: float("nan") for o in study.outputs}, status=f"failed: {e}".replace("\n", " "))
        rows.append(row)
    return rows


# ---------------------------------------------------------------- the store

def _fmt(v) -> str:
    if isinstance(v, str):
        return v if "," not in v and '"' not in v else '"' + v.replace('"', '""') + '"'
    return repr(float(v)) if isinstance(v, float) else str(v)


def _units(study: Study, names: list) -> dict:
    u = {"sample": "id (row of samples.csv)"}
    u.update({n: BY_NAME[n].unit for n in names})
    u.update({o: output_unit(o) for o in study.outputs})
    u["status"] = "ok, or why the sample failed"
    return u


def _header(title: str, units: dict) -> str:
    return "".join([f"# {title}\n", *(f"# {c}: {u}\n" for c, u in units.items()), ",".join(units) + "\n"])


def _stored(path: Path) -> set:
    """The sample ids stored in ``path``, after cutting a last line a kill left unfinished."""
    if not path.exists():
        return set()
    raw = path.read_bytes()
    if raw and not raw.endswith(b"\n"):
        with path.open("r+b") as f:
            f.truncate(raw.rfind(b"\n") + 1)
        raw = raw[: raw.rfind(b"\n") + 1]
    lines = [ln for ln in raw.decode().splitlines() if ln and not ln.startswith("#")]
    return {int(ln.split(",", 1)[0]) for ln in lines[1:]}


def read_table(path) -> "pd.DataFrame":
    """A study CSV (``table.csv``, ``results.csv``, ``map.csv``).

    Parameters
    ----------
    path : path-like
    """
    import pandas as pd
    return pd.read_csv(path, comment="#")


def _open_store(out: Path, study: Study) -> None:
    out.mkdir(parents=True, exist_ok=True)
    meta = out / "study.json"
    fp = study.fingerprint()
    if meta.exists():
        old = json.loads(meta.read_text()).get("fingerprint")
        if old != fp:
            raise StoreError(f"{out} holds the results of another study (or another --samples): "
                             f"use another --out, or delete {out}")
        return
    meta.write_text(json.dumps(_strict({"fingerprint": fp, "study": asdict(study)}), indent=1, default=str,
                               allow_nan=False) + "\n")


def _strict(x):
    """``x`` with every non-finite float as None: strict JSON (``null``), not Python's ``NaN``."""
    if isinstance(x, float) and not math.isfinite(x):
        return None
    if isinstance(x, dict):
        return {k: _strict(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_strict(v) for v in x]
    return x


# ---------------------------------------------------------------- executors

def _batches(todo: list, workers: int, transition: str, batch: int | None = None) -> list:
    if batch is not None:
        return [todo[i:i + batch] for i in range(0, len(todo), batch)]
    per = max(1, int(_BATCH_S / _COST_S[transition]))
    # at least about four tasks per worker, so the last ones do not leave cores idle
    per = max(1, min(per, math.ceil(len(todo) / (4 * workers))))
    return [todo[i:i + per] for i in range(0, len(todo), per)]


def _warm(study: Study) -> None:
    """Load the model's data and evaluate the data set's transition once in this process:
    forked workers inherit the loaded data and the warm caches (imports, the XML's
    tables: about 0.4 s a process) instead of each paying for them."""
    ctx = _context(study.transition, study.dataset)
    if study.transition == "thesis":
        accelerating(ctx["d"])


class _Local:
    def __init__(self, workers, study):
        fork = "fork" in mp.get_all_start_methods()
        if fork:
            _warm(study)
        ctx = mp.get_context("fork") if fork else None
        self.workers = workers
        self.pool = ProcessPoolExecutor(max_workers=workers, mp_context=ctx)
        self.name = "local"

    def map_unordered(self, fn, args_list):
        futs = [self.pool.submit(fn, *a) for a in args_list]
        try:
            for f in as_completed(futs):
                yield f.result()
        finally:
            for f in futs:
                f.cancel()

    def close(self):
        self.pool.shutdown(cancel_futures=True)


class _Dask:
    def __init__(self, address):
        from distributed import Client
        self.client = Client(address, timeout="20s")
        self.workers = max(1, sum(self.client.nthreads().values()))
        self.name = address

    def map_unordered(self, fn, args_list):
        from distributed import as_completed
        futs = [self.client.submit(fn, *a, pure=False) for a in args_list]
        try:
            for f in as_completed(futs):
                yield f.result()
        finally:
            self.client.cancel(futs)

    def close(self):
        self.client.close()


def local_workers(requested: int | None, samples: int) -> int:
    """The local pool's size: the request (default every core), at most the cores and the
    samples to evaluate (more processes than either only cost memory: issue 27, 100 000
    requested started 5 300 processes and filled 24 GB).

    Parameters
    ----------
    requested : int or None
        ``--workers`` (None: every core).
    samples : int
        The samples to evaluate.
    """
    return max(1, min(requested or default_workers(), default_workers(), max(1, samples)))


def _executor(scheduler: str | None, workers: int | None, study: Study, samples: int):
    address = scheduler or os.environ.get(SCHEDULER_ENV) or None
    if address:
        return _Dask(address)
    n = local_workers(workers, samples)
    if workers is not None and n < workers:
        print(f"note: {workers} workers requested, {n} started (at most the {default_workers()} cores and the "
              f"{samples} samples)", file=sys.stderr)
    return _Local(n, study)


def _write_rows(f, cols, rows):
    for r in rows:
        f.write(",".join(_fmt(r[c]) for c in cols) + "\n")
    f.flush()
    os.fsync(f.fileno())


def _run_stage(study, stage, names, X, out, ex, progress, limit, batch):
    path = out / ("results.csv" if stage == "main" else "map_results.csv")
    units = _units(study, names)
    cols = list(units)
    if not path.exists():
        path.write_text(_header(f"P.1127 study {study.name} ({stage}): one row per sample, as it finished", units))
    done = _stored(path)
    todo = [(i, tuple(X[i])) for i in range(len(X)) if i not in done]
    if limit is not None:
        todo = todo[:limit]
    t0, evaluated = time.perf_counter(), 0
    if todo:
        bar = None
        if progress:
            from tqdm import tqdm
            # on a terminal the bar redraws each second; in a log, a line every 30 s
            bar = tqdm(total=len(X), initial=len(done), desc=f"{study.name} {stage}", unit="sample",
                       mininterval=1.0 if sys.stderr.isatty() else 30.0, leave=True)
        with path.open("a") as f:
            args = [(study, names, b) for b in _batches(todo, ex.workers, study.transition, batch)]
            for rows in ex.map_unordered(evaluate_batch, args):
                _write_rows(f, cols, rows)
                evaluated += len(rows)
                if bar is not None:
                    bar.update(len(rows))
        if bar is not None:
            bar.close()
    seconds = time.perf_counter() - t0
    stored = read_table(path)
    failed = int((stored.status != "ok").sum())
    if len(stored) == len(X):
        table = out / ("table.csv" if stage == "main" else "map.csv")
        lines = [ln for ln in path.read_text().splitlines(keepends=True) if ln and not ln.startswith("#")]
        body = sorted(lines[1:], key=lambda ln: int(ln.split(",", 1)[0]))
        title = f"P.1127 study {study.name} ({stage}): one row per sample, in sample order"
        table.write_text(_header(title, units) + "".join(body))
    return RunReport(stage, len(X), len(done), evaluated, failed, seconds, ex.workers, ex.name)


def _write_samples(out: Path, study: Study, X: np.ndarray, name: str, names: list):
    path = out / name
    if path.exists():
        return
    units = {"sample": "id", **{n: BY_NAME[n].unit for n in names}}
    rows = [{"sample": i, **dict(zip(names, map(float, x)))} for i, x in enumerate(X)]
    with path.open("w") as f:
        f.write(_header(f"P.1127 study {study.name}: the samples ({study.sampling}, seed {study.seed})", units))
        _write_rows(f, list(units), rows)


def run_study(study: Study, out, scheduler: str | None = None, workers: int | None = None,
              progress: bool = True, limit: int | None = None, batch: int | None = None) -> list:
    """Run (or resume) a study into the folder ``out``.

    Parameters
    ----------
    study : Study
    out : path-like
        The store (module docstring); made if missing.
    scheduler : str, optional
        A Dask scheduler address; default the environment variable :data:`SCHEDULER_ENV`,
        else the local process pool.
    workers : int, optional
        Local pool size (default every core); ignored with a scheduler.
    progress : bool
        Show tqdm progress bars.
    limit : int, optional
        Evaluate at most this many of the remaining samples (per stage) and stop: a
        planned interruption.
    batch : int, optional
        Samples per task; default about 0.5 s of work, and at least four tasks per worker.

    Returns
    -------
    list of RunReport
        One per stage (the samples, then the design map if the study has one).

    Raises
    ------
    StoreError
        If ``out`` holds another study's results.
    """
    out = Path(out)
    _open_store(out, study)
    stages = [("main", study.input_names, design(study), "samples.csv")]
    if study.map is not None:
        stages.append(("map", [study.map.x, study.map.y], map_design(study), "map_samples.csv"))
    for stage, names, X, sname in stages:
        _write_samples(out, study, X, sname, names)
    ex = _executor(scheduler, workers, study, max(len(X) for _, _, X, _ in stages))
    try:
        return [_run_stage(study, stage, names, X, out, ex, progress, limit, batch) for stage, names, X, _ in stages]
    finally:
        ex.close()
