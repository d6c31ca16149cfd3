<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="TetherController" instantiationToken="{01fbdc33-cff4-bf76-b5b6-4f89a8e63ce6}" description="Sampled PI height or top-tension controller with rate damping and anti-windup for the tethered UAV: four rotor speeds" version="0.1.0" generationTool="tethered-uav-fmu 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="TetherController" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="rad/(s.N)">
      <BaseUnit kg="-1" m="-1" s="1" rad="1"/>
    </Unit>
    <Unit name="rad/(s.m)">
      <BaseUnit m="-1" s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/(s2.N)">
      <BaseUnit kg="-1" m="-1" rad="1"/>
    </Unit>
    <Unit name="rad/(s2.m)">
      <BaseUnit m="-1" s="-2" rad="1"/>
    </Unit>
    <Unit name="rad/N">
      <BaseUnit kg="-1" m="-1" s="2" rad="1"/>
    </Unit>
    <Unit name="rad/m">
      <BaseUnit m="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="rad/(s.N)" unit="rad/(s.N)"/>
    <Float64Type name="rad/(s.m)" unit="rad/(s.m)"/>
    <Float64Type name="rad/(s2.N)" unit="rad/(s2.N)"/>
    <Float64Type name="rad/(s2.m)" unit="rad/(s2.m)"/>
    <Float64Type name="rad/N" unit="rad/N"/>
    <Float64Type name="rad/m" unit="rad/m"/>
    <Float64Type name="rad/s" unit="rad/s"/>
    <Float64Type name="s" unit="s"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi3Error or fmi3Fatal"/>
    <Category name="logStatusWarning" description="Calls that return fmi3Warning or fmi3Discard"/>
    <Category name="logEvents" description="Initialization, steps, resets and FMU-state operations"/>
    <Category name="logFmiCalls" description="Every fmi3 function call, by name"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="60.0" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
    <Float64 name="uav_height" valueReference="1" description="Measured UAV height relative to the anchor (connect TetheredUAV.uav_y)" causality="input" variability="continuous" declaredType="m" min="-100000.0" max="100000.0" start="0.0"/>
    <Float64 name="top_tension" valueReference="2" description="Measured cable force on the UAV (connect TetheredUAV.top_tension)" causality="input" variability="continuous" declaredType="N" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    <Float64 name="height_setpoint" valueReference="3" description="Height to hold when controlled_variable = height" causality="input" variability="continuous" declaredType="m" min="-100000.0" max="100000.0" start="40.0"/>
    <Float64 name="tension_setpoint" valueReference="4" description="Top tension to hold when controlled_variable = tension" causality="input" variability="continuous" declaredType="N" min="-1000000000.0" max="1000000000.0" start="20.0"/>
    <Float64 name="rotor_speed_1" valueReference="101" description="Commanded speed of rotor 1 (connect TetheredUAV.rotor_speed_1)" causality="output" variability="discrete" initial="calculated" declaredType="rad/s"/>
    <Float64 name="rotor_speed_2" valueReference="102" description="Commanded speed of rotor 2" causality="output" variability="discrete" initial="calculated" declaredType="rad/s"/>
    <Float64 name="rotor_speed_3" valueReference="103" description="Commanded speed of rotor 3" causality="output" variability="discrete" initial="calculated" declaredType="rad/s"/>
    <Float64 name="rotor_speed_4" valueReference="104" description="Commanded speed of rotor 4" causality="output" variability="discrete" initial="calculated" declaredType="rad/s"/>
    <Float64 name="height_error" valueReference="105" description="height_setpoint - uav_height at the sample of the command in force (0 before the first)" causality="output" variability="discrete" initial="calculated" declaredType="m"/>
    <Float64 name="tension_error" valueReference="106" description="tension_setpoint - top_tension at the sample of the command in force (0 before the first)" causality="output" variability="discrete" initial="calculated" declaredType="N"/>
    <Float64 name="integral_action" valueReference="107" description="Integral term I_k of the command in force" causality="output" variability="discrete" initial="calculated" declaredType="rad/s"/>
    <Boolean name="saturated" valueReference="108" description="Whether a rotor speed of the command in force is clamped to a rotor limit" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="controlled_variable" valueReference="201" description="Which measurement is held at its setpoint. 1 = height: hold uav_height at height_setpoint; 2 = tension: hold top_tension at tension_setpoint" causality="parameter" variability="fixed" min="1" max="2" start="1"/>
    <Float64 name="height_proportional_gain" valueReference="202" description="Rotor speed per metre of height error [K_p]" causality="parameter" variability="tunable" declaredType="rad/(s.m)" min="0.0" max="1000000000.0" start="40.0"/>
    <Float64 name="height_integral_gain" valueReference="203" description="Rotor speed per metre-second of integrated height error [K_i]" causality="parameter" variability="tunable" declaredType="rad/(s2.m)" min="0.0" max="1000000000.0" start="4.0"/>
    <Float64 name="height_rate_gain" valueReference="204" description="Rotor speed per m/s of measured climb rate, subtracted (rate damping) [K_d]" causality="parameter" variability="tunable" declaredType="rad/m" min="0.0" max="1000000000.0" start="60.0"/>
    <Float64 name="tension_proportional_gain" valueReference="205" description="Rotor speed per newton of tension error [K_p]" causality="parameter" variability="tunable" declaredType="rad/(s.N)" min="0.0" max="1000000000.0" start="5.0"/>
    <Float64 name="tension_integral_gain" valueReference="206" description="Rotor speed per newton-second of integrated tension error [K_i]" causality="parameter" variability="tunable" declaredType="rad/(s2.N)" min="0.0" max="1000000000.0" start="2.0"/>
    <Float64 name="tension_rate_gain" valueReference="207" description="Rotor speed per N/s of measured tension rate, subtracted [K_d]" causality="parameter" variability="tunable" declaredType="rad/N" min="0.0" max="1000000000.0" start="1.0"/>
    <Float64 name="hover_rotor_speed" valueReference="208" description="Feed-forward rotor speed: the command at zero error and integral [Omega_hover]" causality="parameter" variability="fixed" declaredType="rad/s" min="0.0" max="100000.0" start="482.0"/>
    <Float64 name="rotor_speed_min" valueReference="209" description="Lowest rotor speed commanded [Omega_min]" causality="parameter" variability="fixed" declaredType="rad/s" min="0.0" max="100000.0" start="100.0"/>
    <Float64 name="rotor_speed_max" valueReference="210" description="Highest rotor speed commanded [Omega_max]" causality="parameter" variability="fixed" declaredType="rad/s" min="0.0" max="100000.0" start="1000.0"/>
    <Float64 name="sample_period" valueReference="211" description="Sample period; a command is applied one sample after its sample [T_s]" causality="parameter" variability="fixed" declaredType="s" min="0.0" max="1000.0" start="0.01"/>
    <Float64 name="rotor_speed_offset_1" valueReference="212" description="Added to the common command for rotor 1 (0: four equal speeds)" causality="parameter" variability="fixed" declaredType="rad/s" min="-100000.0" max="100000.0" start="0.0"/>
    <Float64 name="rotor_speed_offset_2" valueReference="213" description="Added to the common command for rotor 2" causality="parameter" variability="fixed" declaredType="rad/s" min="-100000.0" max="100000.0" start="0.0"/>
    <Float64 name="rotor_speed_offset_3" valueReference="214" description="Added to the common command for rotor 3" causality="parameter" variability="fixed" declaredType="rad/s" min="-100000.0" max="100000.0" start="0.0"/>
    <Float64 name="rotor_speed_offset_4" valueReference="215" description="Added to the common command for rotor 4" causality="parameter" variability="fixed" declaredType="rad/s" min="-100000.0" max="100000.0" start="0.0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="101" dependencies=""/>
    <Output valueReference="102" dependencies=""/>
    <Output valueReference="103" dependencies=""/>
    <Output valueReference="104" dependencies=""/>
    <Output valueReference="105" dependencies=""/>
    <Output valueReference="106" dependencies=""/>
    <Output valueReference="107" dependencies=""/>
    <Output valueReference="108" dependencies=""/>
    <InitialUnknown valueReference="101" dependencies="208 209 210 212 213 214 215" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="102" dependencies="208 209 210 212 213 214 215" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="103" dependencies="208 209 210 212 213 214 215" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="104" dependencies="208 209 210 212 213 214 215" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="105" dependencies=""/>
    <InitialUnknown valueReference="106" dependencies=""/>
    <InitialUnknown valueReference="107" dependencies=""/>
    <InitialUnknown valueReference="108" dependencies="208 209 210 212 213 214 215" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
