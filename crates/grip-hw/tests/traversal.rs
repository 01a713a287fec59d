//! The traversal and depth unit against `grip_model::raster::TriangleSetup::for_each_fragment`:
//! every fragment (pixel and depth) in order and the exact busy clocks (start, precomputation,
//! the skipping walk of `TriangleSetup::walk_clocks`), in rust-hdl and in the emitted Verilog under Verilator and Icarus;
//! lint and a Yosys estimate.

use grip_hw::blocks::traversal::cosim;
use grip_hw::blocks::traversal::Traversal;

#[test]
fn edge_cases_cover_slivers_ties_and_both_depth_limits() {
    let cases = cosim::cases(1, 1);
    let frags = cases[0].expected();
    assert!(
        cases[0].triangles.len() >= 7,
        "{}",
        cases[0].triangles.len()
    );
    // depths at both ends of the 16-bit range appear (near plane 64 mm, far limit 65535 mm)
    assert!(frags.iter().any(|f| f.2 <= 64), "no near fragment");
    assert!(frags.iter().any(|f| f.2 >= 65_000), "no far fragment");
}

#[test]
fn cases_exercise_the_skipping_walk() {
    // the exact-clock comparison checks the skips only if the cases take them: their walks must
    // be well below their box pixels, and no walk may take fewer clocks than the box has rows
    let cases = cosim::cases(400, 2);
    let (mut walk, mut boxes) = (0u64, 0u64);
    for t in cases.iter().flat_map(|c| &c.triangles) {
        assert!(t.walk_clocks() >= u64::from(t.j_hi - t.j_lo + 1), "{t:?}");
        assert!(t.walk_clocks() <= t.box_pixels(), "{t:?}");
        walk += t.walk_clocks();
        boxes += t.box_pixels();
    }
    assert!(
        walk * 10 < boxes * 8,
        "walk {walk} clocks, boxes {boxes} pixels"
    );
}

grip_hw::cosim_tests!(
    Traversal,
    rust_hdl: 30,
    verilator: (400, 2_000),
    icarus: 10,
    corrupted: 4,
    synth: |stat| {
        // the per-triangle products are on DSPs
        assert!(stat.count("DSP48E2") >= 15, "{}", stat.0);
        assert_eq!(stat.count("RAMB"), 0, "{}", stat.0);
    },
);
