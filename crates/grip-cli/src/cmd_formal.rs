//! `grip formal [--config FILE | --rtl DIR] [--depth N] [--induction K] [--bound]
//! [--traces DIR]`: the host interface's protocol properties (AXI4-Lite slave, AXI4-Stream load
//! and trace ports) and the controller's (a start while busy changes nothing; with `--bound`,
//! every run ends within its bound) checked on an emitted accelerator with Yosys and yosys-smtbmc (z3), one line per property:
//! proven, bounded to N clocks, or failed with its counterexample trace (VCD).

use crate::common::say;
use clap::Args;
use grip_hw::flow::formal::{self, bound, restart, Verdict};
use grip_model::InputError;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Args, Debug)]
pub struct FormalArgs {
    /// Accelerator configuration (JSON, as `grip build --config`); the checks emit its Verilog.
    /// Without it and without --rtl, one core, 4 x 4 frames and 8-entry meshes: the host
    /// interface does not depend on the sizes, and the solver's work grows with the cores.
    #[arg(long, value_name = "FILE", conflicts_with = "rtl")]
    pub config: Option<PathBuf>,
    /// Check an emitted design instead: a folder of Verilog (`grip build`'s `rtl/`).
    #[arg(long, value_name = "DIR")]
    pub rtl: Option<PathBuf>,
    /// Clocks of the bounded checks from the initial state.
    #[arg(long, value_name = "N", default_value_t = formal::DEPTH)]
    pub depth: u32,
    /// Depth of the k-induction that proves a property for every clock.
    #[arg(long, value_name = "K", default_value_t = formal::INDUCTION_DEPTH)]
    pub induction: u32,
    /// Also check the controller's bound (every run ends with DONE within a bound of the
    /// configuration): bounded checks as deep as whole runs, several minutes each.
    #[arg(long)]
    pub bound: bool,
    /// Where counterexample traces (one VCD per failed property) are written; created only when
    /// a property fails.
    #[arg(long, value_name = "DIR", default_value = "formal-traces")]
    pub traces: PathBuf,
}

pub fn run(a: FormalArgs) -> Result<ExitCode, InputError> {
    if a.depth == 0 || a.depth > 200 {
        return Err(InputError::new(format!(
            "--depth {}: expected 1..=200 clocks",
            a.depth
        )));
    }
    if a.induction == 0 || a.induction > a.depth {
        return Err(InputError::new(format!(
            "--induction {}: expected 1..=--depth ({})",
            a.induction, a.depth
        )));
    }
    formal::check_tools().map_err(InputError::new)?;
    let work = std::env::temp_dir().join(format!("grip-formal-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&work);
    std::fs::create_dir_all(&work)
        .map_err(|e| InputError::new(format!("{}: {e}", work.display())))?;
    let result = check(&a, &work).and_then(|v| keep_traces(v, &a.traces));
    let _ = std::fs::remove_dir_all(&work);
    let verdicts = result?;
    let mut failed = 0;
    for (label, v) in &verdicts {
        if matches!(v, Verdict::Failed { .. }) {
            failed += 1;
        }
        say(&format!("{label}: {v}"));
    }
    let proven = verdicts
        .iter()
        .filter(|(_, v)| matches!(v, Verdict::Proven { .. }))
        .count();
    say(&format!(
        "formal: {proven} proven, {} bounded, {failed} failed",
        verdicts.len() - proven - failed
    ));
    Ok(if failed == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

fn check(a: &FormalArgs, work: &Path) -> Result<Vec<(&'static str, Verdict)>, InputError> {
    let files = match &a.rtl {
        Some(dir) => crate::cmd_timing::rtl_files(dir)?,
        None => {
            let hw = match &a.config {
                Some(p) => crate::cmd_build::load_config(Some(p))?,
                None => formal::small_config(),
            };
            let rtl = work.join("grip_accelerator.v");
            std::fs::write(&rtl, grip_hw::accelerator::verilog(&hw))
                .map_err(|e| InputError::new(format!("{}: {e}", rtl.display())))?;
            vec![rtl]
        }
    };
    let spinner = indicatif::ProgressBar::new_spinner();
    spinner.enable_steady_tick(std::time::Duration::from_millis(200));
    spinner.set_message("cutting the datapath (Yosys)");
    let paths: Vec<&Path> = files.iter().map(PathBuf::as_path).collect();
    let result = formal::cut_design(&paths, work)
        .and_then(|il| {
            spinner.set_message("wrapping the properties (Yosys)");
            formal::prepare(&il, None, work)
        })
        .and_then(|smt| {
            spinner.set_message(format!(
                "{} properties: induction at {}, bounded to {} clocks (yosys-smtbmc, z3)",
                formal::LABELS.len(),
                a.induction,
                a.depth
            ));
            formal::check(&smt, a.depth, a.induction, &work.join("traces"))
        })
        .and_then(|mut verdicts| {
            spinner.set_message("a start while busy: two copies side by side (Yosys, z3)");
            let smt = restart::prepare(&paths, &work.join("restart"))?;
            let v = restart::check(&smt, a.depth, a.induction, &work.join("traces"))?;
            verdicts.push((restart::LABEL, v));
            if a.bound {
                for (n, c) in bound::CHECKED.iter().enumerate() {
                    let (s, i) = (c.samples, c.iterations);
                    spinner.set_message(format!(
                        "every run ends: {s} sample(s), {i} iteration(s) (Yosys, z3; minutes)"
                    ));
                    let work = work.join(format!("bound-{n}"));
                    let (smt, clocks, depth) = bound::prepare(&paths, c, &work)?;
                    let v = bound::check(&smt, depth, clocks, &work.join("traces"))?;
                    verdicts.push((bound::LABELS[n], v));
                }
            }
            Ok(verdicts)
        });
    spinner.finish_and_clear();
    result.map_err(InputError::new)
}

/// The failed properties' traces copied into `dir` (created only then), the verdicts naming them.
fn keep_traces(
    verdicts: Vec<(&'static str, Verdict)>,
    dir: &Path,
) -> Result<Vec<(&'static str, Verdict)>, InputError> {
    let bad = |e: std::io::Error| InputError::new(format!("--traces '{}': {e}", dir.display()));
    verdicts
        .into_iter()
        .map(|(label, v)| match v {
            Verdict::Failed { step, trace } => {
                std::fs::create_dir_all(dir).map_err(bad)?;
                let kept = dir.join(format!("{label}.vcd"));
                std::fs::copy(&trace, &kept).map_err(bad)?;
                Ok((label, Verdict::Failed { step, trace: kept }))
            }
            v => Ok((label, v)),
        })
        .collect()
}
