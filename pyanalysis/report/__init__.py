"""Reporting: formats and draws what the pipelines and the comparison layer give it.

The CSV contract (:mod:`~pyanalysis.report.export`, written by
:mod:`~pyanalysis.report.csvfile`; the lateral tables :mod:`~pyanalysis.report.lateral_tables`),
the figures (:mod:`~pyanalysis.report.plots`; the lateral roots'
:mod:`~pyanalysis.report.lateral_figures`), the per-run report
(:mod:`~pyanalysis.report.run_report`), and the pages: docs/validation.md
(:mod:`~pyanalysis.report.validation_page`, its tables :mod:`~pyanalysis.report.validation_tables`,
its lateral section :mod:`~pyanalysis.report.lateral_validation`), docs/reconstruction.md
(:mod:`~pyanalysis.report.reconstruction_page`) and docs/handling-qualities.md
(:mod:`~pyanalysis.report.handling_page`). Nothing here flies, trims or evaluates a model:
the numbers come from :mod:`pyanalysis.comparison` and the pipelines.
"""
