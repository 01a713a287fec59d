//! The whole raster core against the model: every depth word and contour bit of the rendered
//! frame and the four counts, per sample. rust-hdl simulation at small frames on small meshes
//! (one core sized exactly for the mesh: the capacity is full); the emitted Verilog in Verilator
//! at the full 200 x 200 frame on the 15 YCB models, and in Icarus on a small case; lint and a
//! Yosys estimate.

use grip_hw::cosim::{raster, Sim};
use grip_hw::testkit::{assert_named_and_lint_clean, work_dir};
use grip_model::raster::Cull;
use grip_model::shapes::ellipsoid;
use std::path::{Path, PathBuf};

fn tmp(name: &str) -> PathBuf {
    work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), name)
}

#[test]
fn rust_hdl_simulation_matches_the_model() {
    let mesh = ellipsoid([0.05, 0.03, 0.02], 20, 12);
    let run = raster::run_for_mesh(&mesh, 24, 5, 7, Cull::Back, (1.8, 3.0)).unwrap();
    let out = raster::run(&[run], Sim::RustHdl, &tmp("raster_rust_hdl")).unwrap();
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
    let runs: Vec<raster::Run> = [(1, Cull::Back), (2, Cull::None)]
        .into_iter()
        .map(|(seed, cull)| {
            raster::run_for_mesh(&soup(seed, 60), 24, 3, seed, cull, (2.0, 3.0)).unwrap()
        })
        .collect();
    assert!(runs.iter().all(|r| r.expected()[0].counts.rendered > 0));
    let out = raster::run(&runs, Sim::RustHdl, &tmp("raster_soup")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

#[test]
fn samples_cover_full_empty_and_near_plane_renders() {
    let mesh = ellipsoid([0.05, 0.03, 0.02], 20, 12);
    let run = raster::run_for_mesh(&mesh, 24, 5, 7, Cull::Back, (1.8, 3.0)).unwrap();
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

/// The 15 YCB models, two random views each plus the empty and near-plane views, 200 x 200.
fn ycb_runs() -> Vec<raster::Run> {
    grip_model::ycb::MODELS
        .iter()
        .enumerate()
        .map(|(k, m)| {
            raster::run_for_mesh(&m.mesh(), 200, 4, 100 + k as u64, Cull::Back, (0.4, 1.2)).unwrap()
        })
        .collect()
}

#[test]
fn emitted_verilog_matches_the_model_in_verilator_on_the_15_models() {
    let runs = ycb_runs();
    let out = raster::run(&runs, Sim::Verilator, &tmp("raster_verilator")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

#[test]
fn emitted_verilog_matches_the_model_in_icarus_on_a_small_case() {
    let mesh = ellipsoid([0.05, 0.03, 0.02], 10, 6);
    let run = raster::run_for_mesh(&mesh, 16, 2, 9, Cull::Back, (1.8, 3.0)).unwrap();
    let out = raster::run(&[run], Sim::Icarus, &tmp("raster_icarus")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

#[test]
fn emitted_verilog_is_lint_clean_and_named_for_vivado() {
    assert_named_and_lint_clean(&tmp("raster_lint"), raster::TOP, &raster::verilog(200));
}
