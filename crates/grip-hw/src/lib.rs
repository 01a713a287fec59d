//! # grip-hw
//!
//! rust-hdl circuits of the GRIP accelerator. Every block implements a definition of `grip-model`
//! bit for bit and counts as verified only when its emitted Verilog, run in Verilator or Icarus on
//! vectors the model writes, matches the model (see `tests/`).

pub mod accelerator;
pub mod cosim;
pub mod emit;
pub mod flow;
pub mod prim;
pub mod raster_core;
pub mod sampling;
pub mod sim;
pub mod testkit;
