//! Formal checks of the accelerator's host interface: the AXI4-Lite slave and the two AXI4-Stream
//! ports against the protocol properties of `host_interface.sv`, with Yosys and `yosys-smtbmc`
//! (solver z3). `docs/verification.md` ("Formal checks") gives the properties and the method.
//!
//! The emitted design is checked with its datapath cut: the outputs of the raster cores, the
//! sampling units and the large memories ([`CUT`]) become free inputs (Yosys `cutpoint`). That
//! over-approximates what the cut blocks can do, so a property proven with them cut holds for the
//! whole design; a failure may then be one the real blocks cannot produce, which its trace shows.
//! The properties are first tried together by k-induction, dropping those it cannot carry; the
//! rest are proven once their base case, bounded model checking from the bitstream's initial
//! state (ARESETn free at every clock), passes. The others are checked bounded and stay
//! "bounded" unless they fail.

pub mod bound;
mod everted;
pub mod restart;

use crate::accelerator::top::AcceleratorConfig;
use crate::tools::Tool;
use std::path::{Path, PathBuf};

/// The property wrapper: module `grip_formal` around `grip_accelerator`.
pub const PROPERTIES: &str = include_str!("host_interface.sv");

/// The wrapper's assertion labels, in the order `grip formal` reports them.
pub const LABELS: [&str; 13] = [
    "axil_idle_in_reset",
    "axil_b_held",
    "axil_r_held",
    "axil_b_requested",
    "axil_r_requested",
    "axil_one_in_flight",
    "axil_b_answered",
    "axil_r_answered",
    "axil_write_whole",
    "axis_trace_idle_in_reset",
    "axis_trace_held",
    "axis_load_idle_in_reset",
    "axis_load_not_busy",
];

/// The blocks whose outputs are cut (module names of the emitted accelerator, Yosys patterns):
/// the raster cores, the weight unit, the sorter, the draw and resampler, the diffuser, the
/// launch-key unit, the observation window and the vertex memories, and the annealer.
/// Each pattern must match a cell, so that a renamed block fails loudly instead of slowing the
/// check down.
pub const CUT: [&str; 11] = [
    "grip_raster_core",
    "grip_accelerator__weigh",
    "grip_accelerator__sorter",
    "grip_accelerator__draw",
    "grip_accelerator__resampler",
    "grip_accelerator__diffuser",
    "grip_accelerator__key_unit",
    "grip_accelerator__obs",
    "grip_accelerator__vram_*",
    "grip_accelerator__tau_mul",
    "grip_accelerator__anneal",
];

/// Default depth of the bounded checks, clocks: a register write and a read take three each, and
/// on the small configuration a run's first trace word comes about 20 clocks after the start
/// (the cut blocks answer at once).
pub const DEPTH: u32 = 24;
/// Depth of the k-induction (at most the bounded depth).
pub const INDUCTION_DEPTH: u32 = 4;

/// The configuration the checks run on unless told otherwise: one raster core, 4 x 4 frames,
/// 8-entry meshes. The host interface does not depend on the sizes, and the solver's work grows
/// with the cores.
pub fn small_config() -> AcceleratorConfig {
    AcceleratorConfig {
        cores: 1,
        max_size: 4,
        max_vertices: 8,
        max_triangles: 8,
    }
}

/// What a check concluded about one property.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// Holds in every reachable state (bounded from the initial state, then k-induction).
    Proven { k: u32 },
    /// Holds for the first `depth` clocks from the initial state; induction did not close.
    Bounded { depth: u32 },
    /// Fails at clock `step`; the counterexample is in `trace` (VCD).
    Failed { step: u32, trace: PathBuf },
}

impl std::fmt::Display for Verdict {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Verdict::Proven { k } => write!(f, "proven (k-induction, k = {k})"),
            Verdict::Bounded { depth } => write!(f, "bounded to {depth} clocks"),
            Verdict::Failed { step, trace } => {
                write!(f, "FAILED at clock {step}, trace {}", trace.display())
            }
        }
    }
}

/// Fails with the missing tool and its package unless every tool a check runs starts.
pub fn check_tools() -> Result<(), String> {
    [Tool::Yosys, Tool::YosysSmtbmc, Tool::Z3]
        .into_iter()
        .try_for_each(Tool::check)
}

/// Runs the Yosys script `script`, kept as `work/NAME.ys`.
fn yosys(script: &str, work: &Path, name: &str) -> Result<(), String> {
    let file = work.join(format!("{name}.ys"));
    std::fs::write(&file, script).map_err(|e| format!("{}: {e}", file.display()))?;
    super::run_yosys(
        &[std::ffi::OsStr::new("-s"), file.as_os_str()],
        &format!("the formal step '{name}'"),
    )
}

/// A Yosys script that reads the Verilog files `rtl` (top `grip_accelerator`) and leaves the
/// cells of the blocks of [`CUT`] selected, each pattern required to match.
fn read_with_cut_cells(rtl: &[&Path]) -> String {
    let mut s = String::new();
    for p in rtl {
        s += &format!("read_verilog {}\n", p.display());
    }
    s += "hierarchy -check -top grip_accelerator\nproc\n";
    for c in CUT {
        s += &format!("select -assert-min 1 grip_accelerator/t:{c}\n");
    }
    let cells: Vec<String> = CUT
        .iter()
        .map(|c| format!("grip_accelerator/t:{c}"))
        .collect();
    s += &format!("select {}\n", cells.join(" "));
    s
}

/// The formal wrapper `top` of the Verilog file `wrapper` around the design `il`, with the one
/// assertion it holds, as an SMT-LIB file in `work` (Yosys step `name`).
fn wrapped_smt2(
    il: &Path,
    wrapper: &Path,
    top: &str,
    work: &Path,
    name: &str,
) -> Result<PathBuf, String> {
    let smt = work.join(format!("{name}.smt2"));
    let script = format!(
        "read_rtlil {}\nread_verilog -sv -formal {}\nhierarchy -check -top {top}\n\
         proc\nflatten\nopt_clean\nasync2sync\nopt -fast\ndffunmap\n\
         select -assert-count 1 t:$assert\nwrite_smt2 -wires {}\n",
        il.display(),
        wrapper.display(),
        smt.display()
    );
    yosys(&script, work, name)?;
    Ok(smt)
}

/// The accelerator of the Verilog files `rtl` with its datapath cut ([`CUT`]), flattened, as
/// Yosys RTLIL in `work` (module `grip_accelerator`). The slow step, done once per design.
pub fn cut_design(rtl: &[&Path], work: &Path) -> Result<PathBuf, String> {
    std::fs::create_dir_all(work).map_err(|e| format!("{}: {e}", work.display()))?;
    let il = work.join("grip_accelerator_cut.il");
    let mut s = read_with_cut_cells(rtl);
    s += "cutpoint %\nselect -clear\n";
    s += "hierarchy -top grip_accelerator\nflatten\nopt_clean\n";
    s += &format!("write_rtlil {}\n", il.display());
    yosys(&s, work, "cut")?;
    Ok(il)
}

/// The properties wrapped around the cut design `il`, ready for the solver: one SMT-LIB file per
/// property in `work`, holding that property's assertions only. `extra` is Verilog read after the
/// design (a test's altered top: it renames the design's module and wraps it).
pub fn prepare(il: &Path, extra: Option<&str>, work: &Path) -> Result<Vec<PathBuf>, String> {
    let sv = work.join("host_interface.sv");
    std::fs::write(&sv, PROPERTIES).map_err(|e| format!("{}: {e}", sv.display()))?;
    let both = work.join("grip_formal.il");
    let mut s = format!("read_rtlil {}\n", il.display());
    if let Some(v) = extra {
        let f = work.join("altered_top.v");
        std::fs::write(&f, v).map_err(|e| format!("{}: {e}", f.display()))?;
        s += &format!(
            "rename grip_accelerator grip_accelerator_as_emitted\nread_verilog -sv {}\n",
            f.display()
        );
    }
    s += &format!("read_verilog -sv -formal {}\n", sv.display());
    s += "hierarchy -check -top grip_formal\nproc\nflatten\nopt_clean\nmemory_nordff\n";
    s += "async2sync\nopt -fast\ndffunmap\n";
    for l in LABELS {
        s += &format!("select -assert-count 1 t:$assert n:{l} %i\n");
    }
    s += &format!("write_rtlil {}\n", both.display());
    yosys(&s, work, "wrap")?;
    let mut files = Vec::new();
    let mut script = String::new();
    for l in LABELS {
        let smt = work.join(format!("{l}.smt2"));
        script += &format!(
            "design -reset\nread_rtlil {}\nchformal -assert -remove t:$assert n:{l} %d\n\
             write_smt2 -wires {}\n",
            both.display(),
            smt.display()
        );
        files.push(smt);
    }
    yosys(&script, work, "split")?;
    Ok(files)
}

/// What one solver run found.
enum Run {
    Passed,
    /// The step of the failure and the labels that failed there.
    Failed(u32, Vec<String>),
}

/// What a solver run looks for.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Mode {
    /// Assertions, checked from step `skip` to `depth`.
    Bounded { skip: u32 },
    /// k-induction at `depth`.
    Induction,
    /// Every cover statement reached within `depth` (passes when all are).
    Cover,
}

fn smtbmc(smt: &Path, depth: u32, mode: Mode, vcd: &Path) -> Result<Run, String> {
    let mut c = Tool::YosysSmtbmc.command();
    // --unroll: z3 4.8 given the per-state functions of `write_smt2` did not finish the first
    // step in ten minutes; with the steps unrolled into plain terms a step takes about a second
    c.args(["-s", "z3", "--unroll", "--noprogress"]);
    match mode {
        Mode::Bounded { skip } if skip > 0 => c.arg("-t").arg(format!("{skip}:{depth}")),
        Mode::Bounded { .. } => c.arg("-t").arg(depth.to_string()),
        Mode::Induction => c.arg("-i").arg("-t").arg(depth.to_string()),
        Mode::Cover => c.arg("-c").arg("-t").arg(depth.to_string()),
    };
    c.arg("--dump-vcd").arg(vcd).arg(smt);
    let out = c.output().map_err(|e| {
        format!("cannot run yosys-smtbmc: {e} (install the Debian packages `yosys` and `z3`)")
    })?;
    let text = String::from_utf8_lossy(&out.stdout);
    if text.contains("Status: PASSED") {
        return Ok(Run::Passed);
    }
    if !text.contains("Status: FAILED") {
        let tail: Vec<&str> = text.lines().rev().take(5).collect();
        return Err(format!(
            "yosys-smtbmc gave no verdict on {}: {}",
            smt.display(),
            tail.into_iter().rev().collect::<Vec<_>>().join("\n")
        ));
    }
    // "Checking assertions in step N.." (bounded) or "Trying induction in step N.." precede the
    // failure; "Assert failed in grip_formal: LABEL" names it
    let step = text
        .lines()
        .rev()
        .find_map(|l| {
            let l = l.trim_start_matches(|c: char| c == '#' || c.is_whitespace());
            let rest = l.split_once("  ").map(|(_, r)| r).unwrap_or(l);
            rest.strip_prefix("Checking assertions in step ")
                .or_else(|| rest.strip_prefix("Trying induction in step "))
                .and_then(|r| r.trim_end_matches('.').parse::<u32>().ok())
        })
        .unwrap_or(0);
    let labels = text
        .lines()
        .filter_map(|l| l.split_once("Assert failed in grip_formal: "))
        .map(|(_, r)| {
            r.split_whitespace()
                .next()
                .unwrap_or("")
                .trim_start_matches('\\')
                .to_string()
        })
        .collect();
    Ok(Run::Failed(step, labels))
}

/// The bounded check of one prepared property file (from [`prepare`]) to `depth` clocks, the
/// counterexample to `vcd`.
pub fn bounded(smt: &Path, depth: u32, vcd: &Path) -> Result<Verdict, String> {
    Ok(match smtbmc(smt, depth, Mode::Bounded { skip: 0 }, vcd)? {
        Run::Passed => Verdict::Bounded { depth },
        Run::Failed(step, _) => Verdict::Failed {
            step,
            trace: vcd.to_path_buf(),
        },
    })
}

/// Checks every property of [`LABELS`] on the prepared files `smt` (from [`prepare`]). First
/// k-induction at `k` over all of them together, dropping those it reports until the rest
/// closes; those are proven once their base case, the bounded check to `k` clocks, passes. The
/// others are checked bounded to `depth` clocks. Counterexample traces go to `traces`.
pub fn check(
    smt: &[PathBuf],
    depth: u32,
    k: u32,
    traces: &Path,
) -> Result<Vec<(&'static str, Verdict)>, String> {
    std::fs::create_dir_all(traces).map_err(|e| format!("{}: {e}", traces.display()))?;
    let k = k.clamp(1, depth.max(1));
    let mut inductive: Vec<usize> = (0..LABELS.len()).collect();
    let set = traces.join("induction.smt2");
    let vcd = traces.join("induction.vcd");
    while !inductive.is_empty() {
        let labels: Vec<&str> = inductive.iter().map(|&i| LABELS[i]).collect();
        join_properties(smt, &labels, &set)?;
        match smtbmc(&set, k, Mode::Induction, &vcd)? {
            Run::Passed => break,
            Run::Failed(_, failed) => {
                let before = inductive.len();
                inductive.retain(|&i| !failed.iter().any(|f| f == LABELS[i]));
                if inductive.len() == before {
                    return Err(format!(
                        "induction failed without naming a property ({})",
                        vcd.display()
                    ));
                }
            }
        }
    }
    let _ = std::fs::remove_file(&vcd);
    let _ = std::fs::remove_file(&set);
    let mut verdicts = Vec::new();
    for (i, (l, f)) in LABELS.iter().zip(smt).enumerate() {
        let trace = traces.join(format!("{l}.vcd"));
        let v = if inductive.contains(&i) {
            match bounded(f, k, &trace)? {
                Verdict::Bounded { .. } => Verdict::Proven { k },
                failed => failed,
            }
        } else {
            bounded(f, depth, &trace)?
        };
        verdicts.push((*l, v));
    }
    Ok(verdicts)
}

/// One SMT-LIB file with the assertions of `labels`: the wrapped design with the others removed.
fn join_properties(smt: &[PathBuf], labels: &[&str], out: &Path) -> Result<(), String> {
    let dir = smt
        .first()
        .and_then(|p| p.parent())
        .ok_or("no prepared properties")?;
    // the selection stack: every assertion, minus the union of the kept labels
    let keep: Vec<String> = labels.iter().map(|l| format!("n:{l}")).collect();
    let unions = " %u".repeat(keep.len() - 1);
    let script = format!(
        "read_rtlil {}\nchformal -assert -remove t:$assert {}{unions} %d\nwrite_smt2 -wires {}\n",
        dir.join("grip_formal.il").display(),
        keep.join(" "),
        out.display()
    );
    yosys(&script, dir, "join")
}
