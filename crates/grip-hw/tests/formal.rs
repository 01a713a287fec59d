//! The host interface's protocol properties (`flow/formal/host_interface.sv`) on the emitted
//! accelerator of a small configuration, and each property shown able to fail: a top that breaks
//! the behaviour it checks is reported failed by it.

use grip_hw::accelerator as acc;
use grip_hw::flow::formal::{self, restart, Verdict, LABELS};
use std::path::{Path, PathBuf};

/// The small design, emitted and cut, in a folder of its own for the test `name`.
fn cut(name: &str) -> (PathBuf, PathBuf) {
    formal::check_tools().unwrap();
    let dir = std::env::temp_dir().join(format!("grip-formal-test-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let rtl = dir.join("grip_accelerator.v");
    std::fs::write(&rtl, acc::verilog(&formal::small_config())).unwrap();
    let il = formal::cut_design(&[rtl.as_path()], &dir).unwrap();
    (dir, il)
}

#[test]
fn the_host_interface_follows_the_axi_protocols() {
    let (dir, il) = cut("sound");
    let smt = formal::prepare(&il, None, &dir).unwrap();
    let verdicts = formal::check(&smt, formal::DEPTH, formal::INDUCTION_DEPTH, &dir).unwrap();
    let listed: Vec<&str> = verdicts.iter().map(|(l, _)| *l).collect();
    assert_eq!(listed, LABELS);
    for (l, v) in &verdicts {
        println!("{l}: {v}");
        assert!(!matches!(v, Verdict::Failed { .. }), "{l}: {v}");
    }
    // the AXI4-Lite slave's properties close by induction: they hold in every reachable state
    for (l, v) in verdicts.iter().filter(|(l, _)| l.starts_with("axil_")) {
        assert!(matches!(v, Verdict::Proven { .. }), "{l}: {v}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// A top with the accelerator's ports that passes every port through except `altered`
/// (`assign PORT = EXPR;` lines replacing the plain ones); `flip` toggles every clock.
fn altered_top(altered: &[(&str, &str)]) -> String {
    const OUTPUTS: [(&str, u32); 13] = [
        ("s_axil$awready", 1),
        ("s_axil$wready", 1),
        ("s_axil$bresp", 2),
        ("s_axil$bvalid", 1),
        ("s_axil$arready", 1),
        ("s_axil$rdata", 32),
        ("s_axil$rresp", 2),
        ("s_axil$rvalid", 1),
        ("s_axis$tready", 1),
        ("m_axis$tdata", 256),
        ("m_axis$tvalid", 1),
        ("m_axis$tlast", 1),
        ("busy", 1),
    ];
    const INPUTS: [(&str, u32); 15] = [
        ("clock", 1),
        ("aresetn", 1),
        ("s_axil$awaddr", 8),
        ("s_axil$awvalid", 1),
        ("s_axil$wdata", 32),
        ("s_axil$wstrb", 4),
        ("s_axil$wvalid", 1),
        ("s_axil$bready", 1),
        ("s_axil$araddr", 8),
        ("s_axil$arvalid", 1),
        ("s_axil$rready", 1),
        ("s_axis$tdata", 256),
        ("s_axis$tvalid", 1),
        ("s_axis$tlast", 1),
        ("m_axis$tready", 1),
    ];
    let width = |w: u32| {
        if w == 1 {
            String::new()
        } else {
            format!("[{}:0] ", w - 1)
        }
    };
    let mut ports = Vec::new();
    let mut v = String::new();
    for (n, w) in INPUTS {
        ports.push(n.to_string());
        v += &format!("    input wire {}{n};\n", width(w));
    }
    for (n, w) in OUTPUTS {
        ports.push(n.to_string());
        v += &format!(
            "    output wire {}{n};\n    wire {}e_{n};\n",
            width(w),
            width(w)
        );
    }
    v += "    reg flip = 1'b0;\n    always @(posedge clock) flip <= !flip;\n";
    v += "    reg e_bvalid_q = 1'b0;\n    always @(posedge clock) e_bvalid_q <= e_s_axil$bvalid;\n";
    let conns: Vec<String> = INPUTS
        .iter()
        .map(|(n, _)| format!(".{n}({n})"))
        .chain(OUTPUTS.iter().map(|(n, _)| format!(".{n}(e_{n})")))
        .collect();
    v += &format!(
        "    grip_accelerator_as_emitted emitted({});\n",
        conns.join(", ")
    );
    for (n, _) in OUTPUTS {
        match altered.iter().find(|(p, _)| *p == n) {
            Some((_, e)) => v += &format!("    assign {n} = {e};\n"),
            None => v += &format!("    assign {n} = e_{n};\n"),
        }
    }
    format!(
        "module grip_accelerator({});\n{v}endmodule\n",
        ports.join(", ")
    )
}

/// Each property against a top that breaks it: the property's bounded check fails.
#[test]
fn each_property_reports_the_behaviour_it_forbids() {
    let breaks: [(&str, &[(&str, &str)]); 13] = [
        (
            "axil_idle_in_reset",
            &[("s_axil$arready", "e_s_axil$arready | !aresetn")],
        ),
        // BVALID dropped before BREADY
        (
            "axil_b_held",
            &[("s_axil$bvalid", "e_s_axil$bvalid & flip")],
        ),
        (
            "axil_r_held",
            &[("s_axil$rdata", "e_s_axil$rdata ^ {31'b0, flip}")],
        ),
        // a response nobody asked for
        (
            "axil_b_requested",
            &[("s_axil$bvalid", "e_s_axil$bvalid | (aresetn & flip)")],
        ),
        (
            "axil_r_requested",
            &[("s_axil$rvalid", "e_s_axil$rvalid | (aresetn & flip)")],
        ),
        // a second write taken while the first one's response waits
        (
            "axil_one_in_flight",
            &[
                (
                    "s_axil$awready",
                    "e_s_axil$awready | (e_s_axil$bvalid & s_axil$awvalid & s_axil$wvalid)",
                ),
                (
                    "s_axil$wready",
                    "e_s_axil$wready | (e_s_axil$bvalid & s_axil$awvalid & s_axil$wvalid)",
                ),
            ],
        ),
        // the write response a clock late
        (
            "axil_b_answered",
            &[("s_axil$bvalid", "e_bvalid_q & e_s_axil$bvalid")],
        ),
        (
            "axil_r_answered",
            &[("s_axil$rvalid", "e_s_axil$rvalid & flip")],
        ),
        // data taken without its address
        (
            "axil_write_whole",
            &[("s_axil$wready", "e_s_axil$wready ^ (aresetn & flip)")],
        ),
        (
            "axis_trace_idle_in_reset",
            &[("m_axis$tvalid", "e_m_axis$tvalid | !aresetn")],
        ),
        // TVALID lowered before TREADY
        (
            "axis_trace_held",
            &[("m_axis$tvalid", "e_m_axis$tvalid & flip")],
        ),
        (
            "axis_load_idle_in_reset",
            &[("s_axis$tready", "e_s_axis$tready | !aresetn")],
        ),
        // the load port ready while a run is under way
        (
            "axis_load_not_busy",
            &[("s_axis$tready", "e_s_axis$tready | busy")],
        ),
    ];
    let listed: Vec<&str> = breaks.iter().map(|(l, _)| *l).collect();
    assert_eq!(listed, LABELS, "one broken top per property");
    let (dir, il) = cut("broken");
    for (label, altered) in breaks {
        let work = dir.join(label);
        std::fs::create_dir_all(&work).unwrap();
        let smt = formal::prepare(&il, Some(&altered_top(altered)), &work).unwrap();
        let i = LABELS.iter().position(|l| *l == label).unwrap();
        let v = formal::bounded(&smt[i], formal::DEPTH, &work.join("trace.vcd")).unwrap();
        match &v {
            Verdict::Failed { trace, .. } => assert!(trace.is_file(), "{label}: no trace"),
            _ => panic!("{label} missed the top that breaks it: {v}"),
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn an_unknown_file_is_a_clear_error() {
    let dir = std::env::temp_dir().join(format!("grip-formal-test-missing-{}", std::process::id()));
    let e = formal::cut_design(&[Path::new("/nonexistent/grip_accelerator.v")], &dir).unwrap_err();
    assert!(e.contains("yosys failed"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The small design's Verilog, with `edit` applied (`from` replaced by `to`, which must occur),
/// in a folder of its own for the test `name`.
fn emitted(name: &str, edit: Option<(&str, &str)>) -> (PathBuf, PathBuf) {
    formal::check_tools().unwrap();
    let dir = std::env::temp_dir().join(format!("grip-formal-test-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let mut verilog = acc::verilog(&formal::small_config());
    if let Some((from, to)) = edit {
        assert_eq!(verilog.matches(from).count(), 1, "{from}");
        verilog = verilog.replace(from, to);
    }
    let rtl = dir.join("grip_accelerator.v");
    std::fs::write(&rtl, verilog).unwrap();
    (dir, rtl)
}

#[test]
fn a_start_while_busy_changes_nothing() {
    let (dir, rtl) = emitted("restart", None);
    let smt = restart::prepare(&[rtl.as_path()], &dir).unwrap();
    let v = restart::check(&smt, formal::DEPTH, formal::INDUCTION_DEPTH, &dir).unwrap();
    println!("{}: {v}", restart::LABEL);
    assert!(matches!(v, Verdict::Proven { .. }), "{v}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_start_taken_while_busy_is_reported() {
    // a start in the middle of a run restarts it; a start while busy sets the next run's trace
    // request
    let edits = [
        (
            "start_ok = regs$start & ~settling & (state$q == RunState$Idle) & ~start_go$q;",
            "start_ok = regs$start & ~settling & ~start_go$q;",
        ),
        (
            "trace_req$d = trace_req$q;",
            "trace_req$d = regs$start ? regs$trace : trace_req$q;",
        ),
    ];
    for (n, edit) in edits.into_iter().enumerate() {
        let (dir, rtl) = emitted(&format!("restart-broken-{n}"), Some(edit));
        let smt = restart::prepare(&[rtl.as_path()], &dir).unwrap();
        let v = restart::check(&smt, formal::DEPTH, formal::INDUCTION_DEPTH, &dir).unwrap();
        println!("{}: {v}", edit.1);
        match v {
            Verdict::Failed { trace, .. } => assert!(trace.exists(), "{}", trace.display()),
            v => panic!("{}: {v}", edit.1),
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
}

/// The controller's bound prepared for both checked runs, and a run that ends reached under the
/// contracts: the deep checks (full tier) say something.
#[test]
fn a_run_ends_under_the_blocks_contracts() {
    use grip_hw::flow::formal::bound;
    let (dir, rtl) = emitted("bound-cover", None);
    for (n, c) in bound::CHECKED.iter().enumerate() {
        let work = dir.join(format!("run-{n}"));
        let (smt, bound, depth) = bound::prepare(&[rtl.as_path()], c, &work).unwrap();
        assert_eq!(u64::from(depth), bound + bound::PRELUDE);
        assert!(bound::run_ends(&smt, depth, &work).unwrap(), "{c:?}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Full tier (`scripts/test.sh --full`): the controller's bound, deep checks that take minutes.
#[cfg(feature = "full-tier")]
mod full_tier {
    use super::*;
    use grip_hw::flow::formal::bound;

    #[test]
    fn every_run_ends_within_its_bound() {
        let (dir, rtl) = emitted("bound", None);
        for (n, c) in bound::CHECKED.iter().enumerate() {
            let work = dir.join(format!("run-{n}"));
            let (smt, bound, depth) = bound::prepare(&[rtl.as_path()], c, &work).unwrap();
            let v = bound::check(&smt, depth, bound, &work).unwrap();
            println!("{} ({c:?}, bound {bound}): {v}", bound::LABEL);
            assert_eq!(v, Verdict::Bounded { depth }, "{c:?}");
        }
        let _ = std::fs::remove_dir_all(&dir);
    }

    /// The shipped configuration's host interface (`grip build`'s default: 10 cores, 200 x 200,
    /// 4,096-entry meshes): the same verdicts as the small one's.
    #[test]
    fn the_shipped_configuration_follows_the_axi_protocols() {
        use grip_hw::accelerator::top::AcceleratorConfig;
        formal::check_tools().unwrap();
        let dir =
            std::env::temp_dir().join(format!("grip-formal-test-shipped-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let rtl = dir.join("grip_accelerator.v");
        std::fs::write(&rtl, acc::verilog(&AcceleratorConfig::default())).unwrap();
        let il = formal::cut_design(&[rtl.as_path()], &dir).unwrap();
        let smt = formal::prepare(&il, None, &dir).unwrap();
        let verdicts = formal::check(&smt, formal::DEPTH, formal::INDUCTION_DEPTH, &dir).unwrap();
        for (l, v) in &verdicts {
            println!("{l}: {v}");
            assert!(!matches!(v, Verdict::Failed { .. }), "{l}: {v}");
        }
        for (l, v) in verdicts.iter().filter(|(l, _)| l.starts_with("axil_")) {
            assert!(matches!(v, Verdict::Proven { .. }), "{l}: {v}");
        }
        let smt = restart::prepare(&[rtl.as_path()], &dir.join("restart")).unwrap();
        let v = restart::check(&smt, formal::DEPTH, formal::INDUCTION_DEPTH, &dir).unwrap();
        println!("{}: {v}", restart::LABEL);
        assert!(matches!(v, Verdict::Proven { .. }), "{v}");
        let _ = std::fs::remove_dir_all(&dir);
    }

    /// A controller that waits at the end of the resampling phase for one child more than there
    /// are samples never ends its run: the bound fails with a trace.
    #[test]
    fn a_run_that_never_ends_is_reported() {
        let edit = (
            "(diffuser$written == m_eff$q)",
            "(diffuser$written == (m_eff$q + 11'd1))",
        );
        let (dir, rtl) = emitted("bound-broken", Some(edit));
        let c = bound::CHECKED[1];
        let (smt, bound, depth) = bound::prepare(&[rtl.as_path()], &c, &dir).unwrap();
        let v = bound::check(&smt, depth, bound, &dir).unwrap();
        println!("{}: {v}", edit.1);
        match v {
            Verdict::Failed { trace, .. } => assert!(trace.exists(), "{}", trace.display()),
            v => panic!("{}: {v}", edit.1),
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
}
