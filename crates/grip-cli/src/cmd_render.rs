//! `grip render`: one pose, one mesh, the raster core's depth and edge maps as PNGs.

use crate::common::{Engine, MeshOpts, ViewOpts};
use clap::Args;
use grip_model::compare::frame_for_pose;
use grip_model::edges::{contour_map, contour_map_f64, DEFAULT_DEPTH_STEP_MM};
use grip_model::float_raster::render_float;
use grip_model::image_io::{encode_depth, encode_edges, write_all_or_nothing};
use grip_model::raster::render_fixed;
use grip_model::{Frame, InputError, Pose, RasterConfig};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Args, Debug)]
pub struct RenderArgs {
    #[command(flatten)]
    pub mesh: MeshOpts,
    /// Pose x,y,z,roll,pitch,yaw in metres and radians (OpenCV camera frame, R = Rz Ry Rx).
    #[arg(long, value_name = "P", allow_hyphen_values = true)]
    pub pose: String,
    #[command(flatten)]
    pub view: ViewOpts,
    /// Top-left full-image pixel u0,v0 of the frame (default: centred on the projected origin).
    #[arg(long, value_name = "U0,V0")]
    pub roi: Option<String>,
    /// fixed (the hardware's arithmetic) or float (the exact f64 twin).
    #[arg(long, value_name = "E", default_value = "fixed")]
    pub engine: String,
    /// Depth step (mm) beyond which a neighbour's depth makes a contour pixel.
    #[arg(long, value_name = "MM", default_value_t = DEFAULT_DEPTH_STEP_MM)]
    pub depth_step: u16,
    /// Output depth PNG (16-bit, mm, 0 = no surface), size x size.
    #[arg(long, value_name = "OUT.png")]
    pub depth: PathBuf,
    /// Output edge PNG (8-bit, 255 = contour pixel), size x size.
    #[arg(long, value_name = "OUT.png")]
    pub edges: Option<PathBuf>,
}

pub fn run(a: RenderArgs) -> Result<ExitCode, InputError> {
    let engine = Engine::parse(&a.engine)?;
    let cam = a.view.camera()?;
    let cull = a.view.cull()?;
    let pose = Pose::parse(&a.pose)?;
    let mesh = a.mesh.load()?;
    let frame = match &a.roi {
        Some(s) => Frame::parse_roi(s, a.view.size, &cam)?,
        None => frame_for_pose(&cam, pose.t, a.view.size)?,
    };
    let size = frame.size;
    let (depth, edges) = match engine {
        Engine::Fixed => {
            let mq = mesh.quantize(&a.mesh.capacity()).map_err(InputError::new)?;
            let f = render_fixed(
                &mq,
                &cam.quantize(),
                &frame,
                &pose.quantize(),
                RasterConfig { cull },
            );
            let e = contour_map(&f.depth, size, a.depth_step);
            (f.depth, e)
        }
        Engine::Float => {
            let f = render_float(&mesh, &cam, &frame, &pose, cull);
            let e = contour_map_f64(&f.depth, size, f64::from(a.depth_step));
            (f.to_u16(), e)
        }
    };
    let mut files = vec![(a.depth.clone(), encode_depth(size, size, &depth))];
    if let Some(p) = &a.edges {
        files.push((p.clone(), encode_edges(size, size, &edges)));
    }
    write_all_or_nothing(&files)?;
    let covered = depth.iter().filter(|&&d| d != 0).count();
    let contour = edges.iter().filter(|&&e| e).count();
    if covered == 0 {
        eprintln!(
            "warning: the pose sees nothing of the mesh inside the frame: wrote an empty frame"
        );
    }
    let (zmin, zmax) = depth
        .iter()
        .filter(|&&d| d != 0)
        .fold((u16::MAX, 0), |(lo, hi), &d| (lo.min(d), hi.max(d)));
    crate::common::say(&format!(
        "frame {}x{} at ({}, {}): {covered} pixels covered, {contour} contour pixels, depth {}..{} mm",
        size,
        size,
        frame.u0,
        frame.v0,
        if covered > 0 { zmin } else { 0 },
        zmax
    ));
    Ok(ExitCode::SUCCESS)
}
