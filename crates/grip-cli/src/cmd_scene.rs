//! `grip scene`: write a synthetic BOP scene (depth with Kinect-like noise, ground truth,
//! detections with stage-1 mistakes).

use crate::common::say;
use clap::Args;
use grip_model::scene::write_scene;
use grip_model::scenegen::{generate, Preset};
use grip_model::ycb::{find, YcbModel, MODELS};
use grip_model::{Camera, InputError};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Args, Debug)]
pub struct SceneArgs {
    /// Output scene folder (BOP layout; its numeric name, if any, is the scene id).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// occluded (objects close together, an occluder) or dark (stage 1 degraded).
    #[arg(long, value_name = "P", default_value = "occluded")]
    pub preset: String,
    /// Comma-separated model names or obj_ids (default: five of the paper's table 1).
    #[arg(
        long,
        value_name = "LIST",
        default_value = "potted_meat_can,banana,mustard_bottle,cracker_box,tomato_soup_can"
    )]
    pub models: String,
    /// Objects per image (taken from --models in turn).
    #[arg(long, value_name = "N", default_value_t = 5)]
    pub per_image: usize,
    /// Number of images.
    #[arg(long, value_name = "N", default_value_t = 4)]
    pub images: u32,
    /// Seed.
    #[arg(long, value_name = "S", default_value_t = 1)]
    pub seed: u64,
    /// Scene id written into the detections (default: the folder's numeric name, else 1).
    #[arg(long, value_name = "ID")]
    pub scene_id: Option<u32>,
}

pub fn run(a: SceneArgs) -> Result<ExitCode, InputError> {
    let preset = Preset::parse(&a.preset)?;
    let models: Vec<&YcbModel> = if a.models == "all" {
        MODELS.iter().collect()
    } else {
        a.models
            .split(',')
            .map(|k| {
                find(k.trim()).ok_or_else(|| {
                    InputError::new(format!("--models: unknown model '{}'", k.trim()))
                })
            })
            .collect::<Result<_, _>>()?
    };
    if models.is_empty() || a.images == 0 || a.images > 1000 {
        return Err(InputError::new(
            "--images must be 1..=1000 and --models non-empty",
        ));
    }
    let scene_id = a
        .scene_id
        .or_else(|| {
            a.out
                .file_name()
                .and_then(|n| n.to_str())
                .and_then(|n| n.parse().ok())
        })
        .unwrap_or(1);
    let cam = Camera::default();
    let s = generate(
        &models,
        a.per_image,
        preset,
        a.images,
        a.seed,
        scene_id,
        &cam,
    );
    write_scene(
        &a.out,
        &s.cameras,
        &s.gt,
        &s.gt_info,
        &s.depths,
        &s.detections,
    )?;
    // a picture per image: depth in grey (near = bright), detection boxes in yellow
    let mut previews = Vec::new();
    for (id, (w, h, d)) in &s.depths {
        let (w, h) = (*w as i64, *h as i64);
        let valid: Vec<u16> = d.iter().copied().filter(|&z| z != 0).collect();
        let (lo, hi) = (
            f64::from(valid.iter().copied().min().unwrap_or(0)),
            f64::from(valid.iter().copied().max().unwrap_or(1)),
        );
        let mut img: Vec<[u8; 3]> = d
            .iter()
            .map(|&z| {
                if z == 0 {
                    [60, 0, 60]
                } else {
                    let g = (235.0 - 200.0 * (f64::from(z) - lo) / (hi - lo).max(1.0)) as u8;
                    [g, g, g]
                }
            })
            .collect();
        for det in s.detections.iter().filter(|x| x.image_id == *id) {
            let [x, y, bw, bh] = det.bbox.map(|v| v.round() as i64);
            let mut put = |u: i64, v: i64| {
                if (0..w).contains(&u) && (0..h).contains(&v) {
                    img[(v * w + u) as usize] = [250, 210, 0];
                }
            };
            for u in x..=x + bw {
                put(u, y);
                put(u, y + bh);
            }
            for v in y..=y + bh {
                put(x, v);
                put(x + bw, v);
            }
        }
        previews.push((
            a.out.join("preview").join(format!("{id:06}.png")),
            grip_model::image_io::encode_rgb(w as u32, h as u32, &img),
        ));
    }
    std::fs::create_dir_all(a.out.join("preview")).map_err(|e| {
        InputError::new(format!(
            "--out '{}': cannot create preview/: {e}",
            a.out.display()
        ))
    })?;
    grip_model::image_io::write_all_or_nothing(&previews)?;
    say(&format!(
        "wrote scene {scene_id} to {}: {} images, {} objects each, {} detections ({:?} preset)",
        a.out.display(),
        a.images,
        a.per_image.min(models.len()),
        s.detections.len(),
        preset
    ));
    Ok(ExitCode::SUCCESS)
}
