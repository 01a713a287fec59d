// Test bench of the exact-depth RAM leaf (grip_sync_ram, emitted by grip-hw with D = 16 data and
// N = 16 address bits). VECTORS holds N_OPS 64-bit words, one per clock:
// {write_enable, 15'b0, write_address[15:0], write_data[15:0], read_address[15:0]} and, after them,
// N_OPS words with the expected read_data (low 16 bits) after each edge. Stops at the first
// mismatch with $fatal; prints "bit-exact: K/N".
`timescale 1ns/1ps
module tb_sync_ram;
    parameter N_OPS = 1;
    parameter VECTORS = "vectors.hex";

    reg clock = 0;
    reg [15:0] read_address = 0, write_address = 0, write_data = 0;
    reg write_enable = 0;
    wire [15:0] read_data;

    grip_sync_ram dut (
        .clock(clock), .read_address(read_address), .read_data(read_data),
        .write_address(write_address), .write_data(write_data), .write_enable(write_enable)
    );

    reg [63:0] mem [0:2 * N_OPS - 1];
    integer k;

    initial begin
        $readmemh(VECTORS, mem);
        for (k = 0; k < N_OPS; k = k + 1) begin
            write_enable = mem[k][63];
            write_address = mem[k][47:32];
            write_data = mem[k][31:16];
            read_address = mem[k][15:0];
            #1 clock = 1;
            #1 clock = 0;
            if (read_data !== mem[N_OPS + k][15:0]) begin
                $display("mismatch: op %0d: read %h, expected %h", k, read_data, mem[N_OPS + k][15:0]);
                $display("bit-exact: %0d/%0d", k, N_OPS);
                $fatal(1);
            end
        end
        $display("bit-exact: %0d/%0d", N_OPS, N_OPS);
        $finish;
    end
endmodule
