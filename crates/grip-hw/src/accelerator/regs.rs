//! The AXI4-Lite slave with the accelerator's registers ([`super::regmap`]): one write and one
//! read in flight at a time. A write is taken in the clock both its address and data are valid
//! (`awready` and `wready` rise together, with the valids) and answered OKAY on `b` the next
//! clock; a read is answered on `r` the clock after its address. Registers are written whole:
//! WSTRB is ignored (the map holds no byte fields). Offsets come from the register map; the
//! decoder compares the 8 low address bits (`araddr[1:0]` and `awaddr[1:0]` are ignored).
//!
//! Read-write registers drive the outputs of the same name; read-only registers read the inputs
//! of the same name. CONTROL bit 0 pulses `start` for one clock; bit 1 is `trace` of that write; bit 2 pulses
//! `abort`. `reset` (the AXI ARESETn, inverted) drops the responses in flight.

use super::regmap;
use rust_hdl::prelude::*;

fn addr(offset: u32) -> Constant<Bits<8>> {
    Constant::new(u64::from(offset & 0xFC).to_bits())
}

#[derive(LogicBlock)]
pub struct HostRegisters {
    pub clock: Signal<In, Clock>,
    /// Synchronous reset (active high, the AXI ARESETn inverted): the AXI4-Lite channels return to idle.
    pub reset: Signal<In, Bit>,
    /// The AXI ARESETn itself: while it (or `reset`) is low, no channel is valid or ready.
    pub aresetn: Signal<In, Bit>,
    /// AXI4-Lite write address, data and response channels.
    pub awaddr: Signal<In, Bits<8>>,
    pub awvalid: Signal<In, Bit>,
    pub awready: Signal<Out, Bit>,
    pub wdata: Signal<In, Bits<32>>,
    pub wstrb: Signal<In, Bits<4>>,
    pub wvalid: Signal<In, Bit>,
    pub wready: Signal<Out, Bit>,
    pub bresp: Signal<Out, Bits<2>>,
    pub bvalid: Signal<Out, Bit>,
    pub bready: Signal<In, Bit>,
    /// AXI4-Lite read address and data channels.
    pub araddr: Signal<In, Bits<8>>,
    pub arvalid: Signal<In, Bit>,
    pub arready: Signal<Out, Bit>,
    pub rdata: Signal<Out, Bits<32>>,
    pub rresp: Signal<Out, Bits<2>>,
    pub rvalid: Signal<Out, Bit>,
    pub rready: Signal<In, Bit>,
    /// CONTROL written with bit 0 set: one clock.
    pub start: Signal<Out, Bit>,
    /// CONTROL bit 1 of that write (valid with `start`).
    pub trace: Signal<Out, Bit>,
    /// CONTROL written with bit 2 set: one clock.
    pub abort: Signal<Out, Bit>,
    /// Read-write registers.
    pub samples: Signal<Out, Bits<11>>,
    pub max_iterations: Signal<Out, Bits<16>>,
    pub vertices: Signal<Out, Bits<13>>,
    pub triangles: Signal<Out, Bits<13>>,
    pub fx: Signal<Out, Bits<21>>,
    pub fy: Signal<Out, Bits<21>>,
    pub cx: Signal<Out, Bits<22>>,
    pub cy: Signal<Out, Bits<22>>,
    pub u0: Signal<Out, Bits<13>>,
    pub v0: Signal<Out, Bits<13>>,
    pub size: Signal<Out, Bits<11>>,
    pub cull: Signal<Out, Bits<1>>,
    pub epsilon: Signal<Out, Bits<16>>,
    pub depth_step: Signal<Out, Bits<16>>,
    pub score: Signal<Out, Bits<17>>,
    pub alpha_box: Signal<Out, Bits<17>>,
    pub alpha_raw: Signal<Out, Bits<17>>,
    pub alpha_edge: Signal<Out, Bits<17>>,
    pub tau: Signal<Out, Bits<17>>,
    pub decay: Signal<Out, Bits<17>>,
    pub sigma0_x: Signal<Out, Bits<17>>,
    pub sigma0_y: Signal<Out, Bits<17>>,
    pub sigma0_z: Signal<Out, Bits<17>>,
    pub sigma0_roll: Signal<Out, Bits<17>>,
    pub sigma0_pitch: Signal<Out, Bits<17>>,
    pub sigma0_yaw: Signal<Out, Bits<17>>,
    pub sigma_min_x: Signal<Out, Bits<17>>,
    pub sigma_min_y: Signal<Out, Bits<17>>,
    pub sigma_min_z: Signal<Out, Bits<17>>,
    pub sigma_min_roll: Signal<Out, Bits<17>>,
    pub sigma_min_pitch: Signal<Out, Bits<17>>,
    pub sigma_min_yaw: Signal<Out, Bits<17>>,
    pub seed_x: Signal<Out, Bits<32>>,
    pub seed_y: Signal<Out, Bits<32>>,
    pub seed_z: Signal<Out, Bits<32>>,
    pub seed_roll: Signal<Out, Bits<32>>,
    pub seed_pitch: Signal<Out, Bits<32>>,
    pub seed_yaw: Signal<Out, Bits<32>>,
    pub seed_resample: Signal<Out, Bits<32>>,
    pub sharpness: Signal<Out, Bits<8>>,
    pub launch_order: Signal<Out, Bits<1>>,
    /// Read-only registers (STATUS is busy | done << 1 | converged << 2).
    pub busy: Signal<In, Bit>,
    pub done: Signal<In, Bit>,
    pub converged: Signal<In, Bit>,
    pub info: Signal<In, Bits<32>>,
    pub iterations: Signal<In, Bits<16>>,
    pub cycles: Signal<In, Bits<32>>,
    pub best_tx: Signal<In, Bits<25>>,
    pub best_ty: Signal<In, Bits<25>>,
    pub best_tz: Signal<In, Bits<25>>,
    pub best_roll: Signal<In, Bits<16>>,
    pub best_pitch: Signal<In, Bits<16>>,
    pub best_yaw: Signal<In, Bits<16>>,
    pub best_weight: Signal<In, Bits<17>>,
    r_samples: DFF<Bits<11>>,
    r_max_iterations: DFF<Bits<16>>,
    r_vertices: DFF<Bits<13>>,
    r_triangles: DFF<Bits<13>>,
    r_fx: DFF<Bits<21>>,
    r_fy: DFF<Bits<21>>,
    r_cx: DFF<Bits<22>>,
    r_cy: DFF<Bits<22>>,
    r_u0: DFF<Bits<13>>,
    r_v0: DFF<Bits<13>>,
    r_size: DFF<Bits<11>>,
    r_cull: DFF<Bits<1>>,
    r_epsilon: DFF<Bits<16>>,
    r_depth_step: DFF<Bits<16>>,
    r_score: DFF<Bits<17>>,
    r_alpha_box: DFF<Bits<17>>,
    r_alpha_raw: DFF<Bits<17>>,
    r_alpha_edge: DFF<Bits<17>>,
    r_tau: DFF<Bits<17>>,
    r_decay: DFF<Bits<17>>,
    r_sigma0_x: DFF<Bits<17>>,
    r_sigma0_y: DFF<Bits<17>>,
    r_sigma0_z: DFF<Bits<17>>,
    r_sigma0_roll: DFF<Bits<17>>,
    r_sigma0_pitch: DFF<Bits<17>>,
    r_sigma0_yaw: DFF<Bits<17>>,
    r_sigma_min_x: DFF<Bits<17>>,
    r_sigma_min_y: DFF<Bits<17>>,
    r_sigma_min_z: DFF<Bits<17>>,
    r_sigma_min_roll: DFF<Bits<17>>,
    r_sigma_min_pitch: DFF<Bits<17>>,
    r_sigma_min_yaw: DFF<Bits<17>>,
    r_seed_x: DFF<Bits<32>>,
    r_seed_y: DFF<Bits<32>>,
    r_seed_z: DFF<Bits<32>>,
    r_seed_roll: DFF<Bits<32>>,
    r_seed_pitch: DFF<Bits<32>>,
    r_seed_yaw: DFF<Bits<32>>,
    r_seed_resample: DFF<Bits<32>>,
    r_sharpness: DFF<Bits<8>>,
    r_launch_order: DFF<Bits<1>>,
    start_reg: DFF<Bit>,
    trace_reg: DFF<Bit>,
    abort_reg: DFF<Bit>,
    bvalid_reg: DFF<Bit>,
    rvalid_reg: DFF<Bit>,
    rdata_reg: DFF<Bits<32>>,
    /// Neither reset is active.
    live: Signal<Local, Bit>,
    take_write: Signal<Local, Bit>,
    take_read: Signal<Local, Bit>,
    read_word: Signal<Local, Bits<32>>,
    status_word: Signal<Local, Bits<32>>,
    zero2: Constant<Bits<2>>,
    zero32: Constant<Bits<32>>,
    a_control: Constant<Bits<8>>,
    a_status: Constant<Bits<8>>,
    a_info: Constant<Bits<8>>,
    a_samples: Constant<Bits<8>>,
    a_max_iterations: Constant<Bits<8>>,
    a_iterations: Constant<Bits<8>>,
    a_cycles: Constant<Bits<8>>,
    a_vertices: Constant<Bits<8>>,
    a_triangles: Constant<Bits<8>>,
    a_fx: Constant<Bits<8>>,
    a_fy: Constant<Bits<8>>,
    a_cx: Constant<Bits<8>>,
    a_cy: Constant<Bits<8>>,
    a_u0: Constant<Bits<8>>,
    a_v0: Constant<Bits<8>>,
    a_size: Constant<Bits<8>>,
    a_cull: Constant<Bits<8>>,
    a_epsilon: Constant<Bits<8>>,
    a_depth_step: Constant<Bits<8>>,
    a_score: Constant<Bits<8>>,
    a_alpha_box: Constant<Bits<8>>,
    a_alpha_raw: Constant<Bits<8>>,
    a_alpha_edge: Constant<Bits<8>>,
    a_tau: Constant<Bits<8>>,
    a_decay: Constant<Bits<8>>,
    a_sigma0_x: Constant<Bits<8>>,
    a_sigma0_y: Constant<Bits<8>>,
    a_sigma0_z: Constant<Bits<8>>,
    a_sigma0_roll: Constant<Bits<8>>,
    a_sigma0_pitch: Constant<Bits<8>>,
    a_sigma0_yaw: Constant<Bits<8>>,
    a_sigma_min_x: Constant<Bits<8>>,
    a_sigma_min_y: Constant<Bits<8>>,
    a_sigma_min_z: Constant<Bits<8>>,
    a_sigma_min_roll: Constant<Bits<8>>,
    a_sigma_min_pitch: Constant<Bits<8>>,
    a_sigma_min_yaw: Constant<Bits<8>>,
    a_seed_x: Constant<Bits<8>>,
    a_seed_y: Constant<Bits<8>>,
    a_seed_z: Constant<Bits<8>>,
    a_seed_roll: Constant<Bits<8>>,
    a_seed_pitch: Constant<Bits<8>>,
    a_seed_yaw: Constant<Bits<8>>,
    a_seed_resample: Constant<Bits<8>>,
    a_sharpness: Constant<Bits<8>>,
    a_launch_order: Constant<Bits<8>>,
    a_best_tx: Constant<Bits<8>>,
    a_best_ty: Constant<Bits<8>>,
    a_best_tz: Constant<Bits<8>>,
    a_best_roll: Constant<Bits<8>>,
    a_best_pitch: Constant<Bits<8>>,
    a_best_yaw: Constant<Bits<8>>,
    a_best_weight: Constant<Bits<8>>,
}

impl Default for HostRegisters {
    fn default() -> Self {
        HostRegisters {
            clock: Default::default(),
            reset: Default::default(),
            aresetn: Default::default(),
            live: Default::default(),
            awaddr: Default::default(),
            awvalid: Default::default(),
            awready: Default::default(),
            wdata: Default::default(),
            wstrb: Default::default(),
            wvalid: Default::default(),
            wready: Default::default(),
            bresp: Default::default(),
            bvalid: Default::default(),
            bready: Default::default(),
            araddr: Default::default(),
            arvalid: Default::default(),
            arready: Default::default(),
            rdata: Default::default(),
            rresp: Default::default(),
            rvalid: Default::default(),
            rready: Default::default(),
            start: Default::default(),
            trace: Default::default(),
            samples: Default::default(),
            max_iterations: Default::default(),
            vertices: Default::default(),
            triangles: Default::default(),
            fx: Default::default(),
            fy: Default::default(),
            cx: Default::default(),
            cy: Default::default(),
            u0: Default::default(),
            v0: Default::default(),
            size: Default::default(),
            cull: Default::default(),
            epsilon: Default::default(),
            depth_step: Default::default(),
            score: Default::default(),
            alpha_box: Default::default(),
            alpha_raw: Default::default(),
            alpha_edge: Default::default(),
            tau: Default::default(),
            decay: Default::default(),
            sigma0_x: Default::default(),
            sigma0_y: Default::default(),
            sigma0_z: Default::default(),
            sigma0_roll: Default::default(),
            sigma0_pitch: Default::default(),
            sigma0_yaw: Default::default(),
            sigma_min_x: Default::default(),
            sigma_min_y: Default::default(),
            sigma_min_z: Default::default(),
            sigma_min_roll: Default::default(),
            sigma_min_pitch: Default::default(),
            sigma_min_yaw: Default::default(),
            seed_x: Default::default(),
            seed_y: Default::default(),
            seed_z: Default::default(),
            seed_roll: Default::default(),
            seed_pitch: Default::default(),
            seed_yaw: Default::default(),
            seed_resample: Default::default(),
            sharpness: Default::default(),
            launch_order: Default::default(),
            busy: Default::default(),
            done: Default::default(),
            converged: Default::default(),
            info: Default::default(),
            iterations: Default::default(),
            cycles: Default::default(),
            best_tx: Default::default(),
            best_ty: Default::default(),
            best_tz: Default::default(),
            best_roll: Default::default(),
            best_pitch: Default::default(),
            best_yaw: Default::default(),
            best_weight: Default::default(),
            r_samples: Default::default(),
            r_max_iterations: Default::default(),
            r_vertices: Default::default(),
            r_triangles: Default::default(),
            r_fx: Default::default(),
            r_fy: Default::default(),
            r_cx: Default::default(),
            r_cy: Default::default(),
            r_u0: Default::default(),
            r_v0: Default::default(),
            r_size: Default::default(),
            r_cull: Default::default(),
            r_epsilon: Default::default(),
            r_depth_step: Default::default(),
            r_score: Default::default(),
            r_alpha_box: Default::default(),
            r_alpha_raw: Default::default(),
            r_alpha_edge: Default::default(),
            r_tau: Default::default(),
            r_decay: Default::default(),
            r_sigma0_x: Default::default(),
            r_sigma0_y: Default::default(),
            r_sigma0_z: Default::default(),
            r_sigma0_roll: Default::default(),
            r_sigma0_pitch: Default::default(),
            r_sigma0_yaw: Default::default(),
            r_sigma_min_x: Default::default(),
            r_sigma_min_y: Default::default(),
            r_sigma_min_z: Default::default(),
            r_sigma_min_roll: Default::default(),
            r_sigma_min_pitch: Default::default(),
            r_sigma_min_yaw: Default::default(),
            r_seed_x: Default::default(),
            r_seed_y: Default::default(),
            r_seed_z: Default::default(),
            r_seed_roll: Default::default(),
            r_seed_pitch: Default::default(),
            r_seed_yaw: Default::default(),
            r_seed_resample: Default::default(),
            r_sharpness: Default::default(),
            r_launch_order: Default::default(),
            start_reg: Default::default(),
            trace_reg: Default::default(),
            abort_reg: Default::default(),
            abort: Default::default(),
            bvalid_reg: Default::default(),
            rvalid_reg: Default::default(),
            rdata_reg: Default::default(),
            take_write: Default::default(),
            take_read: Default::default(),
            read_word: Default::default(),
            status_word: Default::default(),
            zero2: Constant::new(0u64.to_bits()),
            zero32: Constant::new(0u64.to_bits()),
            a_control: addr(regmap::CONTROL),
            a_status: addr(regmap::STATUS),
            a_info: addr(regmap::INFO),
            a_samples: addr(regmap::SAMPLES),
            a_max_iterations: addr(regmap::MAX_ITERATIONS),
            a_iterations: addr(regmap::ITERATIONS),
            a_cycles: addr(regmap::CYCLES),
            a_vertices: addr(regmap::VERTICES),
            a_triangles: addr(regmap::TRIANGLES),
            a_fx: addr(regmap::FX),
            a_fy: addr(regmap::FY),
            a_cx: addr(regmap::CX),
            a_cy: addr(regmap::CY),
            a_u0: addr(regmap::U0),
            a_v0: addr(regmap::V0),
            a_size: addr(regmap::SIZE),
            a_cull: addr(regmap::CULL),
            a_epsilon: addr(regmap::EPSILON),
            a_depth_step: addr(regmap::DEPTH_STEP),
            a_score: addr(regmap::SCORE),
            a_alpha_box: addr(regmap::ALPHA_BOX),
            a_alpha_raw: addr(regmap::ALPHA_RAW),
            a_alpha_edge: addr(regmap::ALPHA_EDGE),
            a_tau: addr(regmap::TAU),
            a_decay: addr(regmap::DECAY),
            a_sigma0_x: addr(regmap::SIGMA0_X),
            a_sigma0_y: addr(regmap::SIGMA0_Y),
            a_sigma0_z: addr(regmap::SIGMA0_Z),
            a_sigma0_roll: addr(regmap::SIGMA0_ROLL),
            a_sigma0_pitch: addr(regmap::SIGMA0_PITCH),
            a_sigma0_yaw: addr(regmap::SIGMA0_YAW),
            a_sigma_min_x: addr(regmap::SIGMA_MIN_X),
            a_sigma_min_y: addr(regmap::SIGMA_MIN_Y),
            a_sigma_min_z: addr(regmap::SIGMA_MIN_Z),
            a_sigma_min_roll: addr(regmap::SIGMA_MIN_ROLL),
            a_sigma_min_pitch: addr(regmap::SIGMA_MIN_PITCH),
            a_sigma_min_yaw: addr(regmap::SIGMA_MIN_YAW),
            a_seed_x: addr(regmap::SEED_X),
            a_seed_y: addr(regmap::SEED_Y),
            a_seed_z: addr(regmap::SEED_Z),
            a_seed_roll: addr(regmap::SEED_ROLL),
            a_seed_pitch: addr(regmap::SEED_PITCH),
            a_seed_yaw: addr(regmap::SEED_YAW),
            a_seed_resample: addr(regmap::SEED_RESAMPLE),
            a_sharpness: addr(regmap::SHARPNESS),
            a_launch_order: addr(regmap::LAUNCH_ORDER),
            a_best_tx: addr(regmap::BEST_TX),
            a_best_ty: addr(regmap::BEST_TY),
            a_best_tz: addr(regmap::BEST_TZ),
            a_best_roll: addr(regmap::BEST_ROLL),
            a_best_pitch: addr(regmap::BEST_PITCH),
            a_best_yaw: addr(regmap::BEST_YAW),
            a_best_weight: addr(regmap::BEST_WEIGHT),
        }
    }
}

impl Logic for HostRegisters {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(
            self,
            clock,
            r_samples,
            r_max_iterations,
            r_vertices,
            r_triangles,
            r_fx,
            r_fy,
            r_cx,
            r_cy,
            r_u0,
            r_v0,
            r_size,
            r_cull,
            r_epsilon,
            r_depth_step,
            r_score,
            r_alpha_box,
            r_alpha_raw,
            r_alpha_edge,
            r_tau,
            r_decay,
            r_sigma0_x,
            r_sigma0_y,
            r_sigma0_z,
            r_sigma0_roll,
            r_sigma0_pitch,
            r_sigma0_yaw,
            r_sigma_min_x,
            r_sigma_min_y,
            r_sigma_min_z,
            r_sigma_min_roll,
            r_sigma_min_pitch,
            r_sigma_min_yaw,
            r_seed_x,
            r_seed_y,
            r_seed_z,
            r_seed_roll,
            r_seed_pitch,
            r_seed_yaw,
            r_seed_resample,
            r_sharpness,
            r_launch_order,
            start_reg,
            trace_reg,
            abort_reg,
            bvalid_reg,
            rvalid_reg,
            rdata_reg
        );
        // write channel: address and data together, one response at a time
        self.live.next = self.aresetn.val() & !self.reset.val();
        self.take_write.next =
            self.awvalid.val() & self.wvalid.val() & !self.bvalid_reg.q.val() & self.live.val();
        self.awready.next = self.take_write.val();
        self.wready.next = self.take_write.val();
        self.bresp.next = self.zero2.val();
        self.bvalid.next = self.bvalid_reg.q.val() & self.live.val();
        if self.take_write.val() {
            self.bvalid_reg.d.next = true;
        } else if self.bready.val() {
            self.bvalid_reg.d.next = false;
        }
        self.start_reg.d.next = false;
        self.abort_reg.d.next = false;
        if self.take_write.val() {
            if self.awaddr.val() == self.a_control.val() {
                self.start_reg.d.next = self.wdata.val().get_bit(0);
                self.trace_reg.d.next = self.wdata.val().get_bit(1);
                self.abort_reg.d.next = self.wdata.val().get_bit(2);
            }
            if self.awaddr.val() == self.a_samples.val() {
                self.r_samples.d.next = self.wdata.val().get_bits::<11>(0);
            }
            if self.awaddr.val() == self.a_max_iterations.val() {
                self.r_max_iterations.d.next = self.wdata.val().get_bits::<16>(0);
            }
            if self.awaddr.val() == self.a_vertices.val() {
                self.r_vertices.d.next = self.wdata.val().get_bits::<13>(0);
            }
            if self.awaddr.val() == self.a_triangles.val() {
                self.r_triangles.d.next = self.wdata.val().get_bits::<13>(0);
            }
            if self.awaddr.val() == self.a_fx.val() {
                self.r_fx.d.next = self.wdata.val().get_bits::<21>(0);
            }
            if self.awaddr.val() == self.a_fy.val() {
                self.r_fy.d.next = self.wdata.val().get_bits::<21>(0);
            }
            if self.awaddr.val() == self.a_cx.val() {
                self.r_cx.d.next = self.wdata.val().get_bits::<22>(0);
            }
            if self.awaddr.val() == self.a_cy.val() {
                self.r_cy.d.next = self.wdata.val().get_bits::<22>(0);
            }
            if self.awaddr.val() == self.a_u0.val() {
                self.r_u0.d.next = self.wdata.val().get_bits::<13>(0);
            }
            if self.awaddr.val() == self.a_v0.val() {
                self.r_v0.d.next = self.wdata.val().get_bits::<13>(0);
            }
            if self.awaddr.val() == self.a_size.val() {
                self.r_size.d.next = self.wdata.val().get_bits::<11>(0);
            }
            if self.awaddr.val() == self.a_cull.val() {
                self.r_cull.d.next = self.wdata.val().get_bits::<1>(0);
            }
            if self.awaddr.val() == self.a_epsilon.val() {
                self.r_epsilon.d.next = self.wdata.val().get_bits::<16>(0);
            }
            if self.awaddr.val() == self.a_depth_step.val() {
                self.r_depth_step.d.next = self.wdata.val().get_bits::<16>(0);
            }
            if self.awaddr.val() == self.a_score.val() {
                self.r_score.d.next = self.wdata.val().get_bits::<17>(0);
            }
            if self.awaddr.val() == self.a_alpha_box.val() {
                self.r_alpha_box.d.next = self.wdata.val().get_bits::<17>(0);
            }
            if self.awaddr.val() == self.a_alpha_raw.val() {
                self.r_alpha_raw.d.next = self.wdata.val().get_bits::<17>(0);
            }
            if self.awaddr.val() == self.a_alpha_edge.val() {
                self.r_alpha_edge.d.next = self.wdata.val().get_bits::<17>(0);
            }
            if self.awaddr.val() == self.a_tau.val() {
                self.r_tau.d.next = self.wdata.val().get_bits::<17>(0);
            }
            if self.awaddr.val() == self.a_decay.val() {
                self.r_decay.d.next = self.wdata.val().get_bits::<17>(0);
            }
            if self.awaddr.val() == self.a_sigma0_x.val() {
                self.r_sigma0_x.d.next = self.wdata.val().get_bits::<17>(0);
            }
            if self.awaddr.val() == self.a_sigma0_y.val() {
                self.r_sigma0_y.d.next = self.wdata.val().get_bits::<17>(0);
            }
            if self.awaddr.val() == self.a_sigma0_z.val() {
                self.r_sigma0_z.d.next = self.wdata.val().get_bits::<17>(0);
            }
            if self.awaddr.val() == self.a_sigma0_roll.val() {
                self.r_sigma0_roll.d.next = self.wdata.val().get_bits::<17>(0);
            }
            if self.awaddr.val() == self.a_sigma0_pitch.val() {
                self.r_sigma0_pitch.d.next = self.wdata.val().get_bits::<17>(0);
            }
            if self.awaddr.val() == self.a_sigma0_yaw.val() {
                self.r_sigma0_yaw.d.next = self.wdata.val().get_bits::<17>(0);
            }
            if self.awaddr.val() == self.a_sigma_min_x.val() {
                self.r_sigma_min_x.d.next = self.wdata.val().get_bits::<17>(0);
            }
            if self.awaddr.val() == self.a_sigma_min_y.val() {
                self.r_sigma_min_y.d.next = self.wdata.val().get_bits::<17>(0);
            }
            if self.awaddr.val() == self.a_sigma_min_z.val() {
                self.r_sigma_min_z.d.next = self.wdata.val().get_bits::<17>(0);
            }
            if self.awaddr.val() == self.a_sigma_min_roll.val() {
                self.r_sigma_min_roll.d.next = self.wdata.val().get_bits::<17>(0);
            }
            if self.awaddr.val() == self.a_sigma_min_pitch.val() {
                self.r_sigma_min_pitch.d.next = self.wdata.val().get_bits::<17>(0);
            }
            if self.awaddr.val() == self.a_sigma_min_yaw.val() {
                self.r_sigma_min_yaw.d.next = self.wdata.val().get_bits::<17>(0);
            }
            if self.awaddr.val() == self.a_seed_x.val() {
                self.r_seed_x.d.next = self.wdata.val().get_bits::<32>(0);
            }
            if self.awaddr.val() == self.a_seed_y.val() {
                self.r_seed_y.d.next = self.wdata.val().get_bits::<32>(0);
            }
            if self.awaddr.val() == self.a_seed_z.val() {
                self.r_seed_z.d.next = self.wdata.val().get_bits::<32>(0);
            }
            if self.awaddr.val() == self.a_seed_roll.val() {
                self.r_seed_roll.d.next = self.wdata.val().get_bits::<32>(0);
            }
            if self.awaddr.val() == self.a_seed_pitch.val() {
                self.r_seed_pitch.d.next = self.wdata.val().get_bits::<32>(0);
            }
            if self.awaddr.val() == self.a_seed_yaw.val() {
                self.r_seed_yaw.d.next = self.wdata.val().get_bits::<32>(0);
            }
            if self.awaddr.val() == self.a_seed_resample.val() {
                self.r_seed_resample.d.next = self.wdata.val().get_bits::<32>(0);
            }
            if self.awaddr.val() == self.a_sharpness.val() {
                self.r_sharpness.d.next = self.wdata.val().get_bits::<8>(0);
            }
            if self.awaddr.val() == self.a_launch_order.val() {
                self.r_launch_order.d.next = self.wdata.val().get_bits::<1>(0);
            }
        }
        self.start.next = self.start_reg.q.val();
        self.trace.next = self.trace_reg.q.val();
        self.abort.next = self.abort_reg.q.val();
        self.samples.next = self.r_samples.q.val();
        self.max_iterations.next = self.r_max_iterations.q.val();
        self.vertices.next = self.r_vertices.q.val();
        self.triangles.next = self.r_triangles.q.val();
        self.fx.next = self.r_fx.q.val();
        self.fy.next = self.r_fy.q.val();
        self.cx.next = self.r_cx.q.val();
        self.cy.next = self.r_cy.q.val();
        self.u0.next = self.r_u0.q.val();
        self.v0.next = self.r_v0.q.val();
        self.size.next = self.r_size.q.val();
        self.cull.next = self.r_cull.q.val();
        self.epsilon.next = self.r_epsilon.q.val();
        self.depth_step.next = self.r_depth_step.q.val();
        self.score.next = self.r_score.q.val();
        self.alpha_box.next = self.r_alpha_box.q.val();
        self.alpha_raw.next = self.r_alpha_raw.q.val();
        self.alpha_edge.next = self.r_alpha_edge.q.val();
        self.tau.next = self.r_tau.q.val();
        self.decay.next = self.r_decay.q.val();
        self.sigma0_x.next = self.r_sigma0_x.q.val();
        self.sigma0_y.next = self.r_sigma0_y.q.val();
        self.sigma0_z.next = self.r_sigma0_z.q.val();
        self.sigma0_roll.next = self.r_sigma0_roll.q.val();
        self.sigma0_pitch.next = self.r_sigma0_pitch.q.val();
        self.sigma0_yaw.next = self.r_sigma0_yaw.q.val();
        self.sigma_min_x.next = self.r_sigma_min_x.q.val();
        self.sigma_min_y.next = self.r_sigma_min_y.q.val();
        self.sigma_min_z.next = self.r_sigma_min_z.q.val();
        self.sigma_min_roll.next = self.r_sigma_min_roll.q.val();
        self.sigma_min_pitch.next = self.r_sigma_min_pitch.q.val();
        self.sigma_min_yaw.next = self.r_sigma_min_yaw.q.val();
        self.seed_x.next = self.r_seed_x.q.val();
        self.seed_y.next = self.r_seed_y.q.val();
        self.seed_z.next = self.r_seed_z.q.val();
        self.seed_roll.next = self.r_seed_roll.q.val();
        self.seed_pitch.next = self.r_seed_pitch.q.val();
        self.seed_yaw.next = self.r_seed_yaw.q.val();
        self.seed_resample.next = self.r_seed_resample.q.val();
        self.sharpness.next = self.r_sharpness.q.val();
        self.launch_order.next = self.r_launch_order.q.val();
        self.status_word.next = bit_cast::<32, 1>(self.busy.val().into())
            | (bit_cast::<32, 1>(self.done.val().into()) << 1)
            | (bit_cast::<32, 1>(self.converged.val().into()) << 2);
        self.read_word.next = self.zero32.val();
        if self.araddr.val() == self.a_status.val() {
            self.read_word.next = self.status_word.val();
        }
        if self.araddr.val() == self.a_samples.val() {
            self.read_word.next = bit_cast::<32, 11>(self.r_samples.q.val());
        }
        if self.araddr.val() == self.a_max_iterations.val() {
            self.read_word.next = bit_cast::<32, 16>(self.r_max_iterations.q.val());
        }
        if self.araddr.val() == self.a_vertices.val() {
            self.read_word.next = bit_cast::<32, 13>(self.r_vertices.q.val());
        }
        if self.araddr.val() == self.a_triangles.val() {
            self.read_word.next = bit_cast::<32, 13>(self.r_triangles.q.val());
        }
        if self.araddr.val() == self.a_fx.val() {
            self.read_word.next = bit_cast::<32, 21>(self.r_fx.q.val());
        }
        if self.araddr.val() == self.a_fy.val() {
            self.read_word.next = bit_cast::<32, 21>(self.r_fy.q.val());
        }
        if self.araddr.val() == self.a_cx.val() {
            self.read_word.next = bit_cast::<32, 22>(self.r_cx.q.val());
        }
        if self.araddr.val() == self.a_cy.val() {
            self.read_word.next = bit_cast::<32, 22>(self.r_cy.q.val());
        }
        if self.araddr.val() == self.a_u0.val() {
            self.read_word.next = bit_cast::<32, 13>(self.r_u0.q.val());
        }
        if self.araddr.val() == self.a_v0.val() {
            self.read_word.next = bit_cast::<32, 13>(self.r_v0.q.val());
        }
        if self.araddr.val() == self.a_size.val() {
            self.read_word.next = bit_cast::<32, 11>(self.r_size.q.val());
        }
        if self.araddr.val() == self.a_cull.val() {
            self.read_word.next = bit_cast::<32, 1>(self.r_cull.q.val());
        }
        if self.araddr.val() == self.a_epsilon.val() {
            self.read_word.next = bit_cast::<32, 16>(self.r_epsilon.q.val());
        }
        if self.araddr.val() == self.a_depth_step.val() {
            self.read_word.next = bit_cast::<32, 16>(self.r_depth_step.q.val());
        }
        if self.araddr.val() == self.a_score.val() {
            self.read_word.next = bit_cast::<32, 17>(self.r_score.q.val());
        }
        if self.araddr.val() == self.a_alpha_box.val() {
            self.read_word.next = bit_cast::<32, 17>(self.r_alpha_box.q.val());
        }
        if self.araddr.val() == self.a_alpha_raw.val() {
            self.read_word.next = bit_cast::<32, 17>(self.r_alpha_raw.q.val());
        }
        if self.araddr.val() == self.a_alpha_edge.val() {
            self.read_word.next = bit_cast::<32, 17>(self.r_alpha_edge.q.val());
        }
        if self.araddr.val() == self.a_tau.val() {
            self.read_word.next = bit_cast::<32, 17>(self.r_tau.q.val());
        }
        if self.araddr.val() == self.a_decay.val() {
            self.read_word.next = bit_cast::<32, 17>(self.r_decay.q.val());
        }
        if self.araddr.val() == self.a_sigma0_x.val() {
            self.read_word.next = bit_cast::<32, 17>(self.r_sigma0_x.q.val());
        }
        if self.araddr.val() == self.a_sigma0_y.val() {
            self.read_word.next = bit_cast::<32, 17>(self.r_sigma0_y.q.val());
        }
        if self.araddr.val() == self.a_sigma0_z.val() {
            self.read_word.next = bit_cast::<32, 17>(self.r_sigma0_z.q.val());
        }
        if self.araddr.val() == self.a_sigma0_roll.val() {
            self.read_word.next = bit_cast::<32, 17>(self.r_sigma0_roll.q.val());
        }
        if self.araddr.val() == self.a_sigma0_pitch.val() {
            self.read_word.next = bit_cast::<32, 17>(self.r_sigma0_pitch.q.val());
        }
        if self.araddr.val() == self.a_sigma0_yaw.val() {
            self.read_word.next = bit_cast::<32, 17>(self.r_sigma0_yaw.q.val());
        }
        if self.araddr.val() == self.a_sigma_min_x.val() {
            self.read_word.next = bit_cast::<32, 17>(self.r_sigma_min_x.q.val());
        }
        if self.araddr.val() == self.a_sigma_min_y.val() {
            self.read_word.next = bit_cast::<32, 17>(self.r_sigma_min_y.q.val());
        }
        if self.araddr.val() == self.a_sigma_min_z.val() {
            self.read_word.next = bit_cast::<32, 17>(self.r_sigma_min_z.q.val());
        }
        if self.araddr.val() == self.a_sigma_min_roll.val() {
            self.read_word.next = bit_cast::<32, 17>(self.r_sigma_min_roll.q.val());
        }
        if self.araddr.val() == self.a_sigma_min_pitch.val() {
            self.read_word.next = bit_cast::<32, 17>(self.r_sigma_min_pitch.q.val());
        }
        if self.araddr.val() == self.a_sigma_min_yaw.val() {
            self.read_word.next = bit_cast::<32, 17>(self.r_sigma_min_yaw.q.val());
        }
        if self.araddr.val() == self.a_seed_x.val() {
            self.read_word.next = self.r_seed_x.q.val();
        }
        if self.araddr.val() == self.a_seed_y.val() {
            self.read_word.next = self.r_seed_y.q.val();
        }
        if self.araddr.val() == self.a_seed_z.val() {
            self.read_word.next = self.r_seed_z.q.val();
        }
        if self.araddr.val() == self.a_seed_roll.val() {
            self.read_word.next = self.r_seed_roll.q.val();
        }
        if self.araddr.val() == self.a_seed_pitch.val() {
            self.read_word.next = self.r_seed_pitch.q.val();
        }
        if self.araddr.val() == self.a_seed_yaw.val() {
            self.read_word.next = self.r_seed_yaw.q.val();
        }
        if self.araddr.val() == self.a_seed_resample.val() {
            self.read_word.next = self.r_seed_resample.q.val();
        }
        if self.araddr.val() == self.a_sharpness.val() {
            self.read_word.next = bit_cast::<32, 8>(self.r_sharpness.q.val());
        }
        if self.araddr.val() == self.a_launch_order.val() {
            self.read_word.next = bit_cast::<32, 1>(self.r_launch_order.q.val());
        }
        if self.araddr.val() == self.a_info.val() {
            self.read_word.next = self.info.val();
        }
        if self.araddr.val() == self.a_iterations.val() {
            self.read_word.next = bit_cast::<32, 16>(self.iterations.val());
        }
        if self.araddr.val() == self.a_cycles.val() {
            self.read_word.next = self.cycles.val();
        }
        if self.araddr.val() == self.a_best_tx.val() {
            self.read_word.next = bit_cast::<32, 25>(self.best_tx.val());
        }
        if self.araddr.val() == self.a_best_ty.val() {
            self.read_word.next = bit_cast::<32, 25>(self.best_ty.val());
        }
        if self.araddr.val() == self.a_best_tz.val() {
            self.read_word.next = bit_cast::<32, 25>(self.best_tz.val());
        }
        if self.araddr.val() == self.a_best_roll.val() {
            self.read_word.next = bit_cast::<32, 16>(self.best_roll.val());
        }
        if self.araddr.val() == self.a_best_pitch.val() {
            self.read_word.next = bit_cast::<32, 16>(self.best_pitch.val());
        }
        if self.araddr.val() == self.a_best_yaw.val() {
            self.read_word.next = bit_cast::<32, 16>(self.best_yaw.val());
        }
        if self.araddr.val() == self.a_best_weight.val() {
            self.read_word.next = bit_cast::<32, 17>(self.best_weight.val());
        }
        // read channel: the word is registered, answered the clock after the address
        self.take_read.next = self.arvalid.val() & !self.rvalid_reg.q.val() & self.live.val();
        self.arready.next = !self.rvalid_reg.q.val() & self.live.val();
        self.rresp.next = self.zero2.val();
        self.rvalid.next = self.rvalid_reg.q.val() & self.live.val();
        self.rdata.next = self.rdata_reg.q.val();
        if self.take_read.val() {
            self.rvalid_reg.d.next = true;
            self.rdata_reg.d.next = self.read_word.val();
        } else if self.rready.val() {
            self.rvalid_reg.d.next = false;
        }
        // a reset drops the responses in flight and any pending command; the configuration
        // registers keep what was written (the host writes them for every job)
        if self.reset.val() {
            self.bvalid_reg.d.next = false;
            self.rvalid_reg.d.next = false;
            self.start_reg.d.next = false;
            self.abort_reg.d.next = false;
        }
    }
}
