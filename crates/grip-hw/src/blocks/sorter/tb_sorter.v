// Test bench of the sorter (grip_sorter, emitted by grip-hw).
// Reads VECTORS ($readmemh, 32-bit words): per case M, the M weights, then the M expected
// entries {index, weight} (the weight in the low RATIO_BITS) by rank. Per case: weights written, one `start` clock,
// `done` must come exactly 6 M + 1031 clocks after the start clock, then every rank is read back
// and compared. Stops at the first mismatch with $fatal; prints "cycles: C" (start-to-done clocks,
// summed) and "compared: C cases, W words"
// (counted) and "bit-exact: K/N".
`timescale 1ns/1ps
module tb_sorter;
    // the formats' widths (grip_model::fixed, passed by the harness)
    parameter RATIO_BITS = 17;
    parameter SAMPLE_INDEX_BITS = 10;
    parameter SAMPLE_COUNT_BITS = 11;
    // entries the vector memory holds (the harness rounds WORDS up to a power of two, so that one
    // build serves many vector files)
    parameter DEPTH = 1;
    // the harness's run-time arguments +CASES, +WORDS and +VECTORS
    `include "grip_bench.vh"

    reg clock = 0;
    reg [SAMPLE_COUNT_BITS-1:0] samples = 0;
    reg w_we = 0;
    reg [SAMPLE_INDEX_BITS-1:0] w_addr = 0;
    reg [RATIO_BITS-1:0] w_data = 0;
    reg start = 0;
    reg [SAMPLE_INDEX_BITS-1:0] rank = 0;
    wire busy, done;
    wire [SAMPLE_INDEX_BITS-1:0] index;
    wire [RATIO_BITS-1:0] weight;

    grip_sorter dut (
        .clock(clock), .reset(1'b0), .samples(samples), .w_we(w_we), .w_addr(w_addr), .w_data(w_data),
        .start(start), .busy(busy), .done(done), .rank(rank), .index(index), .weight(weight)
    );

    reg [31:0] mem [0:DEPTH - 1];
    reg [31:0] want;
    integer c, i, m, base, lat;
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
            m = mem[base];
            for (i = 0; i < m; i = i + 1) begin
                w_we = 1;
                w_addr = i[SAMPLE_INDEX_BITS-1:0];
                w_data = mem[base + 1 + i][RATIO_BITS-1:0];
                tick();
            end
            w_we = 0;
            samples = m[SAMPLE_COUNT_BITS-1:0];
            start = 1;
            tick();
            start = 0;
            lat = 1;
            while (done !== 1'b1 && lat < 12 * m + 3000) begin
                tick();
                lat = lat + 1;
            end
            cycles = cycles + lat;
            if (lat != 6 * m + 1031) begin
                $display("mismatch: case %0d: done after %0d clocks, expected %0d", c, lat,
                         6 * m + 1031);
                fail();
            end
            for (i = 0; i < m; i = i + 1) begin
                rank = i[SAMPLE_INDEX_BITS-1:0];
                tick();
                want = mem[base + 1 + m + i];
                if (index !== want[RATIO_BITS +: SAMPLE_INDEX_BITS] || weight !== want[RATIO_BITS-1:0]) begin
                    $display("mismatch: case %0d rank %0d: index %0d weight %h, expected %0d %h",
                             c, i, index, weight, want[RATIO_BITS +: SAMPLE_INDEX_BITS], want[RATIO_BITS-1:0]);
                    fail();
                end
            end
            base = base + 1 + 2 * m;
        end
        $display("cycles: %0d", cycles);
        $display("compared: %0d cases, %0d words", c, base);
        $display("bit-exact: %0d/%0d", c, CASES);
        $finish;
    end
endmodule
