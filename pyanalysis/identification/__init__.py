"""Reconstruction of the thesis's lost data card as an inverse problem.

The thesis's Fig. 2 and its Fortran data cards are lost; the model's missing
inputs were estimated one at a time (docs/data-provenance.md). Here they are
identified, as a flight-test engineer identifies a model, from the thesis's own
reported results of the *accelerating* transition (Section VI), through the
port of its Appendix B program (:func:`pyanalysis.thesis.transition_programs.accelerating`,
1 s Euler steps as the thesis):

* :mod:`~pyanalysis.identification.targets` -- the thesis's statements, each typed
  once with its line and a tolerance that reflects how it is stated;
* :mod:`~pyanalysis.identification.parameters` -- the free inputs, each with
  bounds from physics or public data, cited;
* :mod:`~pyanalysis.identification.fit` -- the weighted residuals, a seeded global
  search (``scipy.optimize.differential_evolution``) polished by bounded least
  squares, and the identifiability of the result.

Held out, never read by the fit: Hawker Siddeley's Table I and the
nonaccelerating transition (Appendix C).
"""
