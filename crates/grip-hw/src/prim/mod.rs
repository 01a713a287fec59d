//! Leaf blocks whose Verilog is written by hand so synthesis maps them to the intended primitive.

pub mod delay_line;
pub mod dsp_mul;
pub mod kept_copies;
pub mod kept_word;
pub mod mul_hi;
pub mod mul_wide;
pub mod sext;
pub mod shared_port_ram;
pub mod sync_ram;
