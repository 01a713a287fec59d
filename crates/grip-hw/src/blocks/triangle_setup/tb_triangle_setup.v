// Test bench of the triangle setup unit (grip_triangle_setup, emitted by grip-hw).
// Reads VECTORS ($readmemh, 1024-bit words of 32-bit slots, slot 0 least significant): per case
// a header {N, size, cull}, then per triangle an input word {x0, y0, w0, ok0, x1, y1, w1, ok1,
// x2, y2, w2, ok2} and an expected word {status, d[31:0], d[33:32], (xa, ya, dx, dy, bias) for
// edges 0..2, wa, wb, wc, i_lo, i_hi, j_lo, j_hi}. Triangles stream in one per clock; the k-th
// output must appear exactly LATENCY clocks after the k-th input with the expected status and,
// for a drawn triangle, every setup word. Stops at the first mismatch with $fatal; prints
// "cycles: C" (N + LATENCY per case, summed) and "compared: C cases, W words"
// (counted) and "bit-exact: K/N".
`timescale 1ns/1ps
module tb_triangle_setup;
    // the formats' widths (grip_model::fixed, passed by the harness)
    parameter SUBPIXEL_BITS = 16;
    parameter EDGE_DELTA_BITS = 17;
    parameter AREA_BITS = 34;
    parameter RECIP_BITS = 25;
    parameter PIXEL_BITS = 10;
    parameter FRAME_SIDE_BITS = 11;
    parameter LATENCY = 4;
    // entries the vector memory holds (the harness rounds WORDS up to a power of two, so that one
    // build serves many vector files)
    parameter DEPTH = 1;
    // the harness's run-time arguments +CASES, +WORDS and +VECTORS
    `include "grip_bench.vh"

    reg clock = 0;
    reg in_valid = 0;
    reg [SUBPIXEL_BITS-1:0] x0 = 0, y0 = 0, x1 = 0, y1 = 0, x2 = 0, y2 = 0;
    reg [RECIP_BITS-1:0] w0 = 0, w1 = 0, w2 = 0;
    reg ok0 = 0, ok1 = 0, ok2 = 0;
    reg cull = 0;
    reg [FRAME_SIDE_BITS-1:0] size = 0;
    wire out_valid;
    wire [2:0] status;
    wire [AREA_BITS-1:0] d;
    wire [SUBPIXEL_BITS-1:0] e0_xa, e0_ya, e1_xa, e1_ya, e2_xa, e2_ya;
    wire [EDGE_DELTA_BITS-1:0] e0_dx, e0_dy, e1_dx, e1_dy, e2_dx, e2_dy;
    wire e0_bias, e1_bias, e2_bias;
    wire [RECIP_BITS-1:0] wa, wb, wc;
    wire [PIXEL_BITS-1:0] i_lo, i_hi, j_lo, j_hi;

    grip_triangle_setup dut (
        .clock(clock), .in_valid(in_valid),
        .x0(x0), .y0(y0), .w0(w0), .ok0(ok0), .x1(x1), .y1(y1), .w1(w1), .ok1(ok1),
        .x2(x2), .y2(y2), .w2(w2), .ok2(ok2), .cull(cull), .size(size),
        .out_valid(out_valid), .status(status), .setup$d(d),
        // the setup bus (blocks/triangle_setup/bus.rs): a port per signal, named by its path
        .setup$e0$xa(e0_xa), .setup$e0$ya(e0_ya), .setup$e0$dx(e0_dx),
        .setup$e0$dy(e0_dy), .setup$e0$bias(e0_bias),
        .setup$e1$xa(e1_xa), .setup$e1$ya(e1_ya), .setup$e1$dx(e1_dx),
        .setup$e1$dy(e1_dy), .setup$e1$bias(e1_bias),
        .setup$e2$xa(e2_xa), .setup$e2$ya(e2_ya), .setup$e2$dx(e2_dx),
        .setup$e2$dy(e2_dy), .setup$e2$bias(e2_bias),
        .setup$wa(wa), .setup$wb(wb), .setup$wc(wc),
        .setup$i_lo(i_lo), .setup$i_hi(i_hi), .setup$j_lo(j_lo),
        .setup$j_hi(j_hi)
    );

    reg [1023:0] mem [0:DEPTH - 1];
    reg [1023:0] h, e;
    reg bad;
    integer c, n, base, got, clk;
    integer cycles = 0;

    task tick;
        begin
            #1 clock = 1;
            #1 clock = 0;
        end
    endtask

    task fail;
        begin
            $display("bit-exact: %0d/%0d", c, CASES);
            $fatal(1);
        end
    endtask

    initial begin
        read_bench_args();
        $readmemh(VECTORS, mem, 0, WORDS - 1);
        base = 0;
        for (c = 0; c < CASES; c = c + 1) begin
            h = mem[base];
            n = h[31:0];
            size = h[32 +: FRAME_SIDE_BITS];
            cull = h[64];
            got = 0;
            for (clk = 0; clk < n + LATENCY + 2; clk = clk + 1) begin
                if (clk < n) begin
                    e = mem[base + 1 + 2 * clk];
                    x0 = e[0 +: SUBPIXEL_BITS]; y0 = e[32 +: SUBPIXEL_BITS];
                    w0 = e[64 +: RECIP_BITS]; ok0 = e[96];
                    x1 = e[128 +: SUBPIXEL_BITS]; y1 = e[160 +: SUBPIXEL_BITS];
                    w1 = e[192 +: RECIP_BITS]; ok1 = e[224];
                    x2 = e[256 +: SUBPIXEL_BITS]; y2 = e[288 +: SUBPIXEL_BITS];
                    w2 = e[320 +: RECIP_BITS]; ok2 = e[352];
                    in_valid = 1;
                end else begin
                    in_valid = 0;
                end
                tick();
                if (out_valid === 1'b1) begin
                    e = mem[base + 2 + 2 * got];
                    bad = got >= n || clk + 1 != got + LATENCY || status !== e[2:0];
                    if (!bad && status == 3'd0) begin
                        bad = d !== e[32 +: AREA_BITS]
                            || e0_xa !== e[96 +: SUBPIXEL_BITS] || e0_ya !== e[128 +: SUBPIXEL_BITS]
                            || e0_dx !== e[160 +: EDGE_DELTA_BITS]
                            || e0_dy !== e[192 +: EDGE_DELTA_BITS] || e0_bias !== e[224]
                            || e1_xa !== e[256 +: SUBPIXEL_BITS] || e1_ya !== e[288 +: SUBPIXEL_BITS]
                            || e1_dx !== e[320 +: EDGE_DELTA_BITS]
                            || e1_dy !== e[352 +: EDGE_DELTA_BITS] || e1_bias !== e[384]
                            || e2_xa !== e[416 +: SUBPIXEL_BITS] || e2_ya !== e[448 +: SUBPIXEL_BITS]
                            || e2_dx !== e[480 +: EDGE_DELTA_BITS]
                            || e2_dy !== e[512 +: EDGE_DELTA_BITS] || e2_bias !== e[544]
                            || wa !== e[576 +: RECIP_BITS] || wb !== e[608 +: RECIP_BITS]
                            || wc !== e[640 +: RECIP_BITS]
                            || i_lo !== e[672 +: PIXEL_BITS] || i_hi !== e[704 +: PIXEL_BITS]
                            || j_lo !== e[736 +: PIXEL_BITS] || j_hi !== e[768 +: PIXEL_BITS];
                    end
                    if (bad) begin
                        $display("mismatch: case %0d triangle %0d at clock %0d: status %0d d %h box %0d..%0d x %0d..%0d, expected status %0d d %h box %0d..%0d x %0d..%0d",
                                 c, got, clk + 1, status, d, i_lo, i_hi, j_lo, j_hi,
                                 e[2:0], e[32 +: AREA_BITS], e[672 +: PIXEL_BITS], e[704 +: PIXEL_BITS],
                                 e[736 +: PIXEL_BITS], e[768 +: PIXEL_BITS]);
                        fail();
                    end
                    got = got + 1;
                end
            end
            if (got != n) begin
                $display("mismatch: case %0d: %0d outputs, expected %0d", c, got, n);
                fail();
            end
            cycles = cycles + n + LATENCY;
            base = base + 1 + 2 * n;
        end
        $display("cycles: %0d", cycles);
        $display("compared: %0d cases, %0d words", c, base);
        $display("bit-exact: %0d/%0d", c, CASES);
        $finish;
    end
endmodule
