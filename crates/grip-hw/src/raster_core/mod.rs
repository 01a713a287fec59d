//! The raster core of paper section 4.1 (figure 2), block by block.

pub mod sincos;
