//! The external tools the crate runs (Verilator, Icarus, Yosys and its SMT driver, Z3), launched
//! from here only, each with the Debian package that provides it so that a missing tool gives
//! an error naming what to install; and Yosys's cell statistics.

use std::process::Command;

/// An external tool.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tool {
    Verilator,
    /// Icarus Verilog's compiler.
    Iverilog,
    /// Icarus Verilog's run-time.
    Vvp,
    Yosys,
    /// Yosys's bounded model checker and induction driver.
    YosysSmtbmc,
    /// The SMT solver of the formal checks.
    Z3,
}

impl Tool {
    /// The program's name on the PATH.
    pub fn program(self) -> &'static str {
        match self {
            Tool::Verilator => "verilator",
            Tool::Iverilog => "iverilog",
            Tool::Vvp => "vvp",
            Tool::Yosys => "yosys",
            Tool::YosysSmtbmc => "yosys-smtbmc",
            Tool::Z3 => "z3",
        }
    }

    /// The Debian package that provides it.
    pub fn package(self) -> &'static str {
        match self {
            Tool::Verilator => "verilator",
            Tool::Iverilog | Tool::Vvp => "iverilog",
            Tool::Yosys | Tool::YosysSmtbmc => "yosys",
            Tool::Z3 => "z3",
        }
    }

    /// A command that runs the tool.
    pub fn command(self) -> Command {
        Command::new(self.program())
    }

    /// The error for a tool that could not be started.
    pub fn cannot_run(self, e: &std::io::Error) -> String {
        format!(
            "cannot run {}: {e} (install the Debian package `{}`)",
            self.program(),
            self.package()
        )
    }

    /// Fails with [`Tool::cannot_run`] unless the tool starts.
    pub fn check(self) -> Result<(), String> {
        let probe = if self == Tool::Z3 { "-version" } else { "-h" };
        self.command()
            .arg(probe)
            .output()
            .map(|_| ())
            .map_err(|e| self.cannot_run(&e))
    }
}

/// Yosys's `stat` text.
#[derive(Clone, Debug)]
pub struct CellCounts(pub String);

impl CellCounts {
    /// Total number of cells whose type starts with `prefix` (e.g. "DSP48E2", "RAMB", "FD").
    pub fn count(&self, prefix: &str) -> u32 {
        self.0
            .lines()
            .filter(|l| l.trim_start().starts_with(prefix))
            .filter_map(|l| l.split_whitespace().nth(1)?.parse::<u32>().ok())
            .sum()
    }
}
