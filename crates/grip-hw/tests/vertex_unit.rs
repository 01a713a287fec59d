//! The vertex unit against `grip_model::raster::transform_vertex`, one vertex per clock: every
//! field of every screen vertex (x, y, w, z, visible) at exactly the unit's latency, in rust-hdl
//! and in the emitted Verilog under Verilator and Icarus; lint and a Yosys estimate.

use grip_hw::cosim::{vertex, Sim};
use grip_hw::testkit::{assert_named_and_lint_clean, tier, work_dir};
use std::path::{Path, PathBuf};

fn tmp(name: &str) -> PathBuf {
    work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), name)
}

#[test]
fn edge_cases_reach_every_test_outcome() {
    // the crafted cases must hit both sides of the near, far and guard-band tests
    let cases = vertex::cases(5, 1);
    let all: Vec<_> = cases.iter().flat_map(|k| k.expected()).collect();
    let z_fail = all.iter().filter(|v| v.w == 0).count();
    let guard_fail = all.iter().filter(|v| v.w != 0 && !v.valid).count();
    let ok = all.iter().filter(|v| v.valid).count();
    assert!(
        z_fail >= 4 && guard_fail >= 4 && ok >= 5,
        "{z_fail} {guard_fail} {ok}"
    );
}

#[test]
fn rust_hdl_simulation_matches_the_model() {
    let cases = vertex::cases(60, 1);
    let out = vertex::run(&cases, Sim::RustHdl, &tmp("vertex_rust_hdl")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

#[test]
fn emitted_verilog_matches_the_model_in_verilator() {
    let cases = vertex::cases(tier(2_000, 10_000), 2);
    let out = vertex::run(&cases, Sim::Verilator, &tmp("vertex_verilator")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

#[test]
fn emitted_verilog_matches_the_model_in_icarus() {
    let cases = vertex::cases(40, 3);
    let out = vertex::run(&cases, Sim::Icarus, &tmp("vertex_icarus")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

#[test]
fn emitted_verilog_is_lint_clean_and_named_for_vivado() {
    assert_named_and_lint_clean(&tmp("vertex_lint"), vertex::TOP, &vertex::verilog());
}

/// Full tier (`scripts/test.sh --full`): the Yosys resource estimate.
#[cfg(feature = "full-tier")]
mod full_tier {
    use super::*;
    use grip_hw::testkit::{write_rtl, yosys_stat};

    #[test]
    fn emitted_verilog_synthesises_for_ultrascale_plus() {
        let dir = tmp("vertex_yosys");
        let rtl = write_rtl(&dir, vertex::TOP, &vertex::verilog());
        let stat = yosys_stat(&dir, &rtl, vertex::TOP);
        // nine camera-point DSPs plus the projection's wide products
        assert!(stat.count("DSP48E2") >= 9, "{}", stat.0);
        assert_eq!(stat.count("RAMB"), 0, "{}", stat.0);
    }
}
