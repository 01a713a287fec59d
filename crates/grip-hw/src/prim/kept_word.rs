//! One registered copy of a word that synthesis keeps: a broadcast to many blocks goes through
//! one such copy per group of them, so that no net carries the whole fanout (`docs/timing.md`,
//! "Nets"). Yosys and Vivado would merge equal registers into one; the `keep` attributes (on
//! the register for Vivado, on its process for Yosys) prevent it, as in
//! [`super::kept_copies::KeptCopies`].

use rust_hdl::prelude::*;

#[derive(LogicBlock)]
pub struct KeptWord<const W: usize> {
    pub clock: Signal<In, Clock>,
    pub d: Signal<In, Bits<W>>,
    /// `d` one clock earlier (0 at first).
    pub q: Signal<Out, Bits<W>>,
}

impl<const W: usize> Default for KeptWord<W> {
    fn default() -> Self {
        KeptWord {
            clock: Default::default(),
            d: Default::default(),
            q: Default::default(),
        }
    }
}

impl<const W: usize> Logic for KeptWord<W> {
    fn update(&mut self) {
        if self.clock.pos_edge() {
            self.q.next = self.d.val();
        }
    }

    fn connect(&mut self) {
        self.q.connect();
    }

    fn hdl(&self) -> Verilog {
        let range = if W == 1 {
            String::new()
        } else {
            format!("[{}:0] ", W - 1)
        };
        Verilog::Custom(format!(
            "// a kept register, written by its own process\n\
             (* keep = \"true\" *) reg {range}word;\n\
             initial word = {W}'d0;\n\
             (* keep *) always @(posedge clock) word <= d;\n\
             always @(*) q = word;\n"
        ))
    }

    fn timing(&self) -> Vec<TimingInfo> {
        vec![TimingInfo {
            name: "kept_word".into(),
            clock: "clock".into(),
            inputs: vec!["d".into()],
            outputs: vec!["q".into()],
        }]
    }
}
