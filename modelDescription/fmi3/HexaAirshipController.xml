<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="HexaAirshipController" instantiationToken="{b940f9bf-ed24-f843-814b-2d5c65b11bca}" description="Flight controller of the hexa-rotor airship (dos Santos &amp; Cunha Jr. 2019): saturated position and attitude laws, allocation, waypoint mission" author="hexa-airship developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="hexa_airship 0.1.0" generationDateAndTime="2026-12-12T00:00:00Z" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="HexaAirshipController" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232" offset="0"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721" offset="0"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000" offset="0"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.s2/rad2">
      <BaseUnit kg="1" m="1" rad="-2"/>
    </Unit>
    <Unit name="N.m.s2/rad2">
      <BaseUnit kg="1" m="2" rad="-2"/>
    </Unit>
    <Unit name="J/(kg.K)">
      <BaseUnit m="2" s="-2" K="-1"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
      <DisplayUnit name="degC" factor="1" offset="-273.15"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="atm" factor="0.000009869232667160129" offset="0"/>
      <DisplayUnit name="kPa" factor="0.001" offset="0"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="1" unit="1"/>
    <Float64Type name="1/s" unit="1/s"/>
    <Float64Type name="1/s2" unit="1/s2"/>
    <Float64Type name="J/(kg.K)" unit="J/(kg.K)"/>
    <Float64Type name="K (degC)" unit="K" displayUnit="degC"/>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="N.m.s2/rad2" unit="N.m.s2/rad2"/>
    <Float64Type name="N.s2/rad2" unit="N.s2/rad2"/>
    <Float64Type name="Pa (atm)" unit="Pa" displayUnit="atm"/>
    <Float64Type name="kg" unit="kg"/>
    <Float64Type name="kg.m2" unit="kg.m2"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="m3" unit="m3"/>
    <Float64Type name="rad" unit="rad"/>
    <Float64Type name="rad (deg)" unit="rad" displayUnit="deg"/>
    <Float64Type name="rad/s" unit="rad/s"/>
    <Float64Type name="s" unit="s"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Calls that return a warning (e.g. a controller input that is not an attitude)"/>
    <Category name="logStatusDiscard" description="Steps that were discarded because the state diverged"/>
    <Category name="logStatusError" description="Calls that return an error: bad arguments, wrong state, rejected values"/>
    <Category name="logStatusFatal" description="Calls that return a fatal error"/>
    <Category name="logCalls" description="Every FMI call with its arguments; on only when named in SetDebugLogging"/>
    <Category name="logAll" description="All of the above, the call trace included"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="150" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="84" description="Simulation time, the independent variable" causality="independent" variability="continuous" declaredType="s"/>
    <Float64 name="omega_cmd[1]" valueReference="0" description="Rotor speed command wbar_i (43)-(44), component 1" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" min="0"/>
    <Float64 name="omega_cmd[2]" valueReference="1" description="Rotor speed command wbar_i (43)-(44), component 2" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" min="0"/>
    <Float64 name="omega_cmd[3]" valueReference="2" description="Rotor speed command wbar_i (43)-(44), component 3" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" min="0"/>
    <Float64 name="omega_cmd[4]" valueReference="3" description="Rotor speed command wbar_i (43)-(44), component 4" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" min="0"/>
    <Float64 name="omega_cmd[5]" valueReference="4" description="Rotor speed command wbar_i (43)-(44), component 5" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" min="0"/>
    <Float64 name="omega_cmd[6]" valueReference="5" description="Rotor speed command wbar_i (43)-(44), component 6" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" min="0"/>
    <Float64 name="F_cmd" valueReference="6" description="Force magnitude command |Fbar_G| (32)" causality="output" variability="continuous" initial="calculated" declaredType="N" min="0"/>
    <Float64 name="T_cmd[1]" valueReference="7" description="Torque command Tbar_c in S_B (37), component 1" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="T_cmd[2]" valueReference="8" description="Torque command Tbar_c in S_B (37), component 2" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="T_cmd[3]" valueReference="9" description="Torque command Tbar_c in S_B (37), component 3" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="F_cmd_G[1]" valueReference="10" description="Force command Fbar_G in S_G (32), component 1" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="F_cmd_G[2]" valueReference="11" description="Force command Fbar_G in S_G (32), component 2" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="F_cmd_G[3]" valueReference="12" description="Force command Fbar_G in S_G (32), component 3" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="phi_cmd" valueReference="13" description="Roll command phibar (40)-(41)" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)" min="-3.141592653589793" max="3.141592653589793"/>
    <Float64 name="theta_cmd" valueReference="14" description="Pitch command thetabar (40)-(41)" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)" min="-1.5707963267948966" max="1.5707963267948966"/>
    <Float64 name="r_ref[1]" valueReference="15" description="Position reference rbar in use, component 1" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="r_ref[2]" valueReference="16" description="Position reference rbar in use, component 2" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="r_ref[3]" valueReference="17" description="Position reference rbar in use, component 3" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="psi_ref" valueReference="18" description="Heading reference psibar in use" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)"/>
    <Float64 name="r[1]" valueReference="19" description="Measured position of B in S_G, component 1" causality="input" variability="continuous" declaredType="m" min="-1000000" max="1000000" start="0"/>
    <Float64 name="r[2]" valueReference="20" description="Measured position of B in S_G, component 2" causality="input" variability="continuous" declaredType="m" min="-1000000" max="1000000" start="0"/>
    <Float64 name="r[3]" valueReference="21" description="Measured position of B in S_G, component 3" causality="input" variability="continuous" declaredType="m" min="-1000000" max="1000000" start="0"/>
    <Float64 name="v[1]" valueReference="22" description="Measured velocity in S_G, component 1" causality="input" variability="continuous" declaredType="m/s" min="-10000" max="10000" start="0"/>
    <Float64 name="v[2]" valueReference="23" description="Measured velocity in S_G, component 2" causality="input" variability="continuous" declaredType="m/s" min="-10000" max="10000" start="0"/>
    <Float64 name="v[3]" valueReference="24" description="Measured velocity in S_G, component 3" causality="input" variability="continuous" declaredType="m/s" min="-10000" max="10000" start="0"/>
    <Float64 name="q[1]" valueReference="25" description="Measured attitude: body-to-ground quaternion (q_x, q_y, q_z, q_w), as the plant's output q; |q| ~ 0 is not an attitude (the last good command is kept, with a warning), component 1" causality="input" variability="continuous" declaredType="1" min="-2" max="2" start="0"/>
    <Float64 name="q[2]" valueReference="26" description="Measured attitude: body-to-ground quaternion (q_x, q_y, q_z, q_w), as the plant's output q; |q| ~ 0 is not an attitude (the last good command is kept, with a warning), component 2" causality="input" variability="continuous" declaredType="1" min="-2" max="2" start="0"/>
    <Float64 name="q[3]" valueReference="27" description="Measured attitude: body-to-ground quaternion (q_x, q_y, q_z, q_w), as the plant's output q; |q| ~ 0 is not an attitude (the last good command is kept, with a warning), component 3" causality="input" variability="continuous" declaredType="1" min="-2" max="2" start="0"/>
    <Float64 name="q[4]" valueReference="28" description="Measured attitude: body-to-ground quaternion (q_x, q_y, q_z, q_w), as the plant's output q; |q| ~ 0 is not an attitude (the last good command is kept, with a warning), component 4" causality="input" variability="continuous" declaredType="1" min="-2" max="2" start="1"/>
    <Float64 name="Omega[1]" valueReference="29" description="Measured body rate in S_B, component 1" causality="input" variability="continuous" declaredType="rad/s" min="-10000" max="10000" start="0"/>
    <Float64 name="Omega[2]" valueReference="30" description="Measured body rate in S_B, component 2" causality="input" variability="continuous" declaredType="rad/s" min="-10000" max="10000" start="0"/>
    <Float64 name="Omega[3]" valueReference="31" description="Measured body rate in S_B, component 3" causality="input" variability="continuous" declaredType="rad/s" min="-10000" max="10000" start="0"/>
    <Float64 name="r_ext[1]" valueReference="32" description="External position reference (used if use_external_reference), component 1" causality="input" variability="continuous" declaredType="m" min="-10000" max="10000" start="0"/>
    <Float64 name="r_ext[2]" valueReference="33" description="External position reference (used if use_external_reference), component 2" causality="input" variability="continuous" declaredType="m" min="-10000" max="10000" start="0"/>
    <Float64 name="r_ext[3]" valueReference="34" description="External position reference (used if use_external_reference), component 3" causality="input" variability="continuous" declaredType="m" min="-10000" max="10000" start="0"/>
    <Float64 name="psi_ext" valueReference="35" description="External heading reference (used if use_external_reference)" causality="input" variability="continuous" declaredType="rad" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    <Float64 name="K1[1]" valueReference="36" description="Position proportional gain K1 (diagonal) (33), component 1" causality="parameter" variability="fixed" declaredType="1/s2" min="0.001" max="100" start="0.5"/>
    <Float64 name="K1[2]" valueReference="37" description="Position proportional gain K1 (diagonal) (33), component 2" causality="parameter" variability="fixed" declaredType="1/s2" min="0.001" max="100" start="0.2"/>
    <Float64 name="K1[3]" valueReference="38" description="Position proportional gain K1 (diagonal) (33), component 3" causality="parameter" variability="fixed" declaredType="1/s2" min="0.001" max="100" start="0.7"/>
    <Float64 name="K2[1]" valueReference="39" description="Position derivative gain K2 (diagonal) (33), component 1" causality="parameter" variability="fixed" declaredType="1/s" min="0.001" max="100" start="2"/>
    <Float64 name="K2[2]" valueReference="40" description="Position derivative gain K2 (diagonal) (33), component 2" causality="parameter" variability="fixed" declaredType="1/s" min="0.001" max="100" start="1"/>
    <Float64 name="K2[3]" valueReference="41" description="Position derivative gain K2 (diagonal) (33), component 3" causality="parameter" variability="fixed" declaredType="1/s" min="0.001" max="100" start="3"/>
    <Float64 name="K3[1]" valueReference="42" description="Attitude proportional gain K3 (diagonal) (38), component 1" causality="parameter" variability="fixed" declaredType="1/s2" min="0.001" max="1000" start="20"/>
    <Float64 name="K3[2]" valueReference="43" description="Attitude proportional gain K3 (diagonal) (38), component 2" causality="parameter" variability="fixed" declaredType="1/s2" min="0.001" max="1000" start="50"/>
    <Float64 name="K3[3]" valueReference="44" description="Attitude proportional gain K3 (diagonal) (38), component 3" causality="parameter" variability="fixed" declaredType="1/s2" min="0.001" max="1000" start="1"/>
    <Float64 name="K4[1]" valueReference="45" description="Attitude derivative gain K4 (diagonal) (38), component 1" causality="parameter" variability="fixed" declaredType="1/s" min="0.001" max="1000" start="10"/>
    <Float64 name="K4[2]" valueReference="46" description="Attitude derivative gain K4 (diagonal) (38), component 2" causality="parameter" variability="fixed" declaredType="1/s" min="0.001" max="1000" start="20"/>
    <Float64 name="K4[3]" valueReference="47" description="Attitude derivative gain K4 (diagonal) (38), component 3" causality="parameter" variability="fixed" declaredType="1/s" min="0.001" max="1000" start="1"/>
    <Float64 name="T_max[1]" valueReference="48" description="Torque command bound T_max (37), component 1" causality="parameter" variability="fixed" declaredType="N.m" min="0.001" max="100" start="16.3"/>
    <Float64 name="T_max[2]" valueReference="49" description="Torque command bound T_max (37), component 2" causality="parameter" variability="fixed" declaredType="N.m" min="0.001" max="100" start="14.1"/>
    <Float64 name="T_max[3]" valueReference="50" description="Torque command bound T_max (37), component 3" causality="parameter" variability="fixed" declaredType="N.m" min="0.001" max="100" start="0.58"/>
    <Float64 name="F_min[1]" valueReference="51" description="Lower force command bound F_min in S_G (32), component 1" causality="parameter" variability="fixed" declaredType="N" min="-500" max="500" start="-5.8"/>
    <Float64 name="F_min[2]" valueReference="52" description="Lower force command bound F_min in S_G (32), component 2" causality="parameter" variability="fixed" declaredType="N" min="-500" max="500" start="-5.8"/>
    <Float64 name="F_min[3]" valueReference="53" description="Lower force command bound F_min in S_G (32), component 3" causality="parameter" variability="fixed" declaredType="N" min="-500" max="500" start="2.7"/>
    <Float64 name="F_max[1]" valueReference="54" description="Upper force command bound F_max in S_G (32), component 1" causality="parameter" variability="fixed" declaredType="N" min="-500" max="500" start="5.8"/>
    <Float64 name="F_max[2]" valueReference="55" description="Upper force command bound F_max in S_G (32), component 2" causality="parameter" variability="fixed" declaredType="N" min="-500" max="500" start="5.8"/>
    <Float64 name="F_max[3]" valueReference="56" description="Upper force command bound F_max in S_G (32), component 3" causality="parameter" variability="fixed" declaredType="N" min="-500" max="500" start="54.6"/>
    <Float64 name="T_nom" valueReference="57" description="Temperature the controller assumes (its design densities, Section 5)" causality="parameter" variability="fixed" declaredType="K (degC)" min="223.15" max="333.15" start="293.15"/>
    <Float64 name="p_nom" valueReference="58" description="Pressure the controller assumes (its design densities, Section 5)" causality="parameter" variability="fixed" declaredType="Pa (atm)" min="50000" max="110000" start="101325"/>
    <Float64 name="k_f" valueReference="59" description="Thrust coefficient k_f, f_i = k_f w_i^2 (2)" causality="parameter" variability="fixed" declaredType="N.s2/rad2" min="0.0000001" max="0.001" start="0.000012838"/>
    <Float64 name="k_tau" valueReference="60" description="Reaction-torque coefficient k_tau, tau_i = k_tau w_i^2 (3)" causality="parameter" variability="fixed" declaredType="N.m.s2/rad2" min="0.000000001" max="0.0001" start="0.00000030811"/>
    <Float64 name="omega_max" valueReference="61" description="Largest rotor speed command wbar_max (4)" causality="parameter" variability="fixed" declaredType="rad/s" min="10" max="5000" start="906.66"/>
    <Float64 name="k_omega" valueReference="62" description="Rotor speed coefficient k_omega (4)" causality="parameter" variability="fixed" declaredType="1" min="0.5" max="2" start="1"/>
    <Float64 name="tau_omega" valueReference="63" description="Rotor time constant tau_omega (4)" causality="parameter" variability="fixed" declaredType="s" min="0.001" max="1" start="0.01"/>
    <Float64 name="l" valueReference="64" description="Arm length l (6)" causality="parameter" variability="fixed" declaredType="m" min="0.1" max="5" start="1"/>
    <Float64 name="V" valueReference="65" description="Balloon volume V, for lift and helium mass (7)" causality="parameter" variability="fixed" declaredType="m3" min="0.1" max="100" start="5.3"/>
    <Float64 name="d" valueReference="66" description="Distance of the centre of buoyancy above the centre of mass (9)" causality="parameter" variability="fixed" declaredType="m" min="0" max="5" start="0.85"/>
    <Float64 name="a" valueReference="67" description="Equatorial semi-axis a of the oblate spheroid (23)-(28)" causality="parameter" variability="fixed" declaredType="m" min="0.1" max="10" start="1.25"/>
    <Float64 name="b" valueReference="68" description="Polar semi-axis b of the oblate spheroid, b &lt; a (23)-(28)" causality="parameter" variability="fixed" declaredType="m" min="0.05" max="10" start="0.8"/>
    <Float64 name="J[1]" valueReference="69" description="Principal inertia J about B in S_B (Table 1), component 1" causality="parameter" variability="fixed" declaredType="kg.m2" min="0.01" max="1000" start="2.0633"/>
    <Float64 name="J[2]" valueReference="70" description="Principal inertia J about B in S_B (Table 1), component 2" causality="parameter" variability="fixed" declaredType="kg.m2" min="0.01" max="1000" start="2.0651"/>
    <Float64 name="J[3]" valueReference="71" description="Principal inertia J about B in S_B (Table 1), component 3" causality="parameter" variability="fixed" declaredType="kg.m2" min="0.01" max="1000" start="1.9556"/>
    <Float64 name="J_r" valueReference="72" description="Rotor moment of inertia J_r (17)" causality="parameter" variability="fixed" declaredType="kg.m2" min="0.000001" max="1" start="0.001"/>
    <Float64 name="m_t" valueReference="73" description="Total empty mass m_t (without helium)" causality="parameter" variability="fixed" declaredType="kg" min="0.1" max="1000" start="9.392"/>
    <Float64 name="g" valueReference="74" description="Gravitational acceleration g" causality="parameter" variability="fixed" declaredType="m/s2" min="1" max="25" start="9.81"/>
    <Float64 name="R_air" valueReference="75" description="Specific gas constant of air (56)" causality="parameter" variability="fixed" declaredType="J/(kg.K)" min="150" max="450" start="286.9"/>
    <Float64 name="R_helium" valueReference="76" description="Specific gas constant of the lifting gas, helium (56)" causality="parameter" variability="fixed" declaredType="J/(kg.K)" min="1000" max="4200" start="2077"/>
    <Float64 name="r_start[1]" valueReference="77" description="Initial position of B in S_G (the vehicle starts there at rest, level), component 1" causality="parameter" variability="fixed" declaredType="m" min="-10000" max="10000" start="0"/>
    <Float64 name="r_start[2]" valueReference="78" description="Initial position of B in S_G (the vehicle starts there at rest, level), component 2" causality="parameter" variability="fixed" declaredType="m" min="-10000" max="10000" start="0"/>
    <Float64 name="r_start[3]" valueReference="79" description="Initial position of B in S_G (the vehicle starts there at rest, level), component 3" causality="parameter" variability="fixed" declaredType="m" min="-10000" max="10000" start="0"/>
    <Float64 name="psi_start" valueReference="80" description="Initial heading psi" causality="parameter" variability="fixed" declaredType="rad (deg)" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    <String name="mission" valueReference="81" description="Mission legs as JSON: [{&quot;target_m&quot;:[x,y,z],&quot;speed_m_s&quot;:v,&quot;hold_s&quot;:t,&quot;heading_rad&quot;:psi}, ...]; empty: the nominal mission (0,0,0) -&gt; (0,0,5) -&gt; (5,0,5) -&gt; (5,5,5) -&gt; (0,5,5) -&gt; (0,0,5), 5 m legs at 0.5 m/s each followed by a 20 s hold, heading 0 (150 s)" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <Boolean name="use_external_reference" valueReference="82" description="Follow r_ext, psi_ext instead of the mission" causality="parameter" variability="fixed" start="false"/>
    <Boolean name="thrust_saturated" valueReference="83" description="True once the vertical force command F_cmd_G[3] (32) has been at its bound F_max[3] at every communication point for at least 10 s (2.5 time constants of the vertical loop (33)): the altitude cannot be held; the step that sets it returns a Warning. Stays true until the FMU is reset" causality="output" variability="discrete" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 84"/>
    <Output valueReference="1" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 84"/>
    <Output valueReference="2" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 84"/>
    <Output valueReference="3" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 84"/>
    <Output valueReference="4" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 84"/>
    <Output valueReference="5" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 84"/>
    <Output valueReference="6" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 84"/>
    <Output valueReference="7" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 84"/>
    <Output valueReference="8" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 84"/>
    <Output valueReference="9" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 84"/>
    <Output valueReference="10" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 84"/>
    <Output valueReference="11" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 84"/>
    <Output valueReference="12" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 84"/>
    <Output valueReference="13" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 84"/>
    <Output valueReference="14" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 84"/>
    <Output valueReference="15" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 84"/>
    <Output valueReference="16" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 84"/>
    <Output valueReference="17" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 84"/>
    <Output valueReference="18" dependencies="19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 84"/>
    <Output valueReference="83" dependencies=""/>
    <InitialUnknown valueReference="0"/>
    <InitialUnknown valueReference="1"/>
    <InitialUnknown valueReference="2"/>
    <InitialUnknown valueReference="3"/>
    <InitialUnknown valueReference="4"/>
    <InitialUnknown valueReference="5"/>
    <InitialUnknown valueReference="6"/>
    <InitialUnknown valueReference="7"/>
    <InitialUnknown valueReference="8"/>
    <InitialUnknown valueReference="9"/>
    <InitialUnknown valueReference="10"/>
    <InitialUnknown valueReference="11"/>
    <InitialUnknown valueReference="12"/>
    <InitialUnknown valueReference="13"/>
    <InitialUnknown valueReference="14"/>
    <InitialUnknown valueReference="15"/>
    <InitialUnknown valueReference="16"/>
    <InitialUnknown valueReference="17"/>
    <InitialUnknown valueReference="18"/>
    <InitialUnknown valueReference="83" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
