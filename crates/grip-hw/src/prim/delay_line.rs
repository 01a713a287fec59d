//! A fixed delay of `L` clocks for a `W`-bit word (`W <= 64`, `L >= 1`): what a pipeline carries
//! beside a long arithmetic unit. A leaf because rust-hdl would emit one module per register
//! stage and simulate wide words bit by bit; synthesis maps the shift register to SRL LUTs.

use rust_hdl::prelude::*;
use std::collections::VecDeque;

#[derive(LogicBlock)]
pub struct DelayLine<const W: usize, const L: usize> {
    pub clock: Signal<In, Clock>,
    pub d: Signal<In, Bits<W>>,
    /// `d` of `L` clocks earlier (0 for the first `L` clocks).
    pub q: Signal<Out, Bits<W>>,
    /// The `L - 1` stages before the output register.
    _stages: VecDeque<u64>,
}

impl<const W: usize, const L: usize> Default for DelayLine<W, L> {
    fn default() -> Self {
        assert!((1..=64).contains(&W) && L >= 1, "DelayLine<{W}, {L}>");
        DelayLine {
            clock: Default::default(),
            d: Default::default(),
            q: Default::default(),
            _stages: std::iter::repeat_n(0, L - 1).collect(),
        }
    }
}

impl<const W: usize, const L: usize> Logic for DelayLine<W, L> {
    fn update(&mut self) {
        if self.clock.pos_edge() {
            self._stages.push_back(self.d.val().to_u64());
            let out = self._stages.pop_front().unwrap_or(0);
            self.q.next = out.to_bits();
        }
    }

    fn connect(&mut self) {
        self.q.connect();
    }

    fn hdl(&self) -> Verilog {
        let body = if L == 1 {
            format!(
                "\
initial q = {W}'d0;

always @(posedge clock) q <= d;
"
            )
        } else {
            format!(
                "\
reg [{w1}:0] stage [0:{l2}];
integer i;

initial begin
   for (i = 0; i <= {l2}; i = i + 1) stage[i] = {W}'d0;
   q = {W}'d0;
end

always @(posedge clock) begin
   stage[0] <= d;
   for (i = 1; i <= {l2}; i = i + 1) stage[i] <= stage[i - 1];
   q <= stage[{l2}];
end
",
                w1 = W - 1,
                l2 = L - 2
            )
        };
        Verilog::Custom(body)
    }

    fn timing(&self) -> Vec<TimingInfo> {
        vec![TimingInfo {
            name: "delay_line".into(),
            clock: "clock".into(),
            inputs: vec!["d".into()],
            outputs: vec!["q".into()],
        }]
    }
}

/// [`DelayLine`] for one `Bit` (a valid flag or a test result).
#[derive(LogicBlock)]
pub struct DelayBit<const L: usize> {
    pub clock: Signal<In, Clock>,
    pub d: Signal<In, Bit>,
    /// `d` of `L` clocks earlier (false for the first `L` clocks).
    pub q: Signal<Out, Bit>,
    _stages: VecDeque<bool>,
}

impl<const L: usize> Default for DelayBit<L> {
    fn default() -> Self {
        assert!(L >= 1, "DelayBit<{L}>");
        DelayBit {
            clock: Default::default(),
            d: Default::default(),
            q: Default::default(),
            _stages: std::iter::repeat_n(false, L - 1).collect(),
        }
    }
}

impl<const L: usize> Logic for DelayBit<L> {
    fn update(&mut self) {
        if self.clock.pos_edge() {
            self._stages.push_back(self.d.val());
            self.q.next = self._stages.pop_front().unwrap_or(false);
        }
    }

    fn connect(&mut self) {
        self.q.connect();
    }

    fn hdl(&self) -> Verilog {
        Verilog::Custom(if L == 1 {
            "initial q = 1'b0;\n\nalways @(posedge clock) q <= d;\n".to_string()
        } else if L == 2 {
            "reg stage;\n\ninitial begin\n   stage = 1'b0;\n   q = 1'b0;\nend\n\nalways @(posedge clock) begin\n   stage <= d;\n   q <= stage;\nend\n".to_string()
        } else {
            format!(
                "\
reg [{l2}:0] stage;

initial begin
   stage = {l1}'d0;
   q = 1'b0;
end

always @(posedge clock) begin
   stage <= {{stage[{l3}:0], d}};
   q <= stage[{l2}];
end
",
                l1 = L - 1,
                l2 = L - 2,
                l3 = L - 3
            )
        })
    }

    fn timing(&self) -> Vec<TimingInfo> {
        vec![TimingInfo {
            name: "delay_bit".into(),
            clock: "clock".into(),
            inputs: vec!["d".into()],
            outputs: vec!["q".into()],
        }]
    }
}
