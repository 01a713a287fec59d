//! The raster core of paper section 4.1 (figure 2), block by block.

pub mod camera_point;
pub mod core;
pub mod depth_buffer;
pub mod depth_divider;
pub mod mul_q16;
pub mod pose_rot;
pub mod pose_seq;
pub mod precompute_slot;
pub mod reciprocal;
pub mod sincos;
pub mod traversal;
pub mod triangle_setup;
pub mod vertex_unit;
pub mod walker;
