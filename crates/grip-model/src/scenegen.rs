//! Synthetic BOP scenes for tests and demos: models standing on a support plane, occluders, depth
//! with Kinect-like noise, ground truth and stage-1 detections with realistic mistakes.
//!
//! Depth noise (Nguyen et al. 2012, Kinect v1 axial model): sigma(z) = 1.2 mm + 1.9 mm/m^2
//! (z - 0.4 m)^2, quantised to 1 mm; 1% of pixels dropped at random and 30% of the pixels beside a
//! depth step above 20 mm. Detections: the box of each object's visible pixels, shifted and scaled,
//! with a score; one false positive per image (a box on the support plane labelled as a present
//! object). Presets: `occluded` (objects in close proximity, an occluder in front, scores
//! 0.55-0.95, boxes +-5% shifted and +-10% scaled) and `dark` (stage 1 degraded: scores 0.05-0.45,
//! boxes +-15% shifted and +-25% scaled, two extra false positives; depth unaffected).
//! Each instance also gets BOP's visibility record (`scene_gt_info.json`): its projection
//! rendered alone against the pixels it keeps in the scene.

use crate::camera::Camera;
use crate::mesh::Mesh;
use crate::pose::Pose;
use crate::scene::{CameraEntry, DetectionEntry, GtEntry, GtInfoEntry};
use crate::shapes::{cuboid, cylinder};
use crate::stimulus::SplitMix64;
use crate::synthetic::render_full;
use crate::ycb::YcbModel;
use nalgebra::{Matrix3, Rotation3, Vector3};
use std::collections::BTreeMap;

/// The two settings of the paper's evaluation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Preset {
    Occluded,
    Dark,
}

impl Preset {
    pub fn parse(s: &str) -> Result<Preset, crate::InputError> {
        match s {
            "occluded" => Ok(Preset::Occluded),
            "dark" => Ok(Preset::Dark),
            _ => Err(crate::InputError::new(format!(
                "--preset '{s}': expected 'occluded' or 'dark'"
            ))),
        }
    }
}

/// Everything a generated scene holds.
pub struct GeneratedScene {
    pub cameras: BTreeMap<u32, CameraEntry>,
    pub gt: BTreeMap<u32, Vec<GtEntry>>,
    /// How much of each ground-truth instance is visible (BOP's `scene_gt_info.json`).
    pub gt_info: BTreeMap<u32, Vec<GtInfoEntry>>,
    pub depths: BTreeMap<u32, (u32, u32, Vec<u16>)>,
    pub detections: Vec<DetectionEntry>,
}

/// Box `[x, y, w, h]` of the pixels of a `width`-wide mask, `[-1; 4]` when it has none.
fn mask_box(mask: impl Iterator<Item = bool>, width: usize) -> [i64; 4] {
    let (mut u0, mut v0, mut u1, mut v1) = (usize::MAX, usize::MAX, 0, 0);
    for (idx, on) in mask.enumerate() {
        if on {
            let (u, v) = (idx % width, idx / width);
            u0 = u0.min(u);
            v0 = v0.min(v);
            u1 = u1.max(u + 1);
            v1 = v1.max(v + 1);
        }
    }
    if u0 >= u1 {
        return [-1; 4];
    }
    [u0 as i64, v0 as i64, (u1 - u0) as i64, (v1 - v0) as i64]
}

/// BOP's visibility record of item `k` of an image: its whole projection rendered alone against
/// the pixels it owns in the scene's render (`owner`) and those with a depth value (`noisy`).
fn visibility(
    item: &(&Mesh, Pose),
    k: usize,
    owner: &[i32],
    noisy: &[u16],
    cam: &Camera,
) -> GtInfoEntry {
    let (alone, _) = render_full(&[*item], cam);
    let w = cam.width as usize;
    let all = alone.iter().filter(|&&z| z > 0.0).count() as u64;
    let visib = owner.iter().filter(|&&o| o == k as i32).count() as u64;
    let valid = owner
        .iter()
        .zip(noisy)
        .filter(|&(&o, &z)| o == k as i32 && z != 0)
        .count() as u64;
    GtInfoEntry {
        bbox_obj: mask_box(alone.iter().map(|&z| z > 0.0), w),
        bbox_visib: mask_box(owner.iter().map(|&o| o == k as i32), w),
        px_count_all: all,
        px_count_valid: valid,
        px_count_visib: visib,
        visib_fract: if all == 0 {
            0.0
        } else {
            visib as f64 / all as f64
        },
    }
}

/// Generate `images` images with the given preset and seed, scene id `scene_id`. Image k shows
/// `per_image` of `models` (taken in turn, so every model appears equally often), the tallest in
/// the back row of three and the others in a front row, in close proximity.
pub fn generate(
    all_models: &[&YcbModel],
    per_image: usize,
    preset: Preset,
    images: u32,
    seed: u64,
    scene_id: u32,
    cam: &Camera,
) -> GeneratedScene {
    let mut rng = SplitMix64::new(seed);
    let mut out = GeneratedScene {
        cameras: BTreeMap::new(),
        gt: BTreeMap::new(),
        gt_info: BTreeMap::new(),
        depths: BTreeMap::new(),
        detections: Vec::new(),
    };
    let all_meshes: Vec<Mesh> = all_models.iter().map(|m| m.mesh()).collect();
    let per_image = per_image.clamp(1, all_models.len());
    let table = cuboid([1.6, 1.6, 0.02], 0.2);
    let occluder = cylinder(0.03, -0.06, 0.06, 24, 2);
    for image_id in 1..=images {
        // this image's objects, tallest first
        let mut pick: Vec<usize> = (0..per_image)
            .map(|i| ((image_id as usize - 1) * per_image + i) % all_models.len())
            .collect();
        pick.sort_by(|&a, &b| all_models[b].size[2].total_cmp(&all_models[a].size[2]));
        let models: Vec<&YcbModel> = pick.iter().map(|&k| all_models[k]).collect();
        let meshes: Vec<&Mesh> = pick.iter().map(|&k| &all_meshes[k]).collect();
        // the camera looks down at the table at 30-50 degrees, table centre 0.7-0.9 m away
        let tilt = rng.range(30f64.to_radians(), 50f64.to_radians());
        let dist = rng.range(0.7, 0.9);
        // table frame: z = table normal (up), rotated into the camera
        let up = Vector3::new(0.0, -tilt.cos(), -tilt.sin());
        let fwd = Vector3::new(0.0, tilt.sin(), -tilt.cos()) * -1.0; // away from the camera, in the table plane
        let side = fwd.cross(&up); // (side, fwd, up) is right-handed
        let r_table = Matrix3::from_columns(&[side, fwd, up]);
        let centre = Vector3::new(0.0, 0.0, dist);
        let to_cam = |p: Vector3<f64>| centre + r_table * p;
        let mut items: Vec<(&Mesh, Pose)> = Vec::new();
        let mut gts = Vec::new();
        let spacing = if preset == Preset::Occluded {
            0.12
        } else {
            0.18
        };
        let n = meshes.len();
        for (k, (m, mesh)) in models.iter().zip(meshes.iter().copied()).enumerate() {
            let (lo, hi) = mesh.bounds();
            // back row: slots 0..3 at x = -s, 0, s; front row: the rest, between them
            let (row_y, slot_x) = if k < 3 {
                (0.5, k as f64 - 1.0)
            } else {
                (-0.5, (k - 3) as f64 - ((n - 3).max(1) - 1) as f64 / 2.0)
            };
            let x = slot_x * spacing + rng.range(-0.015, 0.015);
            let y = row_y * spacing + rng.range(-0.015, 0.015);
            let yaw = rng.range(0.0, std::f64::consts::TAU);
            let r_obj = r_table * Rotation3::from_axis_angle(&Vector3::z_axis(), yaw).into_inner();
            // resting on the table: the model's lowest point touches the plane z = 0.01
            let t = to_cam(Vector3::new(x, y, 0.01 - lo[2]));
            let _ = hi;
            let pose = Pose::from_rotation(&r_obj, [t.x, t.y, t.z]);
            items.push((mesh, pose));
            let r = pose.rotation();
            gts.push(GtEntry {
                cam_r_m2c: [
                    r[(0, 0)],
                    r[(0, 1)],
                    r[(0, 2)],
                    r[(1, 0)],
                    r[(1, 1)],
                    r[(1, 2)],
                    r[(2, 0)],
                    r[(2, 1)],
                    r[(2, 2)],
                ],
                cam_t_m2c: [t.x * 1000.0, t.y * 1000.0, t.z * 1000.0],
                obj_id: m.obj_id,
            });
        }
        let table_pose = {
            let t = to_cam(Vector3::zeros());
            Pose::from_rotation(&r_table, [t.x, t.y, t.z])
        };
        items.push((&table, table_pose));
        if preset == Preset::Occluded {
            // an occluding can between the camera and the first rows
            let t = to_cam(Vector3::new(rng.range(-0.08, 0.08), -1.3 * spacing, 0.07));
            items.push((&occluder, Pose::from_rotation(&r_table, [t.x, t.y, t.z])));
        }
        let (depth, owner) = render_full(&items, cam);
        let (w, h) = (cam.width as usize, cam.height as usize);
        // Kinect-like noise
        let gauss = |rng: &mut SplitMix64| {
            let (a, b) = (rng.unit().max(1e-12), rng.unit());
            (-2.0 * a.ln()).sqrt() * (std::f64::consts::TAU * b).cos()
        };
        let mut noisy = vec![0u16; w * h];
        for v in 0..h {
            for u in 0..w {
                let z = depth[v * w + u];
                if z <= 0.0 {
                    continue;
                }
                let step = [(1i64, 0i64), (-1, 0), (0, 1), (0, -1)]
                    .iter()
                    .any(|&(du, dv)| {
                        let (uu, vv) = (u as i64 + du, v as i64 + dv);
                        uu >= 0 && vv >= 0 && (uu as usize) < w && (vv as usize) < h && {
                            let q = depth[vv as usize * w + uu as usize];
                            q <= 0.0 || (q - z).abs() > 20.0
                        }
                    });
                let drop = rng.unit() < if step { 0.3 } else { 0.01 };
                let zm = z / 1000.0;
                let sigma = 1.2 + 1.9 * (zm - 0.4).powi(2);
                let noisy_z = (z + sigma * gauss(&mut rng)).round();
                if !drop && noisy_z >= 1.0 {
                    noisy[v * w + u] = noisy_z.min(65535.0) as u16;
                }
            }
        }
        // detections from the visible pixels of each object
        let (shift, scale, lo_s, hi_s, extra) = match preset {
            Preset::Occluded => (0.05, 0.10, 0.55, 0.95, 1),
            Preset::Dark => (0.15, 0.25, 0.05, 0.45, 3),
        };
        let infos: Vec<GtInfoEntry> = (0..models.len())
            .map(|k| visibility(&items[k], k, &owner, &noisy, cam))
            .collect();
        for (m, info) in models.iter().zip(&infos) {
            let [u0, v0, bw, bh] = info.bbox_visib;
            if bw <= 0 {
                continue; // fully hidden: stage 1 would not see it either
            }
            let (bw, bh) = (bw as f64, bh as f64);
            let s = 1.0 + rng.range(-scale, scale);
            let (nw, nh) = (bw * s, bh * s);
            let cx = u0 as f64 + bw / 2.0 + rng.range(-shift, shift) * bw;
            let cy = v0 as f64 + bh / 2.0 + rng.range(-shift, shift) * bh;
            out.detections.push(DetectionEntry {
                scene_id,
                image_id,
                category_id: m.obj_id,
                bbox: [cx - nw / 2.0, cy - nh / 2.0, nw, nh],
                score: rng.range(lo_s, hi_s),
            });
        }
        for _ in 0..extra {
            // a false positive: a box somewhere on the table, labelled as one of the models
            let m = models[(rng.next_u64() % models.len() as u64) as usize];
            let p = to_cam(Vector3::new(
                rng.range(-0.3, 0.3),
                rng.range(0.15, 0.35),
                0.03,
            ));
            if let Some((u, v)) = cam.project([p.x, p.y, p.z]) {
                let side = 60.0;
                if u > side
                    && v > side
                    && u < cam.width as f64 - side
                    && v < cam.height as f64 - side
                {
                    out.detections.push(DetectionEntry {
                        scene_id,
                        image_id,
                        category_id: m.obj_id,
                        bbox: [u - side / 2.0, v - side / 2.0, side, side],
                        score: rng.range(lo_s, hi_s),
                    });
                }
            }
        }
        out.cameras.insert(
            image_id,
            CameraEntry {
                cam_k: [cam.fx, 0.0, cam.cx, 0.0, cam.fy, cam.cy, 0.0, 0.0, 1.0],
                depth_scale: 1.0,
            },
        );
        out.gt.insert(image_id, gts);
        out.gt_info.insert(image_id, infos);
        out.depths.insert(image_id, (cam.width, cam.height, noisy));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ycb::find;

    fn check_records(s: &GeneratedScene) {
        for (im, gts) in &s.gt {
            let infos = &s.gt_info[im];
            assert_eq!(infos.len(), gts.len(), "image {im}");
            for i in infos {
                assert!(i.px_count_valid <= i.px_count_visib && i.px_count_visib <= i.px_count_all);
                assert_eq!(
                    i.visib_fract,
                    i.px_count_visib as f64 / i.px_count_all as f64
                );
                // the visible box lies inside the whole projection's box
                let [x, y, w, h] = i.bbox_visib;
                let [xo, yo, wo, ho] = i.bbox_obj;
                assert!(
                    x >= xo && y >= yo && x + w <= xo + wo && y + h <= yo + ho,
                    "{i:?}"
                );
            }
        }
    }

    #[test]
    fn a_lone_object_is_all_visible() {
        let cam = Camera::default();
        let models = [find("mustard_bottle").unwrap()];
        let s = generate(&models, 1, Preset::Dark, 2, 5, 1, &cam);
        check_records(&s);
        for infos in s.gt_info.values() {
            // only the table is in the scene besides it, and the table is behind it (ties where
            // the bottle touches the table may go either way)
            let i = &infos[0];
            assert!(i.px_count_all > 1000, "{i:?}");
            assert!(i.visib_fract > 0.98, "{i:?}");
            // 1% of pixels (30% beside depth steps) are dropped by the noise model
            assert!(i.px_count_valid < i.px_count_visib, "{i:?}");
            assert!(
                i.px_count_valid as f64 > 0.8 * i.px_count_visib as f64,
                "{i:?}"
            );
        }
    }

    #[test]
    fn the_occluded_preset_hides_parts_of_objects() {
        let cam = Camera::default();
        let models: Vec<&YcbModel> = crate::ycb::MODELS.iter().take(5).collect();
        let s = generate(&models, 5, Preset::Occluded, 2, 2024, 1, &cam);
        check_records(&s);
        let fracts: Vec<f64> = s
            .gt_info
            .values()
            .flatten()
            .map(|i| i.visib_fract)
            .collect();
        assert_eq!(fracts.len(), 10);
        assert!(fracts.iter().any(|&f| f < 0.8), "{fracts:?}");
        assert!(fracts.iter().any(|&f| f > 0.95), "{fracts:?}");
    }
}
