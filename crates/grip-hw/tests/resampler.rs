//! The resampler against `grip_model::sampling::Resampler` and the model's resampling stream:
//! rust-hdl simulation and the emitted Verilog in Verilator and Icarus, every parent of every
//! slot and the exact busy clocks (the model's reads per draw plus the overhead); lint and a
//! Yosys estimate.

use grip_hw::blocks::resampler::cosim;
use grip_hw::blocks::resampler::Resampler;

#[test]
fn edge_cases_do_what_the_model_does() {
    let cases = cosim::cases(5, 1);
    // all-zero weights resample uniformly: many distinct parents
    let zero = cases[2].expected();
    let mut distinct = zero.parents.clone();
    distinct.sort_unstable();
    distinct.dedup();
    assert!(
        distinct.len() > zero.parents.len() / 2,
        "{}",
        distinct.len()
    );
    // a single dominant weight takes every slot
    let one = cases[4].expected();
    let m = cases[4].weights.len() as u32;
    assert!(one.parents.iter().all(|&p| p == m - 1));
}

grip_hw::cosim_tests!(
    Resampler,
    rust_hdl: 16,
    verilator: (200, 1_000),
    icarus: 8,
    corrupted: 5,
    synth: |stat| {
        // the CDF and order RAMs are block RAM; the draw's product is on DSPs
        assert!(stat.count("RAMB") >= 2, "{}", stat.0);
        assert!(stat.count("DSP48E2") >= 1, "{}", stat.0);
    },
);
