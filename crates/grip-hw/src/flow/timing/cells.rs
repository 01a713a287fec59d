//! What each primitive contributes to timing: the outputs its clock launches (start points), the
//! inputs its clock captures (end points) and its combinational arcs, with the figures of
//! [`super::delays`]. Clock pins are not data: no path starts or ends at them.

use super::delays as d;
use super::netlist::Cell;

/// A cell's timing, pin by pin (every bit of a pin alike).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CellTiming {
    /// Outputs launched by the clock, with the clock-to-out delay.
    pub starts: Vec<(String, f64)>,
    /// Inputs captured by the clock, with the setup time.
    pub ends: Vec<(String, f64)>,
    /// Combinational arcs: input pin, output pin, delay.
    pub arcs: Vec<(String, String, f64)>,
    /// A buffer or inverter that costs nothing of its own (its input net neither).
    pub wire: bool,
}

/// Clock pins of the primitives.
pub fn is_clock_pin(kind: &str, pin: &str) -> bool {
    matches!(pin, "C" | "CLK" | "WCLK" | "CLKARDCLK" | "CLKBWRCLK")
        || (kind.starts_with("BUFG") && pin == "I")
}

fn pins(cell: &Cell, out: bool) -> Vec<String> {
    cell.pins
        .iter()
        .filter(|p| (p.dir == super::netlist::Dir::Output) == out)
        .filter(|p| !is_clock_pin(&cell.kind, &p.name))
        .map(|p| p.name.clone())
        .collect()
}

fn all_arcs(cell: &Cell, delay: f64) -> Vec<(String, String, f64)> {
    let (ins, outs) = (pins(cell, false), pins(cell, true));
    ins.iter()
        .flat_map(|i| outs.iter().map(move |o| (i.clone(), o.clone(), delay)))
        .collect()
}

/// The timing of `cell`, or why it is not modelled.
pub fn timing_of(cell: &Cell) -> Result<CellTiming, String> {
    let k = cell.kind.as_str();
    let mut t = CellTiming::default();
    match k {
        "LUT1" | "LUT2" | "LUT3" | "LUT4" | "LUT5" => t.arcs = all_arcs(cell, d::LUT5),
        "LUT6" => t.arcs = all_arcs(cell, d::LUT6),
        "MUXF7" => t.arcs = all_arcs(cell, d::MUXF7),
        "MUXF8" | "MUXF9" => t.arcs = all_arcs(cell, d::MUXF8),
        "CARRY4" | "CARRY8" => {
            for i in pins(cell, false) {
                for o in pins(cell, true) {
                    let delay = match (i.as_str(), o.as_str()) {
                        ("CI", "CO") => d::CARRY_THROUGH,
                        ("CI", _) => d::CARRY_OUT,
                        _ => d::CARRY_IN,
                    };
                    t.arcs.push((i.clone(), o, delay));
                }
            }
        }
        "INV" | "BUFG" | "BUFGCE" | "IBUF" | "OBUF" | "IBUFG" => {
            t.arcs = all_arcs(cell, 0.0);
            t.wire = true;
        }
        "FDRE" | "FDSE" | "FDCE" | "FDPE" => {
            t.starts.push(("Q".into(), d::FF_CLOCK_TO_Q));
            for p in pins(cell, false) {
                let setup = match p.as_str() {
                    "D" => d::FF_SETUP_D,
                    "CE" => d::FF_SETUP_CE,
                    _ => d::FF_SETUP_SR,
                };
                t.ends.push((p, setup));
            }
        }
        "SRL16E" | "SRLC16E" | "SRLC32E" => {
            for o in pins(cell, true) {
                t.starts.push((o.clone(), d::LUTRAM_CLOCK_TO_OUT));
                t.arcs.push(("A".into(), o, d::LUT6));
            }
            for p in pins(cell, false) {
                if p != "A" {
                    t.ends.push((p, d::LUTRAM_SETUP));
                }
            }
        }
        _ if k.starts_with("RAM") && !k.starts_with("RAMB") => {
            // LUT RAM: written on the clock, read through its address like a LUT
            for o in pins(cell, true) {
                t.starts.push((o.clone(), d::LUTRAM_CLOCK_TO_OUT));
                for a in pins(cell, false) {
                    if a.starts_with('A') || a.starts_with("DPRA") {
                        t.arcs.push((a, o.clone(), d::LUT6));
                    }
                }
            }
            for p in pins(cell, false) {
                t.ends.push((p, d::LUTRAM_SETUP));
            }
        }
        "RAMB18E2" | "RAMB36E2" => {
            for o in pins(cell, true) {
                let reg = if o.contains("BDOUT") || o.starts_with("CASDOUTB") {
                    cell.param("DOB_REG")
                } else {
                    cell.param("DOA_REG")
                };
                let delay = if reg != 0 {
                    d::BRAM_CLOCK_TO_OUT_REG
                } else {
                    d::BRAM_CLOCK_TO_OUT
                };
                t.starts.push((o, delay));
            }
            for p in pins(cell, false) {
                t.ends.push((p, d::BRAM_SETUP));
            }
        }
        "DSP48E2" => {
            let regs = [
                "AREG", "BREG", "CREG", "DREG", "ADREG", "MREG", "PREG", "ACASCREG", "BCASCREG",
            ];
            if regs.iter().all(|r| cell.param(r) == 0) {
                t.arcs = all_arcs(cell, d::DSP_COMBINATIONAL);
            } else {
                // registers inside: the whole multiply is charged before the first of them
                // (pessimistic), and the outputs leave a register
                for p in pins(cell, false) {
                    t.ends.push((p, d::DSP_COMBINATIONAL));
                }
                for o in pins(cell, true) {
                    t.starts.push((o, d::DSP_CLOCK_TO_OUT));
                }
            }
        }
        "VCC" | "GND" | "$scopeinfo" => {}
        _ => {
            return Err(format!(
                "cell {} is a {k}, which the timing model does not know",
                cell.name
            ))
        }
    }
    Ok(t)
}
