//! `grip report`: the accelerator's latency per detection, measured by running the emitted RTL in
//! Verilator, in milliseconds at 200 MHz, next to the paper's table 1; and the resources of a
//! `grip build` next to table 2. The detections are a BOP scene's (`--scene`, the estimator's
//! start for each, as `grip estimate` makes it) or one generated detection per class
//! (`--synthetic`, the default without `--scene`).

use crate::common::say;
use clap::Args;
use grip_hw::accelerator::cosim::{estimate_with_progress, job_for_mesh, Job};
use grip_hw::accelerator::schedule::{detection_clocks, ClockFloor};
use grip_hw::verify::Sim;
use grip_model::frame_scale::{FrameScale, ImageViews, ScaledDetection};
use grip_model::image_io::write_all_or_nothing;
use grip_model::sampling::{start, Detection, SamplerConfig};
use grip_model::scene::{read_detections, Scene};
use grip_model::ycb::{find, YcbModel, MODELS};
use grip_model::InputError;
use std::collections::btree_map::{BTreeMap, Entry};
use std::path::{Path, PathBuf};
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
    /// A BOP scene folder (`grip scene`'s output, with its `detections.json`): simulate its
    /// detections, each from the estimator's start, instead of generated ones.
    #[arg(long, value_name = "DIR", conflicts_with = "synthetic")]
    pub scene: Option<PathBuf>,
    /// With --scene: the detections simulated per class (the first ones of the file).
    #[arg(long, value_name = "K", default_value_t = 3)]
    pub per_class: usize,
    /// One generated detection per class: the object at a random view, a 2/3-frame box on a flat
    /// background (the default without --scene).
    #[arg(long)]
    pub synthetic: bool,
    /// With --scene: full, auto (a box larger than the frame rendered and scored at half
    /// resolution) or a box side N in pixels above which it is (as `grip estimate`).
    #[arg(long, value_name = "S", default_value = "full")]
    pub frame_scale: String,
    /// Draw the paper's figure 5 for this design (ms per iteration per class, split into render,
    /// pass, weighing and sampling) beside table 1's per-detection bars, as a PNG.
    #[arg(long, value_name = "PNG")]
    pub plot: Option<PathBuf>,
    /// Write one row per simulated detection to this CSV file.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// The stall rule (as `grip estimate`): a detection also stops at the P-th iteration in a
    /// row whose best weight rose by at most --min-gain; its iterations are then the model's
    /// run's, at most --detection-iterations. 0: off (the paper).
    #[arg(long, value_name = "P", default_value_t = 0)]
    pub patience: u32,
    /// The stall rule's minimum rise of the best weight, 0..=1.
    #[arg(long, value_name = "W", default_value_t = 0.0)]
    pub min_gain: f64,
    /// Also run the first detection through the block-design wrapper with its VCD dump, and write
    /// its switching activity (every net's T0, T1 and TC, at 200 MHz) as a SAIF file for
    /// Vivado's power report: `grip build --activity FILE` puts it where build.tcl reads it. The
    /// VCD streams into the converter and never reaches the disk; the run takes several times
    /// as long as the plain one.
    #[arg(long, value_name = "SAIF")]
    pub activity: Option<PathBuf>,
    /// Simulate nothing: from the model's runs of the same detections alone, print each class's
    /// clock floors per detection for today's schedule and for the schedule levers the circuits
    /// do not have yet (two z-buffers per core; row passes instead of the union rectangle's;
    /// both), with the sampling phase. Takes seconds to minutes instead of hours, to weigh a
    /// lever or a core count before building it; the CSV's simulated columns stay empty.
    #[arg(long, conflicts_with_all = ["plot", "activity"])]
    pub floors: bool,
}

/// One simulated detection: its class, where it comes from (a scene's detection, or generated)
/// and the accelerator's job.
struct Case {
    class: &'static YcbModel,
    origin: Option<Origin>,
    job: Job,
    /// 2 when the detection is rendered and scored at half resolution (`--frame-scale auto`).
    factor: u32,
}

/// A scene detection: scene and image ids and its place in `detections.json`.
#[derive(Clone, Copy)]
struct Origin {
    scene: u32,
    image: u32,
    detection: usize,
}

/// What one detection's simulation and floors give, per detection of `d` iterations.
struct Figures {
    clocks_per_iteration: f64,
    ms_per_detection: f64,
    /// The detection's iterations: --detection-iterations, or fewer where the model's run stalled.
    iterations: u32,
    /// The floors' means per iteration over the detection's iterations, clocks.
    rounds: f64,
    passes: f64,
    packed: f64,
    /// The levers' floors ([`ClockFloor`]'s fields of the same names), likewise.
    overlapped: f64,
    row_passes: f64,
    overlapped_row_passes: f64,
    packed_overlapped: f64,
    /// The resampling phases' clocks (and the start's key sort) per iteration of the detection.
    sampling: f64,
}

impl Figures {
    /// A floor per iteration over the detection's iterations, ms.
    fn floor_ms(&self, clocks_per_iteration: f64) -> f64 {
        clocks_per_iteration * f64::from(self.iterations) / 200e3
    }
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
    let frame_scale = FrameScale::parse(&a.frame_scale)?;
    let stall = crate::cmd_estimate::stall_rule(a.patience, a.min_gain)?;
    if let Some(path) = &a.activity {
        crate::common::existing_parent("--activity", path)?;
    }
    if a.per_class == 0 {
        return Err(InputError::new("--per-class 0: expected at least 1"));
    }
    let models: Vec<&'static YcbModel> = match &a.models {
        None => MODELS.iter().collect(),
        Some(list) => list
            .split(',')
            .map(|k| {
                find(k.trim())
                    .ok_or_else(|| InputError::new(format!("--models: unknown class '{k}'")))
            })
            .collect::<Result<_, _>>()?,
    };
    let mut cases = match &a.scene {
        Some(dir) => scene_cases(&a, dir, &models, frame_scale)?,
        None => synthetic_cases(&a, &models)?,
    };
    for c in &mut cases {
        // run the whole iteration count (no early stop), as the benchmark detections do
        c.job.cfg.tau_q16 = 0x1FFFF;
        c.job.cfg.stall = stall;
        c.job.launch_ordered = !a.sample_order;
        c.job.check(&hw).map_err(|e| {
            InputError::new(format!("{}{}: {e}", c.class.name, origin_text(c.origin)))
        })?;
    }
    let jobs: Vec<Job> = cases.iter().map(|c| c.job.clone()).collect();
    // the model's runs of the same detections over the whole detection's iterations (the first
    // `iterations` are the simulated ones): every iteration's clock floors
    let model_bar = crate::common::progress(jobs.len() as u64, "detections run by the model");
    let floors: Vec<(Vec<ClockFloor>, Vec<u64>, u64, u32)> = jobs
        .iter()
        .map(|j| {
            let mut full = j.clone();
            full.cfg.max_iterations = a.iterations.max(a.detection_iterations);
            let e = full.expected();
            (
                full.iteration_floors(&e, hw.cores),
                full.resample_clocks(&e),
                full.once_clocks(),
                e.iterations.min(a.detection_iterations),
            )
        })
        .inspect(|_| model_bar.inc(1))
        .collect();
    model_bar.finish_and_clear();
    let work = a.work.clone().unwrap_or_else(|| {
        std::env::temp_dir().join(format!("grip-report-{}", std::process::id()))
    });
    let what = if a.scene.is_some() {
        format!("{} scene detections", jobs.len())
    } else {
        format!("{} classes", jobs.len())
    };
    if a.floors {
        let figures: Vec<Figures> = floors
            .iter()
            .map(|(f, resample, once, iterations)| {
                figures_of(
                    None,
                    f,
                    resample,
                    *once,
                    *iterations,
                    a.detection_iterations,
                )
            })
            .collect();
        if let Some(path) = &a.csv {
            let text = csv(&cases, None, &figures, &a);
            write_all_or_nothing(&[(path.clone(), text.into_bytes())])?;
        }
        say(&format!(
            "floors of {what} ({} cores, M = {}, {} x {} frame, {} iterations per detection, \
             the model's runs; nothing simulated):\n",
            hw.cores, a.samples, a.size, a.size, a.detection_iterations
        ));
        levers_table(&cases, &figures, false);
        levers_note(hw.cores, false);
        if let Some(path) = &a.csv {
            say(&format!(
                "wrote {} ({} detections)",
                path.display(),
                cases.len()
            ));
        }
        return Ok(ExitCode::SUCCESS);
    }
    say(&format!(
        "simulating the accelerator ({} cores, M = {}, {} iterations, {} x {} frame) in Verilator on {what}",
        hw.cores, a.samples, a.iterations, a.size, a.size
    ));
    let bar = crate::common::progress(jobs.len() as u64, "detections simulated");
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
    let secs = started.elapsed().as_secs_f64();
    let activity = match &a.activity {
        Some(path) => Some(activity_run(&hw, &cases[0], path, &work.join("activity"))?),
        None => None,
    };
    if a.work.is_none() {
        let _ = std::fs::remove_dir_all(&work);
    }
    let (k_sim, d) = (a.iterations, a.detection_iterations);
    let figures: Vec<Figures> = results
        .iter()
        .zip(&floors)
        .map(|(r, (f, resample, once, iterations))| {
            figures_of(Some(r), f, resample, *once, *iterations, d)
        })
        .collect();
    if let Some(path) = &a.csv {
        let text = csv(&cases, Some(&results), &figures, &a);
        write_all_or_nothing(&[(path.clone(), text.into_bytes())])?;
    }
    if let Some(path) = &a.plot {
        let title = format!(
            "{} cores, M = {}, {} x {} frame, {} iterations per detection, 200 MHz",
            hw.cores, a.samples, a.size, a.size, a.detection_iterations
        );
        crate::plot::latency_plot(path, &title, &latency_bars(&cases, &figures))?;
    }
    say("");
    let mut projected = if d > k_sim {
        format!(": {k_sim} simulated, {} projected", d - k_sim)
    } else {
        String::new()
    };
    if a.patience > 0 {
        projected += &format!(
            "; at most: the stall rule (patience {}, minimum gain {}) stops each where the model's run does",
            a.patience, a.min_gain
        );
    }
    if a.scene.is_some() {
        scene_table(&cases, &figures, d, &projected);
    } else {
        synthetic_table(&cases, &figures, d, &projected);
    }
    say("\nThe schedule's levers, from the same floors:\n");
    levers_table(&cases, &figures, true);
    let total_clocks: u64 = results.iter().map(|r| r.cycles).sum();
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
    levers_note(hw.cores, true);
    if d > k_sim {
        say(&format!(
            "Projected: the {k_sim} simulated iterations' clocks, then for each further iteration \
             its floor of the rounds, the resampling phase before it (counted from the model's \
             draws) and the simulated iterations' mean clocks above their floors and resampling."
        ));
    }
    if let Some(path) = &a.csv {
        say(&format!(
            "wrote {} ({} detections)",
            path.display(),
            cases.len()
        ));
    }
    if let Some(lines) = activity {
        say("");
        for l in lines {
            say(&l);
        }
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

/// The first detection's switching activity through the block-design wrapper, written to `path`
/// as a SAIF file; returns the lines that report it.
fn activity_run(
    hw: &grip_hw::accelerator::top::AcceleratorConfig,
    case: &Case,
    path: &Path,
    work: &Path,
) -> Result<Vec<String>, InputError> {
    use grip_hw::accelerator::cosim::{activity, activity_saif, ACTIVITY_CLOCK, ACTIVITY_ROOT};
    let what = format!("{}{}", case.class.name, origin_text(case.origin));
    say(&format!(
        "switching activity: simulating {what} through {} with its VCD dump",
        grip_hw::flow::rtl::WRAPPER
    ));
    let bar = crate::common::spinner("simulating and reading the VCD");
    let started = std::time::Instant::now();
    let run = activity(hw, &case.job, work, &mut |_| {});
    bar.finish_and_clear();
    let fail = |e: String| {
        InputError::new(format!(
            "--activity: {} (work folder {})",
            e.lines().next().unwrap_or(""),
            work.display()
        ))
    };
    let (out, act) = run.map_err(fail)?;
    if !out.bit_exact() {
        return Err(fail(format!(
            "the traced run of {what} differs from the model: {}",
            out.mismatch.unwrap_or_default()
        )));
    }
    let saif = activity_saif(&act).map_err(fail)?;
    let d = act
        .design_activity(ACTIVITY_ROOT, ACTIVITY_CLOCK)
        .map_err(fail)?;
    write_all_or_nothing(&[(path.to_path_buf(), saif.into_bytes())])?;
    let pct = |c: &grip_hw::flow::saif::ClassActivity| 100.0 * c.rate(d.cycles);
    Ok(vec![
        format!(
            "Switching activity of {what} ({} clocks of the bench, {} of them busy; {:.1} GB of VCD read in {:.0} s):",
            d.cycles,
            out.cycles,
            act.bytes as f64 / 1e9,
            started.elapsed().as_secs_f64()
        ),
        format!(
            "  flip-flop outputs: {} bits, toggle rate {:.2}% per clock",
            d.registers.bits,
            pct(&d.registers)
        ),
        format!(
            "  other nets: {} bits, toggle rate {:.2}% per clock (Vivado's default: 12.5%)",
            d.other.bits,
            pct(&d.other)
        ),
        format!(
            "wrote {} (SAIF at 200 MHz): `grip build --activity {}` puts it where build.tcl's read_saif finds it",
            path.display(),
            path.display()
        ),
    ])
}

/// A detection's figures from its simulation `r` (none with --floors) and the model's floors `f`
/// of every iteration, the resampling phases and the clocks spent once, over `d` iterations
/// (`iterations`: the model's run's count, at most `d`).
fn figures_of(
    r: Option<&grip_hw::accelerator::cosim::RtlResult>,
    f: &[ClockFloor],
    resample: &[u64],
    once: u64,
    iterations: u32,
    d: u32,
) -> Figures {
    // the floors' means over the detection's iterations
    let fd = &f[..f.len().min(d as usize)];
    let n = fd.len().max(1) as f64;
    let mean = |g: fn(&ClockFloor) -> u64| fd.iter().map(g).sum::<u64>() as f64 / n;
    Figures {
        clocks_per_iteration: r.map_or(f64::NAN, |r| {
            r.cycles as f64 / f64::from(r.iterations.max(1))
        }),
        ms_per_detection: r.map_or(f64::NAN, |r| {
            detection_clocks(r.cycles, r.iterations, f, resample, once, d) / 200e3
        }),
        iterations,
        rounds: mean(|x| x.rounds),
        passes: mean(|x| x.round_passes),
        packed: mean(|x| x.packed),
        overlapped: mean(|x| x.overlapped),
        row_passes: mean(|x| x.row_passes),
        overlapped_row_passes: mean(|x| x.overlapped_row_passes),
        packed_overlapped: mean(|x| x.packed_overlapped),
        sampling: (resample
            .iter()
            .take(fd.len().saturating_sub(1))
            .sum::<u64>()
            + once) as f64
            / n,
    }
}

/// Per class, the medians over its detections of each schedule's floor per detection with the
/// sampling phase (what the schedule costs at one pixel per clock, before its fixed costs), and
/// with `simulated` the fixed costs the simulation measured above today's floor.
fn levers_table(cases: &[Case], figures: &[Figures], simulated: bool) {
    say(&format!(
        "| class | detections | sampling phase, ms per detection | today: rounds | two z-buffers | row passes | both | packed | packed, both levers |{} half the paper FPGA |",
        if simulated { " fixed costs (simulated) |" } else { "" }
    ));
    say(&format!(
        "|---|---|---|---|---|---|---|---|---|{}---|",
        if simulated { "---|" } else { "" }
    ));
    for (name, mine) in by_class(cases, figures) {
        let med = |g: &dyn Fn(&Figures) -> f64| median(mine.iter().map(|f| g(f)).collect());
        let with_sampling = |g: fn(&Figures) -> f64| med(&|f| f.floor_ms(g(f) + f.sampling));
        let fixed = if simulated {
            format!(
                " {:.1} |",
                med(&|f| f.ms_per_detection - f.floor_ms(f.rounds + f.sampling))
            )
        } else {
            String::new()
        };
        let half = paper(name).map_or(String::new(), |(p, _, _)| {
            format!("{} ms", f64::from(p) / 2.0)
        });
        say(&format!(
            "| {name} | {} | {:.1} | {:.1} | {:.1} | {:.1} | {:.1} | {:.1} | {:.1} |{fixed} {half} |",
            mine.len(),
            med(&|f| f.floor_ms(f.sampling)),
            with_sampling(|f| f.rounds),
            with_sampling(|f| f.overlapped),
            with_sampling(|f| f.row_passes),
            with_sampling(|f| f.overlapped_row_passes),
            with_sampling(|f| f.packed),
            with_sampling(|f| f.packed_overlapped),
        ));
    }
}

/// What the levers table's columns are.
fn levers_note(cores: usize, simulated: bool) {
    say(&format!(
        "\nLevers (ms per detection at 200 MHz, medians over each class's detections; every column \
         but the sampling phase includes it): today, the controller's rounds of {cores} samples, \
         each its slowest render and one pass over the union rectangle of its boxes; two \
         z-buffers per core, a round rendering into one while the previous round's pass reads \
         the other; row passes, a round's pass stepping on each row over the columns its \
         samples cover there (and in the row above) instead of the whole union rectangle; both; \
         packed, every sample's render and own pass spread evenly over the cores; packed with \
         both levers, a core rendering and passing at once over its own row passes.{}",
        if simulated {
            " The fixed costs (launches, pipeline fill, the last round's weighing) are the \
             simulated detection less today's floor and sampling phase; a lever leaves them as \
             they are."
        } else {
            " The fixed costs (launches, pipeline fill, the last round's weighing) come on top; \
             the simulation (without --floors) measures them."
        }
    ));
}

fn origin_text(o: Option<Origin>) -> String {
    o.map_or(String::new(), |o| {
        format!(" (detection {}, image {})", o.detection, o.image)
    })
}

/// One generated detection per class, seeded by the class's place among the 15 (the same
/// whichever classes are listed).
fn synthetic_cases(a: &ReportArgs, models: &[&'static YcbModel]) -> Result<Vec<Case>, InputError> {
    models
        .iter()
        .map(|&m| {
            let k = MODELS.iter().position(|x| x.name == m.name).unwrap_or(0);
            let job = job_for_mesh(
                &m.mesh(),
                a.size,
                a.samples,
                a.iterations,
                1 + k as u64,
                (0.5, 0.8),
            )
            .map_err(|e| InputError::new(format!("{}: {e}", m.name)))?;
            Ok(Case {
                class: m,
                origin: None,
                job,
                factor: 1,
            })
        })
        .collect()
}

/// The first `--per-class` detections of each listed class in the scene's `detections.json`,
/// each with the estimator's start (`grip estimate`'s default sampler, `--samples` and
/// `--iterations` aside) and its seed `1 + ` its place in the file.
fn scene_cases(
    a: &ReportArgs,
    dir: &Path,
    models: &[&'static YcbModel],
    frame_scale: FrameScale,
) -> Result<Vec<Case>, InputError> {
    let scene = Scene::open(dir)?;
    let file = dir.join("detections.json");
    let all = read_detections(&file)?;
    let cfg = SamplerConfig {
        samples: a.samples,
        max_iterations: a.iterations,
        size: a.size,
        frame_scale,
        ..SamplerConfig::default()
    };
    cfg.validate()?;
    let mut meshes = BTreeMap::new();
    let mut observations = BTreeMap::new();
    let mut cases = Vec::new();
    for &m in models {
        let mine = all
            .iter()
            .enumerate()
            .filter(|(_, d)| {
                d.category_id == m.obj_id && scene.scene_id.is_none_or(|s| s == d.scene_id)
            })
            .take(a.per_class);
        for (k, d) in mine {
            let bad = |e: String| {
                InputError::new(format!(
                    "--scene '{}': detection {k} (image {}, {}): {e}",
                    dir.display(),
                    d.image_id,
                    m.name
                ))
            };
            if !scene.cameras.contains_key(&d.image_id) {
                return Err(bad("its image is not in the scene".into()));
            }
            let mesh = meshes.entry(m.obj_id).or_insert_with(|| m.mesh());
            let mq = mesh
                .quantize(&grip_model::MeshCapacity::default())
                .map_err(bad)?;
            let views = match observations.entry(d.image_id) {
                Entry::Occupied(views) => views.into_mut(),
                Entry::Vacant(slot) => {
                    let (cam, obs) = scene.observation(d.image_id)?;
                    slot.insert(ImageViews::new(cam, obs))
                }
            };
            let full = Detection {
                bbox: d.bbox,
                score: d.score,
            };
            let ScaledDetection {
                cam,
                obs,
                det,
                cfg,
                factor,
            } = views.for_detection(&full, &cfg).map_err(bad)?;
            let st = start(&det, obs, cam, mesh, &cfg).map_err(|e| bad(e.to_string()))?;
            let cfg = st.config(&cfg);
            cases.push(Case {
                class: m,
                origin: Some(Origin {
                    scene: d.scene_id,
                    image: d.image_id,
                    detection: k,
                }),
                job: Job {
                    mesh: mq,
                    cam: cam.quantize(),
                    obs: st.view(obs),
                    frame: st.frame,
                    det,
                    cfg: cfg.clone(),
                    start: st.poses.iter().map(|p| p.quantize()).collect(),
                    seed: 1 + k as u64,
                    launch_ordered: true,
                },
                factor,
            });
        }
    }
    if cases.is_empty() {
        return Err(InputError::new(format!(
            "--scene '{}': no detection of the listed classes in {}",
            dir.display(),
            file.display()
        )));
    }
    Ok(cases)
}

fn paper_columns(name: &str) -> (String, String, String) {
    paper(name).map_or(("".into(), "".into(), "".into()), |(p, t, j)| {
        (format!("{p} ms"), format!("{t} ms"), format!("{j} ms"))
    })
}

/// One row per generated detection (one per class).
fn synthetic_table(cases: &[Case], figures: &[Figures], d: u32, projected: &str) {
    say(&format!(
        "| class | triangles | clocks per iteration | ms per iteration | ms per detection ({d} iterations{projected}) | floor of the rounds, clocks per iteration (mean of the {d}) | of which passes | packed floor, ms per detection | paper FPGA | Titan all-GPU | Jetson all-GPU |"
    ));
    say("|---|---|---|---|---|---|---|---|---|---|---|");
    for (c, f) in cases.iter().zip(figures) {
        let (p, t, j) = paper_columns(c.class.name);
        say(&format!(
            "| {} | {} | {:.0} | {:.2} | {:.1} | {:.0} | {:.0} | {:.1} | {p} | {t} | {j} |",
            c.class.name,
            c.job.mesh.triangles.len(),
            f.clocks_per_iteration,
            f.clocks_per_iteration / 200e3,
            f.ms_per_detection,
            f.rounds,
            f.passes,
            f.floor_ms(f.packed),
        ));
    }
}

/// The detections' figures grouped by class, the classes in the order of `cases`.
fn by_class<'a>(cases: &[Case], figures: &'a [Figures]) -> Vec<(&'static str, Vec<&'a Figures>)> {
    let mut groups: Vec<(&'static str, Vec<&'a Figures>)> = Vec::new();
    for (c, f) in cases.iter().zip(figures) {
        match groups.iter_mut().find(|(name, _)| *name == c.class.name) {
            Some((_, mine)) => mine.push(f),
            None => groups.push((c.class.name, vec![f])),
        }
    }
    groups
}

/// One row per class over its scene detections: median, min and max ms per detection and the
/// floors' medians.
fn scene_table(cases: &[Case], figures: &[Figures], d: u32, projected: &str) {
    say(&format!(
        "| class | detections | ms per detection ({d} iterations{projected}): median | min | max | clocks per iteration, median | floor of the rounds, ms per detection, median | packed floor, ms per detection, median | paper FPGA | Titan all-GPU | Jetson all-GPU |"
    ));
    say("|---|---|---|---|---|---|---|---|---|---|---|");
    for (name, mine) in by_class(cases, figures) {
        let med = |g: &dyn Fn(&Figures) -> f64| median(mine.iter().map(|f| g(f)).collect());
        let ms: Vec<f64> = mine.iter().map(|f| f.ms_per_detection).collect();
        let (lo, hi) = ms
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(l, h), &x| (l.min(x), h.max(x)));
        let (p, t, j) = paper_columns(name);
        say(&format!(
            "| {name} | {} | {:.1} | {lo:.1} | {hi:.1} | {:.0} | {:.1} | {:.1} | {p} | {t} | {j} |",
            mine.len(),
            med(&|f| f.ms_per_detection),
            med(&|f| f.clocks_per_iteration),
            med(&|f| f.floor_ms(f.rounds)),
            med(&|f| f.floor_ms(f.packed)),
        ));
    }
}

/// Per class (in the order of `cases`), the medians over its detections of each phase's ms per
/// iteration and of the ms per detection. The phases of a detection: render, the rounds' slowest
/// renders (the rounds floor less its passes); pass, the union passes; sampling, the resampling
/// phases from the model's draws; weighing and fixed costs, what the detection's clocks hold
/// beyond those (the weighing of the last round, launches, pipeline fill).
fn latency_bars(cases: &[Case], figures: &[Figures]) -> Vec<crate::plot::LatencyBar> {
    let ms = |clocks: f64| clocks / 200e3;
    by_class(cases, figures)
        .into_iter()
        .map(|(name, mine)| {
            let med = |g: &dyn Fn(&Figures) -> f64| median(mine.iter().map(|f| g(f)).collect());
            let per_iteration = |f: &Figures| f.ms_per_detection / f64::from(f.iterations.max(1));
            crate::plot::LatencyBar {
                class: name.to_string(),
                phases_ms: [
                    med(&|f| ms(f.rounds - f.passes)),
                    med(&|f| ms(f.passes)),
                    med(&|f| (per_iteration(f) - ms(f.rounds + f.sampling)).max(0.0)),
                    med(&|f| ms(f.sampling)),
                ],
                detection_ms: med(&|f| f.ms_per_detection),
                paper_ms: paper(name).map(|(p, t, _)| (f64::from(p), f64::from(t))),
            }
        })
        .collect()
}

/// The median (the mean of the middle two of an even count).
fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    match n {
        0 => f64::NAN,
        _ if n % 2 == 1 => v[n / 2],
        _ => (v[n / 2 - 1] + v[n / 2]) / 2.0,
    }
}

/// One row per detection: where it comes from, the configuration, the simulated clocks and the
/// per-detection figures.
fn csv(
    cases: &[Case],
    results: Option<&[grip_hw::accelerator::cosim::RtlResult]>,
    figures: &[Figures],
    a: &ReportArgs,
) -> String {
    let mut s = String::from(
        "class,scene,image,detection,cores,samples,iterations_simulated,clocks_simulated,\
         ms_per_detection,detection_iterations,floor_rounds_ms,floor_passes_ms,floor_packed_ms,\
         resolution_divisor,sampling_phase_ms,floor_two_zbuffers_ms,floor_row_passes_ms,\
         floor_both_levers_ms,floor_packed_both_levers_ms\n",
    );
    for (k, (c, f)) in cases.iter().zip(figures).enumerate() {
        // the simulated columns: empty with --floors
        let (sim_its, sim_clocks, ms) = match results {
            Some(r) => (
                r[k].iterations.to_string(),
                r[k].cycles.to_string(),
                format!("{:.3}", f.ms_per_detection),
            ),
            None => (String::new(), String::new(), String::new()),
        };
        let (scene, image, det) =
            c.origin
                .map_or((String::new(), String::new(), String::new()), |o| {
                    (
                        o.scene.to_string(),
                        o.image.to_string(),
                        o.detection.to_string(),
                    )
                });
        s += &format!(
            "{},{scene},{image},{det},{},{},{sim_its},{sim_clocks},{ms},{},{:.3},{:.3},{:.3},{},\
             {:.3},{:.3},{:.3},{:.3},{:.3}\n",
            c.class.name,
            a.cores,
            c.job.cfg.samples,
            f.iterations,
            f.floor_ms(f.rounds),
            f.floor_ms(f.passes),
            f.floor_ms(f.packed),
            c.factor,
            f.floor_ms(f.sampling),
            f.floor_ms(f.overlapped),
            f.floor_ms(f.row_passes),
            f.floor_ms(f.overlapped_row_passes),
            f.floor_ms(f.packed_overlapped),
        );
    }
    s
}
