"""The stability augmentation as JSBSim systems: the XML of ``systems/P1127-sas.xml`` and
``systems/P1127-lateral-sas.xml``.

The designs (:mod:`pyanalysis.handling.sas`, :mod:`pyanalysis.handling.lateral_sas`) compute
the gains; this module writes them, with the loops' structure, as JSBSim ``<system>`` text:
the gain schedules as ``<fcs_function>`` tables against true airspeed (:func:`table_1d`) or
true airspeed and nozzle angle (:func:`table_2d`), the one writer of both files' tables.
It imports nothing of the designs: what the text states about them (the pitch SAS's attitude
authority, the lateral loops' poles and authorities) is passed in.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

__all__ = ["table_1d", "table_2d", "pitch_sas_system", "lateral_sas_system", "write_system"]

_AIRSPEED = "velocities/vtrue-kts"
_NOZZLE = "fcs/nozzle-pos-deg"

_MET_NOTES = {"all": "", "point": "margins met here, not at both neighbours",
              "no divergence margin": "a divergence left: no gains stabilize it"}
"""The pitch schedule's comment on each breakpoint, by which margins its gains meet
(:func:`pyanalysis.handling.sas.design_point`)."""


def table_1d(prop: str, V_kts: Sequence, values: Sequence, description: str, notes: Sequence | None = None) -> str:
    """An ``<fcs_function>`` of one table against true airspeed (``velocities/vtrue-kts``).

    Parameters
    ----------
    prop : str
        The function's property name.
    V_kts : sequence of float
        The breakpoints [kt].
    values : sequence of float
        The value at each breakpoint (``%.6g``).
    description : str
        The function's ``<description>``.
    notes : sequence of str, optional
        An XML comment after each row (none where empty).

    Returns
    -------
    str
        The element, indented for a ``<channel>``, ending in a newline.
    """
    notes = notes or [""] * len(V_kts)
    rows = "\n".join(f"      {v:7.1f}  {x:.6g}" + (f"  <!-- {n} -->" if n else "") for v, x, n in zip(V_kts, values, notes))
    return (f'  <fcs_function name="{prop}">\n   <description>{description}</description>\n   <function>\n'
            f'    <table>\n     <independentVar lookup="row">{_AIRSPEED}</independentVar>\n'
            f'     <tableData>\n{rows}\n     </tableData>\n    </table>\n   </function>\n  </fcs_function>\n')


def table_2d(prop: str, V_kts: Sequence, nozzle_deg: Sequence, values: Sequence, description: str,
             cell: str = "10.5f") -> str:
    """An ``<fcs_function>`` of one table against true airspeed (rows, ``velocities/vtrue-kts``)
    and nozzle angle (columns, ``fcs/nozzle-pos-deg``).

    Parameters
    ----------
    prop : str
        The function's property name.
    V_kts : sequence of float
        The row breakpoints [kt].
    nozzle_deg : sequence of float
        The column breakpoints [deg].
    values : sequence of sequence of float
        Rows by airspeed of values by nozzle angle.
    description : str
        The function's ``<description>``.
    cell : str
        The format of each value (a 10-character column).

    Returns
    -------
    str
        The element, indented for a ``<channel>``, ending in a newline.
    """
    header = "            " + "".join(f"{n:10.1f}" for n in nozzle_deg)
    rows = "\n".join(f"      {v:6.1f}" + "".join(f"{x:{cell}}" for x in row) for v, row in zip(V_kts, values))
    return (f'  <fcs_function name="{prop}">\n   <description>{description}</description>\n   <function>\n'
            f'    <table>\n     <independentVar lookup="row">{_AIRSPEED}</independentVar>\n'
            f'     <independentVar lookup="column">{_NOZZLE}</independentVar>\n'
            f'     <tableData>\n{header}\n{rows}\n     </tableData>\n    </table>\n   </function>\n  </fcs_function>\n')


def write_system(text: str, path: Path | str) -> Path:
    """Write a system's text to ``path``.

    Parameters
    ----------
    text : str
        The XML (:func:`pitch_sas_system`, :func:`lateral_sas_system`).
    path : path
        The file.

    Returns
    -------
    pathlib.Path
    """
    path = Path(path)
    path.write_text(text)
    return path


def _trim_map_table(schedule) -> str:
    return table_2d("sas/trim-feedforward-in", schedule.map_V_kts, schedule.map_nozzle_deg, schedule.map_stick_in,
                    "The trim map, in: the stick that zeroes the pitching moment at the attitude and the design "
                    "transition's angle of attack, 95 % RPM, flaps 50, against true airspeed (rows, kt) and nozzle "
                    "angle (columns, deg) (pyanalysis.handling.sas.trim_map)")


def pitch_sas_system(schedule, *, theta_per_stick_deg: float, stick_travel_in: tuple) -> str:
    """``systems/P1127-sas.xml``: the pitch SAS and attitude command with ``schedule``'s gains.

    Parameters
    ----------
    schedule : pyanalysis.handling.sas.GainSchedule
        The gains against airspeed (each breakpoint commented with the margins it meets) and
        the trim map.
    theta_per_stick_deg : float
        Attitude commanded by the whole of the stick [deg]
        (:data:`pyanalysis.handling.sas.THETA_PER_STICK_DEG`).
    stick_travel_in : tuple of float
        (min, max) stick [in]: the integrator's clip, no windup beyond the travel.

    Returns
    -------
    str
        The XML.
    """
    V = schedule.V_kts
    lo, hi = stick_travel_in
    notes = [_MET_NOTES[m] for m in schedule.met] if schedule.met else None
    text = f"""<?xml version="1.0"?>
<!-- Generated by scripts/design_sas.py (pyanalysis.handling.sas): do not edit by hand. -->
<system name="P1127-sas">
 <documentation>
  Pitch stability augmentation and attitude command (pyanalysis.handling.sas). Output
  sas/stick-in, in of stick, positive forward, adds to the pilot's stick, so it acts
  through the Fig. 10 tailplane and Fig. 11 puffer gearing.
  - SAS (inner loop): K_q q + K_theta (theta - theta_cmd), gains against true airspeed,
    designed on the linear models of the accelerating transition so that every dynamic
    clause of MIL-F-8785C (Category C) is Level 1 with a margin (docs/handling-qualities.md).
  - Attitude command (outer loop): theta_cmd = ap/theta-ref-deg less sas/theta-per-stick-deg
    per unit of the front end's stick and elevator trim (a JSBSim front end's pilot); the trim
    map (airspeed and nozzle angle) as a feedforward; an integral of the attitude error,
    its zero a factor 4 below the closed-loop short period.
  sas/engage = 1 engages both (the attitude hold, ap/attitude-hold-engage, stays off).
 </documentation>

 <property value="0">sas/engage</property>
 <property value="{theta_per_stick_deg:g}">sas/theta-per-stick-deg</property>

 <channel name="Pitch SAS">
{table_1d("sas/kq-in_per_rad_sec", V, schedule.Kq_in_per_rad_sec, "Pitch-rate gain K_q, in per rad/s", notes)}
{table_1d("sas/ktheta-in_per_rad", V, schedule.Ktheta_in_per_rad, "Attitude gain K_theta, in per rad")}
  <fcs_function name="sas/theta-cmd-deg">
   <description>Attitude command theta_cmd, deg: ap/theta-ref-deg less sas/theta-per-stick-deg for each unit of the front end's stick and elevator trim (fcs/elevator-cmd-norm + fcs/pitch-trim-cmd-norm, within -1 to 1; positive forward, nose down)</description>
   <function>
    <difference>
     <property>ap/theta-ref-deg</property>
     <product>
      <property>sas/theta-per-stick-deg</property>
      <min><value>1.0</value><max><value>-1.0</value>
       <sum><property>fcs/elevator-cmd-norm</property><property>fcs/pitch-trim-cmd-norm</property></sum>
      </max></min>
     </product>
    </difference>
   </function>
  </fcs_function>
  <fcs_function name="sas/theta-error-rad">
   <description>theta - theta_cmd, rad, gated by the engage switch</description>
   <function>
    <product>
     <property>sas/engage</property>
     <difference>
      <property>attitude/theta-rad</property>
      <product><property>sas/theta-cmd-deg</property><value>0.017453292519943295</value></product>
     </difference>
    </product>
   </function>
  </fcs_function>
 </channel>

 <channel name="Attitude command">
{table_1d("sas/ki-in_per_rad_sec", V, schedule.Ki_in_per_rad_sec, "Integral gain K_i, in per rad s")}
{_trim_map_table(schedule)}
  <fcs_function name="sas/integrator-hold">
   <description>1 while the SAS is off or the aircraft is on its gear: the integrator is held at 0, so that engaging it (or lifting off) starts from the trim map alone</description>
   <function><max><difference><value>1.0</value><property>sas/engage</property></difference><property>gear/wow</property></max></function>
  </fcs_function>
  <integrator name="sas/theta-error-integral-in">
   <input>sas/theta-error-rad</input>
   <c1>sas/ki-in_per_rad_sec</c1>
   <trigger>sas/integrator-hold</trigger>
   <clipto><min>{lo:g}</min><max>{hi:g}</max></clipto>
  </integrator>
  <fcs_function name="sas/stick-out">
   <description>Stick from the SAS and attitude command, in, positive forward</description>
   <function>
    <product>
     <property>sas/engage</property>
     <sum>
      <product><property>sas/kq-in_per_rad_sec</property><property>velocities/q-rad_sec</property></product>
      <product><property>sas/ktheta-in_per_rad</property><property>sas/theta-error-rad</property></product>
      <property>sas/theta-error-integral-in</property>
      <property>sas/trim-feedforward-in</property>
     </sum>
    </product>
   </function>
   <output>sas/stick-in</output>
  </fcs_function>
 </channel>
</system>
"""
    return text


def lateral_sas_system(V_kts: Sequence, nozzle_deg: Sequence, gain_tables: Sequence, *,
                       heading_hold_kts: tuple, nv_target: float, roll_poles: tuple, yaw_poles: tuple,
                       integrator_decade: float, bank_authority_deg: float, yaw_rate_authority_dps: float) -> str:
    """``systems/P1127-lateral-sas.xml``: the roll and yaw SAS with its gain tables.

    Parameters
    ----------
    V_kts, nozzle_deg : sequence of float
        The schedule's grid [kt], [deg].
    gain_tables : sequence of (str, values, str)
        Each gain's property, its rows (by airspeed) of values (by nozzle angle) and its
        description (the description gains ", against true airspeed (rows, kt) and nozzle
        angle (columns, deg)").
    heading_hold_kts : tuple of float
        The heading hold full below the first airspeed, off above the second [kt].
    nv_target : float
        The directional stiffness the lateral acceleration feedback makes up to [1/(ft s)].
    roll_poles, yaw_poles : tuple of float
        (omega [rad/s], zeta) of the roll attitude and heading loops.
    integrator_decade : float
        The factor the integrators' zeros lie below their loops.
    bank_authority_deg, yaw_rate_authority_dps : float
        Bank [deg] and yaw rate [deg/s] commanded by full stick and full pedal.

    Returns
    -------
    str
        The XML.
    """
    d2r = math.pi / 180.0
    tables = "".join(table_2d(prop, V_kts, nozzle_deg, values, f"{description}, against true airspeed (rows, kt) "
                              "and nozzle angle (columns, deg)", cell="10.5g")
                     for prop, values, description in gain_tables)
    text = f"""<?xml version="1.0"?>
<!-- Generated by python -m pyanalysis lateral-sas (pyanalysis.handling.lateral_sas): do not edit by hand. -->
<system name="P1127-lateral-sas">
 <documentation>
  Roll and yaw stability augmentation (pyanalysis.handling.lateral_sas). Outputs
  sas/aileron-norm and sas/rudder-norm add to the pilot's lateral stick and pedals
  (systems/P1127-lateral-fcs.xml), so they act through the ailerons, rudder and puffers.
  - Roll, an attitude command: stick = -(K_phi (phi - phi_cmd) + K_p p + K_iphi int(phi - phi_cmd)),
    phi_cmd = sas/bank-per-stick-deg per unit of the front end's lateral stick and roll trim.
  - Yaw: pedals = K_psi e_psi + K_r (r - r_cmd) + K_ipsi int(e_psi) + K_ay a_y: e_psi the
    heading error, the integral of psi_dot - r_cmd, r_cmd = sas/yaw-rate-per-pedal-dps per
    unit of the pedals and yaw trim (positive pedal nose left); the heading hold (K_psi,
    K_ipsi) is faded out from {heading_hold_kts[0]:g} to {heading_hold_kts[1]:g} kt and its integrals reset above;
    a_y the lateral specific force (the NAE's P.1127: lateral acceleration to the yaw
    reaction control), raising the directional stiffness N'_v to {nv_target:g} 1/(ft s).
  Gains placed per axis on the lateral linear models: roll at omega {roll_poles[0]:g} rad/s, zeta
  {roll_poles[1]:g}; heading at omega {yaw_poles[0]:g} rad/s, zeta {yaw_poles[1]:g}; integrators a factor
  {integrator_decade:g} below. sas/lateral-engage = 1 engages it; the pilot's stick and pedals then
  command bank and yaw rate, and no longer move the controls directly.
 </documentation>

 <property value="0">sas/lateral-engage</property>
 <property value="{bank_authority_deg:g}">sas/bank-per-stick-deg</property>
 <property value="{yaw_rate_authority_dps:g}">sas/yaw-rate-per-pedal-dps</property>

 <channel name="Lateral SAS gains">
{tables} </channel>

 <channel name="Lateral SAS">
  <fcs_function name="sas/phi-cmd-rad">
   <description>Bank commanded by the front end's lateral stick and roll trim (within -1 to 1), rad, positive right</description>
   <function>
    <product>
     <property>sas/bank-per-stick-deg</property><value>{d2r!r}</value>
     <min><value>1.0</value><max><value>-1.0</value>
      <sum><property>fcs/aileron-cmd-norm</property><property>fcs/roll-trim-cmd-norm</property></sum>
     </max></min>
    </product>
   </function>
  </fcs_function>
  <fcs_function name="sas/phi-error-rad">
   <description>phi - phi_cmd, rad, gated by the engage switch</description>
   <function>
    <product>
     <property>sas/lateral-engage</property>
     <difference><property>attitude/phi-rad</property><property>sas/phi-cmd-rad</property></difference>
    </product>
   </function>
  </fcs_function>
  <fcs_function name="sas/r-cmd-rad_sec">
   <description>Yaw rate commanded by the pedals and yaw trim (within -1 to 1), rad/s, positive nose right (positive pedal is nose left)</description>
   <function>
    <product>
     <value>-1.0</value><property>sas/yaw-rate-per-pedal-dps</property><value>{d2r!r}</value>
     <min><value>1.0</value><max><value>-1.0</value>
      <sum><property>fcs/rudder-cmd-norm</property><property>fcs/yaw-trim-cmd-norm</property></sum>
     </max></min>
    </product>
   </function>
  </fcs_function>
  <fcs_function name="sas/lateral-hold">
   <description>1 while the bank integrator is held at 0: the SAS off, or the aircraft on its gear</description>
   <function><or><lt><property>sas/lateral-engage</property><value>0.5</value></lt><gt><property>gear/wow</property><value>0.5</value></gt></or></function>
  </fcs_function>
  <fcs_function name="sas/heading-hold">
   <description>1 while the heading integrators are held at 0: the SAS off, the aircraft on its gear, or above {heading_hold_kts[1]:g} kt</description>
   <function>
    <or>
     <lt><property>sas/lateral-engage</property><value>0.5</value></lt>
     <gt><property>gear/wow</property><value>0.5</value></gt>
     <gt><property>velocities/vtrue-kts</property><value>{heading_hold_kts[1]:g}</value></gt>
    </or>
   </function>
  </fcs_function>
  <fcs_function name="sas/psi-error-rate-rad_sec">
   <description>d e_psi/dt = psi_dot - r_cmd, rad/s</description>
   <function><difference><property>velocities/psidot-rad_sec</property><property>sas/r-cmd-rad_sec</property></difference></function>
  </fcs_function>
  <integrator name="sas/psi-error-rad">
   <input>sas/psi-error-rate-rad_sec</input>
   <c1>1.0</c1>
   <trigger>sas/heading-hold</trigger>
   <clipto><min>-0.5</min><max>0.5</max></clipto>
  </integrator>
  <fcs_function name="sas/kiphi-phi-error">
   <description>K_iphi (phi - phi_cmd), stick per s</description>
   <function><product><property>sas/kiphi-norm_per_rad_sec</property><property>sas/phi-error-rad</property></product></function>
  </fcs_function>
  <integrator name="sas/phi-error-integral-norm">
   <input>sas/kiphi-phi-error</input>
   <c1>1.0</c1>
   <trigger>sas/lateral-hold</trigger>
   <clipto><min>-0.5</min><max>0.5</max></clipto>
  </integrator>
  <fcs_function name="sas/kipsi-psi-error">
   <description>K_ipsi e_psi, pedal per s</description>
   <function><product><property>sas/kipsi-norm_per_rad_sec</property><property>sas/psi-error-rad</property></product></function>
  </fcs_function>
  <integrator name="sas/psi-error-integral-norm">
   <input>sas/kipsi-psi-error</input>
   <c1>1.0</c1>
   <trigger>sas/heading-hold</trigger>
   <clipto><min>-0.5</min><max>0.5</max></clipto>
  </integrator>
  <fcs_function name="sas/lateral-specific-force-fps2">
   <description>a_y, the body-axis lateral specific force (what a lateral accelerometer at the CG reads), ft/s^2</description>
   <function><quotient><property>forces/fby-total-lbs</property><property>inertia/mass-slugs</property></quotient></function>
  </fcs_function>
  <fcs_function name="sas/aileron-out">
   <description>Lateral stick from the SAS, positive right roll</description>
   <function>
    <product>
     <value>-1.0</value>
     <property>sas/lateral-engage</property>
     <sum>
      <product><property>sas/kphi-norm_per_rad</property><property>sas/phi-error-rad</property></product>
      <product><property>sas/kp-norm_per_rad_sec</property><property>velocities/p-rad_sec</property></product>
      <property>sas/phi-error-integral-norm</property>
     </sum>
    </product>
   </function>
   <clipto><min>-1.0</min><max>1.0</max></clipto>
   <output>sas/aileron-norm</output>
  </fcs_function>
  <fcs_function name="sas/rudder-out">
   <description>Pedals from the SAS, positive nose left</description>
   <function>
    <product>
     <property>sas/lateral-engage</property>
     <sum>
      <product><property>sas/kpsi-norm_per_rad</property><property>sas/psi-error-rad</property></product>
      <product><property>sas/kr-norm_per_rad_sec</property><difference><property>velocities/r-rad_sec</property><property>sas/r-cmd-rad_sec</property></difference></product>
      <property>sas/psi-error-integral-norm</property>
      <product><property>sas/kay-norm_per_fps2</property><property>sas/lateral-specific-force-fps2</property></product>
     </sum>
    </product>
   </function>
   <clipto><min>-1.0</min><max>1.0</max></clipto>
   <output>sas/rudder-norm</output>
  </fcs_function>
 </channel>
</system>
"""
    return text
