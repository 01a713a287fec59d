//! Stepping a circuit by hand (the threaded simulation API is far slower).

use rust_hdl::prelude::*;

/// One full clock cycle: a falling then a rising edge, settling combinational logic after each.
pub fn cycle<B: Block>(uut: &mut B, clock: impl Fn(&mut B) -> &mut Signal<In, Clock>) {
    clock(uut).next = Clock::from(false);
    assert!(simulate(uut, 200), "logic did not settle");
    clock(uut).next = Clock::from(true);
    assert!(simulate(uut, 200), "logic did not settle");
}
