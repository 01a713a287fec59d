//! The fast scorer equals its per-pixel definition, and scores rank poses sensibly.

use grip_model::compare::frame_for_pose;
use grip_model::likelihood::{score, score_reference, weight_q16};
use grip_model::synthetic::{observe, poses_around};
use grip_model::ycb::find;
use grip_model::{
    Alphas, Camera, FixedRenderer, Frame, MeshCapacity, Pose, RasterConfig, ScoreParams,
};

#[test]
fn fast_scorer_equals_definition_including_frame_borders() {
    let cam = Camera::default();
    let m = find("cracker_box").unwrap().mesh();
    let truth = Pose {
        t: [0.05, 0.0, 0.55],
        rpy: [-2.0, 0.5, 0.9],
    };
    let obs = observe(&m, &cam, &truth, 950);
    let mut r = FixedRenderer::new(
        m.quantize(&MeshCapacity::default()).unwrap(),
        cam.quantize(),
        RasterConfig::default(),
        120,
    );
    // a small frame so the object crosses the frame border
    let frame = Frame::new(300, 180, 120, &cam).unwrap();
    for (k, pose) in poses_around(&truth, 60, 0.05, 0.4, 1).iter().enumerate() {
        let p = ScoreParams {
            epsilon_mm: 5 + (k as u16 % 20),
            depth_step_mm: 5 + (k as u16 * 7 % 40),
        };
        let f = r.render(&pose.quantize(), &frame);
        assert_eq!(
            score(f, &frame, &obs, &p),
            score_reference(f, &frame, &obs, &p)
        );
    }
}

#[test]
fn truth_scores_higher_than_displaced_poses() {
    let cam = Camera::default();
    let m = find("mustard_bottle").unwrap().mesh();
    let truth = Pose {
        t: [0.0, 0.0, 0.7],
        rpy: [-1.6, 0.2, 0.5],
    };
    let obs = observe(&m, &cam, &truth, 1000);
    let frame = frame_for_pose(&cam, truth.t, 200).unwrap();
    let mut r = FixedRenderer::new(
        m.quantize(&MeshCapacity::default()).unwrap(),
        cam.quantize(),
        RasterConfig::default(),
        200,
    );
    let p = ScoreParams::default();
    let a = Alphas::default();
    let c0 = score(r.render(&truth.quantize(), &frame), &frame, &obs, &p);
    assert!(c0.rendered > 1000);
    assert!(c0.inliers as f64 > 0.95 * c0.rendered as f64, "{c0:?}");
    assert!(c0.edge_inliers as f64 > 0.5 * c0.edges as f64, "{c0:?}");
    let w0 = weight_q16(&c0, 45000, &a);
    for dx in [0.01, -0.02, 0.03] {
        let mut q = truth;
        q.t[0] += dx;
        let c = score(r.render(&q.quantize(), &frame), &frame, &obs, &p);
        assert!(
            weight_q16(&c, 45000, &a) < w0,
            "shift {dx}: {c:?} vs {c0:?}"
        );
    }
}

#[test]
fn poses_that_see_nothing_render_empty_frames() {
    let cam = Camera::default();
    let m = find("mug").unwrap().mesh();
    let mq = m.quantize(&MeshCapacity::default()).unwrap();
    let mut r = FixedRenderer::new(mq, cam.quantize(), RasterConfig::default(), 200);
    let frame = Frame::new(220, 140, 200, &cam).unwrap();
    let obs = observe(
        &m,
        &cam,
        &Pose {
            t: [0.0, 0.0, 0.7],
            rpy: [0.0; 3],
        },
        900,
    );
    for pose in [
        Pose {
            t: [0.0, 0.0, -0.7],
            rpy: [0.0; 3],
        }, // behind the camera
        Pose {
            t: [0.0, 0.0, 0.01],
            rpy: [0.0; 3],
        }, // through the near plane
        Pose {
            t: [5.0, 0.0, 0.7],
            rpy: [0.0; 3],
        }, // far outside the frame
        Pose {
            t: [0.35, 0.0, 0.7],
            rpy: [0.0; 3],
        }, // in the image, outside the frame
    ] {
        let f = r.render(&pose.quantize(), &frame);
        assert_eq!(f.covered_count(), 0, "{pose:?}");
        assert_eq!(f.bounds, None);
        let c = score(f, &frame, &obs, &ScoreParams::default());
        assert_eq!(c, Default::default());
        assert_eq!(c.ratios_q16(), (0, 0));
    }
}

#[test]
fn capacity_exactly_full_is_accepted() {
    let m = find("foam_brick").unwrap().mesh();
    let cap = MeshCapacity {
        max_triangles: m.triangles.len(),
        max_vertices: m.vertices.len(),
    };
    assert!(m.quantize(&cap).is_ok());
    let over = MeshCapacity {
        max_triangles: m.triangles.len() - 1,
        ..cap
    };
    assert!(m.quantize(&over).is_err());
}
