//! The triangle setup unit against `grip_model::raster::TriangleSetup::new`, one triangle per
//! clock: the status and every setup word (area, three edge functions with their top-left bias,
//! reciprocals, pixel box) at exactly the unit's latency, in rust-hdl and in the emitted Verilog
//! under Verilator and Icarus; lint and a Yosys estimate.

use grip_hw::cosim::{setup, Sim};
use grip_hw::testkit::{assert_named_and_lint_clean, tier, work_dir};
use std::path::{Path, PathBuf};

fn tmp(name: &str) -> PathBuf {
    work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), name)
}

#[test]
fn edge_cases_reach_every_status() {
    // the crafted cases (both culling modes) must produce every outcome of the setup
    use grip_hw::raster_core::triangle_setup::status;
    let cases = setup::cases(2, 1);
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

#[test]
fn rust_hdl_simulation_matches_the_model() {
    let cases = setup::cases(60, 1);
    let out = setup::run(&cases, Sim::RustHdl, &tmp("setup_rust_hdl")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

#[test]
fn emitted_verilog_matches_the_model_in_verilator() {
    let cases = setup::cases(tier(3_000, 15_000), 2);
    let out = setup::run(&cases, Sim::Verilator, &tmp("setup_verilator")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

#[test]
fn emitted_verilog_matches_the_model_in_icarus() {
    let cases = setup::cases(40, 3);
    let out = setup::run(&cases, Sim::Icarus, &tmp("setup_icarus")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

#[test]
fn emitted_verilog_is_lint_clean_and_named_for_vivado() {
    assert_named_and_lint_clean(&tmp("setup_lint"), setup::TOP, &setup::verilog());
}

/// Full tier (`scripts/test.sh --full`): the Yosys resource estimate.
#[cfg(feature = "full-tier")]
mod full_tier {
    use super::*;
    use grip_hw::testkit::{write_rtl, yosys_stat};

    #[test]
    fn emitted_verilog_synthesises_for_ultrascale_plus() {
        let dir = tmp("setup_yosys");
        let rtl = write_rtl(&dir, setup::TOP, &setup::verilog());
        let stat = yosys_stat(&dir, &rtl, setup::TOP);
        // the area's two 17 x 17 products
        assert_eq!(stat.count("DSP48E2"), 2, "{}", stat.0);
        assert_eq!(stat.count("RAMB"), 0, "{}", stat.0);
    }
}
