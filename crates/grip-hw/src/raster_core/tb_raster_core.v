// Test bench of the raster core (grip_raster_core, emitted by grip-hw).
// Reads VECTORS ($readmemh, 32-bit words): per run a header {V, T, S, fx, fy, cx, cy, size,
// cull | occlusion << 1, epsilon, depth step}, V vertex triples {vx, vy, vz} (20-bit), T triangles {a | b << 16, c},
// then per sample {u0, v0, tx, ty, tz, roll, pitch, yaw, rendered, inliers, edges, edge inliers,
// lower bound, i_lo, i_hi, j_lo, j_hi, P}, the size^2 observation words {depth | edge << 16} and
// the P expected pixels {depth | contour << 16} of the covered pixels' box (i_lo..=i_hi x
// j_lo..=j_hi, row-major; lo > hi and P = 0 for an empty render: outside the box the model's
// frame is empty). Per run the mesh is written through the core's ports; per sample one `start`
// clock, then clocks until `done` while the bench answers the observation port two clocks after
// `obs_addr`; the core's pass rectangle is its own fragment box. The box, every pixel of the
// inlier pass (rendered depth and contour bit) and the four counts must match. Prints "sample K: C clocks, bound B" per sample, stops at the first mismatch
// with $fatal, and prints "cycles: C" and "compared: C cases, W words"
// (counted) and "bit-exact: K/N".
`timescale 1ns/1ps
module tb_raster_core;
    // entries the vector memory holds (the harness rounds WORDS up to a power of two, so that one
    // build serves many vector files)
    parameter DEPTH = 1;
    // the formats' widths (grip_model::fixed and the depth buffer's, passed by the harness)
    parameter MESH_INDEX_BITS = 12;
    parameter MESH_COUNT_BITS = 13;
    parameter VERTEX_BITS = 20;
    parameter FOCAL_BITS = 21;
    parameter PRINCIPAL_BITS = 22;
    parameter ORIGIN_BITS = 13;
    parameter FRAME_SIDE_BITS = 11;
    parameter DEPTH_BITS = 16;
    parameter TRANSLATION_BITS = 25;
    parameter ANGLE_BITS = 16;
    parameter WINDOW_ADDR_BITS = 16;
    parameter COUNT_BITS = 21;
    // the harness's run-time arguments +CASES, +WORDS and +VECTORS, and +RUNS=N (meshes)
    `include "grip_bench.vh"
    integer RUNS;

    reg clock = 0;
    reg v_we = 0, t_we = 0;
    reg [MESH_INDEX_BITS-1:0] v_addr = 0, t_addr = 0, t_a = 0, t_b = 0, t_c = 0;
    reg [VERTEX_BITS-1:0] v_x = 0, v_y = 0, v_z = 0;
    reg [MESH_COUNT_BITS-1:0] vertices = 0, triangles = 0;
    reg [FOCAL_BITS-1:0] fx = 0, fy = 0;
    reg [PRINCIPAL_BITS-1:0] cx = 0, cy = 0;
    reg [ORIGIN_BITS-1:0] u0 = 0, v0 = 0;
    reg [FRAME_SIDE_BITS-1:0] size = 0;
    reg cull = 0;
    reg [DEPTH_BITS-1:0] epsilon = 0, depth_step = 0;
    reg occlusion = 0;
    reg start = 0;
    reg [TRANSLATION_BITS-1:0] tx = 0, ty = 0, tz = 0;
    reg [ANGLE_BITS-1:0] roll = 0, pitch = 0, yaw = 0;
    wire [WINDOW_ADDR_BITS-1:0] obs_addr;
    reg [DEPTH_BITS-1:0] obs_depth = 0;
    reg obs_edge = 0;
    wire busy, done, px_valid, px_contour;
    wire [FRAME_SIDE_BITS-1:0] bb_i_lo, bb_i_hi, bb_j_lo, bb_j_hi;
    wire [COUNT_BITS-1:0] rendered, inliers, edges, edge_inliers;
    wire [DEPTH_BITS-1:0] px_depth;

    grip_raster_core dut (
        .clock(clock), .reset(1'b0), .v_we(v_we), .v_addr(v_addr), .v_x(v_x), .v_y(v_y), .v_z(v_z),
        .t_we(t_we), .t_addr(t_addr), .t_a(t_a), .t_b(t_b), .t_c(t_c),
        .v_read(), .vin_x({VERTEX_BITS{1'b0}}), .vin_y({VERTEX_BITS{1'b0}}),
        .vin_z({VERTEX_BITS{1'b0}}), .vout_x(), .vout_y(), .vout_z(),
        .vertices(vertices), .triangles(triangles), .fx(fx), .fy(fy), .cx(cx), .cy(cy),
        .u0(u0), .v0(v0), .size(size), .cull(cull), .epsilon(epsilon), .depth_step(depth_step),
        .occlusion(occlusion),
        .start(start), .tx(tx), .ty(ty), .tz(tz), .roll(roll), .pitch(pitch), .yaw(yaw),
        .obs_addr(obs_addr), .obs_depth(obs_depth), .obs_edge(obs_edge),
        .pass_go(1'b1), .pass_wait(), .bb_i_lo(bb_i_lo), .bb_i_hi(bb_i_hi),
        .bb_j_lo(bb_j_lo), .bb_j_hi(bb_j_hi), .pass_i_lo(bb_i_lo), .pass_i_hi(bb_i_hi),
        .pass_j_lo(bb_j_lo), .pass_j_hi(bb_j_hi),
        .busy(busy), .done(done), .rendered(rendered), .inliers(inliers), .edges(edges),
        .edge_inliers(edge_inliers), .px_valid(px_valid), .px_depth(px_depth),
        .px_contour(px_contour)
    );

    reg [31:0] mem [0:DEPTH - 1];
    reg [31:0] e;
    integer run, s, k, c, nv, nt, ns, cells, pixels, base, obs_base, px_base, got, a, asked, clocks, bound;
    integer cycles = 0;

    task fail;
        begin
            $display("bit-exact: %0d/%0d", c, CASES);
            $fatal(1);
        end
    endtask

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
                    $display("mismatch: sample %0d pixel %0d of the box: depth %0d contour %b, expected %0d %b",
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
        if (!$value$plusargs("RUNS=%d", RUNS)) begin
            $display("mismatch: the bench needs +RUNS=");
            $fatal(1);
        end
        $readmemh(VECTORS, mem, 0, WORDS - 1);
        base = 0;
        c = 0;
        cells = 1;
        pixels = 0;
        obs_base = 0;
        px_base = 0;
        for (run = 0; run < RUNS; run = run + 1) begin
            nv = mem[base]; nt = mem[base + 1]; ns = mem[base + 2];
            fx = mem[base + 3][FOCAL_BITS-1:0]; fy = mem[base + 4][FOCAL_BITS-1:0];
            cx = mem[base + 5][PRINCIPAL_BITS-1:0]; cy = mem[base + 6][PRINCIPAL_BITS-1:0];
            size = mem[base + 7][FRAME_SIDE_BITS-1:0];
            cull = mem[base + 8][0]; occlusion = mem[base + 8][1];
            epsilon = mem[base + 9][DEPTH_BITS-1:0]; depth_step = mem[base + 10][DEPTH_BITS-1:0];
            cells = size * size;
            base = base + 11;
            for (k = 0; k < nv; k = k + 1) begin
                v_we = 1; v_addr = k[MESH_INDEX_BITS-1:0];
                v_x = mem[base][VERTEX_BITS-1:0]; v_y = mem[base + 1][VERTEX_BITS-1:0]; v_z = mem[base + 2][VERTEX_BITS-1:0];
                base = base + 3;
                tick();
            end
            v_we = 0;
            for (k = 0; k < nt; k = k + 1) begin
                t_we = 1; t_addr = k[MESH_INDEX_BITS-1:0];
                t_a = mem[base][MESH_INDEX_BITS-1:0]; t_b = mem[base][16 +: MESH_INDEX_BITS]; t_c = mem[base + 1][MESH_INDEX_BITS-1:0];
                base = base + 2;
                tick();
            end
            t_we = 0;
            vertices = nv[MESH_COUNT_BITS-1:0];
            triangles = nt[MESH_COUNT_BITS-1:0];
            for (s = 0; s < ns; s = s + 1) begin
                u0 = mem[base][ORIGIN_BITS-1:0]; v0 = mem[base + 1][ORIGIN_BITS-1:0];
                tx = mem[base + 2][TRANSLATION_BITS-1:0]; ty = mem[base + 3][TRANSLATION_BITS-1:0]; tz = mem[base + 4][TRANSLATION_BITS-1:0];
                roll = mem[base + 5][ANGLE_BITS-1:0]; pitch = mem[base + 6][ANGLE_BITS-1:0]; yaw = mem[base + 7][ANGLE_BITS-1:0];
                bound = mem[base + 12];
                pixels = mem[base + 17];
                obs_base = base + 18;
                px_base = obs_base + cells;
                got = 0;
                start = 1;
                tick();
                start = 0;
                clocks = 1;
                while (done !== 1'b1 && clocks < 50000000) begin
                    tick();
                    clocks = clocks + 1;
                end
                cycles = cycles + clocks;
                $display("sample %0d: %0d clocks, bound %0d", c, clocks, bound);
                if (bb_i_lo !== mem[base + 13][FRAME_SIDE_BITS-1:0] || bb_i_hi !== mem[base + 14][FRAME_SIDE_BITS-1:0]
                    || bb_j_lo !== mem[base + 15][FRAME_SIDE_BITS-1:0] || bb_j_hi !== mem[base + 16][FRAME_SIDE_BITS-1:0]) begin
                    $display("mismatch: sample %0d: fragment box %0d..%0d x %0d..%0d, expected %0d..%0d x %0d..%0d",
                             c, bb_i_lo, bb_i_hi, bb_j_lo, bb_j_hi, mem[base + 13], mem[base + 14],
                             mem[base + 15], mem[base + 16]);
                    fail();
                end
                if (got != pixels || rendered !== mem[base + 8][COUNT_BITS-1:0] || inliers !== mem[base + 9][COUNT_BITS-1:0]
                    || edges !== mem[base + 10][COUNT_BITS-1:0] || edge_inliers !== mem[base + 11][COUNT_BITS-1:0]) begin
                    $display("mismatch: sample %0d: %0d pixels, counts %0d %0d %0d %0d, expected %0d %0d %0d %0d",
                             c, got, rendered, inliers, edges, edge_inliers,
                             mem[base + 8], mem[base + 9], mem[base + 10], mem[base + 11]);
                    fail();
                end
                c = c + 1;
                base = px_base + pixels;
            end
        end
        $display("cycles: %0d", cycles);
        $display("compared: %0d cases, %0d words", c, base);
        $display("bit-exact: %0d/%0d", c, CASES);
        $finish;
    end
endmodule
