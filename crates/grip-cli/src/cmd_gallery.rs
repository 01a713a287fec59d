//! `grip gallery`: the paper's figure 4 (every model rendered by the fixed-point engine, coverage in
//! green and contour in red).

use clap::Args;
use grip_model::edges::{contour_map, DEFAULT_DEPTH_STEP_MM};
use grip_model::image_io::{encode_rgb, write_all_or_nothing};
use grip_model::raster::render_fixed;
use grip_model::ycb::MODELS;
use grip_model::{Camera, Frame, InputError, MeshCapacity, Pose, RasterConfig};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Args, Debug)]
pub struct GalleryArgs {
    /// Output PNG.
    #[arg(
        long,
        value_name = "OUT.png",
        default_value = "docs/img/figure4-models.png"
    )]
    pub out: PathBuf,
    /// Share of the frame each model's bounding sphere spans (sets its distance).
    #[arg(long, value_name = "F", default_value_t = 0.75)]
    pub fill: f64,
}

const TILE: u32 = 200;
const GAP: u32 = 4;
const COLS: u32 = 5;

pub fn run(a: GalleryArgs) -> Result<ExitCode, InputError> {
    if !a.fill.is_finite() || !(0.1..=1.5).contains(&a.fill) {
        return Err(InputError::new(format!(
            "--fill {}: expected 0.1..1.5",
            a.fill
        )));
    }
    let cam = Camera::default();
    let rows = (MODELS.len() as u32).div_ceil(COLS);
    let (w, h) = (
        COLS * TILE + (COLS + 1) * GAP,
        rows * TILE + (rows + 1) * GAP,
    );
    let mut img = vec![[255u8, 255, 255]; (w * h) as usize];
    let frame = Frame::new(220, 140, TILE, &cam)?;
    for (k, m) in MODELS.iter().enumerate() {
        let model = m.mesh();
        let mesh = model
            .quantize(&MeshCapacity::default())
            .map_err(InputError::new)?;
        // distance so the bounding sphere spans `fill` of the frame; flat objects face the
        // camera, the others are seen obliquely (three faces of a box)
        let distance = cam.fx * 2.0 * model.radius() / (a.fill * f64::from(TILE));
        let flat = m.size[2] < 0.3 * m.size[0].min(m.size[1]);
        let pose = Pose {
            t: [0.0, 0.0, distance],
            rpy: if flat {
                [0.35, -0.25, 0.6]
            } else {
                [-2.0, 0.45, 0.7]
            },
        };
        let f = render_fixed(
            &mesh,
            &cam.quantize(),
            &frame,
            &pose.quantize(),
            RasterConfig::default(),
        );
        let edges = contour_map(&f.depth, TILE, DEFAULT_DEPTH_STEP_MM);
        let (cx, cy) = (k as u32 % COLS, k as u32 / COLS);
        let (ox, oy) = (GAP + cx * (TILE + GAP), GAP + cy * (TILE + GAP));
        for j in 0..TILE {
            for i in 0..TILE {
                let p = (j * TILE + i) as usize;
                let px = if edges[p] {
                    [230, 20, 20]
                } else if f.depth[p] != 0 {
                    // shade the green by depth so the shape reads
                    let r_mm = model.radius() * 1000.0;
                    let t = ((f64::from(f.depth[p]) - distance * 1000.0 + r_mm) / (2.0 * r_mm))
                        .clamp(0.0, 1.0);
                    [30, (235.0 - 140.0 * t) as u8, 50]
                } else {
                    [245, 245, 245]
                };
                img[((oy + j) * w + ox + i) as usize] = px;
            }
        }
    }
    if let Some(dir) = a.out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| {
            InputError::new(format!(
                "--out '{}': cannot create folder: {e}",
                a.out.display()
            ))
        })?;
    }
    write_all_or_nothing(&[(a.out.clone(), encode_rgb(w, h, &img))])?;
    crate::common::say(&format!(
        "wrote {} ({w}x{h}): {}",
        a.out.display(),
        MODELS.iter().map(|m| m.name).collect::<Vec<_>>().join(", ")
    ));
    Ok(ExitCode::SUCCESS)
}
