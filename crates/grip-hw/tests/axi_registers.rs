//! The AXI registers against the slave's model built from the register table: rust-hdl
//! simulation and the emitted Verilog in Verilator and Icarus, every output of every clock; the
//! bench's wrapper against the block's ports; lint and a Yosys estimate.

use grip_host::regmap::{self, REGISTERS};
use grip_hw::blocks::axi_registers::{cosim, HostRegisters};
use rust_hdl::prelude::*;

/// The block's ports, as the emitter names them: (name, input, width).
fn ports() -> Vec<(String, bool, u32)> {
    struct Top(Vec<(String, bool, u32)>, usize, Vec<String>);
    impl Probe for Top {
        fn visit_start_scope(&mut self, _: &str, _: &dyn Block) {
            self.1 += 1;
        }
        fn visit_end_scope(&mut self, _: &str, _: &dyn Block) {
            self.1 -= 1;
        }
        fn visit_start_namespace(&mut self, name: &str, _: &dyn Block) {
            self.2.push(name.to_string());
        }
        fn visit_end_namespace(&mut self, _: &str, _: &dyn Block) {
            self.2.pop();
        }
        fn visit_atom(&mut self, name: &str, signal: &dyn Atom) {
            let input = matches!(signal.kind(), AtomKind::InputParameter);
            let output = matches!(signal.kind(), AtomKind::OutputParameter);
            if self.1 == 1 && (input || output) {
                let path: Vec<&str> = self.2.iter().map(String::as_str).chain([name]).collect();
                self.0.push((path.join("$"), input, signal.bits() as u32));
            }
        }
    }
    let mut uut = HostRegisters::default();
    uut.connect_all();
    let mut top = Top(Vec::new(), 0, Vec::new());
    uut.accept("top", &mut top);
    top.0
}

#[test]
fn the_wrapper_connects_every_port_of_the_block_once() {
    let mut want: Vec<(String, bool, u32)> =
        ports().into_iter().filter(|p| p.0 != "clock").collect();
    let mut got: Vec<(String, bool, u32)> = cosim::input_layout()
        .into_iter()
        .map(|(n, b)| (n, true, b))
        .chain(
            cosim::output_layout()
                .into_iter()
                .map(|(n, b)| (n, false, b)),
        )
        .collect();
    want.sort();
    got.sort();
    assert_eq!(got, want);
}

#[test]
fn the_model_writes_reads_back_and_pulses_control() {
    let cases = cosim::cases(2, 1);
    let want = cosim::expected(&cases);
    // every register written with random data, then read: read-write ones read back masked
    let reads: Vec<u32> = want[0]
        .iter()
        .filter(|o| o.rvalid)
        .map(|o| o.rdata)
        .collect();
    assert_eq!(reads.len(), REGISTERS.len());
    for (r, (k, &got)) in REGISTERS.iter().zip(reads.iter().enumerate()) {
        let written = cases[0].clocks[1 + 4 * k].wdata;
        if r.access == regmap::Access::ReadWrite {
            assert_eq!(
                u64::from(got),
                u64::from(written) & ((1u64 << r.bits) - 1),
                "{}",
                r.name
            );
        }
        if r.access == regmap::Access::WriteOnly {
            assert_eq!(got, 0, "{}", r.name);
        }
    }
    // CONTROL 1, 2, 3, 4, 7, 0: start pulses for 1, 3, 7; abort for 4, 7; trace held from 2 on
    let pulses: Vec<(bool, bool)> = want[1].iter().map(|o| (o.start, o.abort)).collect();
    assert_eq!(pulses.iter().filter(|p| p.0).count(), 3);
    assert_eq!(pulses.iter().filter(|p| p.1).count(), 2);
}

grip_hw::cosim_tests!(
    HostRegisters,
    rust_hdl: 20,
    verilator: (300, 3_000),
    icarus: 20,
    corrupted: 8,
    synth: |stat| {
        // registers and a read multiplexer: no multiplier, no memory
        assert_eq!(stat.count("DSP48E2"), 0, "{}", stat.0);
        assert_eq!(stat.count("RAMB"), 0, "{}", stat.0);
    },
);
