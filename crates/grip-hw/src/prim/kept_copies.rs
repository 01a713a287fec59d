//! `K` copies of one registered bit, each its own flip-flop that synthesis keeps: a select that
//! drives hundreds of register inputs is split over the copies, so that no net carries the whole
//! fanout (`docs/timing.md`, "Nets"). Yosys and Vivado would merge equal registers into one;
//! the `keep` attributes (on each register for Vivado, on its process for Yosys) prevent it.

use rust_hdl::prelude::*;

#[derive(LogicBlock)]
pub struct KeptCopies<const K: usize> {
    pub clock: Signal<In, Clock>,
    pub d: Signal<In, Bit>,
    /// Bit `k` is copy `k` of `d` one clock earlier (all 0 at first).
    pub q: Signal<Out, Bits<K>>,
}

impl<const K: usize> Default for KeptCopies<K> {
    fn default() -> Self {
        assert!((1..=64).contains(&K), "KeptCopies<{K}>");
        KeptCopies {
            clock: Default::default(),
            d: Default::default(),
            q: Default::default(),
        }
    }
}

impl<const K: usize> Logic for KeptCopies<K> {
    fn update(&mut self) {
        if self.clock.pos_edge() {
            let all = if K == 64 { u64::MAX } else { (1u64 << K) - 1 };
            self.q.next = (if self.d.val() { all } else { 0 }).to_bits();
        }
    }

    fn connect(&mut self) {
        self.q.connect();
    }

    fn hdl(&self) -> Verilog {
        let mut v =
            String::from("// one kept register per copy, each written by its own process\n");
        for k in 0..K {
            v += &format!("(* keep = \"true\" *) reg copy_{k};\ninitial copy_{k} = 1'b0;\n");
            v += &format!("(* keep *) always @(posedge clock) copy_{k} <= d;\n");
        }
        let bits: Vec<String> = (0..K).rev().map(|k| format!("copy_{k}")).collect();
        v += &format!("always @(*) q = {{{}}};\n", bits.join(", "));
        Verilog::Custom(v)
    }

    fn timing(&self) -> Vec<TimingInfo> {
        vec![TimingInfo {
            name: "kept_copies".into(),
            clock: "clock".into(),
            inputs: vec!["d".into()],
            outputs: vec!["q".into()],
        }]
    }
}
