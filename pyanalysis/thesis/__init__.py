"""The thesis's pipeline: its Section IV force model, closed-form derivatives, the
transition programs of Appendices B and C, and Hawker Siddeley's Table I.

Modules: :mod:`~pyanalysis.thesis.forces`, :mod:`~pyanalysis.thesis.closed_form`,
:mod:`~pyanalysis.thesis.transition_programs`, :mod:`~pyanalysis.thesis.hawker_siddeley`.
"""
