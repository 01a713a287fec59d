//! The accelerator's AXI ports as declared interfaces: the AXI4-Lite slave of the registers and
//! the AXI4-Stream slave (load) and master (trace). Each is one `LogicInterface`; a block that
//! owns the port on the inside (the registers) takes the same type, and `AxiLiteSlave::link`
//! passes the top's port on to it.
//!
//! In the emitted `grip_accelerator` an interface is one port per signal, named by its path
//! (`s_axil$awaddr`); the block-design wrapper (`flow::rtl::wrapper`) gives them the AXI names
//! Vivado infers its interfaces from (`s_axil_awaddr`), from the interfaces' own signals ([`port_rows`]).

use grip_host::regmap::ADDR_BITS;
use rust_hdl::prelude::*;

/// Register data width.
pub const AXIL_DATA_BITS: usize = 32;
/// Stream word width (both streams): 256 bits, 32 bytes.
pub const STREAM_BITS: usize = 256;
/// A write or read response (BRESP, RRESP: 0 OKAY).
pub const RESP_BITS: usize = 2;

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
    pub bresp: Signal<Out, Bits<RESP_BITS>>,
    pub bvalid: Signal<Out, Bit>,
    pub bready: Signal<In, Bit>,
    pub araddr: Signal<In, Bits<ADDR_BITS>>,
    pub arvalid: Signal<In, Bit>,
    pub arready: Signal<Out, Bit>,
    pub rdata: Signal<Out, Bits<AXIL_DATA_BITS>>,
    pub rresp: Signal<Out, Bits<RESP_BITS>>,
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

/// The AXI ports' widths as Verilog bench parameters of the same names (the benches that drive
/// the accelerator's ports).
pub fn bench_params() -> Vec<(&'static str, String)> {
    vec![
        ("AXIL_ADDR_BITS", ADDR_BITS.to_string()),
        ("AXIL_DATA_BITS", AXIL_DATA_BITS.to_string()),
        ("STREAM_BITS", STREAM_BITS.to_string()),
    ]
}

/// 32-bit lanes of a stream word.
pub const STREAM_LANES: usize = STREAM_BITS / 32;

/// A stream word from its 32-bit lanes, lane 0 in bits 31:0 (for the simulations).
pub fn stream_word(lanes: &[u32; STREAM_LANES]) -> Bits<STREAM_BITS> {
    let mut b = Bits::<STREAM_BITS>::default();
    for (k, &l) in lanes.iter().enumerate() {
        b.set_bits::<32>(32 * k, u64::from(l).to_bits());
    }
    b
}

/// A stream word's 32-bit lanes.
pub fn stream_lanes(b: Bits<STREAM_BITS>) -> [u32; STREAM_LANES] {
    std::array::from_fn(|k| b.get_bits::<32>(32 * k).to_u64() as u32)
}

/// One signal of an interface as the emitter sees it: its name, whether it enters the
/// accelerator, and its width. Its AXI logical name is the name in capitals.
pub type PortRow = (String, bool, usize);

/// The signals of `bus` (one of the interfaces above) in their order, for the wrapper.
pub fn port_rows(bus: &dyn Block) -> Vec<PortRow> {
    struct Atoms(Vec<PortRow>);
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

#[cfg(test)]
mod tests {
    use super::*;

    fn rows(rows: &[(&str, bool, usize)]) -> Vec<PortRow> {
        rows.iter()
            .map(|(name, input, w)| (name.to_string(), *input, *w))
            .collect()
    }

    #[test]
    fn the_interfaces_hold_the_axi_signals_in_protocol_order() {
        assert_eq!(
            port_rows(&AxiLiteSlave::default()),
            rows(&[
                ("awaddr", true, ADDR_BITS),
                ("awvalid", true, 1),
                ("awready", false, 1),
                ("wdata", true, AXIL_DATA_BITS),
                ("wstrb", true, AXIL_DATA_BITS / 8),
                ("wvalid", true, 1),
                ("wready", false, 1),
                ("bresp", false, 2),
                ("bvalid", false, 1),
                ("bready", true, 1),
                ("araddr", true, ADDR_BITS),
                ("arvalid", true, 1),
                ("arready", false, 1),
                ("rdata", false, AXIL_DATA_BITS),
                ("rresp", false, 2),
                ("rvalid", false, 1),
                ("rready", true, 1),
            ])
        );
        assert_eq!(
            port_rows(&AxisSlave::default()),
            rows(&[
                ("tdata", true, STREAM_BITS),
                ("tvalid", true, 1),
                ("tready", false, 1),
                ("tlast", true, 1),
            ])
        );
        assert_eq!(
            port_rows(&AxisMaster::default()),
            rows(&[
                ("tdata", false, STREAM_BITS),
                ("tvalid", false, 1),
                ("tready", true, 1),
                ("tlast", false, 1),
            ])
        );
    }
}
