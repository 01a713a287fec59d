//! The sorter against `grip_model::sampling::sort_order` (weight descending, ties by index):
//! rust-hdl simulation and the emitted Verilog in Verilator and Icarus, every rank's index and
//! weight and the exact cycle count; out-of-range M; lint and a Yosys estimate.

use grip_hw::blocks::sorter::cosim;
use grip_hw::blocks::sorter::sort_cycles;
use grip_hw::blocks::sorter::Sorter;
use grip_hw::sim::cycle;
use rust_hdl::prelude::*;

#[test]
fn ties_keep_index_order() {
    // the model's order on equal weights is by index; the edge cases must contain such ties
    let k = &cosim::cases(4, 1)[3];
    let want = k.expected();
    assert!(want.windows(2).all(|p| p[0].0 < p[1].0));
}

#[test]
fn zero_samples_finish_at_once_and_nothing_hangs() {
    let mut uut = cosim::circuit();
    uut.samples.next = 0u64.to_bits();
    uut.start.next = true;
    cycle(&mut uut, |u| &mut u.clock);
    uut.start.next = false;
    cycle(&mut uut, |u| &mut u.clock);
    assert!(uut.done.val());
    // M above the capacity sorts the whole buffer and stops
    uut.samples.next = 2047u64.to_bits();
    uut.start.next = true;
    cycle(&mut uut, |u| &mut u.clock);
    uut.start.next = false;
    let mut clocks = 1;
    while !uut.done.val() && clocks < 3 * sort_cycles(1024) {
        cycle(&mut uut, |u| &mut u.clock);
        clocks += 1;
    }
    assert_eq!(clocks, sort_cycles(1024));
}

grip_hw::cosim_tests!(
    Sorter,
    rust_hdl: 16,
    verilator: (200, 1_000),
    icarus: 6,
    corrupted: 5,
    synth: |stat| {
        // the weight RAM and both 1024-entry buffers are block RAM (the histograms may be LUT RAM);
        // no multiplier
        assert!(stat.count("RAMB") >= 3, "{}", stat.0);
        assert_eq!(stat.count("DSP48E2"), 0, "{}", stat.0);
    },
);
