//! What `grip build` writes: the accelerator's RTL split into files with a file list, the Vivado
//! non-project flow and block design for the ZCU102, the XDC, the register map (Markdown and C
//! header), the device-tree overlay for Linux on the board and the Yosys resource reports. Every
//! text is generated here; nothing is edited by hand.

pub mod device_tree;
pub mod formal;
pub mod reports;
pub mod rtl;
pub mod saif;
pub mod timing;
pub mod vivado;

/// The FPGA of the ZCU102.
pub const PART: &str = "xczu9eg-ffvb1156-2-e";
/// The board's constraints (the repository's `constraints/zcu102.xdc`).
pub const XDC: &str = include_str!("../../../../constraints/zcu102.xdc");

/// Runs Yosys quietly with `args` (`-p SCRIPT` or `-s FILE`); on failure the error names `what`
/// and gives the last lines Yosys wrote.
pub(crate) fn run_yosys<S: AsRef<std::ffi::OsStr>>(args: &[S], what: &str) -> Result<(), String> {
    let yosys = crate::tools::Tool::Yosys;
    let out = yosys
        .command()
        .arg("-q")
        .args(args)
        .output()
        .map_err(|e| yosys.cannot_run(&e))?;
    if !out.status.success() {
        let err = String::from_utf8_lossy(&out.stderr);
        let tail: Vec<&str> = err.lines().rev().take(5).collect();
        return Err(format!(
            "yosys failed on {what}: {}",
            tail.into_iter().rev().collect::<Vec<_>>().join("\n")
        ));
    }
    Ok(())
}
