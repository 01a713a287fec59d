//! The accelerator: the raster cores and sampling circuits under one controller, with its host
//! interface (register map, AXI4-Lite slave, AXI4-Stream load and trace ports).

pub mod box_union;
pub mod cosim;
pub mod count_select;
pub mod host;
pub mod host_bench;
pub mod launch_key;
pub mod regmap;
pub mod schedule;
pub mod top;

use crate::emit::{share_array_modules, verilog_named};
use rust_hdl::prelude::*;
use top::{Accelerator, AcceleratorConfig};

/// The accelerator's Verilog module.
pub const TOP: &str = "grip_accelerator";
/// The module of each raster core inside it.
pub const CORE_MODULE: &str = crate::raster_core::MODULE;

/// The accelerator for `hw`, connected, out of reset.
pub fn circuit(hw: &AcceleratorConfig) -> Accelerator {
    let mut uut = Accelerator::new(hw);
    uut.aresetn.next = true;
    uut.connect_all();
    uut
}

/// The emitted accelerator: one module per block, the cores sharing one [`CORE_MODULE`].
pub fn verilog(hw: &AcceleratorConfig) -> String {
    let uut = circuit(hw);
    let v = verilog_named(&uut, TOP);
    share_array_modules(&v, &format!("{TOP}__cores"), CORE_MODULE)
        .expect("every core is built alike")
}
