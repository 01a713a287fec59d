// Test bench of the weight unit (grip_weight_unit, emitted by grip-hw).
// Reads VECTORS ($readmemh, one 288-bit word per case, nine 32-bit slots from the least
// significant: rendered, inliers, edges, edge_inliers, score, alpha_box, alpha_raw, alpha_edge,
// expected weight). Per case: inputs set, one `start` clock, then `done` must rise exactly LATENCY
// clocks after the start clock with the expected weight. Stops at the first mismatch with
// $fatal; prints "cycles: C" (clocks from each start to its done, summed) and "compared: C cases, W words"
// (counted) and "bit-exact: K/N".
`timescale 1ns/1ps
module tb_weight_unit;
    // the formats' widths (grip_model::fixed, passed by the harness)
    parameter RATIO_BITS = 17;
    parameter LATENCY = 20;
    // entries the vector memory holds (the harness rounds WORDS up to a power of two, so that one
    // build serves many vector files)
    parameter DEPTH = 1;
    // the harness's run-time arguments +CASES, +WORDS and +VECTORS
    `include "grip_bench.vh"

    reg clock = 0;
    reg start = 0;
    reg [20:0] rendered = 0, inliers = 0, edges = 0, edge_inliers = 0;
    reg [RATIO_BITS-1:0] score = 0, alpha_box = 0, alpha_raw = 0, alpha_edge = 0;
    wire busy, done;
    wire [RATIO_BITS-1:0] weight;

    grip_weight_unit dut (
        .clock(clock), .reset(1'b0), .start(start), .rendered(rendered), .inliers(inliers), .edges(edges),
        .edge_inliers(edge_inliers), .score(score), .alpha_box(alpha_box),
        .alpha_raw(alpha_raw), .alpha_edge(alpha_edge), .busy(busy), .done(done), .weight(weight)
    );

    reg [287:0] mem [0:DEPTH - 1];
    reg [287:0] v;
    integer c, lat;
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
        for (c = 0; c < CASES; c = c + 1) begin
            v = mem[c];
            rendered = v[20:0];
            inliers = v[52:32];
            edges = v[84:64];
            edge_inliers = v[116:96];
            score = v[128 +: RATIO_BITS];
            alpha_box = v[160 +: RATIO_BITS];
            alpha_raw = v[192 +: RATIO_BITS];
            alpha_edge = v[224 +: RATIO_BITS];
            start = 1;
            tick();
            start = 0;
            lat = 1;
            while (done !== 1'b1 && lat <= 2 * LATENCY) begin
                if (busy !== 1'b1) begin
                    $display("mismatch: case %0d: busy low %0d clocks after start", c, lat);
                    fail();
                end
                tick();
                lat = lat + 1;
            end
            cycles = cycles + lat;
            if (done !== 1'b1 || lat != LATENCY || weight !== v[256 +: RATIO_BITS]) begin
                $display("mismatch: case %0d: weight %h after %0d clocks, expected %h after %0d",
                         c, weight, lat, v[256 +: RATIO_BITS], LATENCY);
                fail();
            end
        end
        $display("cycles: %0d", cycles);
        $display("compared: %0d cases, %0d words", c, c);
        $display("bit-exact: %0d/%0d", c, CASES);
        $finish;
    end
endmodule
