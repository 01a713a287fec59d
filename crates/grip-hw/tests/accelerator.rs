//! The whole accelerator against the model's estimator: every trace word (pose, weight, index,
//! iteration of every scored sample), the iteration count, the convergence flag and the best pose
//! and weight. rust-hdl simulation and the emitted Verilog in Verilator and Icarus on small
//! configurations; lint.

use grip_hw::accelerator::top::AcceleratorConfig;
use grip_hw::cosim::accelerator::{self as acc, Job};
use grip_hw::cosim::Sim;
use grip_hw::testkit::work_dir;
use grip_model::shapes::ellipsoid;
use std::path::{Path, PathBuf};

fn tmp(name: &str) -> PathBuf {
    work_dir(Path::new(env!("CARGO_TARGET_TMPDIR")), name)
}

fn small_hw(cores: usize) -> AcceleratorConfig {
    AcceleratorConfig {
        cores,
        max_size: 24,
        max_vertices: 256,
        max_triangles: 512,
    }
}

fn small_job(samples: usize, iterations: u32, seed: u64) -> Job {
    let mesh = ellipsoid([0.02, 0.015, 0.01], 12, 8);
    acc::job_for_mesh(&mesh, 24, samples, iterations, seed, (1.0, 1.5)).unwrap()
}

#[test]
fn rust_hdl_simulation_matches_the_model() {
    let job = small_job(5, 3, 11);
    let e = job.expected();
    assert!(e.iterations >= 2, "{e:?}");
    let checks = acc::checks(&job.program());
    assert_eq!(checks, 5 * e.iterations as usize + 9);
    let out = acc::run(&small_hw(2), &[job], Sim::RustHdl, &tmp("acc_rust_hdl")).unwrap();
    assert!(out.bit_exact(), "{out:?}");
    assert_eq!(out.cases, checks);
    eprintln!("{out:?} {e:?}");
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
    assert!(out.mismatch.as_deref().unwrap().contains("trace word 2"), "{out:?}");
    // and a wrong best weight is caught by the register check
    let mut ops = job.program();
    let last = ops.len() - 1;
    if let acc::Op::Expect(_, v) = &mut ops[last] {
        *v ^= 0x100;
    }
    let out = acc::run_rust_hdl(&hw, &ops);
    assert_eq!(out.passed, acc::checks(&ops) - 1, "{out:?}");
    assert!(out.mismatch.as_deref().unwrap().contains("BEST_WEIGHT"), "{out:?}");
}
