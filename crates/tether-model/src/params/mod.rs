//! Physical constants and model choices, with their allowed ranges.
//!
//! Every field is in SI units. The defaults are the paper's Table 1 (base case) with the choices of
//! `docs/model.md`. [`PARAMETERS`] is the one table that describes each parameter (name, paper
//! symbol, unit, range, default, description) and [`INPUTS`] the one that describes each input;
//! the FMU's variable table, the command line and the validation all read them, so nothing about a
//! parameter or an input is written twice.
//!
//! - [`choices`]: the selectors (tether model, drag laws, integrator, gust, wind, turbulence);
//! - [`presets`]: the operating point and the ready-made cases;
//! - [`rotor_geometry`]: the blade-element rotor's geometry and its check as a whole;
//! - [`spec`]: what describes one parameter ([`ParamSpec`], [`ParamKind`]);
//! - [`table`]: the parameter table [`PARAMETERS`];
//! - [`inputs`]: the input table [`INPUTS`] and the check of an operating point;
//! - [`error`]: [`ParamError`], a value out of range;
//! - [`fix`]: [`Fix`], a change of settings that a refusal offers;
//! - [`validate`]: the checks of a whole parameter set.

pub mod choices;
pub mod error;
pub mod fix;
pub mod inputs;
pub mod presets;
pub mod rotor_geometry;
pub mod spec;
pub mod table;
mod validate;

pub use choices::{
    CableDragLaw, GustMode, IntegratorKind, RotorModel, TetherKind, TurbulenceSpectrum,
    UavDragProjection, UavDynamics, WindProfile,
};
pub use error::ParamError;
pub use fix::{fixes_text, Fix, Refusal, Relation, Setting, ALL_ROTOR_SPEEDS};
pub use inputs::{
    input_spec, validate_operating_point, InputSpec, INPUTS, ROTOR_SPEED_RANGE, WIND_SPEED_RANGE,
};
pub use presets::{OperatingPoint, Preset};
pub use rotor_geometry::RotorGeometry;
pub use spec::{ParamKind, ParamSpec};
pub use table::{param_spec, PARAMETERS};

/// All parameters of the tethered-UAV system. Construct with [`Parameters::default`] (Table 1) or a
/// [`Preset`], change fields, then call [`Parameters::validate`].
#[derive(Debug, Clone, PartialEq)]
pub struct Parameters {
    /// Cable length l in the static reference configuration (m). Table 1: 200 m.
    pub cable_length: f64,
    /// Cable diameter d (m). Table 1: 0.0034 m.
    pub cable_diameter: f64,
    /// Cable mass per unit length ρ (kg/m). Table 1: 0.0125 kg/m.
    pub cable_linear_density: f64,
    /// Cable elastic modulus E (Pa); the axial stiffness is EA = E·πd²/4. Table 1: 1.867e9 Pa.
    pub cable_elastic_modulus: f64,
    /// Cable normal drag coefficient C_dn (eq 7). Table 1: 1.2.
    pub cable_normal_drag_coefficient: f64,
    /// Cable tangential drag coefficient C_dt (eq 6). The paper neglects it: 0 by default.
    pub cable_tangential_drag_coefficient: f64,
    /// Air density ρ_f (kg/m³). Table 1: 1.29.
    pub air_density: f64,
    /// UAV mass m (kg). Table 1: 5.8 kg.
    pub uav_mass: f64,
    /// Rotor lift coefficient k1 (N·s²/rad²): hover thrust of one rotor is k1·Ω² (eq 16). Table 1: 6.134e-5.
    pub lift_coefficient: f64,
    /// Projected area A of one propeller (m²) (eq 16). Table 1: 0.129 m².
    pub propeller_area: f64,
    /// UAV drag area C_D (m²), eq (14) read as C_D·S (docs/model.md §10.4). Table 1: 0.064.
    pub uav_drag_area: f64,
    /// UAV pitch angle φ (rad); lift acts along (sin φ, cos φ). Table 1: 5°.
    pub pitch_angle: f64,
    /// Gravitational acceleration g (m/s²). Not given by the paper: 9.81.
    pub gravity: f64,
    /// Gust amplitude V_A (m/s), eq (26). Base case: 6 m/s.
    pub gust_amplitude: f64,
    /// Gust period (duration) T (s), eq (26). Base case: 6 s.
    pub gust_period: f64,
    /// Time at which the gust pulse starts (s). V = mean wind before it.
    pub gust_start: f64,
    /// Single pulse or periodic gust.
    pub gust_mode: GustMode,
    /// Which tether model to integrate.
    pub tether_model: TetherKind,
    /// Cable normal-drag law of the Galerkin model (the lumped model always uses the exact law).
    pub cable_drag_law: CableDragLaw,
    /// Projection of the UAV drag velocity.
    pub uav_drag_projection: UavDragProjection,
    /// Galerkin modes per direction n (the paper: 2; converged: ≥ 8, docs/model.md §5.6).
    pub galerkin_modes: usize,
    /// Gauss–Legendre points for the Galerkin integrals along the cable (docs/model.md §5.2: 96).
    pub galerkin_quadrature_points: usize,
    /// Number of lumped-mass segments.
    pub lumped_segments: usize,
    /// Internal axial damping c of the lumped cable in N·s (MoorDyn's BA): damping force = c · (strain
    /// rate) while a segment is stretched. Default 10 N·s: the damping ratio of the highest
    /// (node-against-node) axial mode is ζ_N = c / (L0 √(EA ρ)) — 0.07 at N = 20, 0.27 at N = 80 for
    /// Table 1 — while the physical axial (tip-mass) mode at 0.57 Hz gets ζ ≈ c ω / (2 EA) ≈ 0.001, i.e.
    /// it is lightly damped. The highest mode has ω_max = 2 N √(EA/ρ) / l (932 rad/s at N = 80), and
    /// with ζ_N < 1 RK4 at dt = 0.0025 s stays stable up to N = 80 (ω_max dt = 2.33 < 2.8).
    pub lumped_axial_damping: f64,
    /// Whether the ground (y = 0) supports the lumped cable.
    pub ground_contact: bool,
    /// Ground penalty stiffness k_g per unit cable length (N/m²); MoorDyn's kBot = k_g / d. Default
    /// 3000 N/m²: the resting cable sinks ρg/k_g = 41 µm, and the vertical contact frequency
    /// √(k_g/ρ) = 490 rad/s (independent of N) gives ω dt = 1.2 at the default step.
    pub ground_stiffness: f64,
    /// Ground penalty damping c_g per unit cable length (N·s/m²); MoorDyn's cBot = c_g / d. Default
    /// 10 N·s/m²: contact damping ratio c_g / (2 √(k_g ρ)) = 0.82, so touch-downs do not bounce and the
    /// contact eigenvalues stay inside RK4's stability region at dt = 0.0025 s (a heavily overdamped
    /// contact, e.g. 30 N·s/m², has a real eigenvalue −c_g/ρ = −2400 1/s, unstable at that step).
    pub ground_damping: f64,
    /// Fixed internal integration step Δt (s). The paper: 0.0025 s.
    pub solver_step: f64,
    /// Accept a static state with the cable or UAV below the anchor (paper-fidelity studies).
    pub allow_unphysical_statics: bool,
    /// Law of the mean wind over the height (docs/model.md §14.1).
    pub wind_profile: WindProfile,
    /// Power-law shear exponent α (docs/model.md §14.1): 0 (default) is the paper's uniform wind.
    pub wind_shear_exponent: f64,
    /// Height z_ref above the anchor at which `wind_speed` is the mean wind (m). Default 10 m.
    pub wind_reference_height: f64,
    /// Roughness length z0 of the log law (m). Default 0.03 m (open flat terrain).
    pub wind_roughness_length: f64,
    /// Turbulence intensity I = σ_u / |V̄_ref| (docs/model.md §14.3). Default 0: no turbulence.
    pub turbulence_intensity: f64,
    /// Longitudinal turbulence length scale L_u (m); the vertical one is L_u / 2. Default 150 m.
    pub turbulence_length_scale: f64,
    /// Seed of the turbulence's random numbers.
    pub turbulence_seed: u64,
    /// σ_w / σ_u. Default 0.5.
    pub turbulence_vertical_ratio: f64,
    /// Period Δ of the turbulence's time grid (s). Default 0.05 s.
    pub turbulence_sample_period: f64,
    /// The turbulence spectrum (docs/model.md §14.6). Default Dryden.
    pub turbulence_spectrum: TurbulenceSpectrum,
    /// The time integrator (docs/model.md §7). Default: automatic.
    pub integrator: IntegratorKind,
    /// Relative tolerance of the adaptive integrators' local error (docs/model.md §7.4); the
    /// absolute tolerance of a state value is the same number in its own unit (m, m/s).
    pub relative_tolerance: f64,
    /// Point mass with fixed attitude (the paper, default) or rigid body (docs/model.md §15).
    pub uav_dynamics: UavDynamics,
    /// Principal moment of inertia about body x (kg·m², docs/model.md §15.3).
    pub inertia_xx: f64,
    /// Principal moment of inertia about body y (kg·m²).
    pub inertia_yy: f64,
    /// Principal moment of inertia about body z (kg·m²).
    pub inertia_zz: f64,
    /// Centre of mass to rotor axis (m, docs/model.md §15.2).
    pub arm_length: f64,
    /// Rotor reaction torque coefficient k_Q: Q_i = k_Q Ω_i² (N·m·s²).
    pub yaw_torque_coefficient: f64,
    /// Tether attachment point from the centre of mass, body x (forward) (m).
    pub tether_attachment_offset_x: f64,
    /// Tether attachment point from the centre of mass, body y (right) (m).
    pub tether_attachment_offset_y: f64,
    /// Tether attachment point from the centre of mass, body z (down) (m).
    pub tether_attachment_offset_z: f64,
    /// How each rotor's thrust and torque are computed (docs/model.md §16). Default: eq (16).
    pub rotor_model: RotorModel,
    /// Rotor radius R (m) of the blade-element rotor. Default √(A/π) = 0.20264 m, the radius of
    /// Table 1's propeller area A (a 16-inch propeller).
    pub rotor_radius: f64,
    /// Number of blades N_b. Default 2.
    pub blade_count: usize,
    /// Blade chord c (m), constant along the span. Default 0.03 m (solidity σ = 0.094).
    pub blade_chord: f64,
    /// Collective pitch θ_75 at ¾ radius (rad). Default: calibrated so that the blade-element
    /// rotor gives eq (16)'s thrust at the base case's static state (docs/model.md §16.4).
    pub blade_pitch: f64,
    /// Linear blade twist θ_tw (rad), tip minus root. Default −0.3 rad (washout).
    pub blade_twist: f64,
    /// Section lift-curve slope a (1/rad). Default 5.7.
    pub lift_curve_slope: f64,
    /// Section profile drag coefficient C_d0. Default 0.03.
    pub profile_drag_coefficient: f64,
    /// Motor time constant τ (s) of the first-order lag from the rotor speed command to the
    /// actual speed; 0 (default) = the speed is the input, as before issue 26.
    pub motor_time_constant: f64,
    /// Motor acceleration limit α_max (rad/s²); 0 (default) = unlimited.
    pub motor_max_acceleration: f64,
    /// Horizontal direction ψ_g (rad) of the gust relative to the mean wind, measured like
    /// `wind_direction` (from +x towards +z): the gust blows towards ψ_w + ψ_g (docs/model.md
    /// §15.5). 0 (default) = along the mean wind, the paper's gust; π/2 = a crosswind gust. Other
    /// than 0 (with a gust) only on the rigid body.
    pub gust_direction: f64,
}

/// Default of `relative_tolerance`, also the FMU's default-experiment tolerance.
pub const DEFAULT_RELATIVE_TOLERANCE: f64 = 1e-4;

/// Default `rotor_radius`: √(A/π) for Table 1's A = 0.129 m² (docs/model.md §16.4).
pub const DEFAULT_ROTOR_RADIUS: f64 = 0.2026375466632702;

/// Default `blade_pitch` (rad): the collective at which the default blade-element rotor at the
/// paper's 482 rad/s gives eq (16)'s thrust at the base case's static state (5 m/s through the disc
/// pitched by φ = 5°), found by `rotor::calibration::calibrate_pitch` and checked by C110
/// (docs/model.md §16.4).
pub const DEFAULT_BLADE_PITCH: f64 = 0.2134305555725762;

impl Default for Parameters {
    /// The paper's Table 1 with the choices of docs/model.md.
    fn default() -> Self {
        Parameters {
            cable_length: 200.0,
            cable_diameter: 0.0034,
            cable_linear_density: 0.0125,
            cable_elastic_modulus: 1.867e9,
            cable_normal_drag_coefficient: 1.2,
            cable_tangential_drag_coefficient: 0.0,
            air_density: 1.29,
            uav_mass: 5.8,
            lift_coefficient: 6.134e-5,
            propeller_area: 0.129,
            uav_drag_area: 0.064,
            pitch_angle: 5.0_f64.to_radians(),
            gravity: 9.81,
            gust_amplitude: 6.0,
            gust_period: 6.0,
            gust_start: 0.0,
            gust_mode: GustMode::Single,
            tether_model: TetherKind::Lumped,
            cable_drag_law: CableDragLaw::Paper,
            uav_drag_projection: UavDragProjection::Consistent,
            galerkin_modes: 2,
            galerkin_quadrature_points: 96,
            lumped_segments: 20,
            lumped_axial_damping: 10.0,
            ground_contact: true,
            ground_stiffness: 3000.0,
            ground_damping: 10.0,
            solver_step: 0.0025,
            allow_unphysical_statics: false,
            wind_profile: WindProfile::Power,
            wind_shear_exponent: 0.0,
            wind_reference_height: 10.0,
            wind_roughness_length: 0.03,
            turbulence_intensity: 0.0,
            turbulence_length_scale: 150.0,
            turbulence_seed: 1,
            turbulence_vertical_ratio: 0.5,
            turbulence_sample_period: 0.05,
            turbulence_spectrum: TurbulenceSpectrum::Dryden,
            integrator: IntegratorKind::Automatic,
            relative_tolerance: DEFAULT_RELATIVE_TOLERANCE,
            uav_dynamics: UavDynamics::PointMass,
            // QuadrotorMassModel::paper (docs/model.md §15.3), rounded as printed there
            inertia_xx: 0.078,
            inertia_yy: 0.078,
            inertia_zz: 0.13875,
            // uav::PAPER_ARM_LENGTH (docs/model.md §15.2; spatial/tests.rs checks they agree)
            arm_length: 0.33,
            yaw_torque_coefficient: 1.32e-6,
            tether_attachment_offset_x: 0.0,
            tether_attachment_offset_y: 0.0,
            tether_attachment_offset_z: 0.0,
            rotor_model: RotorModel::MomentumEq16,
            rotor_radius: DEFAULT_ROTOR_RADIUS,
            blade_count: 2,
            blade_chord: 0.03,
            blade_pitch: DEFAULT_BLADE_PITCH,
            blade_twist: -0.3,
            lift_curve_slope: 5.7,
            profile_drag_coefficient: 0.03,
            motor_time_constant: 0.0,
            motor_max_acceleration: 0.0,
            gust_direction: 0.0,
        }
    }
}

impl Parameters {
    /// Cable cross-section area πd²/4 (m²).
    pub fn cable_area(&self) -> f64 {
        std::f64::consts::PI * self.cable_diameter * self.cable_diameter / 4.0
    }

    /// Cable axial stiffness EA (N).
    pub fn axial_stiffness(&self) -> f64 {
        self.cable_elastic_modulus * self.cable_area()
    }

    /// Cable weight ρ g l (N).
    pub fn cable_weight(&self) -> f64 {
        self.cable_linear_density * self.gravity * self.cable_length
    }

    /// UAV weight m g (N).
    pub fn uav_weight(&self) -> f64 {
        self.uav_mass * self.gravity
    }
}

#[cfg(test)]
mod tests;
