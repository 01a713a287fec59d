//! The 15 object classes of the paper's figure 4, built from primitives with YCB's real dimensions
//! (metres; shapes approximate but recognisable). `grip models` writes them to `models/`; each mesh
//! is centred on its bounding box, z along the object's long or upright axis.

use crate::mesh::Mesh;
use crate::shapes::*;
use std::f64::consts::{FRAC_PI_2, PI};

/// One object class.
#[derive(Clone, Copy, Debug)]
pub struct YcbModel {
    /// BOP / YCB-Video object id.
    pub obj_id: u32,
    /// YCB name, also the OBJ file stem.
    pub name: &'static str,
    /// Nominal bounding-box size in metres (x, y, z) the generated mesh must match.
    pub size: [f64; 3],
    /// Symmetric for ADD-S (YCB-Video convention).
    pub symmetric: bool,
    build: fn() -> Mesh,
}

impl YcbModel {
    pub fn mesh(&self) -> Mesh {
        centre((self.build)())
    }
    pub fn file_name(&self) -> String {
        format!("{}.obj", self.name)
    }
}

/// The 15 classes in the order of the paper's figure 4.
pub const MODELS: [YcbModel; 15] = [
    YcbModel {
        obj_id: 2,
        name: "003_cracker_box",
        size: [0.072, 0.164, 0.213],
        symmetric: false,
        build: cracker_box,
    },
    YcbModel {
        obj_id: 3,
        name: "005_tomato_soup_can",
        size: [0.068, 0.068, 0.102],
        symmetric: true,
        build: soup_can,
    },
    YcbModel {
        obj_id: 5,
        name: "006_mustard_bottle",
        size: [0.095, 0.058, 0.190],
        symmetric: false,
        build: mustard_bottle,
    },
    YcbModel {
        obj_id: 6,
        name: "007_tuna_fish_can",
        size: [0.085, 0.085, 0.033],
        symmetric: true,
        build: tuna_can,
    },
    YcbModel {
        obj_id: 9,
        name: "010_potted_meat_can",
        size: [0.097, 0.050, 0.082],
        symmetric: false,
        build: potted_meat_can,
    },
    YcbModel {
        obj_id: 10,
        name: "011_banana",
        size: [0.190, 0.036, 0.036],
        symmetric: false,
        build: banana,
    },
    YcbModel {
        obj_id: 11,
        name: "019_pitcher_base",
        size: [0.143, 0.108, 0.235],
        symmetric: false,
        build: pitcher_base,
    },
    YcbModel {
        obj_id: 12,
        name: "021_bleach_cleanser",
        size: [0.098, 0.065, 0.250],
        symmetric: false,
        build: bleach_cleanser,
    },
    YcbModel {
        obj_id: 13,
        name: "024_bowl",
        size: [0.159, 0.159, 0.053],
        symmetric: true,
        build: bowl,
    },
    YcbModel {
        obj_id: 14,
        name: "025_mug",
        size: [0.117, 0.080, 0.082],
        symmetric: false,
        build: mug,
    },
    YcbModel {
        obj_id: 16,
        name: "037_scissors",
        size: [0.090, 0.200, 0.014],
        symmetric: false,
        build: scissors,
    },
    YcbModel {
        obj_id: 17,
        name: "040_large_marker",
        size: [0.018, 0.018, 0.121],
        symmetric: false,
        build: large_marker,
    },
    YcbModel {
        obj_id: 19,
        name: "051_large_clamp",
        size: [0.125, 0.165, 0.032],
        symmetric: true,
        build: large_clamp,
    },
    YcbModel {
        obj_id: 20,
        name: "052_extra_large_clamp",
        size: [0.165, 0.213, 0.037],
        symmetric: true,
        build: extra_large_clamp,
    },
    YcbModel {
        obj_id: 21,
        name: "061_foam_brick",
        size: [0.050, 0.075, 0.050],
        symmetric: true,
        build: foam_brick,
    },
];

/// Find a class by name (with or without the numeric prefix) or obj_id.
pub fn find(key: &str) -> Option<&'static YcbModel> {
    MODELS.iter().find(|m| {
        m.name == key
            || m.name.split_once('_').map(|(_, n)| n) == Some(key)
            || key.parse() == Ok(m.obj_id)
    })
}

fn cracker_box() -> Mesh {
    cuboid([0.072, 0.164, 0.213], 0.012)
}

/// Can profile with a rolled rim at both ends and `bands` rings along the side.
fn can(d: f64, h: f64, bands: usize, seg: usize) -> Mesh {
    let (r, rim) = (d / 2.0, 0.003);
    let mut prof = vec![(0.0, rim * 0.5), (r - rim, rim * 0.5), (r - rim * 0.4, 0.0)];
    for k in 0..=bands {
        prof.push((r, rim + (h - 2.0 * rim) * k as f64 / bands as f64));
    }
    prof.extend([
        (r - rim * 0.4, h),
        (r - rim, h - rim * 0.5),
        (0.0, h - rim * 0.5),
    ]);
    revolve(&circle(seg), &prof)
}

fn soup_can() -> Mesh {
    can(0.068, 0.102, 8, 48)
}

fn tuna_can() -> Mesh {
    can(0.085, 0.033, 3, 64)
}

fn mustard_bottle() -> Mesh {
    // rounded-rectangle body tapering to a shoulder, then a cap
    let sec = superellipse(0.0475, 0.029, 2.6, 48);
    let mut prof = vec![(0.0, 0.0)];
    for k in 0..=8 {
        let z = 0.145 * k as f64 / 8.0;
        prof.push((1.0 - 0.06 * (z / 0.145), z));
    }
    prof.extend([(0.85, 0.152), (0.6, 0.158), (0.38, 0.161), (0.0, 0.161)]);
    let mut m = revolve(&sec, &prof);
    m.append(&cylinder(0.011, 0.160, 0.190, 24, 3));
    m
}

fn potted_meat_can() -> Mesh {
    let sec = superellipse(0.0485, 0.025, 5.0, 48);
    let mut prof = vec![(0.0, 0.0), (0.94, 0.0)];
    for k in 0..=5 {
        prof.push((1.0, 0.003 + 0.076 * k as f64 / 5.0));
    }
    prof.extend([(0.94, 0.082), (0.0, 0.082)]);
    revolve(&sec, &prof)
}

fn banana() -> Mesh {
    // a tapered tube along a shallow arc in the x-y plane
    let n = 24;
    let path: Vec<[f64; 3]> = (0..=n)
        .map(|k| {
            let t = k as f64 / n as f64;
            let x = -0.086 + 0.172 * t;
            [x, 0.018 * (1.0 - (2.0 * t - 1.0).powi(2)), 0.0]
        })
        .collect();
    tube(
        &path,
        |t| 0.004 + 0.013 * (PI * t).sin().powf(0.6),
        20,
        false,
    )
}

fn pitcher_base() -> Mesh {
    let prof: Vec<(f64, f64)> = [
        (0.0, 0.0),
        (0.050, 0.0),
        (0.054, 0.010),
        (0.054, 0.040),
        (0.054, 0.080),
        (0.052, 0.120),
        (0.049, 0.160),
        (0.046, 0.200),
        (0.045, 0.225),
        (0.047, 0.235),
        (0.0, 0.235),
    ]
    .to_vec();
    let mut m = revolve(&circle(48), &prof);
    // handle: a half loop on +x from z = 0.05 to 0.21
    let path: Vec<[f64; 3]> = (0..=16)
        .map(|k| {
            let a = -FRAC_PI_2 + PI * k as f64 / 16.0;
            [0.040 + 0.040 * a.cos(), 0.0, 0.130 + 0.080 * a.sin()]
        })
        .collect();
    m.append(&tube(&path, |_| 0.009, 12, false));
    m
}

fn bleach_cleanser() -> Mesh {
    let sec = superellipse(0.049, 0.0325, 3.0, 48);
    let mut prof = vec![(0.0, 0.0)];
    for k in 0..=8 {
        prof.push((1.0, 0.19 * k as f64 / 8.0));
    }
    prof.extend([(0.8, 0.205), (0.5, 0.215), (0.35, 0.222), (0.0, 0.222)]);
    let mut m = revolve(&sec, &prof);
    m.append(&cylinder(0.0145, 0.220, 0.250, 24, 2));
    m
}

fn bowl() -> Mesh {
    // outer wall up a quarter ellipse, rim, inner wall down
    let (r, h, t) = (0.0795, 0.053, 0.004);
    let mut prof = vec![(0.0, 0.0)];
    for k in 0..=10 {
        let a = FRAC_PI_2 * k as f64 / 10.0;
        prof.push((0.035 + (r - 0.035) * a.sin(), h * (1.0 - a.cos())));
    }
    for k in (0..=10).rev() {
        let a = FRAC_PI_2 * k as f64 / 10.0;
        prof.push((
            0.032 + (r - t - 0.032) * a.sin(),
            t + (h - t) * (1.0 - a.cos()),
        ));
    }
    prof.push((0.0, t));
    revolve(&circle(64), &prof)
}

fn mug() -> Mesh {
    let (r, h, t) = (0.040, 0.082, 0.004);
    let mut prof = vec![(0.0, 0.0)];
    for k in 0..=4 {
        prof.push((r, h * k as f64 / 4.0));
    }
    for k in (0..=4).rev() {
        prof.push((r - t, t + (h - t) * k as f64 / 4.0));
    }
    prof.push((0.0, t));
    let mut m = revolve(&circle(48), &prof);
    let path: Vec<[f64; 3]> = (0..=14)
        .map(|k| {
            let a = -FRAC_PI_2 + PI * k as f64 / 14.0;
            [0.036 + 0.035 * a.cos(), 0.0, 0.042 + 0.024 * a.sin()]
        })
        .collect();
    m.append(&tube(&path, |_| 0.006, 12, false));
    m
}

fn scissors() -> Mesh {
    let mut m = Mesh::default();
    for side in [-1.0, 1.0] {
        // blade from the pivot up, handle from the pivot down to a ring
        let blade = cuboid([0.011, 0.122, 0.004], 0.01);
        m.append(&place(
            blade,
            side * 0.06,
            [side * -0.003, 0.060, side * 0.002],
        ));
        let shank = cuboid([0.008, 0.040, 0.005], 0.01);
        m.append(&place(shank, side * -0.35, [side * 0.010, -0.022, 0.0]));
        let ring: Vec<[f64; 3]> = circle(24)
            .iter()
            .map(|p| [side * 0.024 + 0.016 * p[0], -0.058 + 0.013 * p[1], 0.0])
            .collect();
        m.append(&tube(&ring, |_| 0.0045, 10, true));
    }
    m.append(&cylinder(0.005, -0.007, 0.007, 16, 1));
    m
}

fn large_marker() -> Mesh {
    let mut prof = vec![(0.0, 0.0), (0.0085, 0.0)];
    for k in 0..=6 {
        prof.push((0.009, 0.002 + 0.100 * k as f64 / 6.0));
    }
    prof.extend([
        (0.0075, 0.106),
        (0.005, 0.112),
        (0.0025, 0.118),
        (0.0, 0.121),
    ]);
    revolve(&circle(24), &prof)
}

/// A spring clamp: two jaws, two handles and a pivot, scaled to (width, length, thickness).
fn clamp(w: f64, l: f64, t: f64) -> Mesh {
    let mut m = Mesh::default();
    for side in [-1.0, 1.0] {
        let jaw = cuboid([0.16 * w, 0.42 * l, 0.9 * t], 0.012);
        m.append(&place(jaw, side * 0.10, [side * 0.20 * w, 0.27 * l, 0.0]));
        let pad = cuboid([0.22 * w, 0.08 * l, t], 0.012);
        m.append(&place(pad, 0.0, [side * 0.06 * w, 0.46 * l, 0.0]));
        let handle = cuboid([0.18 * w, 0.55 * l, 0.8 * t], 0.012);
        m.append(&place(
            handle,
            side * -0.22,
            [side * 0.31 * w, -0.22 * l, 0.0],
        ));
    }
    let pivot = rotate_x(cylinder(0.12 * w, -0.5 * t, 0.5 * t, 24, 1), 0.0);
    m.append(&pivot);
    m
}

fn large_clamp() -> Mesh {
    clamp(0.125, 0.165, 0.032)
}

fn extra_large_clamp() -> Mesh {
    clamp(0.165, 0.213, 0.037)
}

fn foam_brick() -> Mesh {
    cuboid([0.050, 0.075, 0.050], 0.008)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shapes::signed_volume;

    #[test]
    fn models_have_ycb_dimensions_and_sane_sizes() {
        let mut bad = Vec::new();
        for m in &MODELS {
            let mesh = m.mesh();
            mesh.validate().unwrap();
            let n = mesh.triangles.len();
            assert!((200..=4096).contains(&n), "{}: {n} triangles", m.name);
            let (lo, hi) = mesh.bounds();
            for k in 0..3 {
                let got = hi[k] - lo[k];
                let rel = (got - m.size[k]).abs() / m.size[k];
                if rel >= 0.12 {
                    bad.push(format!(
                        "{} axis {k}: {got:.4} m vs {:.4} m",
                        m.name, m.size[k]
                    ));
                }
                assert!((hi[k] + lo[k]).abs() < 1e-9, "{} not centred", m.name);
            }
            assert!(
                signed_volume(&mesh) > 0.0,
                "{} is not wound outward",
                m.name
            );
        }
        assert!(bad.is_empty(), "{bad:#?}");
    }

    #[test]
    fn find_by_name_or_id() {
        assert_eq!(find("cracker_box").unwrap().obj_id, 2);
        assert_eq!(find("003_cracker_box").unwrap().obj_id, 2);
        assert_eq!(find("21").unwrap().name, "061_foam_brick");
        assert!(find("teapot").is_none());
    }
}
