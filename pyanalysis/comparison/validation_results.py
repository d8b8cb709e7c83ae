"""Everything docs/validation.md reports, computed once from the model and Table I.

:func:`validation_results` evaluates the closed form at Table I's rows and what the
estimates cost there (:mod:`~pyanalysis.comparison.closed_form_at_table1`,
:mod:`~pyanalysis.comparison.sensitivity`), the Section VI statements in each form and data
set (:mod:`~pyanalysis.comparison.section_vi`), the lateral-directional checks
(:mod:`~pyanalysis.comparison.lateral_checks`) and the comparison with Digital Datcom
(:mod:`~pyanalysis.comparison.digital_datcom`); :func:`pyanalysis.report.validation_page.page`
formats them.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..thesis.transition_programs import accelerating, nonaccelerating
from .closed_form_at_table1 import closed_form_at_table1, misses, xu_breakdown
from .digital_datcom import datcom_table
from .lateral_checks import lateral_results
from .section_vi import form_effects, mw_cg_near, nonaccelerating_form_rows, section_vi_columns, section_vi_rows
from .sensitivity import sensitivity

__all__ = ["ValidationResults", "validation_results"]


@dataclass
class ValidationResults:
    """The numbers of docs/validation.md (each attribute names the function that made it).

    Attributes
    ----------
    d : AircraftData
        The independent data set.
    table1, cf : pandas.DataFrame
        Table I and :func:`~pyanalysis.comparison.closed_form_at_table1.closed_form_at_table1` at its rows.
    misses : dict
        :func:`~pyanalysis.comparison.closed_form_at_table1.misses`.
    sensitivity : pandas.DataFrame
        :func:`~pyanalysis.comparison.sensitivity.sensitivity`.
    xu_breakdown : dict
        :func:`~pyanalysis.comparison.closed_form_at_table1.xu_breakdown` at 100 kt.
    mw110, mw110_aft, mw110_fortran : float
        :func:`~pyanalysis.comparison.section_vi.mw_cg_near` at 110 kt: the CG as estimated,
        at the aft end of the thesis's range (0.145 MAC), and in the Fortran form [1/(ft s)].
    form_effects : pandas.DataFrame
        :func:`~pyanalysis.comparison.section_vi.form_effects`.
    nonaccelerating_forms : list
        :func:`~pyanalysis.comparison.section_vi.nonaccelerating_form_rows`.
    section_vi : list
        :func:`~pyanalysis.comparison.section_vi.section_vi_rows` (derived form).
    section_vi_forms : tuple
        (labels, :func:`~pyanalysis.comparison.section_vi.section_vi_columns`) of each data set and form.
    reconstructed : tuple or None
        (cf, Section VI rows) of the reconstructed data set.
    lateral : dict
        :func:`~pyanalysis.comparison.lateral_checks.lateral_results`.
    datcom : list or None
        :func:`~pyanalysis.comparison.digital_datcom.datcom_table`.
    """

    d: object
    table1: object
    cf: object
    misses: dict
    sensitivity: object
    xu_breakdown: dict
    mw110: float
    mw110_aft: float
    mw110_fortran: float
    form_effects: object
    nonaccelerating_forms: list
    section_vi: list
    section_vi_forms: tuple
    reconstructed: tuple | None
    lateral: dict
    datcom: list | None


def validation_results(d, d_reconstructed=None, d_reconstructed_fortran=None,
                       datcom_output: str | None = None) -> ValidationResults:
    """Compute every number of docs/validation.md.

    Parameters
    ----------
    d : AircraftData
        The independent data set (the page's subject).
    d_reconstructed : AircraftData, optional
        The reconstructed data set (docs/reconstruction.md): its Table I comparison and
        Section VI roots, and its columns in the comparison of the forms.
    d_reconstructed_fortran : AircraftData, optional
        The data set reconstructed through the Fortran form: its columns in the comparison of
        the forms (with ``d_reconstructed``).
    datcom_output : str, optional
        Digital Datcom's output for the model's deck (``tests/data/datcom/datcom.out``).
    """
    # the Appendix B and C ports with d, run once for every statement made of them
    ports = {"accelerating": accelerating(d), "nonaccelerating": nonaccelerating(d)}
    cf = closed_form_at_table1(d)
    miss, t, cf = misses(d, cf)
    sets = [("independent, derived", d, "derived"), ("independent, Fortran", d, "fortran")]
    if d_reconstructed is not None:
        sets += [("reconstructed, derived", d_reconstructed, "derived"),
                 ("reconstructed, Fortran", d_reconstructed, "fortran")]
    if d_reconstructed_fortran is not None:
        sets += [("reconstructed-fortran, Fortran", d_reconstructed_fortran, "fortran"),
                 ("reconstructed-fortran, derived", d_reconstructed_fortran, "derived")]
    return ValidationResults(
        d=d, table1=t, cf=cf, misses=miss, sensitivity=sensitivity(d), xu_breakdown=xu_breakdown(d, 100),
        # the thesis's CG range is 0.095-0.145 MAC (Sec. II): its aft end
        mw110=mw_cg_near(d), mw110_aft=mw_cg_near(d, cg_mac=0.145), mw110_fortran=mw_cg_near(d, form="fortran"),
        form_effects=form_effects(d, ports["accelerating"]),
        nonaccelerating_forms=nonaccelerating_form_rows(d, ports["nonaccelerating"]),
        section_vi=section_vi_rows(d, points=ports),
        section_vi_forms=([label for label, _, _ in sets], section_vi_columns(sets, {id(d): ports})),
        reconstructed=None if d_reconstructed is None else (closed_form_at_table1(d_reconstructed),
                                                            section_vi_rows(d_reconstructed)),
        lateral=lateral_results(),
        datcom=None if datcom_output is None else datcom_table(d, datcom_output))
