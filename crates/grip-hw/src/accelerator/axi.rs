//! The accelerator's AXI ports as declared interfaces: the AXI4-Lite slave of the registers and
//! the AXI4-Stream slave (load) and master (trace). Each is one `LogicInterface`; a block that
//! owns the port on the inside (the registers) takes the same type, and `AxiLiteSlave::link`
//! passes the top's port on to it.
//!
//! In the emitted `grip_accelerator` an interface is one port per signal, named by its path
//! (`s_axil$awaddr`); the block-design wrapper (`flow::rtl::wrapper`) gives them the AXI names
//! Vivado infers its interfaces from (`s_axil_awaddr`), from the tables below.

use super::regmap::ADDR_BITS;
use rust_hdl::prelude::*;

/// Register data width.
pub const AXIL_DATA_BITS: usize = 32;
/// Stream word width (both streams): 256 bits, 32 bytes.
pub const STREAM_BITS: usize = 256;

/// AXI4-Lite slave: write address, write data, write response, read address and read data
/// channels, as the slave sees them. WSTRB is taken but the registers are written whole.
#[derive(LogicInterface, Default)]
pub struct AxiLiteSlave {
    pub awaddr: Signal<In, Bits<ADDR_BITS>>,
    pub awvalid: Signal<In, Bit>,
    pub awready: Signal<Out, Bit>,
    pub wdata: Signal<In, Bits<AXIL_DATA_BITS>>,
    pub wstrb: Signal<In, Bits<{ AXIL_DATA_BITS / 8 }>>,
    pub wvalid: Signal<In, Bit>,
    pub wready: Signal<Out, Bit>,
    pub bresp: Signal<Out, Bits<2>>,
    pub bvalid: Signal<Out, Bit>,
    pub bready: Signal<In, Bit>,
    pub araddr: Signal<In, Bits<ADDR_BITS>>,
    pub arvalid: Signal<In, Bit>,
    pub arready: Signal<Out, Bit>,
    pub rdata: Signal<Out, Bits<AXIL_DATA_BITS>>,
    pub rresp: Signal<Out, Bits<2>>,
    pub rvalid: Signal<Out, Bit>,
    pub rready: Signal<In, Bit>,
}

/// AXI4-Stream slave (the load port): words in.
#[derive(LogicInterface, Default)]
pub struct AxisSlave {
    pub tdata: Signal<In, Bits<STREAM_BITS>>,
    pub tvalid: Signal<In, Bit>,
    pub tready: Signal<Out, Bit>,
    pub tlast: Signal<In, Bit>,
}

/// AXI4-Stream master (the trace port): words out.
#[derive(LogicInterface, Default)]
pub struct AxisMaster {
    pub tdata: Signal<Out, Bits<STREAM_BITS>>,
    pub tvalid: Signal<Out, Bit>,
    pub tready: Signal<In, Bit>,
    pub tlast: Signal<Out, Bit>,
}

/// One signal of an interface for the wrapper: its name, whether it enters the accelerator, its
/// width and its AXI logical name.
pub type PortRow = (&'static str, bool, usize, &'static str);

/// [`AxiLiteSlave`]'s signals, in its order.
pub const AXI_LITE_ROWS: [PortRow; 17] = [
    ("awaddr", true, ADDR_BITS, "AWADDR"),
    ("awvalid", true, 1, "AWVALID"),
    ("awready", false, 1, "AWREADY"),
    ("wdata", true, AXIL_DATA_BITS, "WDATA"),
    ("wstrb", true, AXIL_DATA_BITS / 8, "WSTRB"),
    ("wvalid", true, 1, "WVALID"),
    ("wready", false, 1, "WREADY"),
    ("bresp", false, 2, "BRESP"),
    ("bvalid", false, 1, "BVALID"),
    ("bready", true, 1, "BREADY"),
    ("araddr", true, ADDR_BITS, "ARADDR"),
    ("arvalid", true, 1, "ARVALID"),
    ("arready", false, 1, "ARREADY"),
    ("rdata", false, AXIL_DATA_BITS, "RDATA"),
    ("rresp", false, 2, "RRESP"),
    ("rvalid", false, 1, "RVALID"),
    ("rready", true, 1, "RREADY"),
];

/// [`AxisSlave`]'s signals.
pub const AXIS_SLAVE_ROWS: [PortRow; 4] = [
    ("tdata", true, STREAM_BITS, "TDATA"),
    ("tvalid", true, 1, "TVALID"),
    ("tready", false, 1, "TREADY"),
    ("tlast", true, 1, "TLAST"),
];

/// [`AxisMaster`]'s signals.
pub const AXIS_MASTER_ROWS: [PortRow; 4] = [
    ("tdata", false, STREAM_BITS, "TDATA"),
    ("tvalid", false, 1, "TVALID"),
    ("tready", true, 1, "TREADY"),
    ("tlast", false, 1, "TLAST"),
];

#[cfg(test)]
mod tests {
    use super::*;

    /// The interface's signals as the emitter sees them: name, input, width.
    fn signals(bus: &dyn Block) -> Vec<(String, bool, usize)> {
        struct Atoms(Vec<(String, bool, usize)>);
        impl Probe for Atoms {
            fn visit_atom(&mut self, name: &str, signal: &dyn Atom) {
                let input = matches!(signal.kind(), AtomKind::InputParameter);
                self.0.push((name.to_string(), input, signal.bits()));
            }
        }
        let mut atoms = Atoms(Vec::new());
        bus.accept("bus", &mut atoms);
        atoms.0
    }

    fn rows(rows: &[PortRow]) -> Vec<(String, bool, usize)> {
        rows.iter()
            .map(|(name, input, w, _)| (name.to_string(), *input, *w))
            .collect()
    }

    #[test]
    fn the_wrappers_tables_are_the_interfaces() {
        assert_eq!(signals(&AxiLiteSlave::default()), rows(&AXI_LITE_ROWS));
        assert_eq!(signals(&AxisSlave::default()), rows(&AXIS_SLAVE_ROWS));
        assert_eq!(signals(&AxisMaster::default()), rows(&AXIS_MASTER_ROWS));
    }
}
