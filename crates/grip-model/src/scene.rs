//! BOP scenes, COCO-style detections and BOP results, as the interface specification fixes them.

use crate::camera::Camera;
use crate::image_io::{encode_depth, read_depth_png, write_all_or_nothing};
use crate::likelihood::Observation;
use crate::InputError;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// One entry of `scene_camera.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CameraEntry {
    /// Row-major 3x3 intrinsics.
    #[serde(rename = "cam_K")]
    pub cam_k: [f64; 9],
    /// Millimetres per depth-PNG unit.
    pub depth_scale: f64,
}

/// One entry of `scene_gt.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GtEntry {
    #[serde(rename = "cam_R_m2c")]
    pub cam_r_m2c: [f64; 9],
    /// Millimetres.
    pub cam_t_m2c: [f64; 3],
    pub obj_id: u32,
}

/// One entry of `scene_gt_info.json` (BOP): how much of a ground-truth instance the image shows.
/// Boxes are `[x, y, width, height]` in pixels, `[-1, -1, -1, -1]` when empty.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GtInfoEntry {
    /// Box of the object's whole projection, as if nothing occluded it.
    pub bbox_obj: [i64; 4],
    /// Box of its visible pixels.
    pub bbox_visib: [i64; 4],
    /// Pixels of its whole projection.
    pub px_count_all: u64,
    /// Visible pixels with a depth value.
    pub px_count_valid: u64,
    /// Visible pixels.
    pub px_count_visib: u64,
    /// `px_count_visib / px_count_all` (0 when the projection is empty).
    pub visib_fract: f64,
}

/// A stage-1 detection in the COCO-style form of BOP's default detections.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DetectionEntry {
    pub scene_id: u32,
    pub image_id: u32,
    pub category_id: u32,
    pub bbox: [f64; 4],
    pub score: f64,
}

/// A BOP scene folder.
#[derive(Clone, Debug)]
pub struct Scene {
    pub dir: PathBuf,
    /// The numeric folder name, when it is one.
    pub scene_id: Option<u32>,
    pub cameras: BTreeMap<u32, CameraEntry>,
    pub gt: BTreeMap<u32, Vec<GtEntry>>,
    /// `scene_gt_info.json` when the folder has one: per image, one entry per `gt` entry.
    pub gt_info: BTreeMap<u32, Vec<GtInfoEntry>>,
}

fn read_json<T: for<'de> Deserialize<'de>>(path: &Path) -> Result<T, InputError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| InputError::new(format!("'{}': cannot read: {e}", path.display())))?;
    serde_json::from_str(&text).map_err(|e| {
        InputError::new(format!(
            "'{}': not valid for this file: {e}",
            path.display()
        ))
    })
}

fn keyed<T>(m: BTreeMap<String, T>, path: &Path) -> Result<BTreeMap<u32, T>, InputError> {
    m.into_iter()
        .map(|(k, v)| {
            k.parse::<u32>().map(|id| (id, v)).map_err(|_| {
                InputError::new(format!(
                    "'{}': key '{k}' is not an image id",
                    path.display()
                ))
            })
        })
        .collect()
}

impl Scene {
    pub fn open(dir: &Path) -> Result<Scene, InputError> {
        if !dir.is_dir() {
            return Err(InputError::new(format!(
                "--scene '{}': not a folder",
                dir.display()
            )));
        }
        let cam_path = dir.join("scene_camera.json");
        let cameras: BTreeMap<String, CameraEntry> = read_json(&cam_path)?;
        let cameras = keyed(cameras, &cam_path)?;
        if cameras.is_empty() {
            return Err(InputError::new(format!(
                "'{}': no images",
                cam_path.display()
            )));
        }
        let gt_path = dir.join("scene_gt.json");
        let gt = if gt_path.exists() {
            let g: BTreeMap<String, Vec<GtEntry>> = read_json(&gt_path)?;
            keyed(g, &gt_path)?
        } else {
            BTreeMap::new()
        };
        let info_path = dir.join("scene_gt_info.json");
        let gt_info = if info_path.exists() {
            let g: BTreeMap<String, Vec<GtInfoEntry>> = read_json(&info_path)?;
            let g = keyed(g, &info_path)?;
            for (im, entries) in &g {
                let n_gt = gt.get(im).map_or(0, Vec::len);
                if entries.len() != n_gt {
                    return Err(InputError::new(format!(
                        "'{}': image {im} has {} entries, scene_gt.json {n_gt}",
                        info_path.display(),
                        entries.len()
                    )));
                }
            }
            g
        } else {
            BTreeMap::new()
        };
        let scene_id = dir
            .file_name()
            .and_then(|n| n.to_str())
            .and_then(|n| n.parse().ok());
        Ok(Scene {
            dir: dir.to_path_buf(),
            scene_id,
            cameras,
            gt,
            gt_info,
        })
    }

    pub fn depth_path(&self, image_id: u32) -> PathBuf {
        self.dir.join("depth").join(format!("{image_id:06}.png"))
    }

    /// The camera and the observation (depth in mm, eq. 6 edges) of one image.
    pub fn observation(&self, image_id: u32) -> Result<(Camera, Observation), InputError> {
        let entry = self.cameras.get(&image_id).ok_or_else(|| {
            InputError::new(format!(
                "image {image_id} is not in '{}'",
                self.dir.join("scene_camera.json").display()
            ))
        })?;
        let path = self.depth_path(image_id);
        let (w, h, raw) = read_depth_png(&path)?;
        let k = entry.cam_k;
        let cam = Camera {
            fx: k[0],
            fy: k[4],
            cx: k[2],
            cy: k[5],
            width: w,
            height: h,
        };
        cam.validate().map_err(|e| {
            InputError::new(format!(
                "image {image_id}: cam_K {k:?} with the {w}x{h} depth image: {e}"
            ))
        })?;
        let s = entry.depth_scale;
        if !s.is_finite() || s <= 0.0 {
            return Err(InputError::new(format!(
                "image {image_id}: depth_scale {s} is not positive"
            )));
        }
        let depth = raw
            .iter()
            .map(|&d| (f64::from(d) * s).round().min(65535.0) as u16)
            .collect::<Vec<_>>();
        let obs = Observation::from_depth(&cam, depth);
        Ok((cam, obs))
    }
}

/// Read a detections file.
pub fn read_detections(path: &Path) -> Result<Vec<DetectionEntry>, InputError> {
    read_json(path)
}

/// One row of a BOP results CSV.
#[derive(Clone, Debug, PartialEq)]
pub struct ResultRow {
    pub scene_id: u32,
    pub im_id: u32,
    pub obj_id: u32,
    pub score: f64,
    pub r: [f64; 9],
    /// Millimetres.
    pub t: [f64; 3],
    pub time: f64,
}

pub const RESULTS_HEADER: &str = "scene_id,im_id,obj_id,score,R,t,time";

impl Scene {
    /// The results for one image and object of this scene (of any scene when the folder name is
    /// not a scene id): the true box's and any false positive's.
    pub fn candidates<'a>(
        &self,
        rows: &'a [ResultRow],
        im: u32,
        obj_id: u32,
    ) -> Vec<&'a ResultRow> {
        rows.iter()
            .filter(|r| {
                r.im_id == im && r.obj_id == obj_id && self.scene_id.is_none_or(|s| s == r.scene_id)
            })
            .collect()
    }
}

/// The estimate of an instance among its candidates: the highest score (stage 2's weight), so
/// a false-positive box loses to a better hypothesis; the last of equal scores.
pub fn chosen<'a>(candidates: &[&'a ResultRow]) -> Option<(usize, &'a ResultRow)> {
    candidates
        .iter()
        .copied()
        .enumerate()
        .max_by(|a, b| a.1.score.total_cmp(&b.1.score))
}

/// BOP results CSV text.
pub fn results_csv(rows: &[ResultRow]) -> String {
    let mut s = String::from(RESULTS_HEADER);
    s.push('\n');
    for r in rows {
        let join = |v: &[f64]| {
            v.iter()
                .map(|x| format!("{x:.9}"))
                .collect::<Vec<_>>()
                .join(" ")
        };
        s += &format!(
            "{},{},{},{:.6},{},{},{:.6}\n",
            r.scene_id,
            r.im_id,
            r.obj_id,
            r.score,
            join(&r.r),
            join(&r.t),
            r.time
        );
    }
    s
}

/// Parse a BOP results CSV.
pub fn read_results(path: &Path) -> Result<Vec<ResultRow>, InputError> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path)
        .map_err(|e| InputError::new(format!("results '{name}': cannot read: {e}")))?;
    let mut lines = text.lines();
    if lines.next().map(str::trim) != Some(RESULTS_HEADER) {
        return Err(InputError::new(format!(
            "results '{name}': the header is not '{RESULTS_HEADER}'"
        )));
    }
    let mut rows = Vec::new();
    for (k, line) in lines.enumerate().filter(|(_, l)| !l.trim().is_empty()) {
        let bad = || InputError::new(format!("results '{name}': line {} is malformed", k + 2));
        let f: Vec<&str> = line.split(',').collect();
        if f.len() != 7 {
            return Err(bad());
        }
        let nums = |s: &str, n: usize| -> Result<Vec<f64>, InputError> {
            let v: Vec<f64> = s
                .split_whitespace()
                .map(|x| x.parse().map_err(|_| bad()))
                .collect::<Result<_, _>>()?;
            if v.len() != n || v.iter().any(|x| !x.is_finite()) {
                return Err(bad());
            }
            Ok(v)
        };
        let r = nums(f[4], 9)?;
        let t = nums(f[5], 3)?;
        rows.push(ResultRow {
            scene_id: f[0].trim().parse().map_err(|_| bad())?,
            im_id: f[1].trim().parse().map_err(|_| bad())?,
            obj_id: f[2].trim().parse().map_err(|_| bad())?,
            score: f[3].trim().parse().map_err(|_| bad())?,
            r: r.try_into().expect("9"),
            t: t.try_into().expect("3"),
            time: f[6].trim().parse().map_err(|_| bad())?,
        });
    }
    Ok(rows)
}

/// Write a BOP scene folder (all files or none).
pub fn write_scene(
    dir: &Path,
    cameras: &BTreeMap<u32, CameraEntry>,
    gt: &BTreeMap<u32, Vec<GtEntry>>,
    gt_info: &BTreeMap<u32, Vec<GtInfoEntry>>,
    depths: &BTreeMap<u32, (u32, u32, Vec<u16>)>,
    detections: &[DetectionEntry],
) -> Result<(), InputError> {
    let mkdir = |d: &Path| {
        std::fs::create_dir_all(d)
            .map_err(|e| InputError::new(format!("--out '{}': cannot create: {e}", d.display())))
    };
    mkdir(&dir.join("depth"))?;
    let mut files = vec![
        (dir.join("scene_camera.json"), pretty_json(cameras)),
        (dir.join("scene_gt.json"), pretty_json(gt)),
        (dir.join("scene_gt_info.json"), pretty_json(gt_info)),
        (dir.join("detections.json"), pretty_json(&detections)),
    ];
    for (id, (w, h, d)) in depths {
        files.push((
            dir.join("depth").join(format!("{id:06}.png")),
            encode_depth(*w, *h, d),
        ));
    }
    write_all_or_nothing(&files)
}

/// Pretty JSON bytes (keys of id maps become strings, as BOP writes them).
fn pretty_json<T: Serialize + ?Sized>(v: &T) -> Vec<u8> {
    serde_json::to_string_pretty(v)
        .expect("scene records serialise")
        .into_bytes()
}
