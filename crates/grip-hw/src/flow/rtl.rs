//! The accelerator's Verilog as files: the shared raster core, the rest of the accelerator, and
//! a block-design wrapper whose attributes tell Vivado the AXI interfaces and the clock.

use crate::accelerator::top::AcceleratorConfig;
use crate::accelerator::{verilog, CORE_MODULE, TOP};
use crate::flow::vivado::CLOCK_HZ;

/// Module of the block-design wrapper.
pub const WRAPPER: &str = "grip_accelerator_bd";

/// `(file name, text)` of every RTL file, in the order a tool reads them.
pub fn files(hw: &AcceleratorConfig) -> Vec<(String, String)> {
    let (core, rest) = split_modules(&verilog(hw), CORE_MODULE);
    vec![
        (format!("{CORE_MODULE}.v"), core),
        (format!("{TOP}.v"), rest),
        (format!("{WRAPPER}.v"), wrapper(hw)),
    ]
}

/// The file list (`files.f`, one path per line relative to the list).
pub fn file_list(files: &[(String, String)]) -> String {
    files.iter().map(|(n, _)| format!("{n}\n")).collect()
}

/// Modules whose names start with `prefix` (the module itself and its `prefix__` children) and
/// the rest, each keeping its text.
pub fn split_modules(verilog: &str, prefix: &str) -> (String, String) {
    let (mut mine, mut rest) = (String::new(), String::new());
    let mut current_is_mine = false;
    for line in verilog.split_inclusive('\n') {
        if let Some(name) = line.strip_prefix("module ") {
            let name = name
                .split(|c: char| c == '(' || c.is_whitespace())
                .next()
                .unwrap_or("");
            current_is_mine = name == prefix || name.starts_with(&format!("{prefix}__"));
        }
        if current_is_mine {
            mine.push_str(line);
        } else {
            rest.push_str(line);
        }
        if line.starts_with("endmodule") {
            current_is_mine = false;
        }
    }
    (mine, rest)
}

/// The block-design wrapper: the accelerator's ports with Vivado interface attributes (AXI4-Lite
/// slave `s_axil`, AXI4-Stream slave `s_axis` and master `m_axis`, all on clock `aclk` with the
/// active-low reset `aresetn`).
pub fn wrapper(hw: &AcceleratorConfig) -> String {
    let lite = [
        ("awaddr", "input", 8, "AWADDR"),
        ("awvalid", "input", 1, "AWVALID"),
        ("awready", "output", 1, "AWREADY"),
        ("wdata", "input", 32, "WDATA"),
        ("wstrb", "input", 4, "WSTRB"),
        ("wvalid", "input", 1, "WVALID"),
        ("wready", "output", 1, "WREADY"),
        ("bresp", "output", 2, "BRESP"),
        ("bvalid", "output", 1, "BVALID"),
        ("bready", "input", 1, "BREADY"),
        ("araddr", "input", 8, "ARADDR"),
        ("arvalid", "input", 1, "ARVALID"),
        ("arready", "output", 1, "ARREADY"),
        ("rdata", "output", 32, "RDATA"),
        ("rresp", "output", 2, "RRESP"),
        ("rvalid", "output", 1, "RVALID"),
        ("rready", "input", 1, "RREADY"),
    ];
    let stream_in = [
        ("tdata", "input", 256, "TDATA"),
        ("tvalid", "input", 1, "TVALID"),
        ("tready", "output", 1, "TREADY"),
        ("tlast", "input", 1, "TLAST"),
    ];
    let stream_out = [
        ("tdata", "output", 256, "TDATA"),
        ("tvalid", "output", 1, "TVALID"),
        ("tready", "input", 1, "TREADY"),
        ("tlast", "output", 1, "TLAST"),
    ];
    let mut ports = vec![
        format!("    (* X_INTERFACE_INFO = \"xilinx.com:signal:clock:1.0 aclk CLK\" *)\n    (* X_INTERFACE_PARAMETER = \"ASSOCIATED_BUSIF s_axil:s_axis:m_axis, ASSOCIATED_RESET aresetn, FREQ_HZ {CLOCK_HZ}\" *)\n    input wire aclk"),
        "    (* X_INTERFACE_INFO = \"xilinx.com:signal:reset:1.0 aresetn RST\" *)\n    (* X_INTERFACE_PARAMETER = \"POLARITY ACTIVE_LOW\" *)\n    input wire aresetn".to_string(),
    ];
    let mut conns = vec![
        "        .clock(aclk)".to_string(),
        "        .aresetn(aresetn)".to_string(),
    ];
    let mut group = |bus: &str,
                     kind: &str,
                     sigs: &[(&str, &str, usize, &str)],
                     first_param: Option<&str>| {
        for (k, (s, dir, w, logical)) in sigs.iter().enumerate() {
            let range = if *w > 1 {
                format!("[{}:0] ", w - 1)
            } else {
                String::new()
            };
            let param = match (k, first_param) {
                (0, Some(p)) => format!("\n    (* X_INTERFACE_PARAMETER = \"{p}\" *)"),
                _ => String::new(),
            };
            ports.push(format!(
                "    (* X_INTERFACE_INFO = \"xilinx.com:interface:{kind}:1.0 {bus} {logical}\" *){param}\n    {dir} wire {range}{bus}_{s}"
            ));
            conns.push(format!("        .{bus}_{s}({bus}_{s})"));
        }
    };
    group(
        "s_axil",
        "aximm",
        &lite,
        Some("PROTOCOL AXI4LITE, DATA_WIDTH 32, ADDR_WIDTH 8"),
    );
    group(
        "s_axis",
        "axis",
        &stream_in,
        Some("TDATA_NUM_BYTES 32, HAS_TLAST 1"),
    );
    group(
        "m_axis",
        "axis",
        &stream_out,
        Some("TDATA_NUM_BYTES 32, HAS_TLAST 1"),
    );
    ports.push("    output wire busy".into());
    conns.push("        .busy(busy)".into());
    format!(
        "// Block-design wrapper of {TOP} ({}, frames up to {s} x {s}, meshes up to {} \
         vertices and {} triangles). Generated by `grip build`: do not edit.\n\
         // Register map: docs/register-map.md (and include/grip_accelerator.h).\n\
         module {WRAPPER} (\n{}\n);\n    {TOP} accelerator (\n{}\n    );\nendmodule\n",
        hw.cores_phrase(),
        hw.max_vertices,
        hw.max_triangles,
        ports.join(",\n"),
        conns.join(",\n"),
        s = hw.max_size,
    )
}
