"""The flight-dynamics pipeline: the P.1127 in JSBSim, trimmed, flown and linearized.

Modules: :mod:`~pyanalysis.fdm.trim` (hover to wing-borne trim on JSBSim's own
accelerations, and the level trim at a held nozzle angle), :mod:`~pyanalysis.fdm.linearize` (central differences of
JSBSim's forces), :mod:`~pyanalysis.fdm.fglinearization` (JSBSim's own
linearizer, a cross-check), :mod:`~pyanalysis.fdm.transition_flights` (the two
transitions in the FDM).
"""
