<?xml version="1.0"?>
<!--
  The P.1127's aerodynamics (thesis Appendix A, Datcom; Appendix B's stall; the tail
  lift and downwash schedules), shared by every data set of the model: the
  independent one (P1127.xml) and the reconstructed one
  (../P1127-reconstructed/P1127-reconstructed.xml) load it by file. Every number has
  its source in docs/data-provenance.md.
-->
<aerodynamics>
 <documentation>
  Wing-body and tail aerodynamics of thesis Appendix A (USAF Datcom), with the
  stalled regime of Appendix B: outside the linear lift range
  (alpha_min &lt;= alpha &lt;= alpha_max) the airfoils give no lift and no
  moment, and the drag is parasite drag only. Wing-body lift and drag act at
  the AERORP (the wing-body aerodynamic centre h_nWB); the flap moment M_0 is
  a couple; the tail lift is an external force at the tail aerodynamic centre
  (see external_reactions), computed here.
  Flaps have two positions only, up and 50 deg (fcs/flap-pos-norm 0 or 1);
  values between are a linear blend, not data.
 </documentation>

 <!-- Planform and fuselage data the analysis derives from (thesis App. A);
      JSBSim's own metrics hold only the results (area, span, MAC). -->
 <property value="140.0">geometry/wing-root-chord-in</property>
 <property value="0.4">geometry/wing-taper-ratio</property>
 <property value="0.84">geometry/wing-tan-le-sweep</property>
 <property value="509.92">geometry/fuselage-length-in</property>
 <property value="67.0">geometry/htail-root-chord-in</property>
 <property value="21.0">geometry/htail-tip-chord-in</property>

 <property value="3.35">aero/a-wb-flaps0-per-rad</property>
 <property value="3.30">aero/a-wb-flaps50-per-rad</property>
 <property value="0.331">aero/cl0-flaps50</property>
 <property value="0.78">aero/clmax-flaps0</property>
 <property value="1.042">aero/clmax-flaps50</property>
 <property value="-0.1395">aero/alpha-min-flaps50-rad</property>
 <property value="0.2090">aero/alpha-max-flaps50-rad</property>
 <property value="0.060">aero/dcd-min-flaps50</property>
 <property value="-0.0753">aero/cm-ac-flaps50</property>
 <property value="3.26">aero/a-t-per-rad</property>
 <property value="10.0">aero/downwash-eps-max-deg</property>
 <property value="0.39">aero/downwash-deda-conventional</property>
 <property value="0">aero/downwash-schedule</property>
 <property value="0.0">aero/alphadot-ic-rad_sec</property>

 <function name="aero/alpha-wing-deg">
  <description>Wing angle of attack alpha_w = alpha + i_w, deg (Appendix A: tables are in wing alpha)</description>
  <sum>
   <property>aero/alpha-deg</property>
   <property>metrics/iw-deg</property>
  </sum>
 </function>

 <function name="aero/a-wb-per-rad">
  <description>Wing-body lift-curve slope a_WB, per rad: 3.35 flaps up, 3.30 flaps 50 (Appendix A)</description>
  <sum>
   <product>
    <difference><value>1.0</value><property>fcs/flap-pos-norm</property></difference>
    <property>aero/a-wb-flaps0-per-rad</property>
   </product>
   <product>
    <property>fcs/flap-pos-norm</property>
    <property>aero/a-wb-flaps50-per-rad</property>
   </product>
  </sum>
 </function>

 <function name="aero/cl0-wb">
  <description>C_L0 at zero aircraft alpha: a_WB i_w flaps up (Sec. III, C_LWB = a_WB(alpha_w + i_w)); 0.331 flaps 50 (Appendix B, CLWB statement)</description>
  <sum>
   <product>
    <difference><value>1.0</value><property>fcs/flap-pos-norm</property></difference>
    <property>aero/a-wb-flaps0-per-rad</property>
    <property>metrics/iw-rad</property>
   </product>
   <product>
    <property>fcs/flap-pos-norm</property>
    <property>aero/cl0-flaps50</property>
   </product>
  </sum>
 </function>

 <function name="aero/alpha-linear-max-rad">
  <description>Upper end of the linear lift range, rad: flaps up where C_L reaches C_Lmax = 0.78 (Appendix A); flaps 50 the Appendix B limit 0.2090</description>
  <sum>
   <product>
    <difference><value>1.0</value><property>fcs/flap-pos-norm</property></difference>
    <quotient>
     <difference>
      <property>aero/clmax-flaps0</property>
      <product><property>aero/a-wb-flaps0-per-rad</property><property>metrics/iw-rad</property></product>
     </difference>
     <property>aero/a-wb-flaps0-per-rad</property>
    </quotient>
   </product>
   <product>
    <property>fcs/flap-pos-norm</property>
    <property>aero/alpha-max-flaps50-rad</property>
   </product>
  </sum>
 </function>

 <function name="aero/alpha-linear-min-rad">
  <description>Lower end of the linear lift range, rad: flaps up where C_L reaches -C_Lmax (symmetric section, estimate); flaps 50 the Appendix B limit -0.1395</description>
  <sum>
   <product>
    <difference><value>1.0</value><property>fcs/flap-pos-norm</property></difference>
    <quotient>
     <difference>
      <product><value>-1.0</value><property>aero/clmax-flaps0</property></product>
      <product><property>aero/a-wb-flaps0-per-rad</property><property>metrics/iw-rad</property></product>
     </difference>
     <property>aero/a-wb-flaps0-per-rad</property>
    </quotient>
   </product>
   <product>
    <property>fcs/flap-pos-norm</property>
    <property>aero/alpha-min-flaps50-rad</property>
   </product>
  </sum>
 </function>

 <function name="aero/airfoils-flying">
  <description>1 where alpha is in the linear lift range, 0 where the airfoils are stalled (Appendix B: "the airfoils ... are assumed to be stalled until the airplane angle of attack is within the linear lift curve")</description>
  <and>
   <ge><property>aero/alpha-rad</property><property>aero/alpha-linear-min-rad</property></ge>
   <le><property>aero/alpha-rad</property><property>aero/alpha-linear-max-rad</property></le>
  </and>
 </function>

 <function name="aero/cl-wb">
  <description>Wing-body lift coefficient C_LWB = C_L0 + a_WB alpha in the linear range, 0 stalled (Sec. III; Appendix B)</description>
  <product>
   <property>aero/airfoils-flying</property>
   <sum>
    <property>aero/cl0-wb</property>
    <product><property>aero/a-wb-per-rad</property><property>aero/alpha-rad</property></product>
   </sum>
  </product>
 </function>

 <function name="aero/cd0-wb">
  <description>Zero-lift drag coefficient (C_D0)_WB, flaps up, against airspeed (Reynolds number): Table A-1, last column</description>
  <table>
   <independentVar lookup="row">velocities/vt-fps</independentVar>
   <tableData>
     10   0.01345
     20   0.01084
     30   0.01029
     40   0.00983
     50   0.00931
     60   0.00907
     70   0.00879
     80   0.00857
     90   0.00856
    100   0.00831
    125   0.00806
    150   0.00782
    200   0.00755
    300   0.00659
   </tableData>
  </table>
 </function>

 <function name="aero/cdi-wb-flaps0">
  <description>Induced drag coefficient of the wing, flaps up, against wing alpha (deg): Table A-2, column C_Di, mirrored for negative alpha_w (symmetric section)</description>
  <table>
   <independentVar lookup="row">aero/alpha-wing-deg</independentVar>
   <tableData>
    -15.4  0.1656
    -14    0.1367
    -12    0.0908
    -10    0.0640
     -8    0.0398
     -6    0.01395
     -4    0.00612
     -2    0.00156
      0    0.0
      2    0.00156
      4    0.00612
      6    0.01395
      8    0.0398
     10    0.0640
     12    0.0908
     14    0.1367
     15.4  0.1656
   </tableData>
  </table>
 </function>

 <function name="aero/cdi-wb-flaps50">
  <description>Induced drag coefficient of the wing, flaps 50, against wing alpha (deg): Table A-3, column C_Di, mirrored for negative alpha_w</description>
  <table>
   <independentVar lookup="row">aero/alpha-wing-deg</independentVar>
   <tableData>
    -18    0.196
    -16    0.152
    -14    0.1107
    -12    0.0793
    -10    0.0528
     -8    0.0342
     -6    0.0136
     -4    0.0064
     -2    0.0015
      0    0.0
      2    0.0015
      4    0.0064
      6    0.0136
      8    0.0342
     10    0.0528
     12    0.0793
     14    0.1107
     16    0.152
     18    0.196
   </tableData>
  </table>
 </function>

 <function name="aero/cd-wb">
  <description>Wing-body drag coefficient C_DWB = (C_D0)_WB(V) + flaps x Delta C_Dmin + C_Di(alpha_w) (Appendix A, Datcom 4.3.3.2-a; Tables A-1 to A-3); stalled: parasite drag only (Appendix B)</description>
  <sum>
   <property>aero/cd0-wb</property>
   <product><property>fcs/flap-pos-norm</property><property>aero/dcd-min-flaps50</property></product>
   <product>
    <property>aero/airfoils-flying</property>
    <sum>
     <product>
      <difference><value>1.0</value><property>fcs/flap-pos-norm</property></difference>
      <property>aero/cdi-wb-flaps0</property>
     </product>
     <product><property>fcs/flap-pos-norm</property><property>aero/cdi-wb-flaps50</property></product>
    </sum>
   </product>
  </sum>
 </function>

 <function name="aero/cm-ac">
  <description>C_Mac, the pitching moment of the 50 deg flaps about the wing-body aerodynamic centre: -0.0753, Table A-4's C_Mc/4 in the linear range (alpha_w 7 deg and above) and the Fortran's CMO; about the a.c. it does not vary with alpha, by the a.c.'s definition (docs/errata.md E8). 0 flaps up (symmetric section, Sec. III); 0 stalled.</description>
  <product>
   <property>aero/airfoils-flying</property>
   <property>fcs/flap-pos-norm</property>
   <property>aero/cm-ac-flaps50</property>
  </product>
 </function>

 <!-- Tail downwash schedules against nozzle angle (Sec. III; Figs. 6 and 7) -->
 <function name="aero/downwash-eps0-norm-accel">
  <description>eps_0/eps_max, accelerating transition (Appendix B, statements 20-23): delta_j/30 up to 30 deg; 1 to 0.5 from 30 to 60 deg; 0 above 60 deg</description>
  <table>
   <independentVar lookup="row">fcs/nozzle-pos-deg</independentVar>
   <tableData>
     0     0.0
    30     1.0
    60     0.5
    60.01  0.0
    98.5   0.0
   </tableData>
  </table>
 </function>
 <function name="aero/downwash-deda-shape-accel">
  <description>d eps/d alpha without its conventional part, accelerating transition (Appendix B): delta_j/30 up to 30 deg, 1 to 0.5 from 30 to 60 deg, 0 above 60 deg (the text, not the ALPHAT=0 statement: docs/errata.md)</description>
  <table>
   <independentVar lookup="row">fcs/nozzle-pos-deg</independentVar>
   <tableData>
     0     0.0
    30     1.0
    60     0.5
    60.01  0.0
    98.5   0.0
   </tableData>
  </table>
 </function>
 <function name="aero/downwash-eps0-norm-steady">
  <description>eps_0/eps_max, nonaccelerating transition (Appendix C, statements 20-23): delta_j/30 up to 30 deg (the text's "to zero", not the 0.1 floor of statement 20: docs/errata.md); 1 from 30 to 60 deg; (90 - delta_j)/30 from 60 to 90 deg</description>
  <table>
   <independentVar lookup="row">fcs/nozzle-pos-deg</independentVar>
   <tableData>
     0     0.0
    30     1.0
    60     1.0
    90     0.0
    98.5   0.0
   </tableData>
  </table>
 </function>
 <function name="aero/downwash-deda-shape-steady">
  <description>d eps/d alpha without its conventional part, nonaccelerating transition (Appendix C): delta_j/30 up to 30 deg; 1 from 30 to 60 deg; (90 - delta_j)/30 from 60 to 90 deg</description>
  <table>
   <independentVar lookup="row">fcs/nozzle-pos-deg</independentVar>
   <tableData>
     0     0.0
    30     1.0
    60     1.0
    90     0.0
    98.5   0.0
   </tableData>
  </table>
 </function>
 <function name="aero/downwash-conventional-weight">
  <description>Weight of the conventional d eps/d alpha, 1 - delta_j/30 below 30 deg, 0 above (both schedules: "0.39 + (0.61/0.523) DELJ", Appendices B and C)</description>
  <table>
   <independentVar lookup="row">fcs/nozzle-pos-deg</independentVar>
   <tableData>
     0     1.0
    30     0.0
    98.5   0.0
   </tableData>
  </table>
 </function>

 <function name="aero/downwash-eps0-rad">
  <description>Zero-lift tail downwash eps_0, rad, of the schedule selected by aero/downwash-schedule (0 accelerating, Appendix B; 1 nonaccelerating, Appendix C)</description>
  <product>
   <property>aero/downwash-eps-max-deg</property>
   <value>0.017453292519943295</value>
   <sum>
    <product>
     <difference><value>1.0</value><property>aero/downwash-schedule</property></difference>
     <property>aero/downwash-eps0-norm-accel</property>
    </product>
    <product>
     <property>aero/downwash-schedule</property>
     <property>aero/downwash-eps0-norm-steady</property>
    </product>
   </sum>
  </product>
 </function>

 <function name="aero/downwash-deda">
  <description>Downwash gradient d eps/d alpha of the selected schedule: shape + conventional value x its weight (0.39 at delta_j = 0)</description>
  <sum>
   <product>
    <difference><value>1.0</value><property>aero/downwash-schedule</property></difference>
    <property>aero/downwash-deda-shape-accel</property>
   </product>
   <product>
    <property>aero/downwash-schedule</property>
    <property>aero/downwash-deda-shape-steady</property>
   </product>
   <product>
    <property>aero/downwash-deda-conventional</property>
    <property>aero/downwash-conventional-weight</property>
   </product>
  </sum>
 </function>

 <function name="aero/tail-arm-ft">
  <description>Tail arm l_t = h_T - h, ft, from the actual CG to the tail aerodynamic centre</description>
  <quotient>
   <difference>
    <property>external_reactions/tail-lift-z/location-x-in</property>
    <property>inertia/cg-x-in</property>
   </difference>
   <value>12.0</value>
  </quotient>
 </function>

 <function name="aero/tail-alpha-rad">
  <description>Tail angle of attack alpha_t = (1 - d eps/d alpha) alpha + i_t - eps_0, rad (Sec. III, C_LT)</description>
  <sum>
   <product>
    <difference><value>1.0</value><property>aero/downwash-deda</property></difference>
    <property>aero/alpha-rad</property>
   </product>
   <property>fcs/tail-incidence-rad</property>
   <product><value>-1.0</value><property>aero/downwash-eps0-rad</property></product>
  </sum>
 </function>

 <function name="aero/tail-alphadot-rad_sec">
  <description>alphadot seen by the downwash-lag term, rad/s: JSBSim's aero/alphadot-rad_sec once the run has started; at sim time 0 (an initial condition, a linearization point) aero/alphadot-ic-rad_sec, 0 unless set, since JSBSim's alphadot there comes from the accelerations of whatever state was evaluated before</description>
  <ifthen>
   <gt><property>simulation/sim-time-sec</property><value>0.0</value></gt>
   <property>aero/alphadot-rad_sec</property>
   <property>aero/alphadot-ic-rad_sec</property>
  </ifthen>
 </function>

 <function name="aero/half-rho-v-slugs_ft2_sec">
  <description>rho V / 2, slug/(ft^2 s): the factor of the rate terms</description>
  <product>
   <value>0.5</value>
   <property>atmosphere/rho-slugs_ft3</property>
   <property>velocities/vt-fps</property>
  </product>
 </function>

 <function name="aero/tail-lift-lbf">
  <description>Tail lift L_T = a_T S_T [qbar alpha_t + (rho V/2) l_t (q + (1 - d eps/d alpha)(d eps/d alpha) alphadot)], lbf: the static lift (Sec. III), the pitch-rate term (Sec. IV, Z_q: delta alpha_t = l_t q / V) and the downwash-lag term (Sec. IV, Z_wdot); 0 when the airfoils are stalled (Appendix B)</description>
  <product>
   <property>aero/airfoils-flying</property>
   <property>aero/a-t-per-rad</property>
   <property>metrics/Sh-sqft</property>
   <sum>
    <product>
     <property>aero/qbar-psf</property>
     <property>aero/tail-alpha-rad</property>
    </product>
    <product>
     <property>aero/half-rho-v-slugs_ft2_sec</property>
     <property>aero/tail-arm-ft</property>
     <sum>
      <property>velocities/q-aero-rad_sec</property>
      <product>
       <difference><value>1.0</value><property>aero/downwash-deda</property></difference>
       <property>aero/downwash-deda</property>
       <property>aero/tail-alphadot-rad_sec</property>
      </product>
     </sum>
    </product>
   </sum>
  </product>
 </function>

 <axis name="DRAG">
  <function name="aero/force/D_wb">
   <description>Wing-body drag D_WB = qbar S_w C_DWB (Sec. III)</description>
   <product>
    <property>aero/qbar-psf</property>
    <property>metrics/Sw-sqft</property>
    <property>aero/cd-wb</property>
   </product>
  </function>
 </axis>

 <axis name="LIFT">
  <function name="aero/force/L_wb">
   <description>Wing-body lift L_WB = qbar S_w C_LWB (Sec. III)</description>
   <product>
    <property>aero/qbar-psf</property>
    <property>metrics/Sw-sqft</property>
    <property>aero/cl-wb</property>
   </product>
  </function>
 </axis>

 <axis name="PITCH">
  <function name="aero/moment/M_0">
   <description>Flap moment about the aerodynamic centre M_0 = qbar S_w c C_Mac (Sec. III)</description>
   <product>
    <property>aero/qbar-psf</property>
    <property>metrics/Sw-sqft</property>
    <property>metrics/cbarw-ft</property>
    <property>aero/cm-ac</property>
   </product>
  </function>
 </axis>
</aerodynamics>
