"""The P.1127's data sets: which JSBSim aircraft each is, and a script flown with it.

The registry lives with the model it selects, below everything that uses it: loading
(:func:`pyanalysis.model.load_fdm`), flying (:mod:`pyanalysis.fdm`), the studies and the
identification, which writes the reconstructed aircraft
(:mod:`pyanalysis.identification.dataset`).
"""

from __future__ import annotations

from ..errors import InputError

__all__ = ["DATASETS", "RECONSTRUCTED", "RECONSTRUCTED_FORTRAN", "FIT_FORMS", "DATASET_OF_FORM", "aircraft_name",
           "script_with_dataset"]

RECONSTRUCTED = "P1127-reconstructed"
RECONSTRUCTED_FORTRAN = "P1127-reconstructed-fortran"
DATASETS = {"independent": "P1127", "reconstructed": RECONSTRUCTED, "reconstructed-fortran": RECONSTRUCTED_FORTRAN}
"""Data set -> JSBSim aircraft name. ``reconstructed`` is fitted through the closed form in
its derived form, ``reconstructed-fortran`` through the form the thesis's Appendix B
program computed (:mod:`pyanalysis.thesis.forms`)."""

FIT_FORMS = {"reconstructed": "derived", "reconstructed-fortran": "fortran"}
"""Reconstructed data set -> the closed form it was fitted through."""

DATASET_OF_FORM = {form: name for name, form in FIT_FORMS.items()}
"""The closed form a reconstruction is fitted through -> its data set."""


def aircraft_name(dataset: str) -> str:
    """The JSBSim aircraft of a data set.

    Parameters
    ----------
    dataset : {"independent", "reconstructed", "reconstructed-fortran"}

    Raises
    ------
    pyanalysis.errors.InputError
        For an unknown data set (a ValueError; one line naming the known ones).

    Examples
    --------
    >>> aircraft_name("reconstructed-fortran")
    'P1127-reconstructed-fortran'
    """
    if dataset not in DATASETS:
        raise InputError(f"unknown data set {dataset!r}: choose from {', '.join(DATASETS)}")
    return DATASETS[dataset]


def script_with_dataset(script: str, dataset: str) -> str:
    """The text of a script of the independent aircraft (``<use aircraft="P1127" ...>``)
    flown with another data set's aircraft: the one place the swap is made.

    Parameters
    ----------
    script : str
        The script's text (e.g. ``scripts/accel_transition.xml``).
    dataset : {"independent", "reconstructed", "reconstructed-fortran"}

    Raises
    ------
    ValueError
        If the script does not name the P1127 aircraft exactly once.
    """
    name = aircraft_name(dataset)
    if script.count('<use aircraft="P1127"') != 1:
        raise ValueError("the script does not name the P1127 aircraft once")
    return script.replace('<use aircraft="P1127"', f'<use aircraft="{name}"', 1)
