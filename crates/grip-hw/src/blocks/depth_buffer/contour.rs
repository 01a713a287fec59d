//! The rendered contour (the paper's edge map): a 3 x 3 window's decision,
//! `grip_model::edges::is_contour`. The inlier pass feeds the window one step per clock: the
//! new right neighbour of the centre, the pixel above the new centre and the one below it (the
//! line buffers' and the z-buffer's words, 0 outside the pass's rectangle); the window shifts
//! left <- centre <- right. The centre is a contour pixel when it is covered and a 4-neighbour
//! inside the frame is uncovered or more than `depth_step` mm deeper.

use grip_model::fixed::{DEPTH_BITS, FRAME_SIDE_BITS};
use rust_hdl::prelude::*;

/// A depth plus the contour step, one bit above a depth word.
const LIMIT_BITS: usize = DEPTH_BITS + 1;

#[derive(LogicBlock)]
pub struct Contour {
    pub clock: Signal<In, Clock>,
    /// The frame side and the contour's depth step, mm (held).
    pub size: Signal<In, Bits<FRAME_SIDE_BITS>>,
    pub depth_step: Signal<In, Bits<DEPTH_BITS>>,
    /// The step's column and row: the centre is pixel (`col - 1`, `row - 1`).
    pub col: Signal<In, Bits<FRAME_SIDE_BITS>>,
    pub row: Signal<In, Bits<FRAME_SIDE_BITS>>,
    /// The centre's right neighbour (the next centre), and the next centre's neighbours above
    /// and below.
    pub right: Signal<In, Bits<DEPTH_BITS>>,
    pub next_above: Signal<In, Bits<DEPTH_BITS>>,
    pub next_below: Signal<In, Bits<DEPTH_BITS>>,
    /// The centre's depth, whether it is covered, whether it is a contour pixel.
    pub centre_depth: Signal<Out, Bits<DEPTH_BITS>>,
    pub covered: Signal<Out, Bit>,
    pub contour: Signal<Out, Bit>,
    centre: DFF<Bits<DEPTH_BITS>>,
    left: DFF<Bits<DEPTH_BITS>>,
    above: DFF<Bits<DEPTH_BITS>>,
    below: DFF<Bits<DEPTH_BITS>>,
    has_left: Signal<Local, Bit>,
    has_right: Signal<Local, Bit>,
    has_above: Signal<Local, Bit>,
    has_below: Signal<Local, Bit>,
    limit: Signal<Local, Bits<LIMIT_BITS>>,
    far_left: Signal<Local, Bit>,
    far_right: Signal<Local, Bit>,
    far_above: Signal<Local, Bit>,
    far_below: Signal<Local, Bit>,
    is_covered: Signal<Local, Bit>,
    zero: Constant<Bits<DEPTH_BITS>>,
    one: Constant<Bits<FRAME_SIDE_BITS>>,
}

impl Default for Contour {
    fn default() -> Self {
        Self::new()
    }
}

impl Contour {
    pub fn new() -> Self {
        Contour {
            clock: Default::default(),
            size: Default::default(),
            depth_step: Default::default(),
            col: Default::default(),
            row: Default::default(),
            right: Default::default(),
            next_above: Default::default(),
            next_below: Default::default(),
            centre_depth: Default::default(),
            covered: Default::default(),
            contour: Default::default(),
            centre: Default::default(),
            left: Default::default(),
            above: Default::default(),
            below: Default::default(),
            has_left: Default::default(),
            has_right: Default::default(),
            has_above: Default::default(),
            has_below: Default::default(),
            limit: Default::default(),
            far_left: Default::default(),
            far_right: Default::default(),
            far_above: Default::default(),
            far_below: Default::default(),
            is_covered: Default::default(),
            zero: Constant::new(0u64.to_bits()),
            one: Constant::new(1u64.to_bits()),
        }
    }
}

impl Logic for Contour {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(self, clock, centre, left, above, below);
        // the centre (col - 1, row - 1) and its neighbours inside the frame
        self.has_left.next = self.col.val() > self.one.val();
        self.has_right.next = self.col.val() < self.size.val();
        self.has_above.next = self.row.val() > self.one.val();
        self.has_below.next = self.row.val() < self.size.val();
        self.limit.next = bit_cast::<LIMIT_BITS, DEPTH_BITS>(self.centre.q.val())
            + bit_cast::<LIMIT_BITS, DEPTH_BITS>(self.depth_step.val());
        self.far_left.next = self.has_left.val()
            & ((self.left.q.val() == self.zero.val())
                | (bit_cast::<LIMIT_BITS, DEPTH_BITS>(self.left.q.val()) > self.limit.val()));
        self.far_right.next = self.has_right.val()
            & ((self.right.val() == self.zero.val())
                | (bit_cast::<LIMIT_BITS, DEPTH_BITS>(self.right.val()) > self.limit.val()));
        self.far_above.next = self.has_above.val()
            & ((self.above.q.val() == self.zero.val())
                | (bit_cast::<LIMIT_BITS, DEPTH_BITS>(self.above.q.val()) > self.limit.val()));
        self.far_below.next = self.has_below.val()
            & ((self.below.q.val() == self.zero.val())
                | (bit_cast::<LIMIT_BITS, DEPTH_BITS>(self.below.q.val()) > self.limit.val()));
        self.is_covered.next = self.centre.q.val() != self.zero.val();
        self.covered.next = self.is_covered.val();
        self.contour.next = self.is_covered.val()
            & (self.far_left.val()
                | self.far_right.val()
                | self.far_above.val()
                | self.far_below.val());
        self.centre_depth.next = self.centre.q.val();
        // the window advances every clock: left <- centre <- right, above, below
        self.left.d.next = self.centre.q.val();
        self.centre.d.next = self.right.val();
        self.above.d.next = self.next_above.val();
        self.below.d.next = self.next_below.val();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::cycle;
    use grip_model::edges::is_contour;
    use grip_model::stimulus::SplitMix64;

    /// Every centre of random frames (covered or not, depths near and beyond the step, every
    /// border) streamed row by row as the pass does, `contour` and the centre against
    /// `is_contour`.
    #[test]
    fn the_window_decides_as_the_model() {
        let mut rng = SplitMix64::new(31);
        let mut uut = Contour::new();
        uut.connect_all();
        for _ in 0..40 {
            let size = 1 + (rng.next_u64() % 9) as u32;
            let step = (rng.next_u64() % 40) as u16;
            let depth: Vec<u16> = (0..size * size)
                .map(|_| match rng.next_u64() % 4 {
                    0 => 0,
                    _ => 500 + (rng.next_u64() % 100) as u16,
                })
                .collect();
            let at = |i: i64, j: i64| -> u16 {
                if i < 0 || j < 0 || i >= size as i64 || j >= size as i64 {
                    0
                } else {
                    depth[(j as u32 * size + i as u32) as usize]
                }
            };
            uut.size.next = u64::from(size).to_bits();
            uut.depth_step.next = u64::from(step).to_bits();
            for j in 0..size as i64 {
                // the row's first centre enters with the step before it (col 0), then one per
                // clock; the window holds the centre's left, above and below from earlier steps
                for col in 0..=size as i64 {
                    uut.col.next = (col as u64).to_bits();
                    uut.row.next = ((j + 1) as u64).to_bits();
                    uut.right.next = u64::from(at(col, j)).to_bits();
                    uut.next_above.next = u64::from(at(col, j - 1)).to_bits();
                    uut.next_below.next = u64::from(at(col, j + 1)).to_bits();
                    assert!(simulate(&mut uut, 200));
                    if col >= 1 {
                        let i = (col - 1) as u32;
                        let want = is_contour(&depth, size, i, j as u32, step);
                        assert_eq!(uut.contour.val(), want, "({i}, {j}) of {size}");
                        assert_eq!(uut.centre_depth.val().to_u64(), u64::from(at(col - 1, j)));
                        assert_eq!(uut.covered.val(), at(col - 1, j) != 0);
                    }
                    cycle(&mut uut, |u| &mut u.clock);
                }
            }
        }
    }
}
