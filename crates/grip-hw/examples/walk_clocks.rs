//! The traversal's work per sample in the model's terms for the 15 YCB models (the views of the
//! `raster_cycles` example): pixels of the drawn triangles' boxes (what a whole-box walk visits),
//! the skipping walk's clocks (`TriangleSetup::walk_clocks`) and the fragments, means per view.
//!
//! Run: `cargo run --release -p grip-hw --example walk_clocks [views per model]`.

use grip_hw::raster_core::cosim::{is_typical_view, ycb_view_runs};
use grip_model::raster::{FixedRenderer, RasterConfig};
use grip_model::ycb::MODELS;

fn main() {
    let views: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(8);
    println!("| model | box pixels | walk clocks | fragments | walk / box |");
    println!("|---|---|---|---|---|");
    let (mut all_box, mut all_walk, mut all_frags) = (0u64, 0u64, 0u64);
    for (m, run) in MODELS.iter().zip(ycb_view_runs(views)) {
        let cfg = RasterConfig { cull: run.cull };
        let mut r = FixedRenderer::new(run.mesh.clone(), run.cam.quantize(), cfg, run.size);
        let (mut boxes, mut walk, mut frags) = (0u64, 0u64, 0u64);
        let typical = run
            .samples
            .iter()
            .enumerate()
            .filter(|(s, _)| is_typical_view(*s));
        for (_, sample) in typical {
            r.render(&sample.pose, &sample.frame);
            boxes += r.stats.pixels_visited;
            frags += r.stats.fragments;
            walk += r.walk_clocks().iter().sum::<u64>();
        }
        let n = views as u64;
        println!(
            "| {} | {} | {} | {} | {:.2} |",
            m.name,
            boxes / n,
            walk / n,
            frags / n,
            walk as f64 / boxes as f64
        );
        (all_box, all_walk, all_frags) = (all_box + boxes, all_walk + walk, all_frags + frags);
    }
    println!(
        "all views: box pixels {all_box}, walk clocks {all_walk} ({:.2}), fragments {all_frags}",
        all_walk as f64 / all_box as f64
    );
}
