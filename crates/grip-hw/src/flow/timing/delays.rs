//! The delay model of the timing estimate: every figure in nanoseconds with its source, for the
//! xczu9eg -2 (UltraScale+, VCCINT 0.85 V). AMD's data sheet DS925 gives maximum frequencies of
//! the DSP48E2 by register configuration but no CLB, net or block-RAM delays; where it is silent
//! the figures come from FloPoCo's UltraScale+ -2 target (numbers its authors copied from Vivado
//! timing reports of an xcvu3p-2, the same fabric) or, as an upper bound, from the Artix-7 timing
//! of Project X-Ray that Yosys's `techlibs/xilinx/cells_sim.v` carries. `docs/timing.md` prints
//! this table.

/// One figure of the model.
#[derive(Clone, Copy, Debug)]
pub struct Figure {
    pub name: &'static str,
    pub ns: f64,
    pub source: &'static str,
}

const FLOPOCO: &str = "FloPoCo, Targets/VirtexUltrascalePlus.hpp (from Vivado reports, -2)";
const XRAY: &str =
    "Project X-Ray Artix-7 timing in Yosys techlibs/xilinx/cells_sim.v (upper bound)";
const DS925: &str = "DS925, DSP48 switching characteristics, -2 at 0.85 V";

macro_rules! figures {
    ($( $konst:ident = $ns:expr, $name:expr, $src:expr; )*) => {
        $( #[doc = $name] pub const $konst: f64 = $ns; )*
        /// Every figure, in the order `docs/timing.md` lists them.
        pub const FIGURES: &[Figure] = &[ $( Figure { name: $name, ns: $ns, source: $src }, )* ];
    };
}

figures! {
    FF_CLOCK_TO_Q = 0.150, "flip-flop clock to Q", FLOPOCO;
    FF_SETUP_D = 0.0, "flip-flop D setup (X-Ray gives -0.046, taken as 0)", XRAY;
    FF_SETUP_CE = 0.109, "flip-flop CE setup", XRAY;
    FF_SETUP_SR = 0.404, "flip-flop R/S setup", XRAY;
    LUT5 = 0.035, "LUT1-LUT5, input to output", FLOPOCO;
    LUT6 = 0.148, "LUT6, input to output", FLOPOCO;
    MUXF7 = 0.296, "MUXF7, select to output (the slowest arc)", XRAY;
    MUXF8 = 0.273, "MUXF8 and MUXF9, select to output", XRAY;
    CARRY_IN = 0.115, "carry chain: S or DI to the carry out (CARRY8 S to CO[7])", FLOPOCO;
    CARRY_THROUGH = 0.015, "carry chain: CI to CO (one CARRY8)", FLOPOCO;
    CARRY_OUT = 0.116, "carry chain: CI to a sum output O", FLOPOCO;
    CARRY_NET = 0.026, "net from CO to the next CI (dedicated)", FLOPOCO;
    LUT_TO_CARRY_NET = 0.011, "net from a LUT to the carry chain in its slice (fanout 1)", FLOPOCO;
    NET_BASE = 0.180, "net: a typical local route", FLOPOCO;
    NET_PER_FANOUT = 1.0 / 65.0, "net: added per sink, up to 65 sinks", FLOPOCO;
    NET_PER_FANOUT_DOUBLING = 0.5, "net: added per doubling of the sinks beyond 65 (assumed: no public figure)", "assumption";
    DSP_COMBINATIONAL = 1000.0 / 410.0, "DSP48E2 without pipeline registers, A/B to P (1 / FMAX_NOPIPELINEREG, 410 MHz)", DS925;
    DSP_NO_MREG = 1000.0 / 544.0, "DSP48E2 input registers to P register without MREG (1 / FMAX_MULT_NOMREG, 544 MHz)", DS925;
    DSP_STAGE = 1000.0 / 775.0, "DSP48E2 stage with every register used (1 / FMAX, 775 MHz)", DS925;
    DSP_CLOCK_TO_OUT = 1000.0 / 775.0, "DSP48E2 P register to the fabric (taken as one full-pipeline stage: no public figure)", "assumption";
    BRAM_CLOCK_TO_OUT = 2.454, "block RAM clock to DOUT without the output register", XRAY;
    BRAM_CLOCK_TO_OUT_REG = 0.882, "block RAM clock to DOUT with the output register", XRAY;
    BRAM_SETUP = 0.737, "block RAM address, data and enable setup (the slowest, DI)", XRAY;
    LUTRAM_CLOCK_TO_OUT = 1.161, "LUT RAM and SRL write clock to output", XRAY;
    LUTRAM_SETUP = 0.532, "LUT RAM and SRL write-side setup", XRAY;
    CLOCK_UNCERTAINTY = 0.150, "clock uncertainty of the MMCM's 200 MHz (assumed jitter and skew)", "assumption";
}

/// Net delay for `fanout` sinks (at least one).
pub fn net(fanout: usize) -> f64 {
    let f = fanout.max(1) as f64;
    if f <= 65.0 {
        NET_BASE + f * NET_PER_FANOUT
    } else {
        NET_BASE + 65.0 * NET_PER_FANOUT + NET_PER_FANOUT_DOUBLING * (f / 65.0).log2()
    }
}

/// [`FIGURES`] as the Markdown table of `docs/timing.md`.
pub fn markdown_table() -> String {
    let mut s = String::from("| figure | ns | source |\n|---|---|---|\n");
    for f in FIGURES {
        s += &format!("| {} | {:.3} | {} |\n", f.name, f.ns, f.source);
    }
    s
}
