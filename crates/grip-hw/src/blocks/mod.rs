//! The accelerator's blocks, in the order of the paper's figure 2. Each folder holds one block
//! whole: the circuit (`mod.rs`: ports, then `new`, then `update`), its Verilog module name and
//! constructor, its co-simulation cases (`cosim.rs`), its Verilog bench (`tb_<block>.v`) and its
//! lint waivers (`grip_<block>.vlt`). The block's folder, its module `grip_<block>`, its
//! `grip cosim` name and its section in the docs share one name.

// the raster core's blocks (paper section 4.1)
pub mod depth_buffer;
pub mod depth_divider;
pub mod pose_unit;
pub mod traversal;
pub mod triangle_setup;
pub mod vertex_unit;
// the sampling blocks (paper section 4.2)
pub mod diffuser;
pub mod draw_weight;
pub mod gaussian_rng;
pub mod resampler;
pub mod sorter;
pub mod weight_unit;
// the controller's sub-blocks and the host interface
pub mod annealer;
pub mod axi_registers;
pub mod best_pose;
pub mod load_decoder;
pub mod reset_hold;
pub mod stall_watch;
