//! PLACEHOLDER: the static equilibrium of the continuous cable (spec §3), replaced by the real one.
