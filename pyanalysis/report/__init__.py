"""Reporting: the CSV contract (:mod:`~pyanalysis.report.export`), the figures
(:mod:`~pyanalysis.report.plots`), the comparison with Table I and the cost of the
estimates (:mod:`~pyanalysis.report.validation`, and the page it writes,
:mod:`~pyanalysis.report.validation_page`).
"""
