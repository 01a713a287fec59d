//! The triangle setup unit against `grip_model::raster::TriangleSetup::new`, one triangle per
//! clock: the status and every setup word (area, three edge functions with their top-left bias,
//! reciprocals, pixel box) at exactly the unit's latency, in rust-hdl and in the emitted Verilog
//! under Verilator and Icarus; lint and a Yosys estimate.

use grip_hw::blocks::triangle_setup::cosim;
use grip_hw::blocks::triangle_setup::TriangleSetupUnit;

#[test]
fn edge_cases_reach_every_status() {
    // the crafted cases (both culling modes) must produce every outcome of the setup
    use grip_hw::blocks::triangle_setup::status;
    let cases = cosim::cases(2, 1);
    let all: Vec<u64> = cases
        .iter()
        .flat_map(|k| k.expected())
        .map(|(s, _)| s)
        .collect();
    for st in [
        status::DRAW,
        status::CLIPPED,
        status::DEGENERATE,
        status::BACK_FACING,
        status::OUTSIDE,
    ] {
        assert!(all.contains(&st), "status {st} never reached: {all:?}");
    }
}

grip_hw::cosim_tests!(
    TriangleSetupUnit,
    rust_hdl: 60,
    verilator: (3_000, 15_000),
    icarus: 40,
    corrupted: 12,
    synth: |stat| {
        // the area's two 17 x 17 products
        assert_eq!(stat.count("DSP48E2"), 2, "{}", stat.0);
        assert_eq!(stat.count("RAMB"), 0, "{}", stat.0);
    },
);
