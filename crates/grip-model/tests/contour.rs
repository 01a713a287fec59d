//! The contour of a convex mesh is exactly its mask boundary; interior triangle edges are never
//! marked; self-occlusion steps are.

use grip_model::compare::frame_for_pose;
use grip_model::edges::{contour_map, mask_boundary, DEFAULT_DEPTH_STEP_MM};
use grip_model::raster::render_fixed;
use grip_model::shapes::{cuboid, cylinder, ellipsoid};
use grip_model::stimulus::{random_view_pose, SplitMix64};
use grip_model::{Camera, MeshCapacity, Pose, RasterConfig};

#[test]
fn convex_contour_is_the_mask_boundary() {
    let cam = Camera::default();
    // Smooth convex shapes at the default depth step T. Near a limb the step between neighbouring
    // pixels on the surface is at most about sqrt(2 R Z / f) for a curvature radius R: the claim
    // holds while 2 R Z / f < T^2. Here R <= 0.06^2 / 0.035 = 103 mm and Z <= 1 m, so
    // 2 R Z / f <= 392 mm^2 < 30^2 (the ellipsoid of radius 70 mm: 267 mm^2).
    let meshes = [
        ellipsoid([0.05, 0.035, 0.06], 48, 24),
        ellipsoid([0.07, 0.07, 0.07], 32, 16),
    ];
    let mut rng = SplitMix64::new(5);
    for mesh in &meshes {
        let mq = mesh.quantize(&MeshCapacity::default()).unwrap();
        for _ in 0..80 {
            let pose = random_view_pose(&mut rng, &cam, 0.5, 1.0, 20.0);
            let frame = frame_for_pose(&cam, pose.t, 200).unwrap();
            let f = render_fixed(
                &mq,
                &cam.quantize(),
                &frame,
                &pose.quantize(),
                RasterConfig::default(),
            );
            let contour = contour_map(&f.depth, 200, DEFAULT_DEPTH_STEP_MM);
            let boundary = mask_boundary(&f.depth, 200);
            let covered = f.covered_count();
            let n_b = boundary.iter().filter(|&&b| b).count();
            assert!(covered > 500 && n_b > 50, "degenerate render: {covered} px");
            let diff: Vec<String> = (0..contour.len())
                .filter(|&k| contour[k] != boundary[k])
                .map(|k| {
                    let (i, j) = (k % 200, k / 200);
                    format!(
                        "({i},{j}) d={} l={} r={} u={} dn={}",
                        f.depth[k],
                        f.depth[k - 1],
                        f.depth[k + 1],
                        f.depth[k - 200],
                        f.depth[k + 200]
                    )
                })
                .collect();
            assert!(
                diff.is_empty(),
                "contour differs from mask boundary at {pose:?}: {diff:?}"
            );
        }
    }
}

#[test]
fn box_faces_at_any_angle_keep_a_clean_contour_without_depth_steps() {
    // With the depth step disabled the contour is the mask boundary by definition; a box at random
    // poses also has no interior contour at the default step unless a face is nearly edge-on, in
    // which case the marked pixels must be the near side of a step larger than the threshold.
    let cam = Camera::default();
    let mq = cuboid([0.06, 0.09, 0.12], 0.01)
        .quantize(&MeshCapacity::default())
        .unwrap();
    let mut rng = SplitMix64::new(9);
    for _ in 0..80 {
        let pose = random_view_pose(&mut rng, &cam, 0.5, 1.0, 20.0);
        let frame = frame_for_pose(&cam, pose.t, 200).unwrap();
        let f = render_fixed(
            &mq,
            &cam.quantize(),
            &frame,
            &pose.quantize(),
            RasterConfig::default(),
        );
        let c = contour_map(&f.depth, 200, DEFAULT_DEPTH_STEP_MM);
        let b = mask_boundary(&f.depth, 200);
        for k in 0..c.len() {
            if c[k] && !b[k] {
                let (i, j) = (k % 200, k / 200);
                let d = f.depth[k];
                let step = [
                    (i.wrapping_sub(1), j),
                    (i + 1, j),
                    (i, j.wrapping_sub(1)),
                    (i, j + 1),
                ]
                .iter()
                .filter(|&&(x, y)| x < 200 && y < 200)
                .map(|&(x, y)| f.depth[y * 200 + x])
                .any(|q| q > d + DEFAULT_DEPTH_STEP_MM);
                assert!(
                    step,
                    "interior contour pixel ({i},{j}) without a depth step"
                );
            }
            assert!(!b[k] || c[k], "boundary pixel missing from the contour");
        }
    }
}

#[test]
fn self_occlusion_is_a_contour_and_interior_edges_are_not() {
    // a small cylinder in front of a large box face: the cylinder's outline on the box is contour
    let cam = Camera::default();
    let mut mesh = cuboid([0.15, 0.15, 0.02], 0.01); // 150 x 150 mm plate, many interior edges
    let mut front = cylinder(0.02, 0.0, 0.06, 32, 3);
    for v in &mut front.vertices {
        v[2] -= 0.07; // towards the camera (the pose below looks along +z at the plate's -z face)
    }
    mesh.append(&front);
    let mq = mesh.quantize(&MeshCapacity::default()).unwrap();
    // identity rotation: the camera looks along +z at the plate's -z face and the cylinder
    let pose = Pose {
        t: [0.0, 0.0, 0.6],
        rpy: [0.0, 0.0, 0.0],
    };
    let frame = frame_for_pose(&cam, pose.t, 200).unwrap();
    let f = render_fixed(
        &mq,
        &cam.quantize(),
        &frame,
        &pose.quantize(),
        RasterConfig::default(),
    );
    let c = contour_map(&f.depth, 200, DEFAULT_DEPTH_STEP_MM);
    let b = mask_boundary(&f.depth, 200);
    let inner: Vec<usize> = (0..c.len()).filter(|&k| c[k] && !b[k]).collect();
    // the cylinder's outline (about 2 pi 20 mm at 0.6 m / 525 px: ~110 px) is marked
    assert!(
        inner.len() > 80,
        "only {} self-occlusion contour pixels",
        inner.len()
    );
    // every one of them is on the cylinder (nearer than the plate at about 600 - 10 mm)
    for &k in &inner {
        assert!(
            f.depth[k] < 580,
            "contour pixel at {} mm is not on the occluder",
            f.depth[k]
        );
    }
}
