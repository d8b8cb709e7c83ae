"""The P.1127 JSBSim model: where it lives, loading it, a flight state, its data.

Every number of the aircraft lives in the JSBSim XML (``aircraft/P1127/``,
``engine/``, ``systems/``), shipped in this package
(:func:`jsbsim_root`). This subpackage is how the rest of ``pyanalysis`` gets
at them: scalar data through the loaded FDM's properties, tables by parsing
the XML on first use.
"""

from .data import (AircraftData, aircraft_data, neutral_stick_in, nozzles_from_hover_balance,
                   with_pitch_radius_of_gyration)
from .files import (AIRCRAFT, clip_range, control_travel, declared, hover_nozzle_deg, jsbsim_root, nozzle_range_deg, root_of,
                    rpm_range_pct, script_path, stick_range_in, xml_files, xml_table, xml_table2d)
from .state import FlightState, apply_state, load_fdm, throttle_norm

__all__ = ["AIRCRAFT", "AircraftData", "nozzles_from_hover_balance", "with_pitch_radius_of_gyration", "FlightState", "aircraft_data", "apply_state", "throttle_norm", "clip_range", "control_travel", "declared", "hover_nozzle_deg",
           "jsbsim_root", "load_fdm", "neutral_stick_in", "nozzle_range_deg", "root_of", "rpm_range_pct", "script_path",
           "stick_range_in",
           "xml_files", "xml_table", "xml_table2d"]
