// Test bench of the resampler (grip_resampler, emitted by grip-hw).
// Reads VECTORS ($readmemh, 32-bit words): per case M, the stream seed, the expected busy
// clocks, the M sorted entries {index, weight} (the weight in the low RATIO_BITS) in rank order, then the M expected
// parents. Per case: seed loaded and the load cleared in one clock, the entries pushed one per
// clock, one `start` clock, then every parent_valid pulse must carry the next expected parent,
// and busy must stay high for exactly the expected number of clocks. Stops at the first mismatch
// with $fatal; prints "cycles: C" (busy clocks, summed) and "compared: C cases, W words"
// (counted) and "bit-exact: K/N".
`timescale 1ns/1ps
module tb_resampler;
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
    reg clear = 0;
    reg push = 0;
    reg [SAMPLE_INDEX_BITS-1:0] push_index = 0;
    reg [RATIO_BITS-1:0] push_weight = 0;
    reg seed_load = 0;
    reg [31:0] seed = 0;
    reg start = 0;
    wire busy, parent_valid;
    wire [SAMPLE_INDEX_BITS-1:0] parent;
    wire [27:0] total;
    wire [31:0] state_word;

    grip_resampler dut (
        .clock(clock), .reset(1'b0), .samples(samples), .clear(clear), .push(push), .push_index(push_index),
        .push_weight(push_weight), .seed_load(seed_load), .seed(seed), .start(start),
        .busy(busy), .parent_valid(parent_valid), .parent(parent), .total(total),
        .state_word(state_word)
    );

    reg [31:0] mem [0:DEPTH - 1];
    reg [31:0] v;
    integer c, i, m, base, lat, want_lat, got;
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
            want_lat = mem[base + 2];
            samples = m[SAMPLE_COUNT_BITS-1:0];
            seed_load = 1;
            seed = mem[base + 1];
            clear = 1;
            tick();
            seed_load = 0;
            clear = 0;
            for (i = 0; i < m; i = i + 1) begin
                v = mem[base + 3 + i];
                push = 1;
                push_index = v[RATIO_BITS +: SAMPLE_INDEX_BITS];
                push_weight = v[RATIO_BITS-1:0];
                tick();
            end
            push = 0;
            start = 1;
            tick();
            start = 0;
            lat = 0;
            got = 0;
            while (busy === 1'b1 && lat <= want_lat) begin
                if (parent_valid === 1'b1) begin
                    if (got >= m || parent !== mem[base + 3 + m + got][SAMPLE_INDEX_BITS-1:0]) begin
                        $display("mismatch: case %0d slot %0d: parent %0d, expected %0d", c, got,
                                 parent, mem[base + 3 + m + got][SAMPLE_INDEX_BITS-1:0]);
                        fail();
                    end
                    got = got + 1;
                end
                tick();
                lat = lat + 1;
            end
            cycles = cycles + lat;
            if (got != m || lat != want_lat) begin
                $display("mismatch: case %0d: %0d parents in %0d clocks, expected %0d in %0d",
                         c, got, lat, m, want_lat);
                fail();
            end
            base = base + 3 + 2 * m;
        end
        $display("cycles: %0d", cycles);
        $display("compared: %0d cases, %0d words", c, base);
        $display("bit-exact: %0d/%0d", c, CASES);
        $finish;
    end
endmodule
