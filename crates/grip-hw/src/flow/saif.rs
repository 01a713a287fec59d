//! Switching activity for Vivado's power report: a VCD (what Verilator's `--trace` and Icarus's
//! `$dumpvars` write) turned into a SAIF file (Synopsys SAIF 2.0, what `read_saif` takes).
//!
//! For every bit of every net of the VCD, over the dump's duration (from its first time stamp to
//! its last): T0, T1 and TX, the time it spent at 0, at 1 and unknown (x or z, and before its
//! first value), and TC, its 0-1 and 1-0 transitions. A change through x counts no toggle. The
//! hierarchy is the VCD's scopes; a vector's bits are `name\[i\]`; characters outside
//! `[A-Za-z0-9_]` in a name are escaped with a backslash. Real-valued variables are left out.
//! [`Activity::saif_view`] writes one scope's subtree under the instance path of the design
//! Vivado reads it into, in the time of the real clock.

use std::collections::{BTreeMap, HashMap, VecDeque};
use std::fmt::Write as _;
use std::io::BufRead;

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

/// One identifier code's current value and its bits' activity, least significant bit first:
/// the value as two bit planes (ones, unknowns), so that a change costs a word per 64 bits plus
/// the bits that changed. The times at 1 and unknown are kept as sums of signed change times (a
/// bit that rises at t1 and falls at t2 adds t2 - t1), settled when the dump ends.
#[derive(Clone, Debug)]
struct Slot {
    width: usize,
    ones: Vec<u64>,
    unknown: Vec<u64>,
    t1: Vec<i64>,
    tx: Vec<i64>,
    tc: Vec<u64>,
    /// Each bit's activity, once the dump has ended.
    toggles: Vec<Toggles>,
    /// Scratch planes of the value being read.
    new_ones: Vec<u64>,
    new_unknown: Vec<u64>,
}

/// The set bits of `m`, as positions from `base`.
fn set_bits(mut m: u64, base: usize) -> impl Iterator<Item = usize> {
    std::iter::from_fn(move || {
        (m != 0).then(|| {
            let k = m.trailing_zeros() as usize;
            m &= m - 1;
            base + k
        })
    })
}

impl Slot {
    fn new(width: usize) -> Slot {
        let words = width.div_ceil(64);
        let mut unknown = vec![u64::MAX; words];
        if !width.is_multiple_of(64) {
            unknown[words - 1] = (1u64 << (width % 64)) - 1;
        }
        Slot {
            width,
            ones: vec![0; words],
            unknown,
            t1: vec![0; width],
            tx: vec![0; width],
            tc: vec![0; width],
            toggles: Vec::new(),
            new_ones: vec![0; words],
            new_unknown: vec![0; words],
        }
    }

    /// The dump opens at `start`: every bit is unknown from there.
    fn open(&mut self, start: u64) {
        self.tx.fill(-(start as i64));
    }

    /// The dump ends at `end`: every bit's times from `start`.
    fn close(&mut self, start: u64, end: u64) {
        let (start, end) = (start as i64, end as i64);
        self.toggles = (0..self.width)
            .map(|b| {
                let (w, m) = (b / 64, 1u64 << (b % 64));
                let t1 = self.t1[b] + if self.ones[w] & m != 0 { end } else { 0 };
                let tx = self.tx[b] + if self.unknown[w] & m != 0 { end } else { 0 };
                Toggles {
                    t0: (end - start - t1 - tx) as u64,
                    t1: t1 as u64,
                    tx: tx as u64,
                    tc: self.tc[b],
                }
            })
            .collect();
    }

    /// A new value at `now` (VCD digits, most significant first, extended to the width: with
    /// x or z where the first digit is one, else with 0).
    fn change(&mut self, now: u64, digits: &[u8]) {
        let fill_unknown = matches!(digits.first(), Some(b'x' | b'X' | b'z' | b'Z'));
        let digits = &digits[digits.len().saturating_sub(self.width)..];
        // 64 digits per word, least significant last, 8 at a time
        for (w, chunk) in digits.rchunks(64).enumerate() {
            let (mut o, mut u) = (0u64, 0u64);
            let groups = chunk.len() / 8;
            for g in 0..groups {
                let end = chunk.len() - 8 * g;
                let eight: [u8; 8] = chunk[end - 8..end].try_into().expect("8 digits");
                let (go, gu) = pack_digits(u64::from_be_bytes(eight));
                o |= go << (8 * g);
                u |= gu << (8 * g);
            }
            for (k, &d) in chunk[..chunk.len() - 8 * groups].iter().rev().enumerate() {
                let v = d.wrapping_sub(b'0');
                o |= u64::from(v == 1) << (8 * groups + k);
                u |= u64::from(v > 1) << (8 * groups + k);
            }
            self.new_ones[w] = o;
            self.new_unknown[w] = u;
        }
        let given = digits.len().div_ceil(64);
        self.new_ones[given..].fill(0);
        self.new_unknown[given..].fill(0);
        if fill_unknown {
            for b in digits.len()..self.width {
                self.new_unknown[b / 64] |= 1u64 << (b % 64);
            }
        }
        let now = now as i64;
        for w in 0..self.ones.len() {
            let (o, u) = (self.new_ones[w], self.new_unknown[w]);
            let (old_o, old_u) = (self.ones[w], self.unknown[w]);
            // a bit's 1 (and its x) ends or starts here
            let (o_was, o_is) = (old_o & !old_u, o & !u);
            for b in set_bits(o_was & !o_is, w * 64) {
                self.t1[b] += now;
            }
            for b in set_bits(o_is & !o_was, w * 64) {
                self.t1[b] -= now;
            }
            for b in set_bits(old_u & !u, w * 64) {
                self.tx[b] += now;
            }
            for b in set_bits(u & !old_u, w * 64) {
                self.tx[b] -= now;
            }
            for b in set_bits((old_o ^ o) & !old_u & !u, w * 64) {
                self.tc[b] += 1;
            }
            self.ones[w] = o;
            self.unknown[w] = u;
        }
    }
}

/// Eight VCD digits, the last in the lowest byte, as two 8-bit planes (bit i from byte i): the
/// ones ('1') and the unknowns (any byte but '0' and '1').
fn pack_digits(x: u64) -> (u64, u64) {
    const LOW: u64 = 0x0101_0101_0101_0101;
    const SEVEN: u64 = 0x7F7F_7F7F_7F7F_7F7F;
    // the byte's bit 0 goes to bit i of the top byte
    const GATHER: u64 = 0x0102_0408_1020_4080;
    let t = (x ^ 0x3030_3030_3030_3030) & 0xFEFE_FEFE_FEFE_FEFE;
    let unknown = ((t | (t & SEVEN).wrapping_add(SEVEN)) >> 7) & LOW;
    let ones = x & LOW & !unknown;
    (
        ones.wrapping_mul(GATHER) >> 56,
        unknown.wrapping_mul(GATHER) >> 56,
    )
}

/// The header's whitespace-separated tokens, a line at a time.
struct Tokens<'r, R> {
    reader: &'r mut R,
    line: &'r mut Vec<u8>,
    pending: VecDeque<String>,
    bytes: u64,
}

impl<R: BufRead> Tokens<'_, R> {
    fn next(&mut self) -> Result<Option<String>, String> {
        while self.pending.is_empty() {
            self.line.clear();
            let n = self
                .reader
                .read_until(b'\n', self.line)
                .map_err(|e| format!("VCD: cannot read: {e}"))?;
            if n == 0 {
                return Ok(None);
            }
            self.bytes += n as u64;
            self.pending.extend(
                String::from_utf8_lossy(self.line)
                    .split_whitespace()
                    .map(str::to_string),
            );
        }
        Ok(self.pending.pop_front())
    }

    /// The tokens up to the next `$end`.
    fn until_end(&mut self) -> Result<Vec<String>, String> {
        let mut got = Vec::new();
        while let Some(t) = self.next()? {
            if t == "$end" {
                break;
            }
            got.push(t);
        }
        Ok(got)
    }
}

/// A VCD identifier code's slot: dense for the short codes simulators hand out in order.
#[derive(Default)]
struct Codes {
    dense: Vec<u32>,
    sparse: HashMap<Vec<u8>, u32>,
}

impl Codes {
    /// The code as a number, if it is short: its printable characters as the digits 1..=94 of
    /// a bijective base-95 numeral, so that codes of different lengths never meet.
    fn number(code: &[u8]) -> Option<usize> {
        if code.is_empty() || code.len() > 4 {
            return None;
        }
        let n = code.iter().try_fold(0usize, |n, &c| {
            (33..=126)
                .contains(&c)
                .then(|| n * 95 + usize::from(c - 32))
        })?;
        (n < 1 << 24).then_some(n)
    }

    fn get(&self, code: &[u8]) -> Option<usize> {
        match Codes::number(code) {
            Some(n) => self
                .dense
                .get(n)
                .filter(|&&s| s != u32::MAX)
                .map(|&s| s as usize),
            None => self.sparse.get(code).map(|&s| s as usize),
        }
    }

    fn insert(&mut self, code: &[u8], slot: usize) {
        match Codes::number(code) {
            Some(n) => {
                if self.dense.len() <= n {
                    self.dense.resize(n + 1, u32::MAX);
                }
                self.dense[n] = slot as u32;
            }
            None => {
                self.sparse.insert(code.to_vec(), slot as u32);
            }
        }
    }
}

/// What a VCD holds: its time unit, its window and every variable's bits' activity.
#[derive(Clone, Debug, Default)]
pub struct Activity {
    /// The VCD's `$timescale`, e.g. `1 ps`.
    pub timescale: String,
    /// The first time stamp, where the dump starts.
    pub start: u64,
    /// From the first time stamp to the last.
    pub duration: u64,
    /// The VCD's size in bytes.
    pub bytes: u64,
    vars: Vec<Var>,
    slots: Vec<Slot>,
}

/// Where [`Activity::saif_view`] takes its nets from and where it puts them.
#[derive(Clone, Debug)]
pub struct SaifView<'a> {
    /// The VCD scope whose subtree is written (`TOP.tb_accelerator.dut`).
    pub root: &'a str,
    /// The instance path the subtree's nets take in the SAIF, from its top instance
    /// (`tb/grip_system_i/grip_accelerator_0/inst`: `read_saif -strip_path tb` then finds them
    /// in the design).
    pub instance: &'a [&'a str],
    /// The clock net (a scalar in the VCD, `TOP.tb_accelerator.clock`): the SAIF's time is its
    /// rising edges times `period_ps`, so that toggle rates are per clock of the real design,
    /// whatever the bench's time steps.
    pub clock: &'a str,
    pub period_ps: u64,
}

/// The toggles of one class of nets under a scope: bits, and toggles over the run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ClassActivity {
    pub bits: u64,
    pub toggles: u64,
}

impl ClassActivity {
    /// Toggles per bit per clock (Vivado's toggle rate over 100).
    pub fn rate(&self, cycles: u64) -> f64 {
        self.toggles as f64 / (self.bits.max(1) as f64 * cycles.max(1) as f64)
    }
}

/// The toggle rates of a design's nets, split into the flip-flops' outputs (rust-hdl's `$q`
/// nets, the state of every `DFF`) and every other net.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct DesignActivity {
    /// Rising edges of the clock over the dump.
    pub cycles: u64,
    pub registers: ClassActivity,
    pub other: ClassActivity,
}

impl Activity {
    /// Reads a VCD held in a string.
    pub fn from_vcd(vcd: &str) -> Result<Activity, String> {
        Activity::from_reader(vcd.as_bytes())
    }

    /// Reads a VCD from `reader`, a line at a time (a detection's VCD runs to gigabytes: it is
    /// never held whole). An error names what it could not read.
    pub fn from_reader(mut reader: impl BufRead) -> Result<Activity, String> {
        let mut a = Activity {
            timescale: "1 ns".into(),
            ..Activity::default()
        };
        let mut codes = Codes::default();
        let mut line = Vec::new();
        a.header(&mut reader, &mut codes, &mut line)?;
        a.body(&mut reader, &codes, &mut line)?;
        Ok(a)
    }

    /// The declarations, up to `$enddefinitions $end`.
    fn header(
        &mut self,
        reader: &mut impl BufRead,
        codes: &mut Codes,
        line: &mut Vec<u8>,
    ) -> Result<(), String> {
        let mut tokens = Tokens {
            reader,
            line,
            pending: VecDeque::new(),
            bytes: 0,
        };
        let mut scope: Vec<String> = Vec::new();
        loop {
            let Some(tok) = tokens.next()? else {
                return Err("VCD: no $enddefinitions".into());
            };
            match tok.as_str() {
                "$timescale" => {
                    let t = tokens.until_end()?.concat();
                    let split = t.find(|c: char| !c.is_ascii_digit()).unwrap_or(t.len());
                    self.timescale = format!("{} {}", &t[..split], &t[split..]);
                }
                "$scope" => {
                    let fields = tokens.until_end()?;
                    let name = fields.get(1).ok_or("VCD: $scope without a name")?;
                    scope.push(name.clone());
                }
                "$upscope" => {
                    tokens.until_end()?;
                    scope.pop();
                }
                "$var" => {
                    let fields = tokens.until_end()?;
                    if fields.len() < 4 {
                        return Err(format!("VCD: $var {}: too few fields", fields.join(" ")));
                    }
                    let width: usize = fields[1]
                        .parse()
                        .map_err(|_| format!("VCD: $var {}: bad width", fields.join(" ")))?;
                    if fields[0] == "real" || width == 0 {
                        continue;
                    }
                    let code = fields[2].as_bytes();
                    let slot = match codes.get(code) {
                        Some(s) => s,
                        None => {
                            self.slots.push(Slot::new(width));
                            codes.insert(code, self.slots.len() - 1);
                            self.slots.len() - 1
                        }
                    };
                    if self.slots[slot].width != width {
                        return Err(format!(
                            "VCD: $var {}: code {} declared with another width",
                            fields.join(" "),
                            fields[2]
                        ));
                    }
                    let (name, range) = split_range(&fields[3..].concat());
                    let bits = match range {
                        Some((msb, lsb)) if width > 1 || msb != lsb => {
                            let step = if msb >= lsb { -1 } else { 1 };
                            (0..width as i64).map(|k| Some(msb + step * k)).collect()
                        }
                        Some((msb, _)) => vec![Some(msb)],
                        None if width > 1 => (0..width as i64).rev().map(Some).collect(),
                        None => vec![None],
                    };
                    self.vars.push(Var {
                        scope: scope.clone(),
                        name,
                        bits,
                        slot,
                    });
                }
                "$enddefinitions" => {
                    tokens.until_end()?;
                    break;
                }
                t if t.starts_with('$') => {
                    tokens.until_end()?;
                }
                t => return Err(format!("VCD: unexpected '{t}' in the header")),
            }
        }
        if !tokens.pending.is_empty() {
            return Err("VCD: value changes on the $enddefinitions line".into());
        }
        self.bytes = tokens.bytes;
        Ok(())
    }

    /// The value changes, a line at a time, without allocating per change.
    fn body(
        &mut self,
        reader: &mut impl BufRead,
        codes: &Codes,
        line: &mut Vec<u8>,
    ) -> Result<(), String> {
        let mut now: Option<u64> = None;
        // a vector's value whose code is on the next line
        let mut vector: Option<Vec<u8>> = None;
        loop {
            line.clear();
            let n = reader
                .read_until(b'\n', line)
                .map_err(|e| format!("VCD: cannot read: {e}"))?;
            if n == 0 {
                break;
            }
            self.bytes += n as u64;
            let mut toks = line
                .split(u8::is_ascii_whitespace)
                .filter(|t| !t.is_empty());
            while let Some(tok) = toks.next() {
                if let Some(v) = vector.take() {
                    let t = now.ok_or("VCD: a value before the first time stamp")?;
                    if let Some(s) = codes.get(tok) {
                        self.slots[s].change(t, &v);
                    }
                    continue;
                }
                match tok[0] {
                    b'#' => {
                        let t: u64 = std::str::from_utf8(&tok[1..])
                            .ok()
                            .and_then(|x| x.parse().ok())
                            .ok_or_else(|| {
                                format!("VCD: bad time stamp '{}'", String::from_utf8_lossy(tok))
                            })?;
                        match now {
                            Some(p) if t < p => {
                                return Err(format!("VCD: time stamp {t} after {p}"));
                            }
                            Some(_) => {}
                            // the window opens at the first time stamp
                            None => {
                                self.start = t;
                                for s in &mut self.slots {
                                    s.open(t);
                                }
                            }
                        }
                        now = Some(t);
                    }
                    // $dumpvars, $dumpon, ... and their $end: the values inside count as changes
                    b'$' => {}
                    b'0' | b'1' | b'x' | b'X' | b'z' | b'Z' => {
                        let t = now.ok_or("VCD: a value before the first time stamp")?;
                        if let Some(s) = codes.get(&tok[1..]) {
                            self.slots[s].change(t, &tok[..1]);
                        }
                    }
                    // a vector (or real) value, then its code: on the same line as simulators
                    // write it, else on the next
                    b'b' | b'B' | b'r' | b'R' => match toks.next() {
                        Some(code) => {
                            let t = now.ok_or("VCD: a value before the first time stamp")?;
                            if let (Some(s), b'b' | b'B') = (codes.get(code), tok[0]) {
                                self.slots[s].change(t, &tok[1..]);
                            }
                        }
                        None if matches!(tok[0], b'b' | b'B') => vector = Some(tok[1..].to_vec()),
                        None => vector = Some(Vec::new()),
                    },
                    _ => {
                        return Err(format!(
                            "VCD: unexpected '{}'",
                            String::from_utf8_lossy(tok)
                        ))
                    }
                }
            }
        }
        if vector.is_some() {
            return Err("VCD: a vector value without its code".into());
        }
        let end = now.unwrap_or(0);
        for s in &mut self.slots {
            s.close(self.start, end);
        }
        self.duration = end - self.start;
        Ok(())
    }
    /// The activity of `path` (scopes and name joined by `.`, e.g. `tb.dut.count`) bit `bit`
    /// (`None` for a scalar), if the VCD has it.
    pub fn toggles(&self, path: &str, bit: Option<i64>) -> Option<Toggles> {
        self.vars.iter().find_map(|v| {
            let k = v.bits.iter().position(|&b| b == bit)?;
            (full_name(v) == path).then(|| self.bit(v, k))
        })
    }

    /// The activity of `v`'s `k`-th bit, most significant first.
    fn bit(&self, v: &Var, k: usize) -> Toggles {
        let s = &self.slots[v.slot];
        s.toggles[s.width - 1 - k]
    }

    /// Rising edges of the scalar net `clock` over the dump: half its toggles (a clock starts
    /// low, rises and falls each cycle).
    pub fn clock_cycles(&self, clock: &str) -> Result<u64, String> {
        self.toggles(clock, None)
            .map(|t| t.tc / 2)
            .ok_or_else(|| format!("VCD: no scalar net {clock}"))
    }

    /// The variables under the scope `root` (a `.`-joined path), with their scope below it.
    fn under<'v>(&'v self, root: &str) -> impl Iterator<Item = (&'v Var, &'v [String])> + 'v {
        let root: Vec<String> = root.split('.').map(str::to_string).collect();
        self.vars.iter().filter_map(move |v| {
            v.scope
                .strip_prefix(root.as_slice())
                .map(|below| (v, below))
        })
    }

    /// The SAIF file: a header naming `program`, then the instances and their nets.
    pub fn saif(&self, program: &str) -> String {
        let nets = self.vars.iter().map(|v| (v, v.scope.clone()));
        saif_text(
            program,
            &self.timescale,
            self.duration,
            self.net_tree(nets, |t| t),
        )
    }

    /// The SAIF of the subtree `view.root`, its nets under `view.instance`, in picoseconds of
    /// the real clock: the duration is the clock's rising edges times its period, and every
    /// bit's T0, T1 and TX are scaled to it (TC stays as counted). An error when the root has
    /// no nets or the clock is not in the VCD.
    pub fn saif_view(&self, program: &str, view: &SaifView) -> Result<String, String> {
        let cycles = self.clock_cycles(view.clock)?;
        if cycles == 0 {
            return Err(format!("VCD: {} never rises", view.clock));
        }
        let duration = cycles * view.period_ps;
        let scale = duration as f64 / self.duration.max(1) as f64;
        let prefix: Vec<String> = view.instance.iter().map(|s| s.to_string()).collect();
        let nets: Vec<(&Var, Vec<String>)> = self
            .under(view.root)
            .map(|(v, below)| (v, [prefix.as_slice(), below].concat()))
            .collect();
        if nets.is_empty() {
            return Err(format!("VCD: no nets under {}", view.root));
        }
        let tree = self.net_tree(nets.into_iter(), |t| {
            // rounded, the three times still sum to the duration
            let t0 = ((t.t0 as f64 * scale).round() as u64).min(duration);
            let t1 = ((t.t1 as f64 * scale).round() as u64).min(duration - t0);
            Toggles {
                t0,
                t1,
                tx: duration - t0 - t1,
                tc: t.tc,
            }
        });
        Ok(saif_text(program, "1 ps", duration, tree))
    }

    /// The toggles of the nets under `root` (the clock `clock` left out), flip-flop outputs
    /// apart from the rest, over the clock's rising edges.
    pub fn design_activity(&self, root: &str, clock: &str) -> Result<DesignActivity, String> {
        let cycles = self.clock_cycles(clock)?;
        let clock_slot = self
            .vars
            .iter()
            .find(|v| full_name(v) == clock)
            .map(|v| v.slot);
        let mut d = DesignActivity {
            cycles,
            ..DesignActivity::default()
        };
        for (v, _) in self.under(root) {
            if Some(v.slot) == clock_slot {
                continue;
            }
            let class = if v.name.ends_with("$q") {
                &mut d.registers
            } else {
                &mut d.other
            };
            class.bits += v.bits.len() as u64;
            class.toggles += (0..v.bits.len()).map(|k| self.bit(v, k).tc).sum::<u64>();
        }
        if d.registers.bits + d.other.bits == 0 {
            return Err(format!("VCD: no nets under {root}"));
        }
        Ok(d)
    }

    /// Scope path -> nets (SAIF name, toggles) of `nets`, each `(variable, its scope path)`, in
    /// the VCD's order, the toggles passed through `map`.
    fn net_tree<'v, S: AsRef<[String]>>(
        &'v self,
        nets: impl Iterator<Item = (&'v Var, S)>,
        map: impl Fn(Toggles) -> Toggles,
    ) -> BTreeMap<Vec<String>, Vec<(String, Toggles)>> {
        let mut tree: BTreeMap<Vec<String>, Vec<(String, Toggles)>> = BTreeMap::new();
        for (v, path) in nets {
            let list = tree.entry(path.as_ref().to_vec()).or_default();
            for (k, bit) in v.bits.iter().enumerate() {
                let name = match bit {
                    Some(i) => format!("{}\\[{i}\\]", escape(&v.name)),
                    None => escape(&v.name),
                };
                list.push((name, map(self.bit(v, k))));
            }
        }
        tree
    }
}

/// A variable's scopes and name joined by `.`.
fn full_name(v: &Var) -> String {
    let mut s = v.scope.join(".");
    if !s.is_empty() {
        s.push('.');
    }
    s + &v.name
}

/// The SAIF text of the instance tree `tree`.
fn saif_text(
    program: &str,
    timescale: &str,
    duration: u64,
    tree: BTreeMap<Vec<String>, Vec<(String, Toggles)>>,
) -> String {
    let mut s = String::new();
    s += "(SAIFILE\n(SAIFVERSION \"2.0\")\n(DIRECTION \"backward\")\n(DESIGN )\n";
    let _ = writeln!(s, "(PROGRAM_NAME \"{program}\")\n(DIVIDER / )");
    let _ = writeln!(s, "(TIMESCALE {timescale})\n(DURATION {duration})");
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
        assert_eq!(a.bytes, COUNTER.len() as u64);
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
    fn eight_digits_pack_into_their_bit_planes() {
        for digits in [
            *b"01100101",
            *b"xxxxxxxx",
            *b"1z0x1010",
            *b"11111111",
            *b"00000000",
        ] {
            let (o, u) = pack_digits(u64::from_be_bytes(digits));
            for (i, &d) in digits.iter().rev().enumerate() {
                assert_eq!((o >> i) & 1, u64::from(d == b'1'), "{digits:?} bit {i}");
                assert_eq!(
                    (u >> i) & 1,
                    u64::from(d != b'0' && d != b'1'),
                    "{digits:?} bit {i}"
                );
            }
        }
    }

    #[test]
    fn a_view_takes_one_subtree_in_the_clocks_time() {
        let a = Activity::from_vcd(COUNTER).unwrap();
        let view = |root, clock| SaifView {
            root,
            instance: &["top", "design"],
            clock,
            period_ps: 5000,
        };
        // 8 rising edges of tb.clock: 40,000 ps; count's times scale by 40,000 / 80
        let s = a
            .saif_view("grip test", &view("tb.dut", "tb.clock"))
            .unwrap();
        assert!(s.contains("(TIMESCALE 1 ps)\n(DURATION 40000)"), "{s}");
        assert!(
            s.contains("(count\\[2\\] (T0 20000) (T1 20000) (TX 0) (TC 2) (IG 0))"),
            "{s}"
        );
        assert!(!s.contains("(clock "), "{s}");
        let top = s.find("(INSTANCE top").unwrap();
        assert!(top < s.find("(INSTANCE design").unwrap(), "{s}");
        assert!(
            !s.contains("(INSTANCE tb") && !s.contains("(INSTANCE dut"),
            "{s}"
        );
        assert!(a
            .saif_view("grip test", &view("tb.nothing", "tb.clock"))
            .unwrap_err()
            .contains("no nets under tb.nothing"));
        assert!(a
            .saif_view("grip test", &view("tb.dut", "tb.dut.sig$x"))
            .unwrap_err()
            .contains("never rises"));
        let d = a.design_activity("tb.dut", "tb.clock").unwrap();
        // count's 3 bits toggle 8 + 4 + 2 times, sig$x never; no $q net
        assert_eq!(d.cycles, 8);
        assert_eq!(
            d.other,
            ClassActivity {
                bits: 4,
                toggles: 14
            }
        );
        assert_eq!(d.registers, ClassActivity::default());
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
