//! Helpers of the circuits' constructors.

use rust_hdl::prelude::*;

/// A constant of `N` bits (the width comes from the field it initialises).
pub fn constant<const N: usize>(v: u64) -> Constant<Bits<N>> {
    Constant::new(v.to_bits())
}

/// `n` default-built copies of a block or signal, for a `Vec` field sized by the configuration.
pub fn defaults<T: Default>(n: usize) -> Vec<T> {
    (0..n).map(|_| T::default()).collect()
}
