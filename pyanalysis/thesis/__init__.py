"""The thesis's pipeline: its Section IV force model, closed-form derivatives, the
transition programs of Appendices B and C, and Hawker Siddeley's Table I.

Modules: :mod:`~pyanalysis.thesis.forces`, :mod:`~pyanalysis.thesis.closed_form`,
:mod:`~pyanalysis.thesis.transitions`, :mod:`~pyanalysis.thesis.table1`.
"""
