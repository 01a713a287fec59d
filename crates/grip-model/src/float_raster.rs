//! The float twin of the renderer: an exact perspective renderer in f64 with the same conventions
//! (pixel centres, near plane, guard band, culling, top-left rule, nearest surface wins). It exists
//! to measure the fixed-point engine's error, never to define hardware behaviour.

use crate::camera::{Camera, Frame};
use crate::mesh::Mesh;
use crate::pose::Pose;
use crate::raster::Cull;

/// A float frame: depth in mm, 0.0 = not covered.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatFrame {
    pub size: u32,
    pub depth: Vec<f64>,
}

impl FloatFrame {
    /// Depth words as the PNG convention stores them: rounded mm, saturated to [1, 65535], 0 empty.
    pub fn to_u16(&self) -> Vec<u16> {
        self.depth
            .iter()
            .map(|&d| {
                if d > 0.0 {
                    d.round().clamp(1.0, 65535.0) as u16
                } else {
                    0
                }
            })
            .collect()
    }
}

#[derive(Clone, Copy)]
struct FVert {
    x: f64,
    y: f64,
    z: f64,
    valid: bool,
}

const Z_NEAR_MM: f64 = 64.0;
const Z_FAR_MM: f64 = 65536.0;
const GUARD_PX: f64 = 2048.0;

/// Render in f64 with the exact pose and camera.
pub fn render_float(
    mesh: &Mesh,
    cam: &Camera,
    frame: &Frame,
    pose: &Pose,
    cull: Cull,
) -> FloatFrame {
    let size = frame.size;
    let r = pose.rotation();
    let t = pose.translation();
    let verts: Vec<FVert> = mesh
        .vertices
        .iter()
        .map(|v| {
            let p = (r * nalgebra::Vector3::new(v[0], v[1], v[2]) + t) * 1000.0;
            let z = p.z;
            if !(Z_NEAR_MM..Z_FAR_MM).contains(&z) {
                return FVert {
                    x: 0.0,
                    y: 0.0,
                    z,
                    valid: false,
                };
            }
            let x = cam.fx * p.x / z + cam.cx - f64::from(frame.u0);
            let y = cam.fy * p.y / z + cam.cy - f64::from(frame.v0);
            let valid = x.abs() < GUARD_PX && y.abs() < GUARD_PX;
            FVert { x, y, z, valid }
        })
        .collect();
    let mut out = FloatFrame {
        size,
        depth: vec![0.0; (size * size) as usize],
    };
    let edge = |a: &FVert, b: &FVert, px: f64, py: f64| {
        (px - a.x) * (b.y - a.y) - (py - a.y) * (b.x - a.x)
    };
    let owner = |a: &FVert, b: &FVert| {
        let (dx, dy) = (b.x - a.x, b.y - a.y);
        dy > 0.0 || (dy == 0.0 && dx < 0.0)
    };
    for tri in &mesh.triangles {
        let [a, mut b, mut c] = tri.map(|k| verts[k as usize]);
        if !(a.valid && b.valid && c.valid) {
            continue;
        }
        let mut d = edge(&a, &b, c.x, c.y);
        if d == 0.0 {
            continue;
        }
        if d < 0.0 {
            if cull == Cull::Back {
                continue;
            }
            std::mem::swap(&mut b, &mut c);
            d = -d;
        }
        let i_lo = a.x.min(b.x).min(c.x).ceil().max(0.0);
        let i_hi = a.x.max(b.x).max(c.x).floor().min(f64::from(size) - 1.0);
        let j_lo = a.y.min(b.y).min(c.y).ceil().max(0.0);
        let j_hi = a.y.max(b.y).max(c.y).floor().min(f64::from(size) - 1.0);
        if i_lo > i_hi || j_lo > j_hi {
            continue;
        }
        let own = [owner(&b, &c), owner(&c, &a), owner(&a, &b)];
        for j in j_lo as u32..=j_hi as u32 {
            for i in i_lo as u32..=i_hi as u32 {
                let (px, py) = (f64::from(i), f64::from(j));
                let e = [
                    edge(&b, &c, px, py),
                    edge(&c, &a, px, py),
                    edge(&a, &b, px, py),
                ];
                if e.iter().zip(own).all(|(&e, o)| e > 0.0 || (e == 0.0 && o)) {
                    let inv = (e[0] / a.z + e[1] / b.z + e[2] / c.z) / d;
                    let z = 1.0 / inv;
                    let cell = &mut out.depth[(j * size + i) as usize];
                    if *cell == 0.0 || z < *cell {
                        *cell = z;
                    }
                }
            }
        }
    }
    out
}
