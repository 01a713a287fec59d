//! The AXI registers: the AXI4-Lite slave with the accelerator's registers
//! ([`grip_host::regmap`]): one write and one
//! read in flight at a time. A write is taken in the clock both its address and data are valid
//! (`awready` and `wready` rise together, with the valids) and answered OKAY on `b` the next
//! clock; a read is answered on `r` the clock after its address. Registers are written whole:
//! WSTRB is ignored (the map holds no byte fields). Offsets come from the register map; the
//! decoder compares all 8 address bits, so a register answers at its word-aligned offset only
//! (an address with bit 1 or 0 set is unmapped: writes are ignored, reads return 0).
//!
//! Read-write registers drive the outputs of the same name; read-only registers read the inputs
//! of the same name. CONTROL bit 0 pulses `start` for one clock; bit 1 is `trace` of that write; bit 2 pulses
//! `abort`. `reset` (the AXI ARESETn, inverted) drops the responses in flight.

pub mod cosim;

use crate::axi::{AxiLiteSlave, AXIL_DATA_BITS, RESP_BITS};
use grip_host::register_table;
use grip_host::regmap;
use rust_hdl::prelude::*;

fn addr(offset: u32) -> Constant<Bits<{ regmap::ADDR_BITS }>> {
    Constant::new(u64::from(offset & 0xFC).to_bits())
}

/// Writes the slave from the register table ([`regmap`]): sorts the rows into the read-write
/// registers (a port and a register each), the read-only ones (a port each; STATUS is formed
/// from `busy`, `done`, `converged` and `stalled`) and the rest (CONTROL), keeping every row's address.
macro_rules! host_registers {
    // sorting the rows: [read-write] [read-only] [every register] [read-write registers' reads]
    // [read-only registers' reads] rows... A read returns a 32-bit register as it is and a
    // narrower one zero-extended (`bit_cast`): the choice is made here, since `hdl_gen` reads
    // no macro inside `update`.
    (@sort [$($rw:tt)*] [$($ro:tt)*] [$($all:tt)*] [$($rw_reads:tt)*] [$($ro_reads:tt)*]) => {
        host_registers!(@emit [$($rw)*] [$($ro)*] [$($all)*] [$($rw_reads)*] [$($ro_reads)*]);
    };
    (@sort [$($rw:tt)*] [$($ro:tt)*] [$($all:tt)*] [$($rw_reads:tt)*] [$($ro_reads:tt)*]
        STATUS = $off:expr, ReadOnly, $bits:literal, $doc:expr; $($rest:tt)*) => {
        host_registers!(@sort [$($rw)*] [$($ro)*] [$($all)* STATUS]
            [$($rw_reads)*] [$($ro_reads)*] $($rest)*);
    };
    (@sort [$($rw:tt)*] [$($ro:tt)*] [$($all:tt)*] [$($rw_reads:tt)*] [$($ro_reads:tt)*]
        $konst:ident = $off:expr, ReadWrite, 32, $doc:expr; $($rest:tt)*) => {
        host_registers!(@sort [$($rw)* ($konst 32)] [$($ro)*] [$($all)* $konst]
            [$($rw_reads)* ($konst [])]
            [$($ro_reads)*] $($rest)*);
    };
    (@sort [$($rw:tt)*] [$($ro:tt)*] [$($all:tt)*] [$($rw_reads:tt)*] [$($ro_reads:tt)*]
        $konst:ident = $off:expr, ReadWrite, $bits:literal, $doc:expr; $($rest:tt)*) => {
        host_registers!(@sort [$($rw)* ($konst $bits)] [$($ro)*] [$($all)* $konst]
            [$($rw_reads)* ($konst [bit_cast::<32, $bits>])]
            [$($ro_reads)*] $($rest)*);
    };
    (@sort [$($rw:tt)*] [$($ro:tt)*] [$($all:tt)*] [$($rw_reads:tt)*] [$($ro_reads:tt)*]
        $konst:ident = $off:expr, ReadOnly, 32, $doc:expr; $($rest:tt)*) => {
        host_registers!(@sort [$($rw)*] [$($ro)* ($konst 32)] [$($all)* $konst]
            [$($rw_reads)*]
            [$($ro_reads)* ($konst [])]
            $($rest)*);
    };
    (@sort [$($rw:tt)*] [$($ro:tt)*] [$($all:tt)*] [$($rw_reads:tt)*] [$($ro_reads:tt)*]
        $konst:ident = $off:expr, ReadOnly, $bits:literal, $doc:expr; $($rest:tt)*) => {
        host_registers!(@sort [$($rw)*] [$($ro)* ($konst $bits)] [$($all)* $konst]
            [$($rw_reads)*]
            [$($ro_reads)* ($konst [bit_cast::<32, $bits>])]
            $($rest)*);
    };
    (@sort [$($rw:tt)*] [$($ro:tt)*] [$($all:tt)*] [$($rw_reads:tt)*] [$($ro_reads:tt)*]
        $konst:ident = $off:expr, WriteOnly, $bits:literal, $doc:expr; $($rest:tt)*) => {
        host_registers!(@sort [$($rw)*] [$($ro)*] [$($all)* $konst]
            [$($rw_reads)*] [$($ro_reads)*] $($rest)*);
    };
    (@emit [$(($rw:ident $rw_bits:literal))*] [$(($ro:ident $ro_bits:literal))*] [$($all:ident)*]
        [$(($rw_read:ident [$($rw_cast:tt)*]))*] [$(($ro_read:ident [$($ro_cast:tt)*]))*]) => {
        paste::paste! {
            #[derive(LogicBlock)]
            pub struct HostRegisters {
                pub clock: Signal<In, Clock>,
                /// Synchronous reset (active high, the AXI ARESETn inverted): the AXI4-Lite
                /// channels return to idle.
                pub reset: Signal<In, Bit>,
                /// The AXI ARESETn itself: while it (or `reset`) is low, no channel is valid or
                /// ready.
                pub aresetn: Signal<In, Bit>,
                /// The AXI4-Lite slave.
                pub axil: AxiLiteSlave,
                /// CONTROL written with bit 0 set: one clock.
                pub start: Signal<Out, Bit>,
                /// CONTROL bit 1 of that write (valid with `start`).
                pub trace: Signal<Out, Bit>,
                /// CONTROL written with bit 2 set: one clock.
                pub abort: Signal<Out, Bit>,
                /// Read-write registers, each driving the output of its name.
                $( pub [<$rw:lower>]: Signal<Out, Bits<$rw_bits>>, )*
                /// STATUS: busy | done << 1 | converged << 2 | stalled << 3.
                pub busy: Signal<In, Bit>,
                pub done: Signal<In, Bit>,
                pub converged: Signal<In, Bit>,
                pub stalled: Signal<In, Bit>,
                /// Read-only registers, each reading the input of its name.
                $( pub [<$ro:lower>]: Signal<In, Bits<$ro_bits>>, )*
                $( [<r_ $rw:lower>]: DFF<Bits<$rw_bits>>, )*
                start_reg: DFF<Bit>,
                trace_reg: DFF<Bit>,
                abort_reg: DFF<Bit>,
                bvalid_reg: DFF<Bit>,
                rvalid_reg: DFF<Bit>,
                rdata_reg: DFF<Bits<AXIL_DATA_BITS>>,
                /// Neither reset is active.
                live: Signal<Local, Bit>,
                take_write: Signal<Local, Bit>,
                take_read: Signal<Local, Bit>,
                read_word: Signal<Local, Bits<AXIL_DATA_BITS>>,
                status_word: Signal<Local, Bits<AXIL_DATA_BITS>>,
                zero2: Constant<Bits<RESP_BITS>>,
                zero32: Constant<Bits<AXIL_DATA_BITS>>,
                /// Every register's address.
                $( [<a_ $all:lower>]: Constant<Bits<{ regmap::ADDR_BITS }>>, )*
            }

            impl Default for HostRegisters {
                fn default() -> Self {
                    HostRegisters {
                        clock: Default::default(),
                        reset: Default::default(),
                        aresetn: Default::default(),
                        axil: Default::default(),
                        start: Default::default(),
                        trace: Default::default(),
                        abort: Default::default(),
                        $( [<$rw:lower>]: Default::default(), )*
                        busy: Default::default(),
                        done: Default::default(),
                        converged: Default::default(),
                        stalled: Default::default(),
                        $( [<$ro:lower>]: Default::default(), )*
                        $( [<r_ $rw:lower>]: Default::default(), )*
                        start_reg: Default::default(),
                        trace_reg: Default::default(),
                        abort_reg: Default::default(),
                        bvalid_reg: Default::default(),
                        rvalid_reg: Default::default(),
                        rdata_reg: Default::default(),
                        live: Default::default(),
                        take_write: Default::default(),
                        take_read: Default::default(),
                        read_word: Default::default(),
                        status_word: Default::default(),
                        zero2: Constant::new(0u64.to_bits()),
                        zero32: Constant::new(0u64.to_bits()),
                        $( [<a_ $all:lower>]: addr(regmap::$all), )*
                    }
                }
            }

            impl HostRegisters {
                /// The read-only registers' inputs (STATUS's are `busy`, `done`, `converged`
                /// and `stalled`), set in the table's order.
                pub fn set_read_only(&mut self, values: &[u64]) {
                    let mut v = values.iter();
                    $(
                        self.[<$ro:lower>].next =
                            (*v.next().expect("a value per read-only register")).to_bits();
                    )*
                }

                /// The read-write registers' outputs, in the table's order.
                pub fn read_write(&self) -> Vec<u64> {
                    vec![$( self.[<$rw:lower>].val().to_u64(), )*]
                }
            }

            impl Logic for HostRegisters {
                #[hdl_gen]
                fn update(&mut self) {
                    dff_setup!(
                        self,
                        clock,
                        $( [<r_ $rw:lower>], )*
                        start_reg,
                        trace_reg,
                        abort_reg,
                        bvalid_reg,
                        rvalid_reg,
                        rdata_reg
                    );
                    // write channel: address and data together, one response at a time
                    self.live.next = self.aresetn.val() & !self.reset.val();
                    self.take_write.next = self.axil.awvalid.val()
                        & self.axil.wvalid.val()
                        & !self.bvalid_reg.q.val()
                        & self.live.val();
                    self.axil.awready.next = self.take_write.val();
                    self.axil.wready.next = self.take_write.val();
                    self.axil.bresp.next = self.zero2.val();
                    self.axil.bvalid.next = self.bvalid_reg.q.val() & self.live.val();
                    if self.take_write.val() {
                        self.bvalid_reg.d.next = true;
                    } else if self.axil.bready.val() {
                        self.bvalid_reg.d.next = false;
                    }
                    self.start_reg.d.next = false;
                    self.abort_reg.d.next = false;
                    if self.take_write.val() {
                        if self.axil.awaddr.val() == self.a_control.val() {
                            self.start_reg.d.next = self.axil.wdata.val().get_bit(0);
                            self.trace_reg.d.next = self.axil.wdata.val().get_bit(1);
                            self.abort_reg.d.next = self.axil.wdata.val().get_bit(2);
                        }
                        $(
                            if self.axil.awaddr.val() == self.[<a_ $rw:lower>].val() {
                                self.[<r_ $rw:lower>].d.next =
                                    self.axil.wdata.val().get_bits::<$rw_bits>(0);
                            }
                        )*
                    }
                    self.start.next = self.start_reg.q.val();
                    self.trace.next = self.trace_reg.q.val();
                    self.abort.next = self.abort_reg.q.val();
                    $( self.[<$rw:lower>].next = self.[<r_ $rw:lower>].q.val(); )*
                    self.status_word.next = bit_cast::<32, 1>(self.busy.val().into())
                        | (bit_cast::<32, 1>(self.done.val().into()) << 1)
                        | (bit_cast::<32, 1>(self.converged.val().into()) << 2)
                        | (bit_cast::<32, 1>(self.stalled.val().into()) << 3);
                    self.read_word.next = self.zero32.val();
                    if self.axil.araddr.val() == self.a_status.val() {
                        self.read_word.next = self.status_word.val();
                    }
                    $(
                        if self.axil.araddr.val() == self.[<a_ $rw_read:lower>].val() {
                            self.read_word.next = $($rw_cast)*(self.[<r_ $rw_read:lower>].q.val());
                        }
                    )*
                    $(
                        if self.axil.araddr.val() == self.[<a_ $ro_read:lower>].val() {
                            self.read_word.next = $($ro_cast)*(self.[<$ro_read:lower>].val());
                        }
                    )*
                    // read channel: the word is registered, answered the clock after the address
                    self.take_read.next =
                        self.axil.arvalid.val() & !self.rvalid_reg.q.val() & self.live.val();
                    self.axil.arready.next = !self.rvalid_reg.q.val() & self.live.val();
                    self.axil.rresp.next = self.zero2.val();
                    self.axil.rvalid.next = self.rvalid_reg.q.val() & self.live.val();
                    self.axil.rdata.next = self.rdata_reg.q.val();
                    if self.take_read.val() {
                        self.rvalid_reg.d.next = true;
                        self.rdata_reg.d.next = self.read_word.val();
                    } else if self.axil.rready.val() {
                        self.rvalid_reg.d.next = false;
                    }
                    // a reset drops the responses in flight and any pending command; the
                    // configuration registers keep what was written (the host writes them for
                    // every job)
                    if self.reset.val() {
                        self.bvalid_reg.d.next = false;
                        self.rvalid_reg.d.next = false;
                        self.start_reg.d.next = false;
                        self.abort_reg.d.next = false;
                    }
                }
            }
        }
    };
    ($($rows:tt)*) => {
        host_registers!(@sort [] [] [] [] [] $($rows)*);
    };
}

register_table!(host_registers);

/// The AXI registers' Verilog module.
pub const MODULE: &str = "grip_axi_registers";

/// The AXI registers' Verilog, top module [`MODULE`].
pub fn verilog() -> String {
    let mut uut = HostRegisters::default();
    uut.connect_all();
    crate::emit::verilog_named(&uut, MODULE)
}
