//! Clocks per iteration of the sampling circuits for M = 620 on real weight distributions: the
//! fixed engine estimates one detection per YCB model on a generated occluded scene, and each
//! iteration's weights go through the circuits' cycle formulas (each proven equal to the
//! simulated circuit by the tests: sorter `6 M + 1031`, resampler the model's reads per draw plus
//! 5, diffuser M + 6, weight unit 20 per sample), with the same resampling stream as the run.
//!
//! Run: `cargo run --release -p grip-hw --example sampling_cycles [seed]`.

use grip_hw::blocks::resampler::{DRAW_OVERHEAD, STEP};
use grip_hw::blocks::{diffuser, sorter, weight_unit};
use grip_model::camera::Camera;
use grip_model::rng::HwRng;
use grip_model::sampling::{start, Detection, FixedEngine, Resampler, SamplerConfig};
use grip_model::scenegen::{generate, Preset};
use grip_model::ycb::MODELS;
use grip_model::{MeshCapacity, Observation, Pose, PoseQ};

fn main() {
    let seed: u64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1);
    let cam = Camera::default();
    let cfg = SamplerConfig::default();
    let m = cfg.samples;
    let size = u64::from(cfg.size);
    println!(
        "M = {m}, frame {size} x {size}: a raster-core sample takes at least {} clocks \
         (its inlier pass streams every pixel once)",
        size * size
    );
    println!(
        "{:<24} {:>5} {:>9} {:>9} {:>9} {:>9} {:>9} {:>8}",
        "model", "iters", "weight", "sort", "resample", "max", "diffuse", "r+d/px"
    );
    let mut worst = 0f64;
    for (k, model) in MODELS.iter().enumerate() {
        let scene = generate(&[model], 1, Preset::Occluded, 1, seed + k as u64, 1, &cam);
        let (_, _, depth) = scene.depths[&1].clone();
        let d = scene
            .detections
            .iter()
            .find(|d| d.category_id == model.obj_id)
            .expect("a detection of the model");
        let det = Detection {
            bbox: d.bbox,
            score: d.score,
        };
        let obs = Observation::from_depth(&cam, depth);
        let mesh = model.mesh();
        let st = start(&det, &obs, &cam, &mesh, &cfg).expect("a start");
        let init: Vec<PoseQ> = st.poses.iter().map(Pose::quantize).collect();
        let view = st.view(&obs);
        let engine = FixedEngine::new(
            mesh.quantize(&MeshCapacity::default()).expect("fits"),
            cam.quantize(),
            &view,
            st.frame,
            &det,
            &cfg,
        );
        let run_seed = 1000 + k as u64;
        let est = engine.run(&init, run_seed, true);
        // replay the resampling stream of the run: M draws after every iteration but the last
        let mut rng = HwRng::new(run_seed);
        let resampled = est.trace.len().saturating_sub(1);
        let mut cycles = Vec::new();
        for rec in est.trace.iter().take(resampled) {
            let rs = Resampler::for_iteration(&rec.weights, cfg.sharpness, STEP);
            let total = rs.total();
            let c: u64 = (0..m)
                .map(|_| u64::from(rs.search(rng.resample.below(total)).1) + DRAW_OVERHEAD)
                .sum();
            cycles.push(c);
        }
        let mean = cycles.iter().sum::<u64>() as f64 / cycles.len().max(1) as f64;
        let max = cycles.iter().copied().max().unwrap_or(0);
        let diffuse = (m + diffuser::LATENCY) as u64;
        let ratio = (max + diffuse) as f64 / (size * size) as f64;
        worst = worst.max(ratio);
        println!(
            "{:<24} {:>5} {:>9} {:>9} {:>9.0} {:>9} {:>9} {:>8.2}",
            model.file_name().trim_end_matches(".obj"),
            est.iterations,
            u64::from(weight_unit::CYCLES) * m as u64,
            sorter::sort_cycles(m),
            mean,
            max,
            diffuse,
            ratio
        );
    }
    println!(
        "worst iteration: resampler + diffuser = {worst:.2} of one raster-core sample's {} clocks",
        size * size
    );
}
