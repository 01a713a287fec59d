use grip_model::compare::frame_for_pose;
use grip_model::synthetic::poses_around;
use grip_model::ycb::find;
use grip_model::{Camera, FixedRenderer, MeshCapacity, Pose, RasterConfig};
fn main() {
    let cam = Camera::default();
    for name in ["011_banana", "005_tomato_soup_can", "003_cracker_box"] {
        let mesh = find(name).unwrap().mesh();
        let truth = Pose {
            t: [0.01, -0.02, 0.7],
            rpy: [-1.9, 0.4, 0.6],
        };
        let frame = frame_for_pose(&cam, truth.t, 200).unwrap();
        let mut r = FixedRenderer::new(
            mesh.quantize(&MeshCapacity::default()).unwrap(),
            cam.quantize(),
            RasterConfig::default(),
            200,
        );
        let (mut v, mut f, mut d, mut cov, mut bb) = (0, 0, 0, 0, 0);
        let poses = poses_around(&truth, 100, 0.02, 0.2, 7);
        for p in &poses {
            let fr = r.render(&p.quantize(), &frame);
            cov += fr.covered_count();
            if let Some((a, b, c, e)) = fr.bounds {
                bb += (b - a + 1) * (e - c + 1);
            }
            v += r.stats.pixels_visited;
            f += r.stats.fragments;
            d += r.stats.triangles_drawn;
        }
        let n = poses.len() as u64;
        println!(
            "{name}: drawn {} visited {} fragments {} covered {} bbox {}",
            d / n,
            v / n,
            f / n,
            cov as u64 / n,
            bb as u64 / n
        );
    }
}
