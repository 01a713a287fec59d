//! The sampler's random stream against `grip_model::rng::Xorshift32`: rust-hdl simulation and
//! the emitted Verilog in Verilator and Icarus on the same seeds, every bit of the state after
//! every clock and of every deviate; lint and a Yosys estimate.

use grip_hw::blocks::gaussian_rng::GaussianRng;
use grip_hw::sim::cycle;
use rust_hdl::prelude::*;

grip_hw::cosim_tests!(
    GaussianRng,
    rust_hdl: 40,
    verilator: (200, 2_000),
    icarus: 20,
    corrupted: 20,
    synth: |stat| {
        // the multiply by sqrt(3) is one DSP, not an adder tree
        assert_eq!(stat.count("DSP48E2"), 1, "{}", stat.0);
    },
);

#[test]
fn holding_step_low_keeps_the_state() {
    let mut uut = GaussianRng::default();
    uut.connect_all();
    uut.seed.next = 12345u32.to_bits();
    uut.load.next = true;
    cycle(&mut uut, |u| &mut u.clock);
    uut.load.next = false;
    uut.step.next = false;
    for _ in 0..5 {
        cycle(&mut uut, |u| &mut u.clock);
        assert_eq!(uut.state.val().to_u64(), 12345);
    }
}
