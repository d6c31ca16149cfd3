<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TetheredUAV" guid="{c1281fba-3dac-87e9-306d-15abadcff644}" description="Tethered quadrotor UAV in transient wind: lumped-mass or Galerkin tether, 1-cos gust" version="0.1.0" generationTool="tethered-uav-fmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="TetheredUAV" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="1/rad">
      <BaseUnit rad="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s2">
      <BaseUnit kg="1" m="2" rad="-2"/>
    </Unit>
    <Unit name="N.s">
      <BaseUnit kg="1" m="1" s="-1"/>
    </Unit>
    <Unit name="N.s/m2">
      <BaseUnit kg="1" m="-1" s="-1"/>
    </Unit>
    <Unit name="N.s2">
      <BaseUnit kg="1" m="1" rad="-2"/>
    </Unit>
    <Unit name="N/m2">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg/m">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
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
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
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
  <DefaultExperiment startTime="0.0" stopTime="120.0" tolerance="0.0001" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="wind_speed" valueReference="1" description="Mean horizontal wind at wind_reference_height, before the gust and the turbulence are added (V bar)" causality="input" variability="continuous">
      <Real unit="m/s" min="-100.0" max="100.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="rotor_speed_1" valueReference="2" description="Speed of rotor 1 (Omega_1, eq 16)" causality="input" variability="continuous">
      <Real unit="rad/s" min="0.0" max="3000.0" start="482.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="rotor_speed_2" valueReference="3" description="Speed of rotor 2 (Omega_2, eq 16)" causality="input" variability="continuous">
      <Real unit="rad/s" min="0.0" max="3000.0" start="482.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="rotor_speed_3" valueReference="4" description="Speed of rotor 3 (Omega_3, eq 16)" causality="input" variability="continuous">
      <Real unit="rad/s" min="0.0" max="3000.0" start="482.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="rotor_speed_4" valueReference="5" description="Speed of rotor 4 (Omega_4, eq 16)" causality="input" variability="continuous">
      <Real unit="rad/s" min="0.0" max="3000.0" start="482.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="vertical_wind_speed" valueReference="6" description="Vertical wind added to the field at every height (up positive; docs/model.md section 14.4)" causality="input" variability="continuous">
      <Real unit="m/s" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="wind_direction" valueReference="7" description="Horizontal direction the mean wind, gust and shear blow towards, from +x towards +z (0 = along x, the paper; the gust turned further by gust_direction); other than 0 only with uav_dynamics = rigid_body (docs/model.md section 17.1)" causality="input" variability="continuous">
      <Real unit="rad" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="top_tension" valueReference="101" description="Cable force on the UAV |T(l)| (force method)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="bottom_tension" valueReference="102" description="Cable force on the anchor |T(0)|" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="uav_tangential_displacement" valueReference="103" description="UAV displacement along the static top tangent, u1(l)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="uav_normal_displacement" valueReference="104" description="UAV displacement along the static top normal, u2(l)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="uav_x" valueReference="105" description="UAV horizontal position relative to the anchor (downwind positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="uav_y" valueReference="106" description="UAV height relative to the anchor" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="uav_vx" valueReference="107" description="UAV horizontal velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="uav_vy" valueReference="108" description="UAV vertical velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="lift" valueReference="109" description="Total rotor lift F_L (eq 16)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="uav_drag" valueReference="110" description="Signed UAV drag F_D along the body axis (eq 14)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="total_wind_speed" valueReference="111" description="Horizontal wind at the UAV: wind_speed times the shear profile at its height, plus the gust (eq 26) and the turbulence (docs/model.md section 14)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="cable_on_ground_length" valueReference="112" description="Length of cable resting on the ground (0 for Galerkin)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="cable_lowest_height" valueReference="113" description="Height of the lowest cable point relative to the anchor" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="cable_slack" valueReference="114" description="Whether some part of the cable carries no tension" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="min_axial_force" valueReference="115" description="Smallest axial force along the cable" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="uav_vertical_wind" valueReference="116" description="Vertical wind at the UAV: vertical_wind_speed plus the vertical turbulence (up positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="uav_z" valueReference="117" description="UAV position across the paper&apos;s plane, along z = x cross y (world frame, docs/vehicle-interface.md)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="uav_vz" valueReference="118" description="UAV velocity along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="uav_qw" valueReference="119" description="UAV attitude quaternion (body FRD to navigation NED = (x, z, -y)), scalar part" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="uav_qx" valueReference="120" description="UAV attitude quaternion, x part" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="uav_qy" valueReference="121" description="UAV attitude quaternion, y part" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="uav_qz" valueReference="122" description="UAV attitude quaternion, z part" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="uav_roll" valueReference="123" description="UAV roll (Z-Y-X Tait-Bryan angles of the attitude)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="uav_pitch" valueReference="124" description="UAV pitch (the trim: -pitch_angle)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="uav_yaw" valueReference="125" description="UAV yaw, from +x towards +z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="uav_roll_rate" valueReference="126" description="UAV body rate p about body x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="uav_pitch_rate" valueReference="127" description="UAV body rate q about body y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="uav_yaw_rate" valueReference="128" description="UAV body rate r about body z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="uav_ax" valueReference="129" description="UAV acceleration along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="uav_ay" valueReference="130" description="UAV acceleration along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="uav_az" valueReference="131" description="UAV acceleration along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="top_tension_x" valueReference="132" description="Cable force on the UAV along x (force method)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="top_tension_y" valueReference="133" description="Cable force on the UAV along y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="top_tension_z" valueReference="134" description="Cable force on the UAV along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="wind_x" valueReference="135" description="Wind at the UAV along x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="wind_y" valueReference="136" description="Wind at the UAV along y (= uav_vertical_wind)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="wind_z" valueReference="137" description="Wind at the UAV along z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="rotor_thrust_1" valueReference="138" description="Thrust of rotor 1 (front right), eq (16) in the wind at the UAV" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="rotor_thrust_2" valueReference="139" description="Thrust of rotor 2 (rear left)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="rotor_thrust_3" valueReference="140" description="Thrust of rotor 3 (front left)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="rotor_thrust_4" valueReference="141" description="Thrust of rotor 4 (rear right)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="rotor_torque_1" valueReference="142" description="Aerodynamic torque of rotor 1, yaw_torque_coefficient*Omega_1^2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="rotor_torque_2" valueReference="143" description="Aerodynamic torque of rotor 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="rotor_torque_3" valueReference="144" description="Aerodynamic torque of rotor 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="rotor_torque_4" valueReference="145" description="Aerodynamic torque of rotor 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="rotor_inflow_ratio_1" valueReference="146" description="Inflow ratio of rotor 1 (eq 16: the hover value v_h/(Omega R), R = sqrt(propeller_area/pi))" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="rotor_inflow_ratio_2" valueReference="147" description="Inflow ratio of rotor 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="rotor_inflow_ratio_3" valueReference="148" description="Inflow ratio of rotor 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="rotor_inflow_ratio_4" valueReference="149" description="Inflow ratio of rotor 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="rotor_h_force_1" valueReference="150" description="In-plane H-force of rotor 1 (0 with eq 16)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="rotor_h_force_2" valueReference="151" description="In-plane H-force of rotor 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="rotor_h_force_3" valueReference="152" description="In-plane H-force of rotor 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="rotor_h_force_4" valueReference="153" description="In-plane H-force of rotor 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="rotor_speed_actual_1" valueReference="154" description="Actual speed of rotor 1: the input without motor lag, the motor&apos;s state with motor_time_constant &gt; 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="rotor_speed_actual_2" valueReference="155" description="Actual speed of rotor 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="rotor_speed_actual_3" valueReference="156" description="Actual speed of rotor 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="rotor_speed_actual_4" valueReference="157" description="Actual speed of rotor 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="aerodynamic_power" valueReference="158" description="Aerodynamic power of the four rotors, sum of Q_i*Omega_i" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="cable_length" valueReference="201" description="Cable length in the static reference configuration [l (Table 1)]" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" max="100000.0" start="200.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="cable_diameter" valueReference="202" description="Cable diameter [d (Table 1)]" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" max="1.0" start="0.0034"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="cable_linear_density" valueReference="203" description="Cable mass per unit length [rho (Table 1)]" causality="parameter" variability="fixed">
      <Real unit="kg/m" min="0.0" max="1000.0" start="0.0125"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="cable_elastic_modulus" valueReference="204" description="Cable elastic modulus; EA = E*pi*d^2/4 [E (Table 1)]" causality="parameter" variability="fixed">
      <Real unit="Pa" min="0.0" max="10000000000000.0" start="1867000000.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="cable_normal_drag_coefficient" valueReference="205" description="Cable normal drag coefficient [C_dn (eq 7)]" causality="parameter" variability="fixed">
      <Real min="0.0" max="10.0" start="1.2"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="cable_tangential_drag_coefficient" valueReference="206" description="Cable tangential drag coefficient (the paper neglects it) [C_dt (eq 6)]" causality="parameter" variability="fixed">
      <Real min="0.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="air_density" valueReference="207" description="Air density [rho_f (Table 1)]" causality="parameter" variability="fixed">
      <Real unit="kg/m3" min="0.0" max="100.0" start="1.29"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="uav_mass" valueReference="208" description="UAV mass [m (Table 1)]" causality="parameter" variability="fixed">
      <Real unit="kg" min="0.0" max="100000.0" start="5.8"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="lift_coefficient" valueReference="209" description="Rotor lift coefficient: hover thrust of one rotor is k_1*Omega^2 [k_1 (eq 16)]" causality="parameter" variability="fixed">
      <Real unit="N.s2" min="0.0" max="1.0" start="6.134e-5"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="propeller_area" valueReference="210" description="Projected area of one propeller [A (eq 16)]" causality="parameter" variability="fixed">
      <Real unit="m2" min="0.0" max="100.0" start="0.129"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="uav_drag_area" valueReference="211" description="UAV drag area C_D*S [C_D (eq 14)]" causality="parameter" variability="fixed">
      <Real unit="m2" min="0.0" max="100.0" start="0.064"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="pitch_angle" valueReference="212" description="UAV pitch angle; lift along (sin phi, cos phi) [phi (Table 1)]" causality="parameter" variability="fixed">
      <Real unit="rad" min="-1.4" max="1.4" start="0.08726646259971647"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="gravity" valueReference="213" description="Gravitational acceleration [g]" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="0.0" max="100.0" start="9.81"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="gust_amplitude" valueReference="214" description="Gust amplitude of the 1-cos pulse [V_A (eq 26)]" causality="parameter" variability="tunable">
      <Real unit="m/s" min="-100.0" max="100.0" start="6.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="gust_period" valueReference="215" description="Gust period (pulse duration); with a non-zero amplitude and integrator = rk4 at least 20 solver steps, with the adaptive integrators (which shorten their steps to 1/20 of it while the gust blows) at least 1 ms; shorter gusts are refused [T (eq 26)]" causality="parameter" variability="tunable">
      <Real unit="s" min="0.0" max="1000000.0" start="6.0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="gust_start" valueReference="216" description="Time at which the gust pulse starts" causality="parameter" variability="tunable">
      <Real unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="gust_mode" valueReference="217" description="Single pulse or periodic gust. 1 = single: one 1-cos pulse; 2 = periodic: the pulse repeated with period T" causality="parameter" variability="tunable">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="tether_model" valueReference="218" description="Tether model. 1 = lumped: lumped-mass segments with ground contact; 2 = galerkin: the paper&apos;s Galerkin model (no ground, no slack)" causality="parameter" variability="fixed">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="cable_drag_law" valueReference="219" description="Cable normal-drag law of the Galerkin model. 1 = paper: eq (7) as printed: deformed angle, force along e2; 2 = reference: eq (7) with the reference angle theta0; 3 = exact: Morison drag normal to the deformed cable" causality="parameter" variability="fixed">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="uav_drag_projection" valueReference="220" description="Projection of the UAV drag velocity. 1 = consistent: body axis of eqs (12)-(13); 2 = paper: eq (15) as printed" causality="parameter" variability="fixed">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="galerkin_modes" valueReference="221" description="Galerkin modes per direction (paper: 2; converged: &gt;= 8)" causality="parameter" variability="fixed">
      <Integer min="1" max="64" start="2"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="galerkin_quadrature_points" valueReference="222" description="Gauss-Legendre points along the cable for the Galerkin integrals" causality="parameter" variability="fixed">
      <Integer min="8" max="1024" start="96"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="lumped_segments" valueReference="223" description="Number of lumped-mass cable segments" causality="parameter" variability="fixed">
      <Integer min="2" max="2000" start="20"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="lumped_axial_damping" valueReference="224" description="Internal axial damping of the lumped cable (force per unit strain rate, MoorDyn&apos;s BA); highest-mode damping ratio c/(L0*sqrt(EA*rho))" causality="parameter" variability="fixed">
      <Real unit="N.s" min="0.0" max="1000000000.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="ground_contact" valueReference="225" description="Whether the ground supports the lumped cable" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="ground_stiffness" valueReference="226" description="Ground penalty stiffness per unit cable length (with integrator = rk4 the lumped model refuses sqrt(k/rho)*solver_step &gt; 2.8)" causality="parameter" variability="fixed">
      <Real unit="N/m2" min="0.0" max="1000000000.0" start="3000.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="ground_damping" valueReference="227" description="Ground penalty damping per unit cable length (with integrator = rk4 the lumped model refuses c/rho*solver_step &gt; 2.8)" causality="parameter" variability="fixed">
      <Real unit="N.s/m2" min="0.0" max="1000000000.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="solver_step" valueReference="228" description="Fixed internal integration step of integrator = rk4, where both tether models refuse a step beyond the RK4 stability limit of their fastest rate, naming the largest allowed; the first step the adaptive integrators try [dt]" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" max="10.0" start="0.0025"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="allow_unphysical_statics" valueReference="229" description="Accept a static state with the cable or UAV below the anchor (never a lumped UAV on the ground with ground_contact)" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="wind_profile" valueReference="230" description="Law of the mean wind over the height (docs/model.md section 14.1). 1 = power: power law (z/z_ref)^alpha; 2 = log: log law ln(z/z0)/ln(z_ref/z0)" causality="parameter" variability="fixed">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="wind_shear_exponent" valueReference="231" description="Power-law shear exponent: wind at height z is wind_speed*(z/wind_reference_height)^alpha; 0 = uniform [alpha]" causality="parameter" variability="fixed">
      <Real min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="wind_reference_height" valueReference="232" description="Height above the anchor at which wind_speed is the mean wind [z_ref]" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" max="10000.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="wind_roughness_length" valueReference="233" description="Roughness length of the log law (with wind_profile = log it must be below wind_reference_height) [z_0]" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" max="10.0" start="0.03"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="turbulence_intensity" valueReference="234" description="Turbulence intensity sigma_u/|wind_speed| at the start; 0 = no turbulence [I]" causality="parameter" variability="fixed">
      <Real min="0.0" max="2.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="turbulence_length_scale" valueReference="235" description="Longitudinal length scale of the turbulence spectrum; vertical L_w = L_u/2; also the coherence decay length between heights (at least 1 m: the height channels are L_u/4 apart) [L_u]" causality="parameter" variability="fixed">
      <Real unit="m" min="1.0" max="100000.0" start="150.0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="turbulence_seed" valueReference="236" description="Seed of the turbulence&apos;s random numbers (the same seed gives the same wind on every platform)" causality="parameter" variability="fixed">
      <Integer min="0" max="2147483647" start="1"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="turbulence_vertical_ratio" valueReference="237" description="Standard deviation of the vertical turbulence relative to the longitudinal one [sigma_w/sigma_u]" causality="parameter" variability="fixed">
      <Real min="0.0" max="2.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="turbulence_sample_period" valueReference="238" description="Period of the turbulence&apos;s own time grid (independent of the communication step); at least 1 ms (the samples are generated from t = 0) and at most L_u/(20*|wind_speed|) [Delta]" causality="parameter" variability="fixed">
      <Real unit="s" min="0.001" max="10.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="integrator" valueReference="239" description="Time integrator; with rk4 solver_step is the fixed step, with the adaptive ones the first step tried. 0 = automatic: esdirk for the Galerkin model, bdf2 for the lumped one (esdirk under turbulence), with the accuracy contract: the axial forces in the error test, RK4 steps for communication steps within RK4&apos;s stable step; 1 = rk4: classical RK4 at the fixed step solver_step; 2 = dopri5: Dormand-Prince 5(4), explicit, adaptive step; 3 = trbdf2: TR-BDF2, implicit, adaptive step (lumped model only); 4 = esdirk: ESDIRK4(3)6L[2]SA, implicit, fourth order, adaptive step; 5 = bdf2: variable-step BDF2, implicit, one stage per step, adaptive step" causality="parameter" variability="fixed">
      <Integer min="0" max="5" start="0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="relative_tolerance" valueReference="240" description="Relative local-error tolerance of the adaptive integrators (absolute: the same number in each state value&apos;s unit)" causality="parameter" variability="fixed">
      <Real min="1e-12" max="0.01" start="0.0001"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="turbulence_spectrum" valueReference="241" description="Spectrum of the turbulence (docs/model.md sections 14.3 and 14.6). 1 = dryden: Dryden, exact rational filters; 2 = von_karman: von Karman, MIL-HDBK-1797 rational approximations (docs/model.md section 14.6)" causality="parameter" variability="fixed">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="uav_dynamics" valueReference="242" description="UAV dynamics: the paper&apos;s point mass with fixed attitude in the plane, or a rigid body on the 3-D lumped tether (docs/model.md section 15). 1 = point_mass: the paper&apos;s point mass, fixed trim attitude, planar; 2 = rigid_body: 6-degree-of-freedom rigid body on the 3-D lumped tether" causality="parameter" variability="fixed">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="inertia_xx" valueReference="243" description="Principal moment of inertia about body x (forward), rigid body only; no moment above the sum of the other two [I_xx]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.0" max="1000000.0" start="0.078"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="inertia_yy" valueReference="244" description="Principal moment of inertia about body y (right), rigid body only [I_yy]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.0" max="1000000.0" start="0.078"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="inertia_zz" valueReference="245" description="Principal moment of inertia about body z (down), rigid body only [I_zz]" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.0" max="1000000.0" start="0.13875"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="arm_length" valueReference="246" description="Centre of mass to rotor axis (PX4 quad X layout), rigid body only [L]" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" max="10.0" start="0.33"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="yaw_torque_coefficient" valueReference="247" description="Rotor reaction torque coefficient: Q_i = k_Q*Omega_i^2, rigid body only [k_Q]" causality="parameter" variability="fixed">
      <Real unit="N.m.s2" min="0.0" max="1.0" start="1.32e-6"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="tether_attachment_offset_x" valueReference="248" description="Tether attachment point from the centre of mass along body x (forward), rigid body only [d_x]" causality="parameter" variability="fixed">
      <Real unit="m" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="tether_attachment_offset_y" valueReference="249" description="Tether attachment point from the centre of mass along body y (right), rigid body only [d_y]" causality="parameter" variability="fixed">
      <Real unit="m" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="tether_attachment_offset_z" valueReference="250" description="Tether attachment point from the centre of mass along body z (down), rigid body only [d_z]" causality="parameter" variability="fixed">
      <Real unit="m" min="-10.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="rotor_model" valueReference="251" description="Rotor thrust and torque model (docs/model.md section 16). 1 = momentum_eq16: the paper&apos;s eq (16), induced velocity frozen at hover; 2 = blade_element: blade-element momentum theory in the air through each disc (docs/model.md section 16)" causality="parameter" variability="fixed">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="rotor_radius" valueReference="252" description="Rotor radius of the blade-element rotor (rotor_model = blade_element) [R]" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" max="10.0" start="0.2026375466632702"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="blade_count" valueReference="253" description="Number of blades per rotor (rotor_model = blade_element); solidity blade_count*blade_chord/(pi*rotor_radius) &lt; 1" causality="parameter" variability="fixed">
      <Integer min="1" max="12" start="2"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="blade_chord" valueReference="254" description="Blade chord, constant along the span (rotor_model = blade_element) [c]" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" max="10.0" start="0.03"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="blade_pitch" valueReference="255" description="Collective pitch at 3/4 radius (rotor_model = blade_element); default calibrated to eq (16) at the base case&apos;s static state; beyond +-0.5 rad the blade is stalled [theta_75]" causality="parameter" variability="fixed">
      <Real unit="rad" min="-0.5" max="0.5" start="0.2134305555725762"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="blade_twist" valueReference="256" description="Linear blade twist, tip minus root (rotor_model = blade_element) [theta_tw]" causality="parameter" variability="fixed">
      <Real unit="rad" min="-0.8" max="0.8" start="-0.3"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="lift_curve_slope" valueReference="257" description="Blade section lift-curve slope (rotor_model = blade_element; thin-airfoil theory: 2 pi) [a]" causality="parameter" variability="fixed">
      <Real unit="1/rad" min="0.0" max="7.0" start="5.7"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="profile_drag_coefficient" valueReference="258" description="Blade section profile drag coefficient (rotor_model = blade_element) [C_d0]" causality="parameter" variability="fixed">
      <Real min="0.0" max="0.5" start="0.03"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="motor_time_constant" valueReference="259" description="Time constant of the motors&apos; first-order lag from the rotor speed command (the rotor_speed inputs) to the actual speed (rotor_speed_actual outputs); 0 = instantaneous; &gt; 0 makes the four actual speeds states of every model, the point mass on either tether and the rigid body (docs/model.md sections 16.5, 16.8) [tau_m]" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" max="10.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="motor_max_acceleration" valueReference="260" description="Acceleration limit of the lagging motors (needs motor_time_constant &gt; 0): the actual speed ramps at this rate while the lag asks for more; 0 = unlimited [alpha_max]" causality="parameter" variability="fixed">
      <Real unit="rad/s2" min="0.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="gust_direction" valueReference="261" description="Horizontal direction of the gust relative to the mean wind, from +x towards +z like wind_direction (0 = along the mean wind, the paper; pi/2 = a crosswind gust); other than 0 with a gust only with uav_dynamics = 2 (docs/model.md section 15.5) [psi_g]" causality="parameter" variability="tunable">
      <Real unit="rad" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="static_top_tension" valueReference="301" description="Static top tension P(l)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="static_top_angle" valueReference="302" description="Static top angle theta0(l) above +x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="static_bottom_tension" valueReference="303" description="Static bottom tension P(0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="static_bottom_angle" valueReference="304" description="Static anchor angle theta0(0) above +x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="static_uav_x" valueReference="305" description="Static UAV position x_l" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="static_uav_y" valueReference="306" description="Static UAV height y_l" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="static_lowest_height" valueReference="307" description="Static height of the lowest cable point" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="static_lowest_s" valueReference="308" description="Arc length of the static lowest cable point" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="static_on_ground_length" valueReference="309" description="Static cable length resting on the ground" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="static_physical" valueReference="310" description="Whether the static state is physical (cable and UAV not below the anchor)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="static_uav_z" valueReference="311" description="Static UAV position z_l across the paper&apos;s plane (0 unless uav_dynamics = rigid_body with wind_direction other than 0)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="8" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="9" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="17" dependencies="1 6 7" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="18" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies="6" dependenciesKind="dependent"/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="1 7" dependenciesKind="dependent dependent"/>
      <Unknown index="43" dependencies="6" dependenciesKind="dependent"/>
      <Unknown index="44" dependencies="1 7" dependenciesKind="dependent dependent"/>
      <Unknown index="45" dependencies="1 2 6 7" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="1 3 6 7" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="1 4 6 7" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="1 5 6 7" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="2" dependenciesKind="dependent"/>
      <Unknown index="50" dependencies="3" dependenciesKind="dependent"/>
      <Unknown index="51" dependencies="4" dependenciesKind="dependent"/>
      <Unknown index="52" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies="2" dependenciesKind="dependent"/>
      <Unknown index="62" dependencies="3" dependenciesKind="dependent"/>
      <Unknown index="63" dependencies="4" dependenciesKind="dependent"/>
      <Unknown index="64" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="65" dependencies="2 3 4 5" dependenciesKind="dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="8" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="9" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="10" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="11" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="12" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="13" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="14" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="15" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="127" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="128" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="129" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="130" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="131" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="132" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="133" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="134" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="135" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="136" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="137" dependencies="1 2 3 4 5 6 7 66 67 68 69 70 71 72 73 74 75 76 77 78 83 84 85 86 87 88 90 91 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
