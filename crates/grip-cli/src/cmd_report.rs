//! `grip report`: the accelerator's latency per detection, measured by running the emitted RTL in
//! Verilator on one generated detection per object class, in milliseconds at 200 MHz, next to the
//! paper's table 1; and the resources of a `grip build` next to table 2.

use crate::common::say;
use clap::Args;
use grip_hw::cosim::accelerator::{estimate_with_progress, job_for_mesh};
use grip_hw::cosim::schedule::{detection_clocks, ClockFloor};
use grip_hw::cosim::Sim;
use grip_model::ycb::{find, MODELS};
use grip_model::InputError;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Args, Debug)]
pub struct ReportArgs {
    /// Raster cores of the simulated accelerator.
    #[arg(long, value_name = "N", default_value_t = 10)]
    pub cores: usize,
    /// Samples per iteration M (the paper's 620).
    #[arg(long, value_name = "M", default_value_t = 620)]
    pub samples: usize,
    /// Iterations simulated per detection (clocks per iteration are their mean).
    #[arg(long, value_name = "K", default_value_t = 2)]
    pub iterations: u32,
    /// Iterations per detection for the per-detection time (the estimator's limit; every
    /// benchmark detection ran all 30, docs/results.md). Those beyond --iterations are projected:
    /// each its clock floor from the model plus the simulated iterations' mean fixed costs.
    #[arg(long, value_name = "K", default_value_t = 30)]
    pub detection_iterations: u32,
    /// Object classes (names or obj ids, comma-separated); default all 15.
    #[arg(long, value_name = "LIST")]
    pub models: Option<String>,
    /// Frame side.
    #[arg(long, value_name = "N", default_value_t = 200)]
    pub size: u32,
    /// A `grip build` output whose reports/resources.md is printed after the latency table.
    #[arg(long, value_name = "DIR", default_value = "hdl-out")]
    pub build: PathBuf,
    /// Keep the Verilator build and vectors in this folder.
    #[arg(long, value_name = "DIR")]
    pub work: Option<PathBuf>,
    /// Launch every iteration's samples in sample order (LAUNCH_ORDER 0) instead of the
    /// launch-key order that keeps a round's samples close together.
    #[arg(long)]
    pub sample_order: bool,
}

/// Paper table 1 (ms per detection, 620 samples): FPGA, Titan all-GPU, Jetson all-GPU.
fn paper(name: &str) -> Option<(u32, u32, u32)> {
    match name {
        "010_potted_meat_can" => Some((72, 95, 1315)),
        "011_banana" => Some((66, 87, 1240)),
        "006_mustard_bottle" => Some((72, 120, 1478)),
        "003_cracker_box" => Some((100, 150, 2302)),
        "005_tomato_soup_can" => Some((72, 90, 1253)),
        _ => None,
    }
}

pub fn run(a: ReportArgs) -> Result<ExitCode, InputError> {
    let hw = crate::common::simulated_accelerator(a.cores, a.size)?;
    crate::common::check_accelerator_samples(a.samples)?;
    if a.iterations == 0 || a.iterations > 1000 || a.detection_iterations == 0 {
        return Err(InputError::new(
            "--iterations and --detection-iterations: expected at least 1 (at most 1000 simulated)",
        ));
    }
    let models: Vec<_> = match &a.models {
        None => MODELS.iter().collect(),
        Some(list) => list
            .split(',')
            .map(|k| {
                find(k.trim())
                    .ok_or_else(|| InputError::new(format!("--models: unknown class '{k}'")))
            })
            .collect::<Result<_, _>>()?,
    };
    let jobs = models
        .iter()
        .map(|m| {
            // a class's detection is the same whichever classes are listed: seeded by its place
            // among the 15
            let k = MODELS.iter().position(|x| x.name == m.name).unwrap_or(0);
            let mut job = job_for_mesh(
                &m.mesh(),
                a.size,
                a.samples,
                a.iterations,
                1 + k as u64,
                (0.5, 0.8),
            )
            .map_err(|e| InputError::new(format!("{}: {e}", m.name)))?;
            // run the whole iteration count (no early stop), as the benchmark detections do
            job.cfg.tau_q16 = 0x1FFFF;
            job.launch_ordered = !a.sample_order;
            job.check(&hw)
                .map_err(|e| InputError::new(format!("{}: {e}", m.name)))?;
            Ok(job)
        })
        .collect::<Result<Vec<_>, InputError>>()?;
    // the model's runs of the same detections over the whole detection's iterations (the first
    // `iterations` are the simulated ones): every iteration's clock floors
    let floors: Vec<(Vec<ClockFloor>, Vec<u64>, u64)> = jobs
        .iter()
        .map(|j| {
            let mut full = j.clone();
            full.cfg.max_iterations = a.iterations.max(a.detection_iterations);
            let e = full.expected();
            (
                full.iteration_floors(&e, hw.cores),
                full.resample_clocks(&e),
                full.once_clocks(),
            )
        })
        .collect();
    let work = a.work.clone().unwrap_or_else(|| {
        std::env::temp_dir().join(format!("grip-report-{}", std::process::id()))
    });
    say(&format!(
        "simulating the accelerator ({} cores, M = {}, {} iterations, {} x {} frame) in Verilator on {} classes",
        hw.cores, a.samples, a.iterations, a.size, a.size, jobs.len()
    ));
    let bar = crate::common::progress(jobs.len() as u64, "classes simulated");
    bar.enable_steady_tick(std::time::Duration::from_millis(500));
    let started = std::time::Instant::now();
    let results = estimate_with_progress(&hw, &jobs, Sim::Verilator, &work, &mut |_| bar.inc(1));
    bar.finish_and_clear();
    let results = results.map_err(|e| {
        InputError::new(format!(
            "{} (work folder {})",
            e.lines().next().unwrap_or(""),
            work.display()
        ))
    })?;
    if a.work.is_none() {
        let _ = std::fs::remove_dir_all(&work);
    }
    let secs = started.elapsed().as_secs_f64();
    say("");
    let (k_sim, d) = (a.iterations, a.detection_iterations);
    say(&format!(
        "| class | triangles | clocks per iteration | ms per iteration | ms per detection ({d} iterations{}) | floor of the rounds, clocks per iteration (mean of the {d}) | of which passes | packed floor, ms per detection | paper FPGA | Titan all-GPU | Jetson all-GPU |",
        if d > k_sim { format!(": {k_sim} simulated, {} projected", d - k_sim) } else { String::new() }
    ));
    say("|---|---|---|---|---|---|---|---|---|---|---|");
    let mut total_clocks = 0u64;
    for (((m, job), r), (f, resample, once)) in models.iter().zip(&jobs).zip(&results).zip(&floors)
    {
        total_clocks += r.cycles;
        let its = f64::from(r.iterations.max(1));
        let per_it = r.cycles as f64 / its;
        let ms = per_it / 200e3;
        let det = detection_clocks(r.cycles, r.iterations, f, resample, *once, d);
        // the floors' means over the detection's iterations
        let fd = &f[..f.len().min(d as usize)];
        let n = fd.len().max(1) as f64;
        let mean = |g: fn(&ClockFloor) -> u64| fd.iter().map(g).sum::<u64>() as f64 / n;
        let packed_ms = mean(|x| x.packed) / 200e3 * f64::from(d);
        let (p, t, j) = paper(m.name).map_or(("".into(), "".into(), "".into()), |(p, t, j)| {
            (format!("{p} ms"), format!("{t} ms"), format!("{j} ms"))
        });
        say(&format!(
            "| {} | {} | {:.0} | {ms:.2} | {:.1} | {:.0} | {:.0} | {packed_ms:.1} | {p} | {t} | {j} |",
            m.name,
            job.mesh.triangles.len(),
            per_it,
            det / 200e3,
            mean(|x| x.rounds),
            mean(|x| x.round_passes),
        ));
    }
    say(&format!(
        "\n{total_clocks} clocks simulated in {secs:.0} s (the Verilator build included)."
    ));
    say(&format!(
        "Floors (the model's renders of the same detection's samples over its {d} iterations, one \
         pixel per clock per core, no fixed costs): the rounds' slowest render plus their pass \
         over the union of the {} cores' boxes, the samples launched {}; packed: every sample's \
         render and own pass spread evenly over the cores, what no schedule at one pixel per \
         clock can beat.",
        hw.cores,
        if a.sample_order {
            "in sample order (--sample-order)"
        } else {
            "in launch-key order"
        }
    ));
    if d > k_sim {
        say(&format!(
            "Projected: the {k_sim} simulated iterations' clocks, then for each further iteration \
             its floor of the rounds, the resampling phase before it (counted from the model's \
             draws) and the simulated iterations' mean clocks above their floors and resampling."
        ));
    }
    let res = a.build.join("reports/resources.md");
    if let Ok(text) = std::fs::read_to_string(&res) {
        say(&format!(
            "\nResources of the build in {}:\n",
            a.build.display()
        ));
        for l in text.lines().skip(1) {
            say(l);
        }
    }
    Ok(ExitCode::SUCCESS)
}
