//! Clock floors of the accelerator's rendering, from the model's work counts: how few clocks an
//! iteration's renders and inlier passes could take at one pixel per clock per core, with the
//! controller's rounds and without them. `grip report` prints them beside the simulated clocks,
//! so that what the schedule costs and what only more pixels per clock could save are both seen.
//!
//! A sample's work is what the raster core's lower bound counts (`docs/results.md`, section
//! "Raster core: clocks per sample"): every vertex once, the traversal's walk over the drawn
//! triangles' boxes (or every triangle once, if more), and the inlier pass's `(w + 1)(h + 1)`
//! steps over a `w x h` rectangle. The floors leave out every fixed cost (pose unit, launch,
//! pipeline fill, the weighing of the last round, sort, resampling, diffusion).

use crate::accelerator::launch_key::SHIFT;
use crate::blocks::depth_buffer::{pass_clocks, PASS_FIXED_CLOCKS};
use crate::blocks::resampler::DRAW_OVERHEAD;
use crate::blocks::sorter::sort_cycles;
use grip_model::camera::{CameraQ, Frame};
use grip_model::raster::{FixedRenderer, RasterConfig};
use grip_model::rng::HwRng;
use grip_model::sampling::{Estimate, Resampler, SamplerConfig};
use grip_model::{MeshQ, PoseQ};
use rayon::prelude::*;

/// An inclusive pixel rectangle `(i_lo, i_hi, j_lo, j_hi)`; `None` is empty.
pub type Rect = Option<(u32, u32, u32, u32)>;

/// One sample's work at one pixel per clock.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SampleWork {
    /// Vertices plus the walk's clocks (or the triangles, if more).
    pub render: u64,
    /// The rectangle of its covered pixels (its own inlier pass).
    pub rect: Rect,
}

/// Steps of an inlier pass over `rect` (the pass's clocks less its fixed ones).
pub fn pass_steps(rect: Rect) -> u64 {
    match rect {
        Some(_) => pass_clocks(rect) - PASS_FIXED_CLOCKS,
        None => 0,
    }
}

/// The smallest rectangle holding both.
pub fn union(a: Rect, b: Rect) -> Rect {
    match (a, b) {
        (None, r) | (r, None) => r,
        (Some(a), Some(b)) => Some((a.0.min(b.0), a.1.max(b.1), a.2.min(b.2), a.3.max(b.3))),
    }
}

/// Floors of one iteration's rendering on `cores` cores.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ClockFloor {
    /// The controller's rounds (samples `r N .. r N + N - 1` of the iteration together), each
    /// its slowest render plus one pass over the union of its samples' rectangles.
    pub rounds: u64,
    /// Of `rounds`, the passes.
    pub round_passes: u64,
    /// Every sample's render and own pass, spread evenly over the cores (no rounds, no union):
    /// what any schedule at one pixel per clock per core needs at least.
    pub packed: u64,
}

impl ClockFloor {
    /// The floors of one iteration whose samples, in launch order, did `work` (rounds of `cores`
    /// consecutive entries).
    pub fn of(work: &[SampleWork], cores: usize) -> ClockFloor {
        assert!(cores > 0, "no cores");
        let mut f = ClockFloor::default();
        for round in work.chunks(cores) {
            let slowest = round.iter().map(|w| w.render).max().unwrap_or(0);
            let rect = round.iter().fold(None, |r, w| union(r, w.rect));
            f.rounds += slowest + pass_steps(rect);
            f.round_passes += pass_steps(rect);
        }
        let total: u64 = work.iter().map(|w| w.render + pass_steps(w.rect)).sum();
        f.packed = total.div_ceil(cores as u64);
        f
    }
}

/// Clocks of a detection of `d` iterations, from the `simulated` clocks of its first `k`:
/// `floors[t]` is iteration t's rounds floor and `resample[t]` the model's count of the resampling
/// phase after it ([`resample_phase_clocks`]). Every iteration costs its floor, a fixed excess
/// (launch, pipeline fill, the last round's weighing: the simulated clocks less the first `k`
/// floors and the `k - 1` resampling phases between them, over `k`) and, from the second on, the
/// resampling phase before it. `once` are the clocks spent once, before the first iteration (the
/// start poses' key sort, [`order_clocks`]): part of the simulated clocks, not of the excess.
/// With `d <= k`, the simulated mean times `d`. A model run that stopped early (fewer floors)
/// projects only the iterations it ran.
pub fn detection_clocks(
    simulated: u64,
    k: u32,
    floors: &[ClockFloor],
    resample: &[u64],
    once: u64,
    d: u32,
) -> f64 {
    let k = k.max(1) as usize;
    let d = d as usize;
    if d <= k {
        return simulated as f64 / k as f64 * d as f64;
    }
    let phase = |t: usize| resample.get(t).copied().unwrap_or(0) as f64;
    let sim_floor: f64 = floors.iter().take(k).map(|f| f.rounds as f64).sum::<f64>()
        + (0..k - 1).map(phase).sum::<f64>()
        + once as f64;
    let excess = (simulated as f64 - sim_floor) / k as f64;
    let rest = floors.iter().enumerate().skip(k).take(d - k);
    simulated as f64
        + rest
            .map(|(t, f)| f.rounds as f64 + excess + phase(t - 1))
            .sum::<f64>()
}

/// The model's resampling draws after each iteration of the run `est` but the last, replayed
/// from the iteration's weights and the run's resampling stream (`HwRng::new(seed).resample`,
/// which only the draws step): each slot's parent and the draw's table and CDF reads.
pub fn replay_draws(
    est: &Estimate<PoseQ, u32>,
    cfg: &SamplerConfig,
    seed: u64,
) -> Vec<Vec<(u32, u32)>> {
    let mut rng = HwRng::new(seed);
    let n = est.trace.len().saturating_sub(1);
    est.trace[..n]
        .iter()
        .map(|it| {
            let rs = Resampler::for_iteration(&it.weights, cfg.sharpness, cfg.coarse_step);
            let total = rs.total();
            (0..it.weights.len())
                .map(|_| rs.search(rng.resample.below(total)))
                .collect()
        })
        .collect()
}

/// The clocks of the resampling phase after each iteration of the model's run `est` but the
/// last, counted as the accelerator runs it (`docs/accelerator.md`, "One iteration on chip"): the
/// sort (`6 M + 1031`), the resampler's load (`M + 4`), each draw's table and CDF reads plus
/// its overhead ([`replay_draws`]), and, with `ordered` (LAUNCH_ORDER), the sort of the
/// children's launch keys (`6 M + 1031`, and 2 clocks to start it and to read the first entry).
pub fn resample_phase_clocks(
    est: &Estimate<PoseQ, u32>,
    cfg: &SamplerConfig,
    seed: u64,
    ordered: bool,
) -> Vec<u64> {
    replay_draws(est, cfg, seed)
        .iter()
        .map(|draws| {
            let m = draws.len();
            let reads: u64 = draws
                .iter()
                .map(|&(_, r)| u64::from(r) + DRAW_OVERHEAD)
                .sum();
            sort_cycles(m) + m as u64 + 4 + reads + order_clocks(m, ordered)
        })
        .collect()
}

/// The clocks of one launch-order sort of M keys (before each iteration, with LAUNCH_ORDER): the
/// sort and 2 clocks to start it and read the first entry; 0 in sample order.
pub fn order_clocks(m: usize, ordered: bool) -> u64 {
    if ordered {
        sort_cycles(m) + 2
    } else {
        0
    }
}

/// The work of every pose of `poses` (rendered by the model as the cores render them).
pub fn sample_work(
    mesh: &MeshQ,
    cam: CameraQ,
    frame: &Frame,
    cfg: &SamplerConfig,
    poses: &[PoseQ],
) -> Vec<SampleWork> {
    let renderer = FixedRenderer::new(mesh.clone(), cam, RasterConfig { cull: cfg.cull }, cfg.size);
    poses
        .par_iter()
        .map_init(
            || renderer.clone(),
            |r, p| {
                let rect = r.render(p, frame).bounds;
                let walk: u64 = r.walk_clocks().iter().sum();
                SampleWork {
                    render: r.stats.vertices + r.stats.triangles.max(walk),
                    rect,
                }
            },
        )
        .collect()
}

/// The launch key of a pose: the Morton code (x in the even bits, y in the odd ones) of bits
/// `shift .. shift + 7` of its translation's x and y (`I24F8` mm, two's complement, so the
/// cells wrap every `2^(shift + 8)` / 256 mm). Samples whose keys are close sit close together
/// in space, so their renders land in overlapping pixels: launched in key order, a round's
/// samples share a small union rectangle. No division: within a detection the depth varies
/// little, so x and y order the samples nearly as their projections would.
pub fn launch_key(p: &PoseQ, shift: u32) -> u16 {
    let cell = |v: i32| ((v >> shift) & 0xFF) as u16;
    let (x, y) = (cell(p.t[0]), cell(p.t[1]));
    (0..8).fold(0, |k, b| {
        k | (((x >> b) & 1) << (2 * b)) | (((y >> b) & 1) << (2 * b + 1))
    })
}

/// The order in which the accelerator launches an iteration's samples (LAUNCH_ORDER = 1): by
/// ascending launch key (cells of [`SHIFT`]), equal keys by sample index (what the sorter, a
/// stable radix sort, gives). With `ordered` off (no sort) it is sample order.
pub fn launch_order(poses: &[PoseQ], ordered: bool) -> Vec<usize> {
    let mut order: Vec<usize> = (0..poses.len()).collect();
    if ordered {
        order.sort_by_key(|&s| launch_key(&poses[s], SHIFT));
    }
    order
}

/// `work` in the launch order of `poses` (the samples' order in the rounds).
pub fn in_launch_order(work: &[SampleWork], poses: &[PoseQ], ordered: bool) -> Vec<SampleWork> {
    launch_order(poses, ordered)
        .iter()
        .map(|&s| work[s])
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn w(render: u64, rect: Rect) -> SampleWork {
        SampleWork { render, rect }
    }

    #[test]
    fn rounds_take_the_slowest_render_and_the_union_pass() {
        // 2 cores, 3 samples: rounds {a, b} and {c}
        let a = w(100, Some((0, 9, 0, 4))); // 10 x 5 pixels: pass 11 * 6 = 66 steps
        let b = w(300, Some((5, 14, 2, 6))); // 10 x 5: 66 steps
        let c = w(50, None); // empty: no steps
        let f = ClockFloor::of(&[a, b, c], 2);
        // round 1: slowest 300, union (0..=14) x (0..=6), 15 x 7 pixels: 16 * 8 = 128 steps
        // round 2: 50, nothing to pass
        assert_eq!(f.round_passes, 128);
        assert_eq!(f.rounds, 300 + 128 + 50);
        // packed: (100 + 66 + 300 + 66 + 50) / 2 = 291
        assert_eq!(f.packed, 291);
        // one core: one sample a round, each its own pass
        let one = ClockFloor::of(&[a, b, c], 1);
        assert_eq!(one.rounds, 582);
        assert_eq!(one.packed, 582);
        assert_eq!(one.round_passes, 132);
    }

    #[test]
    fn the_packed_floor_rounds_up_and_never_exceeds_the_rounds() {
        let work: Vec<SampleWork> = (0..7)
            .map(|k| w(10 + 7 * k, Some((k as u32, k as u32 + 3, 0, 1))))
            .collect();
        for cores in 1..=8 {
            let f = ClockFloor::of(&work, cores);
            assert!(f.packed <= f.rounds, "{cores} cores: {f:?}");
        }
        // a 1 x 1 rectangle takes 2 * 2 = 4 steps: 7 * 4 = 28 over 2 cores
        let tiny: Vec<SampleWork> = (0..7).map(|_| w(0, Some((0, 0, 0, 0)))).collect();
        assert_eq!(ClockFloor::of(&tiny, 2).packed, 14);
        // 3 clocks over 2 cores: a core takes 2
        let odd: Vec<SampleWork> = (0..3).map(|_| w(1, None)).collect();
        assert_eq!(ClockFloor::of(&odd, 2).packed, 2);
    }

    fn floor(rounds: u64) -> ClockFloor {
        ClockFloor {
            rounds,
            round_passes: rounds / 2,
            packed: rounds / 2,
        }
    }

    #[test]
    fn a_detection_is_the_simulated_clocks_then_floors_plus_the_measured_excess() {
        let f = [floor(1000), floor(1200), floor(900), floor(1500)];
        let r = [300, 400, 500];
        // 2 simulated iterations took 2,900 clocks against floors of 2,200 and the 300 of the
        // resampling between them: 200 a iteration above; iteration 3 then takes 400 + 900 + 200
        // and iteration 4 500 + 1,500 + 200
        assert_eq!(
            detection_clocks(2900, 2, &f, &r, 0, 4),
            2900.0 + 1500.0 + 2200.0
        );
        // 100 of the 2,900 spent once, before the first iteration: 150 a iteration above
        assert_eq!(
            detection_clocks(2900, 2, &f, &r, 100, 4),
            2900.0 + 1450.0 + 2150.0
        );
        // no projection when every iteration was simulated, or fewer are asked for
        assert_eq!(detection_clocks(5000, 4, &f, &r, 0, 4), 5000.0);
        assert_eq!(detection_clocks(5000, 4, &f, &r, 0, 2), 2500.0);
        // a model run that stopped early projects only the iterations it ran
        assert_eq!(
            detection_clocks(2900, 2, &f[..3], &r[..2], 0, 4),
            2900.0 + 1500.0
        );
    }

    fn at(x: i32, y: i32) -> PoseQ {
        PoseQ {
            t: [x, y, 600 << 8],
            rpy: [0; 3],
        }
    }

    #[test]
    fn launch_keys_interleave_the_2_mm_cells_of_x_and_y() {
        // 2 mm cells: x in cell 3 (bits 0, 1 -> key bits 0, 2), y in cell 1 (bit 0 -> key bit 1)
        assert_eq!(launch_key(&at(3 * 512, 512), SHIFT), 0b111);
        // within a cell the key does not change
        assert_eq!(launch_key(&at(3 * 512 + 511, 512 + 100), SHIFT), 0b111);
        // y alone sits in the odd bits; two's complement wraps: -1 mm is cell 255
        assert_eq!(launch_key(&at(0, 2 * 512), SHIFT), 0b1000);
        assert_eq!(launch_key(&at(-1, 0), SHIFT), 0x5555);
        assert_eq!(launch_key(&at(0, -1), SHIFT), 0xAAAA);
        // the cells wrap every 512 mm
        assert_eq!(launch_key(&at(256 * 512 + 3 * 512, 512), SHIFT), 0b111);
    }

    #[test]
    fn the_launch_order_is_by_key_then_by_index() {
        let poses = [
            at(2 * 512, 0),
            at(0, 512),
            at(0, 0),
            at(2 * 512, 0),
            at(512, 0),
        ];
        // keys 4, 2, 0, 4, 1
        assert_eq!(launch_order(&poses, true), vec![2, 4, 1, 0, 3]);
        assert_eq!(launch_order(&poses, false), vec![0, 1, 2, 3, 4]);
        let work: Vec<SampleWork> = (0..5).map(|k| w(k, None)).collect();
        let ordered: Vec<u64> = in_launch_order(&work, &poses, true)
            .iter()
            .map(|x| x.render)
            .collect();
        assert_eq!(ordered, vec![2, 4, 1, 0, 3]);
        assert_eq!(order_clocks(620, true), 6 * 620 + 1031 + 2);
        assert_eq!(order_clocks(620, false), 0);
    }
}
