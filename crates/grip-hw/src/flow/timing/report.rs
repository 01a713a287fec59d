//! The timing report: the verdict, the worst paths and a histogram of end-point slack.

use super::sta::Analysis;

/// Slack the design must keep at every end point: the estimate's margin for what it cannot see
/// (placement, routing detours).
pub const MARGIN_NS: f64 = 0.5;

/// The one-line verdict: `timing: worst slack S ns at F MHz (estimate) -> meets|fails`.
pub fn verdict(a: &Analysis) -> String {
    let mhz = 1000.0 / a.period;
    match a.worst_slack() {
        None => format!("timing: no timed path at {mhz:.0} MHz (estimate) -> meets"),
        Some(s) => format!(
            "timing: worst slack {s:.3} ns at {mhz:.0} MHz (estimate) -> {}",
            if meets(a) { "meets" } else { "fails" }
        ),
    }
}

/// Every end point has non-negative slack.
pub fn meets(a: &Analysis) -> bool {
    a.worst_slack().is_none_or(|s| s >= 0.0)
}

/// End points with slack below `limit`.
pub fn below(a: &Analysis, limit: f64) -> usize {
    a.endpoints.iter().filter(|e| e.slack < limit).count()
}

/// A Markdown section for design `name`: verdict, the worst `paths` paths, the slack histogram
/// and the worst path step by step.
pub fn markdown(name: &str, a: &Analysis, paths: usize) -> String {
    let mut s = format!("## {name}\n\n`{}`\n\n", verdict(a));
    s += &format!(
        "{} end points; {} with negative slack, {} below the {MARGIN_NS} ns margin.\n\n",
        a.endpoints.len(),
        below(a, 0.0),
        below(a, MARGIN_NS)
    );
    if a.endpoints.is_empty() {
        return s;
    }
    s += "| # | start | end | levels | arrival ns | slack ns |\n|---|---|---|---|---|---|\n";
    for (k, e) in a.endpoints.iter().take(paths).enumerate() {
        // a register by the net it holds, anything else by its pin
        let start = e.path.first().map_or("?".to_string(), |p| {
            let at = if p.kind.starts_with("FD") {
                &p.net
            } else {
                &p.from
            };
            format!("{at} ({})", p.kind)
        });
        s += &format!(
            "| {} | {} | {} ({}) | {} | {:.3} | {:.3} |\n",
            k + 1,
            cell(&start),
            cell(&e.name),
            e.kind,
            e.levels,
            e.arrival,
            e.slack
        );
    }
    s += "\nEnd-point slack, ns:\n\n| slack | end points |\n|---|---|\n";
    let lo = a
        .endpoints
        .first()
        .map_or(0.0, |e| e.slack)
        .floor()
        .min(0.0);
    let mut edge = lo;
    while edge < a.period {
        let n = a
            .endpoints
            .iter()
            .filter(|e| e.slack >= edge && e.slack < edge + 0.5)
            .count();
        if n > 0 {
            s += &format!("| {edge:.1} .. {:.1} | {n} |\n", edge + 0.5);
        }
        edge += 0.5;
    }
    let w = &a.endpoints[0];
    s += &format!(
        "\n\nThe worst path, to {}:\n\n| at ns | driver | cell | net |\n|---|---|---|---|\n",
        cell(&w.name)
    );
    for p in &w.path {
        s += &format!(
            "| {:.3} | {} | {} | {} |\n",
            p.at,
            cell(&p.from),
            p.kind,
            cell(&p.net)
        );
    }
    s
}

/// A name fit for a Markdown table cell.
fn cell(s: &str) -> String {
    s.replace('|', "\\|")
}
