//! The accelerator with its datapath blocks everted, for the controller's checks: the blocks of
//! [`super::CUT`] removed (Yosys `expose -evert`), their outputs made inputs of the accelerator
//! and their inputs outputs (named `instance.port`), and every register's output exposed as an
//! output too (`expose -dff`, named `register.q`). A check's wrapper then drives the blocks'
//! answers itself (shared between two copies, or under a contract) and sees every register.

use super::{read_with_cut_cells, yosys};
use std::path::{Path, PathBuf};

/// One port of the everted accelerator.
#[derive(Clone, Debug)]
pub(super) struct Port {
    pub name: String,
    pub output: bool,
    pub width: usize,
}

/// The accelerator of the Verilog files `rtl` with the blocks of [`CUT`] everted and every
/// register exposed, as Yosys RTLIL in `work` (module `grip_accelerator`), and its ports.
pub(super) fn everted_design(rtl: &[&Path], work: &Path) -> Result<(PathBuf, Vec<Port>), String> {
    std::fs::create_dir_all(work).map_err(|e| format!("{}: {e}", work.display()))?;
    let il = work.join("grip_accelerator_everted.il");
    let json = work.join("grip_accelerator_everted.json");
    let mut s = read_with_cut_cells(rtl);
    s += "expose -evert %\nselect -clear\n";
    s += "hierarchy -top grip_accelerator\nflatten\nopt_clean\nexpose -dff\n";
    s += &format!(
        "write_rtlil {}\nwrite_json {}\n",
        il.display(),
        json.display()
    );
    yosys(&s, work, "evert")?;
    let text = std::fs::read_to_string(&json).map_err(|e| format!("{}: {e}", json.display()))?;
    let netlist: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| format!("{}: {e}", json.display()))?;
    let ports = netlist["modules"]["grip_accelerator"]["ports"]
        .as_object()
        .ok_or_else(|| format!("{}: no module grip_accelerator", json.display()))?;
    let ports: Vec<Port> = ports
        .iter()
        .map(|(name, p)| Port {
            name: name.clone(),
            output: p["direction"] == "output",
            width: p["bits"].as_array().map_or(0, Vec::len),
        })
        .collect();
    port(&ports, "clock")?;
    Ok((il, ports))
}

/// The index of the port `name`, or an error naming it (the emitted design changed).
pub(super) fn port(ports: &[Port], name: &str) -> Result<usize, String> {
    ports.iter().position(|p| p.name == name).ok_or_else(|| {
        format!("the everted accelerator has no port `{name}`: the emitted design changed")
    })
}

/// A Verilog escaped identifier (ends in a space).
pub(super) fn escaped(name: &str) -> String {
    format!("\\{name} ")
}

/// A declaration's range, `[w-1:0] ` (nothing for one bit).
pub(super) fn range(width: usize) -> String {
    if width > 1 {
        format!("[{}:0] ", width - 1)
    } else {
        String::new()
    }
}
