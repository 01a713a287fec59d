// Test bench of the draw-weight unit (grip_draw_weight, emitted by grip-hw).
// Reads VECTORS ($readmemh, one 224-bit word per clock, seven 32-bit slots from the least
// significant: inputs (bit 0 clear, bit 1 push, bits 31..8 the case number), push index, push
// weight, sharpness, expected outputs after the clock's edge (bit 0 busy, bit 1 out_valid),
// expected index, expected draw weight). Per clock: inputs set, one edge, then busy and
// out_valid are compared, and index and weight whenever out_valid is high. Stops at the first
// mismatch with $fatal; prints "cycles: C" and "compared: C cases, W words"
// (counted) and "bit-exact: K/N" (K loads before the mismatch).
`timescale 1ns/1ps
module tb_draw_weight;
    // the formats' widths (grip_model::fixed, passed by the harness)
    parameter RATIO_BITS = 17;
    parameter SAMPLE_INDEX_BITS = 10;
    // entries the vector memory holds (the harness rounds WORDS up to a power of two, so that one
    // build serves many vector files)
    parameter DEPTH = 1;
    // the harness's run-time arguments +CASES, +WORDS and +VECTORS
    `include "grip_bench.vh"

    reg clock = 0;
    reg clear = 0, push = 0;
    reg [SAMPLE_INDEX_BITS-1:0] push_index = 0;
    reg [RATIO_BITS-1:0] push_weight = 0;
    reg [7:0] sharpness = 0;
    wire out_valid, busy;
    wire [SAMPLE_INDEX_BITS-1:0] out_index;
    wire [RATIO_BITS-1:0] out_weight;

    grip_draw_weight dut (
        .clock(clock), .sharpness(sharpness), .clear(clear), .push(push),
        .push_index(push_index), .push_weight(push_weight), .out_valid(out_valid),
        .out_index(out_index), .out_weight(out_weight), .busy(busy)
    );

    reg [223:0] mem [0:DEPTH - 1];
    reg [223:0] v;
    integer t;
    // loads seen: one more than the highest case number of the clocks walked through
    integer loads = 0;

    initial begin
        read_bench_args();
        $readmemh(VECTORS, mem, 0, WORDS - 1);
        for (t = 0; t < WORDS; t = t + 1) begin
            v = mem[t];
            if (v[31:8] + 1 > loads) loads = v[31:8] + 1;
            clear = v[0];
            push = v[1];
            push_index = v[32 +: SAMPLE_INDEX_BITS];
            push_weight = v[64 +: RATIO_BITS];
            sharpness = v[103:96];
            #1 clock = 1;
            #1 clock = 0;
            if (busy !== v[128] || out_valid !== v[129]
                || (v[129] && (out_index !== v[160 +: SAMPLE_INDEX_BITS] || out_weight !== v[192 +: RATIO_BITS]))) begin
                $display("mismatch: case %0d clock %0d: busy %b valid %b index %0d weight %h, expected busy %b valid %b index %0d weight %h",
                         v[31:8], t, busy, out_valid, out_index, out_weight, v[128], v[129],
                         v[160 +: SAMPLE_INDEX_BITS], v[192 +: RATIO_BITS]);
                $display("bit-exact: %0d/%0d", v[31:8], CASES);
                $fatal(1);
            end
        end
        $display("cycles: %0d", WORDS);
        $display("compared: %0d cases, %0d words", loads, t);
        $display("bit-exact: %0d/%0d", loads, CASES);
        $finish;
    end
endmodule
