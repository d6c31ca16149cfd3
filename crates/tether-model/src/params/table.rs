//! The table of every parameter, built with one macro per value type.

use super::choices::*;
use super::inputs::{WIND_DIRECTION_RANGE, WIND_SPEED_RANGE};
use super::spec::{ParamKind, ParamSpec};

macro_rules! real {
    ($name:ident, $sym:expr, $unit:expr, $min:expr, $excl:expr, $max:expr, $tun:expr, $desc:expr) => {
        ParamSpec {
            name: stringify!($name),
            symbol: $sym,
            kind: ParamKind::Real { unit: $unit },
            min: $min,
            max: $max,
            min_exclusive: $excl,
            tunable: $tun,
            description: $desc,
            get: |p| p.$name,
            set: |p, v| p.$name = v,
        }
    };
}

macro_rules! integer {
    ($name:ident, $min:expr, $max:expr, $desc:expr) => {
        ParamSpec {
            name: stringify!($name),
            symbol: "",
            kind: ParamKind::Integer,
            min: $min,
            max: $max,
            min_exclusive: false,
            tunable: false,
            description: $desc,
            get: |p| p.$name as f64,
            set: |p, v| p.$name = v as usize,
        }
    };
}

macro_rules! boolean {
    ($name:ident, $desc:expr) => {
        ParamSpec {
            name: stringify!($name),
            symbol: "",
            kind: ParamKind::Boolean,
            min: 0.0,
            max: 1.0,
            min_exclusive: false,
            tunable: false,
            description: $desc,
            get: |p| if p.$name { 1.0 } else { 0.0 },
            set: |p, v| p.$name = v != 0.0,
        }
    };
}

macro_rules! selector {
    ($name:ident, $type:expr, $items:expr, $tun:expr, $from:ident, $desc:expr) => {
        selector!($name, $type, $items, 1, $tun, $from, $desc)
    };
    ($name:ident, $type:expr, $items:expr, $first:expr, $tun:expr, $from:ident, $desc:expr) => {
        ParamSpec {
            name: stringify!($name),
            symbol: "",
            kind: ParamKind::Selector {
                type_name: $type,
                items: $items,
                first: $first,
            },
            min: $first as f64,
            max: ($first + $items.len() as i64 - 1) as f64,
            min_exclusive: false,
            tunable: $tun,
            description: $desc,
            get: |p| p.$name as i64 as f64,
            set: |p, v| p.$name = $from(v),
        }
    };
}

/// The table of all parameters, in the order the FMU lists them.
#[rustfmt::skip]
pub static PARAMETERS: &[ParamSpec] = &[
    real!(cable_length, "l (Table 1)", "m", 0.0, true, 1e5, false, "Cable length in the static reference configuration"),
    real!(cable_diameter, "d (Table 1)", "m", 0.0, true, 1.0, false, "Cable diameter"),
    real!(cable_linear_density, "rho (Table 1)", "kg/m", 0.0, true, 1e3, false, "Cable mass per unit length"),
    real!(cable_elastic_modulus, "E (Table 1)", "Pa", 0.0, true, 1e13, false, "Cable elastic modulus; EA = E*pi*d^2/4"),
    real!(cable_normal_drag_coefficient, "C_dn (eq 7)", "1", 0.0, false, 10.0, false, "Cable normal drag coefficient"),
    real!(cable_tangential_drag_coefficient, "C_dt (eq 6)", "1", 0.0, false, 10.0, false, "Cable tangential drag coefficient (the paper neglects it)"),
    real!(air_density, "rho_f (Table 1)", "kg/m3", 0.0, true, 100.0, false, "Air density"),
    real!(uav_mass, "m (Table 1)", "kg", 0.0, true, 1e5, false, "UAV mass"),
    real!(lift_coefficient, "k_1 (eq 16)", "N.s2", 0.0, true, 1.0, false, "Rotor lift coefficient: hover thrust of one rotor is k_1*Omega^2"),
    real!(propeller_area, "A (eq 16)", "m2", 0.0, true, 100.0, false, "Projected area of one propeller"),
    real!(uav_drag_area, "C_D (eq 14)", "m2", 0.0, false, 100.0, false, "UAV drag area C_D*S"),
    real!(pitch_angle, "phi (Table 1)", "rad", -1.4, false, 1.4, false, "UAV pitch angle; lift along (sin phi, cos phi)"),
    real!(gravity, "g", "m/s2", 0.0, false, 100.0, false, "Gravitational acceleration"),
    real!(gust_amplitude, "V_A (eq 26)", "m/s", WIND_SPEED_RANGE.0, false, WIND_SPEED_RANGE.1, true, "Gust amplitude of the 1-cos pulse"),
    real!(gust_period, "T (eq 26)", "s", 0.0, true, 1e6, true, "Gust period (pulse duration); with a non-zero amplitude and integrator = rk4 at least 20 solver steps, with the adaptive integrators (which shorten their steps to 1/20 of it while the gust blows) at least 1 ms; shorter gusts are refused"),
    real!(gust_start, "", "s", -1e9, false, 1e9, true, "Time at which the gust pulse starts"),
    selector!(gust_mode, "GustMode", GUST_ITEMS, true, gust_from, "Single pulse or periodic gust"),
    selector!(tether_model, "TetherModel", TETHER_ITEMS, false, tether_from, "Tether model"),
    selector!(cable_drag_law, "CableDragLaw", DRAG_LAW_ITEMS, false, drag_law_from, "Cable normal-drag law of the Galerkin model"),
    selector!(uav_drag_projection, "UavDragProjection", PROJECTION_ITEMS, false, projection_from, "Projection of the UAV drag velocity"),
    integer!(galerkin_modes, 1.0, 64.0, "Galerkin modes per direction (paper: 2; converged: >= 8)"),
    integer!(galerkin_quadrature_points, 8.0, 1024.0, "Gauss-Legendre points along the cable for the Galerkin integrals"),
    integer!(lumped_segments, 2.0, 2000.0, "Number of lumped-mass cable segments"),
    real!(lumped_axial_damping, "", "N.s", 0.0, false, 1e9, false, "Internal axial damping of the lumped cable (force per unit strain rate, MoorDyn's BA); highest-mode damping ratio c/(L0*sqrt(EA*rho))"),
    boolean!(ground_contact, "Whether the ground supports the lumped cable"),
    real!(ground_stiffness, "", "N/m2", 0.0, false, 1e9, false, "Ground penalty stiffness per unit cable length (with integrator = rk4 the lumped model refuses sqrt(k/rho)*solver_step > 2.8)"),
    real!(ground_damping, "", "N.s/m2", 0.0, false, 1e9, false, "Ground penalty damping per unit cable length (with integrator = rk4 the lumped model refuses c/rho*solver_step > 2.8)"),
    real!(solver_step, "dt", "s", 0.0, true, 10.0, false, "Fixed internal integration step of integrator = rk4, where both tether models refuse a step beyond the RK4 stability limit of their fastest rate, naming the largest allowed; the first step the adaptive integrators try"),
    boolean!(allow_unphysical_statics, "Accept a static state with the cable or UAV below the anchor (never a lumped UAV on the ground with ground_contact)"),
    selector!(wind_profile, "WindProfile", WIND_PROFILE_ITEMS, 1, false, wind_profile_from, "Law of the mean wind over the height (docs/model.md section 14.1)"),
    real!(wind_shear_exponent, "alpha", "1", 0.0, false, 1.0, false, "Power-law shear exponent: wind at height z is wind_speed*(z/wind_reference_height)^alpha; 0 = uniform"),
    real!(wind_reference_height, "z_ref", "m", 0.0, true, 1e4, false, "Height above the anchor at which wind_speed is the mean wind"),
    real!(wind_roughness_length, "z_0", "m", 0.0, true, 10.0, false, "Roughness length of the log law (with wind_profile = log it must be below wind_reference_height)"),
    real!(turbulence_intensity, "I", "1", 0.0, false, 2.0, false, "Turbulence intensity sigma_u/|wind_speed| at the start; 0 = no turbulence"),
    real!(turbulence_length_scale, "L_u", "m", 1.0, false, 1e5, false, "Longitudinal length scale of the turbulence spectrum; vertical L_w = L_u/2; also the coherence decay length between heights (at least 1 m: the height channels are L_u/4 apart)"),
    ParamSpec {
        name: "turbulence_seed",
        symbol: "",
        kind: ParamKind::Integer,
        min: 0.0,
        max: 2147483647.0,
        min_exclusive: false,
        tunable: false,
        description: "Seed of the turbulence's random numbers (the same seed gives the same wind on every platform)",
        get: |p| p.turbulence_seed as f64,
        set: |p, v| p.turbulence_seed = v as u64,
    },
    real!(turbulence_vertical_ratio, "sigma_w/sigma_u", "1", 0.0, false, 2.0, false, "Standard deviation of the vertical turbulence relative to the longitudinal one"),
    real!(turbulence_sample_period, "Delta", "s", 1e-3, false, 10.0, false, "Period of the turbulence's own time grid (independent of the communication step); at least 1 ms (the samples are generated from t = 0) and at most L_u/(20*|wind_speed|)"),
    selector!(integrator, "Integrator", INTEGRATOR_ITEMS, 0, false, integrator_from, "Time integrator; with rk4 solver_step is the fixed step, with the adaptive ones the first step tried"),
    real!(relative_tolerance, "", "1", 1e-12, false, 1e-2, false, "Relative local-error tolerance of the adaptive integrators (absolute: the same number in each state value's unit)"),
    selector!(turbulence_spectrum, "TurbulenceSpectrum", TURBULENCE_SPECTRUM_ITEMS, 1, false, turbulence_spectrum_from, "Spectrum of the turbulence (docs/model.md sections 14.3 and 14.6)"),
    selector!(uav_dynamics, "UavDynamics", UAV_DYNAMICS_ITEMS, false, uav_dynamics_from, "UAV dynamics: the paper's point mass with fixed attitude in the plane, or a rigid body on the 3-D lumped tether (docs/model.md section 15)"),
    real!(inertia_xx, "I_xx", "kg.m2", 0.0, true, 1e6, false, "Principal moment of inertia about body x (forward), rigid body only; no moment above the sum of the other two"),
    real!(inertia_yy, "I_yy", "kg.m2", 0.0, true, 1e6, false, "Principal moment of inertia about body y (right), rigid body only"),
    real!(inertia_zz, "I_zz", "kg.m2", 0.0, true, 1e6, false, "Principal moment of inertia about body z (down), rigid body only"),
    real!(arm_length, "L", "m", 0.0, true, 10.0, false, "Centre of mass to rotor axis (PX4 quad X layout), rigid body only"),
    real!(yaw_torque_coefficient, "k_Q", "N.m.s2", 0.0, false, 1.0, false, "Rotor reaction torque coefficient: Q_i = k_Q*Omega_i^2, rigid body only"),
    real!(tether_attachment_offset_x, "d_x", "m", -10.0, false, 10.0, false, "Tether attachment point from the centre of mass along body x (forward), rigid body only"),
    real!(tether_attachment_offset_y, "d_y", "m", -10.0, false, 10.0, false, "Tether attachment point from the centre of mass along body y (right), rigid body only"),
    real!(tether_attachment_offset_z, "d_z", "m", -10.0, false, 10.0, false, "Tether attachment point from the centre of mass along body z (down), rigid body only"),
    selector!(rotor_model, "RotorModel", ROTOR_MODEL_ITEMS, false, rotor_model_from, "Rotor thrust and torque model (docs/model.md section 16)"),
    real!(rotor_radius, "R", "m", 0.0, true, 10.0, false, "Rotor radius of the blade-element rotor (rotor_model = blade_element)"),
    integer!(blade_count, 1.0, 12.0, "Number of blades per rotor (rotor_model = blade_element); solidity blade_count*blade_chord/(pi*rotor_radius) < 1"),
    real!(blade_chord, "c", "m", 0.0, true, 10.0, false, "Blade chord, constant along the span (rotor_model = blade_element)"),
    real!(blade_pitch, "theta_75", "rad", -0.5, false, 0.5, false, "Collective pitch at 3/4 radius (rotor_model = blade_element); default calibrated to eq (16) at the base case's static state; beyond +-0.5 rad the blade is stalled"),
    real!(blade_twist, "theta_tw", "rad", -0.8, false, 0.8, false, "Linear blade twist, tip minus root (rotor_model = blade_element)"),
    real!(lift_curve_slope, "a", "1/rad", 0.0, true, 7.0, false, "Blade section lift-curve slope (rotor_model = blade_element; thin-airfoil theory: 2 pi)"),
    real!(profile_drag_coefficient, "C_d0", "1", 0.0, false, 0.5, false, "Blade section profile drag coefficient (rotor_model = blade_element)"),
    real!(motor_time_constant, "tau_m", "s", 0.0, false, 10.0, false, "Time constant of the motors' first-order lag from the rotor speed command (the rotor_speed inputs) to the actual speed (rotor_speed_actual outputs); 0 = instantaneous; > 0 makes the four actual speeds states of every model, the point mass on either tether and the rigid body (docs/model.md sections 16.5, 16.8)"),
    real!(motor_max_acceleration, "alpha_max", "rad/s2", 0.0, false, 1e9, false, "Acceleration limit of the lagging motors (needs motor_time_constant > 0): the actual speed ramps at this rate while the lag asks for more; 0 = unlimited"),
    real!(gust_direction, "psi_g", "rad", WIND_DIRECTION_RANGE.0, false, WIND_DIRECTION_RANGE.1, true, "Horizontal direction of the gust relative to the mean wind, from +x towards +z like wind_direction (0 = along the mean wind, the paper; pi/2 = a crosswind gust); other than 0 with a gust only with uav_dynamics = 2 (docs/model.md section 15.5)"),
];

/// Looks a parameter's description up by name.
pub fn param_spec(name: &str) -> Option<&'static ParamSpec> {
    PARAMETERS.iter().find(|s| s.name == name)
}
