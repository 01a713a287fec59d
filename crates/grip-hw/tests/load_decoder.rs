//! The load decoder against the load stream's model: rust-hdl simulation and the emitted Verilog
//! in Verilator and Icarus, every output of every clock; lint and a Yosys estimate.

use grip_host::regmap::load_kind;
use grip_hw::blocks::load_decoder::{cosim, LoadDecoder};

#[test]
fn the_model_writes_each_kind_drops_past_the_end_and_restarts_after_a_reset() {
    let cases = cosim::cases(4, 1);
    let want = cosim::expected(&cases);
    let writes = |c: usize| -> Vec<(u32, u32)> {
        want[c]
            .iter()
            .filter_map(|o| o.write.map(|k| (k, o.entry)))
            .collect()
    };
    // three words of each kind, in order, entries 0-2
    let kinds = [
        load_kind::VERTICES,
        load_kind::TRIANGLES,
        load_kind::OBSERVATION,
        load_kind::POSES,
    ];
    let every: Vec<(u32, u32)> = kinds
        .iter()
        .flat_map(|&k| (0..3).map(move |e| (k, e)))
        .collect();
    assert_eq!(writes(0), every);
    // 1,026 pose words: entries 0..1023 written, the last two dropped
    let poses = writes(1);
    assert_eq!(poses.len(), 1024);
    assert_eq!(poses.last(), Some(&(load_kind::POSES, 1023)));
    // 4,097 vertex words: entries 0..4095
    assert_eq!(writes(2).len(), 4096);
    // a six-word triangle load cut off by a reset after three words: the next word is a
    // header, and the window's two words are written
    assert_eq!(
        writes(3),
        [
            (load_kind::TRIANGLES, 0),
            (load_kind::TRIANGLES, 1),
            (load_kind::TRIANGLES, 2),
            (load_kind::OBSERVATION, 0),
            (load_kind::OBSERVATION, 1),
        ]
    );
}

grip_hw::cosim_tests!(
    LoadDecoder,
    rust_hdl: 16,
    verilator: (200, 2_000),
    icarus: 16,
    corrupted: 8,
    synth: |stat| {
        // registers and compares: no multiplier, no memory
        assert_eq!(stat.count("DSP48E2"), 0, "{}", stat.0);
        assert_eq!(stat.count("RAMB"), 0, "{}", stat.0);
    },
);
