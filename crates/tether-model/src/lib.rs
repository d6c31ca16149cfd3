//! # tether-model
//!
//! The physics of the tethered UAV of *Vibration Response Analysis of a Tethered Unmanned Aerial
//! Vehicle System under Transient Wind Field* (2024), independent of FMI and of the command line.
//!
//! ## Layers
//!
//! The top-level modules are layered: each uses only modules of its own layer or of the layers
//! before it, and none forms a cycle with another (`tests/physics/layers/` reads this table and the
//! `crate::`/`super::` paths of `src/` and fails naming any cycle or upward use).
//!
//! 1. quantities: [`numerics`], [`signals`], [`params`] — the block-tridiagonal matrix, the
//!    Dormand–Prince table, RK4's stability limit and the portable libm ([`numerics::math`]); the
//!    inputs and their course over a step; every physical constant and model choice, with the
//!    table that describes them;
//! 2. environment: [`rotor`], [`loads`], [`wind`] — a rotor's thrust, torque and H-force (eq (16)
//!    or blade-element momentum theory behind [`rotor::RotorSet`], docs/model.md §16) with its
//!    motor's lag; gust, rotor lift, UAV and cable drag; the wind field over the height (shear,
//!    seeded turbulence, vertical wind);
//! 3. bodies: [`uav`] — the rigid-body UAV (quaternion attitude, inertia, the X rotor layout and its
//!    mixer, docs/model.md §15);
//! 4. interface: [`system`], [`outputs`] — the one trait every tether model implements, the values
//!    it exchanges and its errors; the table that describes every output;
//! 5. domain: [`validity`] — the ranges, step rules and fixes every model checks against;
//! 6. models: [`statics`], [`galerkin`], [`lumped`], [`spatial`], [`motors`] — the static
//!    equilibrium of the continuous cable (docs/model.md §3) and the trim helper; the paper's
//!    Galerkin model (§4–5); the lumped-mass model with ground contact; the rigid-body UAV on the
//!    3-D lumped tether (§15–16); the planar models with lagging motors, their four rotor speeds
//!    as states (§16.8);
//! 7. integrators: [`integrators`] — RK4 and the adaptive integrators (Dormand–Prince 5(4),
//!    TR-BDF2, …) with the automatic rule, generic over [`TetherSystem`];
//! 8. simulation: [`simulation`] — the integration loop (landing on communication points, checks,
//!    restoring);
//! 9. model switch: [`tether`] — one type over both models, built from the parameters;
//! 10. studies: [`studies`] — whole runs for the benchmarks, the accuracy tests and `tuav`.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod galerkin;
pub mod integrators;
pub mod loads;
pub mod lumped;
pub mod motors;
pub mod numerics;
pub mod outputs;
pub mod params;
pub mod rotor;
pub mod signals;
pub mod simulation;
pub mod spatial;
pub mod statics;
pub mod studies;
pub mod system;
pub mod tether;
pub mod uav;
pub mod validity;
pub mod wind;

pub use outputs::{output_array, output_index, OutputKind, OutputSpec, OUTPUTS, OUTPUT_COUNT};
pub use params::{
    CableDragLaw, Fix, GustMode, InputSpec, IntegratorKind, OperatingPoint, ParamError, ParamKind,
    ParamSpec, Parameters, Preset, Relation, RotorModel, Setting, TetherKind, TurbulenceSpectrum,
    UavDragProjection, UavDynamics, WindProfile, INPUTS, PARAMETERS,
};
pub use signals::InputSignal;
pub use simulation::Simulation;
pub use system::{Inputs, ModelError, Outputs, StaticSummary, TetherSystem};
pub use tether::{build_simulation, AnyTether, TetherSimulation};
