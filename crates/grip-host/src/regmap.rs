//! The accelerator's AXI4-Lite register map: defined here once, used by the circuit's address
//! decoder (grip-hw's `blocks::axi_registers`), the test benches and the host driver, and emitted as
//! Markdown (`docs/register-map.md`) and as a C header (`hdl-out/include/grip_accelerator.h`) for
//! the software on the processor.
//!
//! Every register is 32 bits wide at a word-aligned offset; a register narrower than 32 bits
//! reads its unused high bits as 0 and ignores them on writes. Writes to read-only registers and
//! to unmapped offsets are accepted (OKAY) and ignored; reads of unmapped offsets return 0.

use alloc::format;
use alloc::string::String;

/// Who may write a register.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Access {
    /// Written by the host, read back as written (masked to its width).
    ReadWrite,
    /// Set by the accelerator.
    ReadOnly,
    /// Acts on a write; reads as 0.
    WriteOnly,
}

/// One register.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Register {
    pub name: &'static str,
    pub offset: u32,
    pub access: Access,
    /// Significant bits (from bit 0).
    pub bits: u32,
    pub doc: &'static str,
}

macro_rules! registers {
    ($( $konst:ident = $off:expr, $acc:ident, $bits:literal, $doc:expr; )*) => {
        $( #[doc = $doc] pub const $konst: u32 = $off; )*
        /// Every register, in offset order.
        pub const REGISTERS: &[Register] = &[
            $( Register { name: stringify!($konst), offset: $off, access: Access::$acc, bits: $bits, doc: $doc }, )*
        ];
    };
}

/// The register table, handed to the macro `$m`: this module's constants and [`REGISTERS`] come
/// from it, and so does the AXI4-Lite slave (grip-hw's `blocks/axi_registers/`, `host_registers!`), so an
/// offset or a width is written here only.
#[macro_export]
macro_rules! register_table {
    ($m:ident) => {
        $m! {
            CONTROL = 0x00, WriteOnly, 3,
                "bit 0: start a run (ignored while busy); bit 1: emit the trace stream during this run; bit 2: abort the run (every unit back to idle, the depth buffers cleared; load the start poses again before the next start).";
            STATUS = 0x04, ReadOnly, 4,
                "bit 0: busy (a run, or the clean-up after an abort or a reset; a start is ignored while busy); bit 1: done (the last run finished; cleared by a start and by an abort); bit 2: converged (the mean weight reached TAU); bit 3: stalled (the stall rule of PATIENCE and MIN_GAIN stopped the run).";
            INFO = 0x08, ReadOnly, 32,
                "bits 7:0 raster cores N; bits 17:8 largest frame side; bits 31:18 version (3: with LAUNCH_ORDER; 4: with the reset and the abort; 5: with PATIENCE and MIN_GAIN; 6: with CAPACITY; 7: with the likelihood rule in EPSILON bit 16).";
            SAMPLES = 0x0C, ReadWrite, 11,
                "M, samples per iteration, 1..=1024 (taken when a run starts: a write during a run counts for the next).";
            MAX_ITERATIONS = 0x10, ReadWrite, 16,
                "Iteration limit, 1..=65535 (taken when a run starts, as SAMPLES).";
            ITERATIONS = 0x14, ReadOnly, 16,
                "Iterations the last run made.";
            CYCLES = 0x18, ReadOnly, 32,
                "Clocks from the start of the last run to done (saturates at 2^32 - 1).";
            VERTICES = 0x1C, ReadWrite, 13,
                "Vertices of the loaded mesh (at most the core's capacity).";
            TRIANGLES = 0x20, ReadWrite, 13,
                "Triangles of the loaded mesh (at most the core's capacity).";
            FX = 0x24, ReadWrite, 21,
                "Camera focal length x, pixels in Q.8 (unsigned).";
            FY = 0x28, ReadWrite, 21,
                "Camera focal length y, pixels in Q.8 (unsigned).";
            CX = 0x2C, ReadWrite, 22,
                "Camera principal point x, pixels in Q.8 (two's complement).";
            CY = 0x30, ReadWrite, 22,
                "Camera principal point y, pixels in Q.8 (two's complement).";
            U0 = 0x34, ReadWrite, 13,
                "Frame (ROI) left column in the full image.";
            V0 = 0x38, ReadWrite, 13,
                "Frame (ROI) top row in the full image.";
            SIZE = 0x3C, ReadWrite, 11,
                "Frame side, pixels (at most the largest frame side in INFO).";
            CULL = 0x40, ReadWrite, 1,
                "1: cull back faces; 0: draw both sides.";
            EPSILON = 0x44, ReadWrite, 17,
                "bits 15:0: inlier distance epsilon, mm (eq. 4, strict). Bit 16: the likelihood rule, which rendered pixels the inlier ratios divide by: 0 every one (eq. 5, the paper's rule); 1 the occlusion rule (a pixel whose observed depth is valid and at least 3 epsilon nearer than the rendered one leaves |r|, and a contour pixel the edge denominator, each never below a quarter of its pixels).";
            DEPTH_STEP = 0x48, ReadWrite, 16,
                "Rendered-contour depth step, mm.";
            SCORE = 0x4C, ReadWrite, 17,
                "Detection score c, Q1.16 (values above 1.0 count as 1.0).";
            ALPHA_BOX = 0x50, ReadWrite, 17,
                "alpha_box of eq. 7, Q1.16.";
            ALPHA_RAW = 0x54, ReadWrite, 17,
                "alpha_r of eq. 7, Q1.16.";
            ALPHA_EDGE = 0x58, ReadWrite, 17,
                "alpha_e of eq. 7, Q1.16 (the three alphas sum to 1.0).";
            TAU = 0x5C, ReadWrite, 17,
                "Convergence threshold on the mean weight, Q1.16.";
            DECAY = 0x60, ReadWrite, 17,
                "Sigma annealing factor per iteration, Q.16, at most 1.0 (0x10000).";
            SIGMA0_X = 0x64, ReadWrite, 17, "Initial sigma of x, 1/256 mm.";
            SIGMA0_Y = 0x68, ReadWrite, 17, "Initial sigma of y, 1/256 mm.";
            SIGMA0_Z = 0x6C, ReadWrite, 17, "Initial sigma of z, 1/256 mm.";
            SIGMA0_ROLL = 0x70, ReadWrite, 17, "Initial sigma of roll, binary angle (65536 per turn).";
            SIGMA0_PITCH = 0x74, ReadWrite, 17, "Initial sigma of pitch, binary angle.";
            SIGMA0_YAW = 0x78, ReadWrite, 17, "Initial sigma of yaw, binary angle.";
            SIGMA_MIN_X = 0x7C, ReadWrite, 17, "Floor of the annealed sigma of x.";
            SIGMA_MIN_Y = 0x80, ReadWrite, 17, "Floor of the annealed sigma of y.";
            SIGMA_MIN_Z = 0x84, ReadWrite, 17, "Floor of the annealed sigma of z.";
            SIGMA_MIN_ROLL = 0x88, ReadWrite, 17, "Floor of the annealed sigma of roll.";
            SIGMA_MIN_PITCH = 0x8C, ReadWrite, 17, "Floor of the annealed sigma of pitch.";
            SIGMA_MIN_YAW = 0x90, ReadWrite, 17, "Floor of the annealed sigma of yaw.";
            SEED_X = 0x94, ReadWrite, 32, "Start state of the x diffusion stream (xorshift32, non-zero).";
            SEED_Y = 0x98, ReadWrite, 32, "Start state of the y diffusion stream.";
            SEED_Z = 0x9C, ReadWrite, 32, "Start state of the z diffusion stream.";
            SEED_ROLL = 0xA0, ReadWrite, 32, "Start state of the roll diffusion stream.";
            SEED_PITCH = 0xA4, ReadWrite, 32, "Start state of the pitch diffusion stream.";
            SEED_YAW = 0xA8, ReadWrite, 32, "Start state of the yaw diffusion stream.";
            SEED_RESAMPLE = 0xAC, ReadWrite, 32, "Start state of the resampling stream.";
            BEST_TX = 0xB0, ReadOnly, 25, "Best pose x, 1/256 mm (25-bit two's complement).";
            BEST_TY = 0xB4, ReadOnly, 25, "Best pose y, 1/256 mm.";
            BEST_TZ = 0xB8, ReadOnly, 25, "Best pose z, 1/256 mm.";
            BEST_ROLL = 0xBC, ReadOnly, 16, "Best pose roll, binary angle.";
            BEST_PITCH = 0xC0, ReadOnly, 16, "Best pose pitch, binary angle.";
            BEST_YAW = 0xC4, ReadOnly, 16, "Best pose yaw, binary angle.";
            BEST_WEIGHT = 0xC8, ReadOnly, 17, "Weight of the best pose, Q1.16.";
            SHARPNESS = 0xCC, ReadWrite, 8,
                "Resampling sharpness beta: a sample is drawn in proportion to 2^(-beta (best weight - its weight)), linear between powers of two; 0 draws in proportion to the weight.";
            LAUNCH_ORDER = 0xD0, ReadWrite, 1,
                "1: launch each iteration's samples in the order of their launch keys (Morton code of x and y in 2 mm cells), so that a round's samples overlap and its inlier pass is short; 0: in sample order. The results do not depend on it; the trace comes in launch order.";
            PATIENCE = 0xD4, ReadWrite, 8,
                "Stall rule: a run also stops at the PATIENCE-th iteration in a row whose best-so-far weight is at most MIN_GAIN above the reference (the best weight when it last rose by more; 0 at the start); 0: off, the paper's rule (taken when a run starts, as SAMPLES).";
            MIN_GAIN = 0xD8, ReadWrite, 17,
                "Stall rule: the rise of the best weight that counts as progress, Q1.16 (taken when a run starts).";
            CAPACITY = 0xDC, ReadOnly, 32,
                "bits 15:0 the mesh memories' vertex capacity; bits 31:16 their triangle capacity (the host refuses a larger mesh before it writes anything).";
        }
    };
}
register_table!(registers);

/// Version number in INFO (2: the SHARPNESS register and the draw-weight unit; 3: the
/// LAUNCH_ORDER register and launches in key order; 4: the `aresetn` port and CONTROL's abort;
/// 5: the stall rule's PATIENCE and MIN_GAIN, STATUS bit 3; 6: CAPACITY; 7: the likelihood
/// rule in EPSILON bit 16, beside epsilon rather than in a register of its own: a 57th register
/// in the read decode took the AXI registers' timing estimate from +0.674 ns to +0.010 ns).
pub const VERSION: u32 = 7;

/// EPSILON's bit above epsilon's 16: the likelihood rule (1: the occlusion rule).
pub const EPSILON_OCCLUSION_BIT: u32 = 16;

/// The most samples a run takes (SAMPLES).
pub const MAX_SAMPLES: usize = 1024;

/// The best pose's registers, in the load stream's lane order (tx, ty, tz, roll, pitch, yaw).
pub const BEST_POSE: [u32; 6] = [BEST_TX, BEST_TY, BEST_TZ, BEST_ROLL, BEST_PITCH, BEST_YAW];

/// INFO's value for a build of `cores` raster cores and frames up to `max_size` (the layout its
/// row documents; the driver's `Build::decode` reads it back).
pub const fn info_word(cores: u32, max_size: u32) -> u32 {
    cores | (max_size << 8) | (VERSION << 18)
}

/// CAPACITY's value for mesh memories of `vertices` and `triangles` entries.
pub const fn capacity_word(vertices: u32, triangles: u32) -> u32 {
    vertices | (triangles << 16)
}

/// CONTROL's bits.
pub const CONTROL_START: u32 = 0x1;
pub const CONTROL_TRACE: u32 = 0x2;
pub const CONTROL_ABORT: u32 = 0x4;
/// STATUS's bits.
pub const STATUS_BUSY: u32 = 0x1;
pub const STATUS_DONE: u32 = 0x2;
pub const STATUS_CONVERGED: u32 = 0x4;
pub const STATUS_STALLED: u32 = 0x8;

/// The register at `offset`.
pub fn at(offset: u32) -> Option<&'static Register> {
    REGISTERS.iter().find(|r| r.offset == offset)
}

/// Offsets of the address decoder (8 bits: the map spans 256 bytes).
pub const ADDR_BITS: usize = 8;

/// Kinds of the load stream's header words (`s_axis`).
pub mod load_kind {
    pub const VERTICES: u32 = 1;
    pub const TRIANGLES: u32 = 2;
    pub const OBSERVATION: u32 = 3;
    pub const POSES: u32 = 4;
}

/// The register map as a Markdown table with the stream formats.
pub fn markdown() -> String {
    let mut s = String::from(
        "# grip_accelerator register map\n\n\
         Generated from `crates/grip-host/src/regmap.rs` by `grip build` (do not edit by hand).\n\n\
         AXI4-Lite, 32-bit data, byte addresses relative to the accelerator's base. A register\n\
         narrower than 32 bits reads its unused high bits as 0. Writes to read-only and unmapped\n\
         offsets are ignored (response OKAY); unmapped reads return 0.\n\n\
         | offset | name | access | bits | description |\n|---|---|---|---|---|\n",
    );
    for r in REGISTERS {
        let acc = match r.access {
            Access::ReadWrite => "RW",
            Access::ReadOnly => "RO",
            Access::WriteOnly => "WO",
        };
        s += &format!(
            "| 0x{:02X} | {} | {acc} | {} | {} |\n",
            r.offset, r.name, r.bits, r.doc
        );
    }
    s += "\n";
    s += STREAMS_DOC;
    s += "\n";
    s += RESET_DOC;
    s
}

/// What a reset and an abort do, for the Markdown.
pub const RESET_DOC: &str = "\
## Reset and abort

`aresetn` (active low, synchronous to `aclk`; in the block design the processor-system reset's
`peripheral_aresetn`) and CONTROL bit 2 (abort) both stop whatever runs: the controller, the
raster cores, the weight unit, the sorter and the resampler return to idle and are held there for
64 clocks, long enough for every pipeline to empty; then every core clears its depth buffer
(one clock per pixel of the largest frame). STATUS reads busy until all of it is done, and a start
is ignored until then. While `aresetn` is low and for one clock after, no AXI channel is
valid or ready; it drops the AXI4-Lite responses in flight and the load stream's header state, and
withdraws a trace word not yet taken (`tvalid` low, as AXI4-Stream allows only under reset). An abort keeps the AXI4-Stream rule instead: a trace word already offered stays on
`m_axis` until it is taken, and no further word follows (the trace packet ends without `tlast`;
reset the DMA's S2MM channel before the next run).

Neither touches the configuration registers or the mesh and observation memories. The start
poses may have been overwritten by the diffusion of the cut-short run: load them again (kind 4)
before the next start.
";

/// The two AXI4-Stream ports, described once for the Markdown and the C header.
pub const STREAMS_DOC: &str = "\
## Data path: two AXI4-Stream ports, 256 bits (eight 32-bit lanes, lane 0 in bits 31:0)

`s_axis` (load, accepted while not busy): a header word, lane 0 = kind, lane 1 = count, then
`count` payload words written to entries 0, 1, ... of that memory. Kinds:

| kind | memory | payload lanes |
|---|---|---|
| 1 | mesh vertices (every core) | 0: x, 1: y, 2: z, model units 1/256 mm, 20-bit two's complement |
| 2 | mesh triangles (every core) | 0, 1, 2: vertex indices |
| 3 | observation window, row-major | 0: depth mm in bits 15:0, observed edge in bit 16 |
| 4 | the M start poses | 0: tx, 1: ty, 2: tz (1/256 mm, 25-bit two's complement), 3: roll, 4: pitch, 5: yaw |

Other kinds are read and dropped (their `count` payload words too). `tlast` is ignored.

`m_axis` (trace, only while CONTROL bit 1 was set at the start): one word per scored sample, in
launch order (sample order when LAUNCH_ORDER is 0), every iteration: lanes 0-5 the pose (as the load format), lane 6 the weight
(Q1.16), lane 7 the sample index in bits 15:0 and the iteration in bits 31:16; `tlast` on the
last sample of an iteration. The accelerator waits for `tready`.
";

/// The register map as a C header.
pub fn c_header() -> String {
    c_header_with("")
}

/// The register map as a C header, with `system` (the block design's definitions: base
/// addresses, clock) before its end.
pub fn c_header_with(system: &str) -> String {
    let mut s = String::from(
        "/* grip_accelerator register map.\n * Generated from crates/grip-host/src/regmap.rs by `grip build`: do not edit.\n */\n\
         #ifndef GRIP_ACCELERATOR_H\n#define GRIP_ACCELERATOR_H\n\n",
    );
    for r in REGISTERS {
        let doc = r.doc.replace("*/", "* /");
        s += &format!(
            "/* {} ({} bits) */\n#define GRIP_{}_OFFSET 0x{:02X}u\n#define GRIP_{}_MASK 0x{:08X}u\n",
            doc,
            r.bits,
            r.name,
            r.offset,
            r.name,
            if r.bits >= 32 { u32::MAX } else { (1u32 << r.bits) - 1 }
        );
    }
    s.push('\n');
    for (n, v) in [
        ("CONTROL_START", CONTROL_START),
        ("CONTROL_TRACE", CONTROL_TRACE),
        ("CONTROL_ABORT", CONTROL_ABORT),
        ("STATUS_BUSY", STATUS_BUSY),
        ("STATUS_DONE", STATUS_DONE),
        ("STATUS_CONVERGED", STATUS_CONVERGED),
        ("STATUS_STALLED", STATUS_STALLED),
    ] {
        s += &format!("#define GRIP_{n} 0x{v:X}u\n");
    }
    s += "\n/* load stream (s_axis) header kinds */\n";
    for (n, v) in [
        ("VERTICES", load_kind::VERTICES),
        ("TRIANGLES", load_kind::TRIANGLES),
        ("OBSERVATION", load_kind::OBSERVATION),
        ("POSES", load_kind::POSES),
    ] {
        s += &format!("#define GRIP_LOAD_{n} {v}u\n");
    }
    s += &format!("\n#define GRIP_VERSION {VERSION}u\n\n");
    if !system.is_empty() {
        s += system;
        s.push('\n');
    }
    s += "#endif /* GRIP_ACCELERATOR_H */\n";
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn offsets_are_unique_aligned_and_inside_the_decoder() {
        for (k, r) in REGISTERS.iter().enumerate() {
            assert_eq!(r.offset % 4, 0, "{}", r.name);
            assert!(r.offset < 1 << ADDR_BITS, "{}", r.name);
            assert!(r.bits >= 1 && r.bits <= 32, "{}", r.name);
            for o in &REGISTERS[k + 1..] {
                assert!(
                    o.offset > r.offset,
                    "{} and {} out of order",
                    r.name,
                    o.name
                );
            }
        }
    }

    #[test]
    fn header_and_markdown_name_every_register() {
        let (h, m) = (c_header(), markdown());
        for r in REGISTERS {
            assert!(h.contains(&format!(
                "#define GRIP_{}_OFFSET 0x{:02X}u",
                r.name, r.offset
            )));
            assert!(m.contains(&format!("| 0x{:02X} | {} |", r.offset, r.name)));
        }
    }
}
