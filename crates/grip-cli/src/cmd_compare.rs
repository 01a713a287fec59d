//! `grip compare`: the fixed-point engine against the exact float renderer on random poses of any
//! mesh, the acceptance figures of docs/fixed-point.md.

use crate::common::{MeshOpts, ViewOpts};
use clap::Args;
use grip_model::compare::{agreement, frame_for_pose, median};
use grip_model::float_raster::render_float;
use grip_model::raster::FixedRenderer;
use grip_model::stimulus::{random_view_pose, SplitMix64};
use grip_model::{InputError, RasterConfig};
use std::process::ExitCode;

#[derive(Args, Debug)]
pub struct CompareArgs {
    #[command(flatten)]
    pub mesh: MeshOpts,
    #[command(flatten)]
    pub view: ViewOpts,
    /// Number of random poses.
    #[arg(long, value_name = "N", default_value_t = 200)]
    pub poses: u32,
    /// Seed of the pose generator.
    #[arg(long, value_name = "S", default_value_t = 1)]
    pub seed: u64,
    /// Nearest and farthest distance of the object, metres.
    #[arg(long, value_name = "NEAR,FAR", default_value = "0.5,1.0")]
    pub distance: String,
}

pub fn run(a: CompareArgs) -> Result<ExitCode, InputError> {
    let cam = a.view.camera()?;
    let cull = a.view.cull()?;
    let mesh = a.mesh.load()?;
    let (near, far) = parse_range(&a.distance)?;
    if a.poses == 0 {
        return Err(InputError::new("--poses 0: need at least one pose"));
    }
    let mq = mesh.quantize(&a.mesh.capacity()).map_err(InputError::new)?;
    let mut renderer = FixedRenderer::new(mq, cam.quantize(), RasterConfig { cull }, a.view.size);
    let mut rng = SplitMix64::new(a.seed);
    let (mut ious, mut meds, mut maxes) = (Vec::new(), Vec::new(), Vec::new());
    let mut empty = 0;
    for _ in 0..a.poses {
        let pose = random_view_pose(&mut rng, &cam, near, far, 20.0);
        let frame = frame_for_pose(&cam, pose.t, a.view.size)?;
        let fx = renderer.render(&pose.quantize(), &frame);
        let fl = render_float(&mesh, &cam, &frame, &pose, cull);
        let ag = agreement(fx, &fl);
        if ag.union == 0 {
            empty += 1;
            continue;
        }
        ious.push(ag.iou);
        meds.push(ag.median_depth_err_mm);
        maxes.push(ag.max_depth_err_mm);
    }
    for v in [&mut ious, &mut meds, &mut maxes] {
        v.sort_by(f64::total_cmp);
    }
    let min_iou = ious.first().copied().unwrap_or(1.0);
    let worst_med = meds.last().copied().unwrap_or(0.0);
    crate::common::say(&format!(
        "{} poses at {near}-{far} m ({empty} empty): mask IoU min {:.4} median {:.4}; per-frame median depth error: median {:.3} mm, worst {:.3} mm; max depth error: median {:.2} mm, worst {:.2} mm",
        a.poses,
        min_iou,
        median(&ious),
        median(&meds),
        worst_med,
        median(&maxes),
        maxes.last().copied().unwrap_or(0.0)
    ));
    let pass = min_iou >= 0.97 && worst_med <= 1.0;
    crate::common::say(&format!(
        "acceptance (IoU >= 0.97 and median depth error <= 1 mm on every pose): {}",
        if pass { "pass" } else { "FAIL" }
    ));
    Ok(if pass {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

fn parse_range(s: &str) -> Result<(f64, f64), InputError> {
    let bad = || {
        InputError::new(format!(
            "--distance '{s}': expected NEAR,FAR in metres with 0.1 <= NEAR <= FAR <= 50"
        ))
    };
    let (a, b) = s.split_once(',').ok_or_else(bad)?;
    let near: f64 = a.trim().parse().map_err(|_| bad())?;
    let far: f64 = b.trim().parse().map_err(|_| bad())?;
    if !(near.is_finite()
        && far.is_finite()
        && (0.1..=50.0).contains(&near)
        && near <= far
        && far <= 50.0)
    {
        return Err(bad());
    }
    Ok((near, far))
}
