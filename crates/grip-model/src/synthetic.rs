//! Synthetic observations for tests and benchmarks: a mesh rendered at a ground-truth pose into a
//! full depth image (exact float renderer, rounded to mm), with its eq. 6 edge map.

use crate::camera::{Camera, Frame};
use crate::edges::{observed_edges, smoothness_q16, DEFAULT_SMOOTHNESS};
use crate::float_raster::render_float;
use crate::likelihood::Observation;
use crate::mesh::Mesh;
use crate::pose::Pose;
use crate::raster::Cull;
use crate::stimulus::SplitMix64;

/// Depth of `mesh` at `pose` over the whole image, on a background plane at `background_mm`
/// (0 for none).
pub fn observe(mesh: &Mesh, cam: &Camera, pose: &Pose, background_mm: u16) -> Observation {
    let (w, h) = (cam.width, cam.height);
    let mut depth = vec![background_mm; (w * h) as usize];
    // tile the image with frames (clamped to the border) so the whole image is rendered
    let size = 200.min(w).min(h);
    let mut v = 0;
    while v < h {
        let v0 = v.min(h - size);
        let mut u = 0;
        while u < w {
            let u0 = u.min(w - size);
            let frame = Frame { u0, v0, size };
            let f = render_float(mesh, cam, &frame, pose, Cull::Back).to_u16();
            for j in 0..size {
                for i in 0..size {
                    let z = f[(j * size + i) as usize];
                    let cell = &mut depth[((v0 + j) * w + u0 + i) as usize];
                    if z != 0 && (*cell == 0 || z < *cell) {
                        *cell = z;
                    }
                }
            }
            u += size;
        }
        v += size;
    }
    let edges = observed_edges(
        &depth,
        &cam.quantize(),
        smoothness_q16(DEFAULT_SMOOTHNESS).unwrap(),
    );
    Observation {
        width: w,
        height: h,
        depth,
        edges,
    }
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
