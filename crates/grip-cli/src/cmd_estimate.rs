//! `grip estimate`: stage 2 on every detection of one object in a BOP scene.

use crate::common::{say, Engine, MeshOpts};
use clap::Args;
use grip_host::linux::{Board, BoardPaths};
use grip_host::Driver;
use grip_hw::accelerator::cosim::{Job, RtlResult};
use grip_hw::accelerator::host::{config_of, run_jobs};
use grip_hw::accelerator::host_bench::RtlBus;
use grip_hw::accelerator::top::AcceleratorConfig;
use grip_hw::verify::Sim;
use grip_model::frame_scale::{FrameScale, ImageViews, ScaledDetection};
use grip_model::image_io::write_all_or_nothing;
use grip_model::sampling::{start, Detection, FixedEngine, FloatEngine, SamplerConfig, StallRule};
use grip_model::scene::{read_detections, results_csv, DetectionEntry, ResultRow, Scene};
use grip_model::{InputError, Pose};
use std::collections::btree_map::{BTreeMap, Entry};
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

#[derive(Args, Debug)]
pub struct EstimateArgs {
    /// BOP scene folder (scene_camera.json, depth/, optional scene_gt.json).
    #[arg(long, value_name = "DIR")]
    pub scene: PathBuf,
    #[command(flatten)]
    pub mesh: MeshOpts,
    /// Object id (category_id of the detections) the mesh belongs to.
    #[arg(long, value_name = "ID")]
    pub obj_id: u32,
    /// Stage-1 detections: JSON list of {scene_id, image_id, category_id, bbox, score}.
    #[arg(long, value_name = "FILE")]
    pub detections: PathBuf,
    /// fixed (the hardware's arithmetic), float (the f64 twin), rtl (the emitted Verilog in
    /// Verilator, driven by the host driver; the time column is its clocks at 200 MHz) or board
    /// (the accelerator on the board, through its UIO devices and a u-dma-buf buffer: run on the
    /// board's Linux; the time column is each detection's wall time there).
    #[arg(long, value_name = "E", default_value = "fixed")]
    pub engine: String,
    /// Samples per iteration (M).
    #[arg(long, value_name = "N", default_value_t = 620)]
    pub samples: usize,
    /// Iteration limit.
    #[arg(long, value_name = "K", default_value_t = 30)]
    pub iterations: u32,
    /// Seed of the hardware random streams; detection k of the run uses seed + k.
    #[arg(long, value_name = "S", default_value_t = 1)]
    pub seed: u64,
    /// Convergence threshold on the mean weight.
    #[arg(long, value_name = "TAU", default_value_t = 0.8)]
    pub tau: f64,
    /// The stall rule: also stop at the P-th iteration in a row whose best weight rose by at
    /// most --min-gain over the last that rose by more (0..=255; 0: off, the paper).
    #[arg(long, value_name = "P", default_value_t = 0)]
    pub patience: u32,
    /// The stall rule's minimum rise of the best weight, 0..=1.
    #[arg(long, value_name = "W", default_value_t = 0.0)]
    pub min_gain: f64,
    /// Weights of eq. 7: alpha_box,alpha_r,alpha_e (alpha_p is 0).
    #[arg(long, value_name = "A", default_value = "0.2,0.5,0.3")]
    pub alphas: String,
    /// Inlier distance epsilon, mm.
    #[arg(long, value_name = "MM", default_value_t = grip_model::likelihood::DEFAULT_EPSILON_MM)]
    pub epsilon: u16,
    /// What the inlier ratios divide by: `paper` every rendered pixel (eq. 5), `occlusion` the
    /// rendered pixels less those with an observed surface three epsilons or more in front of
    /// them, but never less than a quarter of them (docs/fixed-point.md, section 7); `auto` per
    /// detection: the occlusion rule when at least 15% of the box's observed pixels lie in front
    /// of its median depth by more than half the mesh's largest extent, else the paper's
    /// (docs/sampler.md, step 2; the default: it measures best on the accuracy benchmark,
    /// docs/accuracy.md). Both engines of the accelerator (`rtl`, `board`) count by either rule
    /// (register EPSILON, bit 16, written per detection).
    #[arg(long, value_name = "RULE", default_value = "auto")]
    pub likelihood: String,
    /// Initial diffusion sigma of x, y, z, mm.
    #[arg(long, value_name = "MM", default_value_t = 12.0)]
    pub sigma_t: f64,
    /// Initial diffusion sigma of roll, pitch, yaw, radians.
    #[arg(long, value_name = "RAD", default_value_t = 0.25)]
    pub sigma_a: f64,
    /// Annealing factor of the sigmas per iteration.
    #[arg(long, value_name = "F", default_value_t = 0.88)]
    pub decay: f64,
    /// Resampling sharpness beta, 0..=255: a sample is drawn in proportion to
    /// 2^(-beta (best weight - its weight)); 0 draws in proportion to the weight (the paper).
    #[arg(long, value_name = "BETA", default_value_t = grip_model::sampling::DEFAULT_SHARPNESS)]
    pub sharpness: u32,
    /// Inlier window: only observed depth inside the detection box widened by this many pixels
    /// is compared.
    #[arg(long, value_name = "PX", default_value_t = grip_model::sampling::DEFAULT_WINDOW_MARGIN,
          conflicts_with = "whole_frame")]
    pub window_margin: u32,
    /// Compare the whole frame, not just the inlier window (the paper's scoring).
    #[arg(long)]
    pub whole_frame: bool,
    /// Start depths: percentiles (0-100) of the observed depth inside the box, comma-separated;
    /// the samples are shared among them in turn.
    #[arg(long, value_name = "P,P", default_value = "25,50")]
    pub start_depths: String,
    /// full: every detection at the image's resolution (the paper); auto: a detection whose box
    /// is wider or taller than the frame is rendered and scored at half resolution (a halved
    /// camera, a 2x2-reduced depth image, docs/sampler.md); a number N: one whose box is wider
    /// or taller than N pixels.
    #[arg(long, value_name = "S", default_value = "full")]
    pub frame_scale: String,
    /// Output BOP results CSV.
    #[arg(long, value_name = "RESULTS.csv")]
    pub out: PathBuf,
    /// --engine rtl: raster cores of the simulated accelerator.
    #[arg(long, value_name = "N", default_value_t = 10)]
    pub cores: usize,
    /// --engine rtl: keep the Verilator build and vectors in this folder.
    #[arg(long, value_name = "DIR")]
    pub work: Option<PathBuf>,
    /// --engine board: the accelerator's and the DMA's UIO devices (default: the devices named
    /// grip-accelerator and grip-dma in /sys/class/uio, as the build's device-tree overlay names
    /// them).
    #[arg(long, value_name = "ACCEL,DMA")]
    pub uio: Option<String>,
    /// --engine board: the u-dma-buf buffer the load stream goes through.
    #[arg(long, value_name = "DEV", default_value = "/dev/udmabuf0")]
    pub udmabuf: PathBuf,
}

/// The comma-separated values of option `flag`; an unparsable item is the error
/// "`flag` '`text`': `expected`".
fn comma_list<T: std::str::FromStr>(
    flag: &str,
    text: &str,
    expected: &str,
) -> Result<Vec<T>, InputError> {
    text.split(',')
        .map(|x| x.trim().parse::<T>())
        .collect::<Result<_, _>>()
        .map_err(|_| InputError::new(format!("{flag} '{text}': {expected}")))
}

/// The stall rule of `--patience` and `--min-gain` (the gain rounded to Q1.16).
pub fn stall_rule(patience: u32, min_gain: f64) -> Result<StallRule, InputError> {
    if !min_gain.is_finite() || !(0.0..=1.0).contains(&min_gain) {
        return Err(InputError::new(format!(
            "--min-gain {min_gain}: expected a weight in [0, 1]"
        )));
    }
    let rule = StallRule {
        patience,
        min_gain_q16: (min_gain * 65536.0).round() as u32,
    };
    rule.validate()?;
    Ok(rule)
}

/// The sampler configuration the options describe.
pub fn sampler_config(a: &EstimateArgs) -> Result<SamplerConfig, InputError> {
    if !a.tau.is_finite() || !(0.0..=1.0).contains(&a.tau) {
        return Err(InputError::new(format!(
            "--tau {}: expected a number in [0, 1]",
            a.tau
        )));
    }
    let alphas = {
        let v: Vec<f64> = comma_list("--alphas", &a.alphas, "expected three numbers")?;
        if v.len() != 3 {
            return Err(InputError::new(format!(
                "--alphas '{}': expected alpha_box,alpha_r,alpha_e",
                a.alphas
            )));
        }
        grip_model::Alphas::from_f64(v[0], v[1], v[2], 0.0)?
    };
    for (name, v, lo, hi) in [
        ("--sigma-t", a.sigma_t, 0.0, 1000.0),
        ("--sigma-a", a.sigma_a, 0.0, 3.2),
        ("--decay", a.decay, 0.0, 1.0),
    ] {
        if !v.is_finite() || !(lo..=hi).contains(&v) {
            return Err(InputError::new(format!(
                "{name} {v}: expected a number in [{lo}, {hi}]"
            )));
        }
    }
    let start_percentiles: Vec<u32> = comma_list(
        "--start-depths",
        &a.start_depths,
        "expected comma-separated percentiles in 0..=100",
    )?;
    let sigma_t = (a.sigma_t * 256.0).round() as u32;
    let sigma_a = (a.sigma_a * 65536.0 / std::f64::consts::TAU).round() as u32;
    let defaults = SamplerConfig::default();
    let (likelihood, auto_likelihood) = likelihood_option(&a.likelihood)?;
    let cfg = SamplerConfig {
        sigma0: [sigma_t, sigma_t, sigma_t, sigma_a, sigma_a, sigma_a],
        sigma_min: [0, 1, 2, 3, 4, 5]
            .map(|d| defaults.sigma_min[d].min(if d < 3 { sigma_t } else { sigma_a })),
        // truncated to Q.16, as SamplerConfig::default() does (0.88 -> 57,671)
        decay_q16: (a.decay * 65536.0) as u32,
        samples: a.samples,
        alphas,
        score: grip_model::ScoreParams {
            epsilon_mm: a.epsilon,
            likelihood,
            ..Default::default()
        },
        auto_likelihood,
        max_iterations: a.iterations,
        tau_q16: (a.tau * 65536.0).round() as u32,
        stall: stall_rule(a.patience, a.min_gain)?,
        sharpness: a.sharpness,
        window_margin: (!a.whole_frame).then_some(a.window_margin),
        start_percentiles,
        frame_scale: FrameScale::parse(&a.frame_scale)?,
        ..SamplerConfig::default()
    };
    Ok(cfg)
}

/// `--likelihood`: the rule, and whether it is chosen per detection instead (`auto`, which
/// starts from the paper's until [`grip_model::sampling::Start::config`] picks).
fn likelihood_option(s: &str) -> Result<(grip_model::Likelihood, bool), InputError> {
    match s {
        "auto" => Ok((grip_model::Likelihood::Paper, true)),
        rule => grip_model::Likelihood::parse(rule)
            .map(|l| (l, false))
            .map_err(|_| {
                InputError::new(format!(
                    "--likelihood '{rule}': expected paper, occlusion or auto"
                ))
            }),
    }
}

pub fn run(a: EstimateArgs) -> Result<ExitCode, InputError> {
    let cfg = sampler_config(&a)?;
    cfg.validate()?;
    let engine = match a.engine.as_str() {
        "rtl" => {
            // the estimator's frame side
            let size = SamplerConfig::default().size;
            EstimateEngine::Rtl(crate::common::simulated_accelerator(a.cores, size)?)
        }
        "board" => EstimateEngine::Board(Box::new(open_board(&a)?)),
        e => EstimateEngine::Model(Engine::parse(e).map_err(|_| {
            InputError::new(format!(
                "--engine '{e}': expected fixed, float, rtl or board"
            ))
        })?),
    };
    // the accelerator the jobs must fit: the simulated build, or the board's as it reports it
    let accelerator = match &engine {
        EstimateEngine::Rtl(hw) => Some(*hw),
        EstimateEngine::Board(d) => Some(config_of(&d.build())),
        EstimateEngine::Model(_) => None,
    };
    let scene = Scene::open(&a.scene)?;
    let mesh = a.mesh.load()?;
    let mq = mesh.quantize(&a.mesh.capacity()).map_err(InputError::new)?;
    let all = read_detections(&a.detections)?;
    let mine: Vec<_> = all
        .iter()
        .filter(|d| d.category_id == a.obj_id && scene.scene_id.is_none_or(|s| s == d.scene_id))
        .collect();
    // check every detection before the first long run
    for d in &mine {
        if !scene.cameras.contains_key(&d.image_id) {
            return Err(InputError::new(format!(
                "--detections '{}': image {} of scene {} is not in the scene",
                a.detections.display(),
                d.image_id,
                d.scene_id
            )));
        }
    }
    if mine.is_empty() {
        eprintln!(
            "warning: no detection of obj_id {} in '{}': writing a results file with the header only",
            a.obj_id,
            a.detections.display()
        );
    }
    let bar = crate::common::progress(mine.len() as u64, "detections");
    let mut cache: BTreeMap<u32, ImageViews> = BTreeMap::new();
    let mut rows = Vec::new();
    // the rtl and board engines run every detection after this loop
    let mut rtl_jobs = Vec::new();
    let mut rtl_factors = Vec::new();
    for (k, d) in mine.iter().enumerate() {
        let views = match cache.entry(d.image_id) {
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
        let bad_det = |e: InputError| {
            InputError::new(format!(
                "--detections '{}': detection {} (image {}): {e}",
                a.detections.display(),
                k,
                d.image_id
            ))
        };
        // the detection's resolution: its camera, observation, box and window margin
        let ScaledDetection {
            cam,
            obs,
            det,
            cfg,
            factor,
        } = views
            .for_detection(&full, &cfg)
            .map_err(|e| bad_det(InputError::new(e)))?;
        let st = start(&det, obs, cam, &mesh, &cfg).map_err(bad_det)?;
        // the rule this detection is scored by (`--likelihood auto` chooses it here)
        let cfg = st.config(&cfg);
        // what the engines and the accelerator score against: the detection's inlier window
        let view = st.view(obs);
        let obs = &view;
        let t0 = Instant::now();
        let seed = a.seed.wrapping_add(k as u64);
        let init: Vec<_> = st.poses.iter().map(|p| p.quantize()).collect();
        let (pose, weight, iters, stop) = match (&engine, accelerator) {
            (_, Some(hw)) => {
                let job = Job {
                    mesh: mq.clone(),
                    cam: cam.quantize(),
                    obs: obs.clone(),
                    frame: st.frame,
                    det,
                    cfg: cfg.clone(),
                    start: init,
                    seed,
                    launch_ordered: true,
                };
                job.check(&hw).map_err(|e| bad_det(InputError::new(e)))?;
                rtl_jobs.push(job);
                rtl_factors.push(factor);
                continue;
            }
            (EstimateEngine::Model(Engine::Fixed), None) => {
                let e = FixedEngine::new(mq.clone(), cam.quantize(), obs, st.frame, &det, &cfg);
                let r = e.run(&init, seed, false);
                (
                    r.best.to_pose(),
                    f64::from(r.best_weight) / 65536.0,
                    r.iterations,
                    stop_note(r.converged, r.stalled),
                )
            }
            (EstimateEngine::Model(Engine::Float), None) => {
                let e = FloatEngine::new(&mesh, *cam, obs, st.frame, &det, &cfg);
                let r = e.run(&st.poses, seed);
                (
                    r.best,
                    r.best_weight,
                    r.iterations,
                    stop_note(r.converged, r.stalled),
                )
            }
            (_, None) => unreachable!("the rtl and board engines have an accelerator"),
        };
        let time = t0.elapsed().as_secs_f64();
        let row = result_row(d, a.obj_id, &pose, weight, time);
        bar.suspend(|| say(&summary_line(d, &row, iters, stop, time, factor, &cfg)));
        rows.push(row);
        bar.inc(1);
    }
    // seconds per detection on the board (its wall clock: load, run and read-back), where the
    // clock of the bitstream is not known; in simulation the clocks at 200 MHz
    let mut board_seconds: Vec<f64> = Vec::new();
    let results = match engine {
        EstimateEngine::Model(_) => Vec::new(),
        EstimateEngine::Rtl(hw) => bar.suspend(|| run_in_verilator(&a, &hw, &rtl_jobs))?,
        EstimateEngine::Board(mut driver) => bar.suspend(|| {
            say(&format!(
                "running {} detections on the board's accelerator ({} cores)",
                rtl_jobs.len(),
                driver.build().cores
            ));
            let done = crate::common::progress(rtl_jobs.len() as u64, "detections on the board");
            let mut last = Instant::now();
            let r = run_jobs(&mut driver, &rtl_jobs, &mut |_| {
                board_seconds.push(last.elapsed().as_secs_f64());
                last = Instant::now();
                done.inc(1)
            });
            done.finish_and_clear();
            r.map_err(|e| InputError::new(format!("--engine board: {e}")))
        })?,
    };
    for (k, (((d, r), &factor), job)) in mine
        .iter()
        .zip(&results)
        .zip(&rtl_factors)
        .zip(&rtl_jobs)
        .enumerate()
    {
        let time = board_seconds
            .get(k)
            .copied()
            .unwrap_or(r.cycles as f64 / ACCELERATOR_HZ);
        let weight = f64::from(r.best_weight) / 65536.0;
        let row = result_row(d, a.obj_id, &r.best.to_pose(), weight, time);
        bar.suspend(|| {
            say(&summary_line(
                d,
                &row,
                r.iterations,
                stop_note(r.converged, r.stalled),
                time,
                factor,
                &job.cfg,
            ))
        });
        rows.push(row);
        bar.inc(1);
    }
    bar.finish_and_clear();
    write_all_or_nothing(&[(a.out.clone(), results_csv(&rows).into_bytes())])?;
    say(&format!(
        "wrote {} results to {}",
        rows.len(),
        a.out.display()
    ));
    Ok(ExitCode::SUCCESS)
}

/// The accelerator's clock (the paper's 200 MHz).
const ACCELERATOR_HZ: f64 = 200e6;

enum EstimateEngine {
    Model(Engine),
    Rtl(AcceleratorConfig),
    /// The board's accelerator, opened (its build read) before the first detection.
    Board(Box<Driver<Board>>),
}

/// The board's accelerator through the devices of `--uio` and `--udmabuf`.
fn open_board(a: &EstimateArgs) -> Result<Driver<Board>, InputError> {
    let mut paths = BoardPaths {
        buffer: a.udmabuf.clone(),
        ..BoardPaths::default()
    };
    if let Some(uio) = &a.uio {
        let devs: Vec<&str> = uio.split(',').map(str::trim).collect();
        let [accel, dma] = devs[..] else {
            return Err(InputError::new(format!(
                "--uio '{uio}': expected the accelerator's and the DMA's devices, ACCEL,DMA (e.g. /dev/uio0,/dev/uio1)"
            )));
        };
        paths.accel = Some(PathBuf::from(accel));
        paths.dma = Some(PathBuf::from(dma));
    }
    let board = Board::open(&paths).map_err(|e| InputError::new(format!("--engine board: {e}")))?;
    Driver::open(board).map_err(|e| InputError::new(format!("--engine board: {e}")))
}

/// The jobs on the build `hw` in Verilator, one simulation for all, through the host driver.
fn run_in_verilator(
    a: &EstimateArgs,
    hw: &AcceleratorConfig,
    jobs: &[Job],
) -> Result<Vec<RtlResult>, InputError> {
    say(&format!(
        "simulating the accelerator ({} cores) in Verilator on {} detections",
        hw.cores,
        jobs.len()
    ));
    let work = a.work.clone().unwrap_or_else(|| {
        std::env::temp_dir().join(format!("grip-estimate-rtl-{}", std::process::id()))
    });
    let failed = |e: String| {
        InputError::new(format!(
            "--engine rtl: {} (work folder {})",
            e.lines().next().unwrap_or(""),
            work.display()
        ))
    };
    let done = crate::common::progress(jobs.len() as u64, "detections in Verilator");
    done.enable_steady_tick(std::time::Duration::from_millis(500));
    let results = RtlBus::start(hw, Sim::Verilator, &work)
        .and_then(|bus| Driver::open(bus).map_err(|e| e.to_string()))
        .and_then(|mut driver| run_jobs(&mut driver, jobs, &mut |_| done.inc(1)));
    done.finish_and_clear();
    let results = results.map_err(failed)?;
    if a.work.is_none() {
        let _ = std::fs::remove_dir_all(&work);
    }
    Ok(results)
}

fn result_row(d: &DetectionEntry, obj_id: u32, pose: &Pose, weight: f64, time: f64) -> ResultRow {
    let rot = pose.rotation();
    ResultRow {
        scene_id: d.scene_id,
        im_id: d.image_id,
        obj_id,
        score: weight,
        r: [
            rot[(0, 0)],
            rot[(0, 1)],
            rot[(0, 2)],
            rot[(1, 0)],
            rot[(1, 1)],
            rot[(1, 2)],
            rot[(2, 0)],
            rot[(2, 1)],
            rot[(2, 2)],
        ],
        t: pose.t.map(|x| x * 1000.0),
        time,
    }
}

/// How a run stopped, for the summary line: " (converged)", " (stalled)" or nothing (the limit).
fn stop_note(converged: bool, stalled: bool) -> &'static str {
    if converged {
        " (converged)"
    } else if stalled {
        " (stalled)"
    } else {
        ""
    }
}

fn summary_line(
    d: &DetectionEntry,
    row: &ResultRow,
    iters: u32,
    stop: &str,
    time: f64,
    factor: u32,
    cfg: &SamplerConfig,
) -> String {
    let half = if factor == 2 {
        " at half resolution"
    } else {
        ""
    };
    // the rule `--likelihood auto` chose for this detection
    let rule = if cfg.auto_likelihood {
        format!(" ({} rule)", cfg.score.likelihood.name())
    } else {
        String::new()
    };
    format!(
        "scene {} image {} obj {} box [{:.0} {:.0} {:.0} {:.0}] score {:.2}{rule}: weight {:.4}{half} after {iters} iterations{} in {:.2} s ({:.1} ms/iteration), t = ({:.1}, {:.1}, {:.1}) mm",
        d.scene_id, d.image_id, row.obj_id, d.bbox[0], d.bbox[1], d.bbox[2], d.bbox[3], d.score, row.score,
        stop, time, 1000.0 * time / f64::from(iters.max(1)), row.t[0], row.t[1], row.t[2]
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    #[derive(Parser)]
    struct Wrap {
        #[command(flatten)]
        a: EstimateArgs,
    }

    #[test]
    fn default_options_give_the_default_sampler() {
        let cfg = cfg_of(&[]).unwrap();
        let d = SamplerConfig::default();
        assert_eq!(cfg.sigma0, d.sigma0);
        assert_eq!(cfg.sigma_min, d.sigma_min);
        assert_eq!(cfg.decay_q16, d.decay_q16);
        assert_eq!(cfg.alphas, d.alphas);
        assert_eq!(cfg.score, d.score);
        assert_eq!(cfg.start_percentiles, d.start_percentiles);
        assert_eq!(cfg.window_margin, d.window_margin);
        assert_eq!(cfg.sharpness, d.sharpness);
        assert_eq!(
            (cfg.samples, cfg.max_iterations),
            (d.samples, d.max_iterations)
        );
        // tau rounds 0.8 to 52,429 where the library default truncates to 52,428
        assert_eq!(cfg.tau_q16, 52_429);
    }

    #[test]
    fn the_stall_options_give_the_rule_and_refuse_values_out_of_range() {
        assert_eq!(cfg_of(&[]).unwrap().stall, StallRule::OFF);
        assert_eq!(
            cfg_of(&["--patience", "6", "--min-gain", "0.005"])
                .unwrap()
                .stall,
            StallRule {
                patience: 6,
                // 0.005 x 65536 = 327.68
                min_gain_q16: 328,
            }
        );
        for (opt, error) in [
            ("--patience=256", "--patience 256: expected 0..=255"),
            (
                "--min-gain=1.5",
                "--min-gain 1.5: expected a weight in [0, 1]",
            ),
            (
                "--min-gain=-0.1",
                "--min-gain -0.1: expected a weight in [0, 1]",
            ),
        ] {
            assert_eq!(cfg_of(&[opt]).unwrap_err().to_string(), error);
        }
    }

    /// The sampler of the required options and `extra`.
    fn cfg_of(extra: &[&str]) -> Result<SamplerConfig, InputError> {
        let mut args = vec![
            "x",
            "--scene",
            "s",
            "--mesh",
            "m",
            "--obj-id",
            "1",
            "--detections",
            "d",
            "--out",
            "o",
        ];
        args.extend(extra);
        sampler_config(&Wrap::parse_from(args).a)
    }
}
