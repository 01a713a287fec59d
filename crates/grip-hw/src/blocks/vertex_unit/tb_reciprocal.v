// Test bench of the vertex reciprocal leaf (grip_reciprocal, emitted by grip-hw).
// Reads VECTORS ($readmemh, one 64-bit word per input, two 32-bit slots from the least
// significant: z (Z_BITS) and the expected w (QUOTIENT_BITS)). One z enters per clock; its w
// is checked LATENCY clocks later, every bit. Stops at the first mismatch with $fatal; prints
// "cycles: C" (clocks from the first z to the last w) and "compared: C cases, W words"
// (counted) and "bit-exact: K/N".
`timescale 1ns/1ps
module tb_reciprocal;
    // the leaf's widths (passed by the harness)
    parameter Z_BITS = 25;
    parameter QUOTIENT_BITS = 25;
    parameter LATENCY = 13;
    // entries the vector memory holds (the harness rounds WORDS up to a power of two, so that one
    // build serves many vector files)
    parameter DEPTH = 1;
    // the harness's run-time arguments +CASES, +WORDS and +VECTORS
    `include "grip_bench.vh"

    reg clock = 0;
    reg [Z_BITS-1:0] z = 0;
    wire [QUOTIENT_BITS-1:0] w;

    grip_reciprocal dut (.clock(clock), .z(z), .w(w));

    reg [63:0] mem [0:DEPTH - 1];
    reg [63:0] e;
    integer k, c;

    initial begin
        read_bench_args();
        $readmemh(VECTORS, mem, 0, WORDS - 1);
        c = 0;
        for (k = 0; k < CASES + LATENCY - 1; k = k + 1) begin
            if (k < CASES) z = mem[k][0 +: Z_BITS];
            #1 clock = 1;
            #1 clock = 0;
            // z c is sampled at edge c and its w leaves the last stage at edge c + LATENCY - 1
            if (k >= LATENCY - 1) begin
                e = mem[c];
                if (w !== e[32 +: QUOTIENT_BITS]) begin
                    $display("mismatch: z %0d (%h): w %h, expected %h", c, e[0 +: Z_BITS], w,
                             e[32 +: QUOTIENT_BITS]);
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
