//! Running a test bench of `testbench/` on emitted Verilog in Verilator or Icarus, and reading
//! its verdict. The benches are compiled into the library, so `grip cosim` works from any folder.

use super::{Outcome, Sim};
use std::path::{Path, PathBuf};
use std::process::Command;

/// One test bench run: the block's Verilog, the bench, its vectors and parameters.
pub struct Bench {
    /// Top module of the emitted block (also its file name).
    pub top: &'static str,
    pub rtl: String,
    /// Top module of the bench (`testbench/<tb_name>.v`) and its text.
    pub tb_name: &'static str,
    pub tb_text: &'static str,
    /// Contents of `vectors.hex`, read by the bench with `$readmemh`.
    pub vectors: String,
    /// Parameters besides `VECTORS`.
    pub params: Vec<(&'static str, String)>,
    /// Number of cases the bench checks.
    pub cases: usize,
}

/// The 64-bit hex word of `slots` 32-bit fields, slot 0 least significant, most significant first.
pub fn hex_slots(slots: &[u64]) -> String {
    let mut s = String::with_capacity(slots.len() * 8 + 1);
    for &v in slots.iter().rev() {
        debug_assert!(v >> 32 == 0, "field {v:#x} exceeds its 32-bit slot");
        s += &format!("{:08x}", v & 0xFFFF_FFFF);
    }
    s.push('\n');
    s
}

fn tool_output(cmd: &mut Command, what: &str) -> Result<(bool, String), String> {
    let o = cmd.output().map_err(|e| {
        format!("cannot run {what} ({e}); install it with `apt-get install -y {what}`")
    })?;
    Ok((
        o.status.success(),
        format!(
            "{}{}",
            String::from_utf8_lossy(&o.stdout),
            String::from_utf8_lossy(&o.stderr)
        ),
    ))
}

fn last_lines(text: &str, n: usize) -> String {
    let lines: Vec<&str> = text.lines().collect();
    lines[lines.len().saturating_sub(n)..].join("\n")
}

/// Write the files into `work` and build the bench (Verilator) or compile it (Icarus); returns
/// the command that runs the simulation.
fn build(b: &Bench, sim: Sim, work: &Path) -> Result<Command, String> {
    std::fs::create_dir_all(work).map_err(|e| format!("cannot create {}: {e}", work.display()))?;
    let write = |name: &str, text: &str| -> Result<PathBuf, String> {
        let p = work.join(name);
        std::fs::write(&p, text).map_err(|e| format!("cannot write {}: {e}", p.display()))?;
        Ok(p)
    };
    let rtl = write(&format!("{}.v", b.top), &b.rtl)?;
    let tb = write(&format!("{}.v", b.tb_name), b.tb_text)?;
    let vec = write("vectors.hex", &b.vectors)?;
    let mut params = b.params.clone();
    params.push(("VECTORS", format!("\"{}\"", vec.display())));
    match sim {
        Sim::Verilator => {
            let mut cmd = Command::new("verilator");
            cmd.current_dir(work).args([
                "--binary",
                "-O2",
                "--top-module",
                b.tb_name,
                "-Wno-fatal",
                "-Wno-lint",
                "-Wno-style",
            ]);
            for (k, v) in &params {
                cmd.arg(format!("-G{k}={v}"));
            }
            let (ok, text) = tool_output(cmd.arg(&tb).arg(&rtl), "verilator")?;
            if !ok {
                return Err(format!(
                    "verilator could not build {}:\n{}",
                    b.tb_name,
                    last_lines(&text, 20)
                ));
            }
            Ok(Command::new(
                work.join("obj_dir").join(format!("V{}", b.tb_name)),
            ))
        }
        Sim::Icarus => {
            let out = work.join(format!("{}.vvp", b.tb_name));
            let mut cmd = Command::new("iverilog");
            cmd.args(["-g2012", "-o"]).arg(&out);
            for (k, v) in &params {
                cmd.arg(format!("-P{}.{k}={v}", b.tb_name));
            }
            let (ok, text) = tool_output(cmd.arg(&tb).arg(&rtl), "iverilog")?;
            if !ok {
                return Err(format!(
                    "iverilog could not compile {}:\n{}",
                    b.tb_name,
                    last_lines(&text, 20)
                ));
            }
            let mut run = Command::new("vvp");
            run.arg("-n").arg(out);
            Ok(run)
        }
        Sim::RustHdl => Err("the rust-hdl simulation does not run a test bench".into()),
    }
}

/// Run the bench and read its verdict: the last `bit-exact: K/N`, `cycles: C` and any
/// `mismatch:` line it printed.
pub fn run(b: &Bench, sim: Sim, work: &Path) -> Result<Outcome, String> {
    run_with_transcript(b, sim, work).map(|(o, _, _)| o)
}

/// [`run`], also returning everything the bench printed and the seconds the simulation itself
/// took (without the build).
pub fn run_with_transcript(
    b: &Bench,
    sim: Sim,
    work: &Path,
) -> Result<(Outcome, String, f64), String> {
    run_streaming(b, sim, work, &mut |_| {})
}

/// [`run_with_transcript`], handing every line the bench prints to `on_line` as it comes (for
/// progress on long simulations).
pub fn run_streaming(
    b: &Bench,
    sim: Sim,
    work: &Path,
    on_line: &mut dyn FnMut(&str),
) -> Result<(Outcome, String, f64), String> {
    use std::io::BufRead;
    let mut cmd = build(b, sim, work)?;
    let started = std::time::Instant::now();
    let what = if sim == Sim::Icarus {
        "iverilog"
    } else {
        "verilator"
    };
    let mut child = cmd
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .map_err(|e| {
            format!("cannot run {what} ({e}); install it with `apt-get install -y {what}`")
        })?;
    let mut text = String::new();
    if let Some(out) = child.stdout.take() {
        for line in std::io::BufReader::new(out).lines() {
            let line = line.map_err(|e| format!("reading the bench's output: {e}"))?;
            on_line(&line);
            text.push_str(&line);
            text.push('\n');
        }
    }
    let o = child
        .wait_with_output()
        .map_err(|e| format!("waiting for the bench: {e}"))?;
    text.push_str(&String::from_utf8_lossy(&o.stderr));
    let seconds = started.elapsed().as_secs_f64();
    let verdict = text
        .lines()
        .rev()
        .find_map(|l| l.trim().strip_prefix("bit-exact: "))
        .and_then(|kn| {
            let (k, n) = kn.split_once('/')?;
            Some((
                k.trim().parse::<usize>().ok()?,
                n.trim().parse::<usize>().ok()?,
            ))
        });
    let Some((passed, cases)) = verdict else {
        return Err(format!(
            "{} printed no verdict:\n{}",
            b.tb_name,
            last_lines(&text, 20)
        ));
    };
    if cases != b.cases {
        return Err(format!(
            "{} checked {cases} cases, expected {}",
            b.tb_name, b.cases
        ));
    }
    let cycles = text
        .lines()
        .rev()
        .find_map(|l| {
            l.trim()
                .strip_prefix("cycles: ")?
                .trim()
                .parse::<u64>()
                .ok()
        })
        .unwrap_or(0);
    let mismatch = text
        .lines()
        .find(|l| l.trim_start().starts_with("mismatch:"))
        .map(|l| l.trim().to_string());
    Ok((
        Outcome {
            passed,
            cases,
            cycles,
            mismatch,
        },
        text,
        seconds,
    ))
}
