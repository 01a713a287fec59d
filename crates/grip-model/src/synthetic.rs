//! Synthetic observations for tests and benchmarks: a mesh rendered at a ground-truth pose into a
//! full depth image (exact float renderer, rounded to mm), with its eq. 6 edge map.

use crate::camera::{Camera, Frame};
use crate::float_raster::render_float;
use crate::likelihood::Observation;
use crate::mesh::Mesh;
use crate::pose::Pose;
use crate::raster::Cull;
use crate::stimulus::SplitMix64;

/// Render several (mesh, pose) pairs over the whole image with the exact renderer: depth in mm
/// (0.0 = none) and the index of the nearest item per pixel (-1 none). The image is tiled with
/// frames clamped to its border.
pub fn render_full(items: &[(&Mesh, Pose)], cam: &Camera) -> (Vec<f64>, Vec<i32>) {
    let (w, h) = (cam.width, cam.height);
    let mut depth = vec![0.0f64; (w * h) as usize];
    let mut owner = vec![-1i32; (w * h) as usize];
    let size = 200.min(w).min(h);
    for (k, (mesh, pose)) in items.iter().enumerate() {
        for v0 in (0..h).step_by(size as usize).map(|v| v.min(h - size)) {
            for u0 in (0..w).step_by(size as usize).map(|u| u.min(w - size)) {
                let f = render_float(mesh, cam, &Frame { u0, v0, size }, pose, Cull::Back);
                for j in 0..size {
                    for i in 0..size {
                        let z = f.depth[(j * size + i) as usize];
                        let idx = ((v0 + j) * w + u0 + i) as usize;
                        if z > 0.0 && (depth[idx] == 0.0 || z < depth[idx]) {
                            depth[idx] = z;
                            owner[idx] = k as i32;
                        }
                    }
                }
            }
        }
    }
    (depth, owner)
}

/// Depth of `mesh` at `pose` over the whole image, rounded to mm, on a background plane at
/// `background_mm` (0 for none), with its eq. 6 edge map.
pub fn observe(mesh: &Mesh, cam: &Camera, pose: &Pose, background_mm: u16) -> Observation {
    let (depth, _) = render_full(&[(mesh, *pose)], cam);
    let depth: Vec<u16> = depth
        .iter()
        .map(|&z| {
            if z > 0.0 {
                z.round().clamp(1.0, 65535.0) as u16
            } else {
                background_mm
            }
        })
        .collect();
    Observation::from_depth(cam, depth)
}

/// `n` poses scattered around `centre`: +-`dt` metres per axis and +-`da` radians per angle.
pub fn poses_around(centre: &Pose, n: usize, dt: f64, da: f64, seed: u64) -> Vec<Pose> {
    let mut rng = SplitMix64::new(seed);
    (0..n)
        .map(|_| Pose {
            t: centre.t.map(|x| x + rng.range(-dt, dt)),
            rpy: centre.rpy.map(|a| a + rng.range(-da, da)),
        })
        .collect()
}
