    // raster core C: idle (not busy, not waiting) until started; then busy, rendering, and
    // waiting at its pass within L_RENDER clocks; waiting until `pass_go`; then no longer waiting
    // and idle again within L_PASS clocks. A start restarts it, a reset idles it; its depth
    // buffer's clear after a reset ends within L_CLEAR clocks.
    reg [1:0] f_coreC = 2'd0; // 0 idle, 1 rendering, 2 waiting, 3 in its pass
    reg [7:0] f_coreC_t = 8'd0, f_coreC_clear = 8'd0;
    always @(posedge clock) begin
        if (f_coreC_t != 8'hff) f_coreC_t <= f_coreC_t + 8'd1;
        if (f_coreC_clear != 8'hff) f_coreC_clear <= f_coreC_clear + 8'd1;
        if (\cores$C.reset ) begin
            f_coreC <= 2'd0;
            f_coreC_clear <= 8'd0;
        end else if (\cores$C.start ) begin
            f_coreC <= 2'd1;
            f_coreC_t <= 8'd1;
        end else case (f_coreC)
            2'd1: if (\cores$C.pass_wait ) f_coreC <= 2'd2;
            2'd2: if (\cores$C.pass_go ) begin
                f_coreC <= 2'd3;
                f_coreC_t <= 8'd1;
            end
            2'd3: if (!\cores$C.busy ) f_coreC <= 2'd0;
            default: ;
        endcase
    end
    always @(*) begin
        case (f_coreC)
            2'd0: assume(!\cores$C.busy  && !\cores$C.pass_wait );
            2'd1: assume(\cores$C.busy  && (f_coreC_t < L_RENDER || \cores$C.pass_wait ));
            2'd2: assume(\cores$C.busy  && \cores$C.pass_wait );
            default: assume(!\cores$C.pass_wait  && (f_coreC_t < L_PASS || !\cores$C.busy ));
        endcase
        if (f_coreC_clear >= L_CLEAR) assume(!\cores$C.clearing );
    end
