//! Mesh primitives for the model generator and the tests. Every primitive is closed and wound
//! counter-clockwise seen from outside (the OBJ convention), so back-face culling keeps the surface
//! facing the camera.

use crate::mesh::Mesh;
use std::f64::consts::TAU;

fn push(m: &mut Mesh, v: [f64; 3]) -> u32 {
    m.vertices.push(v);
    (m.vertices.len() - 1) as u32
}

/// A closed counter-clockwise unit circle of `n` points.
pub fn circle(n: usize) -> Vec<[f64; 2]> {
    (0..n)
        .map(|k| {
            let a = TAU * k as f64 / n as f64;
            [a.cos(), a.sin()]
        })
        .collect()
}

/// A closed counter-clockwise superellipse |x/a|^e + |y/b|^e = 1 of `n` points (e = 2 is an
/// ellipse, larger e a rounded rectangle).
pub fn superellipse(a: f64, b: f64, e: f64, n: usize) -> Vec<[f64; 2]> {
    (0..n)
        .map(|k| {
            let t = TAU * k as f64 / n as f64;
            let f = |c: f64| c.signum() * c.abs().powf(2.0 / e);
            [a * f(t.cos()), b * f(t.sin())]
        })
        .collect()
}

/// Sweep a closed CCW `section` along z: ring k is `section * s_k` at height `z_k` for each
/// `(s_k, z_k)` of `profile`. A profile point with s = 0 is a pole (one vertex). The profile must
/// keep the solid on its left in the (s, z) half-plane (e.g. up the outside, down the inside).
pub fn revolve(section: &[[f64; 2]], profile: &[(f64, f64)]) -> Mesh {
    let mut m = Mesh::default();
    let n = section.len() as u32;
    let rings: Vec<Vec<u32>> = profile
        .iter()
        .map(|&(s, z)| {
            if s == 0.0 {
                vec![push(&mut m, [0.0, 0.0, z])]
            } else {
                section
                    .iter()
                    .map(|p| push(&mut m, [p[0] * s, p[1] * s, z]))
                    .collect()
            }
        })
        .collect();
    for w in rings.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        for k in 0..n as usize {
            let k1 = (k + 1) % n as usize;
            match (a.len(), b.len()) {
                (1, 1) => {}
                (1, _) => m.triangles.push([a[0], b[k1], b[k]]),
                (_, 1) => m.triangles.push([a[k], a[k1], b[0]]),
                _ => {
                    m.triangles.push([a[k], a[k1], b[k1]]);
                    m.triangles.push([a[k], b[k1], b[k]]);
                }
            }
        }
    }
    // pole fans are the quad rule's non-degenerate halves, so they share its orientation
    m
}

/// Sweep a circle of radius `radius(t)` (t in [0, 1] along the path) around a polyline `path`,
/// with `segs` points per ring; open paths get flat end caps, `closed` paths become a torus.
pub fn tube(path: &[[f64; 3]], radius: impl Fn(f64) -> f64, segs: usize, closed: bool) -> Mesh {
    use nalgebra::Vector3;
    let np = path.len();
    let p: Vec<Vector3<f64>> = path
        .iter()
        .map(|q| Vector3::new(q[0], q[1], q[2]))
        .collect();
    let tangent = |i: usize| -> Vector3<f64> {
        let (a, b) = if closed {
            (p[(i + np - 1) % np], p[(i + 1) % np])
        } else {
            (p[i.saturating_sub(1)], p[(i + 1).min(np - 1)])
        };
        (b - a).normalize()
    };
    // parallel-transport frames
    let t0 = tangent(0);
    let helper = if t0.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let mut nrm = t0.cross(&helper).normalize();
    let mut m = Mesh::default();
    let mut rings = Vec::new();
    for (i, &pi) in p.iter().enumerate() {
        let t = tangent(i);
        nrm = (nrm - t * nrm.dot(&t)).normalize();
        let b = t.cross(&nrm);
        let r = radius(if np > 1 {
            i as f64 / (np - 1) as f64
        } else {
            0.0
        });
        let ring: Vec<u32> = (0..segs)
            .map(|k| {
                let a = TAU * k as f64 / segs as f64;
                let q = pi + (nrm * a.cos() + b * a.sin()) * r;
                push(&mut m, [q.x, q.y, q.z])
            })
            .collect();
        rings.push(ring);
    }
    let quads = if closed { np } else { np - 1 };
    for i in 0..quads {
        let (a, b) = (&rings[i], &rings[(i + 1) % np]);
        for k in 0..segs {
            let k1 = (k + 1) % segs;
            m.triangles.push([a[k], a[k1], b[k1]]);
            m.triangles.push([a[k], b[k1], b[k]]);
        }
    }
    if !closed {
        let c0 = push(&mut m, path[0]);
        let c1 = push(&mut m, path[np - 1]);
        let (first, last) = (rings[0].clone(), rings[np - 1].clone());
        for k in 0..segs {
            let k1 = (k + 1) % segs;
            m.triangles.push([c0, first[k1], first[k]]);
            m.triangles.push([c1, last[k], last[k1]]);
        }
    }
    m
}

/// An axis-aligned box centred at the origin, each face an n x m grid with cells of about `cell`.
pub fn cuboid(size: [f64; 3], cell: f64) -> Mesh {
    let h = size.map(|s| s / 2.0);
    let mut m = Mesh::default();
    // (origin, axis a, axis b) with a x b outward
    let faces: [([f64; 3], [f64; 3], [f64; 3]); 6] = [
        (
            [h[0], -h[1], -h[2]],
            [0.0, size[1], 0.0],
            [0.0, 0.0, size[2]],
        ), // +x
        (
            [-h[0], -h[1], -h[2]],
            [0.0, 0.0, size[2]],
            [0.0, size[1], 0.0],
        ), // -x
        (
            [-h[0], h[1], -h[2]],
            [0.0, 0.0, size[2]],
            [size[0], 0.0, 0.0],
        ), // +y
        (
            [-h[0], -h[1], -h[2]],
            [size[0], 0.0, 0.0],
            [0.0, 0.0, size[2]],
        ), // -y
        (
            [-h[0], -h[1], h[2]],
            [size[0], 0.0, 0.0],
            [0.0, size[1], 0.0],
        ), // +z
        (
            [-h[0], -h[1], -h[2]],
            [0.0, size[1], 0.0],
            [size[0], 0.0, 0.0],
        ), // -z
    ];
    for (o, a, b) in faces {
        let len = |v: [f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        let na = ((len(a) / cell).round() as usize).max(1);
        let nb = ((len(b) / cell).round() as usize).max(1);
        let base = m.vertices.len() as u32;
        for j in 0..=nb {
            for i in 0..=na {
                let (s, t) = (i as f64 / na as f64, j as f64 / nb as f64);
                m.vertices
                    .push([0, 1, 2].map(|k| o[k] + a[k] * s + b[k] * t));
            }
        }
        let id = |i: usize, j: usize| base + (j * (na + 1) + i) as u32;
        for j in 0..nb {
            for i in 0..na {
                m.triangles.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
                m.triangles.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
            }
        }
    }
    m
}

/// A closed cylinder of radius r from z = z0 to z1, `seg` around and `rings` bands along z.
pub fn cylinder(r: f64, z0: f64, z1: f64, seg: usize, rings: usize) -> Mesh {
    let mut prof = vec![(0.0, z0)];
    for k in 0..=rings {
        prof.push((r, z0 + (z1 - z0) * k as f64 / rings as f64));
    }
    prof.push((0.0, z1));
    revolve(&circle(seg), &prof)
}

/// A UV sphere (convex) of radii (a, b, c) with `seg` meridians and `bands` parallels.
pub fn ellipsoid(radii: [f64; 3], seg: usize, bands: usize) -> Mesh {
    let prof: Vec<(f64, f64)> = (0..=bands)
        .map(|k| {
            let phi = std::f64::consts::PI * k as f64 / bands as f64;
            let s = phi.sin();
            (if k == 0 || k == bands { 0.0 } else { s }, -phi.cos())
        })
        .collect();
    let mut m = revolve(&circle(seg), &prof);
    for v in &mut m.vertices {
        *v = [v[0] * radii[0], v[1] * radii[1], v[2] * radii[2]];
    }
    m
}

/// Apply a rotation about z (radians) then a translation to every vertex.
pub fn place(mut m: Mesh, yaw: f64, t: [f64; 3]) -> Mesh {
    let (s, c) = yaw.sin_cos();
    for v in &mut m.vertices {
        *v = [
            c * v[0] - s * v[1] + t[0],
            s * v[0] + c * v[1] + t[1],
            v[2] + t[2],
        ];
    }
    m
}

/// Rotate about x by `a` radians.
pub fn rotate_x(mut m: Mesh, a: f64) -> Mesh {
    let (s, c) = a.sin_cos();
    for v in &mut m.vertices {
        *v = [v[0], c * v[1] - s * v[2], s * v[1] + c * v[2]];
    }
    m
}

/// Translate so that the bounding box is centred at the origin.
pub fn centre(mut m: Mesh) -> Mesh {
    let (lo, hi) = m.bounds();
    let c = [0, 1, 2].map(|k| (lo[k] + hi[k]) / 2.0);
    for v in &mut m.vertices {
        *v = [v[0] - c[0], v[1] - c[1], v[2] - c[2]];
    }
    m
}

/// Signed volume (positive for a closed outward-wound mesh).
pub fn signed_volume(m: &Mesh) -> f64 {
    m.triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|k| m.vertices[k as usize]);
            (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                + a[2] * (b[0] * c[1] - b[1] * c[0]))
                / 6.0
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn primitives_are_closed_and_outward() {
        let c = cylinder(0.05, 0.0, 0.1, 32, 4);
        let v = signed_volume(&c);
        let exact = std::f64::consts::PI * 0.05 * 0.05 * 0.1;
        assert!(
            v > 0.0 && (v - exact).abs() / exact < 0.02,
            "{v} vs {exact}"
        );
        let b = cuboid([0.1, 0.2, 0.3], 0.05);
        assert!((signed_volume(&b) - 0.006).abs() < 1e-9);
        let s = ellipsoid([0.05, 0.05, 0.05], 32, 16);
        assert!(signed_volume(&s) > 0.0);
        let t = tube(&[[0.0, 0.0, 0.0], [0.0, 0.0, 0.1]], |_| 0.01, 16, false);
        assert!(signed_volume(&t) > 0.0);
        let ring: Vec<[f64; 3]> = circle(24)
            .iter()
            .map(|p| [p[0] * 0.05, p[1] * 0.05, 0.0])
            .collect();
        assert!(signed_volume(&tube(&ring, |_| 0.01, 12, true)) > 0.0);
        // a shell profile: up the outside, down the inside
        let shell = revolve(
            &circle(24),
            &[
                (0.0, 0.0),
                (0.05, 0.0),
                (0.05, 0.1),
                (0.045, 0.1),
                (0.045, 0.005),
                (0.0, 0.005),
            ],
        );
        let vol = signed_volume(&shell);
        let want = std::f64::consts::PI * (0.05f64.powi(2) * 0.1 - 0.045f64.powi(2) * 0.095);
        assert!((vol - want).abs() / want < 0.03, "{vol} vs {want}");
    }
}
