//! A simple dual-port RAM of exact depth (not rounded up to a power of two) with one clock:
//! a synchronous read port and a write port. rust-hdl's `RAM` is always 2^N deep and reads X in
//! Verilog before it is written; this leaf starts all-zero in both simulators and in the FPGA.
//!
//! Semantics (both simulations and the Verilog): on each rising edge `read_data` takes the word at
//! `read_address` as it was before the edge (a write to the same address in the same cycle is
//! not forwarded), then the write, if enabled, happens. Addresses at or beyond `depth` read 0 and
//! ignore writes. A RAM whose writes are in range by construction ([`SyncRam::in_range_writes`])
//! leaves the write's guard out of its Verilog, so the write enable reaches the block RAMs
//! without an address compare.

use rust_hdl::prelude::*;

/// `words` as `D`-bit memory contents (each must fit).
pub(crate) fn contents<const D: usize>(words: &[u64]) -> Vec<Bits<D>> {
    words
        .iter()
        .map(|&w| {
            assert!(D >= 64 || w >> D == 0, "word {w:#x} does not fit {D} bits");
            w.to_bits()
        })
        .collect()
}

/// The `initial` block's memory words: every word at 0, then the given contents.
///
/// A memory with contents (a ROM) assigns each of its words once. A memory that starts all-zero
/// fills itself with a loop that only simulators run: synthesis (`SYNTHESIS`, which Yosys
/// defines) leaves it out, because the FPGA's block and LUT RAM are configured all-zero anyway,
/// and Yosys's PROC pass treats each word of the loop as a separate assignment, at a cost that
/// grows faster than the square of the depth (about 20 minutes for the 40,000-word z-buffer).
pub(crate) fn verilog_init<const D: usize>(mem: &[Bits<D>], read_ports: &[&str]) -> String {
    let ports: String = read_ports
        .iter()
        .map(|p| format!("   {p} = {D}'d0;\n"))
        .collect();
    if mem.iter().any(|w| w.any()) {
        let words: String = mem
            .iter()
            .enumerate()
            .map(|(k, w)| format!("   mem[{k}] = {D}'h{:x};\n", w.to_u64()))
            .collect();
        format!("initial begin\n{words}{ports}end\n")
    } else {
        format!(
            "`ifndef SYNTHESIS\ninteger i;\n`endif\n\ninitial begin\n`ifndef SYNTHESIS\n   for (i = 0; \
             i < {}; i = i + 1) mem[i] = {D}'d0;\n`endif\n{ports}end\n",
            mem.len()
        )
    }
}

#[derive(LogicBlock, Default)]
pub struct SyncRam<const D: usize, const N: usize> {
    pub clock: Signal<In, Clock>,
    /// Read address (N bits).
    pub read_address: Signal<In, Bits<N>>,
    /// The addressed word, one clock after the address.
    pub read_data: Signal<Out, Bits<D>>,
    /// Write port.
    pub write_address: Signal<In, Bits<N>>,
    pub write_data: Signal<In, Bits<D>>,
    pub write_enable: Signal<In, Bit>,
    /// Contents in simulation (underscored: the derive skips it).
    _mem: Vec<Bits<D>>,
    /// Ask synthesis for LUT RAM (`ram_style = "distributed"`) instead of block RAM.
    _distributed: bool,
    /// Every write's address is below the depth: no guard on the write port.
    _in_range_writes: bool,
}

impl<const D: usize, const N: usize> SyncRam<D, N> {
    /// A RAM of `depth` words (at most 2^N), all zero.
    pub fn new(depth: usize) -> Self {
        assert!(
            depth >= 1 && (N >= usize::BITS as usize || depth <= 1usize << N),
            "depth {depth} does not fit {N} address bits"
        );
        SyncRam {
            _mem: vec![Bits::<D>::default(); depth],
            ..Default::default()
        }
    }

    /// The same RAM in LUTs (`ram_style = "distributed"`): for small memories, where a block
    /// RAM would hold a few hundred words of its thousands.
    pub fn distributed(depth: usize) -> Self {
        SyncRam {
            _distributed: true,
            ..Self::new(depth)
        }
    }

    /// A RAM whose user never writes at or beyond `depth` (a simulation that does panics), so
    /// its Verilog needs no address compare on the write enable.
    pub fn in_range_writes(depth: usize) -> Self {
        SyncRam {
            _in_range_writes: true,
            ..Self::new(depth)
        }
    }

    /// A RAM (or, with `write_enable` tied low, a ROM) holding `words` at start.
    pub fn with_contents(words: &[u64]) -> Self {
        let mut ram = Self::new(words.len());
        ram._mem = contents(words);
        ram
    }

    pub fn depth(&self) -> usize {
        self._mem.len()
    }
}

impl<const D: usize, const N: usize> Logic for SyncRam<D, N> {
    fn update(&mut self) {
        if self.clock.pos_edge() {
            let r = self.read_address.val().index();
            self.read_data.next = self._mem.get(r).copied().unwrap_or_default();
            let w = self.write_address.val().index();
            if self.write_enable.val() && w < self._mem.len() {
                self._mem[w] = self.write_data.val();
            }
            assert!(
                !(self._in_range_writes && self.write_enable.val() && w >= self._mem.len()),
                "a write at {w}, beyond the {} words of an in-range RAM",
                self._mem.len()
            );
        }
    }

    fn connect(&mut self) {
        self.read_data.connect();
    }

    fn hdl(&self) -> Verilog {
        let depth = self._mem.len();
        // the range guard is needed only when the depth leaves addresses unused
        let full = N < usize::BITS as usize && depth == 1usize << N;
        let (rd, we) = if full {
            ("mem[read_address]".to_string(), "write_enable".to_string())
        } else {
            (
                format!("(read_address < {N}'d{depth}) ? mem[read_address] : {D}'d0"),
                if self._in_range_writes {
                    "write_enable".to_string()
                } else {
                    format!("write_enable && (write_address < {N}'d{depth})")
                },
            )
        };
        let style = if self._distributed {
            "(* ram_style = \"distributed\" *) "
        } else {
            ""
        };
        Verilog::Custom(format!(
            "\
{style}reg [{dm1}:0] mem [0:{last}];

{init}
always @(posedge clock) begin
   read_data <= {rd};
   if ({we}) begin
      mem[write_address] <= write_data;
   end
end
",
            dm1 = D - 1,
            last = depth - 1,
            init = verilog_init(&self._mem, &["read_data"]),
        ))
    }

    fn timing(&self) -> Vec<TimingInfo> {
        vec![TimingInfo {
            name: "sync_ram".into(),
            clock: "clock".into(),
            inputs: vec![
                "read_address".into(),
                "write_address".into(),
                "write_data".into(),
                "write_enable".into(),
            ],
            outputs: vec!["read_data".into()],
        }]
    }
}
