// Test bench of the pose-to-rotation unit (grip_pose_rot, emitted by grip-hw). VECTORS holds N
// records of 10 64-bit words: {roll, pitch, yaw} (16 bits each, roll highest) and the nine
// expected entries of R, row-major, 18-bit two's complement. One pose enters per clock; its matrix
// is checked LATENCY clocks later. Stops at the first mismatch with $fatal; prints
// "bit-exact: K/N".
`timescale 1ns/1ps
module tb_pose_rot;
    parameter N = 1;
    parameter LATENCY = 7;
    parameter VECTORS = "vectors.hex";

    reg clock = 0;
    reg [15:0] roll = 0, pitch = 0, yaw = 0;
    wire [17:0] r00, r01, r02, r10, r11, r12, r20, r21, r22;

    grip_pose_rot dut (
        .clock(clock), .roll(roll), .pitch(pitch), .yaw(yaw),
        .r00(r00), .r01(r01), .r02(r02), .r10(r10), .r11(r11), .r12(r12), .r20(r20), .r21(r21), .r22(r22)
    );

    reg [63:0] mem [0:10 * N - 1];
    reg [17:0] got [0:8];
    integer k, e, v;

    initial begin
        $readmemh(VECTORS, mem);
        for (k = 0; k < N + LATENCY; k = k + 1) begin
            if (k < N) begin
                roll = mem[10 * k][47:32];
                pitch = mem[10 * k][31:16];
                yaw = mem[10 * k][15:0];
            end
            #1 clock = 1;
            #1 clock = 0;
            // pose k is sampled at edge k and its matrix registered at edge k + LATENCY - 1
            v = k - (LATENCY - 1);
            if (v >= 0 && v < N) begin
                got[0] = r00; got[1] = r01; got[2] = r02; got[3] = r10; got[4] = r11;
                got[5] = r12; got[6] = r20; got[7] = r21; got[8] = r22;
                for (e = 0; e < 9; e = e + 1) begin
                    if (got[e] !== mem[10 * v + 1 + e][17:0]) begin
                        $display("mismatch: pose %0d entry %0d: %h, expected %h", v, e, got[e], mem[10 * v + 1 + e][17:0]);
                        $display("bit-exact: %0d/%0d", v, N);
                        $fatal(1);
                    end
                end
            end
        end
        $display("bit-exact: %0d/%0d", N, N);
        $finish;
    end
endmodule
