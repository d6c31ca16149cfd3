<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="FlightController" instantiationToken="{eafb6b9d-2080-c085-3555-a91fcecd350e}" description="Cascaded multirotor position controller for the rigid-body tethered UAV: position P, velocity PID, thrust vector, quaternion attitude P, body-rate PID, quad-X mixer; four rotor speeds" version="0.1.0" generationTool="tethered-uav-fmu 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="FlightController" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="N.m.s2">
      <BaseUnit kg="1" m="2" rad="-2"/>
    </Unit>
    <Unit name="N.m.s2/rad">
      <BaseUnit kg="1" m="2" rad="-1"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.s2">
      <BaseUnit kg="1" m="1" rad="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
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
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="1/s" unit="1/s"/>
    <Float64Type name="1/s2" unit="1/s2"/>
    <Float64Type name="Hz" unit="Hz"/>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="N.m.s/rad" unit="N.m.s/rad"/>
    <Float64Type name="N.m.s2" unit="N.m.s2"/>
    <Float64Type name="N.m.s2/rad" unit="N.m.s2/rad"/>
    <Float64Type name="N.m/rad" unit="N.m/rad"/>
    <Float64Type name="N.s2" unit="N.s2"/>
    <Float64Type name="kg" unit="kg"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="rad" unit="rad"/>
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
    <Float64 name="uav_x" valueReference="1" description="UAV position x, world frame (downwind; connect TetheredUAV.uav_x)" causality="input" variability="continuous" declaredType="m" min="-100000.0" max="100000.0" start="0.0"/>
    <Float64 name="uav_y" valueReference="2" description="UAV position y, world frame (up)" causality="input" variability="continuous" declaredType="m" min="-100000.0" max="100000.0" start="0.0"/>
    <Float64 name="uav_z" valueReference="3" description="UAV position z, world frame (z = x cross y)" causality="input" variability="continuous" declaredType="m" min="-100000.0" max="100000.0" start="0.0"/>
    <Float64 name="uav_vx" valueReference="4" description="UAV velocity x, world frame" causality="input" variability="continuous" declaredType="m/s" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="uav_vy" valueReference="5" description="UAV velocity y, world frame" causality="input" variability="continuous" declaredType="m/s" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="uav_vz" valueReference="6" description="UAV velocity z, world frame" causality="input" variability="continuous" declaredType="m/s" min="-1000.0" max="1000.0" start="0.0"/>
    <Float64 name="uav_qw" valueReference="7" description="Attitude quaternion q_w, body FRD to NED = (x, z, -y) of the world; |q| = 1 within 1e-3" causality="input" variability="continuous" min="-1.0" max="1.0" start="1.0"/>
    <Float64 name="uav_qx" valueReference="8" description="Attitude quaternion q_x" causality="input" variability="continuous" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="uav_qy" valueReference="9" description="Attitude quaternion q_y" causality="input" variability="continuous" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="uav_qz" valueReference="10" description="Attitude quaternion q_z" causality="input" variability="continuous" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="uav_roll_rate" valueReference="11" description="Body roll rate p (FRD)" causality="input" variability="continuous" declaredType="rad/s" min="-10000.0" max="10000.0" start="0.0"/>
    <Float64 name="uav_pitch_rate" valueReference="12" description="Body pitch rate q (FRD)" causality="input" variability="continuous" declaredType="rad/s" min="-10000.0" max="10000.0" start="0.0"/>
    <Float64 name="uav_yaw_rate" valueReference="13" description="Body yaw rate r (FRD)" causality="input" variability="continuous" declaredType="rad/s" min="-10000.0" max="10000.0" start="0.0"/>
    <Float64 name="setpoint_x" valueReference="14" description="Position setpoint x, world frame" causality="input" variability="continuous" declaredType="m" min="-100000.0" max="100000.0" start="0.0"/>
    <Float64 name="setpoint_y" valueReference="15" description="Position setpoint y (height), world frame" causality="input" variability="continuous" declaredType="m" min="-100000.0" max="100000.0" start="0.0"/>
    <Float64 name="setpoint_z" valueReference="16" description="Position setpoint z, world frame" causality="input" variability="continuous" declaredType="m" min="-100000.0" max="100000.0" start="0.0"/>
    <Float64 name="setpoint_yaw" valueReference="17" description="Yaw setpoint (from +x towards +z, the nose direction)" causality="input" variability="continuous" declaredType="rad" min="-6.283185307179586" max="6.283185307179586" start="0.0"/>
    <Float64 name="rotor_speed_1" valueReference="101" description="Commanded speed of rotor 1, front right (connect TetheredUAV.rotor_speed_1)" causality="output" variability="discrete" initial="calculated" declaredType="rad/s"/>
    <Float64 name="rotor_speed_2" valueReference="102" description="Commanded speed of rotor 2, rear left" causality="output" variability="discrete" initial="calculated" declaredType="rad/s"/>
    <Float64 name="rotor_speed_3" valueReference="103" description="Commanded speed of rotor 3, front left" causality="output" variability="discrete" initial="calculated" declaredType="rad/s"/>
    <Float64 name="rotor_speed_4" valueReference="104" description="Commanded speed of rotor 4, rear right" causality="output" variability="discrete" initial="calculated" declaredType="rad/s"/>
    <Float64 name="collective_thrust" valueReference="105" description="Collective thrust asked of the mixer by the command in force (before its saturation handling)" causality="output" variability="discrete" initial="calculated" declaredType="N"/>
    <Float64 name="tilt_setpoint" valueReference="106" description="Tilt of the attitude setpoint of the command in force" causality="output" variability="discrete" initial="calculated" declaredType="rad"/>
    <Boolean name="saturated" valueReference="107" description="Whether a rotor limit cut the wrench of the command in force (roll/pitch scaled, thrust shifted or yaw reduced)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="horizontal_position_gain" valueReference="201" description="Horizontal velocity setpoint per metre of position error [K_xy]" causality="parameter" variability="tunable" declaredType="1/s" min="0.0" max="1000000.0" start="1.2"/>
    <Float64 name="vertical_position_gain" valueReference="202" description="Vertical velocity setpoint per metre of height error [K_z]" causality="parameter" variability="tunable" declaredType="1/s" min="0.0" max="1000000.0" start="2.0"/>
    <Float64 name="horizontal_speed_max" valueReference="203" description="Largest horizontal velocity setpoint [v_xy,max]" causality="parameter" variability="tunable" declaredType="m/s" min="0.0" max="1000.0" start="5.0"/>
    <Float64 name="vertical_speed_max" valueReference="204" description="Largest vertical velocity setpoint [v_z,max]" causality="parameter" variability="tunable" declaredType="m/s" min="0.0" max="1000.0" start="3.0"/>
    <Float64 name="horizontal_velocity_proportional_gain" valueReference="205" description="Horizontal acceleration per m/s of velocity error [K_p]" causality="parameter" variability="tunable" declaredType="1/s" min="0.0" max="1000000.0" start="3.0"/>
    <Float64 name="horizontal_velocity_integral_gain" valueReference="206" description="Horizontal acceleration per metre of integrated velocity error [K_i]" causality="parameter" variability="tunable" declaredType="1/s2" min="0.0" max="1000000.0" start="1.0"/>
    <Float64 name="horizontal_velocity_derivative_gain" valueReference="207" description="Horizontal acceleration per m/s2 of measured (low-passed) acceleration, subtracted [K_d]" causality="parameter" variability="tunable" min="0.0" max="1000000.0" start="0.1"/>
    <Float64 name="horizontal_velocity_integral_limit" valueReference="208" description="Limit of the horizontal velocity integrators (room for the tether&apos;s steady pull over uav_mass) [I_max]" causality="parameter" variability="tunable" declaredType="m/s2" min="0.0" max="1000000.0" start="10.0"/>
    <Float64 name="vertical_velocity_proportional_gain" valueReference="209" description="Vertical acceleration per m/s of velocity error [K_p]" causality="parameter" variability="tunable" declaredType="1/s" min="0.0" max="1000000.0" start="8.0"/>
    <Float64 name="vertical_velocity_integral_gain" valueReference="210" description="Vertical acceleration per metre of integrated velocity error [K_i]" causality="parameter" variability="tunable" declaredType="1/s2" min="0.0" max="1000000.0" start="4.0"/>
    <Float64 name="vertical_velocity_derivative_gain" valueReference="211" description="Vertical acceleration per m/s2 of measured (low-passed) acceleration, subtracted [K_d]" causality="parameter" variability="tunable" min="0.0" max="1000000.0" start="0.0"/>
    <Float64 name="vertical_velocity_integral_limit" valueReference="212" description="Limit of the vertical velocity integrator [I_max]" causality="parameter" variability="tunable" declaredType="m/s2" min="0.0" max="1000000.0" start="10.0"/>
    <Float64 name="velocity_derivative_cutoff" valueReference="213" description="Cutoff of the first-order low-pass on the velocity derivative [f_c]" causality="parameter" variability="tunable" declaredType="Hz" min="0.001" max="10000.0" start="5.0"/>
    <Float64 name="tilt_max" valueReference="214" description="Largest tilt of the attitude setpoint [theta_max]" causality="parameter" variability="tunable" declaredType="rad" min="0.0" max="1.5" start="0.6108652381980153"/>
    <Float64 name="force_feedforward_x" valueReference="215" description="Expected external force on the UAV besides gravity, world x (e.g. the tether&apos;s static pull; 0: the integrators take it up) [F_ff]" causality="parameter" variability="tunable" declaredType="N" min="-100000.0" max="100000.0" start="0.0"/>
    <Float64 name="force_feedforward_y" valueReference="216" description="Expected external force, world y (up)" causality="parameter" variability="tunable" declaredType="N" min="-100000.0" max="100000.0" start="0.0"/>
    <Float64 name="force_feedforward_z" valueReference="217" description="Expected external force, world z" causality="parameter" variability="tunable" declaredType="N" min="-100000.0" max="100000.0" start="0.0"/>
    <Float64 name="roll_pitch_attitude_gain" valueReference="218" description="Roll and pitch rate setpoint per radian of attitude error [K_rp]" causality="parameter" variability="tunable" declaredType="1/s" min="0.0" max="1000000.0" start="6.5"/>
    <Float64 name="yaw_attitude_gain" valueReference="219" description="Yaw rate setpoint per radian of yaw error [K_yaw]" causality="parameter" variability="tunable" declaredType="1/s" min="0.0" max="1000000.0" start="2.8"/>
    <Float64 name="roll_pitch_rate_max" valueReference="220" description="Largest roll and pitch rate setpoint" causality="parameter" variability="tunable" declaredType="rad/s" min="0.0" max="10000.0" start="3.5"/>
    <Float64 name="yaw_rate_max" valueReference="221" description="Largest yaw rate setpoint" causality="parameter" variability="tunable" declaredType="rad/s" min="0.0" max="10000.0" start="1.5"/>
    <Float64 name="roll_pitch_rate_proportional_gain" valueReference="222" description="Roll and pitch torque per rad/s of rate error [K_p]" causality="parameter" variability="tunable" declaredType="N.m.s/rad" min="0.0" max="1000000.0" start="1.5"/>
    <Float64 name="roll_pitch_rate_integral_gain" valueReference="223" description="Roll and pitch torque per radian of integrated rate error [K_i]" causality="parameter" variability="tunable" declaredType="N.m/rad" min="0.0" max="1000000.0" start="3.0"/>
    <Float64 name="roll_pitch_rate_derivative_gain" valueReference="224" description="Roll and pitch torque per rad/s2 of measured (low-passed) angular acceleration, subtracted [K_d]" causality="parameter" variability="tunable" declaredType="N.m.s2/rad" min="0.0" max="1000000.0" start="0.02"/>
    <Float64 name="roll_pitch_rate_integral_limit" valueReference="225" description="Limit of the roll and pitch rate integrators [I_max]" causality="parameter" variability="tunable" declaredType="N.m" min="0.0" max="1000000.0" start="6.0"/>
    <Float64 name="yaw_rate_proportional_gain" valueReference="226" description="Yaw torque per rad/s of yaw rate error [K_p]" causality="parameter" variability="tunable" declaredType="N.m.s/rad" min="0.0" max="1000000.0" start="0.7"/>
    <Float64 name="yaw_rate_integral_gain" valueReference="227" description="Yaw torque per radian of integrated yaw rate error [K_i]" causality="parameter" variability="tunable" declaredType="N.m/rad" min="0.0" max="1000000.0" start="0.3"/>
    <Float64 name="yaw_rate_derivative_gain" valueReference="228" description="Yaw torque per rad/s2 of measured (low-passed) yaw acceleration, subtracted [K_d]" causality="parameter" variability="tunable" declaredType="N.m.s2/rad" min="0.0" max="1000000.0" start="0.0"/>
    <Float64 name="yaw_rate_integral_limit" valueReference="229" description="Limit of the yaw rate integrator [I_max]" causality="parameter" variability="tunable" declaredType="N.m" min="0.0" max="1000000.0" start="1.0"/>
    <Float64 name="rate_derivative_cutoff" valueReference="230" description="Cutoff of the first-order low-pass on the rate derivative [f_c]" causality="parameter" variability="tunable" declaredType="Hz" min="0.001" max="10000.0" start="20.0"/>
    <Float64 name="uav_mass" valueReference="231" description="UAV mass the thrust is computed for (TetheredUAV.uav_mass) [m]" causality="parameter" variability="fixed" declaredType="kg" min="0.0" max="10000.0" start="5.8"/>
    <Float64 name="gravity" valueReference="232" description="Gravitational acceleration (TetheredUAV.gravity) [g]" causality="parameter" variability="fixed" declaredType="m/s2" min="0.0" max="100.0" start="9.81"/>
    <Float64 name="lift_coefficient" valueReference="233" description="Rotor thrust per squared speed, T_i = k_T Omega_i^2 (TetheredUAV.lift_coefficient, k1) [k_T]" causality="parameter" variability="fixed" declaredType="N.s2" min="1e-9" max="1.0" start="6.134e-5"/>
    <Float64 name="yaw_torque_coefficient" valueReference="234" description="Rotor torque per squared speed, Q_i = k_Q Omega_i^2 (TetheredUAV.yaw_torque_coefficient) [k_Q]" causality="parameter" variability="fixed" declaredType="N.m.s2" min="1e-12" max="1.0" start="1.32e-6"/>
    <Float64 name="arm_length" valueReference="235" description="Centre of mass to rotor axis of the quad X (TetheredUAV.arm_length) [L]" causality="parameter" variability="fixed" declaredType="m" min="0.001" max="10.0" start="0.33"/>
    <Float64 name="rotor_speed_min" valueReference="236" description="Lowest rotor speed commanded [Omega_min]" causality="parameter" variability="fixed" declaredType="rad/s" min="0.0" max="100000.0" start="100.0"/>
    <Float64 name="rotor_speed_max" valueReference="237" description="Highest rotor speed commanded [Omega_max]" causality="parameter" variability="fixed" declaredType="rad/s" min="0.0" max="100000.0" start="1000.0"/>
    <Float64 name="initial_rotor_speed" valueReference="238" description="Rotor speed put out until the first command is released at t_1 (TetheredUAV&apos;s static state uses the rotor speeds it is given)" causality="parameter" variability="fixed" declaredType="rad/s" min="0.0" max="100000.0" start="482.0"/>
    <Float64 name="sample_period" valueReference="239" description="Sample period; a command is applied one sample after its sample [T_s]" causality="parameter" variability="fixed" declaredType="s" min="0.0" max="1000.0" start="0.01"/>
    <Int32 name="integrator_start" valueReference="240" description="Where the velocity integrators start at the first sample. 1 = command: the velocity integrators start at what the command in force makes (bumpless: a UAV in equilibrium stays); 2 = zero: the velocity integrators start at 0" causality="parameter" variability="fixed" min="1" max="2" start="1"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="101" dependencies=""/>
    <Output valueReference="102" dependencies=""/>
    <Output valueReference="103" dependencies=""/>
    <Output valueReference="104" dependencies=""/>
    <Output valueReference="105" dependencies=""/>
    <Output valueReference="106" dependencies=""/>
    <Output valueReference="107" dependencies=""/>
    <InitialUnknown valueReference="101" dependencies="233 236 237 238" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="102" dependencies="233 236 237 238" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="103" dependencies="233 236 237 238" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="104" dependencies="233 236 237 238" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="105" dependencies="233 236 237 238" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="106" dependencies="233 236 237 238" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="107" dependencies="233 236 237 238" dependenciesKind="dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
