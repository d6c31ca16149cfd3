//! # Rotors that see the air (issue 26, docs/model.md §16)
//!
//! Pure functions of the rotor's geometry, its speed and the air velocity through its disc, and
//! the one interface the UAV models call:
//!
//! - [`set`]: [`RotorSet`], the four rotors built from the parameters: eq (16) (`rotor_model` = 1)
//!   or blade-element momentum theory (`rotor_model` = 2) per rotor, in body axes, and the
//!   once-per-run report of stall and windmill states ([`RotorEvents`]);
//! - [`bemt`]: blade-element momentum theory with uniform inflow, axial and edgewise flow:
//!   thrust, torque, H-force (docs/model.md §16.1–16.2);
//! - [`inflow`]: the momentum side in every working state, including the empirical vortex-ring
//!   curve (docs/model.md §16.3);
//! - [`calibration`]: the collective pitch that reproduces eq (16)'s thrust (docs/model.md §16.4);
//! - [`motor`]: the first-order motor lag with an optional acceleration limit (docs/model.md §16.5).
//!
//! The point-mass UAV (`uav_dynamics` = 1) takes its lift from [`RotorSet`] when `rotor_model` = 2
//! (`crate::loads::uav_loads_in`); the motor lag's law ([`MotorLag`]) is every model's: the rigid
//! body's rotor speeds and the planar models' (`crate::motors`, docs/model.md §16.8).
//! - [`set`]: the one interface the UAV asks its rotors through: eq (16) or blade-element per rotor
//!   in body axes (docs/model.md §15.2, §16).

pub mod bemt;
pub mod calibration;
pub mod inflow;
pub mod motor;
pub mod set;

#[cfg(test)]
mod set_tests;
#[cfg(test)]
mod solver_tests;
#[cfg(test)]
mod tests;

pub use bemt::{rotor_loads, DiscFlow, DiscLoads};
pub use calibration::{calibrate_pitch, paper_hover_rotor, BladeDesign, SMALL_UAV_BLADE};
pub use inflow::WorkingState;
pub use motor::MotorLag;
pub use set::{RotorEvent, RotorEvents, RotorFlow, RotorLoads, RotorSet};

pub use crate::params::rotor_geometry::{RotorGeometry, BLADE_PITCH_RANGE};
