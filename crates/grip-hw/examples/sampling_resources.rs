//! Yosys resource estimates of the sampling circuits (`synth_xilinx -family xcup -flatten
//! -abc9`, Yosys 0.23), one row per block, as the table in docs/results.md.
//!
//! Run: `cargo run --release -p grip-hw --example sampling_resources [work-dir]`.

use grip_hw::cosim::{diffuse, resample, sort, weight};
use grip_hw::emit::verilog_named;
use grip_hw::sampling::gaussian::GaussianRng;
use grip_hw::testkit::{work_dir, yosys_stat};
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
        ("grip_weight_unit", weight::verilog()),
        ("grip_sorter", sort::verilog()),
        ("grip_resampler", resample::verilog()),
        ("grip_diffuser", diffuse::verilog()),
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
        // LUT RAM primitives count their LUTs: RAM64M8 and RAM32M16 are 8 LUTs each
        let lutram = 8 * (s.count("RAM64M8") + s.count("RAM32M16"))
            + 4 * (s.count("RAM64M ") + s.count("RAM32M "))
            + s.count("RAM64X1")
            + s.count("RAM32X1");
        println!(
            "| `{top}` | {} | {lutram} | {} | {} | {} | {} | {} |",
            s.count("LUT"),
            s.count("FD"),
            s.count("CARRY"),
            s.count("DSP48E2"),
            s.count("RAMB36E2"),
            s.count("RAMB18E2"),
        );
    }
}
