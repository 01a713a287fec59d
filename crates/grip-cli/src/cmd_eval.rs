//! `grip eval`: ADD / ADD-S accuracy of BOP results against a scene's ground truth, per object
//! class, with the accuracy-threshold curves of several result files side by side.

use crate::common::say;
use clap::Args;
use grip_model::metrics::{accuracy_curve, add, add_s, auc, metric_points, Rigid, AUC_MAX_M};
use grip_model::scene::{read_results, ResultRow, Scene};
use grip_model::ycb::MODELS;
use grip_model::{InputError, Mesh, MeshUnits};
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Args, Debug)]
pub struct EvalArgs {
    /// BOP scene folder with scene_gt.json.
    #[arg(long, value_name = "DIR")]
    pub scene: PathBuf,
    /// BOP results CSV (repeat to compare engines).
    #[arg(long, value_name = "CSV", required = true)]
    pub results: Vec<PathBuf>,
    /// Names of the result files in the table and plot (default: the file stems).
    #[arg(long, value_name = "NAME")]
    pub label: Vec<String>,
    /// Folder with the object meshes, named as `grip models` writes them.
    #[arg(long, value_name = "DIR", default_value = "models")]
    pub models: PathBuf,
    /// Write the accuracy-threshold curves as a PNG.
    #[arg(long, value_name = "PNG")]
    pub plot: Option<PathBuf>,
}

/// Errors of one results file per ground-truth instance: (obj_id, ADD(-S), ADD-S) in metres.
pub type InstanceErrors = Vec<(u32, f64, f64)>;

pub fn evaluate(
    scene: &Scene,
    rows: &[ResultRow],
    meshes: &BTreeMap<u32, (Vec<[f64; 3]>, bool)>,
) -> Result<InstanceErrors, InputError> {
    let mut out = Vec::new();
    for (&im, gts) in &scene.gt {
        for g in gts {
            let Some((pts, symmetric)) = meshes.get(&g.obj_id) else {
                continue;
            };
            // the estimate of an instance: the result for its image and object with the highest
            // score (stage 2's weight), so a false-positive box loses to a better hypothesis
            let best = rows
                .iter()
                .filter(|r| {
                    r.im_id == im
                        && r.obj_id == g.obj_id
                        && scene.scene_id.is_none_or(|s| s == r.scene_id)
                })
                .max_by(|a, b| a.score.total_cmp(&b.score));
            let gt = Rigid::from_bop(&g.cam_r_m2c, &g.cam_t_m2c);
            let (e, es) = match best {
                Some(r) => {
                    let est = Rigid::from_bop(&r.r, &r.t);
                    let es = add_s(pts, &est, &gt);
                    (if *symmetric { es } else { add(pts, &est, &gt) }, es)
                }
                None => (f64::INFINITY, f64::INFINITY),
            };
            out.push((g.obj_id, e, es));
        }
    }
    Ok(out)
}

pub fn run(a: EvalArgs) -> Result<ExitCode, InputError> {
    let scene = Scene::open(&a.scene)?;
    if scene.gt.is_empty() {
        return Err(InputError::new(format!(
            "--scene '{}': no scene_gt.json ground truth",
            a.scene.display()
        )));
    }
    let mut meshes = BTreeMap::new();
    for m in &MODELS {
        let path = a.models.join(m.file_name());
        if scene.gt.values().flatten().any(|g| g.obj_id == m.obj_id) {
            let mesh = Mesh::load_obj(&path, MeshUnits::Metres)?;
            meshes.insert(m.obj_id, (metric_points(&mesh.vertices), m.symmetric));
        }
    }
    let labels: Vec<String> = (0..a.results.len())
        .map(|k| {
            a.label.get(k).cloned().unwrap_or_else(|| {
                a.results[k]
                    .file_stem()
                    .map(|s| s.to_string_lossy().into_owned())
                    .unwrap_or_default()
            })
        })
        .collect();
    // only the objects some results file estimated are scored
    let files: Vec<Vec<ResultRow>> = a
        .results
        .iter()
        .map(|p| read_results(p))
        .collect::<Result<_, _>>()?;
    meshes.retain(|id, _| files.iter().flatten().any(|r| r.obj_id == *id));
    if meshes.is_empty() {
        return Err(InputError::new(
            "--results: no result is for an object of the scene's ground truth",
        ));
    }
    let mut all = Vec::new();
    for rows in &files {
        all.push(evaluate(&scene, rows, &meshes)?);
    }
    // table: per class and overall, one column group per results file
    let mut header = format!("{:<24} {:>4}", "object", "n");
    for l in &labels {
        header += &format!(
            " | {:>16} {:>9} {:>9}",
            format!("{l} AUC ADD(-S)"),
            "<2cm ADD-S",
            "<2cm ADD(-S)"
        );
    }
    say(&header);
    let ids: Vec<u32> = {
        let mut v: Vec<u32> = all[0].iter().map(|e| e.0).collect();
        v.sort_unstable();
        v.dedup();
        v
    };
    let line = |name: &str, pick: &dyn Fn(u32) -> bool| {
        let mut s = String::new();
        let mut n = 0;
        for errs in &all {
            let e: Vec<f64> = errs.iter().filter(|x| pick(x.0)).map(|x| x.1).collect();
            let es: Vec<f64> = errs.iter().filter(|x| pick(x.0)).map(|x| x.2).collect();
            n = e.len();
            let share = |v: &[f64]| {
                100.0 * v.iter().filter(|&&x| x < 0.02).count() as f64 / v.len().max(1) as f64
            };
            s += &format!(
                " | {:>16.2} {:>8.1}% {:>8.1}%",
                auc(&e),
                share(&es),
                share(&e)
            );
        }
        format!("{name:<24} {n:>4}{s}")
    };
    for id in &ids {
        let name = MODELS
            .iter()
            .find(|m| m.obj_id == *id)
            .map(|m| m.name)
            .unwrap_or("?");
        say(&line(name, &|o| o == *id));
    }
    say(&line("all", &|_| true));
    if let Some(p) = &a.plot {
        let th: Vec<f64> = (0..=100).map(|k| AUC_MAX_M * k as f64 / 100.0).collect();
        let curves: Vec<(String, Vec<f64>)> = labels
            .iter()
            .zip(&all)
            .map(|(l, errs)| {
                let e: Vec<f64> = errs.iter().map(|x| x.1).collect();
                (format!("{l} (AUC {:.1})", auc(&e)), accuracy_curve(&e, &th))
            })
            .collect();
        // the last two components of the scene path name the plot (e.g. occluded/000001)
        let comps: Vec<String> = a
            .scene
            .components()
            .map(|c| c.as_os_str().to_string_lossy().into_owned())
            .collect();
        let title = format!(
            "ADD(-S), {}",
            comps[comps.len().saturating_sub(2)..].join("/")
        );
        crate::plot::accuracy_plot(p, &title, &th, &curves)?;
        say(&format!("wrote {}", p.display()));
    }
    Ok(ExitCode::SUCCESS)
}
