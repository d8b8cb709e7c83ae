"""``design_study.py``: a design or uncertainty study over the P.1127's transition.

Reads a study file (TOML, :mod:`pyanalysis.studies.spec`), runs its samples on
the local process pool (every core) or on a Dask cluster (``--scheduler`` or
the environment variable ``P1127_DASK_SCHEDULER``), into a resumable store in
``--out`` (rerun to finish an interrupted study), and draws its figures.
``--page`` runs the two example studies of ``study_files/`` and regenerates
``docs/studies.md`` and its figures.
"""

from __future__ import annotations

import re
import sys
import time
from pathlib import Path

from . import OneLineParser, count, figures_option, model_root, path_arg, root_option, run, writable_folder

PROG = "design_study.py"

MAX_SAMPLES = 2_000_000
"""The most samples one study runs (a grid of 10 inputs at 5 points is about 10^7)."""

ROOT_REFUSED = ("a study's store is fingerprinted on its study file, not on a model folder (a resumed study could "
                "mix two models), and a Dask cluster's workers load the model installed with the package; vary the "
                "inputs in the study file (pyanalysis.studies.inputs), or install the edited model as the package")
"""Why ``--root`` is refused here (:func:`pyanalysis.cli.root_option`)."""

_ADDRESS = re.compile(r"^(tcp|tls|inproc|ucx)://[^\s:/]+(:\d{1,5})?$")


def _count(name):
    return count(name)


def parser() -> OneLineParser:
    """The command's argument parser."""
    ap = OneLineParser(prog=PROG, description="Run a design or uncertainty study (a TOML study file) over the "
                                              "P.1127's transition: a table with units, figures, resumable.")
    ap.add_argument("study", nargs="?", type=path_arg("study"), help="study file (study_files/*.toml)")
    ap.add_argument("--out", type=path_arg("--out"), default=None,
                    help="output folder, the study's store: rerun with the same folder to resume "
                         "(default out/studies/<name>)")
    ap.add_argument("--samples", type=_count("--samples"), default=None,
                    help="override the study's samples (sobol: the base N, a power of 2; lhs: runs; "
                         "grid: points per input)")
    ap.add_argument("--scheduler", default=None,
                    help="Dask scheduler address tcp://HOST:PORT (default: $P1127_DASK_SCHEDULER, else the "
                         "local process pool on every core)")
    ap.add_argument("--workers", type=_count("--workers"), default=None,
                    help="local pool size (default every core)")
    ap.add_argument("--limit", type=_count("--limit"), default=None,
                    help="evaluate at most this many of the remaining samples, then stop (rerun to resume)")
    figures_option(ap)
    root_option(ap, refused=ROOT_REFUSED)
    ap.add_argument("--quiet", action="store_true", help="no progress bar")
    ap.add_argument("--page", action="store_true",
                    help="run (or resume) the example studies of study_files/ into out/studies/ and regenerate "
                         "docs/studies.md with its figures in docs/figures/")
    return ap


def _check_scheduler(ap, address):
    import os

    from ..studies.runner import SCHEDULER_ENV
    where = "--scheduler" if address else SCHEDULER_ENV
    address = address or os.environ.get(SCHEDULER_ENV) or None
    if address and not _ADDRESS.match(address):
        ap.error(f"{where} {address!r}: expected an address such as tcp://HOST:PORT")
    return address


def main(argv=None) -> int:
    """Run the command; returns the exit code.

    Parameters
    ----------
    argv : list of str, optional
        Arguments (default ``sys.argv[1:]``).
    """
    from ..studies.spec import StudyFileError, load_study

    ap = parser()
    args = ap.parse_args(argv)
    model_root(ap, args.root, refused=ROOT_REFUSED)
    scheduler = _check_scheduler(ap, args.scheduler)
    if args.page:
        if args.study is not None or args.samples is not None or args.limit is not None:
            ap.error("--page runs the example studies as shipped: give no study file, --samples or --limit")
        from ..studies.page import EXAMPLES, write_page
        root = Path(__file__).resolve().parents[2]
        missing = [n for n in EXAMPLES if not (root / "study_files" / f"{n}.toml").is_file()]
        if missing or not (root / "docs").is_dir():
            ap.error(f"--page needs the repository checkout (study_files/{missing[0] if missing else ''}.toml and docs/ "
                     f"under {root}); run it from the checkout's scripts/design_study.py")
        try:
            lines = write_page(root, scheduler=scheduler, workers=args.workers, progress=not args.quiet)
        except StudyFileError as e:
            ap.error(str(e))
        for line in lines:
            print(line)
        return 0
    if args.study is None:
        ap.error("give a study file (or --page)")
    try:
        study = load_study(args.study)
        if args.samples is not None:
            study = study.with_samples(args.samples)
    except StudyFileError as e:
        ap.error(str(e))
    from ..studies.runner import StoreError, run_study
    from ..studies.sampling import sample_count
    n = sample_count(study)
    if n > MAX_SAMPLES:
        ap.error(f"{args.study}: {n} samples is more than this tool runs ({MAX_SAMPLES:,}); fewer points per input")
    target = args.out or Path("out/studies") / study.name
    if target.is_dir() and any(target.iterdir()) and not (target / "study.json").exists():
        ap.error(f"--out {target}: holds other files and no study (study.json): give an empty or new folder, "
                 "or a study's folder to resume it")
    out = writable_folder(ap, "--out", target)
    t0 = time.perf_counter()
    try:
        reports = run_study(study, out, scheduler=scheduler, workers=args.workers, progress=not args.quiet,
                            limit=args.limit)
    except StoreError as e:
        ap.error(str(e))
    except OSError as e:
        if scheduler:  # the Dask client's failure to connect is an OSError
            from ..errors import ModelError
            raise ModelError(f"cannot reach the Dask scheduler {scheduler}: {e}") from None
        raise
    for r in reports:
        print(f"{r.stage}: {r.total} samples, {r.stored_before} already stored, {r.evaluated} evaluated "
              f"({r.failed} failed) in {r.seconds:.1f} s on {r.workers} worker(s), {r.executor}")
    complete = all(r.stored_before + r.evaluated == r.total for r in reports)
    if complete and args.figures:
        from ..studies.figures import sobol_warnings, study_figures
        for path in study_figures(study, out, out / "figures"):
            print(f"wrote {path}")
        for warning in sobol_warnings(study, out):
            print(f"{PROG}: warning: {warning}", file=sys.stderr)
    print(f"{'wrote' if complete else 'stored so far in'} {out}/ in {time.perf_counter() - t0:.1f} s"
          + ("" if complete else " (rerun the same command to finish)"))
    return 0


def cli() -> int:
    """Console entry point."""
    return run(main, PROG)


if __name__ == "__main__":  # python -m pyanalysis.cli.NAME
    raise SystemExit(cli())
