// Test bench of the load decoder (grip_load_decoder, emitted by grip-hw).
// Reads VECTORS ($readmemh, 32-bit words): per case its clock count, then per clock the inputs
// (bit 0 take, bit 1 reset; the stream word's eight 32-bit lanes, lane 0 first) and the expected
// outputs (the enables: bit 0 vertices, 1 triangles, 2 window, 3 poses; the entry; lanes 0-2;
// lanes 3-5). Every output is compared in every clock, before its rising edge. Stops at the
// first mismatch with $fatal; prints "cycles: C" (the clocks of every case, summed),
// "compared: C cases, W words" (counted) and "bit-exact: K/N".
`timescale 1ns/1ps
module tb_load_decoder;
    // the formats' widths (grip_model::fixed and the stream's, passed by the harness)
    parameter STREAM_BITS = 256;
    parameter TRANSLATION_BITS = 25;
    parameter ANGLE_BITS = 16;
    parameter LOAD_COUNT_BITS = 17;
    // entries the vector memory holds (the harness rounds WORDS up to a power of two, so that one
    // build serves many vector files)
    parameter DEPTH = 1;
    // 32-bit lanes of a stream word; words per clock in the vectors
    localparam LANES = STREAM_BITS / 32;
    localparam CLOCK_WORDS = 1 + LANES + 2 + 6;
    // the harness's run-time arguments +CASES, +WORDS and +VECTORS
    `include "grip_bench.vh"

    reg clock = 0;
    reg reset = 0, take = 0;
    reg [STREAM_BITS-1:0] word = 0;
    wire vertex_we, triangle_we, window_we, pose_we;
    wire [LOAD_COUNT_BITS-1:0] entry;
    wire [TRANSLATION_BITS-1:0] lane0, lane1, lane2;
    wire [ANGLE_BITS-1:0] lane3, lane4, lane5;

    grip_load_decoder dut (
        .clock(clock), .reset(reset), .take(take), .word(word),
        .vertex_we(vertex_we), .triangle_we(triangle_we), .window_we(window_we),
        .pose_we(pose_we), .entry(entry),
        .lane$0(lane0), .lane$1(lane1), .lane$2(lane2),
        .lane16$0(lane3), .lane16$1(lane4), .lane16$2(lane5)
    );

    reg [31:0] mem [0:DEPTH - 1];
    integer c, k, l, n, at, base;
    integer cycles = 0;
    reg [3:0] enables;
    reg same;

    task tick;
        begin
            #1 clock = 1;
            #1 clock = 0;
            cycles = cycles + 1;
        end
    endtask

    initial begin
        read_bench_args();
        $readmemh(VECTORS, mem, 0, WORDS - 1);
        base = 0;
        for (c = 0; c < CASES; c = c + 1) begin
            n = mem[base];
            base = base + 1;
            for (k = 0; k < n; k = k + 1) begin
                at = base + k * CLOCK_WORDS;
                take = mem[at][0];
                reset = mem[at][1];
                for (l = 0; l < LANES; l = l + 1) word[32 * l +: 32] = mem[at + 1 + l];
                #0.5;
                at = at + 1 + LANES;
                enables = {pose_we, window_we, triangle_we, vertex_we};
                same = enables === mem[at][3:0]
                    && entry === mem[at + 1][LOAD_COUNT_BITS-1:0]
                    && lane0 === mem[at + 2][TRANSLATION_BITS-1:0]
                    && lane1 === mem[at + 3][TRANSLATION_BITS-1:0]
                    && lane2 === mem[at + 4][TRANSLATION_BITS-1:0]
                    && lane3 === mem[at + 5][ANGLE_BITS-1:0]
                    && lane4 === mem[at + 6][ANGLE_BITS-1:0]
                    && lane5 === mem[at + 7][ANGLE_BITS-1:0];
                if (!same) begin
                    $display("mismatch: case %0d clock %0d: enables %b entry %0d lanes %h %h %h %h %h %h, expected %b %0d %h %h %h %h %h %h",
                             c, k, enables, entry, lane0, lane1, lane2, lane3, lane4, lane5,
                             mem[at][3:0], mem[at + 1], mem[at + 2], mem[at + 3], mem[at + 4],
                             mem[at + 5], mem[at + 6], mem[at + 7]);
                    $display("bit-exact: %0d/%0d", c, CASES);
                    $fatal(1);
                end
                tick();
            end
            base = base + n * CLOCK_WORDS;
        end
        $display("cycles: %0d", cycles);
        $display("compared: %0d cases, %0d words", c, base);
        $display("bit-exact: %0d/%0d", c, CASES);
        $finish;
    end
endmodule
