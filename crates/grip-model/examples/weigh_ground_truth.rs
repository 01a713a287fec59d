//! Is a miss the likelihood's fault or the search's? For every ground-truth instance of a scene,
//! the fixed-point weight (eq. 7) of the ground-truth pose and of the estimate a results file
//! chose, both in the frame and against the view (the inlier window) of the instance's own
//! detection (the box of its class nearest the ground truth's projection), as the engines weigh
//! them: a miss whose ground truth weighs more than its estimate is the search's (the sampler
//! never reached the better pose), one whose ground truth weighs less is the likelihood's. An
//! estimate whose results-file score is not its weight in this view came from another box (a
//! false positive or a neighbour's detection): when that score is at least the ground truth's
//! weight the miss is counted apart (the other box's hypothesis outweighs even a perfect run on
//! this detection), otherwise like any other miss.
//!
//! `cargo run --release -p grip-model --example weigh_ground_truth -- SCENE RESULTS.csv
//! [MODELS_DIR] [--likelihood paper|occlusion]` (the rule the weights are taken by; the paper's by
//! default) prints one line per instance (visible share, both weights, the estimate's ADD-S,
//! how far the nearest start translation lies from the ground truth across and along the view,
//! the results file's score) and a summary of the misses (ADD-S >= 2 cm).

use grip_model::metrics::{MetricPoints, Rigid};
use grip_model::sampling::{start, Detection, FixedEngine, SamplerConfig};
use grip_model::scene::{chosen, read_detections, read_results, Scene};
use grip_model::ycb::MODELS;
use grip_model::{Likelihood, Mesh, MeshCapacity, MeshQ, MeshUnits, Pose};
use nalgebra::Matrix3;
use std::collections::BTreeMap;
use std::path::PathBuf;

/// A BOP rotation (row-major) and translation (mm) as a pose.
fn pose_of(r: &[f64; 9], t_mm: &[f64; 3]) -> Pose {
    let t = [t_mm[0] / 1000.0, t_mm[1] / 1000.0, t_mm[2] / 1000.0];
    Pose::from_rotation(&Matrix3::from_row_slice(r), t)
}

fn main() {
    let mut args: Vec<String> = std::env::args().collect();
    let fail = |e: grip_model::InputError| -> ! {
        eprintln!("error: {e}");
        std::process::exit(1)
    };
    let mut cfg = SamplerConfig::default();
    if let Some(k) = args.iter().position(|a| a == "--likelihood") {
        let Some(rule) = args.get(k + 1) else {
            fail(grip_model::InputError::new(
                "--likelihood needs a value: paper or occlusion",
            ))
        };
        cfg.score.likelihood = Likelihood::parse(rule).unwrap_or_else(|e| fail(e));
        args.drain(k..k + 2);
    }
    if args.len() < 3 {
        eprintln!("usage: weigh_ground_truth SCENE RESULTS.csv [MODELS_DIR] [--likelihood RULE]");
        std::process::exit(2);
    }
    let scene = Scene::open(&PathBuf::from(&args[1])).unwrap_or_else(|e| fail(e));
    let rows = read_results(&PathBuf::from(&args[2])).unwrap_or_else(|e| fail(e));
    let models = PathBuf::from(args.get(3).map_or("models", String::as_str));
    let dets = read_detections(&scene.dir.join("detections.json")).unwrap_or_else(|e| fail(e));
    // each class's mesh, its hardware form and its metric points, loaded once
    let mut meshes: BTreeMap<u32, (Mesh, MeshQ, MetricPoints)> = BTreeMap::new();
    for m in &MODELS {
        if scene.gt.values().flatten().any(|g| g.obj_id == m.obj_id) {
            let mesh = Mesh::load_obj(&models.join(m.file_name()), MeshUnits::Metres)
                .unwrap_or_else(|e| fail(e));
            let mq = mesh
                .quantize(&MeshCapacity::default())
                .unwrap_or_else(|e| fail(grip_model::InputError::new(e)));
            let pts = MetricPoints::new(&mesh.vertices);
            meshes.insert(m.obj_id, (mesh, mq, pts));
        }
    }
    let (mut search, mut likelihood, mut other_box, mut found) = (0, 0, 0, 0);
    println!(
        "im  object                visib   w_gt   w_est  ADD-S mm  start dxy dz mm  csv score"
    );
    for (&im, gts) in &scene.gt {
        let (cam, obs) = scene.observation(im).unwrap_or_else(|e| fail(e));
        for (gi, g) in gts.iter().enumerate() {
            let Some(m) = MODELS.iter().find(|m| m.obj_id == g.obj_id) else {
                continue;
            };
            let (mesh, mq, pts) = &meshes[&g.obj_id];
            let Some((_, est)) = chosen(&scene.candidates(&rows, im, g.obj_id)) else {
                continue;
            };
            let gt_pose = pose_of(&g.cam_r_m2c, &g.cam_t_m2c);
            // the instance's own detection: its class's box nearest the ground truth's projection
            let Some((pu, pv)) = cam.project(gt_pose.t) else {
                continue;
            };
            let Some(d) = dets
                .iter()
                .filter(|d| d.image_id == im && d.category_id == g.obj_id)
                .min_by(|a, b| {
                    let dist = |d: &&grip_model::scene::DetectionEntry| {
                        let (cx, cy) = (d.bbox[0] + d.bbox[2] / 2.0, d.bbox[1] + d.bbox[3] / 2.0);
                        (cx - pu).powi(2) + (cy - pv).powi(2)
                    };
                    dist(a).total_cmp(&dist(b))
                })
            else {
                continue;
            };
            let det = Detection {
                bbox: d.bbox,
                score: d.score,
            };
            let st = start(&det, &obs, &cam, mesh, &cfg).unwrap_or_else(|e| fail(e));
            let view = st.view(&obs);
            let engine = FixedEngine::new(mq.clone(), cam.quantize(), &view, st.frame, &det, &cfg);
            let est_pose = pose_of(&est.r, &est.t);
            let w = engine.weigh(&[gt_pose.quantize(), est_pose.quantize()]);
            let (w_gt, w_est) = (f64::from(w[0]) / 65536.0, f64::from(w[1]) / 65536.0);
            let e = pts.add_s(
                &Rigid::from_bop(&est.r, &est.t),
                &Rigid::from_bop(&g.cam_r_m2c, &g.cam_t_m2c),
            );
            let visib = scene
                .gt_info
                .get(&im)
                .map_or(f64::NAN, |v| v[gi].visib_fract);
            // the results file's score is the estimate's weight in the view it was found in; when
            // it differs from its weight in this detection's view, another box (a false positive
            // or a neighbour's detection) produced it and outweighed this detection's run
            let from_other_box = (est.score - w_est).abs() > 1e-4;
            let verdict = if e < 0.02 {
                found += 1;
                ""
            } else if from_other_box && est.score >= w_gt {
                other_box += 1;
                "miss: another box outweighs the ground truth"
            } else if w_gt > w_est {
                search += 1;
                "miss: search"
            } else {
                likelihood += 1;
                "miss: likelihood"
            };
            // how far the nearest start translation lies from the ground truth, across and along
            // the view
            let norm = |v: &[f64; 3]| v.iter().map(|x| x * x).sum::<f64>();
            let off = st
                .centres
                .iter()
                .map(|c| [0, 1, 2].map(|k| (c[k] - gt_pose.t[k]) * 1000.0))
                .min_by(|a, b| norm(a).total_cmp(&norm(b)))
                .expect("at least one start depth");
            println!(
                "{im:<3} {:<21} {visib:>5.2} {w_gt:>6.3} {w_est:>7.3} {:>9.1}  {:>6.0} {:>5.0} {:>6.3}  {verdict}",
                m.name,
                e * 1000.0,
                off[0].hypot(off[1]),
                off[2],
                est.score
            );
        }
    }
    println!(
        "found {found}; misses: {search} with the ground truth weighing more than the estimate \
         (search), {likelihood} with it weighing no more (likelihood), {other_box} with an \
         estimate from another box weighing at least the ground truth"
    );
}
