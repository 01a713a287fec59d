//! The vertex unit against `grip_model::raster::transform_vertex`, one vertex per clock: every
//! field of every screen vertex (x, y, w, z, visible) at exactly the unit's latency, in rust-hdl
//! and in the emitted Verilog under Verilator and Icarus; lint and a Yosys estimate.

use grip_hw::blocks::vertex_unit::cosim;
use grip_hw::blocks::vertex_unit::VertexUnit;

#[test]
fn edge_cases_reach_every_test_outcome() {
    // the crafted cases must hit both sides of the near, far and guard-band tests
    let cases = cosim::cases(5, 1);
    let all: Vec<_> = cases.iter().flat_map(|k| k.expected()).collect();
    let z_fail = all.iter().filter(|v| v.w == 0).count();
    let guard_fail = all.iter().filter(|v| v.w != 0 && !v.valid).count();
    let ok = all.iter().filter(|v| v.valid).count();
    assert!(
        z_fail >= 4 && guard_fail >= 4 && ok >= 5,
        "{z_fail} {guard_fail} {ok}"
    );
}

grip_hw::cosim_tests!(
    VertexUnit,
    rust_hdl: 60,
    verilator: (2_000, 10_000),
    icarus: 40,
    corrupted: 12,
    synth: |stat| {
        // nine camera-point DSPs plus the projection's wide products
        assert!(stat.count("DSP48E2") >= 9, "{}", stat.0);
        assert_eq!(stat.count("RAMB"), 0, "{}", stat.0);
    },
);
