// Test bench of the fragment depth divider (grip_depth_divider, emitted by grip-hw).
// Reads VECTORS ($readmemh, one 256-bit word per input, eight 32-bit slots from the least
// significant: d[31:0], d[AREA_BITS-1:32], s[31:0], s[S_BITS-1:32], {in_valid, tag}, the
// expected {out_valid, out_tag}, the expected depth, a spare slot). One input enters per clock;
// the outputs of input k must be the expected ones LATENCY clocks later (valid, tag and depth,
// every bit). Stops at the first mismatch with $fatal; prints "cycles: C" (clocks from the
// first input to the last output) and "compared: C cases, W words" (counted) and
// "bit-exact: K/N".
`timescale 1ns/1ps
module tb_depth_divider;
    // the formats' widths (grip_model::fixed and the divider's, passed by the harness)
    parameter AREA_BITS = 34;
    parameter S_BITS = 58;
    parameter TAG_BITS = 20;
    parameter DEPTH_BITS = 16;
    parameter LATENCY = 9;
    // entries the vector memory holds (the harness rounds WORDS up to a power of two, so that one
    // build serves many vector files)
    parameter DEPTH = 1;
    // the harness's run-time arguments +CASES, +WORDS and +VECTORS
    `include "grip_bench.vh"

    reg clock = 0;
    reg in_valid = 0;
    reg [AREA_BITS-1:0] d = 0;
    reg [S_BITS-1:0] s = 0;
    reg [TAG_BITS-1:0] tag = 0;
    wire out_valid;
    wire [DEPTH_BITS-1:0] depth;
    wire [TAG_BITS-1:0] out_tag;

    grip_depth_divider dut (.clock(clock), .in_valid(in_valid), .d(d), .s(s), .tag(tag),
        .out_valid(out_valid), .depth(depth), .out_tag(out_tag));

    reg [255:0] mem [0:DEPTH - 1];
    reg [255:0] v, e;
    integer k, c;

    initial begin
        read_bench_args();
        $readmemh(VECTORS, mem, 0, WORDS - 1);
        c = 0;
        for (k = 0; k < CASES + LATENCY - 1; k = k + 1) begin
            if (k < CASES) begin
                v = mem[k];
                d = {v[32 +: AREA_BITS - 32], v[0 +: 32]};
                s = {v[96 +: S_BITS - 32], v[64 +: 32]};
                {in_valid, tag} = v[128 +: TAG_BITS + 1];
            end else begin
                in_valid = 0;
            end
            #1 clock = 1;
            #1 clock = 0;
            // input k is sampled at edge k and leaves the last stage at edge k + LATENCY - 1
            if (k >= LATENCY - 1) begin
                e = mem[c];
                if ({out_valid, out_tag} !== e[160 +: TAG_BITS + 1]
                    || depth !== e[192 +: DEPTH_BITS]) begin
                    $display("mismatch: input %0d: valid %b tag %h depth %h, expected valid %b tag %h depth %h",
                             c, out_valid, out_tag, depth, e[160 + TAG_BITS], e[160 +: TAG_BITS],
                             e[192 +: DEPTH_BITS]);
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
