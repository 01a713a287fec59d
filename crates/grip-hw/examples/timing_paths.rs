//! The end points below a slack, grouped by the registers at both ends of their worst paths
//! (bit indices and instance numbers folded), worst group first: where a design's timing goes.
//!
//! Run: `cargo run --release -p grip-hw --example timing_paths -- (--rtl FILE.v | --json FILE)
//! --top NAME [--below NS] [--detail N] [--keep-json FILE]`; `--detail N` prints the worst path
//! of the first N groups. The first line is the worst slack over all end points. `--rtl`
//! synthesises with the flow's Yosys script; `--keep-json` saves its netlist for later runs
//! with `--json`.

use grip_hw::flow::timing::{self, netlist::Netlist, sta};
use std::collections::BTreeMap;
use std::path::PathBuf;

fn fold(name: &str) -> String {
    let mut out = String::new();
    let mut in_bits = false;
    let mut last_digit = false;
    for ch in name.split(" (").next().unwrap_or(name).chars() {
        match ch {
            '[' => in_bits = true,
            ']' => in_bits = false,
            _ if in_bits => {}
            '0'..='9' => {
                if !last_digit {
                    out.push('#');
                }
                last_digit = true;
                continue;
            }
            _ => out.push(ch),
        }
        last_digit = false;
    }
    out
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let get = |flag: &str| {
        args.iter()
            .position(|a| a == flag)
            .map(|k| args.get(k + 1).cloned().expect("a value after the flag"))
    };
    let top = get("--top").unwrap_or_else(|| "grip_accelerator".into());
    let below: f64 = get("--below").map_or(0.5, |v| v.parse().expect("--below NS"));
    let json = if let Some(j) = get("--json") {
        std::fs::read_to_string(&j).expect("--json FILE")
    } else {
        let rtl = PathBuf::from(get("--rtl").expect("--rtl FILE.v or --json FILE"));
        let work = std::env::temp_dir().join(format!("grip-timing-paths-{}", std::process::id()));
        let json = timing::synthesise(&[rtl.as_path()], &top, &work).unwrap();
        if let Some(k) = get("--keep-json") {
            std::fs::write(k, &json).unwrap();
        }
        let _ = std::fs::remove_dir_all(&work);
        json
    };
    let n = Netlist::from_json(&json, &top).unwrap();
    let all = sta::analyse_keeping(&n, timing::PERIOD_NS, usize::MAX).unwrap();
    let detail: usize = get("--detail").map_or(0, |v| v.parse().expect("--detail N"));
    let mut groups: BTreeMap<(String, String), (usize, f64, usize, usize)> = BTreeMap::new();
    for (k, e) in all
        .endpoints
        .iter()
        .enumerate()
        .filter(|(_, e)| e.slack < below)
    {
        let start = e.path.first().map_or("?".to_string(), |s| {
            if s.kind.starts_with("FD") {
                s.net.clone()
            } else {
                s.from.clone()
            }
        });
        let g = groups
            .entry((fold(&start), fold(&e.name)))
            .or_insert((0, f64::INFINITY, 0, 0));
        g.0 += 1;
        if e.slack < g.1 {
            g.1 = e.slack;
            g.2 = e.levels;
            g.3 = k;
        }
    }
    let mut rows: Vec<_> = groups.into_iter().collect();
    rows.sort_by(|a, b| a.1 .1.total_cmp(&b.1 .1));
    // the worst slack over every end point, so that a design with none below the margin still
    // says how close it comes
    let worst = all
        .endpoints
        .iter()
        .min_by(|a, b| a.slack.total_cmp(&b.slack));
    if let Some(w) = worst {
        println!(
            "worst slack {:+.3} ns over {} end points ({}, {} levels)",
            w.slack,
            all.endpoints.len(),
            w.name,
            w.levels
        );
    }
    println!(
        "{} end points below {below} ns",
        rows.iter().map(|r| r.1 .0).sum::<usize>()
    );
    for (r, ((start, end), (count, worst, levels, k))) in rows.into_iter().enumerate() {
        println!("{worst:>7.3} ns {count:>5} x {levels:>2} levels  {start}  ->  {end}");
        if r < detail {
            for step in &all.endpoints[k].path {
                println!("            {:>7.3}  {:8} {}", step.at, step.kind, step.net);
            }
        }
    }
}
