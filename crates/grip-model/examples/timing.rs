//! Split timing of render and score per sample (for optimisation work).
//! Run: `cargo run --release -p grip-model --example timing [model]`.
use grip_model::compare::frame_for_pose;
use grip_model::likelihood::score;
use grip_model::synthetic::{observe, poses_around};
use grip_model::ycb::find;
use grip_model::{Camera, FixedRenderer, MeshCapacity, Pose, RasterConfig, ScoreParams};
use std::time::Instant;

fn main() {
    let name = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "011_banana".into());
    let cam = Camera::default();
    let mesh = find(&name).expect("model").mesh();
    let truth = Pose {
        t: [0.01, -0.02, 0.7],
        rpy: [-1.9, 0.4, 0.6],
    };
    let obs = observe(&mesh, &cam, &truth, 900);
    let frame = frame_for_pose(&cam, truth.t, 200).unwrap();
    let poses: Vec<_> = poses_around(&truth, 620, 0.02, 0.2, 7)
        .iter()
        .map(Pose::quantize)
        .collect();
    let mut r = FixedRenderer::new(
        mesh.quantize(&MeshCapacity::default()).unwrap(),
        cam.quantize(),
        RasterConfig::default(),
        200,
    );
    let p = ScoreParams::default();
    let reps = 20;
    let t0 = Instant::now();
    for _ in 0..reps {
        for q in &poses {
            std::hint::black_box(r.render(q, &frame));
        }
    }
    let render = t0.elapsed().as_secs_f64() / (reps * poses.len()) as f64;
    let frames: Vec<_> = poses
        .iter()
        .take(50)
        .map(|q| r.render(q, &frame).clone())
        .collect();
    let t1 = Instant::now();
    let mut acc = 0;
    for _ in 0..reps * 12 {
        for f in &frames {
            acc += score(f, &frame, &obs, &p).inliers;
        }
    }
    let sc = t1.elapsed().as_secs_f64() / (reps * 12 * frames.len()) as f64;
    println!(
        "{name}: render {:.1} us, score {:.1} us, total {:.1} us = {:.0} samples/s ({acc})",
        render * 1e6,
        sc * 1e6,
        (render + sc) * 1e6,
        1.0 / (render + sc)
    );
}
