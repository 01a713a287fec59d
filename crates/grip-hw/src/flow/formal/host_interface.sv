// Properties of grip_accelerator's host interface, for `grip formal` (Yosys `read_verilog -sv
// -formal`, then yosys-smtbmc). The module wraps the emitted accelerator, constrains the inputs
// to what a master that follows the protocol may drive (assume) and checks the outputs (assert).
// Written from the AMBA specifications: AXI4-Lite, ARM IHI 0022 (A3.1.2 reset, A3.2.1 handshake,
// A3.3.1 dependencies between channel handshakes); AXI4-Stream, ARM IHI 0051 (2.2.1 handshake,
// 2.7.2 reset). Each assertion carries the label `grip formal` reports it by.
//
// Reset: ARESETn may fall at any clock; the first state is the bitstream's initial values.
// A master drives no VALID while ARESETn is low or at the first edge after it (A3.1.2).
module grip_formal (
    input wire clock,
    input wire aresetn,
    // AXI4-Lite master side
    input wire [7:0] s_axil_awaddr,
    input wire s_axil_awvalid,
    input wire [31:0] s_axil_wdata,
    input wire [3:0] s_axil_wstrb,
    input wire s_axil_wvalid,
    input wire s_axil_bready,
    input wire [7:0] s_axil_araddr,
    input wire s_axil_arvalid,
    input wire s_axil_rready,
    // load stream master side
    input wire [255:0] s_axis_tdata,
    input wire s_axis_tvalid,
    input wire s_axis_tlast,
    // trace stream slave side
    input wire m_axis_tready
);
    wire s_axil_awready, s_axil_wready, s_axil_bvalid, s_axil_arready, s_axil_rvalid;
    wire [1:0] s_axil_bresp, s_axil_rresp;
    wire [31:0] s_axil_rdata;
    wire s_axis_tready, m_axis_tvalid, m_axis_tlast, busy;
    wire [255:0] m_axis_tdata;

    grip_accelerator dut (
        .clock(clock), .aresetn(aresetn),
        .s_axil$awaddr(s_axil_awaddr), .s_axil$awvalid(s_axil_awvalid),
        .s_axil$awready(s_axil_awready),
        .s_axil$wdata(s_axil_wdata), .s_axil$wstrb(s_axil_wstrb), .s_axil$wvalid(s_axil_wvalid),
        .s_axil$wready(s_axil_wready),
        .s_axil$bresp(s_axil_bresp), .s_axil$bvalid(s_axil_bvalid), .s_axil$bready(s_axil_bready),
        .s_axil$araddr(s_axil_araddr), .s_axil$arvalid(s_axil_arvalid),
        .s_axil$arready(s_axil_arready),
        .s_axil$rdata(s_axil_rdata), .s_axil$rresp(s_axil_rresp), .s_axil$rvalid(s_axil_rvalid),
        .s_axil$rready(s_axil_rready),
        .s_axis$tdata(s_axis_tdata), .s_axis$tvalid(s_axis_tvalid),
        .s_axis$tready(s_axis_tready), .s_axis$tlast(s_axis_tlast),
        .m_axis$tdata(m_axis_tdata), .m_axis$tvalid(m_axis_tvalid),
        .m_axis$tready(m_axis_tready), .m_axis$tlast(m_axis_tlast),
        .busy(busy)
    );

    // f_started: not the first state; f_was_high: ARESETn at the previous edge
    reg f_started = 1'b0, f_was_high = 1'b0;
    always @(posedge clock) begin
        f_started <= 1'b1;
        f_was_high <= aresetn;
    end
    // the channels are live: ARESETn high at this edge and at the one before (or this is the
    // first state)
    wire f_live = aresetn && (f_was_high || !f_started);

    // ---- the environment: masters that follow the protocol ----
    always @(*)
        if (!f_live)
            assume(!s_axil_awvalid && !s_axil_wvalid && !s_axil_arvalid && !s_axis_tvalid);
    // once VALID is high it stays high, the payload stable, until the handshake (A3.2.1, 2.2.1)
    always @(posedge clock)
        if (f_live && f_started && $past(f_live)) begin
            if ($past(s_axil_awvalid && !s_axil_awready))
                assume(s_axil_awvalid && $stable(s_axil_awaddr));
            if ($past(s_axil_wvalid && !s_axil_wready))
                assume(s_axil_wvalid && $stable(s_axil_wdata) && $stable(s_axil_wstrb));
            if ($past(s_axil_arvalid && !s_axil_arready))
                assume(s_axil_arvalid && $stable(s_axil_araddr));
            if ($past(s_axis_tvalid && !s_axis_tready))
                assume(s_axis_tvalid && $stable(s_axis_tdata) && $stable(s_axis_tlast));
        end

    // ---- bookkeeping: requests accepted and not yet answered ----
    wire aw_hs = s_axil_awvalid && s_axil_awready;
    wire w_hs = s_axil_wvalid && s_axil_wready;
    wire b_hs = s_axil_bvalid && s_axil_bready;
    wire ar_hs = s_axil_arvalid && s_axil_arready;
    wire r_hs = s_axil_rvalid && s_axil_rready;
    reg [1:0] f_aw = 2'd0, f_w = 2'd0, f_ar = 2'd0;
    always @(posedge clock)
        if (!aresetn) begin
            f_aw <= 2'd0;
            f_w <= 2'd0;
            f_ar <= 2'd0;
        end else begin
            f_aw <= f_aw + aw_hs - b_hs;
            f_w <= f_w + w_hs - b_hs;
            f_ar <= f_ar + ar_hs - r_hs;
        end

    // ---- AXI4-Lite slave ----
    // in reset, and at the first edge after it, no channel is valid or ready (A3.1.2; the
    // accelerator's own rule for the readies)
    always @(*)
        if (!f_live)
            axil_idle_in_reset: assert(!s_axil_bvalid && !s_axil_rvalid && !s_axil_awready
                                       && !s_axil_wready && !s_axil_arready);
    // a response stays, its payload stable, until taken (A3.2.1)
    always @(posedge clock)
        if (f_live && f_started && $past(f_live) && $past(s_axil_bvalid && !s_axil_bready))
            axil_b_held: assert(s_axil_bvalid && $stable(s_axil_bresp));
    always @(posedge clock)
        if (f_live && f_started && $past(f_live) && $past(s_axil_rvalid && !s_axil_rready))
            axil_r_held: assert(s_axil_rvalid && $stable(s_axil_rdata) && $stable(s_axil_rresp));
    // a write response only after both its address and its data (A3.3.1), a read response only
    // after its address; the slave holds one write and one read
    always @(*)
        if (f_live) begin
            axil_b_requested: assert(!s_axil_bvalid || (f_aw != 2'd0 && f_w != 2'd0));
            axil_r_requested: assert(!s_axil_rvalid || f_ar != 2'd0);
            // one in flight, answered at the next edge and held until taken: a request is
            // outstanding exactly while its response is offered
            axil_one_in_flight: assert(f_aw == {1'b0, s_axil_bvalid} && f_w == f_aw
                                       && f_ar == {1'b0, s_axil_rvalid});
        end
    // each accepted request is answered at the next edge (the register map's latency), and as
    // responses stay until taken, it gets exactly one
    always @(posedge clock)
        if (f_live && f_started && $past(f_live)) begin
            if ($past(aw_hs && w_hs)) axil_b_answered: assert(s_axil_bvalid);
            if ($past(ar_hs)) axil_r_answered: assert(s_axil_rvalid);
        end
    // the address and data of a write are taken together (the register map)
    always @(*)
        if (f_live) axil_write_whole: assert(s_axil_awready == s_axil_wready);

    // ---- AXI4-Stream trace port (master) ----
    always @(*)
        if (!f_live) axis_trace_idle_in_reset: assert(!m_axis_tvalid);
    always @(posedge clock)
        if (f_live && f_started && $past(f_live) && $past(m_axis_tvalid && !m_axis_tready))
            axis_trace_held: assert(m_axis_tvalid && $stable(m_axis_tdata)
                                    && $stable(m_axis_tlast));

    // ---- AXI4-Stream load port (slave) ----
    // nothing is taken while the accelerator is busy (docs/accelerator.md) or in reset
    always @(*) begin
        if (!f_live) axis_load_idle_in_reset: assert(!s_axis_tready);
        axis_load_not_busy: assert(!(busy && s_axis_tready));
    end
endmodule
