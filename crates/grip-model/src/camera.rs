//! Pinhole camera (OpenCV / BOP pixel convention: pixel centres at integer coordinates) and the
//! `size x size` frame (ROI) the raster core renders.

use crate::error::InputError;
use crate::fixed::{Intrinsic, INTRINSIC_FRAC};

/// Largest image side accepted.
pub const MAX_IMAGE_SIDE: u32 = 8192;
/// Largest frame side accepted (the guard band is +-2048 px around the frame).
pub const MAX_FRAME_SIZE: u32 = 1024;
/// Focal lengths must lie in [MIN_FOCAL, MAX_FOCAL) pixels.
pub const MIN_FOCAL: f64 = 16.0;
pub const MAX_FOCAL: f64 = 4096.0;

/// Intrinsics of the full image, in pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    pub fx: f64,
    pub fy: f64,
    pub cx: f64,
    pub cy: f64,
    pub width: u32,
    pub height: u32,
}

impl Default for Camera {
    /// 640 x 480, `525,525,319.5,239.5`.
    fn default() -> Self {
        Camera {
            fx: 525.0,
            fy: 525.0,
            cx: 319.5,
            cy: 239.5,
            width: 640,
            height: 480,
        }
    }
}

impl Camera {
    /// Parse `fx,fy,cx,cy` or `fx,fy,cx,cy,width,height` (default image 640 x 480).
    pub fn parse(s: &str) -> Result<Camera, InputError> {
        let bad = |why: String| InputError::new(format!("--camera '{s}': {why}"));
        let parts: Vec<&str> = s.split(',').map(str::trim).collect();
        if parts.len() != 4 && parts.len() != 6 {
            return Err(bad(format!(
                "expected fx,fy,cx,cy or fx,fy,cx,cy,width,height, got {} values",
                parts.len()
            )));
        }
        let mut v = Vec::new();
        for p in &parts {
            let x: f64 = p
                .parse()
                .map_err(|_| bad(format!("'{p}' is not a number")))?;
            v.push(x);
        }
        let (width, height) = if v.len() == 6 {
            let w = v[4];
            let h = v[5];
            if w.fract() != 0.0 || h.fract() != 0.0 || w < 1.0 || h < 1.0 {
                return Err(bad("width and height must be positive integers".into()));
            }
            (w as u32, h as u32)
        } else {
            (640, 480)
        };
        let cam = Camera {
            fx: v[0],
            fy: v[1],
            cx: v[2],
            cy: v[3],
            width,
            height,
        };
        cam.validate().map_err(bad)?;
        Ok(cam)
    }

    /// Range checks: the fixed-point formats and the bounds in `docs/fixed-point.md` rely on them.
    pub fn validate(&self) -> Result<(), String> {
        for (n, f) in [("fx", self.fx), ("fy", self.fy)] {
            if !f.is_finite() || !(MIN_FOCAL..MAX_FOCAL).contains(&f) {
                return Err(format!(
                    "{n} = {f} is outside [{MIN_FOCAL}, {MAX_FOCAL}) pixels"
                ));
            }
        }
        if self.width == 0
            || self.height == 0
            || self.width > MAX_IMAGE_SIDE
            || self.height > MAX_IMAGE_SIDE
        {
            return Err(format!(
                "image {}x{} is outside 1..={MAX_IMAGE_SIDE} pixels per side",
                self.width, self.height
            ));
        }
        if !self.cx.is_finite() || self.cx < 0.0 || self.cx > f64::from(self.width) {
            return Err(format!(
                "cx = {} is outside the image [0, {}]",
                self.cx, self.width
            ));
        }
        if !self.cy.is_finite() || self.cy < 0.0 || self.cy > f64::from(self.height) {
            return Err(format!(
                "cy = {} is outside the image [0, {}]",
                self.cy, self.height
            ));
        }
        Ok(())
    }

    /// The hardware's camera word: fx, fy, cx, cy in Q.8 bits.
    pub fn quantize(&self) -> CameraQ {
        let q = |x: f64| Intrinsic::from_num(x).to_bits() as i64;
        CameraQ {
            fx: q(self.fx),
            fy: q(self.fy),
            cx: q(self.cx),
            cy: q(self.cy),
            width: self.width,
            height: self.height,
        }
    }

    /// Full-image pixel of a camera-space point (metres or any unit), `None` behind the camera.
    pub fn project(&self, p: [f64; 3]) -> Option<(f64, f64)> {
        if p[2] <= 0.0 {
            return None;
        }
        Some((
            self.fx * p[0] / p[2] + self.cx,
            self.fy * p[1] / p[2] + self.cy,
        ))
    }
}

/// Camera intrinsics in Q.8 bits (pixels * 256).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CameraQ {
    pub fx: i64,
    pub fy: i64,
    pub cx: i64,
    pub cy: i64,
    pub width: u32,
    pub height: u32,
}

impl CameraQ {
    /// The intrinsics the fixed-point engine actually uses, as floats.
    pub fn to_camera(&self) -> Camera {
        let f = |b: i64| b as f64 / f64::from(1u32 << INTRINSIC_FRAC);
        Camera {
            fx: f(self.fx),
            fy: f(self.fy),
            cx: f(self.cx),
            cy: f(self.cy),
            width: self.width,
            height: self.height,
        }
    }
}

/// The rendered window: window pixel (i, j) is full-image pixel (u0 + i, v0 + j).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Frame {
    pub u0: u32,
    pub v0: u32,
    pub size: u32,
}

impl Frame {
    /// A frame that must lie entirely inside the image.
    pub fn new(u0: u32, v0: u32, size: u32, cam: &Camera) -> Result<Frame, InputError> {
        if size == 0 || size > MAX_FRAME_SIZE {
            return Err(InputError::new(format!(
                "--size {size}: the frame side must be in 1..={MAX_FRAME_SIZE}"
            )));
        }
        if u64::from(u0) + u64::from(size) > u64::from(cam.width)
            || u64::from(v0) + u64::from(size) > u64::from(cam.height)
        {
            return Err(InputError::new(format!(
                "--roi {u0},{v0} with --size {size}: the frame [{u0}, {}) x [{v0}, {}) is not inside the {}x{} image",
                u64::from(u0) + u64::from(size),
                u64::from(v0) + u64::from(size),
                cam.width,
                cam.height
            )));
        }
        Ok(Frame { u0, v0, size })
    }

    /// Parse `u0,v0`.
    pub fn parse_roi(s: &str, size: u32, cam: &Camera) -> Result<Frame, InputError> {
        let bad = |why: &str| InputError::new(format!("--roi '{s}': {why}"));
        let parts: Vec<&str> = s.split(',').map(str::trim).collect();
        if parts.len() != 2 {
            return Err(bad("expected u0,v0"));
        }
        let u0: u32 = parts[0]
            .parse()
            .map_err(|_| bad("u0 is not a non-negative integer"))?;
        let v0: u32 = parts[1]
            .parse()
            .map_err(|_| bad("v0 is not a non-negative integer"))?;
        Frame::new(u0, v0, size, cam)
    }

    /// The frame centred on full-image pixel (u, v), shifted to lie inside the image.
    pub fn centred_on(u: f64, v: f64, size: u32, cam: &Camera) -> Result<Frame, InputError> {
        if size == 0 || size > cam.width || size > cam.height || size > MAX_FRAME_SIZE {
            return Err(InputError::new(format!(
                "--size {size}: the frame must fit the {}x{} image and be at most {MAX_FRAME_SIZE}",
                cam.width, cam.height
            )));
        }
        let place = |c: f64, side: u32| -> u32 {
            let max0 = f64::from(side - size);
            let c = if c.is_finite() { c } else { 0.0 };
            (c.round() - f64::from(size / 2)).clamp(0.0, max0) as u32
        };
        Frame::new(place(u, cam.width), place(v, cam.height), size, cam)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn camera_parse_and_errors() {
        let c = Camera::parse("525,525,319.5,239.5").unwrap();
        assert_eq!(c, Camera::default());
        let c = Camera::parse("600,610,400,300,800,600").unwrap();
        assert_eq!((c.width, c.height), (800, 600));
        for bad in [
            "1,2",
            "0,525,319.5,239.5",
            "525,525,700,239.5",
            "525,x,3,3",
            "525,525,1,1,0,5",
        ] {
            let e = Camera::parse(bad).unwrap_err().to_string();
            assert!(e.contains(bad), "{e}");
        }
        assert_eq!(Camera::default().quantize().cx, 319 * 256 + 128);
    }

    #[test]
    fn frames_must_be_inside_the_image() {
        let cam = Camera::default();
        assert!(Frame::new(440, 280, 200, &cam).is_ok());
        assert!(Frame::new(441, 280, 200, &cam).is_err());
        assert!(Frame::new(0, 281, 200, &cam).is_err());
        assert!(Frame::new(0, 0, 0, &cam).is_err());
        assert!(Frame::parse_roi("-1,0", 200, &cam).is_err());
        let f = Frame::centred_on(1000.0, -50.0, 200, &cam).unwrap();
        assert_eq!((f.u0, f.v0), (440, 0));
        let f = Frame::centred_on(319.5, 239.5, 200, &cam).unwrap();
        assert_eq!((f.u0, f.v0), (220, 140));
    }
}
