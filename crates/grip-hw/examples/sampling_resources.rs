//! Yosys resource estimates of the sampling circuits (`synth_xilinx -family xcup -flatten
//! -abc9`, Yosys 0.23), one row per block, as the table in docs/results.md.
//!
//! Run: `cargo run --release -p grip-hw --example sampling_resources [work-dir]`.

use grip_hw::blocks::gaussian_rng::GaussianRng;
use grip_hw::blocks::{diffuser, resampler, sorter, weight_unit};
use grip_hw::emit::verilog_named;
use grip_hw::flow::reports::Resources;
use grip_hw::verify::testkit::{work_dir, yosys_stat};
use rust_hdl::prelude::*;
use std::path::PathBuf;

fn main() {
    let base: PathBuf = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| std::env::temp_dir().join("grip-sampling-resources"));
    let mut rng = GaussianRng::default();
    rng.connect_all();
    let blocks: Vec<(&str, String)> = vec![
        (weight_unit::MODULE, weight_unit::verilog()),
        (sorter::MODULE, sorter::verilog()),
        (resampler::MODULE, resampler::verilog()),
        (diffuser::MODULE, diffuser::verilog()),
        (
            "grip_gaussian_rng",
            verilog_named(&rng, "grip_gaussian_rng"),
        ),
    ];
    println!("| block | LUT | LUTRAM | FF | CARRY8/4 | DSP48E2 | RAMB36E2 | RAMB18E2 |");
    println!("|---|---|---|---|---|---|---|---|");
    for (top, text) in blocks {
        let dir = work_dir(&base, top);
        let rtl = dir.join(format!("{top}.v"));
        std::fs::write(&rtl, text).expect("write the Verilog");
        let s = yosys_stat(&dir, &rtl, top);
        let r = Resources::from_stat(&s);
        println!(
            "| `{top}` | {} | {} | {} | {} | {} | {} | {} |",
            r.lut,
            r.lutram,
            r.ff,
            s.count("CARRY"),
            r.dsp,
            r.ramb36,
            r.ramb18,
        );
    }
}
