<?xml version="1.0"?>
<runscript name="P1127 accelerating transition">
 <description>
  The accelerating transition of GAM/AE/68-11 (Sec. III, Appendix B): from the
  hover at 500 ft the engine runs at 95 % RPM, the attitude hold keeps 6 deg,
  the lateral hold keeps the wings level and the heading (so that a disturbance
  off the plane of symmetry is flown out; in symmetric flight it does nothing), and from the first time step the nozzles retract at 3.5 deg/s from the hover
  angle (thrust vertical: 90 deg - attitude - engine offset) to 0 deg.
  Run (JSBSim writes accel_transition.csv into the output path, which must exist
  and be absolute; without one, into the root folder):
    mkdir -p out; jsbsim --root "$(python -m pyanalysis root)" \
      --script scripts/accel_transition.xml --outputpath "$PWD/out"
  The run ends when the nozzles reach 0 deg (simulation/terminate); the end
  time 300 s only bounds it, so rates down to 84/300 = 0.28 deg/s complete.
  Pitch control: transition/pitch-control = 0 (default) flies it with the attitude
  hold (the thesis's pilot); 1 with the SAS and attitude command
  (systems/P1127-sas.xml), the pilot's stick then at 0 and the trim the SAS's.
  The transition/* properties below are its parameters (set them with
  --property=transition/nozzle-rate-dps=5); scripts/accel_transition.py sets them.
 </description>
 <use aircraft="P1127" initialize="hover500"/>
 <run start="0.0" end="300.0" dt="0.008333333333333333">
  <property value="3.5">transition/nozzle-rate-dps</property>
  <property value="95.0">transition/rpm-pct</property>
  <property value="6.0">transition/theta-ref-deg</property>
  <property value="-1.0">transition/nozzle-start-deg</property>
  <property value="0">transition/pitch-control</property>
  <property value="-1.4">transition/stick-start-in</property>
  <!-- The start event's controls for the default parameters, set before the initial condition
       is evaluated: the event fires in the first frame, after the accelerations of that frame
       are computed, so without these the first 1/120 s flies (and the t = 0 output row shows)
       stick 0, the RCS at -7000 ft lbf and, at 50 % RPM, no thrust. scripts/accel_transition.py
       sets them for its own parameters. -->
  <property value="1.0">fcs/flap-cmd-norm</property>
  <property value="0.9">fcs/throttle-cmd-norm</property>
  <property value="6.0">ap/theta-ref-deg</property>
  <property value="-1.4">fcs/stick-cmd-in</property>
  <property value="1">ap/attitude-hold-engage</property>
  <property value="1">ap/lateral-hold-engage</property>
  <event name="Start of the transition">
   <description>Flaps 50, the transition RPM, attitude hold (or SAS) on; nozzles at the start
    angle (the hover angle unless transition/nozzle-start-deg is set to 0 or more).</description>
   <condition>simulation/sim-time-sec ge 0.0</condition>
   <set name="fcs/flap-cmd-norm" value="1.0"/>
   <set name="aero/downwash-schedule" value="0"/>
   <set name="fcs/stick-cmd-in">
    <function><product><property>transition/stick-start-in</property><difference><value>1.0</value><property>transition/pitch-control</property></difference></product></function>
   </set>
   <set name="fcs/throttle-cmd-norm"><function><quotient><difference><property>transition/rpm-pct</property><value>50.0</value></difference><value>50.0</value></quotient></function></set>
   <set name="ap/theta-ref-deg"><function><property>transition/theta-ref-deg</property></function></set>
   <set name="fcs/nozzle-cmd-deg">
    <function>
     <ifthen>
      <ge><property>transition/nozzle-start-deg</property><value>0.0</value></ge>
      <property>transition/nozzle-start-deg</property>
      <difference>
       <value>90.0</value>
       <sum><property>transition/theta-ref-deg</property><property>propulsion/pegasus/engine-offset-deg</property></sum>
      </difference>
     </ifthen>
    </function>
   </set>
   <set name="ap/attitude-hold-engage">
    <function><difference><value>1.0</value><property>transition/pitch-control</property></difference></function>
   </set>
   <set name="sas/engage"><function><property>transition/pitch-control</property></function></set>
   <set name="ap/lateral-hold-engage" value="1"/>
  </event>
  <event name="Nozzle retraction">
   <condition>simulation/sim-time-sec gt 0.0</condition>
   <set name="fcs/nozzle-rate-dps"><function><property>transition/nozzle-rate-dps</property></function></set>
   <set name="fcs/nozzle-cmd-deg" value="0.0"/>
  </event>
  <event name="End of the transition">
   <condition>fcs/nozzle-pos-deg le 0.0</condition>
   <notify>
    <property caption="V_kts">velocities/vtrue-kts</property>
    <property caption="alpha_deg">aero/alpha-deg</property>
    <property caption="theta_deg">attitude/theta-deg</property>
    <property caption="h_ft">position/h-sl-ft</property>
   </notify>
   <set name="simulation/terminate" value="1"/>
  </event>
 </run>
 <output name="accel_transition.csv" type="CSV" rate="10">
  <property caption="V_kts">velocities/vtrue-kts</property>
  <property caption="alpha_deg">aero/alpha-deg</property>
  <property caption="gamma_deg">flight-path/gamma-deg</property>
  <property caption="theta_deg">attitude/theta-deg</property>
  <property caption="nozzle_deg">fcs/nozzle-pos-deg</property>
  <property caption="rpm_pct">propulsion/pegasus/rpm-pct</property>
  <property caption="stick_in">fcs/stick-pos-in</property>
  <property caption="tail_incidence_deg">fcs/tail-incidence-deg</property>
  <property caption="rcs_moment_lbft">rcs/moment-lbft</property>
  <property caption="thrust_cold_lbf">propulsion/pegasus/thrust-cold-lbf</property>
  <property caption="thrust_hot_lbf">propulsion/pegasus/thrust-hot-lbf</property>
  <property caption="h_ft">position/h-sl-ft</property>
 </output>
</runscript>
