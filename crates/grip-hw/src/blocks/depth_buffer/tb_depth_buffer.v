// Test bench of the depth buffer (grip_depth_buffer, emitted by grip-hw).
// Reads VECTORS ($readmemh, 32-bit words): per case a header {size, {occlusion, epsilon} (epsilon
// in the low DEPTH_BITS, the occlusion rule's bit above it), depth step, F,
// rendered, inliers, edges, edge inliers, i_lo, i_hi, j_lo, j_hi, P, pass clocks}, the F
// fragments {depth, addr} (the address in the low ADDR_BITS), the size^2 observation words
// {edge, depth} (the depth in the low DEPTH_BITS), then the P expected pixels of the pass's
// rectangle {contour, depth}. Per case: the
// fragments one per clock, two idle clocks, one `pass_start` clock with the rectangle, then
// clocks until `pass_done` while the bench answers the observation read port two clocks after
// `obs_addr`. Every pixel of the pass (depth and contour bit, row-major over the rectangle), the
// four counts and the pass length must match. Stops at the first mismatch with $fatal; prints "cycles: C" (pass
// clocks, summed) and "compared: C cases, W words"
// (counted) and "bit-exact: K/N".
`timescale 1ns/1ps
module tb_depth_buffer;
    // entries the vector memory holds (the harness rounds WORDS up to a power of two, so that one
    // build serves many vector files)
    parameter DEPTH = 1;
    // the widths (grip_model::fixed and the block's, passed by the harness): a frame side, a
    // depth word, a z-buffer address, a count
    parameter FRAME_SIDE_BITS = 11;
    parameter DEPTH_BITS = 16;
    parameter ADDR_BITS = 16;
    parameter COUNT_BITS = 21;
    // the harness's run-time arguments +CASES, +WORDS and +VECTORS
    `include "grip_bench.vh"

    reg clock = 0;
    reg [FRAME_SIDE_BITS-1:0] size = 0;
    reg [DEPTH_BITS-1:0] epsilon = 0, depth_step = 0;
    reg occlusion = 0;
    reg frag_valid = 0;
    reg [ADDR_BITS-1:0] frag_addr = 0;
    reg [DEPTH_BITS-1:0] frag_depth = 0;
    reg pass_start = 0;
    reg [FRAME_SIDE_BITS-1:0] pass_i_lo = 0, pass_i_hi = 0, pass_j_lo = 0, pass_j_hi = 0;
    wire [ADDR_BITS-1:0] obs_addr;
    reg [DEPTH_BITS-1:0] obs_depth = 0;
    reg obs_edge = 0;
    wire px_valid, px_contour, pass_done, busy;
    wire [DEPTH_BITS-1:0] px_depth;
    wire [COUNT_BITS-1:0] rendered, inliers, edges, edge_inliers;

    grip_depth_buffer dut (
        .clock(clock), .reset(1'b0), .size(size), .epsilon(epsilon), .depth_step(depth_step),
        .occlusion(occlusion), .frag_valid(frag_valid), .frag_addr(frag_addr), .frag_depth(frag_depth),
        .pass_start(pass_start), .pass_i_lo(pass_i_lo), .pass_i_hi(pass_i_hi),
        .pass_j_lo(pass_j_lo), .pass_j_hi(pass_j_hi), .obs_addr(obs_addr), .obs_depth(obs_depth), .obs_edge(obs_edge),
        .px_valid(px_valid), .px_depth(px_depth), .px_contour(px_contour),
        .pass_done(pass_done), .busy(busy), .rendered(rendered), .inliers(inliers),
        .edges(edges), .edge_inliers(edge_inliers)
    );

    reg [31:0] mem [0:DEPTH - 1];
    reg [31:0] e;
    integer c, k, n, cells, pixels, pass, base, obs_base, px_base, got, a, asked, clocks, limit;
    integer cycles = 0;

    task fail;
        begin
            $display("bit-exact: %0d/%0d", c, CASES);
            $fatal(1);
        end
    endtask

    // one clock: the observation port answers the address of the clock before, a pixel is checked
    task tick;
        begin
            a = asked;
            asked = obs_addr;
            #1 clock = 1;
            #1 clock = 0;
            e = mem[obs_base + (a < cells ? a : 0)];
            obs_depth = e[DEPTH_BITS-1:0];
            obs_edge = e[DEPTH_BITS];
            if (px_valid === 1'b1) begin
                e = mem[px_base + got];
                if (got >= pixels || px_depth !== e[DEPTH_BITS-1:0] || px_contour !== e[DEPTH_BITS]) begin
                    $display("mismatch: case %0d pixel %0d: depth %0d contour %b, expected %0d %b",
                             c, got, px_depth, px_contour, e[DEPTH_BITS-1:0], e[DEPTH_BITS]);
                    fail();
                end
                got = got + 1;
            end
        end
    endtask

    initial begin
        asked = 0;
        read_bench_args();
        $readmemh(VECTORS, mem, 0, WORDS - 1);
        base = 0;
        for (c = 0; c < CASES; c = c + 1) begin
            size = mem[base][FRAME_SIDE_BITS-1:0];
            epsilon = mem[base + 1][DEPTH_BITS-1:0];
            occlusion = mem[base + 1][DEPTH_BITS];
            depth_step = mem[base + 2][DEPTH_BITS-1:0];
            n = mem[base + 3];
            cells = size * size;
            pass_i_lo = mem[base + 8][FRAME_SIDE_BITS-1:0];
            pass_i_hi = mem[base + 9][FRAME_SIDE_BITS-1:0];
            pass_j_lo = mem[base + 10][FRAME_SIDE_BITS-1:0];
            pass_j_hi = mem[base + 11][FRAME_SIDE_BITS-1:0];
            pixels = mem[base + 12];
            pass = mem[base + 13];
            obs_base = base + 14 + n;
            px_base = obs_base + cells;
            got = 0;
            for (k = 0; k < n; k = k + 1) begin
                frag_valid = 1;
                frag_addr = mem[base + 14 + k][ADDR_BITS-1:0];
                frag_depth = mem[base + 14 + k][ADDR_BITS +: DEPTH_BITS];
                tick();
            end
            frag_valid = 0;
            tick();
            tick();
            pass_start = 1;
            tick();
            pass_start = 0;
            clocks = 1;
            limit = 2 * ((size + 1) * (size + 1) + 2);
            while (pass_done !== 1'b1 && clocks < limit) begin
                tick();
                clocks = clocks + 1;
            end
            cycles = cycles + clocks;
            if (got != pixels || clocks != pass
                || rendered !== mem[base + 4][COUNT_BITS-1:0] || inliers !== mem[base + 5][COUNT_BITS-1:0]
                || edges !== mem[base + 6][COUNT_BITS-1:0] || edge_inliers !== mem[base + 7][COUNT_BITS-1:0]) begin
                $display("mismatch: case %0d: %0d pixels in %0d clocks, counts %0d %0d %0d %0d, expected %0d %0d %0d %0d",
                         c, got, clocks, rendered, inliers, edges, edge_inliers,
                         mem[base + 4], mem[base + 5], mem[base + 6], mem[base + 7]);
                fail();
            end
            base = px_base + pixels;
        end
        $display("cycles: %0d", cycles);
        $display("compared: %0d cases, %0d words", c, base);
        $display("bit-exact: %0d/%0d", c, CASES);
        $finish;
    end
endmodule
