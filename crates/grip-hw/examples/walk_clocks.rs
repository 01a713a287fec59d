//! The traversal's work per sample in the model's terms for the 15 YCB models (the views of the
//! `raster_cycles` example): pixels of the drawn triangles' boxes (what a whole-box walk visits),
//! the skipping walk's clocks (`TriangleSetup::walk_clocks`) and the fragments, means per view.
//!
//! Run: `cargo run --release -p grip-hw --example walk_clocks [views per model]`.

use grip_hw::cosim::raster::run_for_mesh;
use grip_model::raster::{Cull, FixedRenderer, RasterConfig};
use grip_model::ycb::MODELS;

fn main() {
    let views: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(8);
    println!("| model | box pixels | walk clocks | fragments | walk / box |");
    println!("|---|---|---|---|---|");
    let (mut all_box, mut all_walk, mut all_frags) = (0u64, 0u64, 0u64);
    for (k, m) in MODELS.iter().enumerate() {
        let run = run_for_mesh(
            &m.mesh(),
            200,
            views + 2,
            500 + k as u64,
            Cull::Back,
            (0.5, 1.0),
        )
        .expect("a run");
        let cfg = RasterConfig { cull: run.cull };
        let mut r = FixedRenderer::new(run.mesh.clone(), run.cam.quantize(), cfg, run.size);
        let (mut boxes, mut walk, mut frags) = (0u64, 0u64, 0u64);
        // samples 1 and 2 are the empty and near-plane views; typical ones are the rest
        let typical = run
            .samples
            .iter()
            .enumerate()
            .filter(|(s, _)| *s != 1 && *s != 2);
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
