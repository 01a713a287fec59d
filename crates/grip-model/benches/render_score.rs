//! Render + inlier scoring of 620 samples (one iteration of the paper's sampler) in a 200 x 200
//! frame, fixed-point engine, one core. Aim: >= 20,000 samples/s for ~1,000 triangles.
//! Run: `cargo bench -p grip-model --bench render_score`.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use grip_model::compare::frame_for_pose;
use grip_model::likelihood::score;
use grip_model::synthetic::{observe, poses_around};
use grip_model::ycb::find;
use grip_model::{Camera, FixedRenderer, MeshCapacity, Pose, RasterConfig, ScoreParams};

const SAMPLES: usize = 620;

fn bench(c: &mut Criterion) {
    let cam = Camera::default();
    let mut group = c.benchmark_group("render_score_620");
    group.throughput(Throughput::Elements(SAMPLES as u64));
    group.sample_size(20);
    for name in ["011_banana", "005_tomato_soup_can", "003_cracker_box"] {
        let model = find(name).unwrap();
        let mesh = model.mesh();
        let truth = Pose {
            t: [0.01, -0.02, 0.7],
            rpy: [-1.9, 0.4, 0.6],
        };
        let obs = observe(&mesh, &cam, &truth, 900);
        let frame = frame_for_pose(&cam, truth.t, 200).unwrap();
        let poses: Vec<_> = poses_around(&truth, SAMPLES, 0.02, 0.2, 7)
            .iter()
            .map(Pose::quantize)
            .collect();
        let mq = mesh.quantize(&MeshCapacity::default()).unwrap();
        let tris = mq.triangles.len();
        let mut r = FixedRenderer::new(mq, cam.quantize(), RasterConfig::default(), 200);
        let params = ScoreParams::default();
        group.bench_function(format!("{name}_{tris}tri"), |b| {
            b.iter(|| {
                let mut acc = 0u64;
                for p in &poses {
                    let f = r.render(p, &frame);
                    acc += u64::from(score(f, &frame, &obs, &params).inliers);
                }
                acc
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
