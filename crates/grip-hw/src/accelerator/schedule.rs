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
//!
//! Beside today's schedule, the floors of two changes to it that the circuits do not have yet
//! (`docs/accelerator.md`, "Schedule levers"), so that each is weighed before it is built:
//! **two z-buffers per core** ([`overlapped_clocks`]: a round renders into one while the
//! previous round's pass reads the other) and **row passes** ([`row_pass_steps`]: a round's
//! pass steps, on each row, over the columns its samples cover there instead of the union
//! rectangle's).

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
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SampleWork {
    /// Vertices plus the walk's clocks (or the triangles, if more).
    pub render: u64,
    /// The rectangle of its covered pixels (its own inlier pass).
    pub rect: Rect,
    /// The covered columns `(lo, hi)` of each row of `rect`, from `j_lo` to `j_hi`; `lo > hi`
    /// for a row without a covered pixel. Empty when `rect` is.
    pub rows: Vec<(u16, u16)>,
}

impl SampleWork {
    /// The covered columns of row `j`, if any.
    fn row(&self, j: u32) -> Option<(u16, u16)> {
        let (_, _, j_lo, j_hi) = self.rect?;
        if j < j_lo || j > j_hi {
            return None;
        }
        let (lo, hi) = self.rows[(j - j_lo) as usize];
        (lo <= hi).then_some((lo, hi))
    }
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

/// Steps of a row pass over `round`'s samples: the rows of their union rectangle and one row
/// more, as the rectangle pass steps (the contour of a row needs the row below it), each row
/// stepping over the columns from the leftmost to the rightmost that it or the row above covers
/// in any of the samples, plus one (the row's end; a row where neither covers anything takes
/// that one step alone). Over a fully covered `w x h` rectangle it is the rectangle pass's
/// `(w + 1)(h + 1)`; it is never more.
pub fn row_pass_steps(round: &[SampleWork]) -> u64 {
    let Some((_, _, j_lo, j_hi)) = round.iter().fold(None, |r, w| union(r, w.rect)) else {
        return 0;
    };
    // the hull of the samples' covered columns in row j
    let span = |j: u32| {
        round
            .iter()
            .filter_map(|w| w.row(j))
            .reduce(|a, b| (a.0.min(b.0), a.1.max(b.1)))
    };
    let mut above = None;
    let mut steps = 0;
    for j in j_lo..=j_hi + 1 {
        let here = if j <= j_hi { span(j) } else { None };
        let cols = match (above, here) {
            (None, None) => 0,
            (Some((lo, hi)), None) | (None, Some((lo, hi))) => u64::from(hi - lo) + 1,
            (Some(a), Some(b)) => u64::from(a.1.max(b.1) - a.0.min(b.0)) + 1,
        };
        steps += cols + 1;
        above = here;
    }
    steps
}

/// Clocks of an iteration's rounds, each `(render, pass)` (its slowest render, its pass), with
/// two z-buffers per core: a round renders into one buffer as soon as the previous round's
/// renders are done and the buffer's last pass (two rounds back) has ended; its pass starts
/// when its renders are done and the previous round's pass has ended (one observation port for
/// all passes). The iteration ends with its last pass. Without the second buffer the same
/// rounds take the sum of every render and pass.
pub fn overlapped_clocks(rounds: &[(u64, u64)]) -> u64 {
    let mut render_end = 0;
    let mut pass_end: Vec<u64> = Vec::with_capacity(rounds.len());
    for (r, &(render, pass)) in rounds.iter().enumerate() {
        let buffer_free = if r >= 2 { pass_end[r - 2] } else { 0 };
        render_end = render_end.max(buffer_free) + render;
        let previous_pass = if r >= 1 { pass_end[r - 1] } else { 0 };
        pass_end.push(render_end.max(previous_pass) + pass);
    }
    pass_end.last().copied().unwrap_or(0)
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
    /// The same rounds with two z-buffers per core ([`overlapped_clocks`]).
    pub overlapped: u64,
    /// The same rounds with row passes ([`row_pass_steps`]) instead of the union rectangle's.
    pub row_passes: u64,
    /// The same rounds with both.
    pub overlapped_row_passes: u64,
    /// With both, every sample's render and own row pass spread evenly over the cores, a core
    /// rendering and passing at once: the larger of the two sums over the cores.
    pub packed_overlapped: u64,
}

impl ClockFloor {
    /// The floors of one iteration whose samples, in launch order, did `work` (rounds of `cores`
    /// consecutive entries).
    pub fn of(work: &[SampleWork], cores: usize) -> ClockFloor {
        assert!(cores > 0, "no cores");
        let mut f = ClockFloor::default();
        let mut rect_rounds = Vec::new();
        let mut row_rounds = Vec::new();
        for round in work.chunks(cores) {
            let slowest = round.iter().map(|w| w.render).max().unwrap_or(0);
            let rect = round.iter().fold(None, |r, w| union(r, w.rect));
            let (pass, row_pass) = (pass_steps(rect), row_pass_steps(round));
            f.rounds += slowest + pass;
            f.round_passes += pass;
            f.row_passes += slowest + row_pass;
            rect_rounds.push((slowest, pass));
            row_rounds.push((slowest, row_pass));
        }
        f.overlapped = overlapped_clocks(&rect_rounds);
        f.overlapped_row_passes = overlapped_clocks(&row_rounds);
        let cores = cores as u64;
        let renders: u64 = work.iter().map(|w| w.render).sum();
        let passes: u64 = work.iter().map(|w| pass_steps(w.rect)).sum();
        let row_passes: u64 = work
            .iter()
            .map(|w| row_pass_steps(std::slice::from_ref(w)))
            .sum();
        f.packed = (renders + passes).div_ceil(cores);
        f.packed_overlapped = renders.max(row_passes).div_ceil(cores);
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
                let f = r.render(p, frame);
                let rect = f.bounds;
                let rows = match rect {
                    Some((_, _, j_lo, j_hi)) => f.spans[j_lo as usize..=j_hi as usize].to_vec(),
                    None => Vec::new(),
                };
                let walk: u64 = r.walk_clocks().iter().sum();
                SampleWork {
                    render: r.stats.vertices + r.stats.triangles.max(walk),
                    rect,
                    rows,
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
        .map(|&s| work[s].clone())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A sample covering every pixel of `rect`.
    fn w(render: u64, rect: Rect) -> SampleWork {
        let rows = match rect {
            Some((i_lo, i_hi, j_lo, j_hi)) => {
                vec![(i_lo as u16, i_hi as u16); (j_hi - j_lo + 1) as usize]
            }
            None => Vec::new(),
        };
        SampleWork { render, rect, rows }
    }

    /// A sample covering, on each row from `j_lo` on, the columns given (`None`: no pixel).
    fn rows(j_lo: u32, cols: &[Option<(u16, u16)>]) -> SampleWork {
        let spans: Vec<(u16, u16)> = cols.iter().map(|c| c.unwrap_or((u16::MAX, 0))).collect();
        let covered = cols.iter().flatten();
        let i_lo = covered.clone().map(|c| c.0).min().unwrap();
        let i_hi = covered.map(|c| c.1).max().unwrap();
        let j_hi = j_lo + cols.len() as u32 - 1;
        SampleWork {
            render: 0,
            rect: Some((u32::from(i_lo), u32::from(i_hi), j_lo, j_hi)),
            rows: spans,
        }
    }

    #[test]
    fn a_row_pass_steps_over_what_each_row_and_the_row_above_cover() {
        // a full rectangle: the rectangle pass's (w + 1)(h + 1)
        let full = w(0, Some((3, 12, 4, 8)));
        assert_eq!(row_pass_steps(std::slice::from_ref(&full)), 11 * 6);
        assert_eq!(pass_steps(full.rect), 11 * 6);
        // an L: a 2-wide column on rows 0..=9 and a 20-wide foot on rows 8 and 9. Rows 0..=7
        // step over 2 columns (3 steps each), rows 8 and 9 and the row after over 20 (21 each);
        // the union rectangle's pass takes 21 * 11 = 231
        let column = w(0, Some((0, 1, 0, 9)));
        let foot = w(0, Some((0, 19, 8, 9)));
        let l = [column, foot];
        assert_eq!(row_pass_steps(&l), 8 * 3 + 3 * 21);
        assert_eq!(pass_steps(union(l[0].rect, l[1].rect)), 231);
        // rows 1 and 2 uncovered: row 1 still steps over row 0's columns (the contour of row 0
        // reads it), row 2 takes its one step, rows 3 and 4 as row 0 and 1
        let gap = rows(0, &[Some((0, 4)), None, None, Some((0, 4))]);
        assert_eq!(row_pass_steps(&[gap]), 6 + 6 + 1 + 6 + 6);
        // shifted rows: each row's steps cover its own and the row above's columns
        let slant = rows(2, &[Some((0, 2)), Some((2, 5))]);
        assert_eq!(row_pass_steps(&[slant]), 4 + 7 + 5);
        assert_eq!(row_pass_steps(&[]), 0);
        assert_eq!(row_pass_steps(&[w(9, None)]), 0);
    }

    #[test]
    fn two_z_buffers_overlap_a_round_s_renders_with_the_previous_pass() {
        // render 100, 80, 30 and passes 50, 60, 10: round 2 renders 100..180 while round 1's
        // pass runs 100..150, its pass 180..240; round 3 renders 180..210 into round 1's
        // buffer, free since 150, and passes 240..250
        assert_eq!(overlapped_clocks(&[(100, 50), (80, 60), (30, 10)]), 250);
        // passes longer than renders: the passes follow each other, a render ahead of them
        assert_eq!(overlapped_clocks(&[(10, 100); 3]), 10 + 3 * 100);
        // renders longer: the renders follow each other, the last pass after them
        assert_eq!(overlapped_clocks(&[(100, 10); 3]), 3 * 100 + 10);
        // a third round waits for its buffer: round 1's pass ends at 1,010, so round 3 renders
        // from then, not from 20
        assert_eq!(
            overlapped_clocks(&[(10, 1000), (10, 0), (10, 0)]),
            1010 + 10
        );
        assert_eq!(overlapped_clocks(&[(100, 50)]), 150);
        assert_eq!(overlapped_clocks(&[]), 0);
    }

    #[test]
    fn rounds_take_the_slowest_render_and_the_union_pass() {
        // 2 cores, 3 samples: rounds {a, b} and {c}
        let a = w(100, Some((0, 9, 0, 4))); // 10 x 5 pixels: pass 11 * 6 = 66 steps
        let b = w(300, Some((5, 14, 2, 6))); // 10 x 5: 66 steps
        let c = w(50, None); // empty: no steps
        let work = [a, b, c];
        let f = ClockFloor::of(&work, 2);
        // round 1: slowest 300, union (0..=14) x (0..=6), 15 x 7 pixels: 16 * 8 = 128 steps
        // round 2: 50, nothing to pass
        assert_eq!(f.round_passes, 128);
        assert_eq!(f.rounds, 300 + 128 + 50);
        // packed: (100 + 66 + 300 + 66 + 50) / 2 = 291
        assert_eq!(f.packed, 291);
        // round 1's row pass: rows 0 and 1 step over a's columns 0..=9 (11 steps), rows 2..=5
        // over 0..=14 (rows 2..=4 hold both, row 5 has b's 5..=14 below a's 0..=14: 16 each),
        // row 6 and the row after over b's 5..=14 (11): 108
        assert_eq!(f.row_passes, 300 + 108 + 50);
        // two z-buffers: round 2 renders (50) during round 1's pass (128)
        assert_eq!(f.overlapped, 300 + 128);
        assert_eq!(f.overlapped_row_passes, 300 + 108);
        // renders 450 and own passes 132, at once on each core: 450 / 2
        assert_eq!(f.packed_overlapped, 225);
        // one core: one sample a round, each its own pass
        let one = ClockFloor::of(&work, 1);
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
            ..ClockFloor::default()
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
