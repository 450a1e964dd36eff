<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="HexaAirshipEnsemble" instantiationToken="{e33fc9a3-41b3-c877-9b05-7e89750b075a}" description="N hexa-rotor airships with their flight controllers on one waypoint mission, each at its own ambient temperature and pressure (dos Santos &amp; Cunha Jr. 2019), closed loop, flown in lockstep" author="hexa-airship developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="hexa_airship 0.1.0" generationDateAndTime="2026-12-12T00:00:00Z" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="HexaAirshipEnsemble" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Float64 name="time" valueReference="61" description="Simulation time, the independent variable" causality="independent" variability="continuous" declaredType="s"/>
    <UInt64 name="N" valueReference="0" description="Number of vehicles N: the rows of every array (set in Configuration Mode)" causality="structuralParameter" variability="fixed" min="1" max="100000" start="8"/>
    <Float64 name="r" valueReference="1" description="Position of B in S_G (z up) of each vehicle, row i = vehicle i" causality="output" variability="continuous" initial="calculated" declaredType="m">
      <Dimension valueReference="0"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="v" valueReference="2" description="Velocity of B in S_G of each vehicle" causality="output" variability="continuous" initial="calculated" declaredType="m/s">
      <Dimension valueReference="0"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="phi" valueReference="3" description="Roll angle phi of each vehicle, 1-2-3 Euler sequence" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)" min="-3.141592653589793" max="3.141592653589793">
      <Dimension valueReference="0"/>
    </Float64>
    <Float64 name="theta" valueReference="4" description="Pitch angle theta of each vehicle, 1-2-3 Euler sequence" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)" min="-1.5707963267948966" max="1.5707963267948966">
      <Dimension valueReference="0"/>
    </Float64>
    <Float64 name="psi" valueReference="5" description="Yaw angle psi of each vehicle, 1-2-3 Euler sequence" causality="output" variability="continuous" initial="calculated" declaredType="rad (deg)" min="-3.141592653589793" max="3.141592653589793">
      <Dimension valueReference="0"/>
    </Float64>
    <Float64 name="F_cmd" valueReference="6" description="Force magnitude command |Fbar_G| (32) of each vehicle" causality="output" variability="continuous" initial="calculated" declaredType="N" min="0">
      <Dimension valueReference="0"/>
    </Float64>
    <Float64 name="T_cmd" valueReference="7" description="Torque command Tbar_c in S_B (37) of each vehicle" causality="output" variability="continuous" initial="calculated" declaredType="N.m">
      <Dimension valueReference="0"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="F_b" valueReference="8" description="Aerostatic lift V g rho_air (7) of each vehicle" causality="output" variability="continuous" initial="calculated" declaredType="N" min="0">
      <Dimension valueReference="0"/>
    </Float64>
    <Boolean name="diverged" valueReference="9" description="True once the vehicle stopped: its state stopped being finite or left the physical range; it keeps its last good state" causality="output" variability="discrete" initial="calculated">
      <Dimension valueReference="0"/>
    </Boolean>
    <Float64 name="T_amb" valueReference="10" description="Ambient temperature T of each vehicle's air and helium (56); tunable, effective from the next step" causality="parameter" variability="tunable" declaredType="K (degC)" min="223.15" max="333.15" start="293.15">
      <Dimension valueReference="0"/>
    </Float64>
    <Float64 name="p_amb" valueReference="11" description="Ambient pressure p of each vehicle's air and helium (56); tunable, effective from the next step" causality="parameter" variability="tunable" declaredType="Pa (atm)" min="50000" max="110000" start="101325">
      <Dimension valueReference="0"/>
    </Float64>
    <Float64 name="k_f" valueReference="12" description="Thrust coefficient k_f, f_i = k_f w_i^2 (2)" causality="parameter" variability="fixed" declaredType="N.s2/rad2" min="0.0000001" max="0.001" start="0.000012838"/>
    <Float64 name="k_tau" valueReference="13" description="Reaction-torque coefficient k_tau, tau_i = k_tau w_i^2 (3)" causality="parameter" variability="fixed" declaredType="N.m.s2/rad2" min="0.000000001" max="0.0001" start="0.00000030811"/>
    <Float64 name="omega_max" valueReference="14" description="Largest rotor speed command wbar_max (4)" causality="parameter" variability="fixed" declaredType="rad/s" min="10" max="5000" start="906.66"/>
    <Float64 name="k_omega" valueReference="15" description="Rotor speed coefficient k_omega (4)" causality="parameter" variability="fixed" declaredType="1" min="0.5" max="2" start="1"/>
    <Float64 name="tau_omega" valueReference="16" description="Rotor time constant tau_omega (4)" causality="parameter" variability="fixed" declaredType="s" min="0.001" max="1" start="0.01"/>
    <Float64 name="l" valueReference="17" description="Arm length l (6)" causality="parameter" variability="fixed" declaredType="m" min="0.1" max="5" start="1"/>
    <Float64 name="V" valueReference="18" description="Balloon volume V, for lift and helium mass (7)" causality="parameter" variability="fixed" declaredType="m3" min="0.1" max="100" start="5.3"/>
    <Float64 name="d" valueReference="19" description="Distance of the centre of buoyancy above the centre of mass (9)" causality="parameter" variability="fixed" declaredType="m" min="0" max="5" start="0.85"/>
    <Float64 name="a" valueReference="20" description="Equatorial semi-axis a of the oblate spheroid (23)-(28)" causality="parameter" variability="fixed" declaredType="m" min="0.1" max="10" start="1.25"/>
    <Float64 name="b" valueReference="21" description="Polar semi-axis b of the oblate spheroid, b &lt; a (23)-(28)" causality="parameter" variability="fixed" declaredType="m" min="0.05" max="10" start="0.8"/>
    <Float64 name="J[1]" valueReference="22" description="Principal inertia J about B in S_B (Table 1), component 1" causality="parameter" variability="fixed" declaredType="kg.m2" min="0.01" max="1000" start="2.0633"/>
    <Float64 name="J[2]" valueReference="23" description="Principal inertia J about B in S_B (Table 1), component 2" causality="parameter" variability="fixed" declaredType="kg.m2" min="0.01" max="1000" start="2.0651"/>
    <Float64 name="J[3]" valueReference="24" description="Principal inertia J about B in S_B (Table 1), component 3" causality="parameter" variability="fixed" declaredType="kg.m2" min="0.01" max="1000" start="1.9556"/>
    <Float64 name="J_r" valueReference="25" description="Rotor moment of inertia J_r (17)" causality="parameter" variability="fixed" declaredType="kg.m2" min="0.000001" max="1" start="0.001"/>
    <Float64 name="m_t" valueReference="26" description="Total empty mass m_t (without helium)" causality="parameter" variability="fixed" declaredType="kg" min="0.1" max="1000" start="9.392"/>
    <Float64 name="g" valueReference="27" description="Gravitational acceleration g" causality="parameter" variability="fixed" declaredType="m/s2" min="1" max="25" start="9.81"/>
    <Float64 name="R_air" valueReference="28" description="Specific gas constant of air (56)" causality="parameter" variability="fixed" declaredType="J/(kg.K)" min="150" max="450" start="286.9"/>
    <Float64 name="R_helium" valueReference="29" description="Specific gas constant of the lifting gas, helium (56)" causality="parameter" variability="fixed" declaredType="J/(kg.K)" min="1000" max="4200" start="2077"/>
    <Float64 name="K1[1]" valueReference="30" description="Position proportional gain K1 (diagonal) (33), component 1" causality="parameter" variability="fixed" declaredType="1/s2" min="0.001" max="100" start="0.5"/>
    <Float64 name="K1[2]" valueReference="31" description="Position proportional gain K1 (diagonal) (33), component 2" causality="parameter" variability="fixed" declaredType="1/s2" min="0.001" max="100" start="0.2"/>
    <Float64 name="K1[3]" valueReference="32" description="Position proportional gain K1 (diagonal) (33), component 3" causality="parameter" variability="fixed" declaredType="1/s2" min="0.001" max="100" start="0.7"/>
    <Float64 name="K2[1]" valueReference="33" description="Position derivative gain K2 (diagonal) (33), component 1" causality="parameter" variability="fixed" declaredType="1/s" min="0.001" max="100" start="2"/>
    <Float64 name="K2[2]" valueReference="34" description="Position derivative gain K2 (diagonal) (33), component 2" causality="parameter" variability="fixed" declaredType="1/s" min="0.001" max="100" start="1"/>
    <Float64 name="K2[3]" valueReference="35" description="Position derivative gain K2 (diagonal) (33), component 3" causality="parameter" variability="fixed" declaredType="1/s" min="0.001" max="100" start="3"/>
    <Float64 name="K3[1]" valueReference="36" description="Attitude proportional gain K3 (diagonal) (38), component 1" causality="parameter" variability="fixed" declaredType="1/s2" min="0.001" max="1000" start="20"/>
    <Float64 name="K3[2]" valueReference="37" description="Attitude proportional gain K3 (diagonal) (38), component 2" causality="parameter" variability="fixed" declaredType="1/s2" min="0.001" max="1000" start="50"/>
    <Float64 name="K3[3]" valueReference="38" description="Attitude proportional gain K3 (diagonal) (38), component 3" causality="parameter" variability="fixed" declaredType="1/s2" min="0.001" max="1000" start="1"/>
    <Float64 name="K4[1]" valueReference="39" description="Attitude derivative gain K4 (diagonal) (38), component 1" causality="parameter" variability="fixed" declaredType="1/s" min="0.001" max="1000" start="10"/>
    <Float64 name="K4[2]" valueReference="40" description="Attitude derivative gain K4 (diagonal) (38), component 2" causality="parameter" variability="fixed" declaredType="1/s" min="0.001" max="1000" start="20"/>
    <Float64 name="K4[3]" valueReference="41" description="Attitude derivative gain K4 (diagonal) (38), component 3" causality="parameter" variability="fixed" declaredType="1/s" min="0.001" max="1000" start="1"/>
    <Float64 name="T_max[1]" valueReference="42" description="Torque command bound T_max (37), component 1" causality="parameter" variability="fixed" declaredType="N.m" min="0.001" max="100" start="16.3"/>
    <Float64 name="T_max[2]" valueReference="43" description="Torque command bound T_max (37), component 2" causality="parameter" variability="fixed" declaredType="N.m" min="0.001" max="100" start="14.1"/>
    <Float64 name="T_max[3]" valueReference="44" description="Torque command bound T_max (37), component 3" causality="parameter" variability="fixed" declaredType="N.m" min="0.001" max="100" start="0.58"/>
    <Float64 name="F_min[1]" valueReference="45" description="Lower force command bound F_min in S_G (32), component 1" causality="parameter" variability="fixed" declaredType="N" min="-500" max="500" start="-5.8"/>
    <Float64 name="F_min[2]" valueReference="46" description="Lower force command bound F_min in S_G (32), component 2" causality="parameter" variability="fixed" declaredType="N" min="-500" max="500" start="-5.8"/>
    <Float64 name="F_min[3]" valueReference="47" description="Lower force command bound F_min in S_G (32), component 3" causality="parameter" variability="fixed" declaredType="N" min="-500" max="500" start="2.7"/>
    <Float64 name="F_max[1]" valueReference="48" description="Upper force command bound F_max in S_G (32), component 1" causality="parameter" variability="fixed" declaredType="N" min="-500" max="500" start="5.8"/>
    <Float64 name="F_max[2]" valueReference="49" description="Upper force command bound F_max in S_G (32), component 2" causality="parameter" variability="fixed" declaredType="N" min="-500" max="500" start="5.8"/>
    <Float64 name="F_max[3]" valueReference="50" description="Upper force command bound F_max in S_G (32), component 3" causality="parameter" variability="fixed" declaredType="N" min="-500" max="500" start="54.6"/>
    <Float64 name="T_nom" valueReference="51" description="Temperature the controller assumes (its design densities, Section 5)" causality="parameter" variability="fixed" declaredType="K (degC)" min="223.15" max="333.15" start="293.15"/>
    <Float64 name="p_nom" valueReference="52" description="Pressure the controller assumes (its design densities, Section 5)" causality="parameter" variability="fixed" declaredType="Pa (atm)" min="50000" max="110000" start="101325"/>
    <Float64 name="r_start[1]" valueReference="53" description="Initial position of B in S_G (the vehicle starts there at rest, level), component 1" causality="parameter" variability="fixed" declaredType="m" min="-10000" max="10000" start="0"/>
    <Float64 name="r_start[2]" valueReference="54" description="Initial position of B in S_G (the vehicle starts there at rest, level), component 2" causality="parameter" variability="fixed" declaredType="m" min="-10000" max="10000" start="0"/>
    <Float64 name="r_start[3]" valueReference="55" description="Initial position of B in S_G (the vehicle starts there at rest, level), component 3" causality="parameter" variability="fixed" declaredType="m" min="-10000" max="10000" start="0"/>
    <Float64 name="psi_start" valueReference="56" description="Initial heading psi" causality="parameter" variability="fixed" declaredType="rad (deg)" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    <String name="mission" valueReference="57" description="Mission legs as JSON: [{&quot;target_m&quot;:[x,y,z],&quot;speed_m_s&quot;:v,&quot;hold_s&quot;:t,&quot;heading_rad&quot;:psi}, ...]; empty: the nominal mission (0,0,0) -&gt; (0,0,5) -&gt; (5,0,5) -&gt; (5,5,5) -&gt; (0,5,5) -&gt; (0,0,5), 5 m legs at 0.5 m/s each followed by a 20 s hold, heading 0 (150 s)" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <Float64 name="h" valueReference="58" description="Largest RK4 step inside a communication step (equal substeps of at most h)" causality="parameter" variability="fixed" declaredType="s (ms)" min="0.00001" max="0.01" start="0.001"/>
    <Float64 name="Ts" valueReference="59" description="Controller sample period Ts, on its own grid whatever the communication step; the sampled loop is stable only below about 9 ms (docs/model.md section 7)" causality="parameter" variability="fixed" declaredType="s (ms)" min="0.00001" max="0.1" start="0.001"/>
    <Boolean name="thrust_saturated" valueReference="60" description="Per vehicle, as HexaAirship's thrust_saturated: True once the vertical force command F_cmd_G[3] (32) has been at its bound F_max[3] at every communication point for at least 10 s (2.5 time constants of the vertical loop (33)): the altitude cannot be held; the step that sets it returns a Warning. Stays true until the FMU is reset" causality="output" variability="discrete" initial="calculated">
      <Dimension valueReference="0"/>
    </Boolean>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies=""/>
    <Output valueReference="2" dependencies=""/>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="4" dependencies=""/>
    <Output valueReference="5" dependencies=""/>
    <Output valueReference="6" dependencies=""/>
    <Output valueReference="7" dependencies=""/>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="60" dependencies=""/>
    <InitialUnknown valueReference="1"/>
    <InitialUnknown valueReference="2"/>
    <InitialUnknown valueReference="3"/>
    <InitialUnknown valueReference="4"/>
    <InitialUnknown valueReference="5"/>
    <InitialUnknown valueReference="6"/>
    <InitialUnknown valueReference="7"/>
    <InitialUnknown valueReference="8"/>
    <InitialUnknown valueReference="9"/>
    <InitialUnknown valueReference="60"/>
  </ModelStructure>
</fmiModelDescription>
