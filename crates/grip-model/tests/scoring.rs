//! The fast scorer equals its per-pixel definition, and scores rank poses sensibly.

use grip_model::compare::frame_for_pose;
use grip_model::likelihood::{score, score_reference, weight_q16};
use grip_model::synthetic::{observe, poses_around};
use grip_model::ycb::find;
use grip_model::{
    Alphas, Camera, FixedRenderer, Frame, Likelihood, MeshCapacity, Pose, RasterConfig, ScoreParams,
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
            likelihood: [Likelihood::Paper, Likelihood::Occlusion][k % 2],
        };
        let f = r.render(&pose.quantize(), &frame);
        assert_eq!(
            score(f, &frame, &obs, &p),
            score_reference(f, &frame, &obs, &p)
        );
    }
}

/// A mustard bottle 0.7 m away on a 1 m background: its pose, the observation, a 200 x 200
/// frame around it and a renderer of the bottle.
fn mustard_bottle_seen() -> (Pose, grip_model::Observation, Frame, FixedRenderer) {
    let cam = Camera::default();
    let m = find("mustard_bottle").unwrap().mesh();
    let truth = Pose {
        t: [0.0, 0.0, 0.7],
        rpy: [-1.6, 0.2, 0.5],
    };
    let obs = observe(&m, &cam, &truth, 1000);
    let frame = frame_for_pose(&cam, truth.t, 200).unwrap();
    let r = FixedRenderer::new(
        m.quantize(&MeshCapacity::default()).unwrap(),
        cam.quantize(),
        RasterConfig::default(),
        200,
    );
    (truth, obs, frame, r)
}

#[test]
fn truth_scores_higher_than_displaced_poses() {
    let (truth, obs, frame, mut r) = mustard_bottle_seen();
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

/// An occluder bar `front` mm in front of the rendered surface over the frame's rows `rows` (and
/// a nearer depth on the uncovered pixels there); one row at exactly three epsilons (left out)
/// and one at three epsilons less 1 mm (counted) when `edges_of_rule` is set. Returns the covered
/// and the covered contour pixels the rule must leave out.
fn occlude(
    f: &grip_model::DepthFrame,
    frame: &Frame,
    obs: &mut grip_model::Observation,
    rows: std::ops::Range<u32>,
    edges_of_rule: bool,
) -> (u32, u32) {
    let p = ScoreParams::default();
    let three_eps = 3 * p.epsilon_mm;
    let contour = grip_model::edges::contour_map(&f.depth, f.size, p.depth_step_mm);
    let (mut hidden, mut hidden_contour) = (0u32, 0u32);
    for j in rows.clone() {
        for i in 0..f.size {
            let z = f.depth[(j * f.size + i) as usize];
            let o = ((frame.v0 + j) * obs.width + frame.u0 + i) as usize;
            if z == 0 {
                obs.depth[o] = 600;
                continue;
            }
            let front = match j {
                _ if !edges_of_rule => 100,
                j if j == rows.start => three_eps,
                j if j == rows.start + 1 => three_eps - 1,
                _ => 100,
            };
            obs.depth[o] = z - front;
            if front >= three_eps {
                hidden += 1;
                hidden_contour += u32::from(contour[(j * f.size + i) as usize]);
            }
        }
    }
    (hidden, hidden_contour)
}

#[test]
fn the_occlusion_rule_leaves_out_what_lies_in_front_and_nothing_else() {
    let (truth, clean, frame, mut r) = mustard_bottle_seen();
    let f = r.render(&truth.quantize(), &frame).clone();
    let paper = ScoreParams::default();
    let occl = ScoreParams {
        likelihood: Likelihood::Occlusion,
        ..paper
    };
    // the lower half behind a bar: left out, far above the floor of a quarter
    let mut obs = clean.clone();
    let (hidden, hidden_contour) = occlude(&f, &frame, &mut obs, 100..200, true);
    let cp = score(&f, &frame, &obs, &paper);
    let co = score(&f, &frame, &obs, &occl);
    assert_eq!(cp, score_reference(&f, &frame, &obs, &paper));
    assert_eq!(co, score_reference(&f, &frame, &obs, &occl));
    assert!(
        hidden > 1000 && 2 * hidden < cp.rendered,
        "{hidden} of {cp:?}"
    );
    assert_eq!(co.rendered, cp.rendered - hidden);
    assert_eq!(co.edges, cp.edges - hidden_contour);
    assert_eq!((co.inliers, co.edge_inliers), (cp.inliers, cp.edge_inliers));
    // the correct pose behind the bar: penalised by the paper's rule, not by the other
    let (rp, _) = cp.ratios_f64();
    let (ro, _) = co.ratios_f64();
    assert!(rp < 0.75 && ro > 0.95, "paper {rp}, occlusion {ro}");
    // all of it behind the bar: the denominators stop at a quarter of the pixels
    let mut obs = clean.clone();
    let (hidden, hidden_contour) = occlude(&f, &frame, &mut obs, 0..200, false);
    let cp = score(&f, &frame, &obs, &paper);
    let co = score(&f, &frame, &obs, &occl);
    assert_eq!(co, score_reference(&f, &frame, &obs, &occl));
    assert_eq!((hidden, hidden_contour), (cp.rendered, cp.edges));
    assert_eq!((co.rendered, co.edges), (cp.rendered / 4, cp.edges / 4));
    assert_eq!((co.inliers, co.edge_inliers), (0, 0));
}
