//! The load decoder against a model of the load stream (docs/register-map.md, "Data path"): the
//! words taken are parsed as headers and payloads, and every clock's outputs are compared, all
//! of them: the four write enables, the entry and the six lanes. The cases run one after the
//! other on one circuit (a case's first outputs are the last case's words), so the model runs
//! over them in one pass from the power-up state.

use super::{verilog, LoadDecoder, MODULE, NARROW_LANES, WIDE_LANES};
use crate::axi::{stream_word, STREAM_BITS, STREAM_LANES};
use crate::verify::bench::{hex_slots, Bench, Probe};
use crate::verify::stream::run_clocked;
use crate::verify::Outcome;
use grip_host::regmap::load_kind;
use grip_model::fixed::{
    ANGLE_BITS, HW_MAX_MESH, HW_MAX_SAMPLES, LOAD_COUNT_BITS, TRANSLATION_BITS,
};
use grip_model::stimulus::SplitMix64;
use rust_hdl::prelude::*;

/// Entries of the largest observation window.
const WINDOW_ENTRIES: u32 = 1 << 16;
/// Words per clock in the vectors: the inputs (take and reset, the word's lanes), then the
/// expected outputs (the enables, the entry, the six lanes).
const CLOCK_WORDS: usize = 1 + STREAM_LANES + 2 + WIDE_LANES + NARROW_LANES;

/// One clock's inputs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Input {
    pub take: bool,
    pub reset: bool,
    pub word: [u32; STREAM_LANES],
}

/// One case: the clocks of a stretch of the load stream.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Case {
    pub clocks: Vec<Input>,
}

/// One clock's outputs: which memory is written (none, or one of the load kinds), the entry and
/// the lanes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Output {
    pub write: Option<u32>,
    pub entry: u32,
    pub lane: [u32; WIDE_LANES],
    pub lane16: [u32; NARROW_LANES],
}

/// The stream parser: a header's kind and count, then its payload words.
#[derive(Clone, Copy, Debug, Default)]
struct Parser {
    /// Payload words left of the last header (0: the next word is a header).
    left: u32,
    kind: u32,
    /// The next payload word's entry (kept through a reset).
    entry: u32,
}

impl Parser {
    /// The memory a payload word of this kind at this entry is written to.
    fn memory(&self) -> Option<u32> {
        let fits = match self.kind {
            load_kind::VERTICES | load_kind::TRIANGLES => (self.entry as usize) < HW_MAX_MESH,
            load_kind::OBSERVATION => self.entry < WINDOW_ENTRIES,
            load_kind::POSES => (self.entry as usize) < HW_MAX_SAMPLES,
            _ => false,
        };
        fits.then_some(self.kind)
    }

    /// The word `w` taken: a header, or a payload word (`true`).
    fn take(&mut self, w: &[u32; STREAM_LANES]) -> bool {
        if self.left > 0 {
            self.left -= 1;
            self.entry += 1;
            true
        } else {
            self.kind = w[0] & 0xF;
            self.left = w[1] & ((1 << LOAD_COUNT_BITS) - 1);
            self.entry = 0;
            false
        }
    }
}

fn mask(bits: usize) -> u32 {
    ((1u64 << bits) - 1) as u32
}

/// The model's outputs at every clock of `cases`, run one after the other: a word taken in one
/// clock is written in the next, with the entry it is written to, and the lanes show the word
/// on the input the clock before; a reset drops the header state after that clock's write.
pub fn expected(cases: &[Case]) -> Vec<Vec<Output>> {
    let mut parser = Parser::default();
    let mut last = Input {
        take: false,
        reset: false,
        word: [0; STREAM_LANES],
    };
    cases
        .iter()
        .map(|case| {
            case.clocks
                .iter()
                .map(|now| {
                    let payload = last.take && parser.left > 0;
                    let out = Output {
                        write: if payload { parser.memory() } else { None },
                        entry: parser.entry,
                        lane: std::array::from_fn(|l| last.word[l] & mask(TRANSLATION_BITS)),
                        lane16: std::array::from_fn(|l| {
                            last.word[WIDE_LANES + l] & mask(ANGLE_BITS)
                        }),
                    };
                    if last.take {
                        parser.take(&last.word);
                    }
                    if now.reset {
                        parser.left = 0;
                    }
                    last = *now;
                    out
                })
                .collect()
        })
        .collect()
}

/// A segment of the stream: a header of `kind` for `count` words, then the payload.
fn segment(rng: &mut SplitMix64, kind: u32, count: u32, clocks: &mut Vec<Input>, gaps: bool) {
    let push = |rng: &mut SplitMix64, word: [u32; STREAM_LANES], clocks: &mut Vec<Input>| {
        // idle clocks before some words (the input word is not taken, but still registered)
        while gaps && rng.next_u64().is_multiple_of(4) {
            clocks.push(Input {
                take: false,
                reset: false,
                word: std::array::from_fn(|_| rng.next_u64() as u32),
            });
        }
        clocks.push(Input {
            take: true,
            reset: false,
            word,
        });
    };
    let mut header: [u32; STREAM_LANES] = std::array::from_fn(|_| rng.next_u64() as u32);
    header[0] = kind;
    header[1] = count;
    push(rng, header, clocks);
    for _ in 0..count {
        let word = std::array::from_fn(|_| rng.next_u64() as u32);
        push(rng, word, clocks);
    }
}

/// `n` cases from `seed`: each begins with a reset and an empty header (so that it starts from
/// a known state whatever ended the case before) and ends with an idle clock. First a short stretch of every kind, back to
/// back; a pose load past the buffer's 1,024 entries and a vertex load past the mesh's 4,096
/// (the entries past the end dropped); a reset in the middle of a payload (the next word is a
/// header); then random stretches: kinds 0-5 and 15 (0, 5 and 15 are dropped), counts 0-40,
/// idle clocks between words, resets at random clocks.
pub fn cases(n: usize, seed: u64) -> Vec<Case> {
    let mut rng = SplitMix64::new(seed);
    let start = |rng: &mut SplitMix64| {
        let mut clocks = vec![Input {
            take: false,
            reset: true,
            word: [0; STREAM_LANES],
        }];
        segment(rng, 0, 0, &mut clocks, false);
        clocks
    };
    let mut v = Vec::with_capacity(n);
    for c in 0..n {
        let mut clocks = start(&mut rng);
        match c {
            0 => {
                for kind in [1, 2, 3, 4] {
                    segment(&mut rng, kind, 3, &mut clocks, false);
                }
            }
            1 => segment(
                &mut rng,
                load_kind::POSES,
                HW_MAX_SAMPLES as u32 + 2,
                &mut clocks,
                false,
            ),
            2 => segment(
                &mut rng,
                load_kind::VERTICES,
                HW_MAX_MESH as u32 + 1,
                &mut clocks,
                false,
            ),
            3 => {
                // a six-word triangle load cut off after three words by a reset
                segment(&mut rng, load_kind::TRIANGLES, 6, &mut clocks, false);
                clocks.truncate(clocks.len() - 3);
                clocks.push(Input {
                    take: false,
                    reset: true,
                    word: [0; STREAM_LANES],
                });
                segment(&mut rng, load_kind::OBSERVATION, 2, &mut clocks, true);
            }
            _ => {
                for _ in 0..1 + rng.next_u64() % 4 {
                    let kind = [0, 1, 2, 3, 4, 5, 15][(rng.next_u64() % 7) as usize];
                    let count = (rng.next_u64() % 41) as u32;
                    segment(&mut rng, kind, count, &mut clocks, true);
                }
                for clock in clocks.iter_mut().skip(2) {
                    if rng.next_u64().is_multiple_of(50) {
                        clock.reset = true;
                    }
                }
            }
        }
        // an idle clock last, in which the case's last word is written
        clocks.push(Input {
            take: false,
            reset: false,
            word: [0; STREAM_LANES],
        });
        v.push(Case { clocks });
    }
    v
}

/// The load decoder with its ports connected.
pub fn circuit() -> LoadDecoder {
    let mut uut = LoadDecoder::default();
    uut.connect_all();
    uut
}

fn outputs(uut: &LoadDecoder) -> Output {
    let enables = [
        (uut.vertex_we.val(), load_kind::VERTICES),
        (uut.triangle_we.val(), load_kind::TRIANGLES),
        (uut.window_we.val(), load_kind::OBSERVATION),
        (uut.pose_we.val(), load_kind::POSES),
    ];
    let high: Vec<u32> = enables.iter().filter(|e| e.0).map(|e| e.1).collect();
    Output {
        // two enables at once read as kind 0xFF, which the model never expects
        write: match high.len() {
            0 => None,
            1 => Some(high[0]),
            _ => Some(0xFF),
        },
        entry: uut.entry.val().to_u64() as u32,
        lane: std::array::from_fn(|l| uut.lane[l].val().to_u64() as u32),
        lane16: std::array::from_fn(|l| uut.lane16[l].val().to_u64() as u32),
    }
}

/// The cases stepped through the rust-hdl circuit.
pub fn run_rust_hdl(cases: &[Case]) -> Outcome {
    let inputs: Vec<&[Input]> = cases.iter().map(|c| c.clocks.as_slice()).collect();
    let apply = |u: &mut LoadDecoder, i: &Input| {
        u.take.next = i.take;
        u.reset.next = i.reset;
        u.word.next = stream_word(&i.word);
    };
    let mut uut = circuit();
    run_clocked(
        &mut uut,
        |u| &mut u.clock,
        &inputs,
        &expected(cases),
        apply,
        outputs,
    )
}

/// The enables word: bit 0 vertices, 1 triangles, 2 window, 3 poses.
fn enables_word(write: Option<u32>) -> u64 {
    match write {
        Some(kind) => 1 << (kind - 1),
        None => 0,
    }
}

/// The test bench run: 32-bit words, per case its clock count, then per clock the inputs (bit 0
/// take, bit 1 reset; the word's eight lanes) and the expected outputs (the enables, the entry,
/// lanes 0-2, lanes 3-5).
pub fn bench(cases: &[Case]) -> Bench {
    let want = expected(cases);
    let mut vectors = String::new();
    let mut words = 0;
    let mut probe = None;
    for (c, (case, want)) in cases.iter().zip(&want).enumerate() {
        vectors += &hex_slots(&[case.clocks.len() as u64]);
        words += 1;
        for (input, out) in case.clocks.iter().zip(want) {
            if probe.is_none() && c >= cases.len() / 2 {
                // the middle case's first expected lane 0
                probe = Some(Probe {
                    entry: words + 1 + STREAM_LANES + 2,
                    bit: 0,
                    case: c,
                });
            }
            vectors += &hex_slots(&[u64::from(input.take) | u64::from(input.reset) << 1]);
            for &l in &input.word {
                vectors += &hex_slots(&[u64::from(l)]);
            }
            vectors += &hex_slots(&[enables_word(out.write)]);
            vectors += &hex_slots(&[u64::from(out.entry)]);
            for &l in out.lane.iter().chain(&out.lane16) {
                vectors += &hex_slots(&[u64::from(l)]);
            }
            words += CLOCK_WORDS;
        }
    }
    Bench {
        top: MODULE,
        rtl: verilog(),
        tb_name: "tb_load_decoder",
        tb_text: include_str!("tb_load_decoder.v"),
        vectors,
        params: vec![
            ("STREAM_BITS", STREAM_BITS.to_string()),
            ("TRANSLATION_BITS", TRANSLATION_BITS.to_string()),
            ("ANGLE_BITS", ANGLE_BITS.to_string()),
            ("LOAD_COUNT_BITS", LOAD_COUNT_BITS.to_string()),
        ],
        args: Vec::new(),
        defines: Vec::new(),
        cases: cases.len(),
        probe,
    }
}

crate::cosim_contract!(
    LoadDecoder,
    "load_decoder",
    aliases: [],
    clocks: |cases| cases.iter().map(|c| c.clocks.len() as u64).sum(),
);
