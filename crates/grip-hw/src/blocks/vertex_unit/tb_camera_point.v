// Test bench of the vertex camera-point stage (grip_camera_point, emitted by grip-hw). VECTORS
// holds N records of 18 64-bit words: vx, vy, vz (VERTEX_BITS), r00..r22 (TRIG_BITS), tx, ty, tz (TRANSLATION_BITS),
// and the expected px, py, pz (26-bit), all two's complement. One vertex enters per clock; its
// camera point is checked LATENCY clocks later. Stops at the first mismatch with $fatal; prints
// "bit-exact: K/N".
`timescale 1ns/1ps
module tb_camera_point;
    parameter N = 1;
    parameter LATENCY = 3;
    // the formats' widths (grip_model::fixed, passed by the test): vertex coordinates, Q2.16
    // entries, translations
    parameter VERTEX_BITS = 20;
    parameter TRIG_BITS = 18;
    parameter TRANSLATION_BITS = 25;
    parameter VECTORS = "vectors.hex";

    reg clock = 0;
    reg [VERTEX_BITS-1:0] vx = 0, vy = 0, vz = 0;
    reg [TRIG_BITS-1:0] r00 = 0, r01 = 0, r02 = 0, r10 = 0, r11 = 0, r12 = 0, r20 = 0, r21 = 0, r22 = 0;
    reg [TRANSLATION_BITS-1:0] tx = 0, ty = 0, tz = 0;
    wire [25:0] px, py, pz;

    grip_camera_point dut (
        .clock(clock), .vx(vx), .vy(vy), .vz(vz),
        // the rotation bus (blocks/pose_unit/bus.rs): a port per entry, named by its path
        .rotation$r00(r00), .rotation$r01(r01), .rotation$r02(r02),
        .rotation$r10(r10), .rotation$r11(r11), .rotation$r12(r12),
        .rotation$r20(r20), .rotation$r21(r21), .rotation$r22(r22),
        .tx(tx), .ty(ty), .tz(tz), .px(px), .py(py), .pz(pz)
    );

    reg [63:0] mem [0:18 * N - 1];
    integer k, v, b;

    initial begin
        $readmemh(VECTORS, mem);
        for (k = 0; k < N + LATENCY; k = k + 1) begin
            if (k < N) begin
                b = 18 * k;
                vx = mem[b][VERTEX_BITS-1:0]; vy = mem[b + 1][VERTEX_BITS-1:0]; vz = mem[b + 2][VERTEX_BITS-1:0];
                r00 = mem[b + 3][TRIG_BITS-1:0]; r01 = mem[b + 4][TRIG_BITS-1:0]; r02 = mem[b + 5][TRIG_BITS-1:0];
                r10 = mem[b + 6][TRIG_BITS-1:0]; r11 = mem[b + 7][TRIG_BITS-1:0]; r12 = mem[b + 8][TRIG_BITS-1:0];
                r20 = mem[b + 9][TRIG_BITS-1:0]; r21 = mem[b + 10][TRIG_BITS-1:0]; r22 = mem[b + 11][TRIG_BITS-1:0];
                tx = mem[b + 12][TRANSLATION_BITS-1:0]; ty = mem[b + 13][TRANSLATION_BITS-1:0]; tz = mem[b + 14][TRANSLATION_BITS-1:0];
            end
            #1 clock = 1;
            #1 clock = 0;
            // vertex k is sampled at edge k and its point registered at edge k + LATENCY - 1
            v = k - (LATENCY - 1);
            if (v >= 0 && v < N) begin
                b = 18 * v;
                if (px !== mem[b + 15][25:0] || py !== mem[b + 16][25:0] || pz !== mem[b + 17][25:0]) begin
                    $display("mismatch: vertex %0d: %h %h %h, expected %h %h %h", v, px, py, pz,
                             mem[b + 15][25:0], mem[b + 16][25:0], mem[b + 17][25:0]);
                    $display("bit-exact: %0d/%0d", v, N);
                    $fatal(1);
                end
            end
        end
        $display("bit-exact: %0d/%0d", N, N);
        $finish;
    end
endmodule
