//! Clocks per sample of the emitted raster core (Verilator, 200 x 200 frame) for the 15 YCB
//! models at typical poses, next to the design's lower bound (every vertex, every box pixel of a
//! drawn triangle and every frame pixel of the inlier pass once), and the simulators' speed.
//!
//! Run: `cargo run --release -p grip-hw --example raster_cycles [views per model]`.

use grip_hw::raster_core::cosim;
use grip_hw::verify::bench::run_with_transcript;
use grip_hw::verify::Sim;
use grip_model::ycb::MODELS;

fn main() {
    let views: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(8);
    let runs = cosim::ycb_view_runs(views);
    let work = std::env::temp_dir().join("grip-raster-cycles");
    let bench = cosim::bench(&runs);
    let (out, text, seconds) = run_with_transcript(&bench, Sim::Verilator, &work).expect("run");
    assert!(out.bit_exact(), "{out:?}");
    let clocks: Vec<(u64, u64)> = text
        .lines()
        .filter_map(|l| {
            let rest = l.trim().strip_prefix("sample ")?;
            let (_, r) = rest.split_once(": ")?;
            let (c, b) = r.split_once(" clocks, bound ")?;
            Some((c.parse().ok()?, b.trim().parse().ok()?))
        })
        .collect();
    println!(
        "| model | triangles | clocks per sample (mean) | lower bound (mean) | over the bound, mean | worst view |"
    );
    println!("|---|---|---|---|---|---|");
    let per = views + 2;
    let (mut all_c, mut all_b, mut worst) = (0u64, 0u64, 0f64);
    for (k, m) in MODELS.iter().enumerate() {
        let typical: Vec<(u64, u64)> = (0..per)
            .filter(|&s| cosim::is_typical_view(s))
            .map(|s| clocks[k * per + s])
            .collect();
        let c: u64 = typical.iter().map(|x| x.0).sum();
        let b: u64 = typical.iter().map(|x| x.1).sum();
        let w = typical
            .iter()
            .map(|&(c, b)| c as f64 / b as f64 - 1.0)
            .fold(0.0, f64::max);
        worst = worst.max(w);
        all_c += c;
        all_b += b;
        println!(
            "| {} | {} | {:.0} | {:.0} | {:.1}% | {:.1}% |",
            m.file_name().trim_end_matches(".obj"),
            runs[k].mesh.triangles.len(),
            c as f64 / typical.len() as f64,
            b as f64 / typical.len() as f64,
            100.0 * (c as f64 / b as f64 - 1.0),
            100.0 * w
        );
    }
    println!(
        "all typical views: {:.1}% over the bound on average, worst view {:.1}%",
        100.0 * (all_c as f64 / all_b as f64 - 1.0),
        100.0 * worst
    );
    println!(
        "Verilator: {} clocks in {seconds:.1} s = {:.2} M clocks/s (run only, build excluded)",
        out.cycles,
        out.cycles as f64 / seconds / 1e6
    );
}
