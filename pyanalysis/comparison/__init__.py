"""The comparison layer: above both pipelines, it asks each for what it computes and sets
the results side by side (the report package formats them; neither pipeline imports this).

* :mod:`~pyanalysis.comparison.sources`: the FDM's points with the thesis's closed form at
  the same states (:func:`fly_accelerating`, :func:`fly_steady`);
* :mod:`~pyanalysis.comparison.closed_form_at_table1`: the closed form at Table I's rows;
* :mod:`~pyanalysis.comparison.sensitivity`: what each estimated input costs there;
* :mod:`~pyanalysis.comparison.section_vi`: the thesis's Section VI stability statements
  beside this model's, in each form of the closed form;
* :mod:`~pyanalysis.comparison.lateral_checks`: the lateral-directional checks (flown in JSBSim);
* :mod:`~pyanalysis.comparison.digital_datcom`: every derivative Digital Datcom prints for the
  model's deck, beside the model's;
* :mod:`~pyanalysis.comparison.validation_results`: everything ``docs/validation.md`` reports,
  computed once.

Importing the package costs only :mod:`~pyanalysis.comparison.sources` (the main job
imports it before its flight).
"""

from .sources import SOURCES, closed_form_source, fly_accelerating, fly_steady

__all__ = ["closed_form_source", "SOURCES", "fly_accelerating", "fly_steady"]
