//! The traversal and depth unit against `grip_model::raster::TriangleSetup::for_each_fragment`:
//! every fragment (pixel and depth) in order and the exact busy clocks (start, precomputation,
//! the skipping walk of `TriangleSetup::walk_clocks`), in rust-hdl and in the emitted Verilog under Verilator and Icarus;
//! lint and a Yosys estimate.

use grip_hw::cosim::{traverse, Sim};
use grip_hw::testkit::{assert_named_and_lint_clean, tier, work_dir};
use std::path::{Path, PathBuf};

fn tmp(name: &str) -> PathBuf {
    work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), name)
}

#[test]
fn edge_cases_cover_slivers_ties_and_both_depth_limits() {
    let cases = traverse::cases(1, 1);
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
    let cases = traverse::cases(400, 2);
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

#[test]
fn rust_hdl_simulation_matches_the_model() {
    let cases = traverse::cases(30, 1);
    let out = traverse::run(&cases, Sim::RustHdl, &tmp("traverse_rust_hdl")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

#[test]
fn emitted_verilog_matches_the_model_in_verilator() {
    let cases = traverse::cases(tier(400, 2_000), 2);
    let out = traverse::run(&cases, Sim::Verilator, &tmp("traverse_verilator")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

#[test]
fn emitted_verilog_matches_the_model_in_icarus() {
    let cases = traverse::cases(10, 3);
    let out = traverse::run(&cases, Sim::Icarus, &tmp("traverse_icarus")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

#[test]
fn emitted_verilog_is_lint_clean_and_named_for_vivado() {
    assert_named_and_lint_clean(&tmp("traverse_lint"), traverse::TOP, &traverse::verilog());
}

/// Full tier (`scripts/test.sh --full`): the Yosys resource estimate.
#[cfg(feature = "full-tier")]
mod full_tier {
    use super::*;
    use grip_hw::testkit::{write_rtl, yosys_stat};

    #[test]
    fn emitted_verilog_synthesises_for_ultrascale_plus() {
        let dir = tmp("traverse_yosys");
        let rtl = write_rtl(&dir, traverse::TOP, &traverse::verilog());
        let stat = yosys_stat(&dir, &rtl, traverse::TOP);
        // the per-triangle products are on DSPs
        assert!(stat.count("DSP48E2") >= 15, "{}", stat.0);
        assert_eq!(stat.count("RAMB"), 0, "{}", stat.0);
    }
}
