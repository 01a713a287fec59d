// Test bench of the sine/cosine unit (grip_sincos, emitted by grip-hw).
// Reads VECTORS ($readmemh, one 96-bit word per angle, three 32-bit slots from the least
// significant: the angle, the expected sin and cos, TRIG_BITS two's complement). One angle
// enters per clock; its results are checked LATENCY clocks later, every bit. Stops at the first
// mismatch with $fatal; prints "cycles: C" (clocks from the first angle to the last results)
// and "compared: C cases, W words" (counted) and "bit-exact: K/N".
`timescale 1ns/1ps
module tb_sincos;
    // the formats' widths (grip_model::fixed, passed by the harness): angles, Q2.16 values
    parameter ANGLE_BITS = 16;
    parameter TRIG_BITS = 18;
    parameter LATENCY = 2;
    // entries the vector memory holds (the harness rounds WORDS up to a power of two, so that one
    // build serves many vector files)
    parameter DEPTH = 1;
    // the harness's run-time arguments +CASES, +WORDS and +VECTORS
    `include "grip_bench.vh"

    reg clock = 0;
    reg [ANGLE_BITS-1:0] angle = 0;
    wire [TRIG_BITS-1:0] sin, cos;

    grip_sincos dut (.clock(clock), .angle(angle), .sin(sin), .cos(cos));

    reg [95:0] mem [0:DEPTH - 1];
    reg [95:0] e;
    integer k, c;

    initial begin
        read_bench_args();
        $readmemh(VECTORS, mem, 0, WORDS - 1);
        c = 0;
        for (k = 0; k < CASES + LATENCY - 1; k = k + 1) begin
            if (k < CASES) angle = mem[k][0 +: ANGLE_BITS];
            #1 clock = 1;
            #1 clock = 0;
            // angle c is sampled at edge c and its results registered at edge c + LATENCY - 1
            if (k >= LATENCY - 1) begin
                e = mem[c];
                if (sin !== e[32 +: TRIG_BITS] || cos !== e[64 +: TRIG_BITS]) begin
                    $display("mismatch: angle %0d (%h): sin %h cos %h, expected %h %h", c,
                             e[0 +: ANGLE_BITS], sin, cos, e[32 +: TRIG_BITS], e[64 +: TRIG_BITS]);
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
