//! The vertex reciprocal leaf: its steps against `floor(2^38 / Z)` over the near/far range, and
//! through the co-simulation contract the rust-hdl leaf and the emitted Verilog (Verilator,
//! Icarus) against the steps on every kind of input, in range and outside it (where the vertex
//! is culled but the two descriptions still agree bit for bit); lint and a Yosys estimate.

use grip_hw::blocks::vertex_unit::reciprocal::{cosim, reciprocal_steps, Reciprocal};
use grip_model::fixed::{Z_FAR_L, Z_NEAR_L};

grip_hw::cosim_tests!(
    Reciprocal,
    rust_hdl: 2_000,
    verilator: (100_000, 400_000),
    icarus: 2_000,
    corrupted: 20,
    synth: |stat| {
        // carry chains only: no multiplier, no memory
        assert_eq!(stat.count("DSP48E2"), 0, "{}", stat.0);
        assert_eq!(stat.count("RAMB"), 0, "{}", stat.0);
    },
);

#[test]
fn the_steps_are_the_exact_reciprocal_over_the_near_far_range() {
    let (lo, hi) = (Z_NEAR_L as u64, Z_FAR_L as u64);
    assert!(
        lo >= 1 << 14 && hi <= 1 << 24,
        "the range the steps are exact on"
    );
    for z in cosim::cases(200_000, 41)
        .into_iter()
        .filter(|z| (lo..hi).contains(z))
    {
        assert_eq!(reciprocal_steps(z), (1u64 << 38) / z, "z {z}");
    }
}
