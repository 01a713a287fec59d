//! The pose-to-rotation unit: `R = Rz(yaw) Ry(pitch) Rx(roll)` exactly as
//! `grip_model::pose::rotation_q16` computes it, fully pipelined (one pose per clock):
//! three sine/cosine units (2 clocks), ten Q.16 products (2), the four three-factor products
//! `(cy sp) sr`, `(cy sp) cr`, `(sy sp) sr`, `(sy sp) cr` (2), and the sums (1): latency 7 clocks,
//! 14 DSP48E2 multipliers. Entries are Q2.16, 18-bit two's complement; |entry| <= 1 + 3 2^-16, so
//! the 18-bit sums never wrap.

use crate::raster_core::mul_q16::MulQ16;
use crate::raster_core::sincos::SinCos;
use rust_hdl::prelude::*;

/// Clocks from the angles to the matrix.
pub const LATENCY: usize = 7;

#[derive(LogicBlock)]
pub struct PoseRotation {
    pub clock: Signal<In, Clock>,
    /// Binary angles, 65536 per turn.
    pub roll: Signal<In, Bits<16>>,
    pub pitch: Signal<In, Bits<16>>,
    pub yaw: Signal<In, Bits<16>>,
    /// Row-major entries of R for the angles of `LATENCY` clocks earlier.
    pub r00: Signal<Out, Bits<18>>,
    pub r01: Signal<Out, Bits<18>>,
    pub r02: Signal<Out, Bits<18>>,
    pub r10: Signal<Out, Bits<18>>,
    pub r11: Signal<Out, Bits<18>>,
    pub r12: Signal<Out, Bits<18>>,
    pub r20: Signal<Out, Bits<18>>,
    pub r21: Signal<Out, Bits<18>>,
    pub r22: Signal<Out, Bits<18>>,
    sc_r: SinCos,
    sc_p: SinCos,
    sc_y: SinCos,
    m_cysp: MulQ16,
    m_sysp: MulQ16,
    m_cycp: MulQ16,
    m_sycp: MulQ16,
    m_cpsr: MulQ16,
    m_cpcr: MulQ16,
    m_sycr: MulQ16,
    m_sysr: MulQ16,
    m_cycr: MulQ16,
    m_cysr: MulQ16,
    m_cyspsr: MulQ16,
    m_cyspcr: MulQ16,
    m_syspsr: MulQ16,
    m_syspcr: MulQ16,
    sr_d1: DFF<Bits<18>>,
    sr_d2: DFF<Bits<18>>,
    cr_d1: DFF<Bits<18>>,
    cr_d2: DFF<Bits<18>>,
    cycp_d1: DFF<Bits<18>>,
    cycp_d2: DFF<Bits<18>>,
    sycp_d1: DFF<Bits<18>>,
    sycp_d2: DFF<Bits<18>>,
    cpsr_d1: DFF<Bits<18>>,
    cpsr_d2: DFF<Bits<18>>,
    cpcr_d1: DFF<Bits<18>>,
    cpcr_d2: DFF<Bits<18>>,
    sycr_d1: DFF<Bits<18>>,
    sycr_d2: DFF<Bits<18>>,
    sysr_d1: DFF<Bits<18>>,
    sysr_d2: DFF<Bits<18>>,
    cycr_d1: DFF<Bits<18>>,
    cycr_d2: DFF<Bits<18>>,
    cysr_d1: DFF<Bits<18>>,
    cysr_d2: DFF<Bits<18>>,
    sp_d1: DFF<Bits<18>>,
    sp_d2: DFF<Bits<18>>,
    sp_d3: DFF<Bits<18>>,
    sp_d4: DFF<Bits<18>>,
    out_r00: DFF<Bits<18>>,
    out_r01: DFF<Bits<18>>,
    out_r02: DFF<Bits<18>>,
    out_r10: DFF<Bits<18>>,
    out_r11: DFF<Bits<18>>,
    out_r12: DFF<Bits<18>>,
    out_r20: DFF<Bits<18>>,
    out_r21: DFF<Bits<18>>,
    out_r22: DFF<Bits<18>>,
    zero: Constant<Bits<18>>,
}

impl Default for PoseRotation {
    fn default() -> Self {
        PoseRotation {
            clock: Default::default(),
            roll: Default::default(),
            pitch: Default::default(),
            yaw: Default::default(),
            r00: Default::default(),
            r01: Default::default(),
            r02: Default::default(),
            r10: Default::default(),
            r11: Default::default(),
            r12: Default::default(),
            r20: Default::default(),
            r21: Default::default(),
            r22: Default::default(),
            sc_r: Default::default(),
            sc_p: Default::default(),
            sc_y: Default::default(),
            m_cysp: Default::default(),
            m_sysp: Default::default(),
            m_cycp: Default::default(),
            m_sycp: Default::default(),
            m_cpsr: Default::default(),
            m_cpcr: Default::default(),
            m_sycr: Default::default(),
            m_sysr: Default::default(),
            m_cycr: Default::default(),
            m_cysr: Default::default(),
            m_cyspsr: Default::default(),
            m_cyspcr: Default::default(),
            m_syspsr: Default::default(),
            m_syspcr: Default::default(),
            sr_d1: Default::default(),
            sr_d2: Default::default(),
            cr_d1: Default::default(),
            cr_d2: Default::default(),
            cycp_d1: Default::default(),
            cycp_d2: Default::default(),
            sycp_d1: Default::default(),
            sycp_d2: Default::default(),
            cpsr_d1: Default::default(),
            cpsr_d2: Default::default(),
            cpcr_d1: Default::default(),
            cpcr_d2: Default::default(),
            sycr_d1: Default::default(),
            sycr_d2: Default::default(),
            sysr_d1: Default::default(),
            sysr_d2: Default::default(),
            cycr_d1: Default::default(),
            cycr_d2: Default::default(),
            cysr_d1: Default::default(),
            cysr_d2: Default::default(),
            sp_d1: Default::default(),
            sp_d2: Default::default(),
            sp_d3: Default::default(),
            sp_d4: Default::default(),
            out_r00: Default::default(),
            out_r01: Default::default(),
            out_r02: Default::default(),
            out_r10: Default::default(),
            out_r11: Default::default(),
            out_r12: Default::default(),
            out_r20: Default::default(),
            out_r21: Default::default(),
            out_r22: Default::default(),
            zero: Constant::new(0u64.to_bits()),
        }
    }
}

impl Logic for PoseRotation {
    #[hdl_gen]
    fn update(&mut self) {
        dff_setup!(
            self, clock, sr_d1, sr_d2, cr_d1, cr_d2, cycp_d1, cycp_d2, sycp_d1, sycp_d2, cpsr_d1,
            cpsr_d2, cpcr_d1, cpcr_d2, sycr_d1, sycr_d2, sysr_d1, sysr_d2, cycr_d1, cycr_d2,
            cysr_d1, cysr_d2, sp_d1, sp_d2, sp_d3, sp_d4, out_r00, out_r01, out_r02, out_r10,
            out_r11, out_r12, out_r20, out_r21, out_r22
        );
        self.sc_r.clock.next = self.clock.val();
        self.sc_p.clock.next = self.clock.val();
        self.sc_y.clock.next = self.clock.val();
        self.m_cysp.clock.next = self.clock.val();
        self.m_sysp.clock.next = self.clock.val();
        self.m_cycp.clock.next = self.clock.val();
        self.m_sycp.clock.next = self.clock.val();
        self.m_cpsr.clock.next = self.clock.val();
        self.m_cpcr.clock.next = self.clock.val();
        self.m_sycr.clock.next = self.clock.val();
        self.m_sysr.clock.next = self.clock.val();
        self.m_cycr.clock.next = self.clock.val();
        self.m_cysr.clock.next = self.clock.val();
        self.m_cyspsr.clock.next = self.clock.val();
        self.m_cyspcr.clock.next = self.clock.val();
        self.m_syspsr.clock.next = self.clock.val();
        self.m_syspcr.clock.next = self.clock.val();
        self.sc_r.angle.next = self.roll.val();
        self.sc_p.angle.next = self.pitch.val();
        self.sc_y.angle.next = self.yaw.val();
        // stage A: products of two trigonometric values
        self.m_cysp.a.next = self.sc_y.cos.val();
        self.m_cysp.b.next = self.sc_p.sin.val();
        self.m_sysp.a.next = self.sc_y.sin.val();
        self.m_sysp.b.next = self.sc_p.sin.val();
        self.m_cycp.a.next = self.sc_y.cos.val();
        self.m_cycp.b.next = self.sc_p.cos.val();
        self.m_sycp.a.next = self.sc_y.sin.val();
        self.m_sycp.b.next = self.sc_p.cos.val();
        self.m_cpsr.a.next = self.sc_p.cos.val();
        self.m_cpsr.b.next = self.sc_r.sin.val();
        self.m_cpcr.a.next = self.sc_p.cos.val();
        self.m_cpcr.b.next = self.sc_r.cos.val();
        self.m_sycr.a.next = self.sc_y.sin.val();
        self.m_sycr.b.next = self.sc_r.cos.val();
        self.m_sysr.a.next = self.sc_y.sin.val();
        self.m_sysr.b.next = self.sc_r.sin.val();
        self.m_cycr.a.next = self.sc_y.cos.val();
        self.m_cycr.b.next = self.sc_r.cos.val();
        self.m_cysr.a.next = self.sc_y.cos.val();
        self.m_cysr.b.next = self.sc_r.sin.val();
        // the roll terms wait two clocks for cy sp and sy sp
        self.sr_d1.d.next = self.sc_r.sin.val();
        self.sr_d2.d.next = self.sr_d1.q.val();
        self.cr_d1.d.next = self.sc_r.cos.val();
        self.cr_d2.d.next = self.cr_d1.q.val();
        // stage B: the three-factor products (a b) c
        self.m_cyspsr.a.next = self.m_cysp.p.val();
        self.m_cyspsr.b.next = self.sr_d2.q.val();
        self.m_cyspcr.a.next = self.m_cysp.p.val();
        self.m_cyspcr.b.next = self.cr_d2.q.val();
        self.m_syspsr.a.next = self.m_sysp.p.val();
        self.m_syspsr.b.next = self.sr_d2.q.val();
        self.m_syspcr.a.next = self.m_sysp.p.val();
        self.m_syspcr.b.next = self.cr_d2.q.val();
        // stage A results wait two clocks for stage B; sin(pitch) waits four
        self.cycp_d1.d.next = self.m_cycp.p.val();
        self.cycp_d2.d.next = self.cycp_d1.q.val();
        self.sycp_d1.d.next = self.m_sycp.p.val();
        self.sycp_d2.d.next = self.sycp_d1.q.val();
        self.cpsr_d1.d.next = self.m_cpsr.p.val();
        self.cpsr_d2.d.next = self.cpsr_d1.q.val();
        self.cpcr_d1.d.next = self.m_cpcr.p.val();
        self.cpcr_d2.d.next = self.cpcr_d1.q.val();
        self.sycr_d1.d.next = self.m_sycr.p.val();
        self.sycr_d2.d.next = self.sycr_d1.q.val();
        self.sysr_d1.d.next = self.m_sysr.p.val();
        self.sysr_d2.d.next = self.sysr_d1.q.val();
        self.cycr_d1.d.next = self.m_cycr.p.val();
        self.cycr_d2.d.next = self.cycr_d1.q.val();
        self.cysr_d1.d.next = self.m_cysr.p.val();
        self.cysr_d2.d.next = self.cysr_d1.q.val();
        self.sp_d1.d.next = self.sc_p.sin.val();
        self.sp_d2.d.next = self.sp_d1.q.val();
        self.sp_d3.d.next = self.sp_d2.q.val();
        self.sp_d4.d.next = self.sp_d3.q.val();
        // the sums, registered
        self.out_r00.d.next = self.cycp_d2.q.val();
        self.r00.next = self.out_r00.q.val();
        self.out_r01.d.next = self.m_cyspsr.p.val() - self.sycr_d2.q.val();
        self.r01.next = self.out_r01.q.val();
        self.out_r02.d.next = self.m_cyspcr.p.val() + self.sysr_d2.q.val();
        self.r02.next = self.out_r02.q.val();
        self.out_r10.d.next = self.sycp_d2.q.val();
        self.r10.next = self.out_r10.q.val();
        self.out_r11.d.next = self.m_syspsr.p.val() + self.cycr_d2.q.val();
        self.r11.next = self.out_r11.q.val();
        self.out_r12.d.next = self.m_syspcr.p.val() - self.cysr_d2.q.val();
        self.r12.next = self.out_r12.q.val();
        self.out_r20.d.next = self.zero.val() - self.sp_d4.q.val();
        self.r20.next = self.out_r20.q.val();
        self.out_r21.d.next = self.cpsr_d2.q.val();
        self.r21.next = self.out_r21.q.val();
        self.out_r22.d.next = self.cpcr_d2.q.val();
        self.r22.next = self.out_r22.q.val();
    }
}
