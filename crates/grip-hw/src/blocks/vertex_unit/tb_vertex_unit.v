// Test bench of the vertex unit (grip_vertex_unit, emitted by grip-hw).
// Reads VECTORS ($readmemh, 384-bit words of twelve 32-bit slots, slot 0 least significant): per
// case a camera word {fx, fy, cx, cy, u0, v0, N}, a pose word {r00..r22 (TRIG_BITS), tx, ty, tz
// (TRANSLATION_BITS)}, then N vertex words {vx, vy, vz (VERTEX_BITS), x, y (SUBPIXEL_BITS), w (25-bit), z (26-bit),
// visible}. Per case the vertices stream in one per clock; the k-th output must appear exactly
// LATENCY clocks after the k-th input and equal the expected screen vertex in every field. Stops at
// the first mismatch with $fatal; prints "cycles: C" (N + LATENCY per case, summed) and
// "compared: C cases, W words"
// (counted) and "bit-exact: K/N".
`timescale 1ns/1ps
module tb_vertex_unit;
    parameter LATENCY = 19;
    // the formats' widths (grip_model::fixed, passed by the harness): vertex coordinates, Q2.16
    // entries, translations, window coordinates
    parameter VERTEX_BITS = 20;
    parameter TRIG_BITS = 18;
    parameter TRANSLATION_BITS = 25;
    parameter SUBPIXEL_BITS = 16;
    // entries the vector memory holds (the harness rounds WORDS up to a power of two, so that one
    // build serves many vector files)
    parameter DEPTH = 1;
    // the harness's run-time arguments +CASES, +WORDS and +VECTORS
    `include "grip_bench.vh"

    reg clock = 0;
    reg in_valid = 0;
    reg [VERTEX_BITS-1:0] vx = 0, vy = 0, vz = 0;
    reg [TRIG_BITS-1:0] r00 = 0, r01 = 0, r02 = 0, r10 = 0, r11 = 0, r12 = 0, r20 = 0, r21 = 0, r22 = 0;
    reg [TRANSLATION_BITS-1:0] tx = 0, ty = 0, tz = 0;
    reg [20:0] fx = 0, fy = 0;
    reg [21:0] cx = 0, cy = 0;
    reg [12:0] u0 = 0, v0 = 0;
    wire out_valid, visible;
    wire [SUBPIXEL_BITS-1:0] x, y;
    wire [24:0] w;
    wire [25:0] z;

    grip_vertex_unit dut (
        .clock(clock), .in_valid(in_valid), .vx(vx), .vy(vy), .vz(vz),
        // the rotation bus (blocks/pose_unit/bus.rs): a port per entry, named by its path
        .rotation$r00(r00), .rotation$r01(r01), .rotation$r02(r02),
        .rotation$r10(r10), .rotation$r11(r11), .rotation$r12(r12),
        .rotation$r20(r20), .rotation$r21(r21), .rotation$r22(r22),
        .tx(tx), .ty(ty), .tz(tz),
        .fx(fx), .fy(fy), .cx(cx), .cy(cy), .u0(u0), .v0(v0),
        .out_valid(out_valid), .x(x), .y(y), .w(w), .z(z), .visible(visible)
    );

    reg [383:0] mem [0:DEPTH - 1];
    reg [383:0] h, e;
    integer c, k, n, base, got, clk;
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
            fx = h[20:0]; fy = h[52:32]; cx = h[85:64]; cy = h[117:96];
            u0 = h[140:128]; v0 = h[172:160];
            n = h[223:192];
            h = mem[base + 1];
            r00 = h[0 +: TRIG_BITS]; r01 = h[32 +: TRIG_BITS]; r02 = h[64 +: TRIG_BITS];
            r10 = h[96 +: TRIG_BITS]; r11 = h[128 +: TRIG_BITS]; r12 = h[160 +: TRIG_BITS];
            r20 = h[192 +: TRIG_BITS]; r21 = h[224 +: TRIG_BITS]; r22 = h[256 +: TRIG_BITS];
            tx = h[288 +: TRANSLATION_BITS]; ty = h[320 +: TRANSLATION_BITS];
            tz = h[352 +: TRANSLATION_BITS];
            got = 0;
            for (clk = 0; clk < n + LATENCY + 2; clk = clk + 1) begin
                if (clk < n) begin
                    e = mem[base + 2 + clk];
                    vx = e[0 +: VERTEX_BITS]; vy = e[32 +: VERTEX_BITS]; vz = e[64 +: VERTEX_BITS];
                    in_valid = 1;
                end else begin
                    in_valid = 0;
                end
                tick();
                if (out_valid === 1'b1) begin
                    e = mem[base + 2 + got];
                    if (got >= n || clk + 1 != got + LATENCY || x !== e[96 +: SUBPIXEL_BITS] || y !== e[128 +: SUBPIXEL_BITS]
                        || w !== e[184:160] || z !== e[217:192] || visible !== e[224]) begin
                        $display("mismatch: case %0d vertex %0d at clock %0d: x %h y %h w %h z %h visible %b, expected %h %h %h %h %b",
                                 c, got, clk + 1, x, y, w, z, visible,
                                 e[96 +: SUBPIXEL_BITS], e[128 +: SUBPIXEL_BITS], e[184:160], e[217:192], e[224]);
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
            base = base + 2 + n;
        end
        $display("cycles: %0d", cycles);
        $display("compared: %0d cases, %0d words", c, base);
        $display("bit-exact: %0d/%0d", c, CASES);
        $finish;
    end
endmodule
