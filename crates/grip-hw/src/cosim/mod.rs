//! Co-simulation: a block's circuit against its `grip-model` definition on generated cases, in
//! rust-hdl (stepping the circuit) or as emitted Verilog in Verilator or Icarus (vector files the
//! model writes, a test bench of `testbench/` that compares every output and stops at the first
//! mismatch). `grip cosim` and the tests both run through here.

pub mod accelerator;
pub mod bench;
pub mod diffuse;
pub mod draw;
pub mod pose;
pub mod raster;
pub mod resample;
pub mod schedule;
pub mod setup;
pub mod sort;
pub mod traverse;
pub mod vertex;
pub mod weight;
pub mod zbuffer;

use std::fmt;
use std::path::Path;

/// Which simulator runs the circuit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sim {
    RustHdl,
    Verilator,
    Icarus,
}

impl Sim {
    pub fn parse(s: &str) -> Result<Sim, String> {
        match s {
            "rust-hdl" => Ok(Sim::RustHdl),
            "verilator" => Ok(Sim::Verilator),
            "icarus" => Ok(Sim::Icarus),
            _ => Err(format!("--sim {s}: expected verilator, icarus or rust-hdl")),
        }
    }
}

impl fmt::Display for Sim {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Sim::RustHdl => "rust-hdl",
            Sim::Verilator => "verilator",
            Sim::Icarus => "icarus",
        })
    }
}

/// The co-simulated blocks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Block {
    Weight,
    Sort,
    Resample,
    Diffuse,
    /// The draw-weight unit between the sorter and the resampler.
    Draw,
    /// The raster core's pose-to-rotation unit.
    Pose,
    /// The raster core's vertex unit (transform, reciprocal, projection).
    Vertex,
    /// The raster core's triangle setup.
    Setup,
    /// The raster core's bounding-box traversal and depth divider.
    Traverse,
    /// The raster core's depth buffer: z-test, contour and inlier pass.
    Zbuffer,
}

impl Block {
    pub const ALL: [Block; 10] = [
        Block::Pose,
        Block::Vertex,
        Block::Setup,
        Block::Traverse,
        Block::Zbuffer,
        Block::Weight,
        Block::Sort,
        Block::Draw,
        Block::Resample,
        Block::Diffuse,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Block::Weight => "weight",
            Block::Sort => "sort",
            Block::Resample => "resample",
            Block::Diffuse => "diffuse",
            Block::Draw => "draw",
            Block::Pose => "pose",
            Block::Vertex => "vertex",
            Block::Setup => "setup",
            Block::Traverse => "traverse",
            Block::Zbuffer => "zbuffer",
        }
    }
}

/// What a co-simulation found.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Outcome {
    /// Cases whose every output matched, before the first mismatch (all of them on success).
    pub passed: usize,
    pub cases: usize,
    /// Clocks the circuit spent on all cases (its busy time, as the test bench counts it).
    pub cycles: u64,
    /// The first mismatch, when there was one.
    pub mismatch: Option<String>,
}

impl Outcome {
    /// Every one of `cases` matched.
    pub fn all(cases: usize, cycles: u64) -> Outcome {
        Outcome {
            passed: cases,
            cases,
            cycles,
            mismatch: None,
        }
    }

    /// `passed` of `cases` matched, then `mismatch`.
    pub fn failed(passed: usize, cases: usize, cycles: u64, mismatch: String) -> Outcome {
        Outcome {
            passed,
            cases,
            cycles,
            mismatch: Some(mismatch),
        }
    }

    pub fn bit_exact(&self) -> bool {
        self.passed == self.cases && self.mismatch.is_none()
    }
}

/// Run `cases` in the rust-hdl circuit (`rust_hdl`) or as emitted Verilog through the test
/// bench `bench` builds for them.
fn run_on<C: ?Sized>(
    cases: &C,
    sim: Sim,
    work: &Path,
    rust_hdl: impl FnOnce(&C) -> Outcome,
    bench: impl FnOnce(&C) -> bench::Bench,
) -> Result<Outcome, String> {
    match sim {
        Sim::RustHdl => Ok(rust_hdl(cases)),
        _ => bench::run(&bench(cases), sim, work),
    }
}

/// The names `grip cosim` accepts, in the order `grip cosim --list` prints them: every
/// [`Block`] (the raster core's stages in pipeline order, then the sampling circuits), the whole
/// raster core and the whole accelerator.
pub fn targets() -> Vec<&'static str> {
    Block::ALL
        .iter()
        .map(|b| b.name())
        .chain(["raster", "accelerator"])
        .collect()
}

/// The Verilog bench run of `block` on `cases` cases generated from `seed`.
pub fn bench_of(block: Block, cases: usize, seed: u64) -> bench::Bench {
    match block {
        Block::Weight => weight::bench(&weight::cases(cases, seed)),
        Block::Diffuse => diffuse::bench(&diffuse::cases(cases, seed)),
        Block::Sort => sort::bench(&sort::cases(cases, seed)),
        Block::Draw => draw::bench(&draw::cases(cases, seed)),
        Block::Resample => resample::bench(&resample::cases(cases, seed)),
        Block::Pose => pose::bench(&pose::cases(cases, seed)),
        Block::Vertex => vertex::bench(&vertex::cases(cases, seed)),
        Block::Setup => setup::bench(&setup::cases(cases, seed)),
        Block::Traverse => traverse::bench(&traverse::cases(cases, seed)),
        Block::Zbuffer => zbuffer::bench(&zbuffer::cases(cases, seed)),
    }
}

/// Why `--corrupt` needs a Verilog simulator.
pub const CORRUPT_NEEDS_A_BENCH: &str =
    "--corrupt: the rust-hdl simulation reads no vectors; use --sim verilator or icarus";

/// Run bench `b` with its probe's expected bit flipped, in Verilator or Icarus. A bench that can
/// fail reports a mismatch at the probe's case: the outcome's `passed` equals the probe's `case`.
pub fn run_corrupted(
    b: bench::Bench,
    sim: Sim,
    work: &Path,
) -> Result<(Outcome, bench::Probe), String> {
    if sim == Sim::RustHdl {
        return Err(CORRUPT_NEEDS_A_BENCH.into());
    }
    let b = b.corrupted()?;
    let probe = b.probe.expect("a corrupted bench has its probe");
    bench::run(&b, sim, work).map(|o| (o, probe))
}

/// Run `block` on `cases` cases generated from `seed` in `sim`; `work` is the folder for the
/// emitted Verilog, the vectors and the simulator's build (unused by rust-hdl).
pub fn run(
    block: Block,
    cases: usize,
    seed: u64,
    sim: Sim,
    work: &Path,
) -> Result<Outcome, String> {
    if cases == 0 {
        return Err("--cases 0: expected at least 1 case".into());
    }
    match block {
        Block::Weight => weight::run(&weight::cases(cases, seed), sim, work),
        Block::Diffuse => diffuse::run(&diffuse::cases(cases, seed), sim, work),
        Block::Sort => sort::run(&sort::cases(cases, seed), sim, work),
        Block::Draw => draw::run(&draw::cases(cases, seed), sim, work),
        Block::Resample => resample::run(&resample::cases(cases, seed), sim, work),
        Block::Pose => pose::run(&pose::cases(cases, seed), sim, work),
        Block::Vertex => vertex::run(&vertex::cases(cases, seed), sim, work),
        Block::Setup => setup::run(&setup::cases(cases, seed), sim, work),
        Block::Traverse => traverse::run(&traverse::cases(cases, seed), sim, work),
        Block::Zbuffer => zbuffer::run(&zbuffer::cases(cases, seed), sim, work),
    }
}

/// A block whose emitted Verilog the timing estimate reads at its test size.
pub struct TimedBlock {
    /// Short name (`grip cosim`'s where it has one).
    pub name: &'static str,
    /// Its top module.
    pub top: &'static str,
    /// The Verilog of that test size.
    pub verilog: fn() -> String,
}

/// The frame side of the raster core's timing estimate (its Verilator cases' largest).
pub const TIMED_RASTER_SIZE: u32 = 24;

/// Every block of the raster core and of the sampling stage, at the sizes their benches use.
pub fn timed_blocks() -> Vec<TimedBlock> {
    let b = |name, top, verilog| TimedBlock { name, top, verilog };
    vec![
        b("vertex", vertex::TOP, vertex::verilog),
        b("setup", setup::TOP, setup::verilog),
        b("traverse", traverse::TOP, traverse::verilog),
        b("zbuffer", zbuffer::TOP, zbuffer::verilog),
        b("raster", raster::TOP, || raster::verilog(TIMED_RASTER_SIZE)),
        b("weight", weight::TOP, weight::verilog),
        b("sort", sort::TOP, sort::verilog),
        b("draw", draw::TOP, draw::verilog),
        b("resample", resample::TOP, resample::verilog),
        b("diffuse", diffuse::TOP, diffuse::verilog),
    ]
}
