//! The whole accelerator against the model's estimator: every trace word (pose, weight, index,
//! iteration of every scored sample), the iteration count, the convergence flag and the best pose
//! and weight. rust-hdl simulation and the emitted Verilog in Verilator and Icarus on small
//! configurations; lint.

mod common;

use common::{small_hw, small_job};
use grip_hw::accelerator::cosim::{self as acc, Design, Job};
use grip_hw::accelerator::schedule::{detection_clocks, launch_order, ClockFloor};
use grip_hw::accelerator::top::AcceleratorConfig;
use grip_hw::verify::testkit::work_dir;
use grip_hw::verify::Sim;
use grip_model::likelihood::Likelihood;
use grip_model::sampling::StallRule;
use std::path::{Path, PathBuf};

fn tmp(name: &str) -> PathBuf {
    work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), name)
}

/// Whether some iteration of the model's run of `job` launches out of sample order.
fn launches_out_of_order(job: &Job) -> bool {
    job.expected()
        .trace
        .iter()
        .any(|it| launch_order(&it.poses, true) != (0..it.poses.len()).collect::<Vec<_>>())
}

#[test]
fn rust_hdl_simulation_matches_the_model() {
    let job = small_job(5, 3, 11);
    let e = job.expected();
    assert!(e.iterations >= 2, "{e:?}");
    assert!(job.launch_ordered && launches_out_of_order(&job));
    let checks = acc::checks(&job.program());
    assert_eq!(checks, 5 * e.iterations as usize + 9);
    let out = acc::run(&small_hw(2), &[job], Sim::RustHdl, &tmp("acc_rust_hdl")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
    assert_eq!(out.cases, checks);
    eprintln!("{out:?} {e:?}");
}

/// LAUNCH_ORDER 0: every iteration launched, weighed and traced in sample order, with the same
/// results as in launch-key order.
#[test]
fn sample_order_runs_like_the_model_too() {
    let mut job = small_job(5, 3, 11);
    job.launch_ordered = false;
    let out = acc::run(&small_hw(2), &[job], Sim::RustHdl, &tmp("acc_sample_order")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

/// Equal weights: with an empty observation every sample scores the same, so the best pose is
/// the model's lowest index of the first iteration, which the launch order does not launch
/// first: the controller's tie rule (an equal weight of a lower index in the same iteration
/// wins) must find it.
#[test]
fn equal_weights_keep_the_lowest_index_whatever_the_launch_order() {
    let mut job = small_job(5, 2, 11);
    job.obs.depth.iter_mut().for_each(|d| *d = 0);
    job.obs.edges.iter_mut().for_each(|e| *e = false);
    let e = job.expected();
    let first = &e.trace[0];
    assert!(
        first.weights.iter().all(|&w| w == first.weights[0]),
        "{e:?}"
    );
    assert_eq!(e.best, first.poses[0]);
    assert_ne!(launch_order(&first.poses, true)[0], 0);
    let out = acc::run(&small_hw(2), &[job], Sim::RustHdl, &tmp("acc_ties")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

/// A job whose best weight stalls: M = 3, up to 5 iterations, and a stall rule of patience 2
/// whose minimum gain (5,000) the second iteration's rise of the best (4,872) does not beat, so
/// that the run stops after 3 iterations; without the gain it would stop after 4.
fn stalling_job() -> Job {
    let mut job = small_job(3, 5, 32);
    job.cfg.stall = StallRule {
        patience: 2,
        min_gain_q16: 5_000,
    };
    let e = job.expected();
    assert_eq!(
        (e.iterations, e.stalled, e.converged),
        (3, true, false),
        "{e:?}"
    );
    let mut no_gain = job.clone();
    no_gain.cfg.stall.min_gain_q16 = 0;
    assert_eq!(no_gain.expected().iterations, 4);
    job
}

/// `job` by the occlusion rule behind a bar (`acc::with_occluder`), whose weights are not the
/// paper's rule's against the same observation.
fn occluded_job(job: Job) -> Job {
    let job = acc::with_occluder(job);
    let mut paper = job.clone();
    let weights = |j: &Job| -> Vec<u32> {
        j.expected()
            .trace
            .iter()
            .flat_map(|it| it.weights.clone())
            .collect()
    };
    paper.cfg.score.likelihood = Likelihood::Paper;
    assert_ne!(
        weights(&job),
        weights(&paper),
        "the bar changes the weights"
    );
    job
}

/// The stall rule on chip: the run stops after the model's iterations with STATUS's stalled
/// bit, every trace word and the best pose as the model's.
#[test]
fn a_stalled_run_stops_where_the_model_does() {
    let job = stalling_job();
    let out = acc::run(&small_hw(2), &[job], Sim::RustHdl, &tmp("acc_stalled")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

/// The floors `grip report` prints are floors: the rounds' renders and union passes fit in the
/// clocks the accelerator's CYCLES register counts for the same run, and no schedule beats the
/// evenly packed work.
#[test]
fn the_clock_floors_are_below_the_simulated_clocks() {
    let hw = small_hw(2);
    let jobs = [small_job(5, 3, 11), small_job(7, 2, 13)];
    // in Verilator: the schedule is the subject here, and the rust-hdl runs above are slow
    let rtl = acc::estimate(&hw, &jobs, Sim::Verilator, &tmp("acc_floor")).unwrap();
    for (job, r) in jobs.iter().zip(&rtl) {
        let e = job.expected();
        assert_eq!(r.iterations, e.iterations);
        let f = job.iteration_floors(&e, hw.cores);
        eprintln!("{f:?}, CYCLES {}", r.cycles);
        let sum = |g: fn(&ClockFloor) -> u64| f.iter().map(g).sum::<u64>();
        let (rounds, passes, packed) = (
            sum(|x| x.rounds),
            sum(|x| x.round_passes),
            sum(|x| x.packed),
        );
        assert!(packed > 0 && packed <= rounds, "{f:?}");
        assert!(passes < rounds, "{f:?}");
        assert!(rounds <= r.cycles, "{f:?} above CYCLES {}", r.cycles);
    }
}

/// `grip report`'s projection of a detection's later iterations (each its rounds floor plus the
/// simulated iterations' mean excess) against simulating them: a 2-iteration run projected to 6
/// iterations lands near the 6-iteration run's CYCLES.
#[test]
fn the_projected_detection_is_near_the_simulated_one() {
    let hw = small_hw(2);
    let short = small_job(7, 2, 14);
    let long = small_job(7, 6, 14);
    let rtl = acc::estimate(
        &hw,
        &[short, long.clone()],
        Sim::Verilator,
        &tmp("acc_project"),
    )
    .unwrap();
    let e = long.expected();
    assert_eq!((rtl[0].iterations, rtl[1].iterations), (2, 6), "{e:?}");
    let floors = long.iteration_floors(&e, hw.cores);
    let resample = long.resample_clocks(&e);
    let projected = detection_clocks(rtl[0].cycles, 2, &floors, &resample, long.once_clocks(), 6);
    let simulated = rtl[1].cycles as f64;
    eprintln!(
        "projected {projected}, simulated {simulated}, floors {floors:?}, resampling {resample:?}"
    );
    assert!(
        (projected - simulated).abs() <= 0.05 * simulated,
        "projected {projected} vs simulated {simulated}"
    );
}

#[test]
fn a_corrupted_expectation_is_reported_where_it_is() {
    let hw = small_hw(2);
    let job = small_job(4, 2, 12);
    let mut ops = job.program();
    let traces: Vec<usize> = (0..ops.len())
        .filter(|&k| matches!(ops[k], acc::Op::Trace(..)))
        .collect();
    assert_eq!(traces.len(), 4 * job.expected().iterations as usize);
    // the third word's weight lane, one bit flipped
    if let acc::Op::Trace(w, _) = &mut ops[traces[2]] {
        w[6] ^= 1;
    }
    let out = acc::run_rust_hdl(&hw, &ops);
    assert_eq!(out.passed, 2, "{out:?}");
    assert!(
        out.mismatch.as_deref().unwrap().contains("trace word 2"),
        "{out:?}"
    );
    // and a wrong best weight is caught by the register check
    let mut ops = job.program();
    let last = ops.len() - 1;
    if let acc::Op::Expect(_, v) = &mut ops[last] {
        *v ^= 0x100;
    }
    let out = acc::run_rust_hdl(&hw, &ops);
    assert_eq!(out.passed, acc::checks(&ops) - 1, "{out:?}");
    assert!(
        out.mismatch.as_deref().unwrap().contains("BEST_WEIGHT"),
        "{out:?}"
    );
}

#[test]
fn verilator_runs_the_emitted_accelerator_like_the_model() {
    let hw = small_hw(3);
    // the second detection resamples in proportion to the weights (sharpness 0, the paper's
    // draw), which changes its second iteration's samples
    let mut paper = small_job(4, 2, 24);
    paper.cfg.sharpness = 0;
    let sharp = small_job(4, 2, 24);
    assert_ne!(paper.expected().trace[1], sharp.expected().trace[1]);
    let jobs = [
        small_job(7, 3, 20),
        paper,
        stalling_job(),
        occluded_job(small_job(4, 2, 21)),
    ];
    assert!(jobs.iter().all(launches_out_of_order));
    // through the block-design wrapper `grip build` ships, and its AXI ports
    assert_bit_exact_through_block_design(&hw, &jobs, "acc_verilator");
}

/// The jobs through the block-design wrapper of `hw` in Verilator: every check passes, and the
/// bench made exactly the jobs' checks. Returns how many.
fn assert_bit_exact_through_block_design(hw: &AcceleratorConfig, jobs: &[Job], dir: &str) -> usize {
    let out =
        acc::run_through_block_design(hw, jobs, Sim::Verilator, &tmp(dir), &mut |_| {}).unwrap();
    assert!(out.bit_exact(), "{out:?}");
    let checks: usize = jobs.iter().map(|j| acc::checks(&j.program())).sum();
    assert_eq!(out.cases, checks);
    eprintln!("{out:?}");
    checks
}

/// The occlusion rule, in rust-hdl and in Icarus (Verilator: above).
#[test]
fn the_occlusion_rule_runs_like_the_model_in_rust_hdl_and_icarus() {
    let job = occluded_job(small_job(3, 2, 33));
    for (sim, dir) in [
        (Sim::RustHdl, "acc_occl_rust_hdl"),
        (Sim::Icarus, "acc_occl_icarus"),
    ] {
        let out = acc::run(&small_hw(2), std::slice::from_ref(&job), sim, &tmp(dir)).unwrap();
        assert!(out.bit_exact(), "{sim:?}: {out:?}");
    }
}

#[test]
fn icarus_runs_the_emitted_accelerator_like_the_model() {
    let job = small_job(3, 2, 32);
    assert!(launches_out_of_order(&job));
    let out = acc::run(&small_hw(2), &[job], Sim::Icarus, &tmp("acc_icarus")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
}

/// Runs cut short by an abort and by `aresetn`, early and late in a run, leave nothing behind:
/// with only the start poses loaded again, the run after them is bit-exact; and no AXI channel
/// is valid or ready while `aresetn` is low. Verilator (through the block-design wrapper) cuts
/// at twelve points through the run (the render, the passes, the weighing, the sort and the
/// resampling each get some), Icarus and rust-hdl, slower, at three: one test per simulator, so
/// that they run side by side.
fn cut_short_runs_leave_nothing_behind(sim: Sim, design: Design, dense: bool, dir: &str) {
    let hw = small_hw(2);
    let job = small_job(5, 3, 11);
    let whole = acc::run(
        &hw,
        std::slice::from_ref(&job),
        Sim::Verilator,
        &tmp(&format!("{dir}_whole")),
    )
    .unwrap();
    assert!(whole.bit_exact(), "{whole:?}");
    // the cut-short runs start from other poses (the cloud turned by about 50 and 20 degrees),
    // so that what they leave behind differs from what the whole run draws
    let mut other = job.clone();
    for p in &mut other.start {
        p.rpy[1] = p.rpy[1].wrapping_add(3600);
        p.rpy[2] = p.rpy[2].wrapping_add(9000);
    }
    let c = whole.cycles as u32;
    let cuts: Vec<u32> = if dense {
        (1..=12).map(|k| c * k / 13).collect()
    } else {
        vec![c / 13, 6 * c / 13, 11 * c / 13]
    };
    let ops = job.interrupted_program(&other, &cuts);
    let checks = acc::checks(&ops);
    assert_eq!(checks, acc::checks(&job.program()) + cuts.len());
    let out = acc::run_ops(&hw, &ops, design, sim, &tmp(dir)).unwrap();
    assert!(out.bit_exact(), "{sim:?}: {out:?}");
    assert_eq!(out.cases, checks, "{sim:?}");
}

#[test]
fn a_run_cut_short_leaves_nothing_behind_in_verilator_through_the_block_design() {
    cut_short_runs_leave_nothing_behind(
        Sim::Verilator,
        Design::BlockDesign,
        true,
        "acc_cut_verilator",
    );
}

#[test]
fn a_run_cut_short_leaves_nothing_behind_in_icarus() {
    cut_short_runs_leave_nothing_behind(Sim::Icarus, Design::Accelerator, false, "acc_cut_icarus");
}

#[test]
fn a_run_cut_short_leaves_nothing_behind_in_rust_hdl() {
    cut_short_runs_leave_nothing_behind(
        Sim::RustHdl,
        Design::Accelerator,
        false,
        "acc_cut_rust_hdl",
    );
}

/// Module names free of `$`, one `grip_raster_core` for all cores, and `verilator --lint-only
/// -Wall` clean with the explained waivers of the accelerator and of its blocks (re-targeted at
/// the accelerator's file).
#[test]
fn emitted_accelerator_is_named_and_lint_clean() {
    let dir = tmp("acc_lint");
    let v = grip_hw::accelerator::verilog(&small_hw(3));
    let modules: Vec<&str> = v.lines().filter(|l| l.starts_with("module ")).collect();
    for m in &modules {
        // the module's name, before its ports (a `Vec` of ports is emitted as `name$0`, ...)
        let name = m.split('(').next().unwrap_or(m);
        assert!(
            !name.contains('$') && name.starts_with("module grip_"),
            "{m}"
        );
    }
    assert_eq!(
        modules
            .iter()
            .filter(|m| m.starts_with("module grip_raster_core("))
            .count(),
        1
    );
    assert_eq!(v.matches("grip_raster_core cores$").count(), 3);
    let rtl = grip_hw::verify::testkit::write_rtl(&dir, grip_hw::accelerator::TOP, &v);
    let vlt = dir.join("waivers.vlt");
    std::fs::write(
        &vlt,
        grip_hw::verify::testkit::accelerator_waivers("grip_accelerator.v"),
    )
    .unwrap();
    let out = grip_hw::verify::testkit::run(
        std::process::Command::new("verilator")
            .args([
                "--lint-only",
                "-Wall",
                "--top-module",
                grip_hw::accelerator::TOP,
            ])
            .arg(&vlt)
            .arg(&rtl),
    );
    assert!(!out.contains("%Warning"), "{out}");
}

/// Full tier (`scripts/test.sh --full`): the shipped configuration.
#[cfg(feature = "full-tier")]
mod full_tier {
    use super::*;
    use grip_model::ycb::MODELS;

    /// `grip build`'s default configuration (10 cores, 200 x 200 frames, 4,096 vertices and
    /// triangles) through its block-design wrapper in Verilator: one whole detection of each
    /// table-1 class at the paper's 620 samples for 2 iterations (no early stop), every trace
    /// word and result register against the model.
    #[test]
    fn the_shipped_configuration_runs_a_detection_per_table_1_class_bit_exact() {
        let hw = AcceleratorConfig::default();
        let table_1 = [
            "003_cracker_box",
            "005_tomato_soup_can",
            "006_mustard_bottle",
            "010_potted_meat_can",
            "011_banana",
        ];
        let jobs: Vec<Job> = table_1
            .iter()
            .map(|name| {
                // seeded as `grip report` seeds a class: by its place among the 15
                let k = MODELS.iter().position(|m| m.name == *name).unwrap();
                let mesh = MODELS[k].mesh();
                let mut job =
                    acc::job_for_mesh(&mesh, 200, 620, 2, 1 + k as u64, (0.5, 0.8)).unwrap();
                job.cfg.tau_q16 = 0x1FFFF;
                assert_eq!(job.expected().iterations, 2, "{name}");
                job
            })
            .collect();
        let checks = assert_bit_exact_through_block_design(&hw, &jobs, "acc_shipped");
        // 620 samples traced in each of the 2 iterations of the 5 detections, and the registers
        assert!(checks > 5 * 2 * 620, "{checks}");
    }
}
