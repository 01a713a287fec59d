//! Fixed-point engine against the exact (float) renderer: mask IoU and depth error.

use crate::camera::{Camera, Frame};
use crate::float_raster::FloatFrame;
use crate::raster::DepthFrame;

/// Agreement of one fixed-point frame with its float twin.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FrameAgreement {
    /// |fixed AND float| / |fixed OR float|; 1.0 when both are empty.
    pub iou: f64,
    /// Median |depth_fixed - depth_float| in mm over pixels both cover (0 when none).
    pub median_depth_err_mm: f64,
    /// Largest such error.
    pub max_depth_err_mm: f64,
    pub both: usize,
    pub union: usize,
}

pub fn agreement(fixed: &DepthFrame, float: &FloatFrame) -> FrameAgreement {
    let mut errs = Vec::new();
    let mut union = 0;
    for (&a, &b) in fixed.depth.iter().zip(&float.depth) {
        let (ca, cb) = (a != 0, b > 0.0);
        if ca || cb {
            union += 1;
        }
        if ca && cb {
            errs.push((f64::from(a) - b).abs());
        }
    }
    let both = errs.len();
    errs.sort_by(f64::total_cmp);
    FrameAgreement {
        iou: if union == 0 {
            1.0
        } else {
            both as f64 / union as f64
        },
        median_depth_err_mm: median(&errs),
        max_depth_err_mm: errs.last().copied().unwrap_or(0.0),
        both,
        union,
    }
}

/// Median of a sorted slice (0 for an empty one).
pub fn median(sorted: &[f64]) -> f64 {
    match sorted.len() {
        0 => 0.0,
        n if n % 2 == 1 => sorted[n / 2],
        n => (sorted[n / 2 - 1] + sorted[n / 2]) / 2.0,
    }
}

/// The frame centred on the projection of the pose's translation (the `grip render` default).
pub fn frame_for_pose(cam: &Camera, t: [f64; 3], size: u32) -> Result<Frame, crate::InputError> {
    let (u, v) = cam.project(t).unwrap_or((cam.cx, cam.cy));
    Frame::centred_on(u, v, size, cam)
}
