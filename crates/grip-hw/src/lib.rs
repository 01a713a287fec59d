//! # grip-hw
//!
//! rust-hdl circuits of the GRIP accelerator. Every block implements a definition of `grip-model`
//! bit for bit and counts as verified only when its emitted Verilog, run in Verilator or Icarus on
//! vectors the model writes, matches the model.
//!
//! - [`blocks`]: one folder per block of the paper's figure 2, each with its circuit, Verilog
//!   module, co-simulation cases, bench and lint waivers;
//! - [`raster_core`] and [`accelerator`]: the blocks wired together, with their own benches;
//! - [`axi`]: the AXI4-Lite and AXI4-Stream ports as declared interfaces;
//! - [`prim`]: the leaves with hand-written Verilog (DSP products, RAMs);
//! - [`flow`]: what `grip build` writes (RTL, Vivado TCL and XDC, reports, timing, formal);
//!   it depends on the circuits, never on the harness;
//! - [`verify`]: the co-simulation harness (running benches in Verilator and Icarus, lint);
//! - [`tools`]: the external tools, launched from one place.

pub mod accelerator;
pub mod axi;
pub mod blocks;
pub mod construct;
pub mod emit;
pub mod flow;
pub mod prim;
pub mod raster_core;
pub mod sim;
pub mod tools;
pub mod verify;
