<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="HexaAirshipPlant" instantiationToken="{3640f0fa-d22f-beef-1852-bfc27091613e}" description="Hexa-rotor airship plant (dos Santos &amp; Cunha Jr. 2019): rigid body with rotor dynamics, aerostatics and oblate-spheroid added mass" author="hexa-airship developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="hexa_airship 0.1.0" generationDateAndTime="2026-12-12T00:00:00Z" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="HexaAirshipPlant" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="HexaAirshipPlant" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000" offset="0"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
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
    <Float64Type name="rad/s2" unit="rad/s2"/>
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
  <DefaultExperiment startTime="0" stopTime="150" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="86" description="Simulation time, the independent variable" causality="independent" variability="continuous" declaredType="s"/>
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
    <Float64 name="omega_cmd[1]" valueReference="26" description="Rotor speed command wbar_i, clamped by the plant to [0, omega_max] (4); start: nominal hover, component 1" causality="input" variability="continuous" declaredType="rad/s" min="0" max="10000" start="703.7521604832515"/>
    <Float64 name="omega_cmd[2]" valueReference="27" description="Rotor speed command wbar_i, clamped by the plant to [0, omega_max] (4); start: nominal hover, component 2" causality="input" variability="continuous" declaredType="rad/s" min="0" max="10000" start="703.7521604832515"/>
    <Float64 name="omega_cmd[3]" valueReference="28" description="Rotor speed command wbar_i, clamped by the plant to [0, omega_max] (4); start: nominal hover, component 3" causality="input" variability="continuous" declaredType="rad/s" min="0" max="10000" start="703.7521604832515"/>
    <Float64 name="omega_cmd[4]" valueReference="29" description="Rotor speed command wbar_i, clamped by the plant to [0, omega_max] (4); start: nominal hover, component 4" causality="input" variability="continuous" declaredType="rad/s" min="0" max="10000" start="703.7521604832515"/>
    <Float64 name="omega_cmd[5]" valueReference="30" description="Rotor speed command wbar_i, clamped by the plant to [0, omega_max] (4); start: nominal hover, component 5" causality="input" variability="continuous" declaredType="rad/s" min="0" max="10000" start="703.7521604832515"/>
    <Float64 name="omega_cmd[6]" valueReference="31" description="Rotor speed command wbar_i, clamped by the plant to [0, omega_max] (4); start: nominal hover, component 6" causality="input" variability="continuous" declaredType="rad/s" min="0" max="10000" start="703.7521604832515"/>
    <Float64 name="F_dist[1]" valueReference="32" description="External disturbance force F_d in S_G (13), component 1" causality="input" variability="continuous" declaredType="N" min="-10000" max="10000" start="0"/>
    <Float64 name="F_dist[2]" valueReference="33" description="External disturbance force F_d in S_G (13), component 2" causality="input" variability="continuous" declaredType="N" min="-10000" max="10000" start="0"/>
    <Float64 name="F_dist[3]" valueReference="34" description="External disturbance force F_d in S_G (13), component 3" causality="input" variability="continuous" declaredType="N" min="-10000" max="10000" start="0"/>
    <Float64 name="T_dist[1]" valueReference="35" description="External disturbance torque T_d in S_B (17), component 1" causality="input" variability="continuous" declaredType="N.m" min="-10000" max="10000" start="0"/>
    <Float64 name="T_dist[2]" valueReference="36" description="External disturbance torque T_d in S_B (17), component 2" causality="input" variability="continuous" declaredType="N.m" min="-10000" max="10000" start="0"/>
    <Float64 name="T_dist[3]" valueReference="37" description="External disturbance torque T_d in S_B (17), component 3" causality="input" variability="continuous" declaredType="N.m" min="-10000" max="10000" start="0"/>
    <Float64 name="T_amb" valueReference="38" description="Ambient temperature T of the plant's air and helium (56); tunable, effective from the next step" causality="parameter" variability="tunable" declaredType="K (degC)" min="223.15" max="333.15" start="293.15"/>
    <Float64 name="p_amb" valueReference="39" description="Ambient pressure p of the plant's air and helium (56); tunable, effective from the next step" causality="parameter" variability="tunable" declaredType="Pa (atm)" min="50000" max="110000" start="101325"/>
    <Float64 name="k_f" valueReference="40" description="Thrust coefficient k_f, f_i = k_f w_i^2 (2)" causality="parameter" variability="fixed" declaredType="N.s2/rad2" min="0.0000001" max="0.001" start="0.000012838"/>
    <Float64 name="k_tau" valueReference="41" description="Reaction-torque coefficient k_tau, tau_i = k_tau w_i^2 (3)" causality="parameter" variability="fixed" declaredType="N.m.s2/rad2" min="0.000000001" max="0.0001" start="0.00000030811"/>
    <Float64 name="omega_max" valueReference="42" description="Largest rotor speed command wbar_max (4)" causality="parameter" variability="fixed" declaredType="rad/s" min="10" max="5000" start="906.66"/>
    <Float64 name="k_omega" valueReference="43" description="Rotor speed coefficient k_omega (4)" causality="parameter" variability="fixed" declaredType="1" min="0.5" max="2" start="1"/>
    <Float64 name="tau_omega" valueReference="44" description="Rotor time constant tau_omega (4)" causality="parameter" variability="fixed" declaredType="s" min="0.001" max="1" start="0.01"/>
    <Float64 name="l" valueReference="45" description="Arm length l (6)" causality="parameter" variability="fixed" declaredType="m" min="0.1" max="5" start="1"/>
    <Float64 name="V" valueReference="46" description="Balloon volume V, for lift and helium mass (7)" causality="parameter" variability="fixed" declaredType="m3" min="0.1" max="100" start="5.3"/>
    <Float64 name="d" valueReference="47" description="Distance of the centre of buoyancy above the centre of mass (9)" causality="parameter" variability="fixed" declaredType="m" min="0" max="5" start="0.85"/>
    <Float64 name="a" valueReference="48" description="Equatorial semi-axis a of the oblate spheroid (23)-(28)" causality="parameter" variability="fixed" declaredType="m" min="0.1" max="10" start="1.25"/>
    <Float64 name="b" valueReference="49" description="Polar semi-axis b of the oblate spheroid, b &lt; a (23)-(28)" causality="parameter" variability="fixed" declaredType="m" min="0.05" max="10" start="0.8"/>
    <Float64 name="J[1]" valueReference="50" description="Principal inertia J about B in S_B (Table 1), component 1" causality="parameter" variability="fixed" declaredType="kg.m2" min="0.01" max="1000" start="2.0633"/>
    <Float64 name="J[2]" valueReference="51" description="Principal inertia J about B in S_B (Table 1), component 2" causality="parameter" variability="fixed" declaredType="kg.m2" min="0.01" max="1000" start="2.0651"/>
    <Float64 name="J[3]" valueReference="52" description="Principal inertia J about B in S_B (Table 1), component 3" causality="parameter" variability="fixed" declaredType="kg.m2" min="0.01" max="1000" start="1.9556"/>
    <Float64 name="J_r" valueReference="53" description="Rotor moment of inertia J_r (17)" causality="parameter" variability="fixed" declaredType="kg.m2" min="0.000001" max="1" start="0.001"/>
    <Float64 name="m_t" valueReference="54" description="Total empty mass m_t (without helium)" causality="parameter" variability="fixed" declaredType="kg" min="0.1" max="1000" start="9.392"/>
    <Float64 name="g" valueReference="55" description="Gravitational acceleration g" causality="parameter" variability="fixed" declaredType="m/s2" min="1" max="25" start="9.81"/>
    <Float64 name="R_air" valueReference="56" description="Specific gas constant of air (56)" causality="parameter" variability="fixed" declaredType="J/(kg.K)" min="150" max="450" start="286.9"/>
    <Float64 name="R_helium" valueReference="57" description="Specific gas constant of the lifting gas, helium (56)" causality="parameter" variability="fixed" declaredType="J/(kg.K)" min="1000" max="4200" start="2077"/>
    <Float64 name="r_start[1]" valueReference="58" description="Initial position of B in S_G (the vehicle starts there at rest, level), component 1" causality="parameter" variability="fixed" declaredType="m" min="-10000" max="10000" start="0"/>
    <Float64 name="r_start[2]" valueReference="59" description="Initial position of B in S_G (the vehicle starts there at rest, level), component 2" causality="parameter" variability="fixed" declaredType="m" min="-10000" max="10000" start="0"/>
    <Float64 name="r_start[3]" valueReference="60" description="Initial position of B in S_G (the vehicle starts there at rest, level), component 3" causality="parameter" variability="fixed" declaredType="m" min="-10000" max="10000" start="0"/>
    <Float64 name="psi_start" valueReference="61" description="Initial heading psi" causality="parameter" variability="fixed" declaredType="rad (deg)" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    <Float64 name="h" valueReference="62" description="Largest RK4 step inside a communication step (equal substeps of at most h)" causality="parameter" variability="fixed" declaredType="s (ms)" min="0.00001" max="0.01" start="0.001"/>
    <Float64 name="q_state[1]" valueReference="63" description="Attitude quaternion (q_x, q_y, q_z, q_w) as integrated: the model-exchange state, not renormalised (its norm stays 1 under a correct integration), component 1" causality="local" variability="continuous" initial="calculated" declaredType="1" min="-1.1" max="1.1"/>
    <Float64 name="q_state[2]" valueReference="64" description="Attitude quaternion (q_x, q_y, q_z, q_w) as integrated: the model-exchange state, not renormalised (its norm stays 1 under a correct integration), component 2" causality="local" variability="continuous" initial="calculated" declaredType="1" min="-1.1" max="1.1"/>
    <Float64 name="q_state[3]" valueReference="65" description="Attitude quaternion (q_x, q_y, q_z, q_w) as integrated: the model-exchange state, not renormalised (its norm stays 1 under a correct integration), component 3" causality="local" variability="continuous" initial="calculated" declaredType="1" min="-1.1" max="1.1"/>
    <Float64 name="q_state[4]" valueReference="66" description="Attitude quaternion (q_x, q_y, q_z, q_w) as integrated: the model-exchange state, not renormalised (its norm stays 1 under a correct integration), component 4" causality="local" variability="continuous" initial="calculated" declaredType="1" min="-1.1" max="1.1"/>
    <Float64 name="der(r[1])" valueReference="67" description="Rate of the position r (13)" causality="local" variability="continuous" initial="calculated" declaredType="m/s" derivative="0"/>
    <Float64 name="der(r[2])" valueReference="68" description="Rate of the position r (13)" causality="local" variability="continuous" initial="calculated" declaredType="m/s" derivative="1"/>
    <Float64 name="der(r[3])" valueReference="69" description="Rate of the position r (13)" causality="local" variability="continuous" initial="calculated" declaredType="m/s" derivative="2"/>
    <Float64 name="der(v[1])" valueReference="70" description="Acceleration dv/dt in S_G (13), (20)-(21)" causality="local" variability="continuous" initial="calculated" declaredType="m/s2" derivative="3"/>
    <Float64 name="der(v[2])" valueReference="71" description="Acceleration dv/dt in S_G (13), (20)-(21)" causality="local" variability="continuous" initial="calculated" declaredType="m/s2" derivative="4"/>
    <Float64 name="der(v[3])" valueReference="72" description="Acceleration dv/dt in S_G (13), (20)-(21)" causality="local" variability="continuous" initial="calculated" declaredType="m/s2" derivative="5"/>
    <Float64 name="der(q_state[1])" valueReference="73" description="Quaternion rate 1/2 q (0, Omega) (10)" causality="local" variability="continuous" initial="calculated" declaredType="1/s" derivative="63"/>
    <Float64 name="der(q_state[2])" valueReference="74" description="Quaternion rate 1/2 q (0, Omega) (10)" causality="local" variability="continuous" initial="calculated" declaredType="1/s" derivative="64"/>
    <Float64 name="der(q_state[3])" valueReference="75" description="Quaternion rate 1/2 q (0, Omega) (10)" causality="local" variability="continuous" initial="calculated" declaredType="1/s" derivative="65"/>
    <Float64 name="der(q_state[4])" valueReference="76" description="Quaternion rate 1/2 q (0, Omega) (10)" causality="local" variability="continuous" initial="calculated" declaredType="1/s" derivative="66"/>
    <Float64 name="der(Omega[1])" valueReference="77" description="Angular acceleration dOmega/dt in S_B (17), (20)-(21)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="13"/>
    <Float64 name="der(Omega[2])" valueReference="78" description="Angular acceleration dOmega/dt in S_B (17), (20)-(21)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="14"/>
    <Float64 name="der(Omega[3])" valueReference="79" description="Angular acceleration dOmega/dt in S_B (17), (20)-(21)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="15"/>
    <Float64 name="der(omega[1])" valueReference="80" description="Rotor acceleration (4)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="16"/>
    <Float64 name="der(omega[2])" valueReference="81" description="Rotor acceleration (4)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="17"/>
    <Float64 name="der(omega[3])" valueReference="82" description="Rotor acceleration (4)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="18"/>
    <Float64 name="der(omega[4])" valueReference="83" description="Rotor acceleration (4)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="19"/>
    <Float64 name="der(omega[5])" valueReference="84" description="Rotor acceleration (4)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="20"/>
    <Float64 name="der(omega[6])" valueReference="85" description="Rotor acceleration (4)" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="21"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0" dependencies="0"/>
    <Output valueReference="1" dependencies="1"/>
    <Output valueReference="2" dependencies="2"/>
    <Output valueReference="3" dependencies="3"/>
    <Output valueReference="4" dependencies="4"/>
    <Output valueReference="5" dependencies="5"/>
    <Output valueReference="6" dependencies="63 64 65 66"/>
    <Output valueReference="7" dependencies="63 64 65 66"/>
    <Output valueReference="8" dependencies="63 64 65 66"/>
    <Output valueReference="9" dependencies="63 64 65 66"/>
    <Output valueReference="10" dependencies="63 64 65 66"/>
    <Output valueReference="11" dependencies="63 64 65 66"/>
    <Output valueReference="12" dependencies="63 64 65 66"/>
    <Output valueReference="13" dependencies="13"/>
    <Output valueReference="14" dependencies="14"/>
    <Output valueReference="15" dependencies="15"/>
    <Output valueReference="16" dependencies="16"/>
    <Output valueReference="17" dependencies="17"/>
    <Output valueReference="18" dependencies="18"/>
    <Output valueReference="19" dependencies="19"/>
    <Output valueReference="20" dependencies="20"/>
    <Output valueReference="21" dependencies="21"/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="23" dependencies=""/>
    <Output valueReference="24" dependencies=""/>
    <Output valueReference="25" dependencies=""/>
    <ContinuousStateDerivative valueReference="67" dependencies="3"/>
    <ContinuousStateDerivative valueReference="68" dependencies="4"/>
    <ContinuousStateDerivative valueReference="69" dependencies="5"/>
    <ContinuousStateDerivative valueReference="70" dependencies="3 4 5 13 14 15 16 17 18 19 20 21 32 33 34 35 36 63 64 65 66"/>
    <ContinuousStateDerivative valueReference="71" dependencies="3 4 5 13 14 15 16 17 18 19 20 21 32 33 34 35 36 63 64 65 66"/>
    <ContinuousStateDerivative valueReference="72" dependencies="3 4 5 13 14 15 16 17 18 19 20 21 32 33 34 35 36 63 64 65 66"/>
    <ContinuousStateDerivative valueReference="73" dependencies="13 14 15 64 65 66"/>
    <ContinuousStateDerivative valueReference="74" dependencies="13 14 15 63 65 66"/>
    <ContinuousStateDerivative valueReference="75" dependencies="13 14 15 63 64 66"/>
    <ContinuousStateDerivative valueReference="76" dependencies="13 14 15 63 64 65"/>
    <ContinuousStateDerivative valueReference="77" dependencies="3 4 5 13 14 15 16 17 18 19 20 21 32 33 34 35 63 64 65 66"/>
    <ContinuousStateDerivative valueReference="78" dependencies="3 4 5 13 14 15 16 17 18 19 20 21 32 33 34 36 63 64 65 66"/>
    <ContinuousStateDerivative valueReference="79" dependencies="13 14 16 17 18 19 20 21 26 27 28 29 30 31 37"/>
    <ContinuousStateDerivative valueReference="80" dependencies="16 26"/>
    <ContinuousStateDerivative valueReference="81" dependencies="17 27"/>
    <ContinuousStateDerivative valueReference="82" dependencies="18 28"/>
    <ContinuousStateDerivative valueReference="83" dependencies="19 29"/>
    <ContinuousStateDerivative valueReference="84" dependencies="20 30"/>
    <ContinuousStateDerivative valueReference="85" dependencies="21 31"/>
    <InitialUnknown valueReference="0" dependencies="58"/>
    <InitialUnknown valueReference="1" dependencies="59"/>
    <InitialUnknown valueReference="2" dependencies="60"/>
    <InitialUnknown valueReference="3" dependencies=""/>
    <InitialUnknown valueReference="4" dependencies=""/>
    <InitialUnknown valueReference="5" dependencies=""/>
    <InitialUnknown valueReference="6" dependencies=""/>
    <InitialUnknown valueReference="7" dependencies=""/>
    <InitialUnknown valueReference="8" dependencies="61"/>
    <InitialUnknown valueReference="9" dependencies=""/>
    <InitialUnknown valueReference="10" dependencies=""/>
    <InitialUnknown valueReference="11" dependencies="61"/>
    <InitialUnknown valueReference="12" dependencies="61"/>
    <InitialUnknown valueReference="13" dependencies=""/>
    <InitialUnknown valueReference="14" dependencies=""/>
    <InitialUnknown valueReference="15" dependencies=""/>
    <InitialUnknown valueReference="16" dependencies="38 39 40 46 54 55 56 57"/>
    <InitialUnknown valueReference="17" dependencies="38 39 40 46 54 55 56 57"/>
    <InitialUnknown valueReference="18" dependencies="38 39 40 46 54 55 56 57"/>
    <InitialUnknown valueReference="19" dependencies="38 39 40 46 54 55 56 57"/>
    <InitialUnknown valueReference="20" dependencies="38 39 40 46 54 55 56 57"/>
    <InitialUnknown valueReference="21" dependencies="38 39 40 46 54 55 56 57"/>
    <InitialUnknown valueReference="22" dependencies="38 39 46 55 56"/>
    <InitialUnknown valueReference="23" dependencies="38 39 56"/>
    <InitialUnknown valueReference="24" dependencies="38 39 57"/>
    <InitialUnknown valueReference="25" dependencies="38 39 40 46 54 55 56 57"/>
    <InitialUnknown valueReference="63" dependencies=""/>
    <InitialUnknown valueReference="64" dependencies=""/>
    <InitialUnknown valueReference="65" dependencies="61"/>
    <InitialUnknown valueReference="66" dependencies="61"/>
    <InitialUnknown valueReference="67"/>
    <InitialUnknown valueReference="68"/>
    <InitialUnknown valueReference="69"/>
    <InitialUnknown valueReference="70"/>
    <InitialUnknown valueReference="71"/>
    <InitialUnknown valueReference="72"/>
    <InitialUnknown valueReference="73"/>
    <InitialUnknown valueReference="74"/>
    <InitialUnknown valueReference="75"/>
    <InitialUnknown valueReference="76"/>
    <InitialUnknown valueReference="77"/>
    <InitialUnknown valueReference="78"/>
    <InitialUnknown valueReference="79"/>
    <InitialUnknown valueReference="80"/>
    <InitialUnknown valueReference="81"/>
    <InitialUnknown valueReference="82"/>
    <InitialUnknown valueReference="83"/>
    <InitialUnknown valueReference="84"/>
    <InitialUnknown valueReference="85"/>
  </ModelStructure>
</fmiModelDescription>
