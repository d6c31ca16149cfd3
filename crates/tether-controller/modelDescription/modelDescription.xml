<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TetherController" guid="{5475b298-4fb4-e642-6fa4-2f3f1eb8f6ac}" description="Sampled PI height or top-tension controller with rate damping and anti-windup for the tethered UAV: four rotor speeds" version="0.1.0" generationTool="tethered-uav-fmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="TetherController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi2Error or fmi2Fatal"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning or fmi2Discard"/>
    <Category name="logEvents" description="Initialization, steps, resets and FMU-state operations"/>
    <Category name="logFmiCalls" description="Every fmi2 function call, by name"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="60.0" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="uav_height" valueReference="1" description="Measured UAV height relative to the anchor (connect TetheredUAV.uav_y)" causality="input" variability="continuous">
      <Real unit="m" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="top_tension" valueReference="2" description="Measured cable force on the UAV (connect TetheredUAV.top_tension)" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="height_setpoint" valueReference="3" description="Height to hold when controlled_variable = height" causality="input" variability="continuous">
      <Real unit="m" min="-100000.0" max="100000.0" start="40.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="tension_setpoint" valueReference="4" description="Top tension to hold when controlled_variable = tension" causality="input" variability="continuous">
      <Real unit="N" min="-1000000000.0" max="1000000000.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="rotor_speed_1" valueReference="101" description="Commanded speed of rotor 1 (connect TetheredUAV.rotor_speed_1)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="rotor_speed_2" valueReference="102" description="Commanded speed of rotor 2" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="rotor_speed_3" valueReference="103" description="Commanded speed of rotor 3" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="rotor_speed_4" valueReference="104" description="Commanded speed of rotor 4" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="height_error" valueReference="105" description="height_setpoint - uav_height at the sample of the command in force (0 before the first)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="tension_error" valueReference="106" description="tension_setpoint - top_tension at the sample of the command in force (0 before the first)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="integral_action" valueReference="107" description="Integral term I_k of the command in force" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="saturated" valueReference="108" description="Whether a rotor speed of the command in force is clamped to a rotor limit" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="controlled_variable" valueReference="201" description="Which measurement is held at its setpoint. 1 = height: hold uav_height at height_setpoint; 2 = tension: hold top_tension at tension_setpoint" causality="parameter" variability="fixed">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="height_proportional_gain" valueReference="202" description="Rotor speed per metre of height error [K_p]" causality="parameter" variability="tunable">
      <Real unit="rad/(s.m)" min="0.0" max="1000000000.0" start="40.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="height_integral_gain" valueReference="203" description="Rotor speed per metre-second of integrated height error [K_i]" causality="parameter" variability="tunable">
      <Real unit="rad/(s2.m)" min="0.0" max="1000000000.0" start="4.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="height_rate_gain" valueReference="204" description="Rotor speed per m/s of measured climb rate, subtracted (rate damping) [K_d]" causality="parameter" variability="tunable">
      <Real unit="rad/m" min="0.0" max="1000000000.0" start="60.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="tension_proportional_gain" valueReference="205" description="Rotor speed per newton of tension error [K_p]" causality="parameter" variability="tunable">
      <Real unit="rad/(s.N)" min="0.0" max="1000000000.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="tension_integral_gain" valueReference="206" description="Rotor speed per newton-second of integrated tension error [K_i]" causality="parameter" variability="tunable">
      <Real unit="rad/(s2.N)" min="0.0" max="1000000000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="tension_rate_gain" valueReference="207" description="Rotor speed per N/s of measured tension rate, subtracted [K_d]" causality="parameter" variability="tunable">
      <Real unit="rad/N" min="0.0" max="1000000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="hover_rotor_speed" valueReference="208" description="Feed-forward rotor speed: the command at zero error and integral [Omega_hover]" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="0.0" max="100000.0" start="482.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="rotor_speed_min" valueReference="209" description="Lowest rotor speed commanded [Omega_min]" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="0.0" max="100000.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="rotor_speed_max" valueReference="210" description="Highest rotor speed commanded [Omega_max]" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="0.0" max="100000.0" start="1000.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="sample_period" valueReference="211" description="Sample period; a command is applied one sample after its sample [T_s]" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" max="1000.0" start="0.01"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="rotor_speed_offset_1" valueReference="212" description="Added to the common command for rotor 1 (0: four equal speeds)" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="rotor_speed_offset_2" valueReference="213" description="Added to the common command for rotor 2" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="rotor_speed_offset_3" valueReference="214" description="Added to the common command for rotor 3" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="rotor_speed_offset_4" valueReference="215" description="Added to the common command for rotor 4" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="5" dependencies="20 21 22 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="6" dependencies="20 21 22 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="7" dependencies="20 21 22 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="8" dependencies="20 21 22 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies="20 21 22 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
