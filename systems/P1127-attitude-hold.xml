<?xml version="1.0"?>
<system name="P1127-attitude-hold">
 <documentation>
  Pitch-attitude hold: the pilot of the thesis's accelerating transition, who
  holds the attitude at theta_0 = 6 deg (Sec. III) with the stick, so through
  the same tailplane and puffer gearing as the pilot. PI on the attitude
  error plus pitch-rate damping; its output ap/stick-hold-in adds to the
  pilot's stick. Gains (docs/data-provenance.md): closed-loop pole pair about
  1.5 rad/s, damping 0.8, from the hover to 200 kt; they hold the attitude
  within 1 deg (-0.82/+0.34) through the accelerating transition.
 </documentation>

 <property value="0">ap/attitude-hold-engage</property>
 <property value="6.0">ap/theta-ref-deg</property>
 <property value="1.2">ap/kp-in_per_deg</property>
 <property value="0.6">ap/kq-in_per_dps</property>
 <property value="1.0">ap/ki-in_per_deg_sec</property>

 <channel name="Attitude hold">
  <fcs_function name="ap/theta-error-deg">
   <description>Attitude error theta - theta_ref, deg, gated by the engage switch</description>
   <function>
    <product>
     <property>ap/attitude-hold-engage</property>
     <difference>
      <property>attitude/theta-deg</property>
      <property>ap/theta-ref-deg</property>
     </difference>
    </product>
   </function>
  </fcs_function>
  <integrator name="ap/theta-error-integral-in">
   <input>ap/theta-error-deg</input>
   <c1>ap/ki-in_per_deg_sec</c1>
  </integrator>
  <fcs_function name="ap/stick-hold-out">
   <description>Stick from the attitude hold, in, positive forward</description>
   <function>
    <product>
     <property>ap/attitude-hold-engage</property>
     <sum>
      <product><property>ap/kp-in_per_deg</property><property>ap/theta-error-deg</property></product>
      <product>
       <property>ap/kq-in_per_dps</property>
       <property>velocities/q-rad_sec</property>
       <value>57.29577951308232</value>
      </product>
      <property>ap/theta-error-integral-in</property>
     </sum>
    </product>
   </function>
   <output>ap/stick-hold-in</output>
  </fcs_function>
 </channel>
</system>
