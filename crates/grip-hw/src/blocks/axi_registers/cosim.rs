//! The AXI registers against a model of the slave built from the register table
//! ([`grip_host::regmap::REGISTERS`]) and the protocol its module documents: per clock every
//! input in (the AXI4-Lite channels, both resets, STATUS's bits, the read-only registers'
//! values) and every output compared (the channels' handshakes and responses, the CONTROL
//! pulses, every read-write register). The cases run one after the other on one circuit, the
//! model over them in one pass from power-up.

use super::{verilog, HostRegisters, MODULE};
use crate::axi::AXIL_DATA_BITS;
use crate::verify::bench::{hex_slots, Bench, Probe};
use crate::verify::stream::run_clocked;
use crate::verify::Outcome;
use grip_host::regmap::{self, Access, Register, ADDR_BITS, REGISTERS};
use grip_model::stimulus::SplitMix64;
use rust_hdl::prelude::*;

/// The read-write registers, and the read-only ones but STATUS, in the table's order.
fn read_write() -> impl Iterator<Item = &'static Register> {
    REGISTERS.iter().filter(|r| r.access == Access::ReadWrite)
}
fn read_only() -> impl Iterator<Item = &'static Register> {
    REGISTERS
        .iter()
        .filter(|r| r.access == Access::ReadOnly && r.offset != regmap::STATUS)
}

fn mask(bits: u32) -> u64 {
    (1u64 << bits) - 1
}

/// One clock's inputs.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Input {
    /// `reset` (active high) and `aresetn` (active low).
    pub reset: bool,
    pub aresetn: bool,
    pub awaddr: u32,
    pub awvalid: bool,
    pub wdata: u32,
    pub wstrb: u32,
    pub wvalid: bool,
    pub bready: bool,
    pub araddr: u32,
    pub arvalid: bool,
    pub rready: bool,
    /// STATUS: busy, done, converged, stalled.
    pub status: [bool; 4],
    /// The read-only registers' values, in the table's order.
    pub read_only: Vec<u64>,
}

/// One clock's outputs.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Output {
    pub awready: bool,
    pub wready: bool,
    pub bvalid: bool,
    pub arready: bool,
    pub rvalid: bool,
    pub rdata: u32,
    /// Both responses are OKAY (0) always; compared too.
    pub bresp: u32,
    pub rresp: u32,
    pub start: bool,
    pub trace: bool,
    pub abort: bool,
    /// The read-write registers, in the table's order.
    pub read_write: Vec<u64>,
}

/// One case: a stretch of clocks.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Case {
    pub clocks: Vec<Input>,
}

/// The slave's state as its module documents it.
#[derive(Clone, Debug)]
struct Slave {
    rw: Vec<u64>,
    bvalid: bool,
    rvalid: bool,
    rdata: u32,
    start: bool,
    trace: bool,
    abort: bool,
}

impl Slave {
    fn new() -> Slave {
        Slave {
            rw: vec![0; read_write().count()],
            bvalid: false,
            rvalid: false,
            rdata: 0,
            start: false,
            trace: false,
            abort: false,
        }
    }

    /// What a read of `addr` returns with inputs `i`: the register at exactly that offset
    /// (all 8 address bits compared), read-only ones from the inputs, narrower ones
    /// zero-extended; STATUS from its four bits; anything else 0.
    fn read(&self, addr: u32, i: &Input) -> u32 {
        if addr == regmap::STATUS {
            return i
                .status
                .iter()
                .enumerate()
                .map(|(b, &s)| u32::from(s) << b)
                .sum();
        }
        if let Some(k) = read_write().position(|r| r.offset == addr) {
            return self.rw[k] as u32;
        }
        if let Some((k, r)) = read_only().enumerate().find(|(_, r)| r.offset == addr) {
            return (i.read_only[k] & mask(r.bits)) as u32;
        }
        0
    }

    /// The clock's outputs, then its edge.
    fn step(&mut self, i: &Input) -> Output {
        let live = i.aresetn && !i.reset;
        let take_write = i.awvalid && i.wvalid && !self.bvalid && live;
        let take_read = i.arvalid && !self.rvalid && live;
        let out = Output {
            awready: take_write,
            wready: take_write,
            bvalid: self.bvalid && live,
            arready: !self.rvalid && live,
            rvalid: self.rvalid && live,
            rdata: self.rdata,
            bresp: 0,
            rresp: 0,
            start: self.start,
            trace: self.trace,
            abort: self.abort,
            read_write: self.rw.clone(),
        };
        // the edge
        let word = self.read(i.araddr, i);
        self.start = false;
        self.abort = false;
        if take_write {
            if i.awaddr == regmap::CONTROL {
                self.start = i.wdata & 1 != 0;
                self.trace = i.wdata & 2 != 0;
                self.abort = i.wdata & 4 != 0;
            }
            if let Some((k, r)) = read_write().enumerate().find(|(_, r)| r.offset == i.awaddr) {
                self.rw[k] = u64::from(i.wdata) & mask(r.bits);
            }
        }
        if take_write {
            self.bvalid = true;
        } else if i.bready {
            self.bvalid = false;
        }
        if take_read {
            self.rvalid = true;
            self.rdata = word;
        } else if i.rready {
            self.rvalid = false;
        }
        if i.reset {
            self.bvalid = false;
            self.rvalid = false;
            self.start = false;
            self.abort = false;
        }
        out
    }
}

/// The model's outputs at every clock of `cases`, run one after the other.
pub fn expected(cases: &[Case]) -> Vec<Vec<Output>> {
    let mut slave = Slave::new();
    cases
        .iter()
        .map(|c| c.clocks.iter().map(|i| slave.step(i)).collect())
        .collect()
}

/// An address: a register's offset (most of the time), an unaligned neighbour or anything.
fn address(rng: &mut SplitMix64) -> u32 {
    let r = &REGISTERS[(rng.next_u64() % REGISTERS.len() as u64) as usize];
    match rng.next_u64() % 8 {
        0 => (rng.next_u64() % (1 << ADDR_BITS)) as u32,
        1 => r.offset | (1 + (rng.next_u64() % 3) as u32),
        _ => r.offset,
    }
}

/// `n` cases from `seed`: each begins with a clock of reset (so that it starts idle whatever the
/// case before left in flight). Then: every register written once and read back, with the
/// ready signals high (case 0); CONTROL's three bits one after the other (case 1); a write and a
/// read waiting on their responses while new ones are offered (case 2); then random stretches
/// of 30-150 clocks: valids and readies at random, addresses mostly mapped (some unaligned,
/// some unmapped), random data and strobes, the read-only values changing now and then, resets
/// and `aresetn` low at random.
pub fn cases(n: usize, seed: u64) -> Vec<Case> {
    let mut rng = SplitMix64::new(seed);
    let ro = read_only().count();
    let idle = |rng: &mut SplitMix64| Input {
        reset: false,
        aresetn: true,
        awaddr: 0,
        awvalid: false,
        wdata: 0,
        wstrb: 0xF,
        wvalid: false,
        bready: true,
        araddr: 0,
        arvalid: false,
        rready: true,
        status: [false; 4],
        read_only: (0..ro).map(|_| rng.next_u64()).collect(),
    };
    let write = |rng: &mut SplitMix64, addr: u32, data: u32| Input {
        awaddr: addr,
        awvalid: true,
        wdata: data,
        wvalid: true,
        ..idle(rng)
    };
    let read = |rng: &mut SplitMix64, addr: u32| Input {
        araddr: addr,
        arvalid: true,
        ..idle(rng)
    };
    let mut v = Vec::with_capacity(n);
    for c in 0..n {
        let mut clocks = vec![Input {
            reset: true,
            ..idle(&mut rng)
        }];
        match c {
            0 => {
                for r in REGISTERS {
                    let data = rng.next_u64() as u32;
                    clocks.push(write(&mut rng, r.offset, data));
                    clocks.push(idle(&mut rng));
                    clocks.push(read(&mut rng, r.offset));
                    clocks.push(idle(&mut rng));
                }
            }
            1 => {
                for data in [1, 2, 3, 4, 7, 0] {
                    clocks.push(write(&mut rng, regmap::CONTROL, data));
                    clocks.push(idle(&mut rng));
                }
            }
            2 => {
                // responses held: bready and rready low while the next ones are offered
                let addr = read_write().next().expect("a read-write register").offset;
                let mut w = write(&mut rng, addr, 5);
                w.araddr = addr;
                w.arvalid = true;
                clocks.push(w);
                for k in 0..4 {
                    let mut held = write(&mut rng, addr, 6 + k);
                    held.araddr = addr;
                    held.arvalid = true;
                    held.bready = false;
                    held.rready = false;
                    clocks.push(held);
                }
                clocks.push(idle(&mut rng));
                clocks.push(read(&mut rng, addr));
                clocks.push(idle(&mut rng));
            }
            _ => {
                let len = 30 + (rng.next_u64() % 121) as usize;
                let mut ro_values: Vec<u64> = (0..ro).map(|_| rng.next_u64()).collect();
                for _ in 0..len {
                    if rng.next_u64().is_multiple_of(10) {
                        ro_values = (0..ro).map(|_| rng.next_u64()).collect();
                    }
                    let bits = rng.next_u64();
                    clocks.push(Input {
                        reset: bits.is_multiple_of(40),
                        aresetn: !(bits >> 8).is_multiple_of(50),
                        awaddr: address(&mut rng),
                        awvalid: (bits >> 16) & 1 == 1,
                        wdata: rng.next_u64() as u32,
                        wstrb: ((bits >> 20) & 0xF) as u32,
                        wvalid: (bits >> 17) & 3 != 0,
                        bready: (bits >> 24) & 3 != 0,
                        araddr: address(&mut rng),
                        arvalid: (bits >> 26) & 1 == 1,
                        rready: (bits >> 27) & 3 != 0,
                        status: [29, 30, 31, 32].map(|b| (bits >> b) & 1 == 1),
                        read_only: ro_values.clone(),
                    });
                }
            }
        }
        v.push(Case { clocks });
    }
    v
}

/// The bench's input bus, least significant first: (port, width). The generated wrapper
/// connects each to the block's port of that name, so the vectors and the wrapper share this
/// one layout.
pub fn input_layout() -> Vec<(String, u32)> {
    let mut v: Vec<(String, u32)> = [
        ("reset", 1),
        ("aresetn", 1),
        ("axil$awaddr", ADDR_BITS as u32),
        ("axil$awvalid", 1),
        ("axil$wdata", AXIL_DATA_BITS as u32),
        ("axil$wstrb", (AXIL_DATA_BITS / 8) as u32),
        ("axil$wvalid", 1),
        ("axil$bready", 1),
        ("axil$araddr", ADDR_BITS as u32),
        ("axil$arvalid", 1),
        ("axil$rready", 1),
        ("busy", 1),
        ("done", 1),
        ("converged", 1),
        ("stalled", 1),
    ]
    .into_iter()
    .map(|(n, b)| (n.to_string(), b))
    .collect();
    v.extend(read_only().map(|r| (r.name.to_lowercase(), r.bits)));
    v
}

/// The bench's output bus, least significant first.
pub fn output_layout() -> Vec<(String, u32)> {
    let mut v: Vec<(String, u32)> = [
        ("axil$awready", 1),
        ("axil$wready", 1),
        ("axil$bresp", 2),
        ("axil$bvalid", 1),
        ("axil$arready", 1),
        ("axil$rdata", AXIL_DATA_BITS as u32),
        ("axil$rresp", 2),
        ("axil$rvalid", 1),
        ("start", 1),
        ("trace", 1),
        ("abort", 1),
    ]
    .into_iter()
    .map(|(n, b)| (n.to_string(), b))
    .collect();
    v.extend(read_write().map(|r| (r.name.to_lowercase(), r.bits)));
    v
}

/// Packs `fields` (values in a layout's order) into 32-bit words, least significant first.
fn pack(layout: &[(String, u32)], fields: &[u64]) -> Vec<u32> {
    let total: u32 = layout.iter().map(|f| f.1).sum();
    let mut words = vec![0u32; total.div_ceil(32) as usize];
    let mut at = 0u32;
    for ((_, bits), &value) in layout.iter().zip(fields) {
        for b in 0..*bits {
            if (value >> b) & 1 == 1 {
                let k = at + b;
                words[(k / 32) as usize] |= 1 << (k % 32);
            }
        }
        at += bits;
    }
    words
}

fn input_fields(i: &Input) -> Vec<u64> {
    let mut v = vec![
        u64::from(i.reset),
        u64::from(i.aresetn),
        u64::from(i.awaddr),
        u64::from(i.awvalid),
        u64::from(i.wdata),
        u64::from(i.wstrb),
        u64::from(i.wvalid),
        u64::from(i.bready),
        u64::from(i.araddr),
        u64::from(i.arvalid),
        u64::from(i.rready),
    ];
    v.extend(i.status.iter().map(|&s| u64::from(s)));
    let ro: Vec<u32> = read_only().map(|r| r.bits).collect();
    v.extend(i.read_only.iter().zip(ro).map(|(&x, bits)| x & mask(bits)));
    v
}

fn output_fields(o: &Output) -> Vec<u64> {
    let mut v = vec![
        u64::from(o.awready),
        u64::from(o.wready),
        u64::from(o.bresp),
        u64::from(o.bvalid),
        u64::from(o.arready),
        u64::from(o.rdata),
        u64::from(o.rresp),
        u64::from(o.rvalid),
        u64::from(o.start),
        u64::from(o.trace),
        u64::from(o.abort),
    ];
    v.extend(&o.read_write);
    v
}

/// The wrapper the bench drives: the block's ports on one input and one output bus.
pub fn flat_wrapper() -> String {
    let (ins, outs) = (input_layout(), output_layout());
    let width = |l: &[(String, u32)]| l.iter().map(|f| f.1).sum::<u32>();
    let mut v = format!(
        "// generated by grip-hw (blocks/axi_registers/cosim.rs): {MODULE}'s ports on two buses\n\
         module {MODULE}_flat (\n    input wire clock,\n    input wire [{}:0] in_bus,\n    \
         output wire [{}:0] out_bus\n);\n    {MODULE} dut (\n        .clock(clock)",
        width(&ins) - 1,
        width(&outs) - 1
    );
    for (layout, bus) in [(&ins, "in_bus"), (&outs, "out_bus")] {
        let mut at = 0;
        for (name, bits) in layout.iter() {
            v += &format!(",\n        .{name}({bus}[{}:{at}])", at + bits - 1);
            at += bits;
        }
    }
    v + "\n    );\nendmodule\n"
}

/// The AXI registers with their ports connected.
pub fn circuit() -> HostRegisters {
    let mut uut = HostRegisters::default();
    uut.connect_all();
    uut
}

fn apply(uut: &mut HostRegisters, i: &Input) {
    uut.reset.next = i.reset;
    uut.aresetn.next = i.aresetn;
    uut.axil.awaddr.next = u64::from(i.awaddr).to_bits();
    uut.axil.awvalid.next = i.awvalid;
    uut.axil.wdata.next = u64::from(i.wdata).to_bits();
    uut.axil.wstrb.next = u64::from(i.wstrb).to_bits();
    uut.axil.wvalid.next = i.wvalid;
    uut.axil.bready.next = i.bready;
    uut.axil.araddr.next = u64::from(i.araddr).to_bits();
    uut.axil.arvalid.next = i.arvalid;
    uut.axil.rready.next = i.rready;
    uut.busy.next = i.status[0];
    uut.done.next = i.status[1];
    uut.converged.next = i.status[2];
    uut.stalled.next = i.status[3];
    let widths = read_only().map(|r| r.bits);
    let values: Vec<u64> = i
        .read_only
        .iter()
        .zip(widths)
        .map(|(&v, b)| v & mask(b))
        .collect();
    uut.set_read_only(&values);
}

fn outputs(uut: &HostRegisters) -> Output {
    Output {
        awready: uut.axil.awready.val(),
        wready: uut.axil.wready.val(),
        bvalid: uut.axil.bvalid.val(),
        arready: uut.axil.arready.val(),
        rvalid: uut.axil.rvalid.val(),
        rdata: uut.axil.rdata.val().to_u64() as u32,
        bresp: uut.axil.bresp.val().to_u64() as u32,
        rresp: uut.axil.rresp.val().to_u64() as u32,
        start: uut.start.val(),
        trace: uut.trace.val(),
        abort: uut.abort.val(),
        read_write: uut.read_write(),
    }
}

/// The cases stepped through the rust-hdl circuit.
pub fn run_rust_hdl(cases: &[Case]) -> Outcome {
    let inputs: Vec<&[Input]> = cases.iter().map(|c| c.clocks.as_slice()).collect();
    let mut uut = circuit();
    run_clocked(
        &mut uut,
        |u| &mut u.clock,
        &inputs,
        &expected(cases),
        apply,
        outputs,
    )
}

/// The test bench run: 32-bit words, per case its clock count, then per clock the input bus
/// and the expected output bus ([`input_layout`], [`output_layout`]), least significant word
/// first.
pub fn bench(cases: &[Case]) -> Bench {
    let (ins, outs) = (input_layout(), output_layout());
    let in_words = ins.iter().map(|f| f.1).sum::<u32>().div_ceil(32) as usize;
    let want = expected(cases);
    let mut vectors = String::new();
    let mut words = 0;
    let mut probe = None;
    for (c, (case, want)) in cases.iter().zip(&want).enumerate() {
        vectors += &hex_slots(&[case.clocks.len() as u64]);
        words += 1;
        for (input, out) in case.clocks.iter().zip(want) {
            if probe.is_none() && c >= cases.len() / 2 {
                // the middle case's first `arready`
                probe = Some(Probe {
                    entry: words + in_words,
                    bit: 5,
                    case: c,
                });
            }
            let packed = [
                pack(&ins, &input_fields(input)),
                pack(&outs, &output_fields(out)),
            ];
            for w in packed.iter().flatten() {
                vectors += &hex_slots(&[u64::from(*w)]);
                words += 1;
            }
        }
    }
    let width = |l: &[(String, u32)]| l.iter().map(|f| f.1).sum::<u32>().to_string();
    Bench {
        top: MODULE,
        rtl: verilog() + &flat_wrapper(),
        tb_name: "tb_axi_registers",
        tb_text: include_str!("tb_axi_registers.v"),
        vectors,
        params: vec![("IN_BITS", width(&ins)), ("OUT_BITS", width(&outs))],
        args: Vec::new(),
        defines: Vec::new(),
        cases: cases.len(),
        probe,
    }
}

crate::cosim_contract!(
    HostRegisters,
    "axi_registers",
    aliases: [],
    clocks: |cases| cases.iter().map(|c| c.clocks.len() as u64).sum(),
);
