//! The timing estimate (`docs/timing.md`) of each block at its test size: every path meets the
//! 200 MHz clock with the 0.5 ns margin the design keeps for placement. One test per block, so
//! that the Yosys runs spread over the cores.

use grip_hw::flow::timing::{self, report};
use grip_hw::verify::timed_blocks;
use std::path::PathBuf;

fn worst_slack(name: &str) -> f64 {
    let block = timed_blocks()
        .into_iter()
        .find(|b| b.name == name)
        .unwrap_or_else(|| panic!("no timed block {name}"));
    let dir: PathBuf = std::env::temp_dir().join(format!("grip-block-timing-test-{name}"));
    std::fs::create_dir_all(&dir).unwrap();
    let rtl = dir.join(format!("{}.v", block.top));
    std::fs::write(&rtl, (block.verilog)()).unwrap();
    let json = timing::synthesise(&[rtl.as_path()], block.top, &dir).unwrap();
    let a = timing::estimate(&json, block.top, timing::PERIOD_NS).unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    let worst = a.worst_slack().expect("a block with end points");
    assert!(
        worst >= report::MARGIN_NS,
        "{name}: {}\n{}",
        report::verdict(&a),
        report::markdown(name, &a, 5)
    );
    worst
}

#[test]
fn vertex_unit_meets_200_mhz_with_margin() {
    worst_slack("vertex_unit");
}

#[test]
fn depth_buffer_meets_200_mhz_with_margin() {
    worst_slack("depth_buffer");
}

#[test]
fn weight_unit_meets_200_mhz_with_margin() {
    worst_slack("weight_unit");
}

#[test]
fn draw_weight_unit_meets_200_mhz_with_margin() {
    worst_slack("draw_weight");
}

#[test]
fn resampler_meets_200_mhz_with_margin() {
    worst_slack("resampler");
}

#[test]
fn diffuser_meets_200_mhz_with_margin() {
    worst_slack("diffuser");
}

#[test]
fn axi_registers_meet_200_mhz_with_margin() {
    worst_slack("axi_registers");
}

#[test]
fn triangle_setup_meets_200_mhz_with_margin() {
    worst_slack("triangle_setup");
}

#[test]
fn traversal_meets_200_mhz_with_margin() {
    worst_slack("traversal");
}

#[test]
fn raster_core_meets_200_mhz_with_margin() {
    worst_slack("raster_core");
}

#[test]
fn sorter_meets_200_mhz_with_margin() {
    worst_slack("sorter");
}

/// Full tier (`scripts/test.sh --full`): the whole accelerator of `grip build`'s default
/// configuration (10 cores, 200 x 200 frames, 4,096-entry meshes), every path with the margin.
#[cfg(feature = "full-tier")]
#[test]
fn the_shipped_accelerator_meets_200_mhz_with_margin() {
    use grip_hw::accelerator as acc;
    use grip_hw::accelerator::top::AcceleratorConfig;
    let dir: PathBuf = std::env::temp_dir().join("grip-block-timing-test-shipped");
    std::fs::create_dir_all(&dir).unwrap();
    let rtl = dir.join("grip_accelerator.v");
    std::fs::write(&rtl, acc::verilog(&AcceleratorConfig::default())).unwrap();
    let json = timing::synthesise(&[rtl.as_path()], acc::TOP, &dir).unwrap();
    let a = timing::estimate(&json, acc::TOP, timing::PERIOD_NS).unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    // the report stays beside the test's other output, for the docs' figures
    let kept = std::env::temp_dir().join("grip-shipped-accelerator-timing.md");
    std::fs::write(&kept, report::markdown("the shipped accelerator", &a, 20)).unwrap();
    let worst = a.worst_slack().expect("end points");
    assert!(
        worst >= report::MARGIN_NS,
        "{} ({})\n{}",
        report::verdict(&a),
        kept.display(),
        report::markdown("the shipped accelerator", &a, 10)
    );
}
