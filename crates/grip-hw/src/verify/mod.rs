//! Co-simulation: a block's circuit against its `grip-model` definition on generated cases, in
//! rust-hdl (stepping the circuit) or as emitted Verilog in Verilator or Icarus (vector files the
//! model writes, a test bench of `testbench/` that compares every output and stops at the first
//! mismatch). `grip cosim` and the tests both run through here.

pub mod bench;
pub mod stream;
pub mod testkit;

use crate::blocks;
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

/// The co-simulation contract of a block, implemented beside it (`blocks/<block>/cosim.rs`, by
/// [`crate::cosim_contract!`]) on its circuit's type: how its cases are made, how the rust-hdl circuit runs them and how its
/// Verilog bench checks them. `grip cosim`, the standard tests ([`crate::cosim_tests!`]) and
/// the timing estimate reach every block through it.
pub trait Cosim {
    /// The block's name: its folder under `blocks/`, its `grip cosim` argument, its module
    /// `grip_<name>`.
    const NAME: &'static str;
    /// Shorter names `grip cosim` has accepted for the block; still accepted.
    const ALIASES: &'static [&'static str];
    /// Its Verilog module (also the file name of its emitted Verilog).
    const MODULE: &'static str;
    /// One case: the block's inputs, from which the model gives the expected outputs.
    type Case;
    /// `n` cases from `seed`: the block's edge cases first, then random ones.
    fn cases(n: usize, seed: u64) -> Vec<Self::Case>;
    /// The cases stepped through the rust-hdl circuit, compared with the model.
    fn run_rust_hdl(cases: &[Self::Case]) -> Outcome;
    /// The Verilog bench run of the cases: emitted RTL, vectors, the expected words.
    fn bench(cases: &[Self::Case]) -> bench::Bench;
    /// The block's Verilog, top module [`Cosim::MODULE`].
    fn verilog() -> String;
    /// The clocks the circuit must spend on `cases`, where its schedule fixes them.
    fn clocks(_cases: &[Self::Case]) -> Option<u64> {
        None
    }
    /// Run `cases` in `sim`; `work` holds the emitted Verilog, the vectors and the build.
    fn run(cases: &[Self::Case], sim: Sim, work: &Path) -> Result<Outcome, String> {
        match sim {
            Sim::RustHdl => Ok(Self::run_rust_hdl(cases)),
            _ => bench::run(&Self::bench(cases), sim, work),
        }
    }
}

/// The [`Cosim`] impl of a block, written in its `cosim.rs`: from the case type `Case` and the
/// functions `cases`, `run_rust_hdl` and `bench` of that module, the block's `MODULE` and
/// `verilog` (in scope there), and, where the schedule fixes them, its clocks.
///
/// ```text
/// crate::cosim_contract!(Sorter, "sorter", aliases: ["sort"],
///     clocks: |cases| cases.iter().map(|k| sort_cycles(k.weights.len())).sum());
/// ```
#[macro_export]
macro_rules! cosim_contract {
    ($block:ty, $name:literal, aliases: [$($alias:literal),* $(,)?]
     $(, clocks: |$cases:ident| $clocks:expr)? $(,)?) => {
        impl $crate::verify::Cosim for $block {
            const NAME: &'static str = $name;
            const ALIASES: &'static [&'static str] = &[$($alias),*];
            const MODULE: &'static str = MODULE;
            type Case = Case;

            fn cases(n: usize, seed: u64) -> Vec<Case> {
                cases(n, seed)
            }

            fn run_rust_hdl(cases: &[Case]) -> $crate::verify::Outcome {
                run_rust_hdl(cases)
            }

            fn bench(cases: &[Case]) -> $crate::verify::bench::Bench {
                bench(cases)
            }

            fn verilog() -> String {
                verilog()
            }

            $(
                fn clocks($cases: &[Case]) -> Option<u64> {
                    Some($clocks)
                }
            )?
        }
    };
}

/// A block of [`BLOCKS`]: its contract with the case type erased, for `grip cosim`.
#[derive(Clone, Copy)]
pub struct Block {
    pub name: &'static str,
    pub aliases: &'static [&'static str],
    pub module: &'static str,
    pub verilog: fn() -> String,
    run: fn(usize, u64, Sim, &Path) -> Result<Outcome, String>,
    bench: fn(usize, u64) -> bench::Bench,
}

impl std::fmt::Debug for Block {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name)
    }
}

impl PartialEq for Block {
    fn eq(&self, other: &Block) -> bool {
        self.name == other.name
    }
}

fn run_generated<B: Cosim>(n: usize, seed: u64, sim: Sim, work: &Path) -> Result<Outcome, String> {
    B::run(&B::cases(n, seed), sim, work)
}

fn bench_generated<B: Cosim>(n: usize, seed: u64) -> bench::Bench {
    B::bench(&B::cases(n, seed))
}

impl Block {
    const fn of<B: Cosim>() -> Block {
        Block {
            name: B::NAME,
            aliases: B::ALIASES,
            module: B::MODULE,
            verilog: B::verilog,
            run: run_generated::<B>,
            bench: bench_generated::<B>,
        }
    }

    pub fn name(self) -> &'static str {
        self.name
    }

    /// The block `s` names (its name or one of its aliases).
    pub fn by_name(s: &str) -> Option<Block> {
        BLOCKS
            .into_iter()
            .find(|b| b.name == s || b.aliases.contains(&s))
    }

    /// Run `cases` cases generated from `seed` in `sim`; `work` is the folder for the emitted
    /// Verilog, the vectors and the simulator's build (unused by rust-hdl).
    pub fn run(self, cases: usize, seed: u64, sim: Sim, work: &Path) -> Result<Outcome, String> {
        if cases == 0 {
            return Err("--cases 0: expected at least 1 case".into());
        }
        (self.run)(cases, seed, sim, work)
    }

    /// The Verilog bench run of `cases` cases generated from `seed`.
    pub fn bench(self, cases: usize, seed: u64) -> bench::Bench {
        (self.bench)(cases, seed)
    }
}

/// Every co-simulated block, in the order of the paper's figure 2: the raster core's stages in
/// pipeline order, then the sampling circuits and the controller's sub-blocks.
pub const BLOCKS: [Block; 21] = [
    Block::of::<blocks::pose_unit::PoseRotationSeq>(),
    Block::of::<blocks::pose_unit::sincos::SinCos>(),
    Block::of::<blocks::vertex_unit::VertexUnit>(),
    Block::of::<blocks::vertex_unit::camera_point::CameraPoint>(),
    Block::of::<blocks::vertex_unit::reciprocal::Reciprocal>(),
    Block::of::<blocks::triangle_setup::TriangleSetupUnit>(),
    Block::of::<blocks::traversal::Traversal>(),
    Block::of::<blocks::depth_divider::DepthDivider>(),
    Block::of::<blocks::depth_buffer::DepthBuffer>(),
    Block::of::<blocks::weight_unit::WeightUnit>(),
    Block::of::<blocks::sorter::Sorter>(),
    Block::of::<blocks::draw_weight::DrawWeight>(),
    Block::of::<blocks::resampler::Resampler>(),
    Block::of::<blocks::diffuser::Diffuser>(),
    Block::of::<blocks::gaussian_rng::GaussianRng>(),
    Block::of::<blocks::annealer::Annealer>(),
    Block::of::<blocks::stall_watch::StallWatch>(),
    Block::of::<blocks::best_pose::BestPose>(),
    Block::of::<blocks::load_decoder::LoadDecoder>(),
    Block::of::<blocks::reset_hold::ResetHold>(),
    Block::of::<blocks::axi_registers::HostRegisters>(),
];

/// The blocks of [`BLOCKS`] that are stages of another block (and the pose unit, which the
/// timing estimate leaves out).
const SUB_BLOCKS: [&str; 6] = [
    "pose_unit",
    "sincos",
    "camera_point",
    "reciprocal",
    "depth_divider",
    "gaussian_rng",
];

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

/// The raster core's and the accelerator's `grip cosim` names, and their older ones.
pub const RASTER_CORE: &str = "raster_core";
pub const RASTER_CORE_ALIAS: &str = "raster";
pub const ACCELERATOR: &str = "accelerator";

/// The names `grip cosim` accepts, in the order `grip cosim --list` prints them: every block of
/// [`BLOCKS`], the whole raster core and the whole accelerator, then the older names.
pub fn targets() -> Vec<&'static str> {
    let names = BLOCKS.iter().map(|b| b.name);
    let aliases = BLOCKS.iter().flat_map(|b| b.aliases.iter().copied());
    names
        .chain([RASTER_CORE, ACCELERATOR])
        .chain(aliases)
        .chain([RASTER_CORE_ALIAS])
        .collect()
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
    let mut timed: Vec<TimedBlock> = BLOCKS
        .iter()
        // the vertex unit's stages, the depth divider and the random stream are timed inside
        // the vertex unit, the traversal and the diffuser, which hold them
        .filter(|b| !SUB_BLOCKS.contains(&b.name))
        .map(|b| TimedBlock {
            name: b.name,
            top: b.module,
            verilog: b.verilog,
        })
        .collect();
    timed.insert(
        4,
        TimedBlock {
            name: RASTER_CORE,
            top: crate::raster_core::MODULE,
            verilog: || crate::raster_core::verilog(TIMED_RASTER_SIZE),
        },
    );
    timed
}

/// The standard tests of a block's contract ([`Cosim`]), written into the block's test file:
/// - the model's cases bit-exact in rust-hdl (seed 1), Verilator (seed 2, the default tier's
///   count or the full tier's) and Icarus (seed 3), with the clocks where the contract fixes
///   them ([`Cosim::clocks`]);
/// - the emitted Verilog named for Vivado and lint-clean with the block's waivers;
/// - its bench failing, in both simulators, where one expected bit is flipped;
/// - in the full tier, a Yosys synthesis whose cell counts `synth` checks.
///
/// ```text
/// grip_hw::cosim_tests!(Sorter, rust_hdl: 16, verilator: (200, 1_000), icarus: 6,
///     corrupted: 5, synth: |stat| assert!(stat.count("RAMB") >= 3));
/// ```
#[macro_export]
macro_rules! cosim_tests {
    ($block:ty, rust_hdl: $rust_hdl:expr, verilator: ($default:expr, $full:expr),
     icarus: $icarus:expr, corrupted: $corrupted:expr, synth: $synth:expr $(,)?) => {
        /// A fresh work folder of this block's test `name`.
        fn cosim_work(name: &str) -> std::path::PathBuf {
            let base = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"));
            let block = <$block as $crate::verify::Cosim>::NAME;
            $crate::verify::testkit::work_dir(base, &format!("{block}_{name}"))
        }

        /// `n` cases from `seed` bit-exact in `sim`, in the clocks the contract fixes.
        fn assert_bit_exact(n: usize, seed: u64, sim: $crate::verify::Sim) {
            use $crate::verify::Cosim;
            let cases = <$block>::cases(n, seed);
            let out = <$block>::run(&cases, sim, &cosim_work(&sim.to_string())).unwrap();
            assert!(out.bit_exact(), "{} in {sim}: {out:?}", <$block>::NAME);
            if let Some(clocks) = <$block>::clocks(&cases) {
                assert_eq!(out.cycles, clocks, "{} in {sim}: clocks", <$block>::NAME);
            }
        }

        #[test]
        fn rust_hdl_simulation_matches_the_model() {
            assert_bit_exact($rust_hdl, 1, $crate::verify::Sim::RustHdl);
        }

        #[test]
        fn emitted_verilog_matches_the_model_in_verilator() {
            let n = $crate::verify::testkit::tier($default, $full);
            assert_bit_exact(n, 2, $crate::verify::Sim::Verilator);
        }

        #[test]
        fn emitted_verilog_matches_the_model_in_icarus() {
            assert_bit_exact($icarus, 3, $crate::verify::Sim::Icarus);
        }

        #[test]
        fn emitted_verilog_is_lint_clean_and_named_for_vivado() {
            use $crate::verify::Cosim;
            $crate::verify::testkit::assert_named_and_lint_clean(
                &cosim_work("lint"),
                <$block>::MODULE,
                &<$block>::verilog(),
            );
        }

        #[test]
        fn the_bench_reports_a_corrupted_expectation_in_both_simulators() {
            use $crate::verify::Cosim;
            for sim in [$crate::verify::Sim::Verilator, $crate::verify::Sim::Icarus] {
                let bench = <$block>::bench(&<$block>::cases($corrupted, 3));
                let work = cosim_work(&format!("corrupt_{sim}"));
                let (out, probe) = $crate::verify::run_corrupted(bench, sim, &work).unwrap();
                $crate::verify::testkit::assert_corruption_caught(
                    <$block>::NAME,
                    sim,
                    &out,
                    &probe,
                );
            }
        }

        /// Full tier (`scripts/test.sh --full`): the Yosys resource estimate.
        #[cfg(feature = "full-tier")]
        #[test]
        fn emitted_verilog_synthesises_for_ultrascale_plus() {
            use $crate::verify::Cosim;
            let dir = cosim_work("yosys");
            let top = <$block>::MODULE;
            let rtl = $crate::verify::testkit::write_rtl(&dir, top, &<$block>::verilog());
            let stat = $crate::verify::testkit::yosys_stat(&dir, &rtl, top);
            let check: fn(&$crate::tools::CellCounts) = $synth;
            check(&stat);
        }
    };
}
