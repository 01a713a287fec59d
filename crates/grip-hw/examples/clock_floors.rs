//! The clock floors of `grip report` (`accelerator::schedule`) over a whole detection: for each of the
//! 15 YCB classes, the detection `grip report` simulates (`job_for_mesh`, 0.5-0.8 m, seed 1 + k,
//! tau out of reach), run by the model for every iteration, and each iteration's floors on
//! `cores` cores, with the samples launched in sample order (LAUNCH_ORDER 0). `grip report`
//! simulates 2 iterations and projects the rest from these floors; this shows how the later
//! iterations differ from the first two, and what the rounds cost in other launch orders: grouped
//! by parent (the parents are replayed from the model's streams and checked against its
//! children), by the rendered boxes (an oracle), by the projected centres, and by the hardware's
//! launch key (LAUNCH_ORDER 1, `schedule::launch_key`) at cell sizes 2^5 .. 2^10 / 256 mm (the
//! hardware's is 2^9: 2 mm).
//!
//! Run: `cargo run --release -p grip-hw --example clock_floors [cores] [iterations] [classes]`
//! (defaults 29, 30, all; classes as in `grip report --models`).

use grip_hw::accelerator::cosim::job_for_mesh;
use grip_hw::accelerator::schedule::{
    launch_key, replay_draws, sample_work, ClockFloor, SampleWork,
};
use grip_model::rng::HwRng;
use grip_model::sampling::{diffuse_q, draw_noise, sigmas_at};
use grip_model::ycb::{find, MODELS};

fn main() {
    let mut args = std::env::args().skip(1);
    let cores: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(29);
    let iterations: u32 = args.next().and_then(|s| s.parse().ok()).unwrap_or(30);
    let models: Vec<_> = match args.next() {
        Some(list) => list
            .split(',')
            .map(|k| find(k.trim()).unwrap_or_else(|| panic!("unknown class {k}")))
            .collect(),
        None => MODELS.iter().collect(),
    };
    println!(
        "{cores} cores, M = 620, {iterations} iterations; rounds floor in clocks per iteration"
    );
    println!(
        "| class | iteration 1 | iteration 2 | mean of 1-2 | mean of 3-{iterations} | mean of all | passes, mean of all | packed, mean of all | siblings together: mean of all | their passes | by box (oracle): mean of all | their passes | by projected centre: mean of all | their passes |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for m in models {
        let k = MODELS.iter().position(|x| x.name == m.name).unwrap();
        let mut job = job_for_mesh(&m.mesh(), 200, 620, iterations, 1 + k as u64, (0.5, 0.8))
            .expect("the YCB models fit");
        job.cfg.tau_q16 = 0x1FFFF;
        let est = job.expected();
        let works: Vec<Vec<SampleWork>> = est
            .trace
            .iter()
            .map(|it| sample_work(&job.mesh, job.cam, &job.frame, &job.cfg, &it.poses))
            .collect();
        let floors: Vec<ClockFloor> = works.iter().map(|w| ClockFloor::of(w, cores)).collect();
        // what if: each resampled iteration's slots launched grouped by parent (stable), the
        // parents replayed from the model's resampling stream
        let draws = replay_draws(&est, &job.cfg, job.seed);
        let mut noise = HwRng::new(job.seed);
        let mut grouped = vec![floors[0]];
        for (t, work_t) in works.iter().enumerate().skip(1) {
            let sigma = sigmas_at(&job.cfg, t as u32 - 1);
            let parents: Vec<u32> = draws[t - 1].iter().map(|&(p, _)| p).collect();
            for (s, &p) in parents.iter().enumerate() {
                // the replay is the model's: the child is its parent diffused
                let child = diffuse_q(
                    &est.trace[t - 1].poses[p as usize],
                    &draw_noise(&mut noise),
                    &sigma,
                );
                assert_eq!(child, est.trace[t].poses[s], "iteration {t}, slot {s}");
            }
            grouped.push(floor_by_key(work_t, cores, |s| parents[s]));
        }
        // what if, an oracle: every iteration's slots launched in Morton order of their rendered
        // boxes' centres (a bound on what ordering the rounds by where they land could save)
        let by_box: Vec<ClockFloor> = works
            .iter()
            .map(|w| {
                let mut w = w.clone();
                w.sort_by_key(|x| {
                    x.rect
                        .map_or(0, |(a, b, c, d)| morton((a + b) / 2, (c + d) / 2))
                });
                ClockFloor::of(&w, cores)
            })
            .collect();
        // what if: every iteration's slots launched in Morton order of their poses' projected
        // centres (tx / tz, ty / tz), known before rendering
        let by_centre: Vec<ClockFloor> = works
            .iter()
            .zip(&est.trace)
            .map(|(w, it)| {
                floor_by_key(w, cores, |s| {
                    let t = it.poses[s].t;
                    let z = f64::from(t[2].max(1));
                    let q = |x: i32| (f64::from(x) / z * 1024.0 + 1024.0).clamp(0.0, 2047.0) as u32;
                    morton(q(t[0]), q(t[1]))
                })
            })
            .collect();
        // what if: launched by the hardware's launch key (Morton code of tx, ty, no division)
        let by_key: Vec<Vec<ClockFloor>> = (5..=10)
            .map(|shift| {
                works
                    .iter()
                    .zip(&est.trace)
                    .map(|(w, it)| floor_by_key(w, cores, |s| launch_key(&it.poses[s], shift)))
                    .collect()
            })
            .collect();
        let mean = |f: &[ClockFloor], g: fn(&ClockFloor) -> u64| {
            f.iter().map(g).sum::<u64>() as f64 / f.len().max(1) as f64
        };
        let n = floors.len();
        println!(
            "| {} | {} | {} | {:.0} | {:.0} | {:.0} | {:.0} | {:.0} | {:.0} | {:.0} | {:.0} | {:.0} | {:.0} | {:.0} |",
            m.name,
            floors[0].rounds,
            floors.get(1).map_or(0, |f| f.rounds),
            mean(&floors[..n.min(2)], |f| f.rounds),
            mean(&floors[n.min(2)..], |f| f.rounds),
            mean(&floors, |f| f.rounds),
            mean(&floors, |f| f.round_passes),
            mean(&floors, |f| f.packed),
            mean(&grouped, |f| f.rounds),
            mean(&grouped, |f| f.round_passes),
            mean(&by_box, |f| f.rounds),
            mean(&by_box, |f| f.round_passes),
            mean(&by_centre, |f| f.rounds),
            mean(&by_centre, |f| f.round_passes),
        );
        let keyed: Vec<String> = by_key
            .iter()
            .map(|f| format!("{:.0}", mean(f, |f| f.rounds)))
            .collect();
        println!(
            "  {}: by launch key, shift 5..=10 (hardware 9): mean of all {}",
            m.name,
            keyed.join(" | ")
        );
    }
}

/// The floors of `work` launched in ascending `key` of the sample index (stable: equal keys by
/// index).
fn floor_by_key<K: Ord>(work: &[SampleWork], cores: usize, key: impl Fn(usize) -> K) -> ClockFloor {
    let mut order: Vec<usize> = (0..work.len()).collect();
    order.sort_by_key(|&s| key(s));
    let w: Vec<SampleWork> = order.iter().map(|&s| work[s].clone()).collect();
    ClockFloor::of(&w, cores)
}

/// Interleaved bits of two 11-bit pixel coordinates.
fn morton(i: u32, j: u32) -> u64 {
    (0..11).fold(0, |k, b| {
        k | (u64::from((i >> b) & 1) << (2 * b)) | (u64::from((j >> b) & 1) << (2 * b + 1))
    })
}
