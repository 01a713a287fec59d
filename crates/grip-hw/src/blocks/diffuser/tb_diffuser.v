// Test bench of the diffuser (grip_diffuser, emitted by grip-hw).
// Reads VECTORS ($readmemh, 192-bit words of six 32-bit slots, slot 0 least significant): per case
// a header {M, bank}, the six stream seeds, the six sigmas, M parent poses, M parent indices and M
// expected children (poses as tx, ty, tz, roll, pitch, yaw, one per slot; translations
// TRANSLATION_BITS two's complement, angles ANGLE_BITS).
// Per case: seeds loaded, parents written to bank `bank`, one `start` clock, the M parents one per
// clock, then the pipeline must drain exactly LATENCY clocks after the last parent and every child
// read back from the other bank must equal the expected pose. Stops at the first mismatch with
// $fatal; prints "cycles: C" (clocks from the first parent to the drained pipeline, summed) and
// "compared: C cases, W words"
// (counted) and "bit-exact: K/N".
`timescale 1ns/1ps
module tb_diffuser;
    parameter LATENCY = 4;
    // the widths (grip_model::fixed, passed by the harness): a sigma, a translation, an angle, a
    // sample index and a sample count (a pose address is the bank and an index: a count's width)
    parameter SIGMA_BITS = 17;
    parameter TRANSLATION_BITS = 25;
    parameter ANGLE_BITS = 16;
    parameter SAMPLE_INDEX_BITS = 10;
    parameter SAMPLE_COUNT_BITS = 11;
    // entries the vector memory holds (the harness rounds WORDS up to a power of two, so that one
    // build serves many vector files)
    parameter DEPTH = 1;
    // the harness's run-time arguments +CASES, +WORDS and +VECTORS
    `include "grip_bench.vh"

    reg clock = 0;
    reg seed_load = 0;
    reg [2:0] seed_dof = 0;
    reg [31:0] seed = 0;
    reg [SIGMA_BITS-1:0] sigma_x = 0, sigma_y = 0, sigma_z = 0, sigma_roll = 0, sigma_pitch = 0, sigma_yaw = 0;
    reg bank = 0;
    reg start = 0;
    reg parent_valid = 0;
    reg [SAMPLE_INDEX_BITS-1:0] parent = 0;
    reg pose_we = 0;
    reg [SAMPLE_COUNT_BITS-1:0] pose_waddr = 0, pose_raddr = 0;
    reg [TRANSLATION_BITS-1:0] w_tx = 0, w_ty = 0, w_tz = 0;
    reg [ANGLE_BITS-1:0] w_roll = 0, w_pitch = 0, w_yaw = 0;
    wire [TRANSLATION_BITS-1:0] r_tx, r_ty, r_tz;
    wire [ANGLE_BITS-1:0] r_roll, r_pitch, r_yaw;
    wire busy;
    wire [SAMPLE_COUNT_BITS-1:0] written;
    // the child write's copy for the accelerator's launch keys (checked there, in tb_accelerator)
    wire child_we;
    wire [SAMPLE_INDEX_BITS-1:0] child_slot;
    wire [TRANSLATION_BITS-1:0] child_tx, child_ty;

    grip_diffuser dut (
        .clock(clock), .seed_load(seed_load), .seed_dof(seed_dof), .seed(seed),
        .sigma_x(sigma_x), .sigma_y(sigma_y), .sigma_z(sigma_z), .sigma_roll(sigma_roll),
        .sigma_pitch(sigma_pitch), .sigma_yaw(sigma_yaw), .bank(bank), .start(start),
        .parent_valid(parent_valid), .parent(parent), .pose_we(pose_we), .pose_waddr(pose_waddr),
        .w_tx(w_tx), .w_ty(w_ty), .w_tz(w_tz), .w_roll(w_roll), .w_pitch(w_pitch), .w_yaw(w_yaw),
        .pose_raddr(pose_raddr), .r_tx(r_tx), .r_ty(r_ty), .r_tz(r_tz), .r_roll(r_roll),
        .r_pitch(r_pitch), .r_yaw(r_yaw), .busy(busy), .written(written),
        .child_we(child_we), .child_slot(child_slot), .child_tx(child_tx), .child_ty(child_ty)
    );

    reg [191:0] mem [0:DEPTH - 1];
    reg [191:0] v, w;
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
            m = mem[base][31:0];
            bank = mem[base][32];
            v = mem[base + 1];
            for (i = 0; i < 6; i = i + 1) begin
                seed_load = 1;
                seed_dof = i[2:0];
                seed = v[32 * i +: 32];
                tick();
            end
            seed_load = 0;
            v = mem[base + 2];
            sigma_x = v[0 +: SIGMA_BITS];
            sigma_y = v[32 +: SIGMA_BITS];
            sigma_z = v[64 +: SIGMA_BITS];
            sigma_roll = v[96 +: SIGMA_BITS];
            sigma_pitch = v[128 +: SIGMA_BITS];
            sigma_yaw = v[160 +: SIGMA_BITS];
            for (i = 0; i < m; i = i + 1) begin
                v = mem[base + 3 + i];
                pose_we = 1;
                pose_waddr = {bank, i[SAMPLE_INDEX_BITS-1:0]};
                w_tx = v[0 +: TRANSLATION_BITS];
                w_ty = v[32 +: TRANSLATION_BITS];
                w_tz = v[64 +: TRANSLATION_BITS];
                w_roll = v[96 +: ANGLE_BITS];
                w_pitch = v[128 +: ANGLE_BITS];
                w_yaw = v[160 +: ANGLE_BITS];
                tick();
            end
            pose_we = 0;
            start = 1;
            tick();
            start = 0;
            lat = 0;
            for (i = 0; i < m; i = i + 1) begin
                parent_valid = 1;
                parent = mem[base + 3 + m + i][SAMPLE_INDEX_BITS-1:0];
                tick();
                lat = lat + 1;
            end
            parent_valid = 0;
            while (busy === 1'b1 && lat < m + 4 * LATENCY) begin
                tick();
                lat = lat + 1;
            end
            cycles = cycles + lat;
            if (lat != m + LATENCY || written !== m[SAMPLE_COUNT_BITS-1:0]) begin
                $display("mismatch: case %0d: %0d children in %0d clocks, expected %0d in %0d",
                         c, written, lat, m, m + LATENCY);
                fail();
            end
            for (i = 0; i < m; i = i + 1) begin
                pose_raddr = {~bank, i[SAMPLE_INDEX_BITS-1:0]};
                tick();
                w = mem[base + 3 + 2 * m + i];
                if (r_tx !== w[0 +: TRANSLATION_BITS] || r_ty !== w[32 +: TRANSLATION_BITS]
                    || r_tz !== w[64 +: TRANSLATION_BITS] || r_roll !== w[96 +: ANGLE_BITS]
                    || r_pitch !== w[128 +: ANGLE_BITS] || r_yaw !== w[160 +: ANGLE_BITS]) begin
                    $display("mismatch: case %0d slot %0d: %h %h %h %h %h %h, expected %h %h %h %h %h %h",
                             c, i, r_tx, r_ty, r_tz, r_roll, r_pitch, r_yaw,
                             w[0 +: TRANSLATION_BITS], w[32 +: TRANSLATION_BITS],
                             w[64 +: TRANSLATION_BITS], w[96 +: ANGLE_BITS],
                             w[128 +: ANGLE_BITS], w[160 +: ANGLE_BITS]);
                    fail();
                end
            end
            base = base + 3 + 3 * m;
        end
        $display("cycles: %0d", cycles);
        $display("compared: %0d cases, %0d words", c, base);
        $display("bit-exact: %0d/%0d", c, CASES);
        $finish;
    end
endmodule
