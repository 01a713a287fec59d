// Test bench of the best pose (grip_best_pose, emitted by grip-hw).
// Reads VECTORS ($readmemh, 32-bit words): per case its iteration count, per iteration its
// sample count, per sample the index, the weight, the six pose fields (tx, ty, tz, roll, pitch,
// yaw), then the expected best weight and pose. Per case: one `clear` clock; per sample a
// `weighed` clock and a clock with its pose on the inputs, after which the best weight and all
// six pose fields are compared; per iteration a `next_iteration` clock. Stops at the first mismatch with $fatal;
// prints "cycles: C" (the clocks of every case, summed), "compared: C cases, W words" (counted)
// and "bit-exact: K/N".
`timescale 1ns/1ps
module tb_best_pose;
    // the formats' widths (grip_model::fixed, passed by the harness)
    parameter RATIO_BITS = 17;
    parameter SAMPLE_INDEX_BITS = 10;
    parameter TRANSLATION_BITS = 25;
    parameter ANGLE_BITS = 16;
    // entries the vector memory holds (the harness rounds WORDS up to a power of two, so that one
    // build serves many vector files)
    parameter DEPTH = 1;
    // the harness's run-time arguments +CASES, +WORDS and +VECTORS
    `include "grip_bench.vh"

    reg clock = 0;
    reg reset = 0, clear = 0, next_iteration = 0, weighed = 0;
    reg [RATIO_BITS-1:0] weight = 0;
    reg [SAMPLE_INDEX_BITS-1:0] slot = 0;
    reg [TRANSLATION_BITS-1:0] tx = 0, ty = 0, tz = 0;
    reg [ANGLE_BITS-1:0] roll = 0, pitch = 0, yaw = 0;
    wire [RATIO_BITS-1:0] best_weight;
    wire [TRANSLATION_BITS-1:0] best_tx, best_ty, best_tz;
    wire [ANGLE_BITS-1:0] best_roll, best_pitch, best_yaw;

    grip_best_pose dut (
        .clock(clock), .reset(reset), .clear(clear), .next_iteration(next_iteration),
        .weighed(weighed), .weight(weight), .slot(slot),
        .tx(tx), .ty(ty), .tz(tz), .roll(roll), .pitch(pitch), .yaw(yaw),
        .best_weight(best_weight), .best_tx(best_tx), .best_ty(best_ty), .best_tz(best_tz),
        .best_roll(best_roll), .best_pitch(best_pitch), .best_yaw(best_yaw)
    );

    reg [31:0] mem [0:DEPTH - 1];
    integer c, i, j, iterations, samples, pos;
    // the words read, copied at each case's end: Verilator 5.006 prints `pos` as 0 after the
    // loops (Icarus does not)
    integer words = 0;
    integer cycles = 0;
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
        pos = 0;
        for (c = 0; c < CASES; c = c + 1) begin
            iterations = mem[pos];
            pos = pos + 1;
            clear = 1;
            tick();
            clear = 0;
            for (i = 0; i < iterations; i = i + 1) begin
                samples = mem[pos];
                pos = pos + 1;
                for (j = 0; j < samples; j = j + 1) begin
                    weighed = 1;
                    slot = mem[pos][SAMPLE_INDEX_BITS-1:0];
                    weight = mem[pos + 1][RATIO_BITS-1:0];
                    tick();
                    weighed = 0;
                    tx = mem[pos + 2][TRANSLATION_BITS-1:0];
                    ty = mem[pos + 3][TRANSLATION_BITS-1:0];
                    tz = mem[pos + 4][TRANSLATION_BITS-1:0];
                    roll = mem[pos + 5][ANGLE_BITS-1:0];
                    pitch = mem[pos + 6][ANGLE_BITS-1:0];
                    yaw = mem[pos + 7][ANGLE_BITS-1:0];
                    tick();
                    #0.5;
                    same = best_weight === mem[pos + 8][RATIO_BITS-1:0]
                        && best_tx === mem[pos + 9][TRANSLATION_BITS-1:0]
                        && best_ty === mem[pos + 10][TRANSLATION_BITS-1:0]
                        && best_tz === mem[pos + 11][TRANSLATION_BITS-1:0]
                        && best_roll === mem[pos + 12][ANGLE_BITS-1:0]
                        && best_pitch === mem[pos + 13][ANGLE_BITS-1:0]
                        && best_yaw === mem[pos + 14][ANGLE_BITS-1:0];
                    if (!same) begin
                        $display("mismatch: case %0d iteration %0d sample %0d: best %0d (%h %h %h %h %h %h), expected %0d (%h %h %h %h %h %h)",
                                 c, i, j, best_weight, best_tx, best_ty, best_tz, best_roll,
                                 best_pitch, best_yaw, mem[pos + 8], mem[pos + 9], mem[pos + 10],
                                 mem[pos + 11], mem[pos + 12], mem[pos + 13], mem[pos + 14]);
                        $display("bit-exact: %0d/%0d", c, CASES);
                        $fatal(1);
                    end
                    pos = pos + 15;
                end
                next_iteration = 1;
                tick();
                next_iteration = 0;
            end
            words = pos;
        end
        $display("cycles: %0d", cycles);
        $display("compared: %0d cases, %0d words", c, words);
        $display("bit-exact: %0d/%0d", c, CASES);
        $finish;
    end
endmodule
