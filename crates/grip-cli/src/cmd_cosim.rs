//! `grip cosim BLOCK`: a block's emitted Verilog (or its rust-hdl circuit) on generated cases
//! against the model; the last line is `bit-exact: K/N`, the exit status 0 exactly when K = N.

use clap::Args;
use grip_hw::cosim::{self, Block, Sim};
use grip_model::InputError;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Args, Debug)]
pub struct CosimArgs {
    /// The block: weight, sort, resample, diffuse (the sampling circuits), vertex (the raster
    /// core's vertex unit); raster and accelerator arrive with their circuits.
    #[arg(value_name = "BLOCK")]
    pub block: String,
    /// Mesh (raster and accelerator only).
    #[arg(long, value_name = "OBJ")]
    pub mesh: Option<PathBuf>,
    /// Number of cases (the first few are the block's edge cases, the rest random).
    #[arg(long, value_name = "N", default_value_t = 100)]
    pub cases: usize,
    /// Seed of the case generator.
    #[arg(long, value_name = "S", default_value_t = 1)]
    pub seed: u64,
    /// Frame side (raster and accelerator only).
    #[arg(long, value_name = "N")]
    pub size: Option<u32>,
    /// Simulator: verilator, icarus or rust-hdl.
    #[arg(long, value_name = "SIM", default_value = "verilator")]
    pub sim: String,
    /// Folder for the emitted Verilog, the vectors and the simulator's build (kept). By default
    /// a temporary folder, removed unless a case fails.
    #[arg(long, value_name = "DIR")]
    pub work: Option<PathBuf>,
}

fn parse_block(s: &str) -> Result<Block, InputError> {
    if let Some(b) = Block::ALL.iter().find(|b| b.name() == s) {
        return Ok(*b);
    }
    match s {
        "raster" | "accelerator" => Err(InputError::new(format!(
            "BLOCK {s}: its circuit is not built yet; weight, sort, resample, diffuse and \
             vertex are"
        ))),
        _ => Err(InputError::new(format!(
            "BLOCK {s}: expected raster, weight, sort, resample, diffuse, vertex or accelerator"
        ))),
    }
}

/// Largest --cases: the vectors of every case are held in memory and on disk.
const MAX_CASES: usize = 1_000_000;

pub fn run(a: CosimArgs) -> Result<ExitCode, InputError> {
    let block = parse_block(&a.block)?;
    let sim = Sim::parse(&a.sim).map_err(InputError::new)?;
    if a.cases == 0 || a.cases > MAX_CASES {
        return Err(InputError::new(format!(
            "--cases {}: expected 1..={MAX_CASES}",
            a.cases
        )));
    }
    if a.mesh.is_some() || a.size.is_some() {
        eprintln!(
            "note: --mesh and --size apply to raster and accelerator; {} ignores them",
            block.name()
        );
    }
    let (work, temporary) = match &a.work {
        Some(d) => (d.clone(), false),
        None => (
            std::env::temp_dir().join(format!(
                "grip-cosim-{}-{}",
                block.name(),
                std::process::id()
            )),
            true,
        ),
    };
    crate::common::say(&format!(
        "{}: {} cases from seed {} in {sim}",
        block.name(),
        a.cases,
        a.seed
    ));
    let spinner = indicatif::ProgressBar::new_spinner();
    spinner.set_message(format!("simulating {} in {sim}", block.name()));
    spinner.enable_steady_tick(std::time::Duration::from_millis(200));
    let started = std::time::Instant::now();
    let result = cosim::run(block, a.cases, a.seed, sim, &work);
    spinner.finish_and_clear();
    let out = match result {
        Ok(o) => o,
        Err(e) => {
            // the simulator's own messages are kept in the work folder
            return Err(InputError::new(format!(
                "{}: {} (work folder {})",
                block.name(),
                e.lines().next().unwrap_or(""),
                work.display()
            )));
        }
    };
    let secs = started.elapsed().as_secs_f64();
    crate::common::say(&format!(
        "cycles: {} ({:.1} per case), {secs:.1} s",
        out.cycles,
        out.cycles as f64 / out.cases as f64
    ));
    if let Some(m) = &out.mismatch {
        crate::common::say(m);
        crate::common::say(&format!("work folder kept: {}", work.display()));
    } else if temporary {
        let _ = std::fs::remove_dir_all(&work);
    } else if sim != Sim::RustHdl {
        crate::common::say(&format!("work folder: {}", work.display()));
    }
    crate::common::say(&format!("bit-exact: {}/{}", out.passed, out.cases));
    Ok(if out.bit_exact() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}
