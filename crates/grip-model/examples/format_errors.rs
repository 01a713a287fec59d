//! Measured error of each fixed-point stage against its float twin, the figures in
//! docs/fixed-point.md. Run: `cargo run --release -p grip-model --example format_errors`.

use grip_model::compare::{agreement, frame_for_pose};
use grip_model::float_raster::render_float;
use grip_model::pose::rotation_q16_to_f64;
use grip_model::raster::transform_vertex;
use grip_model::stimulus::{random_view_pose, SplitMix64};
use grip_model::ycb::MODELS;
use grip_model::{Camera, Cull, FixedRenderer, MeshCapacity, RasterConfig};

fn main() {
    let cam = Camera::default();
    let camq = cam.quantize();
    let mut rng = SplitMix64::new(42);
    let (mut rot_q, mut rot_total, mut proj_max, mut proj_sq, mut proj_n) =
        (0.0f64, 0.0f64, 0.0f64, 0.0f64, 0usize);
    let mut depth_errs = Vec::new();
    let mut stats = (0u64, 0u64, 0u64, 0u64, 0u64);
    for m in &MODELS {
        let mesh = m.mesh();
        let mq = mesh.quantize(&MeshCapacity::default()).unwrap();
        let mut r = FixedRenderer::new(mq.clone(), camq, RasterConfig::default(), 200);
        for _ in 0..40 {
            let pose = random_view_pose(&mut rng, &cam, 0.5, 1.0, 20.0);
            let pq = pose.quantize();
            let rq = pq.rotation();
            // rotation: arithmetic error (vs exact R of the quantised angles) and total (vs the pose)
            let rf = rotation_q16_to_f64(&rq);
            rot_q = rot_q.max((rf - pq.to_pose().rotation()).amax());
            rot_total = rot_total.max((rf - pose.rotation()).amax());
            let frame = frame_for_pose(&cam, pose.t, 200).unwrap();
            for (v, vf) in mq.vertices.iter().zip(&mesh.vertices) {
                let s = transform_vertex(&rq, &pq.t, v, &camq, &frame);
                if !s.valid {
                    continue;
                }
                let p = pose.rotation() * nalgebra::Vector3::new(vf[0], vf[1], vf[2])
                    + pose.translation();
                let (u, w) = cam.project([p.x, p.y, p.z]).unwrap();
                let ex = f64::from(s.x) / 16.0 - (u - f64::from(frame.u0));
                let ey = f64::from(s.y) / 16.0 - (w - f64::from(frame.v0));
                let e = ex.hypot(ey);
                proj_max = proj_max.max(e);
                proj_sq += e * e;
                proj_n += 1;
            }
            let f = r.render(&pq, &frame).clone();
            stats.0 += r.stats.vertices;
            stats.1 += r.stats.triangles_drawn;
            stats.2 += r.stats.pixels_visited;
            stats.3 += r.stats.fragments;
            stats.4 += 1;
            let fl = render_float(&mesh, &cam, &frame, &pose, Cull::Back);
            for (a, b) in f.depth.iter().zip(&fl.depth) {
                if *a != 0 && *b > 0.0 {
                    depth_errs.push((f64::from(*a) - b).abs());
                }
            }
            let _ = agreement(&f, &fl);
        }
    }
    depth_errs.sort_by(f64::total_cmp);
    let pct = |p: f64| depth_errs[((depth_errs.len() - 1) as f64 * p) as usize];
    println!("poses: {} (40 per model, 0.5-1 m)", stats.4);
    println!("rotation entries: vs exact R of the 16-bit angles max {rot_q:.2e} (table index rounding + products), vs the unquantised pose max {rot_total:.2e}");
    println!(
        "vertex projection: error max {proj_max:.4} px, rms {:.4} px over {proj_n} vertices",
        (proj_sq / proj_n as f64).sqrt()
    );
    println!(
        "depth (pixels both engines cover, fixed mm word vs exact float): median {:.3} mm, p90 {:.3} mm, p99 {:.3} mm, p99.9 {:.2} mm",
        pct(0.5), pct(0.9), pct(0.99), pct(0.999)
    );
    let n = stats.4 as f64;
    println!(
        "work per sample: {:.0} vertices, {:.0} triangles drawn, {:.0} pixels visited, {:.0} fragments",
        stats.0 as f64 / n, stats.1 as f64 / n, stats.2 as f64 / n, stats.3 as f64 / n
    );
}
