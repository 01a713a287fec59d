//! The sampler: resampling statistics, the two-level search, diffusion rules, reproducibility and
//! an end-to-end estimate on a generated scene.

use grip_model::camera::Camera;
use grip_model::metrics::{MetricPoints, Rigid};
use grip_model::rng::Xorshift32;
use grip_model::sampling::{
    diffuse_q, draw_weight, draw_weight_f64, sigmas_at, so3_spread, start, Detection, FixedEngine,
    FloatEngine, Resampler, SamplerConfig, StallRule, StallWatch, DEFAULT_WINDOW_MARGIN,
};
use grip_model::scenegen::{generate, Preset};
use grip_model::synthetic::observe;
use grip_model::ycb::find;
use grip_model::{MeshCapacity, Observation, Pose, PoseQ};

/// Chi-square statistic of observed counts against expected probabilities.
fn chi2(counts: &[u64], p: &[f64]) -> f64 {
    let n: u64 = counts.iter().sum();
    counts
        .iter()
        .zip(p)
        .filter(|(_, &p)| p > 0.0)
        .map(|(&c, &p)| {
            let e = p * n as f64;
            (c as f64 - e).powi(2) / e
        })
        .sum()
}

fn draw_counts(weights: &[u32], draws: usize, seed: u32) -> Vec<u64> {
    let rs = Resampler::new(weights, 8);
    let mut rng = Xorshift32(seed);
    let mut counts = vec![0u64; weights.len()];
    for _ in 0..draws {
        let (parent, _) = rs.search(rng.below(rs.total()));
        counts[parent as usize] += 1;
    }
    counts
}

#[test]
fn resampled_counts_follow_the_weights() {
    let mut g = Xorshift32(99);
    let weights: Vec<u32> = (0..64).map(|_| g.below(65537)).collect();
    let total: f64 = weights.iter().map(|&w| f64::from(w)).sum();
    let p: Vec<f64> = weights.iter().map(|&w| f64::from(w) / total).collect();
    let counts = draw_counts(&weights, 200_000, 12345);
    // 63 degrees of freedom: the 0.999 quantile is 103.4
    let c = chi2(&counts, &p);
    assert!(c < 103.4, "chi-square {c}");
}

#[test]
fn all_zero_weights_resample_uniformly_and_a_dominant_weight_takes_all() {
    let counts = draw_counts(&[0; 32], 64_000, 7);
    assert!(
        counts.iter().all(|&c| c > 0),
        "a sample was never drawn: {counts:?}"
    );
    let c = chi2(&counts, &[1.0 / 32.0; 32]);
    assert!(c < 61.1, "chi-square {c} (31 dof, 0.999 quantile 61.1)"); // uniform
    let mut w = vec![0u32; 50];
    w[17] = 40_000;
    let counts = draw_counts(&w, 5_000, 3);
    assert_eq!(counts[17], 5_000);
    let eq = draw_counts(&[1000; 10], 50_000, 5);
    assert!(chi2(&eq, &[0.1; 10]) < 27.9); // 9 dof, 0.999 quantile
}

#[test]
fn sharpened_draws_follow_their_definition_and_their_float_twin() {
    // the best draws 1.0; 1/beta lighter halves it; half-way between two powers of two is linear
    assert_eq!(draw_weight(40_000, 40_000, 16), 65_536);
    assert_eq!(draw_weight(40_000 - 4_096, 40_000, 16), 32_768);
    assert_eq!(draw_weight(40_000 - 2_048, 40_000, 16), 49_152);
    assert_eq!(draw_weight(40_000 - 3 * 4_096, 40_000, 16), 8_192);
    // 17 halvings and more draw nothing; a weight above the best counts as the best
    assert_eq!(draw_weight(0, 65_536, 17), 0);
    assert_eq!(draw_weight(0, 65_536, 16), 1);
    assert_eq!(draw_weight(50_000, 40_000, 16), 65_536);
    // sharpness 0 is the paper's draw: the weight itself
    assert_eq!(draw_weight(1_234, 65_536, 0), 1_234);
    assert_eq!(draw_weight_f64(0.25, 1.0, 0), 0.25);
    // the linear interpolation is at most 6.1% above 2^-x (mid-octave); with the Q.8 halvings'
    // floor and the shift's truncation, draws of at least 2^-8 stay within 7%
    let mut g = Xorshift32(8);
    for _ in 0..10_000 {
        let best = g.below(65_537);
        let w = g.below(best + 1);
        let beta = 1 + g.below(255);
        let d = f64::from(draw_weight(w, best, beta)) / 65536.0;
        let f = draw_weight_f64(f64::from(w) / 65536.0, f64::from(best) / 65536.0, beta);
        if f >= 1.0 / 256.0 {
            assert!((d / f - 1.0).abs() < 0.07, "{w} {best} {beta}: {d} vs {f}");
        }
    }
}

#[test]
fn sharpened_resampling_counts_follow_the_draws() {
    let mut g = Xorshift32(31);
    let weights: Vec<u32> = (0..64).map(|_| 30_000 + g.below(20_000)).collect();
    let best = *weights.iter().max().unwrap();
    let draws: Vec<u32> = weights.iter().map(|&w| draw_weight(w, best, 16)).collect();
    let total: f64 = draws.iter().map(|&d| f64::from(d)).sum();
    let p: Vec<f64> = draws.iter().map(|&d| f64::from(d) / total).collect();
    let rs = Resampler::for_iteration(&weights, 16, 8);
    assert_eq!(rs.total() as f64, total);
    let mut rng = Xorshift32(777);
    let mut counts = vec![0u64; weights.len()];
    for _ in 0..200_000 {
        counts[rs.search(rng.below(rs.total())).0 as usize] += 1;
    }
    let c = chi2(&counts, &p);
    assert!(c < 103.4, "chi-square {c} (63 dof, 0.999 quantile 103.4)");
    // the sharpened draw favours the best far more than the plain one
    let top = weights.iter().position(|&w| w == best).unwrap();
    let plain = draw_counts(&weights, 200_000, 777);
    assert!(
        counts[top] > 2 * plain[top],
        "{} vs {}",
        counts[top],
        plain[top]
    );
}

#[test]
fn two_level_search_equals_a_plain_cdf_search() {
    let mut g = Xorshift32(4242);
    for m in [1usize, 2, 7, 31, 32, 33, 100, 620] {
        for step in [1usize, 4, 32, 64] {
            let weights: Vec<u32> = (0..m)
                .map(|k| if k % 5 == 0 { 0 } else { g.below(65537) })
                .collect();
            let rs = Resampler::new(&weights, step);
            let total = rs.total();
            for _ in 0..300 {
                let r = g.below(total);
                let plain = rs.cdf.iter().position(|&c| c > r).unwrap();
                let (parent, reads) = rs.search(r);
                assert_eq!(parent, rs.order[plain]);
                assert!(reads as usize <= rs.table.len() + step + 1);
                // never a zero-weight parent while some weight is non-zero
                assert!(weights.iter().all(|&w| w == 0) || weights[parent as usize] > 0);
            }
            // sorted order: non-increasing weights, ties by index
            for w in rs.order.windows(2) {
                let (a, b) = (weights[w[0] as usize], weights[w[1] as usize]);
                assert!(a > b || (a == b && w[0] < w[1]));
            }
        }
    }
}

#[test]
fn diffusion_wraps_angles_and_saturates_translations() {
    let p = PoseQ {
        t: [i32::MAX - 10, 0, -(i32::MAX - 10)],
        rpy: [65530, 3, 0],
    };
    let limit = (60.0 * 1000.0 * 256.0) as i32;
    let q = diffuse_q(
        &p,
        &[65536 * 3, 0, -65536 * 3, 65536, -65536, 0],
        &[1 << 20, 0, 1 << 20, 10, 10, 0],
    );
    assert_eq!(q.t[0], limit);
    assert_eq!(q.t[2], -limit);
    assert_eq!(q.rpy[0], 4); // 65530 + 10 wraps
    assert_eq!(q.rpy[1], 65529); // 3 - 10 wraps
    let cfg = SamplerConfig::default();
    let s = sigmas_at(&cfg, 200);
    assert_eq!(s, cfg.sigma_min, "annealing stops at the floor");
    assert!(sigmas_at(&cfg, 1)[0] < cfg.sigma0[0]);
}

fn soup_scene() -> (Camera, Observation, Rigid, Detection) {
    let cam = Camera::default();
    let m = find("tomato_soup_can").unwrap();
    let s = generate(&[m], 1, Preset::Occluded, 1, 5, 1, &cam);
    let (_, _, depth) = s.depths[&1].clone();
    let g = &s.gt[&1][0];
    let d = s
        .detections
        .iter()
        .find(|d| d.category_id == m.obj_id)
        .unwrap();
    (
        cam,
        Observation::from_depth(&cam, depth),
        Rigid::from_bop(&g.cam_r_m2c, &g.cam_t_m2c),
        Detection {
            bbox: d.bbox,
            score: d.score,
        },
    )
}

#[test]
fn the_inlier_window_is_the_box_and_its_margin_and_hides_the_rest() {
    let (cam, obs, _, det) = soup_scene();
    let mesh = find("tomato_soup_can").unwrap().mesh();
    let cfg = SamplerConfig::default();
    let st = start(&det, &obs, &cam, &mesh, &cfg).unwrap();
    let (u0, v0, u1, v1) = det.clipped(&cam).unwrap();
    let m = DEFAULT_WINDOW_MARGIN;
    let want = (
        u0.saturating_sub(m),
        v0.saturating_sub(m),
        (u1 + m).min(cam.width),
        (v1 + m).min(cam.height),
    );
    assert_eq!(st.window, want);
    let view = st.view(&obs);
    let mut kept = 0;
    for v in 0..cam.height {
        for u in 0..cam.width {
            let o = (v * cam.width + u) as usize;
            if (want.0..want.2).contains(&u) && (want.1..want.3).contains(&v) {
                assert_eq!((view.depth[o], view.edges[o]), (obs.depth[o], obs.edges[o]));
                kept += u32::from(obs.depth[o] != 0);
            } else {
                assert_eq!((view.depth[o], view.edges[o]), (0, false), "pixel {u}, {v}");
            }
        }
    }
    assert!(kept > 0);
    // a box at the image's corner is clipped; without a margin the view is the whole image
    let corner = Detection {
        bbox: [-5.0, 2.0, 40.0, 30.0],
        score: 0.5,
    };
    let st = start(&corner, &obs, &cam, &mesh, &cfg).unwrap();
    assert_eq!(st.window, (0, 0, 40 - 5 + m, 32 + m));
    let whole = SamplerConfig {
        window_margin: None,
        ..cfg
    };
    let st = start(&det, &obs, &cam, &mesh, &whole).unwrap();
    assert_eq!(st.window, (0, 0, cam.width, cam.height));
    assert_eq!(st.view(&obs), obs);
}

/// A 640 x 480 observation at 900 mm with a 20 x 10 box at (100, 80) whose 200 pixels hold the
/// depths 400..=599 mm once each, scattered.
fn box_of_known_depths() -> (Camera, Observation, Detection) {
    let cam = Camera::default();
    let mut depth = vec![900u16; (cam.width * cam.height) as usize];
    for v in 80..90u32 {
        for u in 100..120u32 {
            let j = (v - 80) * 20 + (u - 100);
            depth[(v * cam.width + u) as usize] = 400 + (j * 37 % 200) as u16;
        }
    }
    let det = Detection {
        bbox: [100.0, 80.0, 20.0, 10.0],
        score: 0.9,
    };
    (cam, Observation::from_depth(&cam, depth), det)
}

#[test]
fn samples_start_at_each_depth_percentile_in_turn() {
    let (cam, obs, det) = box_of_known_depths();
    let mesh = find("tomato_soup_can").unwrap().mesh();
    let (lo, hi) = mesh.bounds();
    let half = (0..3)
        .map(|k| (hi[k] - lo[k]) / 2.0)
        .fold(f64::MAX, f64::min);
    let (uc, vc) = (109.5, 84.5);
    for percentiles in [vec![25], vec![25, 50], vec![0, 10, 50, 100]] {
        let cfg = SamplerConfig {
            start_percentiles: percentiles.clone(),
            samples: 101,
            ..SamplerConfig::default()
        };
        let st = start(&det, &obs, &cam, &mesh, &cfg).unwrap();
        // sorted box depths are 400..=599, so the p-th percentile (index 200 p / 100, at most 199)
        // is 400 + min(2p, 199)
        let want: Vec<f64> = percentiles
            .iter()
            .map(|&p| f64::from(400 + (2 * p).min(199)) / 1000.0 + half)
            .collect();
        assert_eq!(st.centres.len(), percentiles.len());
        let spread = so3_spread(101);
        for (i, p) in st.poses.iter().enumerate() {
            let z = want[i % want.len()];
            assert_eq!(p.t, st.centres[i % want.len()], "sample {i}");
            assert!(
                (p.t[2] - z).abs() < 1e-12,
                "sample {i}: z {} want {z}",
                p.t[2]
            );
            // on the ray through the box centre
            assert!((p.t[0] / p.t[2] - (uc - cam.cx) / cam.fx).abs() < 1e-12);
            assert!((p.t[1] / p.t[2] - (vc - cam.cy) / cam.fy).abs() < 1e-12);
            assert_eq!(p.rpy, spread[i], "sample {i}: orientation");
        }
    }
    // bad lists name the option
    for bad in [vec![], vec![25, 101], vec![10; 9]] {
        let cfg = SamplerConfig {
            start_percentiles: bad.clone(),
            ..SamplerConfig::default()
        };
        let e = cfg
            .validate()
            .expect_err("a bad start-depth list is refused");
        assert!(e.to_string().contains("--start-depths"), "{bad:?}: {e}");
    }
}

#[test]
fn auto_likelihood_takes_the_occlusion_rule_when_enough_lies_in_front() {
    use grip_model::shapes::cuboid;
    use grip_model::Likelihood;
    // box depths 400..=599 mm, median 500: with a mesh of largest side e mm the pixels with
    // 2 z + e < 1000 are near, (1000 - e) / 2 - 400 of the 200 rounded up
    let (cam, obs, det) = box_of_known_depths();
    let auto = SamplerConfig {
        auto_likelihood: true,
        ..SamplerConfig::default()
    };
    for (side_mm, near, rule) in [
        (100.0, 50, Likelihood::Occlusion),
        // 30 of 200 is the threshold's 15% exactly: still the occlusion rule
        (140.0, 30, Likelihood::Occlusion),
        (142.0, 29, Likelihood::Paper),
        (200.0, 0, Likelihood::Paper),
    ] {
        // a flat cuboid: its largest side is what counts
        let mesh = cuboid([side_mm / 1000.0, 0.02, 0.01], 0.01);
        let st = start(&det, &obs, &cam, &mesh, &auto).unwrap();
        assert_eq!(
            (st.box_pixels, st.near_pixels),
            (200, near),
            "side {side_mm} mm"
        );
        assert_eq!(st.likelihood, rule, "side {side_mm} mm");
        assert_eq!(st.config(&auto).score.likelihood, rule);
        // without auto, the configured rule whatever lies in front
        for fixed in [Likelihood::Paper, Likelihood::Occlusion] {
            let mut cfg = SamplerConfig::default();
            cfg.score.likelihood = fixed;
            let st = start(&det, &obs, &cam, &mesh, &cfg).unwrap();
            assert_eq!((st.near_pixels, st.likelihood), (near, fixed));
            assert_eq!(st.config(&cfg), cfg);
        }
    }
}

#[test]
fn end_to_end_estimate_lands_within_2_cm_and_reproduces() {
    let (cam, obs, gt, det) = soup_scene();
    let mesh = find("tomato_soup_can").unwrap().mesh();
    let cfg = SamplerConfig::default();
    let st = start(&det, &obs, &cam, &mesh, &cfg).unwrap();
    let init: Vec<PoseQ> = st.poses.iter().map(Pose::quantize).collect();
    let view = st.view(&obs);
    let e = FixedEngine::new(
        mesh.quantize(&MeshCapacity::default()).unwrap(),
        cam.quantize(),
        &view,
        st.frame,
        &det,
        &cfg,
    );
    let a = e.run(&init, 77, true);
    let p = a.best.to_pose();
    let est = Rigid {
        r: p.rotation(),
        t: p.translation(),
    };
    let err = MetricPoints::new(&mesh.vertices).add_s(&est, &gt);
    assert!(err < 0.02, "ADD-S {err} m");
    // the same seed reproduces every sample and weight of every iteration; another seed differs
    let b = e.run(&init, 77, true);
    assert_eq!(a, b);
    let c = e.run(&init, 78, false);
    assert_ne!(
        a.trace.last().map(|t| &t.poses),
        c.trace.last().map(|t| &t.poses)
    );
    assert_eq!(a.trace.len() as u32, a.iterations);
    assert!(c.iterations >= 1);
    // weights of the trace are the weights of their poses
    let w = e.weigh(&a.trace[1].poses);
    assert_eq!(w, a.trace[1].weights);
}

#[test]
fn the_stall_rule_stops_at_the_patience_th_stale_iteration_in_a_row() {
    // gain 50, patience 3, worked by hand: 100 sets the reference (> 0 + 50); 150 is stale
    // (not > 150); 160 sets it; 170 is stale (not > 210); 300 sets it; then three stale 300s
    let rule = StallRule {
        patience: 3,
        min_gain_q16: 50,
    };
    let mut w = StallWatch::<u32>::default();
    let stops: Vec<bool> = [100, 150, 160, 170, 300, 300, 300, 300]
        .iter()
        .map(|&b| w.stalls(b, &rule))
        .collect();
    assert_eq!(
        stops,
        [false, false, false, false, false, false, false, true]
    );
    assert_eq!((w.reference, w.stale), (300, 3));
    // the float twin on the same weights in Q1.16
    let mut f = StallWatch::<f64>::default();
    let fstops: Vec<bool> = [100, 150, 160, 170, 300, 300, 300, 300]
        .iter()
        .map(|&b| f.stalls(f64::from(b) / 65536.0, &rule))
        .collect();
    assert_eq!(fstops, stops);
    // patience 0 never stops, and the count stops at 255 (the circuit's 8-bit counter)
    let mut off = StallWatch::<u32>::default();
    assert!((0..300).all(|_| !off.stalls(0, &StallRule::OFF)));
    assert_eq!(off.stale, 255);
    // a gain of 0: any rise is progress
    let mut g0 = StallWatch::<u32>::default();
    let rule0 = StallRule {
        patience: 1,
        min_gain_q16: 0,
    };
    assert!(!g0.stalls(1, &rule0));
    assert!(g0.stalls(1, &rule0));
}

/// A foam brick's detection with its observation, and a blank observation (no depth at all).
fn blank_scene() -> (Camera, Observation, Observation, Detection) {
    let cam = Camera::default();
    let mesh = find("foam_brick").unwrap().mesh();
    let obs = observe(
        &mesh,
        &cam,
        &Pose {
            t: [0.0, 0.0, 0.7],
            rpy: [0.3, 0.2, 0.1],
        },
        0,
    );
    let blank = Observation {
        depth: vec![0; obs.depth.len()],
        edges: vec![false; obs.edges.len()],
        ..obs.clone()
    };
    let det = Detection {
        bbox: [280.0, 200.0, 80.0, 80.0],
        score: 0.0,
    };
    (cam, obs, blank, det)
}

#[test]
fn a_run_whose_best_weight_stalls_stops_with_the_iterations_it_made() {
    // against the blank observation every weight is 0: every iteration is stale
    let (cam, obs, blank, det) = blank_scene();
    let mesh = find("foam_brick").unwrap().mesh();
    let full = SamplerConfig {
        samples: 32,
        max_iterations: 5,
        ..Default::default()
    };
    let cfg = SamplerConfig {
        stall: StallRule {
            patience: 2,
            min_gain_q16: 0,
        },
        ..full.clone()
    };
    let st = start(&det, &obs, &cam, &mesh, &cfg).unwrap();
    let init: Vec<PoseQ> = st.poses.iter().map(Pose::quantize).collect();
    let mq = mesh.quantize(&MeshCapacity::default()).unwrap();
    let run = |c: &SamplerConfig| {
        FixedEngine::new(mq.clone(), cam.quantize(), &blank, st.frame, &det, c).run(&init, 3, true)
    };
    let (a, b) = (run(&cfg), run(&full));
    assert_eq!((a.iterations, a.stalled, a.converged), (2, true, false));
    assert_eq!((b.iterations, b.stalled), (5, false));
    // the stalled run is the full run cut short
    assert_eq!(a.trace[..], b.trace[..2]);
    assert_eq!(a.best, b.best);
    // the float twin stops at the same iteration
    let f = FloatEngine::new(&mesh, cam, &blank, st.frame, &det, &cfg).run(&st.poses, 3);
    assert_eq!((f.iterations, f.stalled), (2, true));
    // a patience above the counter's range is refused
    let bad = SamplerConfig {
        stall: StallRule {
            patience: 256,
            min_gain_q16: 0,
        },
        ..full
    };
    assert!(bad
        .validate()
        .unwrap_err()
        .to_string()
        .contains("--patience 256"));
}

#[test]
fn all_zero_weights_still_make_progress() {
    // an observation with no depth at all: every weight is alpha_box * c only... with c = 0, zero
    let (cam, obs, blank, det) = blank_scene();
    let mesh = find("foam_brick").unwrap().mesh();
    let cfg = SamplerConfig {
        samples: 64,
        max_iterations: 4,
        ..Default::default()
    };
    // the start needs depth: take it from the real observation, then score against the blank one
    let st = start(&det, &obs, &cam, &mesh, &cfg).unwrap();
    let init: Vec<PoseQ> = st.poses.iter().map(Pose::quantize).collect();
    let e = FixedEngine::new(
        mesh.quantize(&MeshCapacity::default()).unwrap(),
        cam.quantize(),
        &blank,
        st.frame,
        &det,
        &cfg,
    );
    let r = e.run(&init, 1, true);
    assert_eq!(r.iterations, 4);
    assert!(r.trace.iter().all(|t| t.weights.iter().all(|&w| w == 0)));
    // the samples moved (uniform resampling plus diffusion)
    assert_ne!(r.trace[0].poses, r.trace[3].poses);
}
