//! The launch-key unit: a pose's key for the launch order, exactly
//! `grip_hw::accelerator::schedule::launch_key` with [`SHIFT`]: the Morton code of bits
//! `SHIFT .. SHIFT + 7` of the translation's x and y (x in the even bits, y in the odd ones).
//!
//! The controller sorts an iteration's keys before it launches the iteration (the sorter, as for
//! the weights), so that samples close in space share a round and its inlier pass scans a small
//! union rectangle. The keys of the start poses are made as the load stream writes them, those of
//! the children as the diffuser writes them. Three shift-and-mask steps spread each 8-bit cell
//! coordinate over the even bits of 16; the key leaves a register one clock after the pose came
//! in, with the write's enable and address beside it (so the sorter-memory write is one clock
//! late, and the controller's combinational logic never loops through the key).

use grip_model::fixed::{SAMPLE_INDEX_BITS, TRANSLATION_BITS};
use rust_hdl::prelude::*;

/// Cell size exponent: cells of `2^SHIFT` / 256 mm = 2 mm, wrapping every 512 mm (measured with
/// the `clock_floors` example: shifts 9 and 10 order the rounds as well as the projected
/// centres do, smaller shifts worse; `docs/results.md`).
pub const SHIFT: u32 = 9;
/// A cell coordinate: 8 bits of x or y.
const CELL_BITS: usize = 8;
/// A key: two cell coordinates interleaved.
pub const KEY_BITS: usize = 2 * CELL_BITS;

#[derive(LogicBlock)]
pub struct LaunchKey {
    pub clock: Signal<In, Clock>,
    /// A pose is written to slot `addr` this clock; its translation x and y, 1/256 mm, 25-bit
    /// two's complement.
    pub we: Signal<In, Bit>,
    pub addr: Signal<In, Bits<SAMPLE_INDEX_BITS>>,
    pub tx: Signal<In, Bits<TRANSLATION_BITS>>,
    pub ty: Signal<In, Bits<TRANSLATION_BITS>>,
    /// The write of the clock before: its slot and the pose's key.
    pub key_we: Signal<Out, Bit>,
    pub key_addr: Signal<Out, Bits<SAMPLE_INDEX_BITS>>,
    pub key: Signal<Out, Bits<KEY_BITS>>,
    we_reg: DFF<Bit>,
    addr_reg: DFF<Bits<SAMPLE_INDEX_BITS>>,
    key_reg: DFF<Bits<KEY_BITS>>,
    x0: Signal<Local, Bits<KEY_BITS>>,
    x1: Signal<Local, Bits<KEY_BITS>>,
    x2: Signal<Local, Bits<KEY_BITS>>,
    x3: Signal<Local, Bits<KEY_BITS>>,
    y0: Signal<Local, Bits<KEY_BITS>>,
    y1: Signal<Local, Bits<KEY_BITS>>,
    y2: Signal<Local, Bits<KEY_BITS>>,
    y3: Signal<Local, Bits<KEY_BITS>>,
    m4: Constant<Bits<KEY_BITS>>,
    m2: Constant<Bits<KEY_BITS>>,
    m1: Constant<Bits<KEY_BITS>>,
}

impl LaunchKey {
    pub fn new() -> Self {
        LaunchKey {
            clock: Default::default(),
            we: Default::default(),
            addr: Default::default(),
            key_we: Default::default(),
            key_addr: Default::default(),
            we_reg: Default::default(),
            addr_reg: Default::default(),
            key_reg: Default::default(),
            tx: Default::default(),
            ty: Default::default(),
            key: Default::default(),
            x0: Default::default(),
            x1: Default::default(),
            x2: Default::default(),
            x3: Default::default(),
            y0: Default::default(),
            y1: Default::default(),
            y2: Default::default(),
            y3: Default::default(),
            m4: Constant::new(0x0F0Fu64.to_bits()),
            m2: Constant::new(0x3333u64.to_bits()),
            m1: Constant::new(0x5555u64.to_bits()),
        }
    }
}

impl Default for LaunchKey {
    fn default() -> Self {
        Self::new()
    }
}

impl Logic for LaunchKey {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clock, we_reg, addr_reg, key_reg);
        self.we_reg.d.next = self.we.val();
        self.addr_reg.d.next = self.addr.val();
        self.key_we.next = self.we_reg.q.val();
        self.key_addr.next = self.addr_reg.q.val();
        self.key.next = self.key_reg.q.val();
        // bits 9..16 (SHIFT, a literal: the emitter would print the constant's name)
        self.x0.next = bit_cast::<KEY_BITS, CELL_BITS>(self.tx.val().get_bits::<CELL_BITS>(9));
        self.y0.next = bit_cast::<KEY_BITS, CELL_BITS>(self.ty.val().get_bits::<CELL_BITS>(9));
        self.x1.next = (self.x0.val() | (self.x0.val() << 4)) & self.m4.val();
        self.y1.next = (self.y0.val() | (self.y0.val() << 4)) & self.m4.val();
        self.x2.next = (self.x1.val() | (self.x1.val() << 2)) & self.m2.val();
        self.y2.next = (self.y1.val() | (self.y1.val() << 2)) & self.m2.val();
        self.x3.next = (self.x2.val() | (self.x2.val() << 1)) & self.m1.val();
        self.y3.next = (self.y2.val() | (self.y2.val() << 1)) & self.m1.val();
        self.key_reg.d.next = self.x3.val() | (self.y3.val() << 1);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::accelerator::schedule::launch_key;
    use grip_model::stimulus::SplitMix64;
    use grip_model::PoseQ;

    /// The key of `t`, with a write to slot `addr` that must come out beside it a clock later.
    fn key_of(u: &mut LaunchKey, t: [i32; 2], addr: u64) -> u16 {
        let bits = |v: i32| ((v as i64 as u64) & 0x1FF_FFFF).to_bits();
        u.tx.next = bits(t[0]);
        u.ty.next = bits(t[1]);
        u.we.next = true;
        u.addr.next = addr.to_bits();
        crate::sim::cycle(u, |u| &mut u.clock);
        u.we.next = false;
        assert!(simulate(u, 20), "logic did not settle");
        assert!(u.key_we.val());
        assert_eq!(u.key_addr.val().to_u64(), addr);
        let key = u.key.val().to_u64() as u16;
        crate::sim::cycle(u, |u| &mut u.clock);
        assert!(!u.key_we.val(), "one write, one clock");
        key
    }

    #[test]
    fn the_circuit_makes_the_models_key() {
        let mut u = LaunchKey::new();
        u.connect_all();
        let mut r = SplitMix64::new(7);
        let edges = [
            0,
            1,
            -1,
            511,
            512,
            -512,
            (1 << 24) - 1,
            -(1 << 24),
            0x1FE00,
            -0x1FE00,
        ];
        let mut cases: Vec<[i32; 2]> = edges
            .iter()
            .flat_map(|&a| edges.iter().map(move |&b| [a, b]))
            .collect();
        cases.extend((0..2000).map(|_| {
            let mut v = || ((r.next_u64() & 0x1FF_FFFF) as i32) << 7 >> 7;
            [v(), v()]
        }));
        for (k, t) in cases.into_iter().enumerate() {
            let p = PoseQ {
                t: [t[0], t[1], 600 << 8],
                rpy: [0; 3],
            };
            let addr = k as u64 % 1024;
            assert_eq!(key_of(&mut u, t, addr), launch_key(&p, SHIFT), "{t:?}");
        }
    }
}
