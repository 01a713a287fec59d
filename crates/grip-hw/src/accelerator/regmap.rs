//! The accelerator's register map, defined once in grip-host (its driver shares it): the
//! constants, the Markdown and the C header (the AXI4-Lite slave, `blocks/axi_registers/`, is
//! written from its table).

pub use grip_host::regmap::*;
