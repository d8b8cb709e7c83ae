"""From stability to control: state-space models, handling qualities, stability augmentation.

* :mod:`.statespace`: the Section V equations with their control derivatives as a
  python-control ``StateSpace`` (named states, inputs and outputs, units in the names).
* :mod:`.criteria`: the V/STOL and conventional flying-qualities requirements
  (MIL-F-83300, MIL-F-8785C), clause by clause, and the level of a set of roots.
* :mod:`.sas`: the pitch stability augmentation: its design on the linear models
  along the transition, the gain schedule for ``systems/P1127-sas.xml``.
* :mod:`.lateral_sas`: the roll and yaw stability augmentation designed on the lateral
  models, the schedule for ``systems/P1127-lateral-sas.xml``.
* :mod:`.sas_xml`: both schedules written as JSBSim systems (the one writer of their tables).
"""
