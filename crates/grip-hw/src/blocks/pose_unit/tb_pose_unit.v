// Test bench of the sequential pose-to-rotation unit (grip_pose_unit, emitted by grip-hw).
// Reads VECTORS ($readmemh, 384-bit words of 32-bit slots, slot 0 least significant): roll,
// pitch, yaw, then the nine expected entries of R row-major (TRIG_BITS-bit two's complement). Per case
// one `start` clock, then `busy` must fall exactly LATENCY clocks after the start clock with R on
// the outputs. Stops at the first mismatch with $fatal; prints "cycles: C" and "compared: C cases, W words"
// (counted) and "bit-exact: K/N".
`timescale 1ns/1ps
module tb_pose_unit;
    parameter LATENCY = 23;
    // the formats' widths (grip_model::fixed, passed by the harness): angles, Q2.16 entries
    parameter ANGLE_BITS = 16;
    parameter TRIG_BITS = 18;
    // entries the vector memory holds (the harness rounds WORDS up to a power of two, so that one
    // build serves many vector files)
    parameter DEPTH = 1;
    // the harness's run-time arguments +CASES, +WORDS and +VECTORS
    `include "grip_bench.vh"

    reg clock = 0;
    reg start = 0;
    reg [ANGLE_BITS-1:0] roll = 0, pitch = 0, yaw = 0;
    wire busy;
    wire [TRIG_BITS-1:0] r00, r01, r02, r10, r11, r12, r20, r21, r22;

    grip_pose_unit dut (
        .clock(clock), .reset(1'b0), .start(start), .roll(roll), .pitch(pitch), .yaw(yaw), .busy(busy),
        // the rotation bus (blocks/pose_unit/bus.rs): a port per entry, named by its path
        .rotation$r00(r00), .rotation$r01(r01), .rotation$r02(r02),
        .rotation$r10(r10), .rotation$r11(r11), .rotation$r12(r12),
        .rotation$r20(r20), .rotation$r21(r21), .rotation$r22(r22)
    );

    reg [383:0] mem [0:DEPTH - 1];
    reg [383:0] v;
    integer c, lat;
    integer cycles = 0;

    task tick;
        begin
            #1 clock = 1;
            #1 clock = 0;
        end
    endtask

    initial begin
        read_bench_args();
        $readmemh(VECTORS, mem, 0, WORDS - 1);
        // one clock first, so that every simulator has evaluated the outputs
        tick();
        for (c = 0; c < CASES; c = c + 1) begin
            v = mem[c];
            roll = v[0 +: ANGLE_BITS]; pitch = v[32 +: ANGLE_BITS]; yaw = v[64 +: ANGLE_BITS];
            start = 1;
            tick();
            start = 0;
            lat = 1;
            while (busy === 1'b1 && lat < 4 * LATENCY) begin
                tick();
                lat = lat + 1;
            end
            cycles = cycles + lat;
            if (lat != LATENCY || r00 !== v[96 +: TRIG_BITS] || r01 !== v[128 +: TRIG_BITS] || r02 !== v[160 +: TRIG_BITS]
                || r10 !== v[192 +: TRIG_BITS] || r11 !== v[224 +: TRIG_BITS] || r12 !== v[256 +: TRIG_BITS]
                || r20 !== v[288 +: TRIG_BITS] || r21 !== v[320 +: TRIG_BITS] || r22 !== v[352 +: TRIG_BITS]) begin
                $display("mismatch: case %0d (%0d, %0d, %0d): R after %0d clocks: %h %h %h / %h %h %h / %h %h %h",
                         c, roll, pitch, yaw, lat, r00, r01, r02, r10, r11, r12, r20, r21, r22);
                $display("bit-exact: %0d/%0d", c, CASES);
                $fatal(1);
            end
        end
        $display("cycles: %0d", cycles);
        $display("compared: %0d cases, %0d words", c, c);
        $display("bit-exact: %0d/%0d", c, CASES);
        $finish;
    end
endmodule
