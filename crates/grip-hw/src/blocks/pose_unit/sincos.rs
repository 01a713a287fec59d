//! Sine and cosine of a 16-bit binary angle, exactly `grip_model::pose::{sin_q16, cos_q16}`: the
//! first stage of the pose-to-rotation unit.
//!
//! `k = (a + 2) >> 2` (14 bits), quadrant `q = k[13:12]`, index `i = k[11:0]`. The quarter-wave
//! table T (4097 words) is read at `i` or `4096 - i`: sin reads `4096 - i` in odd quadrants, cos in
//! even ones (cos is sin a quarter turn later). Sin is negative in quadrants 2 and 3, cos in 1 and
//! 2. Both reads come from one table through the block RAM's two ports, and the table holds only
//! T[0..4096]: the one index with bit 12 set, 4096, reads T[0] = 0 and ORs in T[4096] = 2^16, so a
//! 4,096-word memory (2 RAMB36 in Yosys) serves instead of two 4,097-word copies (10 RAMB18).
//! Latency: 2 clocks (table read, sign). Outputs are Q2.16 two's complement, 18 bits.

pub mod cosim;

use crate::prim::shared_port_ram::SharedPortRam;
use grip_model::fixed::{ANGLE_BITS, TRIG_BITS};
use grip_model::pose::{sine_table, SINE_TABLE_LEN};
use rust_hdl::prelude::*;

/// Clocks from an angle to its sine and cosine (the table read, the sign).
pub const LATENCY: usize = 2;
/// An index into the quarter wave, 0..=4096 (the stored words are 0..4096).
const QUARTER_INDEX_BITS: usize = 13;
/// An address of the stored quarter wave (4,096 words).
const TABLE_ADDRESS_BITS: usize = QUARTER_INDEX_BITS - 1;
const _: () = assert!(SINE_TABLE_LEN == (1 << TABLE_ADDRESS_BITS) + 1);

#[derive(LogicBlock)]
pub struct SinCos {
    pub clock: Signal<In, Clock>,
    /// Binary angle, 65536 per turn.
    pub angle: Signal<In, Bits<ANGLE_BITS>>,
    /// sin(angle) of two clocks earlier, Q2.16.
    pub sin: Signal<Out, Bits<TRIG_BITS>>,
    /// cos(angle) of two clocks earlier, Q2.16.
    pub cos: Signal<Out, Bits<TRIG_BITS>>,
    /// T[0..4096]; port A reads for sin, port B for cos.
    rom: SharedPortRam<TRIG_BITS, TABLE_ADDRESS_BITS>,
    neg_sin: DFF<Bit>,
    neg_cos: DFF<Bit>,
    /// The read was of index 4096 (T[4096] = 2^16, not stored).
    one_sin: DFF<Bit>,
    one_cos: DFF<Bit>,
    out_sin: DFF<Bits<TRIG_BITS>>,
    out_cos: DFF<Bits<TRIG_BITS>>,
    k: Signal<Local, Bits<ANGLE_BITS>>,
    idx: Signal<Local, Bits<QUARTER_INDEX_BITS>>,
    mirrored: Signal<Local, Bits<QUARTER_INDEX_BITS>>,
    sin_index: Signal<Local, Bits<QUARTER_INDEX_BITS>>,
    cos_index: Signal<Local, Bits<QUARTER_INDEX_BITS>>,
    sin_word: Signal<Local, Bits<TRIG_BITS>>,
    cos_word: Signal<Local, Bits<TRIG_BITS>>,
    two: Constant<Bits<ANGLE_BITS>>,
    low12: Constant<Bits<QUARTER_INDEX_BITS>>,
    quarter: Constant<Bits<QUARTER_INDEX_BITS>>,
    unit: Constant<Bits<TRIG_BITS>>,
    zero: Constant<Bits<TRIG_BITS>>,
}

impl Default for SinCos {
    fn default() -> Self {
        let table: Vec<u64> = sine_table().iter().map(|&v| v as u64).collect();
        assert_eq!(table.len(), SINE_TABLE_LEN);
        // the OR of T[4096] onto T[0] is exact only because these hold
        assert_eq!((table[0], table[4096]), (0, 1 << 16));
        SinCos {
            clock: Default::default(),
            angle: Default::default(),
            sin: Default::default(),
            cos: Default::default(),
            rom: SharedPortRam::with_contents(&table[..4096]),
            neg_sin: Default::default(),
            neg_cos: Default::default(),
            one_sin: Default::default(),
            one_cos: Default::default(),
            out_sin: Default::default(),
            out_cos: Default::default(),
            k: Default::default(),
            idx: Default::default(),
            mirrored: Default::default(),
            sin_index: Default::default(),
            cos_index: Default::default(),
            sin_word: Default::default(),
            cos_word: Default::default(),
            two: Constant::new(2u64.to_bits()),
            low12: Constant::new(0xFFFu64.to_bits()),
            quarter: Constant::new(4096u64.to_bits()),
            unit: Constant::new((1u64 << 16).to_bits()),
            zero: Constant::new(0u64.to_bits()),
        }
    }
}

impl Logic for SinCos {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clock, neg_sin, neg_cos, one_sin, one_cos, out_sin, out_cos);
        self.rom.clock.next = self.clock.val();
        self.rom.write_enable_a.next = false;
        self.rom.write_data_a.next = self.zero.val();
        // the rounded 14-bit angle: bits [15:2] of a + 2 (mod 2^16)
        self.k.next = self.angle.val() + self.two.val();
        self.idx.next = self.k.val().get_bits::<QUARTER_INDEX_BITS>(2) & self.low12.val();
        self.mirrored.next = self.quarter.val() - self.idx.val();
        if self.k.val().get_bit(14) {
            self.sin_index.next = self.mirrored.val();
            self.cos_index.next = self.idx.val();
        } else {
            self.sin_index.next = self.idx.val();
            self.cos_index.next = self.mirrored.val();
        }
        self.rom.address_a.next = self.sin_index.val().get_bits::<TABLE_ADDRESS_BITS>(0);
        self.rom.address_b.next = self.cos_index.val().get_bits::<TABLE_ADDRESS_BITS>(0);
        self.one_sin.d.next = self.sin_index.val().get_bit(12);
        self.one_cos.d.next = self.cos_index.val().get_bit(12);
        self.neg_sin.d.next = self.k.val().get_bit(15);
        self.neg_cos.d.next = self.k.val().get_bit(15) ^ self.k.val().get_bit(14);
        self.sin_word.next = self.rom.read_data_a.val();
        if self.one_sin.q.val() {
            self.sin_word.next = self.rom.read_data_a.val() | self.unit.val();
        }
        self.cos_word.next = self.rom.read_data_b.val();
        if self.one_cos.q.val() {
            self.cos_word.next = self.rom.read_data_b.val() | self.unit.val();
        }
        if self.neg_sin.q.val() {
            self.out_sin.d.next = self.zero.val() - self.sin_word.val();
        } else {
            self.out_sin.d.next = self.sin_word.val();
        }
        if self.neg_cos.q.val() {
            self.out_cos.d.next = self.zero.val() - self.cos_word.val();
        } else {
            self.out_cos.d.next = self.cos_word.val();
        }
        self.sin.next = self.out_sin.q.val();
        self.cos.next = self.out_cos.q.val();
    }
}

/// The sine/cosine unit's Verilog module (a stage of the pose unit, benched on its own).
pub const MODULE: &str = "grip_sincos";

/// The sine/cosine unit's Verilog, top module [`MODULE`].
pub fn verilog() -> String {
    let mut uut = SinCos::default();
    uut.connect_all();
    crate::emit::verilog_named(&uut, MODULE)
}
