//! The vertex unit against `grip_model::raster::transform_vertex`, one vertex per clock: every
//! field of every screen vertex (x, y, w, z, visible) at exactly the unit's latency, in rust-hdl
//! and in the emitted Verilog under Verilator and Icarus; lint and a Yosys estimate.

use grip_hw::cosim::{vertex, Sim};
use grip_hw::testkit::{lint, work_dir, yosys_stat};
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
    let cases = vertex::cases(2000, 2);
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
    let dir = tmp("vertex_lint");
    let rtl = dir.join("grip_vertex_unit.v");
    std::fs::write(&rtl, vertex::verilog()).unwrap();
    let text = std::fs::read_to_string(&rtl).unwrap();
    for line in text
        .lines()
        .filter(|l| l.trim_start().starts_with("module "))
    {
        assert!(
            !line.contains('$') && line.contains("grip_vertex_unit"),
            "{line}"
        );
    }
    let out = lint(&rtl, "grip_vertex_unit", Some("grip_vertex_unit.vlt"));
    assert!(!out.contains("%Warning"), "{out}");
}

#[test]
fn emitted_verilog_synthesises_for_ultrascale_plus() {
    let dir = tmp("vertex_yosys");
    let rtl = dir.join("grip_vertex_unit.v");
    std::fs::write(&rtl, vertex::verilog()).unwrap();
    let stat = yosys_stat(&dir, &rtl, "grip_vertex_unit");
    // nine camera-point DSPs plus the projection's wide products
    assert!(stat.count("DSP48E2") >= 9, "{}", stat.0);
    assert_eq!(stat.count("RAMB"), 0, "{}", stat.0);
}
