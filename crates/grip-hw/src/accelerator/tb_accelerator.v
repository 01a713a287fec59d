// Test bench of the accelerator (grip_accelerator, emitted by grip-hw; with BLOCK_DESIGN defined,
// through its block-design wrapper grip_accelerator_bd).
// Runs a host program read from VECTORS ($readmemh, entries of 64 + STREAM_BITS bits: op in
// the top 32, argument in the 32 below, data in the STREAM_BITS below as 32-bit lanes):
//   1 AXI4-Lite write (argument = offset, lane 0 = value)
//   2 load-stream word (data)
//   3 start: AXI4-Lite write of lane 0 to CONTROL; the op-4 entries that follow are the trace
//     words the run must emit, in order (argument bit 0 = tlast); tready follows a fixed
//     pseudo-random pattern (back-pressure) until they have all come
//   5 wait until STATUS says done (polling over AXI4-Lite, tready high); no further trace word
//     may come
//   6 AXI4-Lite read (argument = offset) that must return lane 0
//   7 AXI4-Lite read (argument = offset), printed as "read <offset> <value>" (hex)
//   8 `argument` clocks with the back-pressure pattern, trace words taken and not compared (a
//     run to be cut short)
//   9 abort: AXI4-Lite write of CONTROL bit 2, then polling until STATUS says not busy (tready
//     high, trace words not compared)
//  10 reset: aresetn low for `argument` clocks, in which and in the clock after which no AXI
//     channel may be valid or ready, then polling until STATUS says not busy
// Every trace word and every op-6 read is a case. Every clock edge goes through `rise`, which
// checks any trace word handed over on that edge (during the AXI4-Lite transactions too) against
// the next expected one. Stops at the first mismatch with $fatal; prints "cycles: C" (the CYCLES
// register of each run, summed), "compared: C cases, W words" (counted) and "bit-exact: K/N".
// Built with GRIP_VCD defined (and Verilator's --trace), +VCD=FILE dumps a VCD from the first
// start on, for the switching activity (verify/bench.rs, `grip report --activity`).
`timescale 1ns/1ps
module tb_accelerator;
    // entries the vector memory holds (the harness rounds WORDS up to a power of two, so that one
    // build serves many vector files)
    parameter DEPTH = 1;
    // the harness's run-time arguments +CASES, +WORDS and +VECTORS
    `include "grip_bench.vh"
    // clocks a run may take before the bench gives up
    parameter LIMIT = 64'd4000000000;
    // the AXI ports' widths and the registers the bench uses (the register map, passed by the
    // harness)
    parameter AXIL_ADDR_BITS = 8;
    parameter AXIL_DATA_BITS = 32;
    parameter STREAM_BITS = 256;
    parameter CONTROL = 0;
    parameter STATUS = 4;
    parameter CYCLES = 24;
    // an entry's fields: data, argument, op
    localparam ENTRY_BITS = STREAM_BITS + 64;
    localparam ARG = STREAM_BITS;
    localparam OP = STREAM_BITS + 32;

    reg clock = 0;
    reg aresetn = 1;
    // trace words handed over now are not compared (ops 8-10)
    reg discard = 0;
    reg [AXIL_ADDR_BITS-1:0] awaddr = 0;
    reg awvalid = 0;
    reg [AXIL_DATA_BITS-1:0] wdata = 0;
    reg wvalid = 0;
    reg bready = 0;
    reg [AXIL_ADDR_BITS-1:0] araddr = 0;
    reg arvalid = 0;
    reg rready = 0;
    reg [STREAM_BITS-1:0] s_tdata = 0;
    reg s_tvalid = 0;
    reg m_tready = 0;
    wire awready, wready, bvalid, arready, rvalid, s_tready, m_tvalid, m_tlast, busy;
    wire [1:0] bresp, rresp;
    wire [AXIL_DATA_BITS-1:0] rdata;
    wire [STREAM_BITS-1:0] m_tdata;

`ifdef BLOCK_DESIGN
    // through the block-design wrapper (`grip build`'s grip_accelerator_bd: the AXI ports by
    // their AXI names, the clock named aclk)
    grip_accelerator_bd dut (
        .aclk(clock), .aresetn(aresetn),
        .s_axil_awaddr(awaddr), .s_axil_awvalid(awvalid), .s_axil_awready(awready),
        .s_axil_wdata(wdata), .s_axil_wstrb(4'hf), .s_axil_wvalid(wvalid), .s_axil_wready(wready),
        .s_axil_bresp(bresp), .s_axil_bvalid(bvalid), .s_axil_bready(bready),
        .s_axil_araddr(araddr), .s_axil_arvalid(arvalid), .s_axil_arready(arready),
        .s_axil_rdata(rdata), .s_axil_rresp(rresp), .s_axil_rvalid(rvalid), .s_axil_rready(rready),
        .s_axis_tdata(s_tdata), .s_axis_tvalid(s_tvalid), .s_axis_tready(s_tready),
        .s_axis_tlast(1'b0),
        .m_axis_tdata(m_tdata), .m_axis_tvalid(m_tvalid), .m_axis_tready(m_tready),
        .m_axis_tlast(m_tlast), .busy(busy)
    );
`else
    // the accelerator itself: its AXI interfaces are a port per signal, named by path
    grip_accelerator dut (
        .clock(clock), .aresetn(aresetn),
        .s_axil$awaddr(awaddr), .s_axil$awvalid(awvalid), .s_axil$awready(awready),
        .s_axil$wdata(wdata), .s_axil$wstrb(4'hf), .s_axil$wvalid(wvalid), .s_axil$wready(wready),
        .s_axil$bresp(bresp), .s_axil$bvalid(bvalid), .s_axil$bready(bready),
        .s_axil$araddr(araddr), .s_axil$arvalid(arvalid), .s_axil$arready(arready),
        .s_axil$rdata(rdata), .s_axil$rresp(rresp), .s_axil$rvalid(rvalid), .s_axil$rready(rready),
        .s_axis$tdata(s_tdata), .s_axis$tvalid(s_tvalid), .s_axis$tready(s_tready),
        .s_axis$tlast(1'b0),
        .m_axis$tdata(m_tdata), .m_axis$tvalid(m_tvalid), .m_axis$tready(m_tready),
        .m_axis$tlast(m_tlast), .busy(busy)
    );
`endif

    reg [ENTRY_BITS-1:0] mem [0:DEPTH - 1];
    reg [ENTRY_BITS-1:0] e;
    reg [15:0] lfsr = 16'hACE1;
    reg seen;
    reg [AXIL_DATA_BITS-1:0] got;
    reg [63:0] clocks;
    reg [63:0] op_clocks = 0;
    reg [63:0] cycles = 0;
    integer k, passed;
    // the expected trace words of the current run: entries next_word .. last_word - 1
    integer next_word = 0, last_word = 0;

    // one clock; `seen` takes `cond` as passed, so only for a ready that depends on registers
    // alone (s_axis_tready): a ready that follows this clock's valid (awready, arready) must be
    // sampled after a delay, as the AXI4-Lite tasks do inline
    task edge_sampling(input cond);
        begin
            #1 seen = cond;
            rise();
        end
    endtask

    // a rising and a falling clock edge; a trace word handed over on the rising one (tvalid and
    // tready high before it) must be the next expected one
    task rise;
        begin
            if (m_tvalid === 1'b1 && m_tready === 1'b1 && !discard) begin
                if (next_word >= last_word) begin
                    $display("mismatch: a trace word beyond the expected ones: %h", m_tdata);
                    fail();
                end
                if (m_tdata !== mem[next_word][STREAM_BITS-1:0] || m_tlast !== mem[next_word][ARG]) begin
                    $display("mismatch: trace word %0d: %h last %b, expected %h last %b",
                             passed, m_tdata, m_tlast, mem[next_word][STREAM_BITS-1:0],
                             mem[next_word][ARG]);
                    fail();
                end
                passed = passed + 1;
                next_word = next_word + 1;
            end
            // the load port takes nothing while the accelerator is busy (docs/accelerator.md)
            if (busy === 1'b1 && s_tready === 1'b1) begin
                $display("mismatch: the load port ready while busy");
                fail();
            end
            clock = 1;
            #1 clock = 0;
            // no op may hang the bench: an AXI4-Lite answer or a STATUS that never comes
            op_clocks = op_clocks + 1;
            if (op_clocks > LIMIT) begin
                $display("mismatch: entry %0d not done within %0d clocks", k, LIMIT);
                fail();
            end
        end
    endtask

    task fail;
        begin
            $display("bit-exact: %0d/%0d", passed, CASES);
            $fatal(1);
        end
    endtask

    task check_response(input [1:0] resp);
        begin
            if (resp !== 2'b00) begin
                $display("mismatch: AXI4-Lite response %b, expected OKAY", resp);
                fail();
            end
        end
    endtask

    task axi_write(input [AXIL_ADDR_BITS-1:0] a, input [AXIL_DATA_BITS-1:0] d);
        begin
            awaddr = a;
            wdata = d;
            awvalid = 1;
            wvalid = 1;
            seen = 0;
            while (!seen) begin
                #1 seen = awready & wready;
                rise();
            end
            awvalid = 0;
            wvalid = 0;
            bready = 1;
            seen = 0;
            while (!seen) begin
                #1 seen = bvalid;
                if (seen) check_response(bresp);
                rise();
            end
            bready = 0;
        end
    endtask

    task axi_read(input [AXIL_ADDR_BITS-1:0] a);
        begin
            araddr = a;
            arvalid = 1;
            seen = 0;
            while (!seen) begin
                #1 seen = arready;
                rise();
            end
            arvalid = 0;
            rready = 1;
            seen = 0;
            while (!seen) begin
                #1 seen = rvalid;
                if (seen) begin
                    got = rdata;
                    check_response(rresp);
                end
                rise();
            end
            rready = 0;
        end
    endtask

`ifdef GRIP_VCD
    // the dump opens at the first start: the runs and the reads after them, not the
    // configuration and the load stream before (the host's DMA, which no run's clock counts)
    reg [8*4096-1:0] vcd_file;
    reg dumping = 0;
    task open_dump;
        if (!dumping && $value$plusargs("VCD=%s", vcd_file)) begin
            $dumpfile(vcd_file);
            $dumpvars(0, dut);
            dumping = 1;
        end
    endtask
`endif

    initial begin
        read_bench_args();
        $readmemh(VECTORS, mem, 0, WORDS - 1);
        passed = 0;
        // a first clock, so that every simulator starts from settled outputs
        #1 rise();
        k = 0;
        while (k < WORDS) begin
            e = mem[k];
            op_clocks = 0;
            case (e[OP +: 8])
                8'd1: axi_write(e[ARG +: AXIL_ADDR_BITS], e[AXIL_DATA_BITS-1:0]);
                8'd2: begin
                    s_tdata = e[STREAM_BITS-1:0];
                    s_tvalid = 1;
                    seen = 0;
                    while (!seen) edge_sampling(s_tready);
                    s_tvalid = 0;
                end
                8'd3: begin
                    last_word = k + 1;
                    while (last_word < WORDS && mem[last_word][OP +: 8] == 8'd4)
                        last_word = last_word + 1;
                    next_word = k + 1;
`ifdef GRIP_VCD
                    open_dump();
`endif
                    axi_write(CONTROL, e[AXIL_DATA_BITS-1:0]);
                    clocks = 0;
                    while (next_word < last_word) begin
                        lfsr = {1'b0, lfsr[15:1]} ^ (lfsr[0] ? 16'hB400 : 16'h0000);
                        m_tready = lfsr[0] | lfsr[1];
                        #1 rise();
                        clocks = clocks + 1;
                        if (clocks > LIMIT) begin
                            $display("mismatch: no trace word within %0d clocks", LIMIT);
                            fail();
                        end
                    end
                    m_tready = 0;
                    k = last_word - 1;
                end
                8'd5: begin
                    m_tready = 1;
                    got = 0;
                    while (got[1] !== 1'b1) axi_read(STATUS);
                    axi_read(CYCLES);
                    cycles = cycles + got;
                end
                8'd6: begin
                    axi_read(e[ARG +: AXIL_ADDR_BITS]);
                    if (got !== e[AXIL_DATA_BITS-1:0]) begin
                        $display("mismatch: register at 0x%h = %h, expected %h", e[ARG +: AXIL_ADDR_BITS], got,
                                 e[AXIL_DATA_BITS-1:0]);
                        fail();
                    end
                    passed = passed + 1;
                end
                8'd7: begin
                    axi_read(e[ARG +: AXIL_ADDR_BITS]);
                    $display("read %h %h", e[ARG +: AXIL_ADDR_BITS], got);
                end
                8'd8: begin
                    discard = 1;
                    repeat (e[ARG +: 32]) begin
                        lfsr = {1'b0, lfsr[15:1]} ^ (lfsr[0] ? 16'hB400 : 16'h0000);
                        m_tready = lfsr[0] | lfsr[1];
                        #1 rise();
                    end
                    m_tready = 0;
                    discard = 0;
                end
                8'd9: begin
                    discard = 1;
                    m_tready = 1;
                    axi_write(CONTROL, 32'h4);
                    got = 1;
                    while (got[0] !== 1'b0) axi_read(STATUS);
                    m_tready = 0;
                    discard = 0;
                end
                8'd10: begin
                    discard = 1;
                    m_tready = 1;
                    aresetn = 0;
                    repeat (e[ARG +: 32]) begin
                        #1 if ({awready, wready, bvalid, arready, rvalid, s_tready, m_tvalid}
                               !== 7'b0) begin
                            $display("mismatch: an AXI channel valid or ready in reset: %b",
                                     {awready, wready, bvalid, arready, rvalid, s_tready,
                                      m_tvalid});
                            fail();
                        end
                        rise();
                    end
                    aresetn = 1;
                    // the first clock after it: the accelerator's registered reset still holds
                    // every channel (checked as above)
                    #1 if ({awready, wready, bvalid, arready, rvalid, s_tready, m_tvalid} !== 7'b0)
                    begin
                        $display("mismatch: an AXI channel valid or ready in the clock after reset");
                        fail();
                    end
                    rise();
                    got = 1;
                    while (got[0] !== 1'b0) axi_read(STATUS);
                    m_tready = 0;
                    discard = 0;
                end
                default: begin
                    $display("mismatch: unknown op %0d in entry %0d", e[OP +: 8], k);
                    fail();
                end
            endcase
            k = k + 1;
        end
        $display("cycles: %0d", cycles);
        $display("compared: %0d cases, %0d words", passed, k);
        $display("bit-exact: %0d/%0d", passed, CASES);
        $finish;
    end
endmodule
