// Test bench of the traversal and depth unit (grip_traversal, emitted by grip-hw).
// Reads VECTORS ($readmemh, 1024-bit words of 32-bit slots, slot 0 least significant): per case
// a header {T, F, busy clocks}, T setup words {d[31:0], d[33:32], (xa, ya, dx, dy, bias) for
// edges 0..2, wa, wb, wc, i_lo, i_hi, j_lo, j_hi, walk clocks}, then the F expected fragments
// {i, j, depth} in order. Per triangle: clocks until `ready`, then the setup on the inputs with
// one `start` clock; after the last, clocks until `idle` and DRAIN more to empty the divider.
// Every fragment must equal the next expected one, their count must be F and the clocks from the
// first start to idle the expected count. Stops at the first mismatch with $fatal; prints "cycles: C" and "compared: C cases, W words"
// (counted) and "bit-exact: K/N".
`timescale 1ns/1ps
module tb_traversal;
    // the formats' widths (grip_model::fixed, passed by the harness)
    parameter SUBPIXEL_BITS = 16;
    parameter EDGE_DELTA_BITS = 17;
    parameter AREA_BITS = 34;
    parameter RECIP_BITS = 25;
    parameter PIXEL_BITS = 10;
    parameter DEPTH_BITS = 16;
    parameter DRAIN = 10;
    // entries the vector memory holds (the harness rounds WORDS up to a power of two, so that one
    // build serves many vector files)
    parameter DEPTH = 1;
    // the harness's run-time arguments +CASES, +WORDS and +VECTORS
    `include "grip_bench.vh"

    reg clock = 0;
    reg start = 0;
    reg [AREA_BITS-1:0] d = 0;
    reg [SUBPIXEL_BITS-1:0] e0_xa = 0, e0_ya = 0, e1_xa = 0, e1_ya = 0, e2_xa = 0, e2_ya = 0;
    reg [EDGE_DELTA_BITS-1:0] e0_dx = 0, e0_dy = 0, e1_dx = 0, e1_dy = 0, e2_dx = 0, e2_dy = 0;
    reg e0_bias = 0, e1_bias = 0, e2_bias = 0;
    reg [RECIP_BITS-1:0] wa = 0, wb = 0, wc = 0;
    reg [PIXEL_BITS-1:0] i_lo = 0, i_hi = 0, j_lo = 0, j_hi = 0;
    wire ready, idle, frag_valid;
    wire [PIXEL_BITS-1:0] frag_i, frag_j;
    wire [DEPTH_BITS-1:0] frag_depth;

    grip_traversal dut (
        .clock(clock), .reset(1'b0), .start(start), .setup$d(d),
        // the setup bus (blocks/triangle_setup/bus.rs): a port per signal, named by its path
        .setup$e0$xa(e0_xa), .setup$e0$ya(e0_ya), .setup$e0$dx(e0_dx),
        .setup$e0$dy(e0_dy), .setup$e0$bias(e0_bias),
        .setup$e1$xa(e1_xa), .setup$e1$ya(e1_ya), .setup$e1$dx(e1_dx),
        .setup$e1$dy(e1_dy), .setup$e1$bias(e1_bias),
        .setup$e2$xa(e2_xa), .setup$e2$ya(e2_ya), .setup$e2$dx(e2_dx),
        .setup$e2$dy(e2_dy), .setup$e2$bias(e2_bias),
        .setup$wa(wa), .setup$wb(wb), .setup$wc(wc),
        .setup$i_lo(i_lo), .setup$i_hi(i_hi), .setup$j_lo(j_lo),
        .setup$j_hi(j_hi),
        .ready(ready), .idle(idle), .frag_valid(frag_valid), .frag_i(frag_i), .frag_j(frag_j),
        .frag_depth(frag_depth)
    );

    reg [1023:0] mem [0:DEPTH - 1];
    reg [1023:0] h, e;
    integer c, t, nt, nf, base, got, busy, want_busy, k, limit;
    integer cycles = 0;

    task fail;
        begin
            $display("bit-exact: %0d/%0d", c, CASES);
            $fatal(1);
        end
    endtask

    // one clock, then take a fragment if there is one
    task tick;
        begin
            #1 clock = 1;
            #1 clock = 0;
            if (frag_valid === 1'b1) begin
                e = mem[base + 1 + nt + got];
                if (got >= nf || frag_i !== e[0 +: PIXEL_BITS] || frag_j !== e[32 +: PIXEL_BITS]
                    || frag_depth !== e[64 +: DEPTH_BITS]) begin
                    $display("mismatch: case %0d fragment %0d: (%0d, %0d) depth %0d, expected (%0d, %0d) %0d",
                             c, got, frag_i, frag_j, frag_depth, e[0 +: PIXEL_BITS], e[32 +: PIXEL_BITS],
                             e[64 +: DEPTH_BITS]);
                    fail();
                end
                got = got + 1;
            end
        end
    endtask

    initial begin
        read_bench_args();
        $readmemh(VECTORS, mem, 0, WORDS - 1);
        base = 0;
        got = 0;
        nt = 0;
        // one clock first: every simulator has then evaluated `ready` (Icarus may not at time 0)
        tick();
        for (c = 0; c < CASES; c = c + 1) begin
            h = mem[base];
            nt = h[31:0];
            nf = h[63:32];
            want_busy = h[95:64];
            got = 0;
            busy = 0;
            for (t = 0; t < nt; t = t + 1) begin
                h = mem[base + 1 + t];
                d = h[0 +: AREA_BITS];
                e0_xa = h[64 +: SUBPIXEL_BITS]; e0_ya = h[96 +: SUBPIXEL_BITS];
                e0_dx = h[128 +: EDGE_DELTA_BITS]; e0_dy = h[160 +: EDGE_DELTA_BITS];
                e0_bias = h[192];
                e1_xa = h[224 +: SUBPIXEL_BITS]; e1_ya = h[256 +: SUBPIXEL_BITS];
                e1_dx = h[288 +: EDGE_DELTA_BITS]; e1_dy = h[320 +: EDGE_DELTA_BITS];
                e1_bias = h[352];
                e2_xa = h[384 +: SUBPIXEL_BITS]; e2_ya = h[416 +: SUBPIXEL_BITS];
                e2_dx = h[448 +: EDGE_DELTA_BITS]; e2_dy = h[480 +: EDGE_DELTA_BITS];
                e2_bias = h[512];
                wa = h[544 +: RECIP_BITS]; wb = h[576 +: RECIP_BITS]; wc = h[608 +: RECIP_BITS];
                i_lo = h[640 +: PIXEL_BITS]; i_hi = h[672 +: PIXEL_BITS];
                j_lo = h[704 +: PIXEL_BITS]; j_hi = h[736 +: PIXEL_BITS];
                limit = 2 * want_busy + 100;
                while (ready !== 1'b1 && busy < limit) begin
                    tick();
                    busy = busy + 1;
                end
                start = 1;
                tick();
                start = 0;
                busy = busy + 1;
            end
            while (idle !== 1'b1 && busy < 2 * want_busy + 100) begin
                tick();
                busy = busy + 1;
            end
            for (k = 0; k < DRAIN; k = k + 1) tick();
            cycles = cycles + busy;
            if (got != nf || busy != want_busy) begin
                $display("mismatch: case %0d: %0d fragments in %0d clocks, expected %0d in %0d",
                         c, got, busy, nf, want_busy);
                fail();
            end
            base = base + 1 + nt + nf;
        end
        $display("cycles: %0d", cycles);
        $display("compared: %0d cases, %0d words", c, base);
        $display("bit-exact: %0d/%0d", c, CASES);
        $finish;
    end
endmodule
