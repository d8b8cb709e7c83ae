<?xml version="1.0"?>
<system name="P1127-rcs">
 <documentation>
  Pitch reaction controls (thesis Sec. III "F_R and M_R", Fig. 11, Appendices B
  and C). Nose and tail puffers fed by low-pressure compressor bleed.
  - Moment against stick at 95 % RPM and full bleed: Fig. 11 as linearised by
    section in the Fortran (16,200 ft lbf at -5 in, 0 at -1.4 in, -12,000 at
    1 in, -19,000 at 1.6 in, saturating beyond).
  - Available bleed w_b/w_bmax = [1 - 2.14 (1 - N/N_d)] (Ref 2:12), times a
    nozzle factor: full for delta_j >= 20 deg, linear to zero at 0 deg.
  - The moment scales with the bleed, relative to the bleed at the Fig. 11
    RPM (0.893 at 95 %; Sec. III, M_RNF = (C_b/0.893) M_R.95).
  - Puffer force = moment / arm from the actual CG: the nose puffer for a
    nose-up moment, the tail puffer for a nose-down one; both blow down, so
    both forces act up (thesis Sec. IV: Z contains -F_R1 - F_R2).
  - Bleed thrust cost: negligible per Hawker Siddeley (Ref 2:4), so off by
    default; rcs/bleed-thrust-cost-enable = 1 takes the puffer thrust from the
    cold stream (momentum balance with no losses).
 </documentation>

 <property value="0">rcs/bleed-thrust-cost-enable</property>
 <property value="2.14">rcs/bleed-rpm-coefficient</property>
 <property value="20.0">rcs/full-bleed-nozzle-deg</property>
 <property value="95.0">rcs/reference-rpm-pct</property>

 <channel name="Reaction controls">
  <fcs_function name="rcs/moment-ref-lbft">
   <description>Reaction-control moment at the Fig. 11 RPM and full bleed, ft lbf, nose up positive, against stick (Fig. 11)</description>
   <function>
    <table>
     <independentVar lookup="row">fcs/stick-pos-in</independentVar>
     <tableData>
      -5.0   16200.0
      -1.4       0.0
       1.0  -12000.0
       1.6  -19000.0
     </tableData>
    </table>
   </function>
  </fcs_function>

  <fcs_function name="rcs/bleed-rpm-fraction">
   <description>w_b/w_bmax = 1 - 2.14 (1 - N/N_d) (Sec. III, Ref 2:12), not below 0</description>
   <function>
    <max>
     <value>0.0</value>
     <difference>
      <value>1.0</value>
      <product>
       <property>rcs/bleed-rpm-coefficient</property>
       <difference>
        <value>1.0</value>
        <quotient><property>propulsion/pegasus/rpm-pct</property><value>100.0</value></quotient>
       </difference>
      </product>
     </difference>
    </max>
   </function>
  </fcs_function>

  <fcs_function name="rcs/bleed-nozzle-fraction">
   <description>Bleed available against nozzle angle: full at and above 20 deg, linear to 0 at 0 deg (Sec. III)</description>
   <function>
    <min>
     <value>1.0</value>
     <quotient><property>fcs/nozzle-pos-deg</property><property>rcs/full-bleed-nozzle-deg</property></quotient>
    </min>
   </function>
  </fcs_function>

  <fcs_function name="rcs/bleed-fraction">
   <description>Bleed available, w_b/w_bmax</description>
   <function>
    <product>
     <property>rcs/bleed-rpm-fraction</property>
     <property>rcs/bleed-nozzle-fraction</property>
    </product>
   </function>
  </fcs_function>

  <fcs_function name="rcs/moment-lbft">
   <description>Reaction-control moment M_R, ft lbf, nose up positive: Fig. 11 x bleed / bleed at the Fig. 11 RPM</description>
   <function>
    <quotient>
     <product>
      <property>rcs/moment-ref-lbft</property>
      <property>rcs/bleed-fraction</property>
     </product>
     <difference>
      <value>1.0</value>
      <product>
       <property>rcs/bleed-rpm-coefficient</property>
       <difference>
        <value>1.0</value>
        <quotient><property>rcs/reference-rpm-pct</property><value>100.0</value></quotient>
       </difference>
      </product>
     </difference>
    </quotient>
   </function>
  </fcs_function>

  <fcs_function name="rcs/nose-force-lbf">
   <description>F_R2 = max(M_R, 0) / (h + h_R2), lbf, up</description>
   <function>
    <quotient>
     <max><value>0.0</value><property>rcs/moment-lbft</property></max>
     <quotient>
      <difference>
       <property>inertia/cg-x-in</property>
       <property>external_reactions/nose-puffer/location-x-in</property>
      </difference>
      <value>12.0</value>
     </quotient>
    </quotient>
   </function>
  </fcs_function>

  <fcs_function name="rcs/tail-force-lbf">
   <description>F_R1 = max(-M_R, 0) / (h_R1 - h), lbf, up</description>
   <function>
    <quotient>
     <max><value>0.0</value><product><value>-1.0</value><property>rcs/moment-lbft</property></product></max>
     <quotient>
      <difference>
       <property>external_reactions/tail-puffer/location-x-in</property>
       <property>inertia/cg-x-in</property>
      </difference>
      <value>12.0</value>
     </quotient>
    </quotient>
   </function>
  </fcs_function>

  <fcs_function name="rcs/bleed-thrust-cost-lbf">
   <description>Cold-stream thrust given up to the puffers when the cost is switched on, lbf</description>
   <function>
    <product>
     <property>rcs/bleed-thrust-cost-enable</property>
     <sum>
      <property>rcs/nose-force-lbf</property>
      <property>rcs/tail-force-lbf</property>
     </sum>
    </product>
   </function>
  </fcs_function>
 </channel>
</system>
