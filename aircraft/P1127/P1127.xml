<?xml version="1.0"?>
<!--
  Hawker Siddeley P.1127 Kestrel (XV-6A): longitudinal model of AFIT thesis
  GAM/AE/68-11 (C. P. Winters, 1968), "The Approximate Longitudinal Stability
  Derivatives of a Vectored Thrust VTOL".

  Frames. Structural x is measured AFT of the wing apex (the thesis measures
  h, h_nWB, h_T, h_T1, h_T2, h_R1 from the apex), z UP from the fuselage datum
  line (FDL), in inches. External-force directions are body axes (x forward,
  z down).

  Release PRODUCTION: the model is complete and validated for what it claims,
  the longitudinal thesis study (docs/validation.md says how well); it is not
  a lateral-directional model (see the note in the fileheader).

  Every number below has its source in docs/data-provenance.md. Numbers that
  are estimates are marked "estimate" there, with their reasoning and what they
  cost (sensitivity). None was fitted to Hawker Siddeley's Table I.
-->
<fdm_config name="P1127" version="2.0" release="PRODUCTION"
 xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
 xsi:noNamespaceSchemaLocation="http://jsbsim.sourceforge.net/JSBSim.xsd">

 <fileheader>
  <author> P1127 reference-model team </author>
  <filecreationdate>2026-12-13</filecreationdate>
  <version> 0.1 </version>
  <description> Hawker Siddeley P.1127 Kestrel, hover to wing-borne flight (longitudinal) </description>
  <note>
   Longitudinal model only: no lateral-directional aerodynamics are modelled,
   so flight must stay symmetric (beta = 0, no roll or yaw input).
   Aerodynamics from the thesis's Appendix A (USAF Datcom); Pegasus thrust,
   intake momentum, jet-induced intake force, reaction controls and downwash
   schedules from Sections III-IV and Appendices B and C.
  </note>
  <reference refID="GAM/AE/68-11" author="C. P. Winters" title="The Approximate Longitudinal Stability Derivatives of a Vectored Thrust VTOL (AFIT thesis)" date="1968-03"/>
 </fileheader>

 <metrics>
  <documentation>
   Wing area, span and mean aerodynamic chord: thesis Appendix A
   (S_w = 186 ft^2, A = 2.797, c_r = 140 in, lambda = 0.4). The tail area
   follows from A_T = 3.26 and the tail chords 67 in and 21 in.
   The aerodynamic reference point is the wing-body aerodynamic centre,
   h_nWB = 68 in aft of the wing apex (Appendix A), raised z_WB above the FDL.
  </documentation>
  <wingarea unit="FT2"> 186.0 </wingarea>
  <wingspan unit="FT"> 22.81 </wingspan>
  <wing_incidence unit="DEG"> 1.75 </wing_incidence>
  <chord unit="IN"> 104.0 </chord>
  <htailarea unit="FT2"> 43.83 </htailarea>
  <htailarm unit="IN"> 267.15 </htailarm>
  <location name="AERORP" unit="IN">
   <x> 68.0 </x>
   <y> 0 </y>
   <z> 20.0 </z>
  </location>
  <location name="EYEPOINT" unit="IN">
   <x> -80.0 </x>
   <y> 0 </y>
   <z> 30.0 </z>
  </location>
  <location name="VRP" unit="IN">
   <x> 0 </x>
   <y> 0 </y>
   <z> 0 </z>
  </location>
 </metrics>

 <mass_balance>
  <documentation>
   Constant weight through the transition, as the thesis assumes
   ("The weight is assumed to be constant", Appendix B). Weight, inertia and
   CG are estimates (docs/data-provenance.md): W reconstructed from the
   thesis's reported accelerating transition (alpha -5 deg at 30 kt, maximum
   alpha 4.8 deg near 100 kt); I_yy from a radius of gyration of 0.36 L/2; CG at
   0.12 MAC, the middle of the thesis's 0.095-0.145 MAC range.
  </documentation>
  <ixx unit="SLUG*FT2"> 4120 </ixx>
  <iyy unit="SLUG*FT2"> 23640 </iyy>
  <izz unit="SLUG*FT2"> 27760 </izz>
  <ixy unit="SLUG*FT2"> 0 </ixy>
  <ixz unit="SLUG*FT2"> 0 </ixz>
  <iyz unit="SLUG*FT2"> 0 </iyz>
  <emptywt unit="LBS"> 13000 </emptywt>
  <location name="CG" unit="IN">
   <x> 61.75 </x>
   <y> 0 </y>
   <z> 0 </z>
  </location>
  <pointmass name="ballast">
   <description>Zero by default. Set inertia/pointmass-weight-lbs[0] and
    inertia/pointmass-location-X-inches[0] to move the CG or change the weight.</description>
   <weight unit="LBS"> 0.0 </weight>
   <location unit="IN"> <x> 61.75 </x> <y> 0 </y> <z> 0 </z> </location>
  </pointmass>
 </mass_balance>

 <ground_reactions>
  <documentation>
   Bicycle undercarriage with wing-tip outriggers, as on the Kestrel. Stations
   are estimates: enough for the aircraft to stand, roll and lift off.
  </documentation>
  <contact type="BOGEY" name="NOSE_LG">
   <location unit="IN"> <x> -20.0 </x> <y> 0 </y> <z> -66.0 </z> </location>
   <static_friction> 0.8 </static_friction>
   <dynamic_friction> 0.5 </dynamic_friction>
   <rolling_friction> 0.02 </rolling_friction>
   <spring_coeff unit="LBS/FT"> 30000 </spring_coeff>
   <damping_coeff unit="LBS/FT/SEC"> 6000 </damping_coeff>
   <max_steer unit="DEG"> 0 </max_steer>
   <brake_group> NONE </brake_group>
   <retractable>0</retractable>
  </contact>
  <contact type="BOGEY" name="MAIN_LG">
   <location unit="IN"> <x> 110.0 </x> <y> 0 </y> <z> -66.0 </z> </location>
   <static_friction> 0.8 </static_friction>
   <dynamic_friction> 0.5 </dynamic_friction>
   <rolling_friction> 0.02 </rolling_friction>
   <spring_coeff unit="LBS/FT"> 50000 </spring_coeff>
   <damping_coeff unit="LBS/FT/SEC"> 10000 </damping_coeff>
   <max_steer unit="DEG"> 0 </max_steer>
   <brake_group> NONE </brake_group>
   <retractable>0</retractable>
  </contact>
  <contact type="BOGEY" name="LEFT_OUTRIGGER">
   <location unit="IN"> <x> 120.0 </x> <y> -134.0 </y> <z> -62.0 </z> </location>
   <static_friction> 0.8 </static_friction>
   <dynamic_friction> 0.5 </dynamic_friction>
   <rolling_friction> 0.02 </rolling_friction>
   <spring_coeff unit="LBS/FT"> 5000 </spring_coeff>
   <damping_coeff unit="LBS/FT/SEC"> 1500 </damping_coeff>
   <max_steer unit="DEG"> 0 </max_steer>
   <brake_group> NONE </brake_group>
   <retractable>0</retractable>
  </contact>
  <contact type="BOGEY" name="RIGHT_OUTRIGGER">
   <location unit="IN"> <x> 120.0 </x> <y> 134.0 </y> <z> -62.0 </z> </location>
   <static_friction> 0.8 </static_friction>
   <dynamic_friction> 0.5 </dynamic_friction>
   <rolling_friction> 0.02 </rolling_friction>
   <spring_coeff unit="LBS/FT"> 5000 </spring_coeff>
   <damping_coeff unit="LBS/FT/SEC"> 1500 </damping_coeff>
   <max_steer unit="DEG"> 0 </max_steer>
   <brake_group> NONE </brake_group>
   <retractable>0</retractable>
  </contact>
 </ground_reactions>

 <external_reactions>
  <documentation>
   The vectored thrust, the intake momentum and jet-induced intake forces, the
   pitch puffers and the horizontal tail act at their own stations, so that
   JSBSim takes their moments about the actual CG. Each force has a fixed unit
   direction and a signed magnitude; a vectored force is split into its body
   x and z components, so that its direction is a unit vector
   (cos, sin of the nozzle angle) at every nozzle angle.
   Magnitudes are computed by engine/Pegasus.xml, systems/P1127-rcs.xml and
   the aerodynamics section below.
  </documentation>

  <!-- Pegasus cold (front, fan) nozzles: thesis T1 at h_T1 -->
  <force name="cold-nozzle-x" frame="BODY">
   <function>
    <description>T1 cos(delta_j + theta_0T), body x (thesis Sec. IV, X equation)</description>
    <product>
     <property>propulsion/pegasus/thrust-cold-lbf</property>
     <cos><property>propulsion/pegasus/thrust-angle-rad</property></cos>
    </product>
   </function>
   <location unit="IN"> <x> 33.12 </x> <y> 0 </y> <z> 0 </z> </location>
   <direction> <x> 1 </x> <y> 0 </y> <z> 0 </z> </direction>
  </force>
  <force name="cold-nozzle-z" frame="BODY">
   <function>
    <description>T1 sin(delta_j + theta_0T), acting up (thesis Sec. IV, Z equation)</description>
    <product>
     <property>propulsion/pegasus/thrust-cold-lbf</property>
     <sin><property>propulsion/pegasus/thrust-angle-rad</property></sin>
    </product>
   </function>
   <location unit="IN"> <x> 33.12 </x> <y> 0 </y> <z> 0 </z> </location>
   <direction> <x> 0 </x> <y> 0 </y> <z> -1 </z> </direction>
  </force>

  <!-- Pegasus hot (rear, turbine) nozzles: thesis T2 at h_T2 -->
  <force name="hot-nozzle-x" frame="BODY">
   <function>
    <description>T2 cos(delta_j + theta_0T), body x</description>
    <product>
     <property>propulsion/pegasus/thrust-hot-lbf</property>
     <cos><property>propulsion/pegasus/thrust-angle-rad</property></cos>
    </product>
   </function>
   <location unit="IN"> <x> 83.12 </x> <y> 0 </y> <z> 0 </z> </location>
   <direction> <x> 1 </x> <y> 0 </y> <z> 0 </z> </direction>
  </force>
  <force name="hot-nozzle-z" frame="BODY">
   <function>
    <description>T2 sin(delta_j + theta_0T), acting up</description>
    <product>
     <property>propulsion/pegasus/thrust-hot-lbf</property>
     <sin><property>propulsion/pegasus/thrust-angle-rad</property></sin>
    </product>
   </function>
   <location unit="IN"> <x> 83.12 </x> <y> 0 </y> <z> 0 </z> </location>
   <direction> <x> 0 </x> <y> 0 </y> <z> -1 </z> </direction>
  </force>

  <!-- Intake momentum drag (thesis F_u, F_w) at the intake, l_N ahead of the apex -->
  <force name="intake-momentum-x" frame="BODY">
   <function>
    <description>-m_a u: intake momentum drag along body x (thesis F_u, F_w resolved in body axes, Fig. 8)</description>
    <product>
     <value>-1.0</value>
     <property>propulsion/pegasus/airflow-slugs_sec</property>
     <property>velocities/u-aero-fps</property>
    </product>
   </function>
   <location unit="IN"> <x> -60.0 </x> <y> 0 </y> <z> 0 </z> </location>
   <direction> <x> 1 </x> <y> 0 </y> <z> 0 </z> </direction>
  </force>
  <force name="intake-momentum-z" frame="BODY">
   <function>
    <description>-m_a w: intake momentum drag along body z</description>
    <product>
     <value>-1.0</value>
     <property>propulsion/pegasus/airflow-slugs_sec</property>
     <property>velocities/w-aero-fps</property>
    </product>
   </function>
   <location unit="IN"> <x> -60.0 </x> <y> 0 </y> <z> 0 </z> </location>
   <direction> <x> 0 </x> <y> 0 </y> <z> 1 </z> </direction>
  </force>
  <!-- Jet-induced intake force F_I: acts down the local vertical (thesis resolves it with theta_0) -->
  <force name="intake-jet-induced" frame="LOCAL">
   <function>
    <description>F_I, jet-interference force at the intake, downward (thesis Sec. III, F_I)</description>
    <property>propulsion/pegasus/intake-force-lbf</property>
   </function>
   <location unit="IN"> <x> -60.0 </x> <y> 0 </y> <z> 0 </z> </location>
   <direction> <x> 0 </x> <y> 0 </y> <z> 1 </z> </direction>
  </force>

  <!-- Pitch reaction controls (puffers): both blow down, so both forces act up -->
  <force name="nose-puffer" frame="BODY">
   <function>
    <description>F_R2, nose puffer force, up (thesis Sec. IV M equation)</description>
    <property>rcs/nose-force-lbf</property>
   </function>
   <location unit="IN"> <x> -130.0 </x> <y> 0 </y> <z> 0 </z> </location>
   <direction> <x> 0 </x> <y> 0 </y> <z> -1 </z> </direction>
  </force>
  <force name="tail-puffer" frame="BODY">
   <function>
    <description>F_R1, tail puffer force, up</description>
    <property>rcs/tail-force-lbf</property>
   </function>
   <location unit="IN"> <x> 350.0 </x> <y> 0 </y> <z> 0 </z> </location>
   <direction> <x> 0 </x> <y> 0 </y> <z> -1 </z> </direction>
  </force>

  <!-- Horizontal tail lift L_T at the tail aerodynamic centre, resolved with alpha_t as the thesis does -->
  <force name="tail-lift-x" frame="BODY">
   <function>
    <description>L_T sin(alpha_t), body x (thesis Sec. IV, X equation)</description>
    <product>
     <property>aero/tail-lift-lbf</property>
     <sin><property>aero/tail-alpha-rad</property></sin>
    </product>
   </function>
   <location unit="IN"> <x> 328.9 </x> <y> 0 </y> <z> 12.0 </z> </location>
   <direction> <x> 1 </x> <y> 0 </y> <z> 0 </z> </direction>
  </force>
  <force name="tail-lift-z" frame="BODY">
   <function>
    <description>L_T cos(alpha_t), acting up (thesis Sec. IV, Z equation)</description>
    <product>
     <property>aero/tail-lift-lbf</property>
     <cos><property>aero/tail-alpha-rad</property></cos>
    </product>
   </function>
   <location unit="IN"> <x> 328.9 </x> <y> 0 </y> <z> 12.0 </z> </location>
   <direction> <x> 0 </x> <y> 0 </y> <z> -1 </z> </direction>
  </force>
 </external_reactions>

 <propulsion>
  <documentation>
   No JSBSim engine makes the P.1127's thrust: the Pegasus streams are the
   external forces above, computed by engine/Pegasus.xml. Engine 0 is a
   zero-power placeholder (engine/placeholder-engine.xml), there because JSBSim
   tools such as FGLinearization assume an engine 0 and crash without one.
  </documentation>
  <engine file="placeholder-engine">
   <thruster file="placeholder-thruster">
    <location unit="IN"> <x> 61.75 </x> <y> 0 </y> <z> 0 </z> </location>
    <orient unit="DEG"> <pitch> 0 </pitch> <roll> 0 </roll> <yaw> 0 </yaw> </orient>
   </thruster>
  </engine>
 </propulsion>

 <!-- Order matters: each system uses the outputs of those before it in the same frame. -->
 <system file="P1127-attitude-hold"/>
 <system file="P1127-fcs"/>
 <system file="P1127-rcs"/>
 <system file="../engine/Pegasus"/>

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

</fdm_config>
