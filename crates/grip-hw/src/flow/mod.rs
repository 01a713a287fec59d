//! What `grip build` writes: the accelerator's RTL split into files with a file list, the Vivado
//! non-project flow and block design for the ZCU102, the XDC, the register map (Markdown and C
//! header) and the Yosys resource reports. Every text is generated here; nothing is edited by hand.

pub mod reports;
pub mod rtl;
pub mod timing;
pub mod vivado;

/// The FPGA of the ZCU102.
pub const PART: &str = "xczu9eg-ffvb1156-2-e";
/// The board's constraints (the repository's `constraints/zcu102.xdc`).
pub const XDC: &str = include_str!("../../../../constraints/zcu102.xdc");
