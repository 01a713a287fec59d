//! The clock floors of `grip report` (`cosim::schedule`) over a whole detection: for each of the
//! 15 YCB classes, the detection `grip report` simulates (`job_for_mesh`, 0.5-0.8 m, seed 1 + k,
//! tau out of reach), run by the model for every iteration, and each iteration's floors on
//! `cores` cores. `grip report` simulates 2 iterations and takes their mean; this shows whether
//! the later iterations of a 30-iteration detection cost the same.
//!
//! Run: `cargo run --release -p grip-hw --example clock_floors [cores] [iterations] [classes]`
//! (defaults 29, 30, all; classes as in `grip report --models`).

use grip_hw::cosim::accelerator::job_for_mesh;
use grip_hw::cosim::schedule::ClockFloor;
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
        "| class | iteration 1 | iteration 2 | mean of 1-2 | mean of 3-{iterations} | mean of all | passes, mean of all | packed, mean of all |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    for m in models {
        let k = MODELS.iter().position(|x| x.name == m.name).unwrap();
        let mut job = job_for_mesh(&m.mesh(), 200, 620, iterations, 1 + k as u64, (0.5, 0.8))
            .expect("the YCB models fit");
        job.cfg.tau_q16 = 0x1FFFF;
        let est = job.expected();
        let floors = job.iteration_floors(&est, cores);
        let mean = |f: &[ClockFloor], g: fn(&ClockFloor) -> u64| {
            f.iter().map(g).sum::<u64>() as f64 / f.len().max(1) as f64
        };
        let n = floors.len();
        println!(
            "| {} | {} | {} | {:.0} | {:.0} | {:.0} | {:.0} | {:.0} |",
            m.name,
            floors[0].rounds,
            floors.get(1).map_or(0, |f| f.rounds),
            mean(&floors[..n.min(2)], |f| f.rounds),
            mean(&floors[n.min(2)..], |f| f.rounds),
            mean(&floors, |f| f.rounds),
            mean(&floors, |f| f.round_passes),
            mean(&floors, |f| f.packed),
        );
    }
}
