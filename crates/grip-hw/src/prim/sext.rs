//! Sign extension of an `A`-bit two's-complement word to `B` bits (`A < B <= 64`), a
//! combinational leaf: rust-hdl kernels have no replication operator, and a hand-written
//! `{{(B-A){a[A-1]}}, a}` is what synthesis expects.

use super::dsp_mul::{sext, wrap};
use rust_hdl::prelude::*;

#[derive(LogicBlock)]
pub struct Sext<const A: usize, const B: usize> {
    pub a: Signal<In, Bits<A>>,
    pub y: Signal<Out, Bits<B>>,
}

impl<const A: usize, const B: usize> Default for Sext<A, B> {
    fn default() -> Self {
        assert!(A >= 1 && A < B && B <= 64, "Sext<{A}, {B}>");
        Sext {
            a: Default::default(),
            y: Default::default(),
        }
    }
}

impl<const A: usize, const B: usize> Logic for Sext<A, B> {
    fn update(&mut self) {
        self.y.next = wrap(sext(self.a.val().to_u64(), A), B).to_bits();
    }

    fn connect(&mut self) {
        self.y.connect();
    }

    fn hdl(&self) -> Verilog {
        Verilog::Custom(format!(
            "always @(*) y = {{{{{pad}{{a[{top}]}}}}, a}};\n",
            pad = B - A,
            top = A - 1
        ))
    }
}
