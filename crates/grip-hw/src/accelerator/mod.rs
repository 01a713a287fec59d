//! The accelerator: the raster cores and sampling circuits under one controller, with its host
//! interface (register map, AXI4-Lite slave, AXI4-Stream load and trace ports).

pub mod box_union;
pub mod regmap;
pub mod regs;
pub mod top;
