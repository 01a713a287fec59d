//! The whole raster core against the model: every depth word and contour bit of the rendered
//! frame and the four counts, per sample. rust-hdl simulation at small frames on small meshes
//! (one core sized exactly for the mesh: the capacity is full; a mesh that fills the triangle
//! queue to its credit limit); the emitted Verilog in Verilator
//! at the full 200 x 200 frame on the 15 YCB models, and in Icarus on a small case; lint and a
//! Yosys estimate.

use grip_hw::raster_core::{self, cosim};
use grip_hw::verify::testkit::{assert_named_and_lint_clean, tier, work_dir};
use grip_hw::verify::Sim;
use grip_model::raster::Cull;
use grip_model::shapes::ellipsoid;
use std::path::{Path, PathBuf};

fn tmp(name: &str) -> PathBuf {
    work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), name)
}

#[test]
fn rust_hdl_simulation_matches_the_model() {
    let mesh = ellipsoid([0.05, 0.03, 0.02], 20, 12);
    let run = cosim::run_for_mesh(&mesh, 24, 5, 7, Cull::Back, (1.8, 3.0)).unwrap();
    let out = cosim::run(&[run], Sim::RustHdl, &tmp("raster_rust_hdl")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

/// A random triangle soup in a 12 cm cube: any winding, slivers, and degenerate triangles (a
/// repeated vertex index or a repeated position).
fn soup(seed: u64, triangles: usize) -> grip_model::Mesh {
    let mut r = grip_model::stimulus::SplitMix64::new(seed);
    let mut vertices: Vec<[f64; 3]> = (0..triangles)
        .map(|_| [0; 3].map(|_| r.range(-0.06, 0.06)))
        .collect();
    vertices.push(vertices[0]);
    let n = vertices.len() as u64;
    let tris = (0..triangles)
        .map(|k| {
            let a = (r.next_u64() % n) as u32;
            let b = (r.next_u64() % n) as u32;
            let c = if k % 9 == 0 {
                a
            } else {
                (r.next_u64() % n) as u32
            };
            [a, b, c]
        })
        .collect();
    grip_model::Mesh {
        vertices,
        triangles: tris,
    }
}

#[test]
fn rust_hdl_simulation_matches_the_model_on_random_soups_both_cull_modes() {
    let runs: Vec<cosim::Run> = [(1, Cull::Back), (2, Cull::None)]
        .into_iter()
        .map(|(seed, cull)| {
            cosim::run_for_mesh(&soup(seed, 60), 24, 3, seed, cull, (2.0, 3.0)).unwrap()
        })
        .collect();
    assert!(runs.iter().all(|r| r.expected()[0].counts.rendered > 0));
    let out = cosim::run(&runs, Sim::RustHdl, &tmp("raster_soup")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

/// One large triangle first (its walk covers about the whole frame), then 60 small ones near
/// the middle facing (1, 1, 1): drawn in any view with `Cull::None`.
fn long_walk_then_small_triangles() -> grip_model::Mesh {
    let mut r = grip_model::stimulus::SplitMix64::new(32);
    let mut vertices = vec![[-0.1, -0.1, 0.0], [0.1, -0.1, 0.0], [0.0, 0.12, 0.0]];
    let mut triangles = vec![[0, 1, 2]];
    for _ in 0..60 {
        let c = [0; 3].map(|_| r.range(-0.008, 0.008));
        let k = vertices.len() as u32;
        vertices.push([c[0] + 0.005, c[1], c[2]]);
        vertices.push([c[0], c[1] + 0.005, c[2]]);
        vertices.push([c[0], c[1], c[2] + 0.005]);
        triangles.push([k, k + 1, k + 2]);
    }
    grip_model::Mesh {
        vertices,
        triangles,
    }
}

#[test]
fn the_queue_fills_to_its_credit_limit_behind_a_long_walk() {
    use grip_hw::raster_core::{RasterCore, FIFO_DEPTH};
    use grip_model::raster::{FixedRenderer, RasterConfig};
    use rust_hdl::prelude::Block as _;
    let run = cosim::run_for_mesh(
        &long_walk_then_small_triangles(),
        24,
        6,
        11,
        Cull::None,
        (1.8, 2.4),
    )
    .unwrap();
    // the precondition, from the model: in some view the first triangle's walk lasts long enough
    // for the fetch (two triangles every 3 clocks) to fill the queue, and more drawn triangles follow
    // than the queue and the traversal's 3 precompute slots hold, so the fetch must wait for
    // credits there
    let cfg = RasterConfig { cull: run.cull };
    let mut r = FixedRenderer::new(run.mesh.clone(), run.cam.quantize(), cfg, run.size);
    let full = run
        .samples
        .iter()
        .filter(|s| {
            r.render(&s.pose, &s.frame);
            let walks = r.walk_clocks();
            walks.len() > FIFO_DEPTH + 8 && walks[0] > 4 * (FIFO_DEPTH as u64 + 8)
        })
        .count();
    assert!(full >= 2, "only {full} views fill the queue");
    let out = cosim::run(
        std::slice::from_ref(&run),
        Sim::RustHdl,
        &tmp("raster_queue"),
    )
    .unwrap();
    assert!(out.bit_exact(), "{out:?}");
    // the limit is tight: 6 credits more overrun the queue in those views
    let loose = cosim::run_rust_hdl_on(std::slice::from_ref(&run), |r| {
        let mut uut = RasterCore::new(
            r.size as usize,
            r.mesh.vertices.len(),
            r.mesh.triangles.len(),
        )
        .with_credit_limit(FIFO_DEPTH + 6);
        uut.connect_all();
        uut.pass_go.next = true;
        uut
    });
    assert!(
        !loose.bit_exact(),
        "a credit limit of {} passed: {loose:?}",
        FIFO_DEPTH + 6
    );
}

#[test]
fn samples_cover_full_empty_and_near_plane_renders() {
    let mesh = ellipsoid([0.05, 0.03, 0.02], 20, 12);
    let run = cosim::run_for_mesh(&mesh, 24, 5, 7, Cull::Back, (1.8, 3.0)).unwrap();
    let e = run.expected();
    assert!(
        e[0].counts.rendered > 20 && e[0].counts.edges > 0,
        "{:?}",
        e[0].counts
    );
    assert_eq!(e[1].counts.rendered, 0, "behind the camera: empty");
    // the near view: some vertices in front of the camera but nearer than the near plane (their
    // triangles are clipped), other triangles drawn
    let s = &run.samples[2];
    let r = grip_model::pose::rotation_q16(s.pose.rpy);
    let cam = run.cam.quantize();
    let too_near = run
        .mesh
        .vertices
        .iter()
        .map(|v| grip_model::raster::transform_vertex(&r, &s.pose.t, v, &cam, &s.frame))
        .filter(|sv| sv.z > 0 && sv.z < grip_model::fixed::Z_NEAR_L)
        .count();
    assert!(too_near > 0, "no vertex crosses the near plane");
    assert!(
        e[2].stats.triangles_drawn > 0 && e[2].counts.rendered > 0,
        "{:?} {:?}",
        e[2].counts,
        e[2].stats
    );
}

/// The 15 YCB models, 200 x 200: the empty and near-plane views and random ones (two each in
/// the default tier, ten in the full tier); every other model by the occlusion rule, behind a
/// bar.
fn ycb_runs() -> Vec<cosim::Run> {
    let views = tier(4, 12);
    grip_model::ycb::MODELS
        .iter()
        .enumerate()
        .map(|(k, m)| {
            cosim::run_for_mesh(
                &m.mesh(),
                200,
                views,
                100 + k as u64,
                Cull::Back,
                (0.4, 1.2),
            )
            .map(|r| {
                if k % 2 == 1 {
                    cosim::with_occluder(r)
                } else {
                    r
                }
            })
            .unwrap()
        })
        .collect()
}

/// Behind the bar the occlusion rule's denominators are smaller than the paper's, and the
/// inliers are the same: the runs of the occlusion rule exercise it.
#[test]
fn the_occluder_leaves_pixels_out_of_the_denominators() {
    let mesh = grip_model::ycb::MODELS[0].mesh();
    let plain = cosim::run_for_mesh(&mesh, 200, 4, 3, Cull::Back, (0.4, 1.2)).unwrap();
    let mut run = cosim::with_occluder(plain);
    let occlusion = run.expected();
    run.params.likelihood = grip_model::Likelihood::Paper;
    let by_paper = run.expected();
    let (mut fewer, mut fewer_edges) = (0, 0);
    for (o, p) in occlusion.iter().zip(&by_paper) {
        assert_eq!(o.counts.inliers, p.counts.inliers);
        assert_eq!(o.counts.edge_inliers, p.counts.edge_inliers);
        assert!(o.counts.rendered <= p.counts.rendered && o.counts.edges <= p.counts.edges);
        fewer += usize::from(o.counts.rendered < p.counts.rendered);
        fewer_edges += usize::from(o.counts.edges < p.counts.edges);
    }
    assert!(
        fewer >= 2 && fewer_edges >= 1,
        "{fewer} ({fewer_edges}) samples with occluded (contour) pixels"
    );
}

#[test]
fn emitted_verilog_matches_the_model_in_verilator_on_the_15_models() {
    let runs = ycb_runs();
    let out = cosim::run(&runs, Sim::Verilator, &tmp("raster_verilator")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

#[test]
fn emitted_verilog_matches_the_model_in_icarus_on_a_small_case() {
    let mesh = ellipsoid([0.05, 0.03, 0.02], 10, 6);
    let run = cosim::run_for_mesh(&mesh, 16, 2, 9, Cull::Back, (1.8, 3.0)).unwrap();
    let behind = cosim::with_occluder(run.clone());
    let out = cosim::run(&[run, behind], Sim::Icarus, &tmp("raster_icarus")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

#[test]
fn emitted_verilog_is_lint_clean_and_named_for_vivado() {
    assert_named_and_lint_clean(
        &tmp("raster_lint"),
        raster_core::MODULE,
        &raster_core::verilog(200),
    );
}
