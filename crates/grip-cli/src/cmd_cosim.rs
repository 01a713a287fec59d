//! `grip cosim BLOCK`: a block's emitted Verilog (or its rust-hdl circuit) on generated cases
//! against the model; the last line is `bit-exact: K/N`, the exit status 0 exactly when K = N.

use clap::Args;
use grip_hw::accelerator::top::AcceleratorConfig;
use grip_hw::verify::{self, Block, Sim};
use grip_hw::{accelerator, raster_core};
use grip_model::{InputError, Likelihood};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Args, Debug)]
pub struct CosimArgs {
    /// The block: accelerator (the whole estimator on chip; needs --mesh), raster_core (needs
    /// --mesh), its stages pose_unit (and its sincos), vertex_unit (and its camera_point and
    /// reciprocal), triangle_setup, traversal, depth_divider and depth_buffer, the sampling
    /// circuits weight_unit, sorter, draw_weight, resampler, diffuser (and its random stream
    /// gaussian_rng), and the controller's annealer, stall_watch, best_pose, load_decoder and
    /// reset_hold, and the AXI registers axi_registers. The older names (raster, pose, vertex, setup, traverse, zbuffer, weight, sort,
    /// draw, resample, diffuse) are still accepted.
    #[arg(value_name = "BLOCK", required_unless_present = "list")]
    pub block: Option<String>,
    /// Print the block names, one per line, and exit.
    #[arg(long, conflicts_with = "block")]
    pub list: bool,
    /// Flip one bit of one expected word in the vectors (Verilator or Icarus): shows that the
    /// bench can fail. The bench must report the mismatch at that case, the last line is
    /// `bit-exact: K/N` with K < N, and the exit status is non-zero.
    #[arg(long)]
    pub corrupt: bool,
    /// Mesh (raster_core and accelerator only), Wavefront OBJ.
    #[arg(long, value_name = "OBJ")]
    pub mesh: Option<PathBuf>,
    /// Units of the OBJ's numbers: m or mm.
    #[arg(long, value_name = "UNITS", default_value = "m")]
    pub mesh_units: String,
    /// Number of cases (the first few are the block's edge cases, the rest random); for the
    /// accelerator, detections, each a whole estimate. Default 100 (accelerator: 2).
    #[arg(long, value_name = "N")]
    pub cases: Option<usize>,
    /// Accelerator only: raster cores (default 2).
    #[arg(long, value_name = "N", conflicts_with = "config")]
    pub cores: Option<usize>,
    /// Accelerator only: a `grip build` configuration (JSON, as `grip build --config` takes
    /// it). The accelerator of that build runs through its block-design wrapper
    /// `grip_accelerator_bd` and AXI ports, at the configuration's frame side.
    #[arg(long, value_name = "FILE", conflicts_with = "size")]
    pub config: Option<PathBuf>,
    /// Accelerator only: samples per iteration M (the paper's 620 is the full configuration).
    #[arg(long, value_name = "M", default_value_t = 16)]
    pub samples: usize,
    /// Accelerator only: iteration limit.
    #[arg(long, value_name = "K", default_value_t = 4)]
    pub iterations: u32,
    /// Seed of the case generator.
    #[arg(long, value_name = "S", default_value_t = 1)]
    pub seed: u64,
    /// Frame side (raster and accelerator only; default 200, at most 256).
    #[arg(long, value_name = "N")]
    pub size: Option<u32>,
    /// raster_core and accelerator only: the likelihood rule the cases are scored by, `paper`
    /// (eq. 5) or `occlusion` (EPSILON bit 16 set). With `occlusion` every case's observation
    /// has a bar 0.3 m from the camera across the middle of the frame, in front of the object,
    /// so that the rule has pixels to leave out.
    #[arg(long, value_name = "RULE", default_value = "paper")]
    pub likelihood: String,
    /// Simulator: verilator, icarus or rust-hdl.
    #[arg(long, value_name = "SIM", default_value = "verilator")]
    pub sim: String,
    /// Folder for the emitted Verilog, the vectors and the simulator's build (kept). By default
    /// a temporary folder, removed unless a case fails.
    #[arg(long, value_name = "DIR")]
    pub work: Option<PathBuf>,
}

/// A block of [`Block`] or the whole raster core.
enum Target {
    Stage(Block),
    Raster,
    Accelerator,
}

fn parse_block(s: &str) -> Result<Target, InputError> {
    if let Some(b) = Block::by_name(s) {
        return Ok(Target::Stage(b));
    }
    match s {
        verify::RASTER_CORE | verify::RASTER_CORE_ALIAS => Ok(Target::Raster),
        verify::ACCELERATOR => Ok(Target::Accelerator),
        _ => Err(InputError::new(format!(
            "BLOCK {s}: expected one of {} (grip cosim --list)",
            verify::targets().join(", ")
        ))),
    }
}

/// Largest --cases: the vectors of every case are held in memory and on disk.
const MAX_CASES: usize = 1_000_000;

pub fn run(a: CosimArgs) -> Result<ExitCode, InputError> {
    let Some(block) = a.block.as_deref() else {
        // clap requires BLOCK unless --list is given
        for t in verify::targets() {
            println!("{t}");
        }
        return Ok(ExitCode::SUCCESS);
    };
    let target = parse_block(block)?;
    let sim = Sim::parse(&a.sim).map_err(InputError::new)?;
    if a.corrupt && sim == Sim::RustHdl {
        // before any case is generated or built
        return Err(InputError::new(verify::CORRUPT_NEEDS_A_BENCH));
    }
    let cases = a.cases.unwrap_or(match target {
        Target::Accelerator => 2,
        _ => 100,
    });
    if cases == 0 || cases > MAX_CASES {
        return Err(InputError::new(format!(
            "--cases {cases}: expected 1..={MAX_CASES}"
        )));
    }
    let likelihood = Likelihood::parse(&a.likelihood)?;
    if likelihood != Likelihood::Paper && matches!(target, Target::Stage(_)) {
        return Err(InputError::new(format!(
            "--likelihood {}: only raster_core and accelerator take a rule (depth_buffer's cases \
             alternate the two)",
            likelihood.name()
        )));
    }
    let name = match &target {
        Target::Stage(b) => b.name(),
        Target::Raster => verify::RASTER_CORE,
        Target::Accelerator => verify::ACCELERATOR,
    };
    // the raster core's run or the accelerator's jobs, built before anything is simulated
    let mut accelerator = None;
    let raster_run = match &target {
        Target::Raster => Some(raster_run(&a, cases, likelihood)?),
        Target::Accelerator => {
            accelerator = Some(accelerator_jobs(&a, cases, likelihood)?);
            None
        }
        Target::Stage(b) => {
            if a.mesh.is_some() || a.size.is_some() {
                eprintln!(
                    "note: --mesh and --size apply to raster and accelerator; {} ignores them",
                    b.name()
                );
            }
            None
        }
    };
    let (work, temporary) = match &a.work {
        Some(d) => (d.clone(), false),
        None => (
            std::env::temp_dir().join(format!("grip-cosim-{name}-{}", std::process::id())),
            true,
        ),
    };
    match &accelerator {
        Some((hw, jobs)) => crate::common::say(&format!(
            "accelerator: {} cores, {cases} detections of M = {} for up to {} iterations from seed {} in {sim} ({} checks: every trace word and the result registers)",
            hw.cores,
            a.samples,
            a.iterations,
            a.seed,
            jobs.iter().map(|j| accelerator::cosim::checks(&j.program())).sum::<usize>()
        )),
        None => crate::common::say(&format!(
            "{name}: {cases} cases from seed {} in {sim}",
            a.seed
        )),
    }
    let spinner = indicatif::ProgressBar::new_spinner();
    spinner.set_message(format!("simulating {name} in {sim}"));
    spinner.enable_steady_tick(std::time::Duration::from_millis(200));
    let started = std::time::Instant::now();
    // a build configuration's accelerator runs as `grip build` ships it, in its wrapper
    let design = if a.config.is_some() {
        accelerator::cosim::Design::BlockDesign
    } else {
        accelerator::cosim::Design::Accelerator
    };
    let result = if a.corrupt {
        let bench = match (&target, raster_run, &accelerator) {
            (Target::Stage(b), _, _) => Ok(b.bench(cases, a.seed)),
            (Target::Raster, Some(run), _) => Ok(raster_core::cosim::bench(&[run])),
            (Target::Accelerator, _, Some((hw, jobs))) => {
                accelerator::cosim::bench_of_jobs(hw, jobs, design)
            }
            _ => unreachable!("the raster run and the accelerator's jobs are built above"),
        };
        bench
            .and_then(|b| verify::run_corrupted(b, sim, &work))
            .map(|(o, p)| {
                crate::common::say(&format!(
                    "corrupted: bit {} of vector entry {} (an expected word of case {})",
                    p.bit, p.entry, p.case
                ));
                o
            })
    } else {
        match (&target, raster_run, &accelerator) {
            (Target::Stage(b), _, _) => b.run(cases, a.seed, sim, &work),
            (Target::Raster, Some(run), _) => raster_core::cosim::run(&[run], sim, &work),
            (Target::Accelerator, _, Some((hw, jobs)))
                if design == accelerator::cosim::Design::BlockDesign =>
            {
                accelerator::cosim::run_through_block_design(hw, jobs, sim, &work, &mut |_| {})
            }
            (Target::Accelerator, _, Some((hw, jobs))) => {
                accelerator::cosim::run(hw, jobs, sim, &work)
            }
            _ => unreachable!("the raster run and the accelerator's jobs are built above"),
        }
    };
    spinner.finish_and_clear();
    let out = match result {
        Ok(o) => o,
        Err(e) => {
            // the simulator's own messages are kept in the work folder
            return Err(InputError::new(format!(
                "{name}: {} (work folder {})",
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

/// Largest frame side of the co-simulated raster core (its depth buffer's 16 address bits).
const MAX_RASTER_SIZE: u32 = 256;

/// The `--mesh` a mesh-driven block (`raster`, `accelerator`) needs, loaded, and its `--size`
/// (default 200) checked.
fn mesh_and_size<'a>(
    a: &'a CosimArgs,
    block: &str,
) -> Result<(&'a std::path::Path, grip_model::Mesh, u32), InputError> {
    let path = a
        .mesh
        .as_deref()
        .ok_or_else(|| InputError::new(format!("BLOCK {block} needs --mesh OBJ")))?;
    let size = a.size.unwrap_or(200);
    if size == 0 || size > MAX_RASTER_SIZE {
        return Err(InputError::new(format!(
            "--size {size}: the {block} frame side must be in 1..={MAX_RASTER_SIZE}"
        )));
    }
    let units = grip_model::mesh::MeshUnits::parse(&a.mesh_units)?;
    let mesh = grip_model::Mesh::load_obj(path, units)?;
    Ok((path, mesh, size))
}

fn raster_run(
    a: &CosimArgs,
    cases: usize,
    likelihood: Likelihood,
) -> Result<raster_core::cosim::Run, InputError> {
    let (path, mesh, size) = mesh_and_size(a, a.block.as_deref().unwrap_or(verify::RASTER_CORE))?;
    let run = raster_core::cosim::run_for_mesh(
        &mesh,
        size,
        cases,
        a.seed,
        grip_model::Cull::Back,
        (0.4, 1.2),
    )
    .map_err(|e| InputError::new(format!("mesh '{}': {e}", path.display())))?;
    Ok(match likelihood {
        Likelihood::Paper => run,
        Likelihood::Occlusion => raster_core::cosim::with_occluder(run),
    })
}

/// The accelerator built for `--cores` and `--size` (mesh capacity 4096 / 4096) and `cases`
/// generated detections of the mesh.
fn accelerator_jobs(
    a: &CosimArgs,
    cases: usize,
    likelihood: Likelihood,
) -> Result<(AcceleratorConfig, Vec<accelerator::cosim::Job>), InputError> {
    let (path, mesh, size, hw) = match &a.config {
        Some(cfg) => {
            let hw = crate::cmd_build::load_config(Some(cfg))?;
            let (path, mesh, _) = mesh_and_size(a, "accelerator")?;
            (path, mesh, hw.max_size as u32, hw)
        }
        None => {
            let (path, mesh, size) = mesh_and_size(a, "accelerator")?;
            let hw = crate::common::simulated_accelerator(a.cores.unwrap_or(2), size)?;
            (path, mesh, size, hw)
        }
    };
    crate::common::check_accelerator_samples(a.samples)?;
    if a.iterations == 0 || a.iterations > 0xFFFF {
        return Err(InputError::new(format!(
            "--iterations {}: expected 1..=65535",
            a.iterations
        )));
    }
    let jobs = (0..cases)
        .map(|k| {
            let job = accelerator::cosim::job_for_mesh(
                &mesh,
                size,
                a.samples,
                a.iterations,
                a.seed + k as u64,
                (0.5, 0.8),
            )
            .map_err(|e| InputError::new(format!("mesh '{}': {e}", path.display())))?;
            let job = match likelihood {
                Likelihood::Paper => job,
                Likelihood::Occlusion => accelerator::cosim::with_occluder(job),
            };
            job.check(&hw)
                .map_err(|e| InputError::new(format!("mesh '{}': {e}", path.display())))?;
            Ok(job)
        })
        .collect::<Result<Vec<_>, InputError>>()?;
    Ok((hw, jobs))
}
