//! # grip-model
//!
//! The pure-Rust reference model of the GRIP generative-stage accelerator: the bit-exact definition
//! of what every circuit computes (fixed point, integer arithmetic) and a float twin of each step
//! that exists only to measure the fixed-point error. Data flows as in the paper's figure 2:
//! [`pose`] -> [`raster`] -> [`edges`] -> [`likelihood`].

pub mod camera;
pub mod compare;
pub mod edges;
pub mod error;
pub mod fixed;
pub mod float_raster;
pub mod frame_scale;
pub mod image_io;
pub mod likelihood;
pub mod mesh;
pub mod metrics;
pub mod pose;
pub mod raster;
pub mod rng;
pub mod sampling;
pub mod scene;
pub mod scenegen;
pub mod shapes;
pub mod stimulus;
pub mod synthetic;
pub mod ycb;

pub use camera::{Camera, CameraQ, Frame};
pub use error::InputError;
pub use likelihood::{Alphas, Counts, Likelihood, Observation, ScoreParams};
pub use mesh::{Mesh, MeshCapacity, MeshQ, MeshUnits};
pub use pose::{Pose, PoseQ};
pub use raster::{Cull, DepthFrame, FixedRenderer, RasterConfig};
