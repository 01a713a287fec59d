//! The fragment depth divider against the model's depth: rust-hdl simulation and the emitted
//! Verilog in Verilator and Icarus on the same inputs (the saturation boundary, the clamp to 1,
//! the extreme operands and random ones in and out of the range a triangle produces), every
//! output bit and the latency; lint and a Yosys estimate.

use grip_hw::blocks::depth_divider::{cosim, depth, DepthDivider};
use grip_model::fixed::{DEPTH_MAX, DEPTH_SHIFT};

grip_hw::cosim_tests!(
    DepthDivider,
    rust_hdl: 600,
    verilator: (100_000, 400_000),
    icarus: 2_000,
    corrupted: 20,
    synth: |stat| {
        // a pipeline of carry chains: no multiplier, no memory
        assert_eq!(stat.count("DSP48E2"), 0, "{}", stat.0);
        assert_eq!(stat.count("RAMB"), 0, "{}", stat.0);
    },
);

#[test]
fn the_leaf_function_is_the_models_depth_in_range() {
    // TriangleSetup::depth_from_s's formula is the definition; the leaf equals it where
    // triangles live (D < 2^33, 0 < S < 2^57)
    let cases = cosim::cases(20_000, 29);
    let in_range: Vec<_> = cases
        .iter()
        .filter(|c| c.s > 0 && c.s < 1 << 57 && c.d < 1 << 33)
        .collect();
    assert!(in_range.len() > 10_000);
    for c in in_range {
        let model = (((c.d << DEPTH_SHIFT) + (c.s >> 1)) / c.s).clamp(1, u64::from(DEPTH_MAX));
        assert_eq!(depth(c.d, c.s), model, "d {} s {}", c.d, c.s);
    }
}
