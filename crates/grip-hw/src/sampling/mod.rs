//! The sampling circuits of paper section 4.2.

pub mod diffuser;
pub mod draw_weight;
pub mod gaussian;
pub mod launch_key;
pub mod resampler;
pub mod sorter;
pub mod weight_unit;
