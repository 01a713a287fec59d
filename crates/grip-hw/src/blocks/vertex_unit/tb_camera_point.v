// Test bench of the vertex camera-point stage (grip_camera_point, emitted by grip-hw).
// Reads VECTORS ($readmemh, one 576-bit word per vertex, eighteen 32-bit slots from the least
// significant, two's complement: vx, vy, vz (VERTEX_BITS), r00..r22 (TRIG_BITS), tx, ty, tz
// (TRANSLATION_BITS) and the expected px, py, pz (POINT_BITS)). One vertex enters per clock;
// its camera point is checked LATENCY clocks later. Stops at the first mismatch with $fatal;
// prints "cycles: C" (clocks from the first vertex to the last point) and
// "compared: C cases, W words" (counted) and "bit-exact: K/N".
`timescale 1ns/1ps
module tb_camera_point;
    // the formats' widths (grip_model::fixed and the stage's, passed by the harness): vertex
    // coordinates, Q2.16 entries, translations, camera points
    parameter VERTEX_BITS = 20;
    parameter TRIG_BITS = 18;
    parameter TRANSLATION_BITS = 25;
    parameter POINT_BITS = 26;
    parameter LATENCY = 3;
    // entries the vector memory holds (the harness rounds WORDS up to a power of two, so that one
    // build serves many vector files)
    parameter DEPTH = 1;
    // the harness's run-time arguments +CASES, +WORDS and +VECTORS
    `include "grip_bench.vh"

    reg clock = 0;
    reg [VERTEX_BITS-1:0] vx = 0, vy = 0, vz = 0;
    reg [TRIG_BITS-1:0] r00 = 0, r01 = 0, r02 = 0, r10 = 0, r11 = 0, r12 = 0, r20 = 0, r21 = 0, r22 = 0;
    reg [TRANSLATION_BITS-1:0] tx = 0, ty = 0, tz = 0;
    wire [POINT_BITS-1:0] px, py, pz;

    grip_camera_point dut (
        .clock(clock), .vx(vx), .vy(vy), .vz(vz),
        // the rotation bus (blocks/pose_unit/bus.rs): a port per entry, named by its path
        .rotation$r00(r00), .rotation$r01(r01), .rotation$r02(r02),
        .rotation$r10(r10), .rotation$r11(r11), .rotation$r12(r12),
        .rotation$r20(r20), .rotation$r21(r21), .rotation$r22(r22),
        .tx(tx), .ty(ty), .tz(tz), .px(px), .py(py), .pz(pz)
    );

    reg [575:0] mem [0:DEPTH - 1];
    reg [575:0] w, e;
    integer k, c;

    initial begin
        read_bench_args();
        $readmemh(VECTORS, mem, 0, WORDS - 1);
        c = 0;
        for (k = 0; k < CASES + LATENCY - 1; k = k + 1) begin
            if (k < CASES) begin
                w = mem[k];
                vx = w[0 +: VERTEX_BITS]; vy = w[32 +: VERTEX_BITS]; vz = w[64 +: VERTEX_BITS];
                r00 = w[96 +: TRIG_BITS]; r01 = w[128 +: TRIG_BITS]; r02 = w[160 +: TRIG_BITS];
                r10 = w[192 +: TRIG_BITS]; r11 = w[224 +: TRIG_BITS]; r12 = w[256 +: TRIG_BITS];
                r20 = w[288 +: TRIG_BITS]; r21 = w[320 +: TRIG_BITS]; r22 = w[352 +: TRIG_BITS];
                tx = w[384 +: TRANSLATION_BITS]; ty = w[416 +: TRANSLATION_BITS];
                tz = w[448 +: TRANSLATION_BITS];
            end
            #1 clock = 1;
            #1 clock = 0;
            // vertex c is sampled at edge c and its point registered at edge c + LATENCY - 1
            if (k >= LATENCY - 1) begin
                e = mem[c];
                if (px !== e[480 +: POINT_BITS] || py !== e[512 +: POINT_BITS]
                    || pz !== e[544 +: POINT_BITS]) begin
                    $display("mismatch: vertex %0d: %h %h %h, expected %h %h %h", c, px, py, pz,
                             e[480 +: POINT_BITS], e[512 +: POINT_BITS], e[544 +: POINT_BITS]);
                    $display("bit-exact: %0d/%0d", c, CASES);
                    $fatal(1);
                end
                c = c + 1;
            end
        end
        $display("cycles: %0d", CASES + LATENCY - 1);
        $display("compared: %0d cases, %0d words", c, c);
        $display("bit-exact: %0d/%0d", c, CASES);
        $finish;
    end
endmodule
