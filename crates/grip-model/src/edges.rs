//! Edge features.
//!
//! Rendered contour: a covered pixel p is a contour pixel when one of its 4-neighbours q inside the
//! frame is uncovered, or is covered and farther than p by more than the depth-step threshold T
//! (`depth(q) - depth(p) > T`): the contour sits on the near side of every silhouette and
//! self-occlusion. Neighbours outside the frame are ignored, so a frame border is never a contour.
//! Interior edges between adjacent triangles are never marked: the rule reads only the finished
//! z-buffer, never triangle edges. In hardware it is a 3-row window (two line buffers) over the
//! depth stream the inlier pass reads anyway: an AND/OR of coverage bits and four comparators, and
//! no extra pass over memory.
//!
//! Observed edges (paper eq. 6): pixel a with depth is an edge when its local surface smoothness
//! `c(a) = ||sum_{a' in N(a)} (p(a') - p(a))|| / (|N(a)| ||p(a)||)` exceeds theta, where N(a) is
//! the 8-neighbours of a with depth and p the back-projected point. Computed once per frame, in
//! exact integer arithmetic (see [`observed_edges`]).

use crate::camera::CameraQ;

/// Default depth-step threshold of the rendered contour, mm.
pub const DEFAULT_DEPTH_STEP_MM: u16 = 30;
/// Default smoothness threshold theta of eq. 6.
pub const DEFAULT_SMOOTHNESS: f64 = 0.01;

/// Is window pixel (i, j) of a `size x size` depth frame (0 = uncovered) a contour pixel?
#[inline]
pub fn is_contour(depth: &[u16], size: u32, i: u32, j: u32, step: u16) -> bool {
    let idx = (j * size + i) as usize;
    let d = depth[idx];
    if d == 0 {
        return false;
    }
    let s = size as usize;
    let far = |q: u16| q == 0 || u32::from(q) > u32::from(d) + u32::from(step);
    (i > 0 && far(depth[idx - 1]))
        || (i + 1 < size && far(depth[idx + 1]))
        || (j > 0 && far(depth[idx - s]))
        || (j + 1 < size && far(depth[idx + s]))
}

/// The contour map of a depth frame.
pub fn contour_map(depth: &[u16], size: u32, step: u16) -> Vec<bool> {
    let mut out = vec![false; depth.len()];
    for j in 0..size {
        for i in 0..size {
            out[(j * size + i) as usize] = is_contour(depth, size, i, j, step);
        }
    }
    out
}

/// The float twin's contour map (same rule on f64 depths, 0.0 = uncovered).
pub fn contour_map_f64(depth: &[f64], size: u32, step: f64) -> Vec<bool> {
    let s = size as usize;
    let mut out = vec![false; depth.len()];
    for j in 0..s {
        for i in 0..s {
            let d = depth[j * s + i];
            if d <= 0.0 {
                continue;
            }
            let far = |q: f64| q <= 0.0 || q - d > step;
            out[j * s + i] = (i > 0 && far(depth[j * s + i - 1]))
                || (i + 1 < s && far(depth[j * s + i + 1]))
                || (j > 0 && far(depth[(j - 1) * s + i]))
                || (j + 1 < s && far(depth[(j + 1) * s + i]));
        }
    }
    out
}

/// Pixels of a covered region that touch an uncovered 4-neighbour inside the frame.
pub fn mask_boundary(depth: &[u16], size: u32) -> Vec<bool> {
    contour_map(depth, size, u16::MAX)
}

/// The smoothness threshold theta as the Q.16 integer eq. 6 is compared with.
pub fn smoothness_q16(theta: f64) -> Option<u64> {
    if !theta.is_finite() || theta <= 0.0 || theta >= 1.0 {
        return None;
    }
    Some((theta * 65536.0).round().max(1.0) as u64)
}

/// Normalised ray component `round(2^16 (256 u - c) / f)` for Q.8 camera values (ties up).
fn ray_q16(u: u32, c: i64, f: i64) -> i64 {
    let num = ((i64::from(u) << 8) - c) << 16;
    (2 * num + f).div_euclid(2 * f)
}

/// The 8-neighbours of image pixel (u, v) inside the image that have depth: (u', v', z').
fn neighbours_with_depth(
    depth: &[u16],
    w: usize,
    h: usize,
    u: usize,
    v: usize,
) -> impl Iterator<Item = (usize, usize, u16)> + '_ {
    (v.saturating_sub(1)..=(v + 1).min(h - 1))
        .flat_map(move |vv| (u.saturating_sub(1)..=(u + 1).min(w - 1)).map(move |uu| (uu, vv)))
        .filter(move |&(uu, vv)| (uu, vv) != (u, v))
        .filter_map(move |(uu, vv)| {
            let z = depth[vv * w + uu];
            (z != 0).then_some((uu, vv, z))
        })
}

/// Observed edge map of a full depth image (eq. 6), exact integers:
/// `p(u, v) = z * (rx(u), ry(v), 2^16)` with `rx(u) = round(2^16 (u - cx) / fx)`, and `a` is an
/// edge iff `|N| > 0` and `||S||^2 * 2^32 > theta_q^2 |N|^2 ||p||^2` (`theta_q` = theta in Q.16).
/// Magnitudes: |rx| < 2^26, z < 2^16, so |S| < 2^46 and both sides fit in u128.
pub fn observed_edges(depth: &[u16], cam: &CameraQ, theta_q16: u64) -> Vec<bool> {
    let (w, h) = (cam.width as usize, cam.height as usize);
    assert_eq!(
        depth.len(),
        w * h,
        "depth image size differs from the camera's"
    );
    let rx: Vec<i64> = (0..cam.width).map(|u| ray_q16(u, cam.cx, cam.fx)).collect();
    let ry: Vec<i64> = (0..cam.height)
        .map(|v| ray_q16(v, cam.cy, cam.fy))
        .collect();
    let point = |u: usize, v: usize, z: u16| -> [i128; 3] {
        let z = i128::from(z);
        [z * i128::from(rx[u]), z * i128::from(ry[v]), z << 16]
    };
    let theta2 = u128::from(theta_q16) * u128::from(theta_q16);
    let mut out = vec![false; w * h];
    for v in 0..h {
        for u in 0..w {
            let z = depth[v * w + u];
            if z == 0 {
                continue;
            }
            let p = point(u, v, z);
            let mut s = [0i128; 3];
            let mut n = 0u128;
            for (uu, vv, zq) in neighbours_with_depth(depth, w, h, u, v) {
                let q = point(uu, vv, zq);
                for k in 0..3 {
                    s[k] += q[k] - p[k];
                }
                n += 1;
            }
            if n == 0 {
                continue;
            }
            let norm2 = |a: [i128; 3]| -> u128 { a.iter().map(|&c| (c * c) as u128).sum() };
            out[v * w + u] = (norm2(s) << 32) > theta2 * n * n * norm2(p);
        }
    }
    out
}

/// The float twin of [`observed_edges`] (f64 back-projection with the unquantised camera).
pub fn observed_edges_f64(depth: &[u16], cam: &crate::camera::Camera, theta: f64) -> Vec<bool> {
    let (w, h) = (cam.width as usize, cam.height as usize);
    let point = |u: usize, v: usize, z: f64| {
        nalgebra::Vector3::new(
            (u as f64 - cam.cx) / cam.fx * z,
            (v as f64 - cam.cy) / cam.fy * z,
            z,
        )
    };
    let mut out = vec![false; w * h];
    for v in 0..h {
        for u in 0..w {
            let z = depth[v * w + u];
            if z == 0 {
                continue;
            }
            let p = point(u, v, f64::from(z));
            let mut s = nalgebra::Vector3::zeros();
            let mut n = 0.0;
            for (uu, vv, zq) in neighbours_with_depth(depth, w, h, u, v) {
                s += point(uu, vv, f64::from(zq)) - p;
                n += 1.0;
            }
            out[v * w + u] = n > 0.0 && s.norm() / (n * p.norm()) > theta;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera::Camera;

    #[test]
    fn contour_rule() {
        // 5x5 frame: a 3x3 square at depth 500, its centre raised to 450 (nearer) and a far pixel
        let size = 5;
        let mut d = vec![0u16; 25];
        for j in 1..4 {
            for i in 1..4 {
                d[j * 5 + i] = 500;
            }
        }
        d[2 * 5 + 2] = 450; // 50 mm nearer than its neighbours: a self-occlusion contour
        let c = contour_map(&d, size, 20);
        for j in 1..4 {
            for i in 1..4 {
                assert!(c[j * 5 + i], "({i},{j}) should be contour");
            }
        }
        let c = contour_map(&d, size, 60); // step below threshold: only the ring
        assert!(!c[2 * 5 + 2]);
        assert!(c[5 + 1]);
        // frame border is not a contour
        let full = vec![700u16; 25];
        assert!(contour_map(&full, 5, 20).iter().all(|&b| !b));
    }

    #[test]
    fn observed_edges_find_a_depth_step_and_not_a_plane() {
        let cam = Camera::default().quantize();
        let (w, h) = (640usize, 480usize);
        // a slanted plane with a 100 mm step at column 300
        let mut d = vec![0u16; w * h];
        for v in 0..h {
            for u in 0..w {
                d[v * w + u] = (800 + u / 4 + if u >= 300 { 100 } else { 0 }) as u16;
            }
        }
        let theta = smoothness_q16(DEFAULT_SMOOTHNESS).unwrap();
        let e = observed_edges(&d, &cam, theta);
        let ef = observed_edges_f64(&d, &Camera::default(), DEFAULT_SMOOTHNESS);
        for v in 1..h - 1 {
            assert!(e[v * w + 299] && e[v * w + 300], "row {v}");
            assert!(!e[v * w + 100] && !e[v * w + 500], "row {v}");
        }
        let differ = e.iter().zip(&ef).filter(|(a, b)| a != b).count();
        assert!(differ < 50, "{differ} pixels differ from the float twin");
    }
}
