//! "No run that never ends": from a start, DONE comes within a bound computed from the
//! configuration. The controller is checked with the datapath blocks everted
//! ([`super::everted`]) and each replaced by its contract (`bound_contracts.sv`,
//! `bound_core.sv`, `bound_answer.sv`): it answers its start within a bound of its own
//! ([`Contracts`]), at any clock up to it, its data tied off ([`ANSWERS`]). That is
//! assume-guarantee reasoning: the controller ends every run within [`run_bound`] for every
//! timing the contracts allow. That the real blocks keep their contracts is not proven here;
//! their benches check their clocks against the model's on their vectors.
//!
//! The check is bounded model checking from the bitstream's initial state, deep enough for the
//! host to configure a run and for that run to end: the first run, of up to
//! `Contracts::samples` samples and `Contracts::iterations` iterations, with any LAUNCH_ORDER.

use super::everted::{escaped, everted_design, port, range, Port};
use super::{smtbmc, wrapped_smt2, Mode, Run, Verdict};
use crate::accelerator::box_union::union_levels;
use crate::accelerator::regmap;
use std::path::{Path, PathBuf};

/// The property's label, as `grip formal` reports it.
pub const LABEL: &str = "controller_done_bound";

const CONTRACTS: &str = include_str!("bound_contracts.sv");
const CORE_CONTRACT: &str = include_str!("bound_core.sv");
const ANSWER: &str = include_str!("bound_answer.sv");

/// The contracts' bounds (clocks from a block's start to its answer) and the run's size. Small,
/// so that a whole run fits the bounded check: the controller's bound is linear in each.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Contracts {
    /// A core's render, from its start to waiting at its pass.
    pub render: u64,
    /// A core's pass, from `pass_go` to idle.
    pub pass: u64,
    /// A core's depth-buffer clear after a reset.
    pub clear: u64,
    /// The weight unit, start to done.
    pub weigh: u64,
    /// The sorter, start to done.
    pub sort: u64,
    /// The resampler's table, from its last push to idle.
    pub draw: u64,
    /// The resampler and the diffuser, from their start to idle with every child written.
    pub resample: u64,
    /// Samples per iteration, at most (SAMPLES).
    pub samples: u64,
    /// Iterations, at most (MAX_ITERATIONS).
    pub iterations: u64,
}

/// The runs `grip formal` checks, each as deep as its bound (the solver's work grows steeply
/// with the depth, so two short checks rather than one long one): two samples on one core in
/// one iteration, so two rounds and the overlapped schedule (a round launched while the one
/// before is weighed); one sample in two iterations, so the resampling phase between them.
pub const CHECKED: [Contracts; 2] = [
    Contracts {
        samples: 2,
        iterations: 1,
        ..QUICK
    },
    Contracts {
        samples: 1,
        iterations: 2,
        ..QUICK
    },
];

/// How `grip formal` reports the checks of [`CHECKED`], in order.
pub const LABELS: [&str; 2] = [
    "controller_done_bound_rounds",
    "controller_done_bound_iterations",
];

/// Every block answering within 2 clocks.
const QUICK: Contracts = Contracts {
    render: 2,
    pass: 2,
    clear: 2,
    weigh: 2,
    sort: 2,
    draw: 2,
    resample: 2,
    samples: 1,
    iterations: 1,
};

/// Clocks of the bounded check before a run can start: the host writes SAMPLES,
/// MAX_ITERATIONS, LAUNCH_ORDER and CONTROL, and the start is taken two clocks after the last.
pub const PRELUDE: u64 = 10;

/// The most clocks a run of the controller on `cores` cores can take (the CYCLES register:
/// from the clock after the start is taken to DONE), with its blocks answering within `c`.
/// Summed over the controller's states (`accelerator/top.rs`, `docs/accelerator.md` "One
/// iteration on chip"), each at its longest:
/// - the seed: 6 clocks;
/// - each iteration: Order 1 and, with LAUNCH_ORDER, the key sort (`sort + 1`), Lookup 1; per
///   round of up to N samples, 2 per launched core, the render (`render` after the last
///   launch, `L` for the union tree's root to see it, and up to 4 to take it: the delay line of
///   the render state, the pass start's register) and the pass (`pass`, `L` and 4); per sample,
///   the weighing (`weigh` and 5: WeighStart, the start's register, the weight's, Record,
///   Trace, the trace stream ready); Check 1;
/// - between iterations: Sort 1, its wait `sort + 1`, the table's load (one push per sample,
///   the last push's register, `draw`, 1), Draw 1, its wait `resample + 1`, Anneal 1.
pub fn run_bound(cores: usize, c: &Contracts) -> u64 {
    let n = cores.max(1) as u64;
    let levels = union_levels(cores) as u64;
    let m = c.samples.max(1);
    let iterations = c.iterations.max(1);
    let rounds = m.div_ceil(n);
    let round = (c.render + levels + 4) + (c.pass + levels + 4);
    let iteration = 1 + (c.sort + 1) + 1 + 2 * m + rounds * round + m * (c.weigh + 5) + 1;
    let between = 1 + (c.sort + 1) + (m + 2 + c.draw) + 1 + (c.resample + 1) + 1;
    6 + iterations * iteration + (iterations - 1) * between
}

/// The blocks' answers the contracts govern (port name endings); the other outputs of the cut
/// blocks are data, tied to 0. Data reaches the controller's control only through the
/// convergence test (the mean weight against TAU: `sum >= tau_mul.p`), which can only end a run
/// early, so the longest runs are those it never ends: the weights are 0 and TAU's product is
/// all ones. The best-pose compares, the trace words and the launch keys steer no state.
/// Tying the data off is what lets the solver reach the end of a run.
const ANSWERS: [&str; 5] = [".busy", ".pass_wait", ".clearing", ".done", ".written"];

/// The raster cores of the everted design (`cores$N.start` ports).
fn cores(ports: &[Port]) -> usize {
    (0..)
        .take_while(|c| ports.iter().any(|p| p.name == format!("cores${c}.start")))
        .count()
}

/// The module `grip_formal_bound`: the everted accelerator, its inputs the module's, under the
/// host's assumptions and the blocks' contracts, and the bound asserted.
fn wrapper_verilog(ports: &[Port], c: &Contracts) -> Result<String, String> {
    let n = cores(ports);
    if n == 0 {
        return Err("the everted accelerator has no raster core ports (`cores$0.start`)".into());
    }
    // the registers and answers the wrapper reads, and the host ports its assumptions name
    for name in [
        "start_go.q",
        "done_flag.q",
        "weigh.done",
        "sorter.done",
        "draw.busy",
        "aresetn",
        "s_axil$awvalid",
        "s_axil$awaddr",
        "s_axil$wdata",
        "s_axil$arvalid",
        "s_axis$tvalid",
        "m_axis$tready",
    ] {
        port(ports, name)?;
    }
    // no implicit nets: a name the contracts use that the design lacks is an error, not a
    // fresh wire the assumptions would constrain instead of the port
    let mut v = String::from(
        "// generated by `grip formal`: no run that never ends (flow/formal/bound.rs)\n\
         `default_nettype none\n\
         module grip_formal_bound (\n    input wire clock",
    );
    let (free, tied): (Vec<&Port>, Vec<&Port>) = ports
        .iter()
        .filter(|p| !p.output && p.name != "clock")
        .partition(|p| !p.name.contains('.') || ANSWERS.iter().any(|a| p.name.ends_with(a)));
    for p in &free {
        v += &format!(",\n    input wire {}{}", range(p.width), escaped(&p.name));
    }
    v += "\n);\n";
    v += "    // the blocks' data, tied off (see ANSWERS)\n";
    for p in &tied {
        let value = if p.name == "tau_mul.p" { "~0" } else { "0" };
        v += &format!(
            "    wire {}{} = {value};\n",
            range(p.width),
            escaped(&p.name)
        );
    }
    for p in ports.iter().filter(|p| p.output) {
        v += &format!("    wire {}{};\n", range(p.width), escaped(&p.name));
    }
    v += "    grip_accelerator dut (\n        .clock(clock)";
    for p in ports.iter().filter(|p| p.name != "clock") {
        let e = escaped(&p.name);
        v += &format!(",\n        .{e}({e})");
    }
    v += "\n    );\n";
    let params = [
        ("L_RENDER", c.render),
        ("L_PASS", c.pass),
        ("L_CLEAR", c.clear),
        ("L_WEIGH", c.weigh),
        ("L_SORT", c.sort),
        ("L_DRAW", c.draw),
        ("L_RESAMPLE", c.resample),
        ("SAMPLES_MAX", c.samples),
        ("ITERATIONS_MAX", c.iterations),
        ("BOUND", run_bound(n, c)),
        ("ADDR_CONTROL", u64::from(regmap::CONTROL)),
        ("ADDR_SAMPLES", u64::from(regmap::SAMPLES)),
        ("ADDR_MAX_ITERATIONS", u64::from(regmap::MAX_ITERATIONS)),
        ("ADDR_LAUNCH_ORDER", u64::from(regmap::LAUNCH_ORDER)),
        (
            "ABORT_BIT",
            u64::from(regmap::CONTROL_ABORT.trailing_zeros()),
        ),
    ];
    for (name, value) in params {
        v += &format!("    localparam {name} = {value};\n");
    }
    v += CONTRACTS;
    for core in 0..n {
        v += &CORE_CONTRACT
            .replace("cores$C", &format!("cores${core}"))
            .replace("f_coreC", &format!("f_core{core}"))
            .replace("core C", &format!("core {core}"));
    }
    v += "endmodule\n\n";
    v += ANSWER;
    v += "`default_nettype wire\n";
    Ok(v)
}

/// The bound's check for the Verilog files `rtl`, ready for the solver (an SMT-LIB file in
/// `work`), the run's bound and the depth the check needs (the bound after the prelude).
pub fn prepare(rtl: &[&Path], c: &Contracts, work: &Path) -> Result<(PathBuf, u64, u32), String> {
    let (il, ports) = everted_design(rtl, work)?;
    let wrapper = work.join("grip_formal_bound.v");
    std::fs::write(&wrapper, wrapper_verilog(&ports, c)?)
        .map_err(|e| format!("{}: {e}", wrapper.display()))?;
    let smt = wrapped_smt2(&il, &wrapper, "grip_formal_bound", work, LABEL)?;
    let bound = run_bound(cores(&ports), c);
    Ok((smt, bound, (bound + PRELUDE) as u32))
}

/// Whether some run ends within `depth` clocks under the contracts of `smt` (from [`prepare`]):
/// the cover `controller_run_ends`, reached or not. Without it the bound would hold vacuously.
pub fn run_ends(smt: &Path, depth: u32, traces: &Path) -> Result<bool, String> {
    std::fs::create_dir_all(traces).map_err(|e| format!("{}: {e}", traces.display()))?;
    let cover = traces.join(format!("{LABEL}-cover.vcd"));
    let reached = matches!(smtbmc(smt, depth, Mode::Cover, &cover)?, Run::Passed);
    let _ = std::fs::remove_file(&cover);
    Ok(reached)
}

/// The bound `smt` (from [`prepare`]) checked to `depth` clocks: bounded, or failed with its
/// trace in `traces`. First [`run_ends`]: a check no run reaches the end of is an error. The
/// assertion cannot fail before a run has lasted its `bound`, so the solver checks it from there
/// on only.
pub fn check(smt: &Path, depth: u32, bound: u64, traces: &Path) -> Result<Verdict, String> {
    if !run_ends(smt, depth, traces)? {
        return Err(format!(
            "{LABEL}: no run ends within {depth} clocks, so the bound says nothing"
        ));
    }
    let trace = traces.join(format!("{LABEL}.vcd"));
    let skip = (bound as u32).min(depth);
    Ok(match smtbmc(smt, depth, Mode::Bounded { skip }, &trace)? {
        Run::Passed => Verdict::Bounded { depth },
        Run::Failed(step, _) => Verdict::Failed { step, trace },
    })
}
