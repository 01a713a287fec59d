//! The frame scale: a detection whose box is larger than the frame is rendered and scored at half
//! resolution, on an image of half the width and height, so that the frame covers twice the side
//! of the full image and a render or an inlier pass touches a quarter of the pixels. Nothing of
//! the engines or the accelerator changes: the detection gets a halved camera, a 2x2-reduced
//! observation and a halved box, and the poses stay in metres (`docs/sampler.md`, "Frame scale").
//!
//! Half-resolution pixel (i, j) covers full-image pixels (2i, 2j) to (2i + 1, 2j + 1), whose
//! centre is full-image (2i + 0.5, 2j + 0.5): its ray is the full camera's through that point
//! when `fx' = fx / 2`, `fy' = fy / 2`, `cx' = (cx - 0.5) / 2`, `cy' = (cy - 0.5) / 2`. Its
//! observed depth is the mean of the block's valid depths, rounded half up (0 when none of the
//! four has data); its edges are eq. 6 on the reduced depth. A box edge at full-image x lies at
//! x / 2.

use crate::camera::Camera;
use crate::likelihood::Observation;
use crate::sampling::{Detection, SamplerConfig};
use crate::InputError;

/// When a detection is scored at half resolution.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum FrameScale {
    /// Always the full image (the paper).
    #[default]
    Full,
    /// Half resolution for a box wider or taller than the frame.
    HalfAboveFrame,
    /// Half resolution for a box wider or taller than this many pixels.
    HalfAbove(u32),
}

impl FrameScale {
    /// `full`, `auto` (half resolution for boxes larger than the frame) or a box side in pixels
    /// above which a detection is halved.
    pub fn parse(s: &str) -> Result<FrameScale, InputError> {
        match s {
            "full" => Ok(FrameScale::Full),
            "auto" => Ok(FrameScale::HalfAboveFrame),
            _ => match s.parse::<u32>() {
                Ok(px) if px > 0 => Ok(FrameScale::HalfAbove(px)),
                _ => Err(InputError::new(format!(
                    "--frame-scale '{s}': expected full, auto or a box side in pixels (at least 1)"
                ))),
            },
        }
    }

    /// The reduction factor for this detection and frame side: 1 or 2.
    pub fn factor(self, det: &Detection, size: u32) -> u32 {
        let above = |px: u32| det.bbox[2] > f64::from(px) || det.bbox[3] > f64::from(px);
        let half = match self {
            FrameScale::Full => false,
            FrameScale::HalfAboveFrame => above(size),
            FrameScale::HalfAbove(px) => above(px),
        };
        if half {
            2
        } else {
            1
        }
    }
}

/// The camera of the half-resolution image (odd last columns and rows are dropped).
pub fn half_camera(cam: &Camera) -> Camera {
    Camera {
        fx: cam.fx / 2.0,
        fy: cam.fy / 2.0,
        cx: (cam.cx - 0.5) / 2.0,
        cy: (cam.cy - 0.5) / 2.0,
        width: cam.width / 2,
        height: cam.height / 2,
    }
}

/// The detection in half-resolution pixels.
pub fn half_detection(det: &Detection) -> Detection {
    Detection {
        bbox: det.bbox.map(|x| x / 2.0),
        score: det.score,
    }
}

/// The 2x2-reduced depth of a `width x height` image: each pixel the mean of its block's nonzero
/// depths, rounded half up, or 0 when the block has none.
pub fn half_depth(depth: &[u16], width: u32, height: u32) -> Vec<u16> {
    let (w2, h2) = (width / 2, height / 2);
    let mut out = Vec::with_capacity((w2 * h2) as usize);
    for j in 0..h2 {
        for i in 0..w2 {
            let (mut sum, mut n) = (0u32, 0u32);
            for (du, dv) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
                let z = depth[((2 * j + dv) * width + 2 * i + du) as usize];
                if z != 0 {
                    sum += u32::from(z);
                    n += 1;
                }
            }
            // no valid depth in the block: 0, no data
            out.push((sum + n / 2).checked_div(n).map_or(0, |q| q as u16));
        }
    }
    out
}

/// The half-resolution camera and observation of a full image's camera and depth.
pub fn half_resolution(cam: &Camera, obs: &Observation) -> Result<(Camera, Observation), String> {
    let half = half_camera(cam);
    half.validate().map_err(|e| {
        format!(
            "the half-resolution image of {}x{}: {e}",
            cam.width, cam.height
        )
    })?;
    let depth = half_depth(&obs.depth, obs.width, obs.height);
    Ok((half, Observation::from_depth(&half, depth)))
}

/// The inlier window's margin at `factor`: the same width in the full image, rounded up.
fn margin_at(margin: Option<u32>, factor: u32) -> Option<u32> {
    margin.map(|m| m.div_ceil(factor))
}

/// One image's camera and observation at full resolution, and at half resolution once a
/// detection asks for it.
#[derive(Clone, Debug)]
pub struct ImageViews {
    pub full: (Camera, Observation),
    half: Option<(Camera, Observation)>,
}

impl ImageViews {
    pub fn new(cam: Camera, obs: Observation) -> ImageViews {
        ImageViews {
            full: (cam, obs),
            half: None,
        }
    }

    /// The camera, observation and detection a detection is estimated on at `factor` (1 or 2).
    /// What a detection is estimated from at the scale `cfg.frame_scale` gives it: the camera,
    /// the observation, the box, and `cfg` with the inlier window's margin at that scale.
    pub fn for_detection(
        &mut self,
        det: &Detection,
        cfg: &SamplerConfig,
    ) -> Result<ScaledDetection<'_>, String> {
        let factor = cfg.frame_scale.factor(det, cfg.size);
        let cfg = SamplerConfig {
            window_margin: margin_at(cfg.window_margin, factor),
            ..cfg.clone()
        };
        if factor == 1 {
            let (cam, obs) = (&self.full.0, &self.full.1);
            return Ok(ScaledDetection {
                cam,
                obs,
                det: *det,
                cfg,
                factor,
            });
        }
        if self.half.is_none() {
            self.half = Some(half_resolution(&self.full.0, &self.full.1)?);
        }
        let (cam, obs) = self.half.as_ref().expect("just made");
        Ok(ScaledDetection {
            cam,
            obs,
            det: half_detection(det),
            cfg,
            factor,
        })
    }
}

/// A detection at its scale ([`ImageViews::for_detection`]).
pub struct ScaledDetection<'a> {
    pub cam: &'a Camera,
    pub obs: &'a Observation,
    pub det: Detection,
    /// The sampler configuration with the margin at this scale.
    pub cfg: SamplerConfig,
    /// 1, or 2 at half resolution.
    pub factor: u32,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_half_pixel_sees_along_the_ray_through_its_blocks_centre() {
        let cam = Camera::default();
        let half = half_camera(&cam);
        assert_eq!((half.width, half.height), (320, 240));
        assert_eq!((half.cx, half.cy), (159.5, 119.5));
        // a point that projects to full-image (2i + 0.5, 2j + 0.5) projects to half pixel (i, j)
        for (i, j) in [(0.0, 0.0), (159.0, 119.0), (37.0, 201.0)] {
            let z = 1.7;
            let p = [
                (2.0 * i + 0.5 - cam.cx) / cam.fx * z,
                (2.0 * j + 0.5 - cam.cy) / cam.fy * z,
                z,
            ];
            let (u, v) = half.project(p).unwrap();
            assert!((u - i).abs() < 1e-9 && (v - j).abs() < 1e-9, "{u} {v}");
        }
    }

    #[test]
    fn a_block_takes_the_mean_of_its_valid_depths() {
        // 4 x 2: blocks [1000, 1003, 1001, 0] and [0, 0, 0, 0]; a 5th column and 3rd row dropped
        #[rustfmt::skip]
        let depth = [
            1000, 1003, 0, 0, 7,
            1001, 0,    0, 0, 7,
            9,    9,    9, 9, 9,
        ];
        // (1000 + 1003 + 1001 + 1) / 3 = 1001 (3004 / 3 rounded half up)
        assert_eq!(half_depth(&depth, 5, 3), vec![1001, 0]);
        // halves round up: 1000 and 1001 -> 1001
        assert_eq!(half_depth(&[1000, 1001, 0, 0], 2, 2), vec![1001]);
    }

    #[test]
    fn only_boxes_larger_than_the_frame_are_halved() {
        let det = |w, h| Detection {
            bbox: [10.0, 20.0, w, h],
            score: 0.5,
        };
        let auto = FrameScale::parse("auto").unwrap();
        assert_eq!(auto.factor(&det(200.0, 200.0), 200), 1);
        assert_eq!(auto.factor(&det(200.5, 100.0), 200), 2);
        assert_eq!(auto.factor(&det(50.0, 201.0), 200), 2);
        assert_eq!(FrameScale::Full.factor(&det(400.0, 400.0), 200), 1);
        let above_100 = FrameScale::parse("100").unwrap();
        assert_eq!(above_100, FrameScale::HalfAbove(100));
        assert_eq!(above_100.factor(&det(100.0, 100.0), 200), 1);
        assert_eq!(above_100.factor(&det(100.0, 101.0), 200), 2);
        assert_eq!(
            half_detection(&det(201.0, 99.0)).bbox,
            [5.0, 10.0, 100.5, 49.5]
        );
        for bad in ["half", "0", "-5"] {
            let e = FrameScale::parse(bad).unwrap_err().to_string();
            assert!(e.contains(&format!("'{bad}'")), "{e}");
        }
    }
}
