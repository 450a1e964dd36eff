<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HexaAirshipPlant" guid="{205d5ca7-6e9f-825c-fbb5-0bc64e9e2e51}" description="Hexa-rotor airship plant (dos Santos &amp; Cunha Jr. 2019): rigid body with rotor dynamics, aerostatics and oblate-spheroid added mass" author="hexa-airship developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="hexa_airship 0.1.0" generationDateAndTime="2026-12-12T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="HexaAirshipPlant" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="HexaAirshipPlant" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="r[1]" valueReference="0" description="Position of B in S_G (z up), component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r[2]" valueReference="1" description="Position of B in S_G (z up), component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r[3]" valueReference="2" description="Position of B in S_G (z up), component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v[1]" valueReference="3" description="Velocity of B in S_G, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v[2]" valueReference="4" description="Velocity of B in S_G, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v[3]" valueReference="5" description="Velocity of B in S_G, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="6" description="Roll angle phi, 1-2-3 Euler sequence" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="theta" valueReference="7" description="Pitch angle theta, 1-2-3 Euler sequence" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="psi" valueReference="8" description="Yaw angle psi, 1-2-3 Euler sequence" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="q[1]" valueReference="9" description="Attitude as the body-to-ground unit quaternion (q_x, q_y, q_z, q_w); D^{B/G} = R(q)^T; renormalised to unit length, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="10" description="Attitude as the body-to-ground unit quaternion (q_x, q_y, q_z, q_w); D^{B/G} = R(q)^T; renormalised to unit length, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="11" description="Attitude as the body-to-ground unit quaternion (q_x, q_y, q_z, q_w); D^{B/G} = R(q)^T; renormalised to unit length, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="12" description="Attitude as the body-to-ground unit quaternion (q_x, q_y, q_z, q_w); D^{B/G} = R(q)^T; renormalised to unit length, component 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="Omega[1]" valueReference="13" description="Body rate Omega of S_B relative to S_G, in S_B, component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="Omega[2]" valueReference="14" description="Body rate Omega of S_B relative to S_G, in S_B, component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="Omega[3]" valueReference="15" description="Body rate Omega of S_B relative to S_G, in S_B, component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega[1]" valueReference="16" description="Rotor speed w_i (4), component 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="omega[2]" valueReference="17" description="Rotor speed w_i (4), component 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="omega[3]" valueReference="18" description="Rotor speed w_i (4), component 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="omega[4]" valueReference="19" description="Rotor speed w_i (4), component 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="omega[5]" valueReference="20" description="Rotor speed w_i (4), component 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="omega[6]" valueReference="21" description="Rotor speed w_i (4), component 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="F_b" valueReference="22" description="Aerostatic lift V g rho_air (7)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rho_air" valueReference="23" description="Air density p/(R_air T) (56)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/m3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rho_helium" valueReference="24" description="Helium density p/(R_helium T) (56)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/m3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_hover" valueReference="25" description="Rotor speed that balances m g - F_b at the current ambient" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_cmd[1]" valueReference="26" description="Rotor speed command wbar_i, clamped by the plant to [0, omega_max] (4); start: nominal hover, component 1" causality="input" variability="continuous">
      <Real unit="rad/s" start="703.7521604832515" min="0" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="omega_cmd[2]" valueReference="27" description="Rotor speed command wbar_i, clamped by the plant to [0, omega_max] (4); start: nominal hover, component 2" causality="input" variability="continuous">
      <Real unit="rad/s" start="703.7521604832515" min="0" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="omega_cmd[3]" valueReference="28" description="Rotor speed command wbar_i, clamped by the plant to [0, omega_max] (4); start: nominal hover, component 3" causality="input" variability="continuous">
      <Real unit="rad/s" start="703.7521604832515" min="0" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="omega_cmd[4]" valueReference="29" description="Rotor speed command wbar_i, clamped by the plant to [0, omega_max] (4); start: nominal hover, component 4" causality="input" variability="continuous">
      <Real unit="rad/s" start="703.7521604832515" min="0" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="omega_cmd[5]" valueReference="30" description="Rotor speed command wbar_i, clamped by the plant to [0, omega_max] (4); start: nominal hover, component 5" causality="input" variability="continuous">
      <Real unit="rad/s" start="703.7521604832515" min="0" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="omega_cmd[6]" valueReference="31" description="Rotor speed command wbar_i, clamped by the plant to [0, omega_max] (4); start: nominal hover, component 6" causality="input" variability="continuous">
      <Real unit="rad/s" start="703.7521604832515" min="0" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="F_dist[1]" valueReference="32" description="External disturbance force F_d in S_G (13), component 1" causality="input" variability="continuous">
      <Real unit="N" start="0" min="-10000" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="F_dist[2]" valueReference="33" description="External disturbance force F_d in S_G (13), component 2" causality="input" variability="continuous">
      <Real unit="N" start="0" min="-10000" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="F_dist[3]" valueReference="34" description="External disturbance force F_d in S_G (13), component 3" causality="input" variability="continuous">
      <Real unit="N" start="0" min="-10000" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="T_dist[1]" valueReference="35" description="External disturbance torque T_d in S_B (17), component 1" causality="input" variability="continuous">
      <Real unit="N.m" start="0" min="-10000" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="T_dist[2]" valueReference="36" description="External disturbance torque T_d in S_B (17), component 2" causality="input" variability="continuous">
      <Real unit="N.m" start="0" min="-10000" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="T_dist[3]" valueReference="37" description="External disturbance torque T_d in S_B (17), component 3" causality="input" variability="continuous">
      <Real unit="N.m" start="0" min="-10000" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="T_amb" valueReference="38" description="Ambient temperature T of the plant's air and helium (56); tunable, effective from the next step" causality="parameter" variability="tunable">
      <Real unit="K" displayUnit="degC" start="293.15" min="223.15" max="333.15"/>
    </ScalarVariable>
    <ScalarVariable name="p_amb" valueReference="39" description="Ambient pressure p of the plant's air and helium (56); tunable, effective from the next step" causality="parameter" variability="tunable">
      <Real unit="Pa" displayUnit="atm" start="101325" min="50000" max="110000"/>
    </ScalarVariable>
    <ScalarVariable name="k_f" valueReference="40" description="Thrust coefficient k_f, f_i = k_f w_i^2 (2)" causality="parameter" variability="fixed">
      <Real unit="N.s2/rad2" start="0.000012838" min="0.0000001" max="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="k_tau" valueReference="41" description="Reaction-torque coefficient k_tau, tau_i = k_tau w_i^2 (3)" causality="parameter" variability="fixed">
      <Real unit="N.m.s2/rad2" start="0.00000030811" min="0.000000001" max="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="omega_max" valueReference="42" description="Largest rotor speed command wbar_max (4)" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="906.66" min="10" max="5000"/>
    </ScalarVariable>
    <ScalarVariable name="k_omega" valueReference="43" description="Rotor speed coefficient k_omega (4)" causality="parameter" variability="fixed">
      <Real unit="1" start="1" min="0.5" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="tau_omega" valueReference="44" description="Rotor time constant tau_omega (4)" causality="parameter" variability="fixed">
      <Real unit="s" start="0.01" min="0.001" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="l" valueReference="45" description="Arm length l (6)" causality="parameter" variability="fixed">
      <Real unit="m" start="1" min="0.1" max="5"/>
    </ScalarVariable>
    <ScalarVariable name="V" valueReference="46" description="Balloon volume V, for lift and helium mass (7)" causality="parameter" variability="fixed">
      <Real unit="m3" start="5.3" min="0.1" max="100"/>
    </ScalarVariable>
    <ScalarVariable name="d" valueReference="47" description="Distance of the centre of buoyancy above the centre of mass (9)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.85" min="0" max="5"/>
    </ScalarVariable>
    <ScalarVariable name="a" valueReference="48" description="Equatorial semi-axis a of the oblate spheroid (23)-(28)" causality="parameter" variability="fixed">
      <Real unit="m" start="1.25" min="0.1" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="b" valueReference="49" description="Polar semi-axis b of the oblate spheroid, b &lt; a (23)-(28)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.8" min="0.05" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="J[1]" valueReference="50" description="Principal inertia J about B in S_B (Table 1), component 1" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="2.0633" min="0.01" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="J[2]" valueReference="51" description="Principal inertia J about B in S_B (Table 1), component 2" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="2.0651" min="0.01" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="J[3]" valueReference="52" description="Principal inertia J about B in S_B (Table 1), component 3" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="1.9556" min="0.01" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="J_r" valueReference="53" description="Rotor moment of inertia J_r (17)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.001" min="0.000001" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="m_t" valueReference="54" description="Total empty mass m_t (without helium)" causality="parameter" variability="fixed">
      <Real unit="kg" start="9.392" min="0.1" max="1000"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="55" description="Gravitational acceleration g" causality="parameter" variability="fixed">
      <Real unit="m/s2" start="9.81" min="1" max="25"/>
    </ScalarVariable>
    <ScalarVariable name="R_air" valueReference="56" description="Specific gas constant of air (56)" causality="parameter" variability="fixed">
      <Real unit="J/(kg.K)" start="286.9" min="150" max="450"/>
    </ScalarVariable>
    <ScalarVariable name="R_helium" valueReference="57" description="Specific gas constant of the lifting gas, helium (56)" causality="parameter" variability="fixed">
      <Real unit="J/(kg.K)" start="2077" min="1000" max="4200"/>
    </ScalarVariable>
    <ScalarVariable name="r_start[1]" valueReference="58" description="Initial position of B in S_G (the vehicle starts there at rest, level), component 1" causality="parameter" variability="fixed">
      <Real unit="m" start="0" min="-10000" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="r_start[2]" valueReference="59" description="Initial position of B in S_G (the vehicle starts there at rest, level), component 2" causality="parameter" variability="fixed">
      <Real unit="m" start="0" min="-10000" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="r_start[3]" valueReference="60" description="Initial position of B in S_G (the vehicle starts there at rest, level), component 3" causality="parameter" variability="fixed">
      <Real unit="m" start="0" min="-10000" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="psi_start" valueReference="61" description="Initial heading psi" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="h" valueReference="62" description="Largest RK4 step inside a communication step (equal substeps of at most h)" causality="parameter" variability="fixed">
      <Real unit="s" displayUnit="ms" start="0.001" min="0.00001" max="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="q_state[1]" valueReference="63" description="Attitude quaternion (q_x, q_y, q_z, q_w) as integrated: the model-exchange state, not renormalised (its norm stays 1 under a correct integration), component 1" causality="local" variability="continuous" initial="calculated">
      <Real unit="1" min="-1.1" max="1.1"/>
    </ScalarVariable>
    <ScalarVariable name="q_state[2]" valueReference="64" description="Attitude quaternion (q_x, q_y, q_z, q_w) as integrated: the model-exchange state, not renormalised (its norm stays 1 under a correct integration), component 2" causality="local" variability="continuous" initial="calculated">
      <Real unit="1" min="-1.1" max="1.1"/>
    </ScalarVariable>
    <ScalarVariable name="q_state[3]" valueReference="65" description="Attitude quaternion (q_x, q_y, q_z, q_w) as integrated: the model-exchange state, not renormalised (its norm stays 1 under a correct integration), component 3" causality="local" variability="continuous" initial="calculated">
      <Real unit="1" min="-1.1" max="1.1"/>
    </ScalarVariable>
    <ScalarVariable name="q_state[4]" valueReference="66" description="Attitude quaternion (q_x, q_y, q_z, q_w) as integrated: the model-exchange state, not renormalised (its norm stays 1 under a correct integration), component 4" causality="local" variability="continuous" initial="calculated">
      <Real unit="1" min="-1.1" max="1.1"/>
    </ScalarVariable>
    <ScalarVariable name="der(r[1])" valueReference="67" description="Rate of the position r (13)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="1"/>
    </ScalarVariable>
    <ScalarVariable name="der(r[2])" valueReference="68" description="Rate of the position r (13)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="2"/>
    </ScalarVariable>
    <ScalarVariable name="der(r[3])" valueReference="69" description="Rate of the position r (13)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="3"/>
    </ScalarVariable>
    <ScalarVariable name="der(v[1])" valueReference="70" description="Acceleration dv/dt in S_G (13), (20)-(21)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="4"/>
    </ScalarVariable>
    <ScalarVariable name="der(v[2])" valueReference="71" description="Acceleration dv/dt in S_G (13), (20)-(21)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="5"/>
    </ScalarVariable>
    <ScalarVariable name="der(v[3])" valueReference="72" description="Acceleration dv/dt in S_G (13), (20)-(21)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="6"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_state[1])" valueReference="73" description="Quaternion rate 1/2 q (0, Omega) (10)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="64"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_state[2])" valueReference="74" description="Quaternion rate 1/2 q (0, Omega) (10)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="65"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_state[3])" valueReference="75" description="Quaternion rate 1/2 q (0, Omega) (10)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="66"/>
    </ScalarVariable>
    <ScalarVariable name="der(q_state[4])" valueReference="76" description="Quaternion rate 1/2 q (0, Omega) (10)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="67"/>
    </ScalarVariable>
    <ScalarVariable name="der(Omega[1])" valueReference="77" description="Angular acceleration dOmega/dt in S_B (17), (20)-(21)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="14"/>
    </ScalarVariable>
    <ScalarVariable name="der(Omega[2])" valueReference="78" description="Angular acceleration dOmega/dt in S_B (17), (20)-(21)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="15"/>
    </ScalarVariable>
    <ScalarVariable name="der(Omega[3])" valueReference="79" description="Angular acceleration dOmega/dt in S_B (17), (20)-(21)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="16"/>
    </ScalarVariable>
    <ScalarVariable name="der(omega[1])" valueReference="80" description="Rotor acceleration (4)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="17"/>
    </ScalarVariable>
    <ScalarVariable name="der(omega[2])" valueReference="81" description="Rotor acceleration (4)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="18"/>
    </ScalarVariable>
    <ScalarVariable name="der(omega[3])" valueReference="82" description="Rotor acceleration (4)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="19"/>
    </ScalarVariable>
    <ScalarVariable name="der(omega[4])" valueReference="83" description="Rotor acceleration (4)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="20"/>
    </ScalarVariable>
    <ScalarVariable name="der(omega[5])" valueReference="84" description="Rotor acceleration (4)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="21"/>
    </ScalarVariable>
    <ScalarVariable name="der(omega[6])" valueReference="85" description="Rotor acceleration (4)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="22"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies="1"/>
      <Unknown index="2" dependencies="2"/>
      <Unknown index="3" dependencies="3"/>
      <Unknown index="4" dependencies="4"/>
      <Unknown index="5" dependencies="5"/>
      <Unknown index="6" dependencies="6"/>
      <Unknown index="7" dependencies="64 65 66 67"/>
      <Unknown index="8" dependencies="64 65 66 67"/>
      <Unknown index="9" dependencies="64 65 66 67"/>
      <Unknown index="10" dependencies="64 65 66 67"/>
      <Unknown index="11" dependencies="64 65 66 67"/>
      <Unknown index="12" dependencies="64 65 66 67"/>
      <Unknown index="13" dependencies="64 65 66 67"/>
      <Unknown index="14" dependencies="14"/>
      <Unknown index="15" dependencies="15"/>
      <Unknown index="16" dependencies="16"/>
      <Unknown index="17" dependencies="17"/>
      <Unknown index="18" dependencies="18"/>
      <Unknown index="19" dependencies="19"/>
      <Unknown index="20" dependencies="20"/>
      <Unknown index="21" dependencies="21"/>
      <Unknown index="22" dependencies="22"/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
    </Outputs>
    <Derivatives>
      <Unknown index="68" dependencies="4"/>
      <Unknown index="69" dependencies="5"/>
      <Unknown index="70" dependencies="6"/>
      <Unknown index="71" dependencies="4 5 6 14 15 16 17 18 19 20 21 22 33 34 35 36 37 64 65 66 67"/>
      <Unknown index="72" dependencies="4 5 6 14 15 16 17 18 19 20 21 22 33 34 35 36 37 64 65 66 67"/>
      <Unknown index="73" dependencies="4 5 6 14 15 16 17 18 19 20 21 22 33 34 35 36 37 64 65 66 67"/>
      <Unknown index="74" dependencies="14 15 16 65 66 67"/>
      <Unknown index="75" dependencies="14 15 16 64 66 67"/>
      <Unknown index="76" dependencies="14 15 16 64 65 67"/>
      <Unknown index="77" dependencies="14 15 16 64 65 66"/>
      <Unknown index="78" dependencies="4 5 6 14 15 16 17 18 19 20 21 22 33 34 35 36 64 65 66 67"/>
      <Unknown index="79" dependencies="4 5 6 14 15 16 17 18 19 20 21 22 33 34 35 37 64 65 66 67"/>
      <Unknown index="80" dependencies="14 15 17 18 19 20 21 22 27 28 29 30 31 32 38"/>
      <Unknown index="81" dependencies="17 27"/>
      <Unknown index="82" dependencies="18 28"/>
      <Unknown index="83" dependencies="19 29"/>
      <Unknown index="84" dependencies="20 30"/>
      <Unknown index="85" dependencies="21 31"/>
      <Unknown index="86" dependencies="22 32"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="1" dependencies="59"/>
      <Unknown index="2" dependencies="60"/>
      <Unknown index="3" dependencies="61"/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies="62"/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies="62"/>
      <Unknown index="13" dependencies="62"/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies="39 40 41 47 55 56 57 58"/>
      <Unknown index="18" dependencies="39 40 41 47 55 56 57 58"/>
      <Unknown index="19" dependencies="39 40 41 47 55 56 57 58"/>
      <Unknown index="20" dependencies="39 40 41 47 55 56 57 58"/>
      <Unknown index="21" dependencies="39 40 41 47 55 56 57 58"/>
      <Unknown index="22" dependencies="39 40 41 47 55 56 57 58"/>
      <Unknown index="23" dependencies="39 40 47 56 57"/>
      <Unknown index="24" dependencies="39 40 57"/>
      <Unknown index="25" dependencies="39 40 58"/>
      <Unknown index="26" dependencies="39 40 41 47 55 56 57 58"/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies="62"/>
      <Unknown index="67" dependencies="62"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
