// The accelerator's block-design wrapper (grip_accelerator_bd, as `grip build` ships it) under a
// host program that arrives one command at a time on standard input, so that the host driver
// (grip-host's Driver over accelerator/host_bench.rs) runs against the RTL as it does on the
// board. The load stream's DMA is a stream source (one word per command); the trace stream's
// is a sink that always takes (the driver runs without the trace).
// A command is one line of three hex fields, "op arg data" (data up to 256 bits); every command
// is answered by one line "= value resp clocks" (hex; clocks counts every rising edge so far):
//   1 AXI4-Lite write: arg = offset, data = value                  -> value 0, resp = BRESP
//   2 AXI4-Lite read: arg = offset                                  -> value = RDATA, resp = RRESP
//   3 load-stream word: data = the word, arg = clocks to wait for tready -> value 1 taken, 0 not
//     (the word is withdrawn: the stall the driver must report)
//   4 arg clocks idle                                               -> value 0
//   0 end of the program (and end of input): $finish, no answer
// An AXI4-Lite handshake that does not come within AXIL_LIMIT clocks is answered "hang".
`timescale 1ns/1ps
module tb_host;
    // the harness passes DEPTH to every bench; this one has no vector memory
    parameter DEPTH = 1;
    parameter AXIL_LIMIT = 100000;
    // the AXI ports' widths (passed by the harness)
    parameter AXIL_ADDR_BITS = 8;
    parameter AXIL_DATA_BITS = 32;
    parameter STREAM_BITS = 256;

    reg clock = 0;
    reg aresetn = 1;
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
    reg m_tready = 1;
    wire awready, wready, bvalid, arready, rvalid, s_tready, m_tvalid, m_tlast, busy;
    wire [1:0] bresp, rresp;
    wire [AXIL_DATA_BITS-1:0] rdata;
    wire [STREAM_BITS-1:0] m_tdata;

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

    reg [63:0] clocks = 0;
    reg [31:0] op, arg;
    reg [STREAM_BITS-1:0] data;
    reg [AXIL_DATA_BITS-1:0] value;
    reg [1:0] resp;
    reg seen, hung;
    reg running = 1;
    integer fd, n, waited;

    task rise;
        begin
            clock = 1;
            #1 clock = 0;
            clocks = clocks + 1;
        end
    endtask

    // wait (one clock at a time) for a handshake whose ready or valid follows this clock's
    // inputs: sampled after a delay, as tb_accelerator.v does
    task axi_write(input [AXIL_ADDR_BITS-1:0] a, input [AXIL_DATA_BITS-1:0] d);
        begin
            awaddr = a;
            wdata = d;
            awvalid = 1;
            wvalid = 1;
            seen = 0;
            waited = 0;
            while (!seen && !hung) begin
                #1 seen = awready & wready;
                rise();
                waited = waited + 1;
                if (waited > AXIL_LIMIT) hung = 1;
            end
            awvalid = 0;
            wvalid = 0;
            bready = 1;
            seen = 0;
            while (!seen && !hung) begin
                #1 seen = bvalid;
                if (seen) resp = bresp;
                rise();
                waited = waited + 1;
                if (waited > AXIL_LIMIT) hung = 1;
            end
            bready = 0;
        end
    endtask

    task axi_read(input [AXIL_ADDR_BITS-1:0] a);
        begin
            araddr = a;
            arvalid = 1;
            seen = 0;
            waited = 0;
            while (!seen && !hung) begin
                #1 seen = arready;
                rise();
                waited = waited + 1;
                if (waited > AXIL_LIMIT) hung = 1;
            end
            arvalid = 0;
            rready = 1;
            seen = 0;
            while (!seen && !hung) begin
                #1 seen = rvalid;
                if (seen) begin
                    value = rdata;
                    resp = rresp;
                end
                rise();
                waited = waited + 1;
                if (waited > AXIL_LIMIT) hung = 1;
            end
            rready = 0;
        end
    endtask

    initial begin
        fd = $fopen("/dev/stdin", "r");
        // a first clock, so that every simulator starts from settled outputs
        #1 rise();
        while (running) begin
            // no whitespace after the last field: scanf would wait for the next line
            n = $fscanf(fd, "%h %h %h", op, arg, data);
            if (n != 3) op = 0;
            value = 0;
            resp = 0;
            hung = 0;
            case (op)
                1: axi_write(arg[AXIL_ADDR_BITS-1:0], data[AXIL_DATA_BITS-1:0]);
                2: axi_read(arg[AXIL_ADDR_BITS-1:0]);
                3: begin
                    s_tdata = data;
                    s_tvalid = 1;
                    seen = 0;
                    waited = 0;
                    while (!seen && waited <= arg) begin
                        #1 seen = s_tready;
                        rise();
                        waited = waited + 1;
                    end
                    s_tvalid = 0;
                    value = {31'b0, seen};
                end
                4: repeat (arg) #1 rise();
                0: running = 0;
                default: hung = 1;
            endcase
            if (hung) $display("hang");
            else if (running) $display("= %h %h %h", value, resp, clocks);
            $fflush();
        end
        $finish;
    end
endmodule
