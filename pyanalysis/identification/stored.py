"""The stored reconstructions: the fits ``scripts/reconstruct.py`` writes and every page and
data set reads (``pyanalysis/identification/data/<dataset>.json``)."""

from __future__ import annotations

import json
from importlib import resources
from pathlib import Path

from ..errors import InputError
from ..model.datasets import FIT_FORMS
from .parameters import PARAMETERS

__all__ = ["FIT_FILE", "generated_by", "load_fit", "save_fit"]

FIT_FILE = "reconstructed.json"


def _fit_form(dataset: str) -> str:
    """The closed form ``dataset`` was fitted through; an InputError if it has no stored fit."""
    if dataset not in FIT_FORMS:
        raise InputError(f"no stored fit of the data set {dataset!r}: the reconstructions are {', '.join(FIT_FORMS)}")
    return FIT_FORMS[dataset]


def generated_by(dataset: str) -> str:
    """The ``generated_by`` line a stored fit carries first: the command that writes it. The
    stored fits are generated files: among them, in ``settings.pinned_only.x``, copies of the
    independent data set's values (the parameters that fit left free), which go stale when
    the XML changes; ``test_stored_fit_is_current`` checks them against the model.

    Parameters
    ----------
    dataset : {"reconstructed", "reconstructed-fortran"}
        Which reconstruction (:data:`pyanalysis.model.datasets.FIT_FORMS`).

    Examples
    --------
    >>> generated_by("reconstructed-fortran")
    'python scripts/reconstruct.py --form fortran (pyanalysis.identification.stored.save_fit): do not edit by hand'
    """
    form = _fit_form(dataset)
    return (f"python scripts/reconstruct.py{'' if form == 'derived' else ' --form ' + form} "
            f"(pyanalysis.identification.stored.save_fit): do not edit by hand")


def _fit_path(dataset: str = "reconstructed") -> Path:
    return Path(str(resources.files("pyanalysis.identification") / "data" / f"{dataset}.json"))


def load_fit(dataset: str = "reconstructed") -> dict:
    """The stored reconstruction: per reading of the transition's end, the optima of each
    seed, their costs, the best parameters [their units] and the search settings.

    Parameters
    ----------
    dataset : {"reconstructed", "reconstructed-fortran"}
        Which reconstruction (:data:`pyanalysis.identification.dataset.FIT_FORMS`).
    """
    _fit_form(dataset)
    return json.loads(_fit_path(dataset).read_text())


def save_fit(results: dict, settings: dict, path: Path | None = None, dataset: str = "reconstructed") -> Path:
    """Store fits (reading -> :class:`~pyanalysis.identification.fit.FitResult`).

    Parameters
    ----------
    results : dict
        ``"fortran"`` and/or ``"nozzles_zero"`` -> FitResult.
    settings : dict
        The search's settings (seeds, population, generations), stored beside.
    path : Path, optional
        Default the package's ``identification/data/<dataset>.json``.
    dataset : {"reconstructed", "reconstructed-fortran"}
    """
    out = {"generated_by": generated_by(dataset), "parameters": [p.name for p in PARAMETERS], "settings": settings,
           "readings": {}}
    for reading, r in results.items():
        out["readings"][reading] = {
            "x": [float(v) for v in r.x], "cost": float(r.cost), "independent_cost": float(r.independent_cost),
            "seeds": list(r.seeds), "optima": [[float(v) for v in o] for o in r.optima],
            "costs": [float(c) for c in r.costs], "evaluations": int(r.evaluations),
        }
    path = _fit_path(dataset) if path is None else Path(path)
    path.write_text(json.dumps(out, indent=1) + "\n")
    return path
