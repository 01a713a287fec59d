//! A signed `A x B` multiplier returning the low `P` bits of the product (`A + B <= 127`,
//! `P <= 64`), latency 2 clocks. A leaf with hand-written Verilog, since rust-hdl multiplies only
//! 16 x 16 bits; the simulation model uses i128. Operands are two's complement; pass an unsigned
//! value with one extra (zero) top bit.
//!
//! A product that fits one DSP48E2 (27 x 18 signed) registers its operands, then the product.
//! A wider one (`B <= 27`, `A` above 18) is split in partial products of `A`'s 17-bit chunks
//! ([`CHUNK`]) by `B`, one DSP48E2 each, taken straight from the operands and registered in the
//! first clock; the second clock sums them in the fabric and registers the low `P` bits. Drive
//! such an operand from a register: no path then holds a DSP and the fabric sum in series
//! (`docs/timing.md`).

use super::dsp_mul::sext;
use rust_hdl::prelude::*;

/// Bits of `A` per partial product of a split multiplier: unsigned, so 18 bits signed.
pub const CHUNK: usize = 17;

/// An `A x B` signed product fits one DSP48E2 (27 x 18).
pub const fn fits_one_dsp(a: usize, b: usize) -> bool {
    (a <= 27 && b <= 18) || (a <= 18 && b <= 27)
}

#[derive(LogicBlock)]
pub struct MulWide<const A: usize, const B: usize, const P: usize> {
    pub clock: Signal<In, Clock>,
    pub a: Signal<In, Bits<A>>,
    pub b: Signal<In, Bits<B>>,
    /// Low `P` bits of the product of the operands of two clocks earlier.
    pub p: Signal<Out, Bits<P>>,
    _a_reg: i64,
    _b_reg: i64,
}

impl<const A: usize, const B: usize, const P: usize> Default for MulWide<A, B, P> {
    fn default() -> Self {
        assert!(
            A <= 64 && B <= 64 && P <= 64 && A + B <= 127,
            "MulWide<{A}, {B}, {P}>"
        );
        MulWide {
            clock: Default::default(),
            a: Default::default(),
            b: Default::default(),
            p: Default::default(),
            _a_reg: 0,
            _b_reg: 0,
        }
    }
}

impl<const A: usize, const B: usize, const P: usize> Logic for MulWide<A, B, P> {
    fn update(&mut self) {
        if self.clock.pos_edge() {
            let prod = i128::from(self._a_reg) * i128::from(self._b_reg);
            let mask = if P == 64 { u64::MAX } else { (1u64 << P) - 1 };
            self.p.next = ((prod as u64) & mask).to_bits();
            self._a_reg = sext(self.a.val().to_u64(), A);
            self._b_reg = sext(self.b.val().to_u64(), B);
        }
    }

    fn connect(&mut self) {
        self.p.connect();
    }

    fn hdl(&self) -> Verilog {
        if fits_one_dsp(A, B) {
            return Verilog::Custom(format!(
                "\
reg signed [{a1}:0] a_reg;
reg signed [{b1}:0] b_reg;
// the full product first: a narrower expression context would lose its high bits
wire signed [{ab1}:0] product = a_reg * b_reg;

initial begin
   a_reg = {A}'sd0;
   b_reg = {B}'sd0;
   p = {P}'d0;
end

always @(posedge clock) begin
   a_reg <= a;
   b_reg <= b;
   p <= product[{p1}:0];
end
",
                a1 = A - 1,
                b1 = B - 1,
                ab1 = A + B - 1,
                p1 = P - 1
            ));
        }
        assert!(B <= 27, "MulWide<{A}, {B}, {P}>: split only A");
        Verilog::Custom(split_verilog(A, B, P))
    }

    fn timing(&self) -> Vec<TimingInfo> {
        vec![TimingInfo {
            name: "mul_wide".into(),
            clock: "clock".into(),
            inputs: vec!["a".into(), "b".into()],
            outputs: vec!["p".into()],
        }]
    }
}

/// The Verilog of a split multiplier: `A`'s chunks of [`CHUNK`] bits (the top one signed, the
/// others unsigned) times `b`, registered, then the low `p` bits of their sum.
fn split_verilog(a: usize, b: usize, p: usize) -> String {
    let chunks = a.div_ceil(CHUNK);
    let mut decl = format!("wire signed [{}:0] b_s = b;\n", b - 1);
    let (mut init, mut regs, mut terms) = (String::new(), String::new(), Vec::new());
    for k in 0..chunks {
        let lo = k * CHUNK;
        let hi = (lo + CHUNK).min(a) - 1;
        // a low chunk gets a zero sign bit, the top chunk keeps a's sign
        let (cw, chunk) = if k + 1 == chunks {
            (hi - lo + 1, format!("a[{hi}:{lo}]"))
        } else {
            (CHUNK + 1, format!("{{1'b0, a[{hi}:{lo}]}}"))
        };
        let pw = cw + b;
        decl += &format!(
            "wire signed [{c1}:0] a_{k} = {chunk};\nreg signed [{p1}:0] pp_{k};\n",
            c1 = cw - 1,
            p1 = pw - 1
        );
        init += &format!("   pp_{k} = {pw}'sd0;\n");
        regs += &format!("   pp_{k} <= a_{k} * b_s;\n");
        // the term at the product's full width: pp_k sign-extended, then shifted
        let ext = a + b - lo - pw;
        let body = if ext > 0 {
            format!("{{{{{ext}{{pp_{k}[{s}]}}}}, pp_{k}}}", s = pw - 1)
        } else {
            format!("pp_{k}")
        };
        terms.push(if lo > 0 {
            format!("{{{body}, {lo}'d0}}")
        } else {
            body
        });
    }
    format!(
        "\
// a = sum of a_k 2^({CHUNK} k): one DSP48E2 per partial product a_k b, registered
{decl}// the sum of the shifted partial products at the product's full width
wire [{ab1}:0] product = {sum};

initial begin
{init}   p = {p}'d0;
end

always @(posedge clock) begin
{regs}   p <= product[{p1}:0];
end
",
        ab1 = a + b - 1,
        p1 = p - 1,
        sum = terms.join(" + ")
    )
}
