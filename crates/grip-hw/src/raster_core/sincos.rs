//! Sine and cosine of a 16-bit binary angle, exactly `grip_model::pose::{sin_q16, cos_q16}`: the
//! first stage of the pose-to-rotation unit.
//!
//! `k = (a + 2) >> 2` (14 bits), quadrant `q = k[13:12]`, index `i = k[11:0]`. The quarter-wave
//! table T (4097 words) is read at `i` or `4096 - i`: sin reads `4096 - i` in odd quadrants, cos in
//! even ones (cos is sin a quarter turn later). Sin is negative in quadrants 2 and 3, cos in 1 and
//! 2. Two table copies give both reads in one clock. Latency: 2 clocks (table read, sign).
//! Outputs are Q2.16 two's complement, 18 bits.

use crate::prim::sync_ram::SyncRam;
use grip_model::pose::{sine_table, SINE_TABLE_LEN};
use rust_hdl::prelude::*;

#[derive(LogicBlock)]
pub struct SinCos {
    pub clock: Signal<In, Clock>,
    /// Binary angle, 65536 per turn.
    pub angle: Signal<In, Bits<16>>,
    /// sin(angle) of two clocks earlier, Q2.16.
    pub sin: Signal<Out, Bits<18>>,
    /// cos(angle) of two clocks earlier, Q2.16.
    pub cos: Signal<Out, Bits<18>>,
    rom_sin: SyncRam<18, 13>,
    rom_cos: SyncRam<18, 13>,
    neg_sin: DFF<Bit>,
    neg_cos: DFF<Bit>,
    out_sin: DFF<Bits<18>>,
    out_cos: DFF<Bits<18>>,
    k: Signal<Local, Bits<16>>,
    idx: Signal<Local, Bits<13>>,
    mirrored: Signal<Local, Bits<13>>,
    two: Constant<Bits<16>>,
    low12: Constant<Bits<13>>,
    quarter: Constant<Bits<13>>,
    zero: Constant<Bits<18>>,
}

impl Default for SinCos {
    fn default() -> Self {
        let table: Vec<u64> = sine_table().iter().map(|&v| v as u64).collect();
        assert_eq!(table.len(), SINE_TABLE_LEN);
        SinCos {
            clock: Default::default(),
            angle: Default::default(),
            sin: Default::default(),
            cos: Default::default(),
            rom_sin: SyncRam::with_contents(&table),
            rom_cos: SyncRam::with_contents(&table),
            neg_sin: Default::default(),
            neg_cos: Default::default(),
            out_sin: Default::default(),
            out_cos: Default::default(),
            k: Default::default(),
            idx: Default::default(),
            mirrored: Default::default(),
            two: Constant::new(2u64.to_bits()),
            low12: Constant::new(0xFFFu64.to_bits()),
            quarter: Constant::new(4096u64.to_bits()),
            zero: Constant::new(0u64.to_bits()),
        }
    }
}

impl Logic for SinCos {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clock, neg_sin, neg_cos, out_sin, out_cos);
        self.rom_sin.clock.next = self.clock.val();
        self.rom_cos.clock.next = self.clock.val();
        self.rom_sin.write_enable.next = false;
        self.rom_cos.write_enable.next = false;
        self.rom_sin.write_address.next = self.zero.val().get_bits::<13>(0);
        self.rom_cos.write_address.next = self.zero.val().get_bits::<13>(0);
        self.rom_sin.write_data.next = self.zero.val();
        self.rom_cos.write_data.next = self.zero.val();
        // the rounded 14-bit angle: bits [15:2] of a + 2 (mod 2^16)
        self.k.next = self.angle.val() + self.two.val();
        self.idx.next = self.k.val().get_bits::<13>(2) & self.low12.val();
        self.mirrored.next = self.quarter.val() - self.idx.val();
        if self.k.val().get_bit(14) {
            self.rom_sin.read_address.next = self.mirrored.val();
            self.rom_cos.read_address.next = self.idx.val();
        } else {
            self.rom_sin.read_address.next = self.idx.val();
            self.rom_cos.read_address.next = self.mirrored.val();
        }
        self.neg_sin.d.next = self.k.val().get_bit(15);
        self.neg_cos.d.next = self.k.val().get_bit(15) ^ self.k.val().get_bit(14);
        if self.neg_sin.q.val() {
            self.out_sin.d.next = self.zero.val() - self.rom_sin.read_data.val();
        } else {
            self.out_sin.d.next = self.rom_sin.read_data.val();
        }
        if self.neg_cos.q.val() {
            self.out_cos.d.next = self.zero.val() - self.rom_cos.read_data.val();
        } else {
            self.out_cos.d.next = self.rom_cos.read_data.val();
        }
        self.sin.next = self.out_sin.q.val();
        self.cos.next = self.out_cos.q.val();
    }
}
