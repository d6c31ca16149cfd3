//! The FMI 2.0 Co-Simulation shell over [`crate::model`].
