//! # tethered-uav-fmu
//!
//! The tethered-quadrotor model of *Vibration Response Analysis of a Tethered Unmanned Aerial Vehicle
//! System under Transient Wind Field* (2024) as a pure Rust library ([`model`]) and as an FMI 2.0
//! Co-Simulation FMU ([`fmi2`]).

#![deny(missing_docs)]

pub mod fmi2;
pub mod model;
