//! `grip timing --rtl DIR [--top NAME] [--period NS] [--report FILE]`: the static timing
//! estimate of an emitted design (Yosys `synth_xilinx -family xcup -flatten`, then
//! `grip_hw::flow::timing`); prints one line, `timing: worst slack S ns at F MHz (estimate) ->
//! meets|fails`, and with `--report` writes the worst paths and the slack histogram.

use crate::common::say;
use clap::Args;
use grip_hw::accelerator::TOP;
use grip_hw::flow::timing::{self, report};
use grip_model::InputError;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Args, Debug)]
pub struct TimingArgs {
    /// Folder of the design's Verilog: the files of its `files.f`, or every `*.v` in it (for
    /// example `hdl-out/rtl`).
    #[arg(long, value_name = "DIR")]
    pub rtl: PathBuf,
    /// Top module.
    #[arg(long, value_name = "NAME", default_value = TOP)]
    pub top: String,
    /// Clock period, ns.
    #[arg(long, value_name = "NS", default_value_t = timing::PERIOD_NS)]
    pub period: f64,
    /// Also write the report (worst paths, slack histogram) as Markdown to this file.
    #[arg(long, value_name = "FILE")]
    pub report: Option<PathBuf>,
}

/// The Verilog files of `dir`: its `files.f` if it has one, else every `*.v`.
pub fn rtl_files(dir: &Path) -> Result<Vec<PathBuf>, InputError> {
    let bad = |e: std::io::Error| InputError::new(format!("--rtl '{}': {e}", dir.display()));
    let list = dir.join("files.f");
    let files: Vec<PathBuf> = if list.is_file() {
        std::fs::read_to_string(&list)
            .map_err(bad)?
            .lines()
            .map(str::trim)
            .filter(|l| !l.is_empty() && !l.starts_with("//"))
            .map(|l| dir.join(l))
            .collect()
    } else {
        let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
            .map_err(bad)?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "v"))
            .collect();
        v.sort();
        v
    };
    if files.is_empty() {
        return Err(InputError::new(format!(
            "--rtl '{}': no Verilog files (*.v or files.f)",
            dir.display()
        )));
    }
    if let Some(missing) = files.iter().find(|f| !f.is_file()) {
        return Err(InputError::new(format!(
            "--rtl '{}': files.f names '{}', which does not exist",
            dir.display(),
            missing.display()
        )));
    }
    Ok(files)
}

pub fn run(a: TimingArgs) -> Result<ExitCode, InputError> {
    if !(a.period.is_finite() && a.period > 0.0) {
        return Err(InputError::new(format!(
            "--period {}: expected a positive number of ns",
            a.period
        )));
    }
    let files = rtl_files(&a.rtl)?;
    let work = std::env::temp_dir().join(format!("grip-timing-{}", std::process::id()));
    let spinner = indicatif::ProgressBar::new_spinner();
    spinner.set_message(format!("{} through Yosys", a.top));
    spinner.enable_steady_tick(std::time::Duration::from_millis(200));
    let paths: Vec<&Path> = files.iter().map(PathBuf::as_path).collect();
    let json = timing::synthesise(&paths, &a.top, &work);
    spinner.finish_and_clear();
    let _ = std::fs::remove_dir_all(&work);
    let analysis = json
        .and_then(|j| timing::estimate(&j, &a.top, a.period))
        .map_err(InputError::new)?;
    if let Some(path) = &a.report {
        let text = format!(
            "# Timing estimate of {}\n\n{}",
            a.top,
            report::markdown(&a.top, &analysis, 20)
        );
        std::fs::write(path, text)
            .map_err(|e| InputError::new(format!("--report '{}': {e}", path.display())))?;
    }
    say(&report::verdict(&analysis));
    Ok(ExitCode::SUCCESS)
}
