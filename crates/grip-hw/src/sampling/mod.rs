//! The sampling circuits of paper section 4.2.

pub mod gaussian;
pub mod weight_unit;
