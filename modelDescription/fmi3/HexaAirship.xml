<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="HexaAirship" instantiationToken="{ab2854ab-d83e-de67-7414-7ab4a479cf80}" description="Hexa-rotor airship with its flight controller and waypoint mission (dos Santos &amp; Cunha Jr. 2019), closed loop" author="hexa-airship developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="hexa_airship 0.1.0" generationDateAndTime="2026-12-12T00:00:00Z" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="HexaAirship" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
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
    <Float64Type name="kg/m3" unit="kg/m3"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="m3" unit="m3"/>
    <Float64Type name="rad (deg)" unit="rad" displayUnit="deg"/>
    <Float64Type name="rad/s" unit="rad/s"/>
    <Float64Type name="s" unit="s"/>
    <Float64Type name="s (ms)" unit="s" displayUnit="ms"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Calls that return a warning (e.g. a controller input that is not an attitude)"/>
    <Category name="logStatusDiscard" description="Steps that were discarded because the state diverged"/>
    <Category name="logStatusError" description="Calls that return an error: bad arguments, wrong state, rejected values"/>
    <Category name="logStatusFatal" description="Calls that return a fatal error"/>
    <Category name="logCalls" description="Every FMI call with its arguments; on only when named in SetDebugLogging"/>
    <Category name="logAll" description="All of the above, the call trace included"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="150" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="102" description="Simulation time, the independent variable" causality="independent" variability="continuous" declaredType="s"/>
    <Float64 name="r[1]" valueReference="0" description="Position of B in S_G (z up), component 1" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="r[2]" valueReference="1" description="Position of B in S_G (z up), component 2" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="r[3]" valueReference="2" description="Position of B in S_G (z up), component 3" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="v[1]" valueReference="3" description="Velocity of B in S_G, component 1" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="v[2]" valueReference="4" description="Velocity of B in S_G, component 2" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="v[3]" valueReference="5" description="Velocity of B in S_G, component 3" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="phi" valueReference="6" description="Roll angle phi, 1-2-3 Euler sequence" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)" min="-3.141592653589793" max="3.141592653589793"/>
    <Float64 name="theta" valueReference="7" description="Pitch angle theta, 1-2-3 Euler sequence" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)" min="-1.5707963267948966" max="1.5707963267948966"/>
    <Float64 name="psi" valueReference="8" description="Yaw angle psi, 1-2-3 Euler sequence" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)" min="-3.141592653589793" max="3.141592653589793"/>
    <Float64 name="q[1]" valueReference="9" description="Attitude as the body-to-ground unit quaternion (q_x, q_y, q_z, q_w); D^{B/G} = R(q)^T; renormalised to unit length, component 1" causality="output" variability="continuous" initial="calculated" declaredType="1" min="-1" max="1"/>
    <Float64 name="q[2]" valueReference="10" description="Attitude as the body-to-ground unit quaternion (q_x, q_y, q_z, q_w); D^{B/G} = R(q)^T; renormalised to unit length, component 2" causality="output" variability="continuous" initial="calculated" declaredType="1" min="-1" max="1"/>
    <Float64 name="q[3]" valueReference="11" description="Attitude as the body-to-ground unit quaternion (q_x, q_y, q_z, q_w); D^{B/G} = R(q)^T; renormalised to unit length, component 3" causality="output" variability="continuous" initial="calculated" declaredType="1" min="-1" max="1"/>
    <Float64 name="q[4]" valueReference="12" description="Attitude as the body-to-ground unit quaternion (q_x, q_y, q_z, q_w); D^{B/G} = R(q)^T; renormalised to unit length, component 4" causality="output" variability="continuous" initial="calculated" declaredType="1" min="-1" max="1"/>
    <Float64 name="Omega[1]" valueReference="13" description="Body rate Omega of S_B relative to S_G, in S_B, component 1" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="Omega[2]" valueReference="14" description="Body rate Omega of S_B relative to S_G, in S_B, component 2" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="Omega[3]" valueReference="15" description="Body rate Omega of S_B relative to S_G, in S_B, component 3" causality="output" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="omega[1]" valueReference="16" description="Rotor speed w_i (4), component 1" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" min="0"/>
    <Float64 name="omega[2]" valueReference="17" description="Rotor speed w_i (4), component 2" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" min="0"/>
    <Float64 name="omega[3]" valueReference="18" description="Rotor speed w_i (4), component 3" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" min="0"/>
    <Float64 name="omega[4]" valueReference="19" description="Rotor speed w_i (4), component 4" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" min="0"/>
    <Float64 name="omega[5]" valueReference="20" description="Rotor speed w_i (4), component 5" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" min="0"/>
    <Float64 name="omega[6]" valueReference="21" description="Rotor speed w_i (4), component 6" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" min="0"/>
    <Float64 name="F_b" valueReference="22" description="Aerostatic lift V g rho_air (7)" causality="output" variability="continuous" initial="calculated" declaredType="N" min="0"/>
    <Float64 name="rho_air" valueReference="23" description="Air density p/(R_air T) (56)" causality="output" variability="continuous" initial="calculated" declaredType="kg/m3" min="0"/>
    <Float64 name="rho_helium" valueReference="24" description="Helium density p/(R_helium T) (56)" causality="output" variability="continuous" initial="calculated" declaredType="kg/m3" min="0"/>
    <Float64 name="omega_hover" valueReference="25" description="Rotor speed that balances m g - F_b at the current ambient" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" min="0"/>
    <Float64 name="omega_cmd[1]" valueReference="26" description="Rotor speed command wbar_i (43)-(44), component 1" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" min="0"/>
    <Float64 name="omega_cmd[2]" valueReference="27" description="Rotor speed command wbar_i (43)-(44), component 2" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" min="0"/>
    <Float64 name="omega_cmd[3]" valueReference="28" description="Rotor speed command wbar_i (43)-(44), component 3" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" min="0"/>
    <Float64 name="omega_cmd[4]" valueReference="29" description="Rotor speed command wbar_i (43)-(44), component 4" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" min="0"/>
    <Float64 name="omega_cmd[5]" valueReference="30" description="Rotor speed command wbar_i (43)-(44), component 5" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" min="0"/>
    <Float64 name="omega_cmd[6]" valueReference="31" description="Rotor speed command wbar_i (43)-(44), component 6" causality="output" variability="continuous" initial="calculated" declaredType="rad/s" min="0"/>
    <Float64 name="F_cmd" valueReference="32" description="Force magnitude command |Fbar_G| (32)" causality="output" variability="continuous" initial="calculated" declaredType="N" min="0"/>
    <Float64 name="T_cmd[1]" valueReference="33" description="Torque command Tbar_c in S_B (37), component 1" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="T_cmd[2]" valueReference="34" description="Torque command Tbar_c in S_B (37), component 2" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="T_cmd[3]" valueReference="35" description="Torque command Tbar_c in S_B (37), component 3" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="F_cmd_G[1]" valueReference="36" description="Force command Fbar_G in S_G (32), component 1" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="F_cmd_G[2]" valueReference="37" description="Force command Fbar_G in S_G (32), component 2" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="F_cmd_G[3]" valueReference="38" description="Force command Fbar_G in S_G (32), component 3" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="phi_cmd" valueReference="39" description="Roll command phibar (40)-(41)" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)" min="-3.141592653589793" max="3.141592653589793"/>
    <Float64 name="theta_cmd" valueReference="40" description="Pitch command thetabar (40)-(41)" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)" min="-1.5707963267948966" max="1.5707963267948966"/>
    <Float64 name="r_ref[1]" valueReference="41" description="Position reference rbar in use, component 1" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="r_ref[2]" valueReference="42" description="Position reference rbar in use, component 2" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="r_ref[3]" valueReference="43" description="Position reference rbar in use, component 3" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="psi_ref" valueReference="44" description="Heading reference psibar in use" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)"/>
    <Float64 name="F_dist[1]" valueReference="45" description="External disturbance force F_d in S_G (13), component 1" causality="input" variability="continuous" declaredType="N" min="-10000" max="10000" start="0"/>
    <Float64 name="F_dist[2]" valueReference="46" description="External disturbance force F_d in S_G (13), component 2" causality="input" variability="continuous" declaredType="N" min="-10000" max="10000" start="0"/>
    <Float64 name="F_dist[3]" valueReference="47" description="External disturbance force F_d in S_G (13), component 3" causality="input" variability="continuous" declaredType="N" min="-10000" max="10000" start="0"/>
    <Float64 name="T_dist[1]" valueReference="48" description="External disturbance torque T_d in S_B (17), component 1" causality="input" variability="continuous" declaredType="N.m" min="-10000" max="10000" start="0"/>
    <Float64 name="T_dist[2]" valueReference="49" description="External disturbance torque T_d in S_B (17), component 2" causality="input" variability="continuous" declaredType="N.m" min="-10000" max="10000" start="0"/>
    <Float64 name="T_dist[3]" valueReference="50" description="External disturbance torque T_d in S_B (17), component 3" causality="input" variability="continuous" declaredType="N.m" min="-10000" max="10000" start="0"/>
    <Float64 name="T_amb" valueReference="51" description="Ambient temperature T of the plant's air and helium (56); tunable, effective from the next step" causality="parameter" variability="tunable" declaredType="K (degC)" min="223.15" max="333.15" start="293.15"/>
    <Float64 name="p_amb" valueReference="52" description="Ambient pressure p of the plant's air and helium (56); tunable, effective from the next step" causality="parameter" variability="tunable" declaredType="Pa (atm)" min="50000" max="110000" start="101325"/>
    <Float64 name="k_f" valueReference="53" description="Thrust coefficient k_f, f_i = k_f w_i^2 (2)" causality="parameter" variability="fixed" declaredType="N.s2/rad2" min="0.0000001" max="0.001" start="0.000012838"/>
    <Float64 name="k_tau" valueReference="54" description="Reaction-torque coefficient k_tau, tau_i = k_tau w_i^2 (3)" causality="parameter" variability="fixed" declaredType="N.m.s2/rad2" min="0.000000001" max="0.0001" start="0.00000030811"/>
    <Float64 name="omega_max" valueReference="55" description="Largest rotor speed command wbar_max (4)" causality="parameter" variability="fixed" declaredType="rad/s" min="10" max="5000" start="906.66"/>
    <Float64 name="k_omega" valueReference="56" description="Rotor speed coefficient k_omega (4)" causality="parameter" variability="fixed" declaredType="1" min="0.5" max="2" start="1"/>
    <Float64 name="tau_omega" valueReference="57" description="Rotor time constant tau_omega (4)" causality="parameter" variability="fixed" declaredType="s" min="0.001" max="1" start="0.01"/>
    <Float64 name="l" valueReference="58" description="Arm length l (6)" causality="parameter" variability="fixed" declaredType="m" min="0.1" max="5" start="1"/>
    <Float64 name="V" valueReference="59" description="Balloon volume V, for lift and helium mass (7)" causality="parameter" variability="fixed" declaredType="m3" min="0.1" max="100" start="5.3"/>
    <Float64 name="d" valueReference="60" description="Distance of the centre of buoyancy above the centre of mass (9)" causality="parameter" variability="fixed" declaredType="m" min="0" max="5" start="0.85"/>
    <Float64 name="a" valueReference="61" description="Equatorial semi-axis a of the oblate spheroid (23)-(28)" causality="parameter" variability="fixed" declaredType="m" min="0.1" max="10" start="1.25"/>
    <Float64 name="b" valueReference="62" description="Polar semi-axis b of the oblate spheroid, b &lt; a (23)-(28)" causality="parameter" variability="fixed" declaredType="m" min="0.05" max="10" start="0.8"/>
    <Float64 name="J[1]" valueReference="63" description="Principal inertia J about B in S_B (Table 1), component 1" causality="parameter" variability="fixed" declaredType="kg.m2" min="0.01" max="1000" start="2.0633"/>
    <Float64 name="J[2]" valueReference="64" description="Principal inertia J about B in S_B (Table 1), component 2" causality="parameter" variability="fixed" declaredType="kg.m2" min="0.01" max="1000" start="2.0651"/>
    <Float64 name="J[3]" valueReference="65" description="Principal inertia J about B in S_B (Table 1), component 3" causality="parameter" variability="fixed" declaredType="kg.m2" min="0.01" max="1000" start="1.9556"/>
    <Float64 name="J_r" valueReference="66" description="Rotor moment of inertia J_r (17)" causality="parameter" variability="fixed" declaredType="kg.m2" min="0.000001" max="1" start="0.001"/>
    <Float64 name="m_t" valueReference="67" description="Total empty mass m_t (without helium)" causality="parameter" variability="fixed" declaredType="kg" min="0.1" max="1000" start="9.392"/>
    <Float64 name="g" valueReference="68" description="Gravitational acceleration g" causality="parameter" variability="fixed" declaredType="m/s2" min="1" max="25" start="9.81"/>
    <Float64 name="R_air" valueReference="69" description="Specific gas constant of air (56)" causality="parameter" variability="fixed" declaredType="J/(kg.K)" min="150" max="450" start="286.9"/>
    <Float64 name="R_helium" valueReference="70" description="Specific gas constant of the lifting gas, helium (56)" causality="parameter" variability="fixed" declaredType="J/(kg.K)" min="1000" max="4200" start="2077"/>
    <Float64 name="K1[1]" valueReference="71" description="Position proportional gain K1 (diagonal) (33), component 1" causality="parameter" variability="fixed" declaredType="1/s2" min="0.001" max="100" start="0.5"/>
    <Float64 name="K1[2]" valueReference="72" description="Position proportional gain K1 (diagonal) (33), component 2" causality="parameter" variability="fixed" declaredType="1/s2" min="0.001" max="100" start="0.2"/>
    <Float64 name="K1[3]" valueReference="73" description="Position proportional gain K1 (diagonal) (33), component 3" causality="parameter" variability="fixed" declaredType="1/s2" min="0.001" max="100" start="0.7"/>
    <Float64 name="K2[1]" valueReference="74" description="Position derivative gain K2 (diagonal) (33), component 1" causality="parameter" variability="fixed" declaredType="1/s" min="0.001" max="100" start="2"/>
    <Float64 name="K2[2]" valueReference="75" description="Position derivative gain K2 (diagonal) (33), component 2" causality="parameter" variability="fixed" declaredType="1/s" min="0.001" max="100" start="1"/>
    <Float64 name="K2[3]" valueReference="76" description="Position derivative gain K2 (diagonal) (33), component 3" causality="parameter" variability="fixed" declaredType="1/s" min="0.001" max="100" start="3"/>
    <Float64 name="K3[1]" valueReference="77" description="Attitude proportional gain K3 (diagonal) (38), component 1" causality="parameter" variability="fixed" declaredType="1/s2" min="0.001" max="1000" start="20"/>
    <Float64 name="K3[2]" valueReference="78" description="Attitude proportional gain K3 (diagonal) (38), component 2" causality="parameter" variability="fixed" declaredType="1/s2" min="0.001" max="1000" start="50"/>
    <Float64 name="K3[3]" valueReference="79" description="Attitude proportional gain K3 (diagonal) (38), component 3" causality="parameter" variability="fixed" declaredType="1/s2" min="0.001" max="1000" start="1"/>
    <Float64 name="K4[1]" valueReference="80" description="Attitude derivative gain K4 (diagonal) (38), component 1" causality="parameter" variability="fixed" declaredType="1/s" min="0.001" max="1000" start="10"/>
    <Float64 name="K4[2]" valueReference="81" description="Attitude derivative gain K4 (diagonal) (38), component 2" causality="parameter" variability="fixed" declaredType="1/s" min="0.001" max="1000" start="20"/>
    <Float64 name="K4[3]" valueReference="82" description="Attitude derivative gain K4 (diagonal) (38), component 3" causality="parameter" variability="fixed" declaredType="1/s" min="0.001" max="1000" start="1"/>
    <Float64 name="T_max[1]" valueReference="83" description="Torque command bound T_max (37), component 1" causality="parameter" variability="fixed" declaredType="N.m" min="0.001" max="100" start="16.3"/>
    <Float64 name="T_max[2]" valueReference="84" description="Torque command bound T_max (37), component 2" causality="parameter" variability="fixed" declaredType="N.m" min="0.001" max="100" start="14.1"/>
    <Float64 name="T_max[3]" valueReference="85" description="Torque command bound T_max (37), component 3" causality="parameter" variability="fixed" declaredType="N.m" min="0.001" max="100" start="0.58"/>
    <Float64 name="F_min[1]" valueReference="86" description="Lower force command bound F_min in S_G (32), component 1" causality="parameter" variability="fixed" declaredType="N" min="-500" max="500" start="-5.8"/>
    <Float64 name="F_min[2]" valueReference="87" description="Lower force command bound F_min in S_G (32), component 2" causality="parameter" variability="fixed" declaredType="N" min="-500" max="500" start="-5.8"/>
    <Float64 name="F_min[3]" valueReference="88" description="Lower force command bound F_min in S_G (32), component 3" causality="parameter" variability="fixed" declaredType="N" min="-500" max="500" start="2.7"/>
    <Float64 name="F_max[1]" valueReference="89" description="Upper force command bound F_max in S_G (32), component 1" causality="parameter" variability="fixed" declaredType="N" min="-500" max="500" start="5.8"/>
    <Float64 name="F_max[2]" valueReference="90" description="Upper force command bound F_max in S_G (32), component 2" causality="parameter" variability="fixed" declaredType="N" min="-500" max="500" start="5.8"/>
    <Float64 name="F_max[3]" valueReference="91" description="Upper force command bound F_max in S_G (32), component 3" causality="parameter" variability="fixed" declaredType="N" min="-500" max="500" start="54.6"/>
    <Float64 name="T_nom" valueReference="92" description="Temperature the controller assumes (its design densities, Section 5)" causality="parameter" variability="fixed" declaredType="K (degC)" min="223.15" max="333.15" start="293.15"/>
    <Float64 name="p_nom" valueReference="93" description="Pressure the controller assumes (its design densities, Section 5)" causality="parameter" variability="fixed" declaredType="Pa (atm)" min="50000" max="110000" start="101325"/>
    <Float64 name="r_start[1]" valueReference="94" description="Initial position of B in S_G (the vehicle starts there at rest, level), component 1" causality="parameter" variability="fixed" declaredType="m" min="-10000" max="10000" start="0"/>
    <Float64 name="r_start[2]" valueReference="95" description="Initial position of B in S_G (the vehicle starts there at rest, level), component 2" causality="parameter" variability="fixed" declaredType="m" min="-10000" max="10000" start="0"/>
    <Float64 name="r_start[3]" valueReference="96" description="Initial position of B in S_G (the vehicle starts there at rest, level), component 3" causality="parameter" variability="fixed" declaredType="m" min="-10000" max="10000" start="0"/>
    <Float64 name="psi_start" valueReference="97" description="Initial heading psi" causality="parameter" variability="fixed" declaredType="rad (deg)" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    <String name="mission" valueReference="98" description="Mission legs as JSON: [{&quot;target_m&quot;:[x,y,z],&quot;speed_m_s&quot;:v,&quot;hold_s&quot;:t,&quot;heading_rad&quot;:psi}, ...]; empty: the nominal mission (0,0,0) -&gt; (0,0,5) -&gt; (5,0,5) -&gt; (5,5,5) -&gt; (0,5,5) -&gt; (0,0,5), 5 m legs at 0.5 m/s each followed by a 20 s hold, heading 0 (150 s)" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <Float64 name="h" valueReference="99" description="Largest RK4 step inside a communication step (equal substeps of at most h)" causality="parameter" variability="fixed" declaredType="s (ms)" min="0.00001" max="0.01" start="0.001"/>
    <Float64 name="Ts" valueReference="100" description="Controller sample period Ts, on its own grid whatever the communication step; the sampled loop is stable only below about 9 ms (docs/model.md section 7)" causality="parameter" variability="fixed" declaredType="s (ms)" min="0.00001" max="0.1" start="0.001"/>
    <Boolean name="thrust_saturated" valueReference="101" description="True once the vertical force command F_cmd_G[3] (32) has been at its bound F_max[3] at every communication point for at least 10 s (2.5 time constants of the vertical loop (33)): the altitude cannot be held; the step that sets it returns a Warning. Stays true until the FMU is reset" causality="output" variability="discrete" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0" dependencies=""/>
    <Output valueReference="1" dependencies=""/>
    <Output valueReference="2" dependencies=""/>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="4" dependencies=""/>
    <Output valueReference="5" dependencies=""/>
    <Output valueReference="6" dependencies=""/>
    <Output valueReference="7" dependencies=""/>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="10" dependencies=""/>
    <Output valueReference="11" dependencies=""/>
    <Output valueReference="12" dependencies=""/>
    <Output valueReference="13" dependencies=""/>
    <Output valueReference="14" dependencies=""/>
    <Output valueReference="15" dependencies=""/>
    <Output valueReference="16" dependencies=""/>
    <Output valueReference="17" dependencies=""/>
    <Output valueReference="18" dependencies=""/>
    <Output valueReference="19" dependencies=""/>
    <Output valueReference="20" dependencies=""/>
    <Output valueReference="21" dependencies=""/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="23" dependencies=""/>
    <Output valueReference="24" dependencies=""/>
    <Output valueReference="25" dependencies=""/>
    <Output valueReference="26" dependencies=""/>
    <Output valueReference="27" dependencies=""/>
    <Output valueReference="28" dependencies=""/>
    <Output valueReference="29" dependencies=""/>
    <Output valueReference="30" dependencies=""/>
    <Output valueReference="31" dependencies=""/>
    <Output valueReference="32" dependencies=""/>
    <Output valueReference="33" dependencies=""/>
    <Output valueReference="34" dependencies=""/>
    <Output valueReference="35" dependencies=""/>
    <Output valueReference="36" dependencies=""/>
    <Output valueReference="37" dependencies=""/>
    <Output valueReference="38" dependencies=""/>
    <Output valueReference="39" dependencies=""/>
    <Output valueReference="40" dependencies=""/>
    <Output valueReference="41" dependencies=""/>
    <Output valueReference="42" dependencies=""/>
    <Output valueReference="43" dependencies=""/>
    <Output valueReference="44" dependencies=""/>
    <Output valueReference="101" dependencies=""/>
    <InitialUnknown valueReference="0" dependencies="94"/>
    <InitialUnknown valueReference="1" dependencies="95"/>
    <InitialUnknown valueReference="2" dependencies="96"/>
    <InitialUnknown valueReference="3" dependencies=""/>
    <InitialUnknown valueReference="4" dependencies=""/>
    <InitialUnknown valueReference="5" dependencies=""/>
    <InitialUnknown valueReference="6" dependencies=""/>
    <InitialUnknown valueReference="7" dependencies=""/>
    <InitialUnknown valueReference="8" dependencies="97"/>
    <InitialUnknown valueReference="9" dependencies=""/>
    <InitialUnknown valueReference="10" dependencies=""/>
    <InitialUnknown valueReference="11" dependencies="97"/>
    <InitialUnknown valueReference="12" dependencies="97"/>
    <InitialUnknown valueReference="13" dependencies=""/>
    <InitialUnknown valueReference="14" dependencies=""/>
    <InitialUnknown valueReference="15" dependencies=""/>
    <InitialUnknown valueReference="16" dependencies="51 52 53 59 67 68 69 70"/>
    <InitialUnknown valueReference="17" dependencies="51 52 53 59 67 68 69 70"/>
    <InitialUnknown valueReference="18" dependencies="51 52 53 59 67 68 69 70"/>
    <InitialUnknown valueReference="19" dependencies="51 52 53 59 67 68 69 70"/>
    <InitialUnknown valueReference="20" dependencies="51 52 53 59 67 68 69 70"/>
    <InitialUnknown valueReference="21" dependencies="51 52 53 59 67 68 69 70"/>
    <InitialUnknown valueReference="22" dependencies="51 52 59 68 69"/>
    <InitialUnknown valueReference="23" dependencies="51 52 69"/>
    <InitialUnknown valueReference="24" dependencies="51 52 70"/>
    <InitialUnknown valueReference="25" dependencies="51 52 53 59 67 68 69 70"/>
    <InitialUnknown valueReference="26"/>
    <InitialUnknown valueReference="27"/>
    <InitialUnknown valueReference="28"/>
    <InitialUnknown valueReference="29"/>
    <InitialUnknown valueReference="30"/>
    <InitialUnknown valueReference="31"/>
    <InitialUnknown valueReference="32"/>
    <InitialUnknown valueReference="33"/>
    <InitialUnknown valueReference="34"/>
    <InitialUnknown valueReference="35"/>
    <InitialUnknown valueReference="36"/>
    <InitialUnknown valueReference="37"/>
    <InitialUnknown valueReference="38"/>
    <InitialUnknown valueReference="39"/>
    <InitialUnknown valueReference="40"/>
    <InitialUnknown valueReference="41"/>
    <InitialUnknown valueReference="42"/>
    <InitialUnknown valueReference="43"/>
    <InitialUnknown valueReference="44"/>
    <InitialUnknown valueReference="101" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
