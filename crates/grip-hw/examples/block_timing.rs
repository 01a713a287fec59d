//! The timing estimate (`docs/timing.md`) of every block at its test size: the worst slack at
//! 200 MHz, the end points below 0 and below the 0.5 ns margin, and with `--report DIR` each
//! block's worst paths in `DIR/<block>.md`.
//!
//! Run: `cargo run --release -p grip-hw --example block_timing [--report DIR] [--keep] [block ...]`.

use grip_hw::flow::timing::{self, report};
use grip_hw::verify::timed_blocks;
use std::path::PathBuf;

fn main() {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let mut out = None::<PathBuf>;
    if let Some(k) = args.iter().position(|a| a == "--report") {
        out = Some(PathBuf::from(args.remove(k + 1)));
        args.remove(k);
    }
    let keep = args.iter().any(|a| a == "--keep");
    args.retain(|a| a != "--keep");
    let work = std::env::temp_dir().join(format!("grip-block-timing-{}", std::process::id()));
    for block in timed_blocks() {
        let (name, top) = (block.name, block.top);
        if !args.is_empty() && !args.iter().any(|a| a == name) {
            continue;
        }
        let dir = work.join(name);
        std::fs::create_dir_all(&dir).unwrap();
        let v = dir.join("top.v");
        std::fs::write(&v, (block.verilog)()).unwrap();
        let t = std::time::Instant::now();
        let json = timing::synthesise(&[v.as_path()], top, &dir).unwrap();
        let a = timing::estimate(&json, top, timing::PERIOD_NS).unwrap();
        println!(
            "{name:10} {:>8.3} ns  below 0: {:5}  below margin: {:5}  ({:.0} s)",
            a.worst_slack().unwrap_or(f64::INFINITY),
            report::below(&a, 0.0),
            report::below(&a, report::MARGIN_NS),
            t.elapsed().as_secs_f64()
        );
        if let Some(o) = &out {
            std::fs::create_dir_all(o).unwrap();
            std::fs::write(o.join(format!("{name}.md")), report::markdown(name, &a, 20)).unwrap();
        }
    }
    if keep {
        println!("netlists and Verilog kept in {}", work.display());
    } else {
        let _ = std::fs::remove_dir_all(&work);
    }
}
