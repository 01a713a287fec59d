//! Co-simulation of the whole accelerator against the model: a host program (register writes,
//! load-stream words, a start) runs the emitted `grip_accelerator`, and every trace word (every
//! scored sample of every iteration: pose, weight, index, iteration), the iteration count, the
//! convergence flag and the best pose and weight must equal `FixedEngine::run` with its trace.

use super::schedule::{in_launch_order, launch_order, sample_work, ClockFloor};
use crate::accelerator::regmap::{self, load_kind};
use crate::accelerator::top::{Accelerator, AcceleratorConfig, MAX_SAMPLES};
use crate::axi::{stream_lanes, stream_word};
use crate::flow::saif::{Activity, SaifView};
use crate::prim::dsp_mul::wrap;
use crate::sim::cycle;
use crate::verify::bench::{Bench, Probe};
use crate::verify::{Outcome, Sim};
use grip_model::camera::{Camera, CameraQ, Frame};
use grip_model::compare::frame_for_pose;
use grip_model::likelihood::{Likelihood, Observation};
use grip_model::raster::Cull;
use grip_model::rng::HwRng;
use grip_model::sampling::{start, Detection, Estimate, FixedEngine, SamplerConfig, MAX_SHARPNESS};
use grip_model::stimulus::{random_view_pose, SplitMix64};
use grip_model::synthetic::observe;
use grip_model::{Mesh, MeshQ, PoseQ};
use rust_hdl::prelude::*;
use std::path::Path;

use super::{circuit, verilog, TOP};

/// One detection's estimate as the host hands it to the accelerator.
#[derive(Clone, Debug)]
pub struct Job {
    pub mesh: MeshQ,
    pub cam: CameraQ,
    /// The full observation image; the accelerator gets the frame's window of it.
    pub obs: Observation,
    pub frame: Frame,
    pub det: Detection,
    pub cfg: SamplerConfig,
    pub start: Vec<PoseQ>,
    pub seed: u64,
    /// LAUNCH_ORDER: launch each iteration's samples in launch-key order
    /// ([`super::schedule::launch_order`]) rather than sample order. The results are the same;
    /// the trace order and the clocks are not.
    pub launch_ordered: bool,
}

/// A 256-bit stream word as eight 32-bit lanes, lane 0 least significant.
pub type Word = [u32; 8];

/// One step of the host program.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Op {
    /// AXI4-Lite write: offset, value.
    Write(u32, u32),
    /// A load-stream word.
    Stream(Word),
    /// Write CONTROL with this value (a start).
    Run(u32),
    /// The next trace word must be this, with `tlast` as given.
    Trace(Word, bool),
    /// Wait until STATUS says done.
    WaitDone,
    /// AXI4-Lite read: offset, the value it must return.
    Expect(u32, u32),
    /// AXI4-Lite read whose value is reported (the RTL's own answer, not compared).
    Print(u32),
    /// This many clocks with the trace port's back-pressure, its words taken and not compared
    /// (a run to be cut short: [`Op::Run`] with no [`Op::Trace`] after it, then this).
    Clocks(u32),
    /// CONTROL's abort, then wait until STATUS says not busy (trace words not compared).
    Abort,
    /// `aresetn` low for this many clocks (no AXI channel may be valid or ready meanwhile, nor in
    /// the clock after), then wait until STATUS says not busy.
    Reset(u32),
}

/// What the accelerator answered for one job ([`Job::readback_program`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RtlResult {
    pub best: PoseQ,
    pub best_weight: u32,
    pub iterations: u32,
    pub converged: bool,
    /// The stall rule stopped the run.
    pub stalled: bool,
    /// Clocks of the run (CYCLES).
    pub cycles: u64,
}

/// The registers a readback program prints, in order.
pub const READBACK: [u32; 10] = [
    regmap::STATUS,
    regmap::ITERATIONS,
    regmap::CYCLES,
    regmap::BEST_TX,
    regmap::BEST_TY,
    regmap::BEST_TZ,
    regmap::BEST_ROLL,
    regmap::BEST_PITCH,
    regmap::BEST_YAW,
    regmap::BEST_WEIGHT,
];

impl Job {
    /// Why the job does not fit the accelerator, if it does not.
    pub fn check(&self, hw: &AcceleratorConfig) -> Result<(), String> {
        let c = &self.cfg;
        let m = self.start.len();
        if m == 0 || m > MAX_SAMPLES || m != c.samples {
            return Err(format!(
                "{m} start poses for M = {}: the accelerator runs 1..={MAX_SAMPLES}",
                c.samples
            ));
        }
        if c.coarse_step != crate::blocks::resampler::STEP {
            return Err(format!(
                "coarse threshold step {}: the resampler's table has steps of {}",
                c.coarse_step,
                crate::blocks::resampler::STEP
            ));
        }
        if self.frame.size as usize > hw.max_size || self.frame.size != c.size {
            return Err(format!(
                "frame side {}: the accelerator was built for at most {}",
                self.frame.size, hw.max_size
            ));
        }
        if self.mesh.vertices.len() > hw.max_vertices
            || self.mesh.triangles.len() > hw.max_triangles
        {
            return Err(format!(
                "mesh of {} vertices and {} triangles: the cores hold {} and {}",
                self.mesh.vertices.len(),
                self.mesh.triangles.len(),
                hw.max_vertices,
                hw.max_triangles
            ));
        }
        if c.max_iterations > 0xFFFF {
            return Err(format!("{} iterations: at most 65535", c.max_iterations));
        }
        if c.decay_q16 > 0x10000 {
            return Err(format!("decay {:#x}: at most 1.0 (0x10000)", c.decay_q16));
        }
        for &s in c.sigma0.iter().chain(&c.sigma_min) {
            if s > 0x1FFFF {
                return Err(format!("sigma {s}: at most 0x1FFFF (17 bits)"));
            }
        }
        if c.sharpness > MAX_SHARPNESS {
            return Err(format!(
                "sharpness {}: at most {MAX_SHARPNESS}",
                c.sharpness
            ));
        }
        if c.tau_q16 > 0x1FFFF {
            return Err(format!("tau {:#x}: at most 17 bits", c.tau_q16));
        }
        if c.alphas.box_score > 0x1FFFF || c.alphas.raw > 0x1FFFF || c.alphas.edge > 0x1FFFF {
            return Err("alphas: at most 17 bits each".into());
        }
        // the model's own limits of the stall rule are the registers'
        c.stall.validate().map_err(|e| e.to_string())?;
        Ok(())
    }

    /// The model's run with every iteration's samples and weights.
    pub fn expected(&self) -> Estimate<PoseQ, u32> {
        let e = FixedEngine::new(
            self.mesh.clone(),
            self.cam,
            &self.obs,
            self.frame,
            &self.det,
            &self.cfg,
        );
        e.run(&self.start, self.seed, true)
    }

    /// Every iteration's clock floors ([`ClockFloor`]) of the model's run `est` (with its trace)
    /// on `cores` cores: each iteration's samples rendered by the model, in the job's launch order.
    pub fn iteration_floors(&self, est: &Estimate<PoseQ, u32>, cores: usize) -> Vec<ClockFloor> {
        est.trace
            .iter()
            .map(|it| {
                let work = sample_work(&self.mesh, self.cam, &self.frame, &self.cfg, &it.poses);
                ClockFloor::of(
                    &in_launch_order(&work, &it.poses, self.launch_ordered),
                    cores,
                )
            })
            .collect()
    }

    /// The clocks of the resampling phases of the model's run `est`
    /// ([`super::schedule::resample_phase_clocks`] with the job's seed).
    pub fn resample_clocks(&self, est: &Estimate<PoseQ, u32>) -> Vec<u64> {
        super::schedule::resample_phase_clocks(est, &self.cfg, self.seed, self.launch_ordered)
    }

    /// The clocks spent once before the first iteration: the start poses' key sort
    /// ([`super::schedule::order_clocks`]).
    pub fn once_clocks(&self) -> u64 {
        super::schedule::order_clocks(self.start.len(), self.launch_ordered)
    }

    /// The register writes of the job (everything but CONTROL).
    pub fn registers(&self) -> Vec<(u32, u32)> {
        let c = &self.cfg;
        let rng = HwRng::new(self.seed);
        let q = &self.cam;
        vec![
            (regmap::SAMPLES, c.samples as u32),
            (regmap::MAX_ITERATIONS, c.max_iterations),
            (regmap::VERTICES, self.mesh.vertices.len() as u32),
            (regmap::TRIANGLES, self.mesh.triangles.len() as u32),
            (regmap::FX, wrap(q.fx, 21) as u32),
            (regmap::FY, wrap(q.fy, 21) as u32),
            (regmap::CX, wrap(q.cx, 22) as u32),
            (regmap::CY, wrap(q.cy, 22) as u32),
            (regmap::U0, self.frame.u0),
            (regmap::V0, self.frame.v0),
            (regmap::SIZE, self.frame.size),
            (regmap::CULL, u32::from(c.cull == Cull::Back)),
            (
                regmap::EPSILON,
                u32::from(c.score.epsilon_mm)
                    | (u32::from(c.score.likelihood == Likelihood::Occlusion)
                        << regmap::EPSILON_OCCLUSION_BIT),
            ),
            (regmap::DEPTH_STEP, u32::from(c.score.depth_step_mm)),
            (regmap::SCORE, self.det.score_q16()),
            (regmap::ALPHA_BOX, c.alphas.box_score),
            (regmap::ALPHA_RAW, c.alphas.raw),
            (regmap::ALPHA_EDGE, c.alphas.edge),
            (regmap::TAU, c.tau_q16),
            (regmap::DECAY, c.decay_q16),
            (regmap::SIGMA0_X, c.sigma0[0]),
            (regmap::SIGMA0_Y, c.sigma0[1]),
            (regmap::SIGMA0_Z, c.sigma0[2]),
            (regmap::SIGMA0_ROLL, c.sigma0[3]),
            (regmap::SIGMA0_PITCH, c.sigma0[4]),
            (regmap::SIGMA0_YAW, c.sigma0[5]),
            (regmap::SIGMA_MIN_X, c.sigma_min[0]),
            (regmap::SIGMA_MIN_Y, c.sigma_min[1]),
            (regmap::SIGMA_MIN_Z, c.sigma_min[2]),
            (regmap::SIGMA_MIN_ROLL, c.sigma_min[3]),
            (regmap::SIGMA_MIN_PITCH, c.sigma_min[4]),
            (regmap::SIGMA_MIN_YAW, c.sigma_min[5]),
            (regmap::SEED_X, rng.dof[0].0),
            (regmap::SEED_Y, rng.dof[1].0),
            (regmap::SEED_Z, rng.dof[2].0),
            (regmap::SEED_ROLL, rng.dof[3].0),
            (regmap::SEED_PITCH, rng.dof[4].0),
            (regmap::SEED_YAW, rng.dof[5].0),
            (regmap::SEED_RESAMPLE, rng.resample.0),
            (regmap::SHARPNESS, c.sharpness),
            (regmap::LAUNCH_ORDER, u32::from(self.launch_ordered)),
            (regmap::PATIENCE, c.stall.patience),
            (regmap::MIN_GAIN, c.stall.min_gain_q16),
        ]
    }

    /// The load stream: mesh, observation window, start poses.
    pub fn load_words(&self) -> Vec<Word> {
        let header = |kind: u32, n: usize| [kind, n as u32, 0, 0, 0, 0, 0, 0];
        let mut w = vec![header(load_kind::VERTICES, self.mesh.vertices.len())];
        w.extend(self.mesh.vertices.iter().map(|v| {
            let l = |x: i32| wrap(i64::from(x), 20) as u32;
            [l(v[0]), l(v[1]), l(v[2]), 0, 0, 0, 0, 0]
        }));
        w.push(header(load_kind::TRIANGLES, self.mesh.triangles.len()));
        w.extend(
            self.mesh
                .triangles
                .iter()
                .map(|t| [t[0], t[1], t[2], 0, 0, 0, 0, 0]),
        );
        let s = self.frame.size;
        w.push(header(load_kind::OBSERVATION, (s * s) as usize));
        for j in 0..s {
            for i in 0..s {
                let o = ((self.frame.v0 + j) * self.obs.width + self.frame.u0 + i) as usize;
                let word = u32::from(self.obs.depth[o]) | (u32::from(self.obs.edges[o]) << 16);
                w.push([word, 0, 0, 0, 0, 0, 0, 0]);
            }
        }
        w.extend(self.pose_words());
        w
    }

    /// The start poses' part of the load stream (header and payload): all that must be loaded
    /// again after an abort or a reset.
    pub fn pose_words(&self) -> Vec<Word> {
        let mut w = vec![[load_kind::POSES, self.start.len() as u32, 0, 0, 0, 0, 0, 0]];
        w.extend(self.start.iter().map(pose_lanes));
        w
    }

    /// The register writes and load-stream words every program starts with.
    pub fn load_program(&self) -> Vec<Op> {
        let mut ops: Vec<Op> = self
            .registers()
            .into_iter()
            .map(|(a, v)| Op::Write(a, v))
            .collect();
        ops.extend(self.load_words().into_iter().map(Op::Stream));
        ops
    }

    /// The host program without expectations: load, run without the trace, print the result
    /// registers ([`READBACK`]).
    pub fn readback_program(&self) -> Vec<Op> {
        let mut ops = self.load_program();
        ops.push(Op::Run(1));
        ops.push(Op::WaitDone);
        ops.extend(READBACK.iter().map(|&r| Op::Print(r)));
        ops
    }

    /// The whole host program with the model's expectations.
    pub fn program(&self) -> Vec<Op> {
        let mut ops = self.load_program();
        ops.extend(self.run_program());
        ops
    }

    /// Runs cut short, then the whole run: load; for each of `cuts` (clocks), the start poses of
    /// `cut_short` (another job on the same mesh and window) and a run with the trace, stopped
    /// after that many clocks by an abort (even entries) or by `aresetn` held low for 16 clocks
    /// (odd ones), then the idle STATUS checked; then this job's start poses again and
    /// [`Job::run_program`]. Nothing of a cut-short run may reach the next: its half-rendered
    /// depth buffers hold other poses' pixels.
    pub fn interrupted_program(&self, cut_short: &Job, cuts: &[u32]) -> Vec<Op> {
        let mut ops = self.load_program();
        for (k, &c) in cuts.iter().enumerate() {
            ops.extend(cut_short.pose_words().into_iter().map(Op::Stream));
            ops.push(Op::Run(regmap::CONTROL_START | regmap::CONTROL_TRACE));
            ops.push(Op::Clocks(c));
            ops.push(if k % 2 == 0 { Op::Abort } else { Op::Reset(16) });
            ops.push(Op::Expect(regmap::STATUS, 0));
        }
        ops.extend(self.pose_words().into_iter().map(Op::Stream));
        ops.extend(self.run_program());
        ops
    }

    /// A run of the loaded job with the trace, and every expectation of the model: every trace
    /// word, the status and the result registers.
    pub fn run_program(&self) -> Vec<Op> {
        let e = self.expected();
        let mut ops = vec![Op::Run(regmap::CONTROL_START | regmap::CONTROL_TRACE)];
        for (it, rec) in e.trace.iter().enumerate() {
            let m = rec.poses.len();
            let order = launch_order(&rec.poses, self.launch_ordered);
            for (k, &s) in order.iter().enumerate() {
                let mut word = pose_lanes(&rec.poses[s]);
                word[6] = rec.weights[s];
                word[7] = s as u32 | ((it as u32) << 16);
                ops.push(Op::Trace(word, k + 1 == m));
            }
        }
        ops.push(Op::WaitDone);
        let b = pose_lanes(&e.best);
        ops.extend([
            Op::Expect(
                regmap::STATUS,
                regmap::STATUS_DONE
                    | if e.converged {
                        regmap::STATUS_CONVERGED
                    } else {
                        0
                    }
                    | if e.stalled { regmap::STATUS_STALLED } else { 0 },
            ),
            Op::Expect(regmap::ITERATIONS, e.iterations),
        ]);
        ops.extend(
            regmap::BEST_POSE
                .iter()
                .zip(b)
                .map(|(&r, lane)| Op::Expect(r, lane)),
        );
        ops.push(Op::Expect(regmap::BEST_WEIGHT, e.best_weight));
        ops
    }
}

/// A pose in the stream's lanes 0-5.
pub fn pose_lanes(p: &PoseQ) -> Word {
    let t = |x: i32| wrap(i64::from(x), 25) as u32;
    [
        t(p.t[0]),
        t(p.t[1]),
        t(p.t[2]),
        u32::from(p.rpy[0]),
        u32::from(p.rpy[1]),
        u32::from(p.rpy[2]),
        0,
        0,
    ]
}

/// The pose of a trace word or best-pose registers.
pub fn pose_from_lanes(l: &[u32]) -> PoseQ {
    let t = |x: u32| ((x << 7) as i32) >> 7;
    PoseQ {
        t: [t(l[0]), t(l[1]), t(l[2])],
        rpy: [l[3] as u16, l[4] as u16, l[5] as u16],
    }
}

/// A generated detection of `mesh`: the object at a random view `distance` metres away, its exact
/// depth with eq. 6 edges as the observation, a box around its projected centre scored 0.9, and
/// the model's start poses for it.
pub fn job_for_mesh(
    mesh: &Mesh,
    size: u32,
    samples: usize,
    iterations: u32,
    seed: u64,
    distance: (f64, f64),
) -> Result<Job, String> {
    let cam = Camera::default();
    let mq = mesh.quantize(&grip_model::MeshCapacity::default())?;
    let mut r = SplitMix64::new(seed);
    let truth = random_view_pose(&mut r, &cam, distance.0, distance.1, 20.0);
    let obs = observe(mesh, &cam, &truth, 1500);
    let (u, v) = cam
        .project(truth.t)
        .ok_or("the view is behind the camera")?;
    let half = f64::from(size) / 3.0;
    let det = Detection {
        bbox: [u - half, v - half, 2.0 * half, 2.0 * half],
        score: 0.9,
    };
    let cfg = SamplerConfig {
        samples,
        max_iterations: iterations,
        size,
        ..SamplerConfig::default()
    };
    cfg.validate().map_err(|e| e.to_string())?;
    let st = start(&det, &obs, &cam, mesh, &cfg).map_err(|e| e.to_string())?;
    // keep the frame inside the image as the box moves near a border
    let frame = if st.frame.size == size {
        st.frame
    } else {
        frame_for_pose(&cam, truth.t, size).map_err(|e| e.to_string())?
    };
    Ok(Job {
        mesh: mq,
        cam: cam.quantize(),
        obs: st.view(&obs),
        frame,
        det,
        cfg,
        start: st.poses.iter().map(|p| p.quantize()).collect(),
        seed,
        launch_ordered: true,
    })
}

/// `job` scored by the occlusion rule (EPSILON bit 16) against its observation with a bar in
/// front of the object: the middle third of the frame's rows observed at
/// [`crate::raster_core::cosim::OCCLUDER_MM`], with no edges.
pub fn with_occluder(mut job: Job) -> Job {
    job.cfg.score.likelihood = Likelihood::Occlusion;
    let w = job.obs.width as usize;
    let (u0, v0, size) = (
        job.frame.u0 as usize,
        job.frame.v0 as usize,
        job.frame.size as usize,
    );
    for j in v0 + size / 3..v0 + 2 * size / 3 {
        let row = j * w + u0..j * w + u0 + size;
        job.obs.depth[row.clone()].fill(crate::raster_core::cosim::OCCLUDER_MM);
        job.obs.edges[row].fill(false);
    }
    job
}

fn settle(u: &mut Accelerator) {
    assert!(simulate(u, 200), "logic did not settle");
}

fn tick(u: &mut Accelerator) {
    cycle(u, |u| &mut u.clock);
}

/// Clock until a clock in which `sample` (read with the inputs settled, before the edge) gives a
/// value: the handshake of a valid/ready pair. Returns that value.
fn clock_until<T>(u: &mut Accelerator, sample: impl Fn(&Accelerator) -> Option<T>) -> T {
    loop {
        settle(u);
        let seen = sample(u);
        tick(u);
        if let Some(v) = seen {
            return v;
        }
    }
}

fn axi_write(u: &mut Accelerator, addr: u32, data: u32) {
    u.s_axil.awaddr.next = u64::from(addr).to_bits();
    u.s_axil.wdata.next = u64::from(data).to_bits();
    u.s_axil.wstrb.next = 0xFu64.to_bits();
    u.s_axil.awvalid.next = true;
    u.s_axil.wvalid.next = true;
    clock_until(u, |u| u.s_axil.awready.val().then_some(()));
    u.s_axil.awvalid.next = false;
    u.s_axil.wvalid.next = false;
    u.s_axil.bready.next = true;
    clock_until(u, |u| u.s_axil.bvalid.val().then_some(()));
    u.s_axil.bready.next = false;
}

fn axi_read(u: &mut Accelerator, addr: u32) -> u32 {
    u.s_axil.araddr.next = u64::from(addr).to_bits();
    u.s_axil.arvalid.next = true;
    clock_until(u, |u| u.s_axil.arready.val().then_some(()));
    u.s_axil.arvalid.next = false;
    u.s_axil.rready.next = true;
    let d = clock_until(u, |u| {
        u.s_axil
            .rvalid
            .val()
            .then(|| u.s_axil.rdata.val().to_u64() as u32)
    });
    u.s_axil.rready.next = false;
    d
}

fn stream(u: &mut Accelerator, w: &Word) {
    u.s_axis.tdata.next = stream_word(w);
    u.s_axis.tvalid.next = true;
    clock_until(u, |u| u.s_axis.tready.val().then_some(()));
    u.s_axis.tvalid.next = false;
}

/// The number of checks in a program (trace words and register reads).
pub fn checks(ops: &[Op]) -> usize {
    ops.iter()
        .filter(|o| matches!(o, Op::Trace(..) | Op::Expect(..)))
        .count()
}

/// The program in the rust-hdl accelerator; `tready` of the trace port follows a fixed
/// pseudo-random pattern (back-pressure). `cycles` is the CYCLES register of the run.
pub fn run_rust_hdl(hw: &AcceleratorConfig, ops: &[Op]) -> Outcome {
    run_rust_hdl_printing(hw, ops).0
}

/// [`run_rust_hdl`], also returning the values of the [`Op::Print`] reads.
pub fn run_rust_hdl_printing(hw: &AcceleratorConfig, ops: &[Op]) -> (Outcome, Vec<(u32, u32)>) {
    let mut printed = Vec::new();
    let o = rust_hdl_program(hw, ops, &mut printed);
    (o, printed)
}

fn rust_hdl_program(hw: &AcceleratorConfig, ops: &[Op], printed: &mut Vec<(u32, u32)>) -> Outcome {
    let mut u = circuit(hw);
    let cases = checks(ops);
    let (mut passed, mut cycles) = (0usize, 0u64);
    let mut lfsr = 0xACE1u16;
    let mut k = 0;
    let limit = 2_000_000_000u64;
    while k < ops.len() {
        match &ops[k] {
            Op::Write(a, v) => axi_write(&mut u, *a, *v),
            Op::Stream(w) => stream(&mut u, w),
            Op::Run(c) => {
                axi_write(&mut u, regmap::CONTROL, *c);
                // receive the trace words that follow
                let mut clocks = 0u64;
                while let Some(Op::Trace(want, last)) = ops.get(k + 1) {
                    lfsr = (lfsr >> 1) ^ (0u16.wrapping_sub(lfsr & 1) & 0xB400);
                    u.m_axis.tready.next = lfsr & 3 != 0;
                    settle(&mut u);
                    if u.m_axis.tvalid.val() && u.m_axis.tready.val() {
                        let got = stream_lanes(u.m_axis.tdata.val());
                        let got_last = u.m_axis.tlast.val();
                        if got != *want || got_last != *last {
                            return Outcome::failed(
                                passed,
                                cases,
                                cycles,
                                format!(
                                    "mismatch: trace word {passed}: {got:08x?} last {got_last}, expected {want:08x?} last {last}"
                                ),
                            );
                        }
                        passed += 1;
                        k += 1;
                    }
                    tick(&mut u);
                    clocks += 1;
                    if clocks > limit {
                        return Outcome::failed(
                            passed,
                            cases,
                            cycles,
                            "mismatch: no trace word".into(),
                        );
                    }
                }
            }
            Op::Trace(..) => unreachable!("trace words follow a run"),
            Op::WaitDone => {
                u.m_axis.tready.next = true;
                loop {
                    settle(&mut u);
                    if u.m_axis.tvalid.val() {
                        return Outcome::failed(
                            passed,
                            cases,
                            cycles,
                            "mismatch: a trace word beyond the model's".into(),
                        );
                    }
                    if !u.busy.val() {
                        break;
                    }
                    tick(&mut u);
                }
                cycles += u64::from(axi_read(&mut u, regmap::CYCLES));
            }
            Op::Print(a) => {
                printed.push((*a, axi_read(&mut u, *a)));
            }
            Op::Clocks(n) => {
                for _ in 0..*n {
                    lfsr = (lfsr >> 1) ^ (0u16.wrapping_sub(lfsr & 1) & 0xB400);
                    u.m_axis.tready.next = lfsr & 3 != 0;
                    tick(&mut u);
                }
                u.m_axis.tready.next = false;
            }
            Op::Abort => {
                u.m_axis.tready.next = true;
                axi_write(&mut u, regmap::CONTROL, regmap::CONTROL_ABORT);
                while axi_read(&mut u, regmap::STATUS) & regmap::STATUS_BUSY != 0 {}
                u.m_axis.tready.next = false;
            }
            Op::Reset(n) => {
                u.m_axis.tready.next = true;
                u.aresetn.next = false;
                for k in 0..=*n {
                    // the clock after the reset too (the registered reset still holds)
                    u.aresetn.next = k == *n;
                    settle(&mut u);
                    let live = [
                        u.s_axil.awready.val(),
                        u.s_axil.wready.val(),
                        u.s_axil.bvalid.val(),
                        u.s_axil.arready.val(),
                        u.s_axil.rvalid.val(),
                        u.s_axis.tready.val(),
                        u.m_axis.tvalid.val(),
                    ];
                    if live.iter().any(|&b| b) {
                        return Outcome::failed(
                            passed,
                            cases,
                            cycles,
                            format!("mismatch: an AXI channel valid or ready in reset: {live:?}"),
                        );
                    }
                    tick(&mut u);
                }
                while axi_read(&mut u, regmap::STATUS) & regmap::STATUS_BUSY != 0 {}
                u.m_axis.tready.next = false;
            }
            Op::Expect(a, v) => {
                let got = axi_read(&mut u, *a);
                if got != *v {
                    let name = regmap::at(*a).map_or("?", |r| r.name);
                    return Outcome::failed(
                        passed,
                        cases,
                        cycles,
                        format!("mismatch: {name} = {got:#x}, expected {v:#x}"),
                    );
                }
                passed += 1;
            }
        }
        k += 1;
    }
    Outcome::all(cases, cycles)
}

/// One vector entry: op code, argument, 256-bit data, as 80 hex digits.
fn entry(op: u32, arg: u32, data: &Word) -> String {
    let mut s = format!("{op:08x}{arg:08x}");
    for l in data.iter().rev() {
        s += &format!("{l:08x}");
    }
    s.push('\n');
    s
}

/// The program as the bench's vector file (op codes in `testbench/tb_accelerator.v`).
pub fn vectors(ops: &[Op]) -> String {
    let z = [0u32; 8];
    let one = |v: u32| [v, 0, 0, 0, 0, 0, 0, 0];
    ops.iter()
        .map(|o| match o {
            Op::Write(a, v) => entry(1, *a, &one(*v)),
            Op::Stream(w) => entry(2, 0, w),
            Op::Run(c) => entry(3, regmap::CONTROL, &one(*c)),
            Op::Trace(w, last) => entry(4, u32::from(*last), w),
            Op::WaitDone => entry(5, regmap::STATUS, &z),
            Op::Expect(a, v) => entry(6, *a, &one(*v)),
            Op::Print(a) => entry(7, *a, &z),
            Op::Clocks(n) => entry(8, *n, &z),
            Op::Abort => entry(9, regmap::CONTROL, &z),
            Op::Reset(n) => entry(10, *n, &z),
        })
        .collect()
}

/// The bench's widths and the offsets of the registers it uses itself, from the AXI ports'
/// interfaces and the register map.
fn bench_params() -> Vec<(&'static str, String)> {
    let mut params = crate::axi::bench_params();
    params.extend([
        ("CONTROL", regmap::CONTROL.to_string()),
        ("STATUS", regmap::STATUS.to_string()),
        ("CYCLES", regmap::CYCLES.to_string()),
    ]);
    params
}

/// The bench run of `ops` on the accelerator built as `hw`.
pub fn bench(hw: &AcceleratorConfig, ops: &[Op]) -> Bench {
    bench_of_rtl(TOP, verilog(hw), Vec::new(), ops)
}

/// The bench run of `ops` on the design `rtl` whose top module is `top`.
fn bench_of_rtl(top: &'static str, rtl: String, defines: Vec<&'static str>, ops: &[Op]) -> Bench {
    Bench {
        top,
        rtl,
        tb_name: "tb_accelerator",
        tb_text: include_str!("tb_accelerator.v"),
        vectors: vectors(ops),
        params: bench_params(),
        args: Vec::new(),
        defines,
        cases: checks(ops),
        probe: probe(ops),
    }
}

/// The middle check: lane 0's lowest bit of its expected trace word or register value (none in
/// a program without checks).
fn probe(ops: &[Op]) -> Option<Probe> {
    let middle = checks(ops) / 2;
    let (entry, _) = ops
        .iter()
        .enumerate()
        .filter(|(_, o)| matches!(o, Op::Trace(..) | Op::Expect(..)))
        .nth(middle)?;
    Some(Probe {
        entry,
        bit: 0,
        case: middle,
    })
}

/// The jobs' programs one after the other, each job checked against the build first.
fn programs(hw: &AcceleratorConfig, jobs: &[Job]) -> Result<Vec<Op>, String> {
    for j in jobs {
        j.check(hw)?;
    }
    Ok(jobs.iter().flat_map(|j| j.program()).collect())
}

/// Which top module a bench drives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Design {
    /// `grip_accelerator` itself.
    Accelerator,
    /// `grip build`'s block-design wrapper `grip_accelerator_bd` around it.
    BlockDesign,
}

/// The bench run of the jobs one after the other on one accelerator build.
pub fn bench_of_jobs(
    hw: &AcceleratorConfig,
    jobs: &[Job],
    design: Design,
) -> Result<Bench, String> {
    let ops = programs(hw, jobs)?;
    Ok(match design {
        Design::Accelerator => bench(hw, &ops),
        Design::BlockDesign => bench_through_block_design(hw, &ops),
    })
}

/// [`bench`] through the block-design wrapper: the RTL files `grip build` writes (the shared
/// raster core, the accelerator, `grip_accelerator_bd`) and its AXI ports.
pub fn bench_through_block_design(hw: &AcceleratorConfig, ops: &[Op]) -> Bench {
    let rtl: String = crate::flow::rtl::files(hw)
        .into_iter()
        .map(|(_, text)| text)
        .collect();
    bench_of_rtl(crate::flow::rtl::WRAPPER, rtl, vec!["BLOCK_DESIGN"], ops)
}

/// The jobs one after the other through the block-design wrapper of the build `hw`, in
/// Verilator or Icarus: what `grip build` ships, checked word for word against the model.
/// `on_line` gets every line the bench prints (for progress).
pub fn run_through_block_design(
    hw: &AcceleratorConfig,
    jobs: &[Job],
    sim: Sim,
    work: &Path,
    on_line: &mut dyn FnMut(&str),
) -> Result<Outcome, String> {
    let b = bench_of_jobs(hw, jobs, Design::BlockDesign)?;
    crate::verify::bench::run_streaming(&b, sim, work, on_line).map(|(o, _, _)| o)
}

/// A detection's switching activity: `job` run through the block-design wrapper of the build
/// `hw` in Verilator with the bench's VCD dump (from the start on: the run and the read-back,
/// not the configuration and the load stream), streamed into [`Activity`] as it is written, and
/// checked word for word against the model as every run is. The activity's nets are under
/// [`ACTIVITY_ROOT`], its clock [`ACTIVITY_CLOCK`].
pub fn activity(
    hw: &AcceleratorConfig,
    job: &Job,
    work: &Path,
    on_line: &mut dyn FnMut(&str),
) -> Result<(Outcome, Activity), String> {
    let b = bench_of_jobs(hw, std::slice::from_ref(job), Design::BlockDesign)?;
    crate::verify::bench::run_with_activity(&b, work, on_line)
}

/// The design's scope in the bench's VCD (Verilator's `TOP`, the bench, its `dut`).
pub const ACTIVITY_ROOT: &str = "TOP.tb_accelerator.dut";
/// The bench's clock in its VCD.
pub const ACTIVITY_CLOCK: &str = "TOP.tb_accelerator.clock";

/// The SAIF of an [`activity`] for the Vivado flow's `read_saif`: the design's nets at their
/// paths in the block design, in time of the 200 MHz clock.
pub fn activity_saif(a: &Activity) -> Result<String, String> {
    use crate::flow::vivado::{CLOCK_HZ, SAIF_INSTANCE};
    a.saif_view(
        "grip report --activity (Verilator VCD)",
        &SaifView {
            root: ACTIVITY_ROOT,
            instance: &SAIF_INSTANCE,
            clock: ACTIVITY_CLOCK,
            period_ps: 1_000_000_000_000 / CLOCK_HZ,
        },
    )
}

/// A host program on one build of `design`: in rust-hdl (the accelerator itself) or a bench.
pub fn run_ops(
    hw: &AcceleratorConfig,
    ops: &[Op],
    design: Design,
    sim: Sim,
    work: &Path,
) -> Result<Outcome, String> {
    match (sim, design) {
        (Sim::RustHdl, _) => Ok(run_rust_hdl(hw, ops)),
        (_, Design::Accelerator) => crate::verify::bench::run(&bench(hw, ops), sim, work),
        (_, Design::BlockDesign) => {
            crate::verify::bench::run(&bench_through_block_design(hw, ops), sim, work)
        }
    }
}

/// The jobs one after the other on one accelerator build (rust-hdl or a bench).
pub fn run(hw: &AcceleratorConfig, jobs: &[Job], sim: Sim, work: &Path) -> Result<Outcome, String> {
    let ops = programs(hw, jobs)?;
    match sim {
        Sim::RustHdl => Ok(run_rust_hdl(hw, &ops)),
        _ => crate::verify::bench::run(&bench(hw, &ops), sim, work),
    }
}

/// Parse the `read <offset> <value>` lines of a bench transcript.
pub fn printed_reads(text: &str) -> Vec<(u32, u32)> {
    text.lines()
        .filter_map(|l| {
            let mut w = l.trim().strip_prefix("read ")?.split_whitespace();
            Some((
                u32::from_str_radix(w.next()?, 16).ok()?,
                u32::from_str_radix(w.next()?, 16).ok()?,
            ))
        })
        .collect()
}

/// The results of readback programs from their printed reads ([`READBACK`] per job).
pub fn results_from_reads(reads: &[(u32, u32)], jobs: usize) -> Result<Vec<RtlResult>, String> {
    if reads.len() != jobs * READBACK.len()
        || reads
            .iter()
            .enumerate()
            .any(|(k, r)| r.0 != READBACK[k % READBACK.len()])
    {
        return Err(format!(
            "the accelerator answered {} register reads, expected {}",
            reads.len(),
            jobs * READBACK.len()
        ));
    }
    Ok(reads
        .chunks(READBACK.len())
        .map(|c| {
            let v: Vec<u32> = c.iter().map(|r| r.1).collect();
            RtlResult {
                converged: v[0] & regmap::STATUS_CONVERGED != 0,
                stalled: v[0] & regmap::STATUS_STALLED != 0,
                iterations: v[1],
                cycles: u64::from(v[2]),
                best: pose_from_lanes(&v[3..9]),
                best_weight: v[9],
            }
        })
        .collect())
}

/// Run the jobs' readback programs on the accelerator (one simulation for all jobs) and return
/// what the accelerator answered for each.
pub fn estimate(
    hw: &AcceleratorConfig,
    jobs: &[Job],
    sim: Sim,
    work: &Path,
) -> Result<Vec<RtlResult>, String> {
    estimate_with_progress(hw, jobs, sim, work, &mut |_| {})
}

/// [`estimate`], calling `on_done(k)` when the simulation has answered job k's registers.
pub fn estimate_with_progress(
    hw: &AcceleratorConfig,
    jobs: &[Job],
    sim: Sim,
    work: &Path,
    on_done: &mut dyn FnMut(usize),
) -> Result<Vec<RtlResult>, String> {
    for j in jobs {
        j.check(hw)?;
    }
    let ops: Vec<Op> = jobs.iter().flat_map(|j| j.readback_program()).collect();
    let reads = match sim {
        Sim::RustHdl => run_rust_hdl_printing(hw, &ops).1,
        _ => {
            let mut reads = 0usize;
            let mut count = |line: &str| {
                if line.trim_start().starts_with("read ") {
                    reads += 1;
                    if reads.is_multiple_of(READBACK.len()) {
                        on_done(reads / READBACK.len() - 1);
                    }
                }
            };
            let (_, text, _) =
                crate::verify::bench::run_streaming(&bench(hw, &ops), sim, work, &mut count)?;
            printed_reads(&text)
        }
    };
    results_from_reads(&reads, jobs.len())
}
