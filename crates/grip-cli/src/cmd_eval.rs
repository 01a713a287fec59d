//! `grip eval`: ADD / ADD-S accuracy of BOP results against a scene's ground truth, per object
//! class, with the accuracy-threshold curves of several result files side by side.

use crate::common::say;
use clap::Args;
use grip_model::image_io::write_all_or_nothing;
use grip_model::metrics::{accuracy_curve, auc, MetricPoints, Rigid, AUC_MAX_M};
use grip_model::scene::{chosen, read_results, ResultRow, Scene};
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
    /// Write every ground-truth instance's errors as CSV (per results file: candidates, the
    /// chosen result's score and ADD(-S) / ADD-S in mm, and the best ADD-S of any candidate,
    /// which shows where a worse hypothesis outscored a better one).
    #[arg(long, value_name = "CSV")]
    pub instances: Option<PathBuf>,
}

/// How one results file did on one ground-truth instance.
#[derive(Clone, Debug, PartialEq)]
pub struct InstanceError {
    pub im_id: u32,
    pub obj_id: u32,
    /// Results for this image and object (the true box's and any false positive's).
    pub candidates: usize,
    /// Score (stage 2's weight) of the result taken as the estimate, if any.
    pub score: Option<f64>,
    /// ADD for non-symmetric, ADD-S for symmetric objects, metres (infinite without a result).
    pub add_or_s: f64,
    /// ADD-S, metres.
    pub add_s: f64,
    /// The lowest ADD-S among all candidates: below `add_s` when a worse-fitting hypothesis
    /// outscored a better one.
    pub best_candidate_add_s: f64,
    /// Visible share of the instance, from the scene's `scene_gt_info.json` when it has one.
    pub visib_fract: Option<f64>,
}

/// Threshold of the "under 2 cm" shares, metres.
const NEAR_M: f64 = 0.02;

/// One row of the table for one results file. The ADD-S AUC scores every object, symmetric or
/// not, by ADD-S (PoseCNN reports it beside the ADD(-S) AUC). It leaves out whether a run chose
/// the right one of a near-symmetric object's orientations, the part of ADD that chance decides
/// most, so two engines' runs on the same detections can be compared without that luck.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Figures {
    /// AUC of ADD for non-symmetric and ADD-S for symmetric objects, 0..100.
    pub auc_add_or_s: f64,
    /// AUC of ADD-S for every object, 0..100.
    pub auc_add_s: f64,
    /// Percent of instances under 2 cm ADD-S.
    pub under_2cm_add_s: f64,
    /// Percent of instances under 2 cm ADD(-S).
    pub under_2cm_add_or_s: f64,
}

impl Figures {
    pub fn of(errs: &[&InstanceError]) -> Figures {
        let e: Vec<f64> = errs.iter().map(|x| x.add_or_s).collect();
        let es: Vec<f64> = errs.iter().map(|x| x.add_s).collect();
        let share = |v: &[f64]| {
            100.0 * v.iter().filter(|&&x| x < NEAR_M).count() as f64 / v.len().max(1) as f64
        };
        Figures {
            auc_add_or_s: auc(&e),
            auc_add_s: auc(&es),
            under_2cm_add_s: share(&es),
            under_2cm_add_or_s: share(&e),
        }
    }
}

/// The visible-fraction bins of the table and the plot: name, lower bound (inclusive), upper
/// bound (exclusive; the last bin holds 1.0).
pub const VISIBILITY_BINS: [(&str, f64, f64); 4] = [
    ("visible < 25%", 0.0, 0.25),
    ("visible 25-50%", 0.25, 0.5),
    ("visible 50-75%", 0.5, 0.75),
    ("visible >= 75%", 0.75, f64::INFINITY),
];

/// The bin of [`VISIBILITY_BINS`] an instance falls in (`None` without a visibility record).
pub fn visibility_bin(e: &InstanceError) -> Option<usize> {
    let v = e.visib_fract?;
    VISIBILITY_BINS
        .iter()
        .position(|&(_, lo, hi)| v >= lo && v < hi)
}

/// The instances of `errs` in bin `bin` of [`VISIBILITY_BINS`].
fn in_bin(errs: &[InstanceError], bin: usize) -> Vec<&InstanceError> {
    errs.iter()
        .filter(|x| visibility_bin(x) == Some(bin))
        .collect()
}

/// Errors of one results file, one per ground-truth instance, in image order.
pub fn evaluate(
    scene: &Scene,
    rows: &[ResultRow],
    meshes: &BTreeMap<u32, (MetricPoints, bool)>,
) -> Result<Vec<InstanceError>, InputError> {
    let mut out = Vec::new();
    for (&im, gts) in &scene.gt {
        for (gi, g) in gts.iter().enumerate() {
            let Some((pts, symmetric)) = meshes.get(&g.obj_id) else {
                continue;
            };
            let candidates = scene.candidates(rows, im, g.obj_id);
            let gt = Rigid::from_bop(&g.cam_r_m2c, &g.cam_t_m2c);
            let add_s_each: Vec<f64> = candidates
                .iter()
                .map(|r| pts.add_s(&Rigid::from_bop(&r.r, &r.t), &gt))
                .collect();
            let best = chosen(&candidates);
            let (add_or_s, es) = match best {
                Some((k, r)) => {
                    let es = add_s_each[k];
                    let e = if *symmetric {
                        es
                    } else {
                        pts.add(&Rigid::from_bop(&r.r, &r.t), &gt)
                    };
                    (e, es)
                }
                None => (f64::INFINITY, f64::INFINITY),
            };
            out.push(InstanceError {
                im_id: im,
                obj_id: g.obj_id,
                candidates: candidates.len(),
                score: best.map(|(_, r)| r.score),
                add_or_s,
                add_s: es,
                best_candidate_add_s: add_s_each.iter().copied().fold(f64::INFINITY, f64::min),
                visib_fract: scene.gt_info.get(&im).map(|v| v[gi].visib_fract),
            });
        }
    }
    Ok(out)
}

/// The per-instance table of `--instances`: one row per results file and ground-truth instance.
fn instances_csv(labels: &[String], all: &[Vec<InstanceError>]) -> String {
    let mut s = String::from(
        "results,im_id,obj_id,object,visib_fract,candidates,score,add_or_s_mm,add_s_mm,best_candidate_add_s_mm\n",
    );
    let mm = |x: f64| {
        if x.is_finite() {
            format!("{:.2}", x * 1000.0)
        } else {
            "inf".into()
        }
    };
    for (l, errs) in labels.iter().zip(all) {
        for e in errs {
            let name = MODELS
                .iter()
                .find(|m| m.obj_id == e.obj_id)
                .map(|m| m.name)
                .unwrap_or("?");
            s += &format!(
                "{l},{},{},{name},{},{},{},{},{},{}\n",
                e.im_id,
                e.obj_id,
                e.visib_fract.map(|x| format!("{x:.3}")).unwrap_or_default(),
                e.candidates,
                e.score.map(|x| format!("{x:.6}")).unwrap_or_default(),
                mm(e.add_or_s),
                mm(e.add_s),
                mm(e.best_candidate_add_s)
            );
        }
    }
    s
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
            meshes.insert(m.obj_id, (MetricPoints::new(&mesh.vertices), m.symmetric));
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
            " | {:>16} {:>9} {:>9} {:>9}",
            format!("{l} AUC ADD(-S)"),
            "AUC ADD-S",
            "<2cm ADD-S",
            "<2cm ADD(-S)"
        );
    }
    say(&header);
    let ids: Vec<u32> = {
        let mut v: Vec<u32> = all[0].iter().map(|e| e.obj_id).collect();
        v.sort_unstable();
        v.dedup();
        v
    };
    let line = |name: &str, pick: &dyn Fn(&InstanceError) -> bool| {
        let mut s = String::new();
        let mut n = 0;
        for errs in &all {
            let picked: Vec<&InstanceError> = errs.iter().filter(|x| pick(x)).collect();
            n = picked.len();
            let r = Figures::of(&picked);
            s += &format!(
                " | {:>16.2} {:>9.2} {:>8.1}% {:>8.1}%",
                r.auc_add_or_s, r.auc_add_s, r.under_2cm_add_s, r.under_2cm_add_or_s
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
        say(&line(name, &|x| x.obj_id == *id));
    }
    say(&line("all", &|_| true));
    // with BOP's visibility records: the same split by how much of each instance is visible
    let by_visibility = all[0].iter().all(|x| x.visib_fract.is_some());
    if by_visibility {
        for (b, &(name, _, _)) in VISIBILITY_BINS.iter().enumerate() {
            let pick: &dyn Fn(&InstanceError) -> bool = &|x| visibility_bin(x) == Some(b);
            if all[0].iter().any(pick) {
                say(&line(&format!("all, {name}"), pick));
            }
        }
    }
    if let Some(p) = &a.plot {
        let th: Vec<f64> = (0..=100).map(|k| AUC_MAX_M * k as f64 / 100.0).collect();
        let curves: Vec<(String, Vec<f64>)> = labels
            .iter()
            .zip(&all)
            .map(|(l, errs)| {
                let e: Vec<f64> = errs.iter().map(|x| x.add_or_s).collect();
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
        let groups: Vec<crate::plot::VisibilityGroup> = if by_visibility {
            VISIBILITY_BINS
                .iter()
                .enumerate()
                .filter_map(|(b, &(name, _, _))| {
                    let n = in_bin(&all[0], b).len();
                    (n > 0).then(|| crate::plot::VisibilityGroup {
                        bin: name.to_string(),
                        instances: n,
                        shares: all
                            .iter()
                            .map(|errs| Figures::of(&in_bin(errs, b)).under_2cm_add_s / 100.0)
                            .collect(),
                    })
                })
                .collect()
        } else {
            Vec::new()
        };
        crate::plot::accuracy_plot(p, &title, &th, &curves, &groups)?;
        say(&format!("wrote {}", p.display()));
    }
    if let Some(p) = &a.instances {
        write_all_or_nothing(&[(p.clone(), instances_csv(&labels, &all).into_bytes())])?;
        say(&format!("wrote {}", p.display()));
    }
    Ok(ExitCode::SUCCESS)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn instance(add_or_s: f64, add_s: f64) -> InstanceError {
        InstanceError {
            im_id: 1,
            obj_id: 2,
            candidates: 1,
            score: Some(0.5),
            add_or_s,
            add_s,
            best_candidate_add_s: add_s,
            visib_fract: None,
        }
    }

    /// A box turned half a turn (ADD 80 mm, ADD-S 5 mm), one found (10 / 10 mm) and one missed
    /// (infinite without a result): each column takes its own error.
    #[test]
    fn instances_fall_in_the_visibility_bin_of_their_fraction() {
        let at = |v: Option<f64>| InstanceError {
            visib_fract: v,
            ..instance(0.01, 0.01)
        };
        for (v, bin) in [
            (0.0, 0),
            (0.249, 0),
            (0.25, 1),
            (0.499, 1),
            (0.5, 2),
            (0.74, 2),
            (0.75, 3),
            (1.0, 3),
        ] {
            assert_eq!(visibility_bin(&at(Some(v))), Some(bin), "visible {v}");
        }
        assert_eq!(visibility_bin(&at(None)), None);
    }

    #[test]
    fn each_column_scores_its_own_error() {
        let errs = [
            instance(0.080, 0.005),
            instance(0.010, 0.010),
            instance(f64::INFINITY, f64::INFINITY),
        ];
        let refs: Vec<&InstanceError> = errs.iter().collect();
        let f = Figures::of(&refs);
        // area under the accuracy curve up to 10 cm, by hand: an error e < 10 cm contributes
        // (10 cm - e) / 10 cm of the full area, a larger one nothing (to a step of the 1,000)
        assert!(
            (f.auc_add_or_s - 100.0 * (0.2 + 0.9) / 3.0).abs() < 0.1,
            "{f:?}"
        );
        assert!(
            (f.auc_add_s - 100.0 * (0.95 + 0.9) / 3.0).abs() < 0.1,
            "{f:?}"
        );
        assert_eq!(f.under_2cm_add_s, 100.0 * 2.0 / 3.0);
        assert_eq!(f.under_2cm_add_or_s, 100.0 / 3.0);
    }
}
