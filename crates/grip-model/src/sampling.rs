//! The Monte-Carlo pose estimator (paper section 3 and 4.2), exactly as the accelerator runs it:
//! score every sample against the detection's view (its inlier window), weight (eq. 7), sort by
//! weight, build the CDF of the draw weights (sharpened against the best) and its coarse threshold
//! table, resample with the two-level search, diffuse every pose with Gaussian noise (eq. 8) into
//! the other half of a ping-pong buffer, stop when the mean weight reaches tau, when the best
//! weight stalls (an option, [`StallRule`]) or at the iteration limit. The fixed engine is the
//! bit-exact definition; the float engine its twin.

use crate::camera::{Camera, CameraQ, Frame};
use crate::fixed::{Length, MAX_PATIENCE, RATIO_ONE, SHARPNESS_BITS};
use crate::frame_scale::FrameScale;
use crate::likelihood::{
    score, weight_f64, weight_q16, Alphas, Likelihood, Observation, ScoreParams,
};
use crate::mesh::{Mesh, MeshQ};
use crate::pose::{Pose, PoseQ, MAX_TRANSLATION_M};
use crate::raster::{Cull, DepthFrame, FixedRenderer, RasterConfig};
use crate::rng::{HwRng, DOF};
use crate::InputError;
use rayon::prelude::*;

/// Sampler parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct SamplerConfig {
    /// M, samples per iteration.
    pub samples: usize,
    /// Iteration limit.
    pub max_iterations: u32,
    /// Convergence threshold on the mean weight, Q1.16.
    pub tau_q16: u32,
    /// Stop when the best weight stalls ([`StallRule`]; off by default, as in the paper).
    pub stall: StallRule,
    /// Initial diffusion sigma per DoF: x, y, z in 1/256 mm; roll, pitch, yaw in binary-angle
    /// units (65536 per turn).
    pub sigma0: [u32; DOF],
    /// Floor of the annealed sigmas.
    pub sigma_min: [u32; DOF],
    /// Annealing factor per iteration, Q.16: `sigma <- max((sigma * decay) >> 16, sigma_min)`.
    pub decay_q16: u32,
    /// Samples per step of the coarse threshold table.
    pub coarse_step: usize,
    /// Frame side.
    pub size: u32,
    pub score: ScoreParams,
    pub alphas: Alphas,
    pub cull: Cull,
    /// Resampling sharpness beta, 0..=255: a sample is drawn in proportion to
    /// `2^(-beta (w_best - w))` ([`draw_weight`]); 0 draws in proportion to the weight (the paper).
    pub sharpness: u32,
    /// Margin in pixels of the inlier window around the detection box: observed depth outside
    /// the box widened by this much is not compared (see [`Start::view`]); `None`: the whole frame
    /// (the paper).
    pub window_margin: Option<u32>,
    /// Start depths as percentiles (0..=100) of the observed depth inside the box: sample i
    /// starts at the `i mod K`-th of these K depths (see [`start`]).
    pub start_percentiles: Vec<u32>,
    /// Which detections are rendered and scored at half resolution
    /// ([`crate::frame_scale`]); the engines take the scaled inputs, this only says which.
    pub frame_scale: FrameScale,
    /// `true`: `score.likelihood` is chosen per detection ([`Start::likelihood`]): the occlusion
    /// rule where something lies well in front of the object in the box, else the paper's.
    pub auto_likelihood: bool,
}

/// Default resampling sharpness (`docs/sampler.md`, step 6).
pub const DEFAULT_SHARPNESS: u32 = 16;
/// Largest resampling sharpness (the register is [`SHARPNESS_BITS`] wide).
pub const MAX_SHARPNESS: u32 = (1 << SHARPNESS_BITS) - 1;
/// Default margin of the inlier window, pixels (`docs/sampler.md`, step 3).
pub const DEFAULT_WINDOW_MARGIN: u32 = 10;
/// Default start depths: the first quartile and the median of the box's observed depth
/// (`docs/sampler.md`, step 2).
pub const DEFAULT_START_PERCENTILES: [u32; 2] = [25, 50];
/// Most start depths per detection.
pub const MAX_START_DEPTHS: usize = 8;
/// `--likelihood auto`: a detection is scored by the occlusion rule when at least this share,
/// in percent, of the box's observed pixels lies in front of the box's median depth by more
/// than half the mesh's largest extent ([`Start::near_pixels`]).
pub const AUTO_NEAR_PERCENT: u32 = 15;

/// Largest M (the CDF of M Q1.16 weights must fit 32 bits).
pub const MAX_SAMPLES: usize = 16_384;

impl Default for SamplerConfig {
    fn default() -> Self {
        let mm = |x: f64| (x * 256.0).round() as u32;
        let rad = |x: f64| (x * 65536.0 / std::f64::consts::TAU).round() as u32;
        SamplerConfig {
            samples: 620,
            max_iterations: 30,
            tau_q16: 52_429, // round(0.8 * 2^16)
            stall: StallRule::OFF,
            sigma0: [
                mm(12.0),
                mm(12.0),
                mm(12.0),
                rad(0.25),
                rad(0.25),
                rad(0.25),
            ],
            sigma_min: [
                mm(1.0),
                mm(1.0),
                mm(1.0),
                rad(0.015),
                rad(0.015),
                rad(0.015),
            ],
            decay_q16: (0.88 * 65536.0) as u32,
            coarse_step: 32,
            size: 200,
            score: ScoreParams::default(),
            alphas: Alphas::default(),
            cull: Cull::Back,
            sharpness: DEFAULT_SHARPNESS,
            window_margin: Some(DEFAULT_WINDOW_MARGIN),
            start_percentiles: DEFAULT_START_PERCENTILES.to_vec(),
            frame_scale: FrameScale::Full,
            auto_likelihood: false,
        }
    }
}

impl SamplerConfig {
    pub fn validate(&self) -> Result<(), InputError> {
        if self.samples == 0 || self.samples > MAX_SAMPLES {
            return Err(InputError::new(format!(
                "--samples {}: expected 1..={MAX_SAMPLES}",
                self.samples
            )));
        }
        if self.max_iterations == 0 || self.max_iterations > 10_000 {
            return Err(InputError::new(format!(
                "--iterations {}: expected 1..=10000",
                self.max_iterations
            )));
        }
        if self.sharpness > MAX_SHARPNESS {
            return Err(InputError::new(format!(
                "--sharpness {}: expected 0..={MAX_SHARPNESS}",
                self.sharpness
            )));
        }
        let p = &self.start_percentiles;
        if p.is_empty() || p.len() > MAX_START_DEPTHS || p.iter().any(|&x| x > 100) {
            let list: Vec<String> = p.iter().map(u32::to_string).collect();
            return Err(InputError::new(format!(
                "--start-depths '{}': expected 1 to {MAX_START_DEPTHS} percentiles in 0..=100",
                list.join(",")
            )));
        }
        self.stall.validate()?;
        if self.coarse_step == 0 {
            return Err(InputError::new("coarse threshold step must be at least 1"));
        }
        Ok(())
    }
}

/// The stall rule, an option of the estimator and the accelerator (the paper runs to tau or the
/// iteration limit): a run also stops once its best weight has risen by at most `min_gain` in
/// each of `patience` iterations in a row. After each iteration's weighing the best-so-far weight
/// is compared with a reference (0 at the start): strictly more than `reference + min_gain`
/// makes it the new reference, otherwise the iteration is stale; the `patience`-th stale
/// iteration in a row stops the run (after the tau test, before the iteration limit). Patience 0
/// is off.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StallRule {
    /// Stale iterations in a row that stop a run, 0..=[`MAX_PATIENCE`]; 0: off.
    pub patience: u32,
    /// The rise of the best weight that counts as progress, Q1.16 (at most 1.0).
    pub min_gain_q16: u32,
}

impl StallRule {
    /// No stall rule (the paper).
    pub const OFF: StallRule = StallRule {
        patience: 0,
        min_gain_q16: 0,
    };

    /// A patience above the counter's [`MAX_PATIENCE`], or a gain above 1.0, is an error naming
    /// the option.
    pub fn validate(&self) -> Result<(), InputError> {
        if self.patience > MAX_PATIENCE {
            return Err(InputError::new(format!(
                "--patience {}: expected 0..={MAX_PATIENCE}",
                self.patience
            )));
        }
        if self.min_gain_q16 > RATIO_ONE {
            return Err(InputError::new(format!(
                "--min-gain {}: expected a weight in [0, 1]",
                f64::from(self.min_gain_q16) / f64::from(RATIO_ONE)
            )));
        }
        Ok(())
    }
}

/// A run's stall rule state: the reference weight and the stale iterations since it was set
/// (counted up to [`MAX_PATIENCE`], as the circuit's counter does).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StallWatch<W> {
    pub reference: W,
    pub stale: u32,
}

impl<W> StallWatch<W> {
    /// One iteration's step once its `progress` (a rise above the reference by more than the
    /// gain) is known: `best` becomes the reference, or the iteration counts as stale. Whether
    /// the run stops.
    fn step(&mut self, best: W, progress: bool, rule: &StallRule) -> bool {
        if progress {
            self.reference = best;
            self.stale = 0;
        } else {
            self.stale = (self.stale + 1).min(MAX_PATIENCE);
        }
        rule.patience != 0 && self.stale >= rule.patience
    }
}

impl StallWatch<u32> {
    /// After an iteration whose best-so-far weight (Q1.16) is `best`: whether the run stops.
    pub fn stalls(&mut self, best: u32, rule: &StallRule) -> bool {
        let progress = u64::from(best) > u64::from(self.reference) + u64::from(rule.min_gain_q16);
        self.step(best, progress, rule)
    }
}

impl StallWatch<f64> {
    /// The float twin's: the same rule on f64 weights.
    pub fn stalls(&mut self, best: f64, rule: &StallRule) -> bool {
        let progress = best > self.reference + f64::from(rule.min_gain_q16) / f64::from(RATIO_ONE);
        self.step(best, progress, rule)
    }
}

/// A stage-1 detection: COCO box `[x, y, w, h]` in pixels (x, y the top-left corner of the box's
/// first pixel, so the centre is at `x + w/2 - 0.5` in pixel-centre coordinates) and its score.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Detection {
    pub bbox: [f64; 4],
    pub score: f64,
}

impl Detection {
    pub fn centre(&self) -> (f64, f64) {
        (
            self.bbox[0] + self.bbox[2] / 2.0 - 0.5,
            self.bbox[1] + self.bbox[3] / 2.0 - 0.5,
        )
    }
    /// The score in Q1.16, clamped to [0, 1].
    pub fn score_q16(&self) -> u32 {
        (self.score.clamp(0.0, 1.0) * 65536.0).round() as u32
    }
    /// Box clipped to the image: (u_lo, v_lo, u_hi, v_hi), exclusive upper bounds.
    pub fn clipped(&self, cam: &Camera) -> Result<(u32, u32, u32, u32), String> {
        let [x, y, w, h] = self.bbox;
        if ![x, y, w, h, self.score].iter().all(|v| v.is_finite()) || w <= 0.0 || h <= 0.0 {
            return Err(format!(
                "box {:?} score {} is not a valid box",
                self.bbox, self.score
            ));
        }
        let lo_u = x.floor().max(0.0);
        let lo_v = y.floor().max(0.0);
        let hi_u = (x + w).ceil().min(f64::from(cam.width));
        let hi_v = (y + h).ceil().min(f64::from(cam.height));
        if lo_u >= hi_u || lo_v >= hi_v {
            return Err(format!(
                "box {:?} lies outside the {}x{} image",
                self.bbox, cam.width, cam.height
            ));
        }
        Ok((lo_u as u32, lo_v as u32, hi_u as u32, hi_v as u32))
    }
}

/// Where the sampler starts for one detection.
#[derive(Clone, Debug, PartialEq)]
pub struct Start {
    pub frame: Frame,
    /// The inlier window in image pixels, `(u_lo, v_lo, u_hi, v_hi)` with exclusive upper bounds:
    /// the detection box widened by the margin, clipped to the image (the whole image without a
    /// margin).
    pub window: (u32, u32, u32, u32),
    /// The start translations, one per start depth (`SamplerConfig::start_percentiles`): the
    /// box centre back-projected to that percentile of the observed depth in the box plus the
    /// mesh's smallest half-extent. Sample i starts at `centres[i % centres.len()]`.
    pub centres: Vec<[f64; 3]>,
    pub poses: Vec<Pose>,
    /// The box's observed pixels (non-zero depth inside the clipped box; the whole image's when
    /// the box has none), the population of the start depths' percentiles.
    pub box_pixels: u32,
    /// Those of them in front of the median by more than half the mesh's largest extent
    /// (`2 z + e < 2 z_median`, `e` the largest side of the mesh's bounding box in whole mm):
    /// nearer than any surface of an object centred at the median could be.
    pub near_pixels: u32,
    /// The rule this detection is scored by: `score.likelihood`, or under
    /// `auto_likelihood` the occlusion rule when `100 near_pixels >= AUTO_NEAR_PERCENT
    /// box_pixels`, else the paper's.
    pub likelihood: Likelihood,
}

/// M orientations spread over SO(3) by a super-Fibonacci spiral (Alexa, CVPR 2022), as roll,
/// pitch, yaw of `R = Rz Ry Rx`.
pub fn so3_spread(m: usize) -> Vec<[f64; 3]> {
    let phi = std::f64::consts::SQRT_2;
    let psi = 1.533_751_168_755_204_3;
    (0..m)
        .map(|i| {
            let s = i as f64 + 0.5;
            let r = (s / m as f64).sqrt();
            let big_r = (1.0 - s / m as f64).sqrt();
            let alpha = std::f64::consts::TAU * s / phi;
            let beta = std::f64::consts::TAU * s / psi;
            // quaternion (w, x, y, z)
            let q = [
                r * alpha.sin(),
                r * alpha.cos(),
                big_r * beta.sin(),
                big_r * beta.cos(),
            ];
            quat_to_rpy(q)
        })
        .collect()
}

fn quat_to_rpy(q: [f64; 4]) -> [f64; 3] {
    let [w, x, y, z] = q;
    let r00 = 1.0 - 2.0 * (y * y + z * z);
    let r10 = 2.0 * (x * y + w * z);
    let r20 = 2.0 * (x * z - w * y);
    let r21 = 2.0 * (y * z + w * x);
    let r22 = 1.0 - 2.0 * (x * x + y * y);
    [
        r21.atan2(r22),
        (-r20).clamp(-1.0, 1.0).asin(),
        r10.atan2(r00),
    ]
}

/// Initial samples for a detection: the frame centred on the box (boxes larger than the frame are
/// cropped: the frame covers the box's centre); K start translations, the box centre
/// back-projected to each of the K percentiles `cfg.start_percentiles` of the observed depth
/// inside the box (the whole image's when the box has none) plus the mesh's smallest
/// half-extent; sample i at translation `i mod K`, orientations from [`so3_spread`]. Several
/// depths because the box holds the object's occluders as well as the object: the first
/// quartile lies on the occluder when it covers a quarter of the box, and a cloud started
/// 100 mm in front of its object does not diffuse back within the iteration limit.
pub fn start(
    det: &Detection,
    obs: &Observation,
    cam: &Camera,
    mesh: &Mesh,
    cfg: &SamplerConfig,
) -> Result<Start, InputError> {
    let (u0, v0, u1, v1) = det.clipped(cam).map_err(InputError::new)?;
    let mut zs: Vec<u16> = (v0..v1)
        .flat_map(|v| (u0..u1).map(move |u| (u, v)))
        .map(|(u, v)| obs.depth[(v * obs.width + u) as usize])
        .filter(|&z| z != 0)
        .collect();
    if zs.is_empty() {
        zs = obs.depth.iter().copied().filter(|&z| z != 0).collect();
    }
    if zs.is_empty() {
        return Err(InputError::new("the depth image has no valid pixel"));
    }
    zs.sort_unstable();
    let (lo, hi) = mesh.bounds();
    let half = (0..3)
        .map(|k| (hi[k] - lo[k]) / 2.0)
        .fold(f64::INFINITY, f64::min);
    // the median's index, as the percentiles below take it (p = 50)
    let median = u32::from(zs[zs.len() / 2]);
    let extent_mm = (0..3).map(|k| hi[k] - lo[k]).fold(0.0, f64::max) * 1000.0;
    let extent_mm = extent_mm.round() as u32;
    let near_pixels = zs
        .iter()
        .filter(|&&z| 2 * u32::from(z) + extent_mm < 2 * median)
        .count() as u32;
    let box_pixels = zs.len() as u32;
    let likelihood = if cfg.auto_likelihood {
        if u64::from(near_pixels) * 100 >= u64::from(AUTO_NEAR_PERCENT) * u64::from(box_pixels) {
            Likelihood::Occlusion
        } else {
            Likelihood::Paper
        }
    } else {
        cfg.score.likelihood
    };
    let (uc, vc) = det.centre();
    let centres: Vec<[f64; 3]> = cfg
        .start_percentiles
        .iter()
        .map(|&p| {
            // the p-th percentile: index floor(n p / 100), the last for p = 100
            let k = (zs.len() * p as usize / 100).min(zs.len() - 1);
            let z = (f64::from(zs[k]) / 1000.0 + half).min(MAX_TRANSLATION_M);
            [(uc - cam.cx) / cam.fx * z, (vc - cam.cy) / cam.fy * z, z]
        })
        .collect();
    if centres.is_empty() {
        return Err(InputError::new(
            "the sampler needs at least one start depth",
        ));
    }
    let frame = Frame::centred_on(uc, vc, cfg.size, cam)?;
    let poses = so3_spread(cfg.samples)
        .into_iter()
        .enumerate()
        .map(|(i, rpy)| Pose {
            t: centres[i % centres.len()],
            rpy,
        })
        .collect();
    let window = match cfg.window_margin {
        Some(m) => (
            u0.saturating_sub(m),
            v0.saturating_sub(m),
            u1.saturating_add(m).min(cam.width),
            v1.saturating_add(m).min(cam.height),
        ),
        None => (0, 0, cam.width, cam.height),
    };
    Ok(Start {
        frame,
        window,
        centres,
        poses,
        box_pixels,
        near_pixels,
        likelihood,
    })
}

impl Start {
    /// The observation the engines score this detection against: `obs` with no depth (and no
    /// edge) outside [`Start::window`], so only pixels inside it can be inliers. Every engine
    /// and the accelerator's observation load take this, never the raw image.
    pub fn view(&self, obs: &Observation) -> Observation {
        obs.keep_window(self.window)
    }

    /// The configuration the engines and the accelerator run this detection with: `cfg` scored
    /// by [`Start::likelihood`].
    pub fn config(&self, cfg: &SamplerConfig) -> SamplerConfig {
        let mut c = cfg.clone();
        c.score.likelihood = self.likelihood;
        c
    }
}

/// The resampler's draw weight (Q1.16) of a sample of weight `w` when the iteration's best
/// weighs `best`: with `sharpness` 0 the weight itself (the paper's draw in proportion to the
/// weight); otherwise `2^(-sharpness (best - w))`, linear between powers of two:
/// `e = ((best - w) sharpness) >> 8` halvings in Q.8 (`best - w` saturating at 0),
/// `d = ((512 - (e & 255)) << 7) >> (e >> 8)`, so the best sample draws 1.0 (65,536), one
/// `1/sharpness` lighter 0.5, and from 17 halvings on the draw is 0.
pub fn draw_weight(w: u32, best: u32, sharpness: u32) -> u32 {
    if sharpness == 0 {
        return w;
    }
    let e = (u64::from(best.saturating_sub(w)) * u64::from(sharpness)) >> 8;
    let halvings = e >> 8;
    if halvings >= 17 {
        return 0;
    }
    (((512 - (e & 255)) << 7) >> halvings) as u32
}

/// [`draw_weight`] in f64 (float twin): `2^(-sharpness (best - w))` exactly, or `w` for 0.
pub fn draw_weight_f64(w: f64, best: f64, sharpness: u32) -> f64 {
    if sharpness == 0 {
        w
    } else {
        (-f64::from(sharpness) * (best - w).max(0.0)).exp2()
    }
}

/// Order of the samples by weight, highest first; equal weights keep index order.
pub fn sort_order<W: PartialOrd + Copy>(w: &[W]) -> Vec<u32> {
    let mut order: Vec<u32> = (0..w.len() as u32).collect();
    order.sort_by(|&a, &b| {
        w[b as usize]
            .partial_cmp(&w[a as usize])
            .unwrap_or(std::cmp::Ordering::Equal)
            .then(a.cmp(&b))
    });
    order
}

/// Cumulative weights in `order`; when every weight is zero each counts as `one` instead, so
/// resampling becomes uniform rather than impossible.
pub fn cumulative<W>(order: &[u32], w: &[W], one: W) -> Vec<W>
where
    W: Copy + Default + PartialEq + std::ops::Add<Output = W>,
{
    let all_zero = w.iter().all(|&x| x == W::default());
    let mut acc = W::default();
    order
        .iter()
        .map(|&i| {
            acc = acc + if all_zero { one } else { w[i as usize] };
            acc
        })
        .collect()
}

/// The resampler's memories for one iteration (fixed engine).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Resampler {
    /// Sample indices in sorted order.
    pub order: Vec<u32>,
    /// Cumulative weights over the sorted samples (all-zero weights count as 1 each).
    pub cdf: Vec<u32>,
    /// Coarse threshold table: `cdf[(t + 1) * step - 1]`, the last entry the total.
    pub table: Vec<u32>,
    pub step: usize,
}

impl Resampler {
    pub fn new(weights: &[u32], step: usize) -> Resampler {
        Resampler::drawing(weights, weights, step)
    }

    /// One iteration's resampler: the samples sorted by weight and drawn in proportion to their
    /// [`draw_weight`]s against the iteration's best weight.
    pub fn for_iteration(weights: &[u32], sharpness: u32, step: usize) -> Resampler {
        let best = weights.iter().copied().max().unwrap_or(0);
        let draws: Vec<u32> = weights
            .iter()
            .map(|&w| draw_weight(w, best, sharpness))
            .collect();
        Resampler::drawing(weights, &draws, step)
    }

    /// Samples sorted by `weights`, drawn in proportion to `draws`.
    pub fn drawing(weights: &[u32], draws: &[u32], step: usize) -> Resampler {
        let order = sort_order(weights);
        let cdf = cumulative(&order, draws, 1);
        let table = (0..cdf.len().div_ceil(step))
            .map(|t| cdf[((t + 1) * step).min(cdf.len()) - 1])
            .collect();
        Resampler {
            order,
            cdf,
            table,
            step,
        }
    }

    pub fn total(&self) -> u32 {
        *self.cdf.last().unwrap_or(&0)
    }

    /// Parent of a draw r in [0, total): the first coarse step whose threshold exceeds r, then
    /// the first sample in it whose cumulative weight exceeds r. Returns (parent, cycles) where
    /// cycles counts the table and CDF reads (the hardware's search cost).
    pub fn search(&self, r: u32) -> (u32, u32) {
        let mut t = 0;
        while self.table[t] <= r {
            t += 1;
        }
        let mut k = t * self.step;
        let mut reads = t as u32 + 1;
        while self.cdf[k] <= r {
            k += 1;
            reads += 1;
        }
        (self.order[k], reads + 1)
    }
}

/// Annealed sigmas of iteration `it`.
pub fn sigmas_at(cfg: &SamplerConfig, it: u32) -> [u32; DOF] {
    let mut s = cfg.sigma0;
    for _ in 0..it {
        for (sd, &floor) in s.iter_mut().zip(&cfg.sigma_min) {
            *sd = ((u64::from(*sd) * u64::from(cfg.decay_q16)) >> 16).max(u64::from(floor)) as u32;
        }
    }
    s
}

/// Translation limit in [`Length`] bits.
fn max_t_bits() -> i64 {
    i64::from(Length::from_num(MAX_TRANSLATION_M * 1000.0).to_bits())
}

/// Diffuse one pose with the six Gaussian deviates `g` (Q.16) and sigmas: translations saturate
/// at +-60 m, angles wrap (binary angles).
pub fn diffuse_q(p: &PoseQ, g: &[i32; DOF], sigma: &[u32; DOF]) -> PoseQ {
    let lim = max_t_bits();
    let mut out = *p;
    for d in 0..3 {
        let n = (i64::from(g[d]) * i64::from(sigma[d])) >> 16;
        out.t[d] = (i64::from(p.t[d]) + n).clamp(-lim, lim) as i32;
    }
    for d in 0..3 {
        let n = (i64::from(g[3 + d]) * i64::from(sigma[3 + d])) >> 16;
        out.rpy[d] = p.rpy[d].wrapping_add(n as u16);
    }
    out
}

/// Draw the six deviates of one sample, DoF stream by DoF stream.
pub fn draw_noise(rng: &mut HwRng) -> [i32; DOF] {
    let mut g = [0; DOF];
    for (d, s) in g.iter_mut().zip(rng.dof.iter_mut()) {
        *d = s.gaussian_q16();
    }
    g
}

/// One iteration's record.
#[derive(Clone, Debug, PartialEq)]
pub struct IterationRecord<P, W> {
    pub poses: Vec<P>,
    pub weights: Vec<W>,
}

/// Outcome of one detection.
#[derive(Clone, Debug, PartialEq)]
pub struct Estimate<P, W> {
    pub best: P,
    pub best_weight: W,
    pub iterations: u32,
    pub converged: bool,
    /// The stall rule stopped the run.
    pub stalled: bool,
    /// Mean weight of each iteration.
    pub mean_weights: Vec<f64>,
    /// Every iteration's samples and weights, when asked for.
    pub trace: Vec<IterationRecord<P, W>>,
}

/// The fixed-point engine for one detection: its renderer and observation.
pub struct FixedEngine<'a> {
    renderer: FixedRenderer,
    obs: &'a Observation,
    frame: Frame,
    score_q16: u32,
    cfg: &'a SamplerConfig,
}

impl<'a> FixedEngine<'a> {
    pub fn new(
        mesh: MeshQ,
        cam: CameraQ,
        obs: &'a Observation,
        frame: Frame,
        det: &Detection,
        cfg: &'a SamplerConfig,
    ) -> Self {
        FixedEngine {
            renderer: FixedRenderer::new(mesh, cam, RasterConfig { cull: cfg.cull }, cfg.size),
            obs,
            frame,
            score_q16: det.score_q16(),
            cfg,
        }
    }

    /// Weights of all samples (parallel over samples; each result depends on its pose only).
    pub fn weigh(&self, poses: &[PoseQ]) -> Vec<u32> {
        poses
            .par_iter()
            .map_init(
                || self.renderer.clone(),
                |r, p| {
                    let f = r.render(p, &self.frame);
                    let c = score(f, &self.frame, self.obs, &self.cfg.score);
                    weight_q16(&c, self.score_q16, &self.cfg.alphas)
                },
            )
            .collect()
    }

    /// Run the sampler from `start` with the seed's random streams.
    pub fn run(&self, start: &[PoseQ], seed: u64, keep_trace: bool) -> Estimate<PoseQ, u32> {
        let cfg = self.cfg;
        let m = start.len();
        let mut rng = HwRng::new(seed);
        // the two halves of the ping-pong sample buffer
        let mut cur = start.to_vec();
        let mut next = vec![
            PoseQ {
                t: [0; 3],
                rpy: [0; 3]
            };
            m
        ];
        let (mut best, mut best_w) = (cur[0], 0u32);
        let mut have_best = false;
        let mut means = Vec::new();
        let mut trace = Vec::new();
        let (mut converged, mut stalled) = (false, false);
        let mut watch = StallWatch::<u32>::default();
        let mut it = 0;
        while it < cfg.max_iterations {
            let w = self.weigh(&cur);
            let sum: u64 = w.iter().map(|&x| u64::from(x)).sum();
            // best of the iteration: highest weight, lowest index; better than all before
            let (bi, &bw) = w
                .iter()
                .enumerate()
                .rev()
                .max_by_key(|(_, &x)| x)
                .expect("M >= 1");
            if !have_best || bw > best_w {
                best = cur[bi];
                best_w = bw;
                have_best = true;
            }
            means.push(sum as f64 / m as f64 / f64::from(RATIO_ONE));
            if keep_trace {
                trace.push(IterationRecord {
                    poses: cur.clone(),
                    weights: w.clone(),
                });
            }
            it += 1;
            // mean weight >= tau  <=>  sum >= tau * M
            if sum >= u64::from(cfg.tau_q16) * m as u64 {
                converged = true;
                break;
            }
            if watch.stalls(best_w, &cfg.stall) {
                stalled = true;
                break;
            }
            if it == cfg.max_iterations {
                break;
            }
            let rs = Resampler::for_iteration(&w, cfg.sharpness, cfg.coarse_step);
            let sigma = sigmas_at(cfg, it - 1);
            let total = rs.total();
            for slot in next.iter_mut() {
                let (parent, _) = rs.search(rng.resample.below(total));
                let g = draw_noise(&mut rng);
                *slot = diffuse_q(&cur[parent as usize], &g, &sigma);
            }
            std::mem::swap(&mut cur, &mut next);
        }
        Estimate {
            best,
            best_weight: best_w,
            iterations: it,
            converged,
            stalled,
            mean_weights: means,
            trace,
        }
    }
}

/// The float twin for one detection: exact renderer, f64 weights, f64 CDF, the same random streams.
pub struct FloatEngine<'a> {
    mesh: &'a Mesh,
    cam: Camera,
    obs: &'a Observation,
    frame: Frame,
    score: f64,
    cfg: &'a SamplerConfig,
    alphas: (f64, f64, f64),
}

impl<'a> FloatEngine<'a> {
    pub fn new(
        mesh: &'a Mesh,
        cam: Camera,
        obs: &'a Observation,
        frame: Frame,
        det: &Detection,
        cfg: &'a SamplerConfig,
    ) -> Self {
        let a = cfg.alphas;
        let f = |x: u32| f64::from(x) / 65536.0;
        FloatEngine {
            mesh,
            cam,
            obs,
            frame,
            score: det.score.clamp(0.0, 1.0),
            cfg,
            alphas: (f(a.box_score), f(a.raw), f(a.edge)),
        }
    }

    pub fn weigh(&self, poses: &[Pose]) -> Vec<f64> {
        poses
            .par_iter()
            .map(|p| {
                let fl = crate::float_raster::render_float(
                    self.mesh,
                    &self.cam,
                    &self.frame,
                    p,
                    self.cfg.cull,
                );
                let f = DepthFrame::from_depth(self.frame.size, fl.to_u16());
                let c = score(&f, &self.frame, self.obs, &self.cfg.score);
                let (ab, ar, ae) = self.alphas;
                weight_f64(&c, self.score, ab, ar, ae)
            })
            .collect()
    }

    pub fn run(&self, start: &[Pose], seed: u64) -> Estimate<Pose, f64> {
        let cfg = self.cfg;
        let m = start.len();
        let mut rng = HwRng::new(seed);
        let mut cur = start.to_vec();
        let (mut best, mut best_w, mut have_best) = (cur[0], 0.0, false);
        let mut means = Vec::new();
        let (mut converged, mut stalled) = (false, false);
        let mut watch = StallWatch::<f64>::default();
        let mut it = 0;
        let tau = f64::from(cfg.tau_q16) / 65536.0;
        while it < cfg.max_iterations {
            let w = self.weigh(&cur);
            let sum: f64 = w.iter().sum();
            let order = sort_order(&w);
            if !have_best || w[order[0] as usize] > best_w {
                best = cur[order[0] as usize];
                best_w = w[order[0] as usize];
                have_best = true;
            }
            means.push(sum / m as f64);
            it += 1;
            if sum / m as f64 >= tau {
                converged = true;
                break;
            }
            if watch.stalls(best_w, &cfg.stall) {
                stalled = true;
                break;
            }
            if it == cfg.max_iterations {
                break;
            }
            let top = w[order[0] as usize];
            let draws: Vec<f64> = w
                .iter()
                .map(|&x| draw_weight_f64(x, top, cfg.sharpness))
                .collect();
            let cdf = cumulative(&order, &draws, 1.0);
            let total = cdf[m - 1];
            let sigma = sigmas_at(cfg, it - 1);
            let s_t = |d: usize| f64::from(sigma[d]) / 256.0 / 1000.0;
            let s_a = |d: usize| f64::from(sigma[d]) * std::f64::consts::TAU / 65536.0;
            let mut next = Vec::with_capacity(m);
            for _ in 0..m {
                let r = f64::from(rng.resample.next_u32()) / 4_294_967_296.0 * total;
                let k = cdf.partition_point(|&c| c <= r).min(m - 1);
                let p = cur[order[k] as usize];
                let g = draw_noise(&mut rng).map(|x| f64::from(x) / 65536.0);
                next.push(Pose {
                    t: [0, 1, 2].map(|d| {
                        (p.t[d] + g[d] * s_t(d)).clamp(-MAX_TRANSLATION_M, MAX_TRANSLATION_M)
                    }),
                    rpy: [0, 1, 2].map(|d| p.rpy[d] + g[3 + d] * s_a(3 + d)),
                });
            }
            cur = next;
        }
        Estimate {
            best,
            best_weight: best_w,
            iterations: it,
            converged,
            stalled,
            mean_weights: means,
            trace: Vec::new(),
        }
    }
}
