<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="TetheredUAV" instantiationToken="{755a297a-7ada-ae8a-386c-d977c4a05c0b}" description="Tethered quadrotor UAV in transient wind: lumped-mass or Galerkin tether, 1-cos gust" version="0.1.0" generationTool="tethered-uav-fmu 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="TetheredUAV" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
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
    <Unit name="kg">
      <BaseUnit kg="1"/>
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
  <DefaultExperiment startTime="0.0" stopTime="120.0" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="wind_speed" valueReference="1" description="Horizontal wind before the built-in gust is added (V bar)" causality="input" variability="continuous" unit="m/s" min="-200.0" max="200.0" start="5.0"/>
    <Float64 name="rotor_speed_1" valueReference="2" description="Speed of rotor 1 (Omega_1, eq 16)" causality="input" variability="continuous" unit="rad/s" min="0.0" max="100000.0" start="482.0"/>
    <Float64 name="rotor_speed_2" valueReference="3" description="Speed of rotor 2 (Omega_2, eq 16)" causality="input" variability="continuous" unit="rad/s" min="0.0" max="100000.0" start="482.0"/>
    <Float64 name="rotor_speed_3" valueReference="4" description="Speed of rotor 3 (Omega_3, eq 16)" causality="input" variability="continuous" unit="rad/s" min="0.0" max="100000.0" start="482.0"/>
    <Float64 name="rotor_speed_4" valueReference="5" description="Speed of rotor 4 (Omega_4, eq 16)" causality="input" variability="continuous" unit="rad/s" min="0.0" max="100000.0" start="482.0"/>
    <Float64 name="top_tension" valueReference="101" description="Cable force on the UAV |T(l)| (force method)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="bottom_tension" valueReference="102" description="Cable force on the anchor |T(0)|" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="uav_tangential_displacement" valueReference="103" description="UAV displacement along the static top tangent, u1(l)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="uav_normal_displacement" valueReference="104" description="UAV displacement along the static top normal, u2(l)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="uav_x" valueReference="105" description="UAV horizontal position relative to the anchor (downwind positive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="uav_y" valueReference="106" description="UAV height relative to the anchor" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="uav_vx" valueReference="107" description="UAV horizontal velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="uav_vy" valueReference="108" description="UAV vertical velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="lift" valueReference="109" description="Total rotor lift F_L (eq 16)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="uav_drag" valueReference="110" description="Signed UAV drag F_D along the body axis (eq 14)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="total_wind_speed" valueReference="111" description="Total horizontal wind V(t) = wind_speed + gust (eq 26)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="cable_on_ground_length" valueReference="112" description="Length of cable resting on the ground (0 for Galerkin)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="cable_lowest_height" valueReference="113" description="Height of the lowest cable point relative to the anchor" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Boolean name="cable_slack" valueReference="114" description="Whether some part of the cable carries no tension" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="min_axial_force" valueReference="115" description="Smallest axial force along the cable" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="cable_length" valueReference="201" description="Cable length in the static reference configuration [l (Table 1)]" causality="parameter" variability="fixed" unit="m" min="0.0" max="100000.0" start="200.0"/>
    <Float64 name="cable_diameter" valueReference="202" description="Cable diameter [d (Table 1)]" causality="parameter" variability="fixed" unit="m" min="0.0" max="1.0" start="0.0034"/>
    <Float64 name="cable_linear_density" valueReference="203" description="Cable mass per unit length [rho (Table 1)]" causality="parameter" variability="fixed" unit="kg/m" min="0.0" max="1000.0" start="0.0125"/>
    <Float64 name="cable_elastic_modulus" valueReference="204" description="Cable elastic modulus; EA = E*pi*d^2/4 [E (Table 1)]" causality="parameter" variability="fixed" unit="Pa" min="0.0" max="10000000000000.0" start="1867000000.0"/>
    <Float64 name="cable_normal_drag_coefficient" valueReference="205" description="Cable normal drag coefficient [C_dn (eq 7)]" causality="parameter" variability="fixed" min="0.0" max="10.0" start="1.2"/>
    <Float64 name="cable_tangential_drag_coefficient" valueReference="206" description="Cable tangential drag coefficient (the paper neglects it) [C_dt (eq 6)]" causality="parameter" variability="fixed" min="0.0" max="10.0" start="0.0"/>
    <Float64 name="air_density" valueReference="207" description="Air density [rho_f (Table 1)]" causality="parameter" variability="fixed" unit="kg/m3" min="0.0" max="100.0" start="1.29"/>
    <Float64 name="uav_mass" valueReference="208" description="UAV mass [m (Table 1)]" causality="parameter" variability="fixed" unit="kg" min="0.0" max="100000.0" start="5.8"/>
    <Float64 name="lift_coefficient" valueReference="209" description="Rotor lift coefficient: hover thrust of one rotor is k_1*Omega^2 [k_1 (eq 16)]" causality="parameter" variability="fixed" unit="N.s2" min="0.0" max="1.0" start="6.134e-5"/>
    <Float64 name="propeller_area" valueReference="210" description="Projected area of one propeller [A (eq 16)]" causality="parameter" variability="fixed" unit="m2" min="0.0" max="100.0" start="0.129"/>
    <Float64 name="uav_drag_area" valueReference="211" description="UAV drag area C_D*S [C_D (eq 14)]" causality="parameter" variability="fixed" unit="m2" min="0.0" max="100.0" start="0.064"/>
    <Float64 name="pitch_angle" valueReference="212" description="UAV pitch angle; lift along (sin phi, cos phi) [phi (Table 1)]" causality="parameter" variability="fixed" unit="rad" min="-1.4" max="1.4" start="0.08726646259971647"/>
    <Float64 name="gravity" valueReference="213" description="Gravitational acceleration [g]" causality="parameter" variability="fixed" unit="m/s2" min="0.0" max="100.0" start="9.81"/>
    <Float64 name="gust_amplitude" valueReference="214" description="Gust amplitude of the 1-cos pulse [V_A (eq 26)]" causality="parameter" variability="tunable" unit="m/s" min="-100.0" max="100.0" start="6.0"/>
    <Float64 name="gust_period" valueReference="215" description="Gust period (pulse duration) [T (eq 26)]" causality="parameter" variability="tunable" unit="s" min="0.0" max="1000000.0" start="6.0"/>
    <Float64 name="gust_start" valueReference="216" description="Time at which the gust pulse starts" causality="parameter" variability="tunable" unit="s" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    <Int32 name="gust_mode" valueReference="217" description="Single pulse or periodic gust. 1 = single: one 1-cos pulse; 2 = periodic: the pulse repeated with period T" causality="parameter" variability="tunable" min="1" max="2" start="1"/>
    <Int32 name="tether_model" valueReference="218" description="Tether model. 1 = lumped: lumped-mass segments with ground contact; 2 = galerkin: the paper&apos;s Galerkin model (no ground, no slack)" causality="parameter" variability="fixed" min="1" max="2" start="1"/>
    <Int32 name="cable_drag_law" valueReference="219" description="Cable normal-drag law of the Galerkin model. 1 = paper: eq (7) as printed: deformed angle, force along e2; 2 = reference: eq (7) with the reference angle theta0; 3 = exact: Morison drag normal to the deformed cable" causality="parameter" variability="fixed" min="1" max="3" start="1"/>
    <Int32 name="uav_drag_projection" valueReference="220" description="Projection of the UAV drag velocity. 1 = consistent: body axis of eqs (12)-(13); 2 = paper: eq (15) as printed" causality="parameter" variability="fixed" min="1" max="2" start="1"/>
    <Int32 name="galerkin_modes" valueReference="221" description="Galerkin modes per direction (paper: 2; converged: &gt;= 8)" causality="parameter" variability="fixed" min="1" max="64" start="2"/>
    <Int32 name="galerkin_quadrature_points" valueReference="222" description="Gauss-Legendre points along the cable for the Galerkin integrals" causality="parameter" variability="fixed" min="8" max="1024" start="96"/>
    <Int32 name="lumped_segments" valueReference="223" description="Number of lumped-mass cable segments" causality="parameter" variability="fixed" min="2" max="2000" start="20"/>
    <Float64 name="lumped_axial_damping" valueReference="224" description="Internal axial damping of the lumped cable (force per unit strain rate, MoorDyn&apos;s BA); highest-mode damping ratio c/(L0*sqrt(EA*rho))" causality="parameter" variability="fixed" unit="N.s" min="0.0" max="1000000000.0" start="10.0"/>
    <Boolean name="ground_contact" valueReference="225" description="Whether the ground supports the lumped cable" causality="parameter" variability="fixed" start="true"/>
    <Float64 name="ground_stiffness" valueReference="226" description="Ground penalty stiffness per unit cable length (the lumped model refuses sqrt(k/rho)*solver_step &gt; 2.8)" causality="parameter" variability="fixed" unit="N/m2" min="0.0" max="1000000000.0" start="3000.0"/>
    <Float64 name="ground_damping" valueReference="227" description="Ground penalty damping per unit cable length (the lumped model refuses c/rho*solver_step &gt; 2.8)" causality="parameter" variability="fixed" unit="N.s/m2" min="0.0" max="1000000000.0" start="10.0"/>
    <Float64 name="solver_step" valueReference="228" description="Fixed internal integration step; both tether models refuse a step beyond the RK4 stability limit of their fastest rate, naming the largest allowed [dt]" causality="parameter" variability="fixed" unit="s" min="0.0" max="10.0" start="0.0025"/>
    <Boolean name="allow_unphysical_statics" valueReference="229" description="Accept a static state with the cable or UAV below the anchor" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="static_top_tension" valueReference="301" description="Static top tension P(l)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N"/>
    <Float64 name="static_top_angle" valueReference="302" description="Static top angle theta0(l) above +x" causality="calculatedParameter" variability="fixed" initial="calculated" unit="rad"/>
    <Float64 name="static_bottom_tension" valueReference="303" description="Static bottom tension P(0)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="N"/>
    <Float64 name="static_bottom_angle" valueReference="304" description="Static anchor angle theta0(0) above +x" causality="calculatedParameter" variability="fixed" initial="calculated" unit="rad"/>
    <Float64 name="static_uav_x" valueReference="305" description="Static UAV position x_l" causality="calculatedParameter" variability="fixed" initial="calculated" unit="m"/>
    <Float64 name="static_uav_y" valueReference="306" description="Static UAV height y_l" causality="calculatedParameter" variability="fixed" initial="calculated" unit="m"/>
    <Float64 name="static_lowest_height" valueReference="307" description="Static height of the lowest cable point" causality="calculatedParameter" variability="fixed" initial="calculated" unit="m"/>
    <Float64 name="static_lowest_s" valueReference="308" description="Arc length of the static lowest cable point" causality="calculatedParameter" variability="fixed" initial="calculated" unit="m"/>
    <Float64 name="static_on_ground_length" valueReference="309" description="Static cable length resting on the ground" causality="calculatedParameter" variability="fixed" initial="calculated" unit="m"/>
    <Boolean name="static_physical" valueReference="310" description="Whether the static state is physical (cable and UAV not below the anchor)" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <UInt64 name="cable_points" valueReference="401" description="Number of points of the cable-shape outputs cable_x, cable_y, equally spaced in reference arc length from the anchor to the UAV (lumped: lumped_segments + 1 gives exactly the nodes)" causality="structuralParameter" variability="fixed" min="2" max="100001" start="21"/>
    <Float64 name="cable_x" valueReference="501" description="Cable shape: horizontal position x of each of the cable_points points, from the anchor (first, 0) to the UAV (last)" causality="output" variability="continuous" unit="m">
      <Dimension valueReference="401"/>
    </Float64>
    <Float64 name="cable_y" valueReference="502" description="Cable shape: height y of each of the cable_points points, from the anchor (first, 0) to the UAV (last)" causality="output" variability="continuous" unit="m">
      <Dimension valueReference="401"/>
    </Float64>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="101" dependencies="1 2 3 4 5" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="102" dependencies="1 2 3 4 5" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="103" dependencies=""/>
    <Output valueReference="104" dependencies=""/>
    <Output valueReference="105" dependencies=""/>
    <Output valueReference="106" dependencies=""/>
    <Output valueReference="107" dependencies=""/>
    <Output valueReference="108" dependencies=""/>
    <Output valueReference="109" dependencies="1 2 3 4 5" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="110" dependencies="1" dependenciesKind="dependent"/>
    <Output valueReference="111" dependencies="1" dependenciesKind="dependent"/>
    <Output valueReference="112" dependencies=""/>
    <Output valueReference="113" dependencies=""/>
    <Output valueReference="114" dependencies=""/>
    <Output valueReference="115" dependencies=""/>
    <Output valueReference="501" dependencies=""/>
    <Output valueReference="502" dependencies=""/>
    <InitialUnknown valueReference="101" dependencies="1 2 3 4 5 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 225 226" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="102" dependencies="1 2 3 4 5 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 225 226" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="103" dependencies="1 2 3 4 5 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 225 226" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="104" dependencies="1 2 3 4 5 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 225 226" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="105" dependencies="1 2 3 4 5 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 225 226" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="106" dependencies="1 2 3 4 5 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 225 226" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="107" dependencies="1 2 3 4 5 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 225 226" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="108" dependencies="1 2 3 4 5 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 225 226" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="109" dependencies="1 2 3 4 5 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 225 226" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="110" dependencies="1 2 3 4 5 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 225 226" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="111" dependencies="1 2 3 4 5 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 225 226" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="112" dependencies="1 2 3 4 5 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 225 226" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="113" dependencies="1 2 3 4 5 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 225 226" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="114" dependencies="1 2 3 4 5 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 225 226" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="115" dependencies="1 2 3 4 5 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 225 226" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="301" dependencies="1 2 3 4 5 201 202 203 204 205 206 207 208 209 210 211 212 213 218 219 220 221 222 223 225 226" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="302" dependencies="1 2 3 4 5 201 202 203 204 205 206 207 208 209 210 211 212 213 218 219 220 221 222 223 225 226" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="303" dependencies="1 2 3 4 5 201 202 203 204 205 206 207 208 209 210 211 212 213 218 219 220 221 222 223 225 226" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="304" dependencies="1 2 3 4 5 201 202 203 204 205 206 207 208 209 210 211 212 213 218 219 220 221 222 223 225 226" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="305" dependencies="1 2 3 4 5 201 202 203 204 205 206 207 208 209 210 211 212 213 218 219 220 221 222 223 225 226" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="306" dependencies="1 2 3 4 5 201 202 203 204 205 206 207 208 209 210 211 212 213 218 219 220 221 222 223 225 226" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="307" dependencies="1 2 3 4 5 201 202 203 204 205 206 207 208 209 210 211 212 213 218 219 220 221 222 223 225 226" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="308" dependencies="1 2 3 4 5 201 202 203 204 205 206 207 208 209 210 211 212 213 218 219 220 221 222 223 225 226" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="309" dependencies="1 2 3 4 5 201 202 203 204 205 206 207 208 209 210 211 212 213 218 219 220 221 222 223 225 226" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="310" dependencies="1 2 3 4 5 201 202 203 204 205 206 207 208 209 210 211 212 213 218 219 220 221 222 223 225 226" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="501" dependencies="1 2 3 4 5 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 225 226" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="502" dependencies="1 2 3 4 5 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 225 226" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
