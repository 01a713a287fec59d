//! Switching activity for Vivado's power report: a VCD (what Verilator's `--trace` and Icarus's
//! `$dumpvars` write) turned into a SAIF file (Synopsys SAIF 2.0, what `read_saif` takes).
//!
//! For every bit of every net of the VCD, over the dump's duration (from time 0 to its last
//! time stamp): T0, T1 and TX, the time it spent at 0, at 1 and unknown (x or z, and before its
//! first value), and TC, its 0-1 and 1-0 transitions. A change through x counts no toggle. The
//! hierarchy is the VCD's scopes; a vector's bits are `name\[i\]`; characters outside
//! `[A-Za-z0-9_]` in a name are escaped with a backslash. Real-valued variables are left out.

use std::collections::{BTreeMap, VecDeque};
use std::fmt::Write as _;
use std::io::BufRead;

/// The whitespace-separated tokens of a reader, a line at a time (a detection's VCD runs to
/// gigabytes: it is never held whole).
struct Tokens<R> {
    reader: R,
    line: String,
    pending: VecDeque<String>,
    error: Option<String>,
}

impl<R: BufRead> Iterator for Tokens<R> {
    type Item = String;

    fn next(&mut self) -> Option<String> {
        while self.pending.is_empty() {
            self.line.clear();
            match self.reader.read_line(&mut self.line) {
                Ok(0) => return None,
                Ok(_) => self
                    .pending
                    .extend(self.line.split_whitespace().map(str::to_string)),
                Err(e) => {
                    self.error = Some(format!("VCD: cannot read: {e}"));
                    return None;
                }
            }
        }
        self.pending.pop_front()
    }
}

/// One bit's activity, in the VCD's time unit.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Toggles {
    pub t0: u64,
    pub t1: u64,
    pub tx: u64,
    pub tc: u64,
}

/// A VCD variable: where it is and which bits it has.
#[derive(Clone, Debug)]
struct Var {
    /// Scope names from the top.
    scope: Vec<String>,
    name: String,
    /// Bit indices, most significant first (`[7:0]` gives 7..=0; a scalar has none).
    bits: Vec<Option<i64>>,
    /// Index of the value slot of the variable's identifier code.
    slot: usize,
}

/// One identifier code's current value and its bits' activity.
#[derive(Clone, Debug)]
struct Slot {
    /// Current value per bit, most significant first: b'0', b'1' or b'x'.
    value: Vec<u8>,
    since: u64,
    toggles: Vec<Toggles>,
}

impl Slot {
    fn new(width: usize) -> Slot {
        Slot {
            value: vec![b'x'; width],
            since: 0,
            toggles: vec![Toggles::default(); width],
        }
    }

    /// The time from `since` to `now` spent at the current values.
    fn close(&mut self, now: u64) {
        let dt = now - self.since;
        for (v, t) in self.value.iter().zip(&mut self.toggles) {
            match v {
                b'0' => t.t0 += dt,
                b'1' => t.t1 += dt,
                _ => t.tx += dt,
            }
        }
        self.since = now;
    }

    /// A new value at `now` (VCD digits, most significant first, extended to the width).
    fn change(&mut self, now: u64, digits: &[u8]) {
        self.close(now);
        let w = self.value.len();
        let fill = match digits.first() {
            Some(b'x' | b'X') => b'x',
            Some(b'z' | b'Z') => b'x',
            _ => b'0',
        };
        let digits = &digits[digits.len().saturating_sub(w)..];
        let pad = w - digits.len();
        for k in 0..w {
            let d = if k < pad { fill } else { digits[k - pad] };
            let new = match d {
                b'0' => b'0',
                b'1' => b'1',
                _ => b'x',
            };
            let old = self.value[k];
            if old != new && old != b'x' && new != b'x' {
                self.toggles[k].tc += 1;
            }
            self.value[k] = new;
        }
    }
}

/// What a VCD holds: its time unit, its duration and every variable's bits' activity.
#[derive(Clone, Debug, Default)]
pub struct Activity {
    /// The VCD's `$timescale`, e.g. `1 ps`.
    pub timescale: String,
    /// The last time stamp.
    pub duration: u64,
    vars: Vec<Var>,
    slots: Vec<Slot>,
}

impl Activity {
    /// Reads a VCD held in a string.
    pub fn from_vcd(vcd: &str) -> Result<Activity, String> {
        Activity::from_reader(vcd.as_bytes())
    }

    /// Reads a VCD from `reader`, a line at a time. An error names what it could not read.
    pub fn from_reader(reader: impl BufRead) -> Result<Activity, String> {
        let mut tokens = Tokens {
            reader,
            line: String::new(),
            pending: VecDeque::new(),
            error: None,
        };
        let a = Activity::read(&mut tokens);
        match tokens.error {
            Some(e) => Err(e),
            None => a,
        }
    }

    fn read(tokens: &mut impl Iterator<Item = String>) -> Result<Activity, String> {
        let mut a = Activity {
            timescale: "1 ns".into(),
            ..Activity::default()
        };
        let mut codes: BTreeMap<String, usize> = BTreeMap::new();
        let mut scope: Vec<String> = Vec::new();
        let mut now = 0u64;
        let mut header = true;
        while let Some(tok) = tokens.next() {
            let tok = tok.as_str();
            if header {
                match tok {
                    "$timescale" => {
                        let mut t = String::new();
                        for x in tokens.by_ref() {
                            if x == "$end" {
                                break;
                            }
                            t += &x;
                        }
                        let split = t.find(|c: char| !c.is_ascii_digit()).unwrap_or(t.len());
                        a.timescale = format!("{} {}", &t[..split], &t[split..]);
                    }
                    "$scope" => {
                        let _kind = tokens.next();
                        let name = tokens.next().ok_or("VCD: $scope without a name")?;
                        scope.push(name);
                        skip_to_end(tokens);
                    }
                    "$upscope" => {
                        scope.pop();
                        skip_to_end(tokens);
                    }
                    "$var" => {
                        let fields: Vec<String> =
                            tokens.by_ref().take_while(|x| x != "$end").collect();
                        if fields.len() < 4 {
                            return Err(format!("VCD: $var {}: too few fields", fields.join(" ")));
                        }
                        let width: usize = fields[1]
                            .parse()
                            .map_err(|_| format!("VCD: $var {}: bad width", fields.join(" ")))?;
                        if fields[0] == "real" || width == 0 {
                            continue;
                        }
                        let code = fields[2].clone();
                        let (name, range) = split_range(&fields[3..].concat());
                        let slot = *codes.entry(code).or_insert_with(|| {
                            a.slots.push(Slot::new(width));
                            a.slots.len() - 1
                        });
                        let bits = match range {
                            Some((msb, lsb)) if width > 1 || msb != lsb => {
                                let step = if msb >= lsb { -1 } else { 1 };
                                (0..width as i64).map(|k| Some(msb + step * k)).collect()
                            }
                            Some((msb, _)) => vec![Some(msb)],
                            None if width > 1 => (0..width as i64).rev().map(Some).collect(),
                            None => vec![None],
                        };
                        a.vars.push(Var {
                            scope: scope.clone(),
                            name,
                            bits,
                            slot,
                        });
                    }
                    "$enddefinitions" => {
                        skip_to_end(tokens);
                        header = false;
                    }
                    _ if tok.starts_with('$') => skip_to_end(tokens),
                    _ => return Err(format!("VCD: unexpected '{tok}' in the header")),
                }
                continue;
            }
            let b = tok.as_bytes();
            match b[0] {
                b'#' => {
                    let t: u64 = tok[1..]
                        .parse()
                        .map_err(|_| format!("VCD: bad time stamp '{tok}'"))?;
                    if t < now {
                        return Err(format!("VCD: time stamp {t} after {now}"));
                    }
                    now = t;
                }
                b'$' => {
                    // $dumpvars, $dumpon, ... and their $end: the values inside count as changes
                }
                b'0' | b'1' | b'x' | b'X' | b'z' | b'Z' => {
                    if let Some(&s) = codes.get(&tok[1..]) {
                        a.slots[s].change(now, &b[..1]);
                    }
                }
                b'b' | b'B' => {
                    let code = tokens
                        .next()
                        .ok_or("VCD: a vector value without its code")?;
                    if let Some(&s) = codes.get(&code) {
                        a.slots[s].change(now, &b[1..]);
                    }
                }
                b'r' | b'R' => {
                    tokens.next();
                }
                _ => return Err(format!("VCD: unexpected '{tok}'")),
            }
        }
        if header {
            return Err("VCD: no $enddefinitions".into());
        }
        for s in &mut a.slots {
            s.close(now);
        }
        a.duration = now;
        Ok(a)
    }

    /// The activity of `path` (scopes and name joined by `.`, e.g. `tb.dut.count`) bit `bit`
    /// (`None` for a scalar), if the VCD has it.
    pub fn toggles(&self, path: &str, bit: Option<i64>) -> Option<Toggles> {
        self.vars.iter().find_map(|v| {
            let full = v
                .scope
                .iter()
                .chain([&v.name])
                .cloned()
                .collect::<Vec<_>>()
                .join(".");
            let k = v.bits.iter().position(|&b| b == bit)?;
            (full == path).then(|| self.slots[v.slot].toggles[k])
        })
    }

    /// The SAIF file: a header naming `program`, then the instances and their nets.
    pub fn saif(&self, program: &str) -> String {
        // scope path -> nets (name, bit, toggles), in the VCD's order
        let mut tree: BTreeMap<Vec<String>, Vec<(String, Toggles)>> = BTreeMap::new();
        for v in &self.vars {
            let nets = tree.entry(v.scope.clone()).or_default();
            for (k, bit) in v.bits.iter().enumerate() {
                let name = match bit {
                    Some(i) => format!("{}\\[{i}\\]", escape(&v.name)),
                    None => escape(&v.name),
                };
                nets.push((name, self.slots[v.slot].toggles[k]));
            }
        }
        let mut s = String::new();
        s += "(SAIFILE\n(SAIFVERSION \"2.0\")\n(DIRECTION \"backward\")\n(DESIGN )\n";
        let _ = writeln!(s, "(PROGRAM_NAME \"{program}\")\n(DIVIDER / )");
        let _ = writeln!(
            s,
            "(TIMESCALE {})\n(DURATION {})",
            self.timescale, self.duration
        );
        let mut open: Vec<String> = Vec::new();
        for (path, nets) in &tree {
            // close the instances the path leaves, open the ones it enters
            let common = open.iter().zip(path).take_while(|(a, b)| a == b).count();
            while open.len() > common {
                open.pop();
                let _ = writeln!(s, "{})", "  ".repeat(open.len() + 1));
            }
            for name in &path[common..] {
                let _ = writeln!(
                    s,
                    "{}(INSTANCE {}",
                    "  ".repeat(open.len() + 1),
                    escape(name)
                );
                open.push(name.clone());
            }
            let ind = "  ".repeat(open.len() + 1);
            let _ = writeln!(s, "{ind}(NET");
            for (name, t) in nets {
                let _ = writeln!(
                    s,
                    "{ind}  ({name} (T0 {}) (T1 {}) (TX {}) (TC {}) (IG 0))",
                    t.t0, t.t1, t.tx, t.tc
                );
            }
            let _ = writeln!(s, "{ind})");
        }
        while !open.is_empty() {
            open.pop();
            let _ = writeln!(s, "{})", "  ".repeat(open.len() + 1));
        }
        s += ")\n";
        s
    }
}

fn skip_to_end(tokens: &mut impl Iterator<Item = String>) {
    for t in tokens.by_ref() {
        if t == "$end" {
            break;
        }
    }
}

/// `name[7:0]` (or `name [7:0]`, `name[3]`) into the name and its range.
fn split_range(reference: &str) -> (String, Option<(i64, i64)>) {
    if let Some(open) = reference.find('[') {
        let inner = reference[open + 1..].trim_end_matches(']');
        let mut parts = inner.split(':').map(|p| p.trim().parse::<i64>());
        if let Some(Ok(msb)) = parts.next() {
            let lsb = match parts.next() {
                Some(Ok(l)) => l,
                Some(Err(_)) => return (reference.to_string(), None),
                None => msb,
            };
            return (reference[..open].to_string(), Some((msb, lsb)));
        }
    }
    (reference.to_string(), None)
}

/// A SAIF identifier: every character outside `[A-Za-z0-9_]` escaped with a backslash.
fn escape(name: &str) -> String {
    let mut s = String::with_capacity(name.len());
    for c in name.chars() {
        if !(c.is_ascii_alphanumeric() || c == '_') {
            s.push('\\');
        }
        s.push(c);
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 3-bit counter counting every 10 time units from 0, and a clock of period 10, for 8
    /// counts: worked out by hand.
    const COUNTER: &str = "$date today $end\n$timescale 1ps $end\n$scope module tb $end\n\
        $var wire 1 ! clock $end\n$scope module dut $end\n$var reg 3 \" count [2:0] $end\n\
        $var wire 1 # sig$x $end\n$upscope $end\n$upscope $end\n$enddefinitions $end\n\
        #0\n$dumpvars\n0!\nb0 \"\nx#\n$end\n#5\n1!\n#10\n0!\nb1 \"\n#15\n1!\n#20\n0!\nb10 \"\n\
        #25\n1!\n#30\n0!\nb11 \"\n#35\n1!\n#40\n0!\nb100 \"\n0#\n#45\n1!\n#50\n0!\nb101 \"\n\
        #55\n1!\n#60\n0!\nb110 \"\n#65\n1!\n#70\n0!\nb111 \"\n#75\n1!\n#80\n0!\nb0 \"\n";

    #[test]
    fn a_counters_bits_toggle_half_as_often_as_the_bit_below() {
        let a = Activity::from_vcd(COUNTER).unwrap();
        assert_eq!(a.duration, 80);
        assert_eq!(a.timescale, "1 ps");
        let bit = |k| a.toggles("tb.dut.count", Some(k)).unwrap();
        // 8 counts: bit 0 toggles 8 times, bit 1 4, bit 2 2; each is 1 half the time
        for (k, tc) in [(0, 8), (1, 4), (2, 2)] {
            assert_eq!(
                bit(k),
                Toggles {
                    t0: 40,
                    t1: 40,
                    tx: 0,
                    tc
                },
                "bit {k}"
            );
        }
        // the clock: 16 edges, high 5 of every 10
        assert_eq!(
            a.toggles("tb.clock", None).unwrap(),
            Toggles {
                t0: 40,
                t1: 40,
                tx: 0,
                tc: 16
            }
        );
        // unknown until 40, then 0: no toggle through x
        assert_eq!(
            a.toggles("tb.dut.sig$x", None).unwrap(),
            Toggles {
                t0: 40,
                t1: 0,
                tx: 40,
                tc: 0
            }
        );
    }

    #[test]
    fn the_saif_nests_the_scopes_and_names_each_bit() {
        let s = Activity::from_vcd(COUNTER).unwrap().saif("grip test");
        assert!(s.starts_with("(SAIFILE\n(SAIFVERSION \"2.0\")"), "{s}");
        assert!(s.contains("(TIMESCALE 1 ps)\n(DURATION 80)"), "{s}");
        assert!(
            s.contains("(count\\[1\\] (T0 40) (T1 40) (TX 0) (TC 4) (IG 0))"),
            "{s}"
        );
        assert!(
            s.contains("(sig\\$x (T0 40) (T1 0) (TX 40) (TC 0) (IG 0))"),
            "{s}"
        );
        // tb holds the clock and the instance dut; the parentheses balance
        let tb = s.find("(INSTANCE tb").unwrap();
        let dut = s.find("(INSTANCE dut").unwrap();
        let clock = s.find("(clock ").unwrap();
        assert!(tb < clock && clock < dut, "{s}");
        let depth = s.chars().fold(0i64, |d, c| match c {
            '(' => d + 1,
            ')' => d - 1,
            _ => d,
        });
        assert_eq!(depth, 0, "{s}");
    }

    #[test]
    fn a_broken_vcd_is_an_error_naming_what_it_could_not_read() {
        assert!(Activity::from_vcd("$enddefinitions $end\n#5\n#3\n")
            .unwrap_err()
            .contains("time stamp 3 after 5"));
        assert!(Activity::from_vcd("$var wire 1 $end")
            .unwrap_err()
            .contains("too few fields"));
        assert!(Activity::from_vcd("$timescale 1ps $end")
            .unwrap_err()
            .contains("no $enddefinitions"));
    }
}
