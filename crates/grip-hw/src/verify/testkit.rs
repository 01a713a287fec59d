//! Running emitted Verilog the way the tests do: a work folder, the blocks' test benches and
//! waivers (found by file name in the block folders), Verilator and Icarus runs, lint and Yosys
//! resource counts.
//! Every function panics with the tool's output when the tool fails: it serves test code.

use crate::tools::{CellCounts, Tool};
use std::path::{Path, PathBuf};
use std::process::Command;

/// Whether this build runs the full test tier (`scripts/test.sh --full`, the `full-tier`
/// feature): the Yosys resource runs, the larger random sweeps, the shipped configuration.
pub const FULL_TIER: bool = cfg!(feature = "full-tier");

/// A case count by tier: `default` in the default tier, `full` in the full tier.
pub const fn tier(default: usize, full: usize) -> usize {
    if FULL_TIER {
        full
    } else {
        default
    }
}

/// A fresh, empty folder `name` under `base`.
pub fn work_dir(base: &Path, name: &str) -> PathBuf {
    let d = base.join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap_or_else(|e| panic!("cannot create {}: {e}", d.display()));
    d
}

/// A bench (`tb_<module>.v`) or waiver file (`<module>.vlt`) by its name: it sits beside its
/// circuit, in a folder of `src/blocks/`, in `src/raster_core/`, `src/accelerator/` or
/// `src/prim/`.
pub fn bench_file(file: &str) -> PathBuf {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let blocks = std::fs::read_dir(src.join("blocks"))
        .unwrap_or_else(|e| panic!("cannot list {}: {e}", src.join("blocks").display()))
        .filter_map(|e| e.ok().map(|e| e.path()));
    let folders = [
        src.join("raster_core"),
        src.join("accelerator"),
        src.join("prim"),
    ];
    blocks
        .chain(folders)
        .map(|d| d.join(file))
        .find(|p| p.is_file())
        .unwrap_or_else(|| panic!("no {file} beside any block in {}", src.display()))
}

/// Run a command to success and return its stdout and stderr.
pub fn run(cmd: &mut Command) -> String {
    let o = cmd
        .output()
        .unwrap_or_else(|e| panic!("cannot run {cmd:?}: {e}"));
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(o.status.success(), "{cmd:?} failed:\n{text}");
    text
}

/// A Verilog string parameter value (quoted as both simulators expect on the command line).
pub fn quoted(path: &Path) -> String {
    format!("\"{}\"", path.display())
}

/// Build test bench `tb_top` (file `<tb_top>.v` beside its block) with `rtl` in Verilator inside `dir`,
/// overriding `params`, run it and return what it printed.
pub fn verilator_bench(dir: &Path, tb_top: &str, rtl: &Path, params: &[(&str, String)]) -> String {
    let mut cmd = Tool::Verilator.command();
    cmd.current_dir(dir)
        .args(["--binary", "-O2", "--top-module", tb_top, "-Wno-fatal"]);
    for (k, v) in params {
        cmd.arg(format!("-G{k}={v}"));
    }
    run(cmd.arg(bench_file(&format!("{tb_top}.v"))).arg(rtl));
    run(&mut Command::new(
        dir.join("obj_dir").join(format!("V{tb_top}")),
    ))
}

/// The same test bench in Icarus Verilog.
pub fn icarus_bench(dir: &Path, tb_top: &str, rtl: &Path, params: &[(&str, String)]) -> String {
    run(&mut icarus_command(dir, tb_top, rtl, params))
}

/// Compile test bench `tb_top` with `rtl` in Icarus inside `dir`; the command that runs it.
fn icarus_command(dir: &Path, tb_top: &str, rtl: &Path, params: &[(&str, String)]) -> Command {
    let sim = dir.join(format!("{tb_top}.vvp"));
    let mut cmd = Tool::Iverilog.command();
    cmd.args(["-g2012", "-o"]).arg(&sim);
    for (k, v) in params {
        cmd.arg(format!("-P{tb_top}.{k}={v}"));
    }
    run(cmd.arg(bench_file(&format!("{tb_top}.v"))).arg(rtl));
    let mut vvp = Tool::Vvp.command();
    vvp.arg("-n").arg(&sim);
    vvp
}

/// A leaf's bench can fail: with bit `bit` of line `line` of the vector file `VECTORS` names
/// (an expected word of case `case`) flipped, the bench in Icarus must exit non-zero after
/// printing a `mismatch:` line and `bit-exact: case/N`.
pub fn assert_bench_catches_a_flipped_bit(
    dir: &Path,
    tb_top: &str,
    rtl: &Path,
    params: &[(&str, String)],
    (line, bit): (usize, usize),
    case: usize,
) {
    let vectors = params
        .iter()
        .find(|(k, _)| *k == "VECTORS")
        .map(|(_, v)| PathBuf::from(v.trim_matches('"')))
        .expect("a VECTORS parameter");
    let text = std::fs::read_to_string(&vectors)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", vectors.display()));
    let bad = dir.join("vectors-corrupted.hex");
    std::fs::write(&bad, crate::verify::bench::flip_hex_bit(&text, line, bit))
        .expect("write the corrupted vectors");
    let params: Vec<(&str, String)> = params
        .iter()
        .map(|(k, v)| match *k {
            "VECTORS" => (*k, quoted(&bad)),
            _ => (*k, v.clone()),
        })
        .collect();
    let o = icarus_command(dir, tb_top, rtl, &params)
        .output()
        .expect("run vvp");
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        !o.status.success(),
        "{tb_top}: a corrupted bench passed:\n{out}"
    );
    assert!(out.contains("mismatch:"), "{tb_top}:\n{out}");
    let verdict = out
        .lines()
        .rev()
        .find_map(|l| l.trim().strip_prefix("bit-exact: "))
        .unwrap_or_else(|| panic!("{tb_top} printed no verdict:\n{out}"));
    let (k, n) = verdict.split_once('/').expect("K/N");
    assert_eq!(k, case.to_string(), "{tb_top}:\n{out}");
    assert_ne!(k, n, "{tb_top}:\n{out}");
}

/// `verilator --lint-only -Wall` on `rtl` with top module `top` and, if given, the waiver file
/// `waivers` (found by [`bench_file`]); returns what Verilator printed (no `%Warning` means clean).
pub fn lint(rtl: &Path, top: &str, waivers: Option<&str>) -> String {
    let mut cmd = Tool::Verilator.command();
    cmd.args(["--lint-only", "-Wall", "--top-module", top]);
    if let Some(w) = waivers {
        cmd.arg(bench_file(w));
    }
    run(cmd.arg(rtl))
}

/// Write `verilog` as `dir/<top>.v` and return its path.
pub fn write_rtl(dir: &Path, top: &str, verilog: &str) -> PathBuf {
    let rtl = dir.join(format!("{top}.v"));
    std::fs::write(&rtl, verilog).unwrap_or_else(|e| panic!("cannot write {}: {e}", rtl.display()));
    rtl
}

/// The checks every emitted block passes: each module name holds `top` and no `$` (so the file
/// can sit in a Vivado project next to others), and `verilator --lint-only -Wall` with the
/// explained waivers of `<top>.vlt` (beside the block) prints no warning.
pub fn assert_named_and_lint_clean(dir: &Path, top: &str, verilog: &str) {
    for line in verilog
        .lines()
        .filter(|l| l.trim_start().starts_with("module "))
    {
        // the module's name, before its port list (ports may carry rust-hdl's `$`: a `Vec` of
        // ports is emitted as `name$0`, `name$1`, legal Verilog identifiers)
        let name = line.split('(').next().unwrap_or(line);
        assert!(!name.contains('$') && name.contains(top), "{line}");
    }
    let out = lint(
        &write_rtl(dir, top, verilog),
        top,
        Some(&format!("{top}.vlt")),
    );
    assert!(!out.contains("%Warning"), "{out}");
}

/// The accelerator's lint waivers: its own (`grip_accelerator.vlt`) and its blocks', each
/// block's re-targeted from the block's file to the file that holds it in the accelerator's
/// RTL: `core_file` for the raster core's (`grip_raster_core.v` as `grip build` splits the RTL,
/// `grip_accelerator.v` for the emitted accelerator in one file), `grip_accelerator.v` for the
/// sampling blocks'.
pub fn accelerator_waivers(core_file: &str) -> String {
    let mut waivers = String::new();
    for (block, file) in [
        ("grip_raster_core", core_file),
        ("grip_weight_unit", "grip_accelerator.v"),
        ("grip_sorter", "grip_accelerator.v"),
        ("grip_resampler", "grip_accelerator.v"),
        ("grip_diffuser", "grip_accelerator.v"),
        ("grip_annealer", "grip_accelerator.v"),
        ("grip_load_decoder", "grip_accelerator.v"),
        ("grip_best_pose", "grip_accelerator.v"),
        ("grip_reset_hold", "grip_accelerator.v"),
        ("grip_axi_registers", "grip_accelerator.v"),
        ("grip_accelerator", "grip_accelerator.v"),
    ] {
        let path = bench_file(&format!("{block}.vlt"));
        let text = std::fs::read_to_string(&path)
            .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
        waivers += &text.replace(&format!("{block}.v\""), &format!("{file}\""));
        waivers.push('\n');
    }
    waivers
}

/// Yosys ([`crate::flow::timing::SYNTH`]) of `rtl` (top `top`); the cell statistics
/// are written to `dir/stat.txt` and returned.
pub fn yosys_stat(dir: &Path, rtl: &Path, top: &str) -> CellCounts {
    let stat = dir.join("stat.txt");
    run(Tool::Yosys.command().arg("-q").arg("-p").arg(format!(
        "read_verilog {}; {} -top {top}; tee -q -o {} stat",
        rtl.display(),
        crate::flow::timing::SYNTH,
        stat.display()
    )));
    CellCounts(
        std::fs::read_to_string(&stat).unwrap_or_else(|e| panic!("no {}: {e}", stat.display())),
    )
}

/// A corrupted bench's run (see [`crate::verify::run_corrupted`]) failed where the flipped bit
/// is, and said so.
pub fn assert_corruption_caught(
    what: &str,
    sim: crate::verify::Sim,
    out: &crate::verify::Outcome,
    probe: &crate::verify::bench::Probe,
) {
    assert!(
        !out.bit_exact(),
        "{what} in {sim}: a corrupted bench passed: {out:?}"
    );
    assert_eq!(out.passed, probe.case, "{what} in {sim}: {out:?} {probe:?}");
    assert!(out.passed < out.cases, "{what} in {sim}: {out:?}");
    let m = out.mismatch.as_deref().unwrap_or("");
    assert!(m.starts_with("mismatch:"), "{what} in {sim}: {out:?}");
}
