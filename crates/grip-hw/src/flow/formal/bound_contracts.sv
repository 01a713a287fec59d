    // ---- the body of `grip_formal_bound` (flow/formal/bound.rs writes the ports, the
    // accelerator instance and the localparams around it) ----
    //
    // The host: ARESETn high, the trace stream always ready, no abort. It writes, at any time,
    // the registers a run's length depends on: CONTROL, SAMPLES and MAX_ITERATIONS (with at
    // most SAMPLES_MAX and ITERATIONS_MAX) and LAUNCH_ORDER; PATIENCE stays 0 (the stall rule
    // off: a stall can only end a run sooner, so the bound without it holds for every value);
    // the other registers hold data the
    // controller's control does not read, the register reads answer without touching the run
    // (the AXI4-Lite properties), and the load stream fills only the cut memories, so none of
    // them is driven. Without them the solver reaches the end of a run.
    always @(*) begin
        assume(aresetn);
        assume(m_axis$tready);
        assume(!s_axis$tvalid);
        assume(!s_axil$arvalid);
        if (s_axil$awvalid)
            assume(s_axil$awaddr == ADDR_CONTROL || s_axil$awaddr == ADDR_SAMPLES
                   || s_axil$awaddr == ADDR_MAX_ITERATIONS || s_axil$awaddr == ADDR_LAUNCH_ORDER);
        if (s_axil$awvalid && s_axil$awaddr == ADDR_CONTROL) assume(!s_axil$wdata[ABORT_BIT]);
        if (s_axil$awvalid && s_axil$awaddr == ADDR_SAMPLES)
            assume(s_axil$wdata[10:0] <= SAMPLES_MAX);
        if (s_axil$awvalid && s_axil$awaddr == ADDR_MAX_ITERATIONS)
            assume(s_axil$wdata[15:0] <= ITERATIONS_MAX);
    end

    // ---- the cut blocks' contracts: each answers within its bound, at a time of its choosing,
    // with any data ----
    // weight unit and sorter: one `done` per `start`, within L_WEIGH and L_SORT clocks, none
    // otherwise (`grip_formal_answer`, after this module)
    grip_formal_answer #(.L(L_WEIGH)) f_weigh (
        .clock(clock), .reset(\weigh.reset ), .start(\weigh.start ), .done(\weigh.done )
    );
    grip_formal_answer #(.L(L_SORT)) f_sort (
        .clock(clock), .reset(\sorter.reset ), .start(\sorter.start ), .done(\sorter.done )
    );
    // resampler's table: idle within L_DRAW clocks of its last push or clear
    reg [7:0] f_draw_t = 8'd0;
    always @(posedge clock)
        if (\draw.push  || \draw.clear ) f_draw_t <= 8'd1;
        else if (f_draw_t != 8'hff) f_draw_t <= f_draw_t + 8'd1;
    always @(*) if (f_draw_t >= L_DRAW) assume(!\draw.busy );
    // resampler and diffuser: within L_RESAMPLE clocks of their start both idle, with a child
    // written for every sample
    reg [7:0] f_resample_t = 8'd0;
    always @(posedge clock)
        if (\resampler.start ) f_resample_t <= 8'd1;
        else if (f_resample_t != 8'hff) f_resample_t <= f_resample_t + 8'd1;
    always @(*)
        if (f_resample_t >= L_RESAMPLE)
            assume(!\resampler.busy  && !\diffuser.busy
                   && \diffuser.written  == \resampler.samples );

    // ---- the property: a run started (the start taken) ends with DONE within BOUND clocks ----
    reg f_run = 1'b0;
    reg [15:0] f_clocks = 16'd0;
    always @(posedge clock)
        if (\start_go.q ) begin
            f_run <= 1'b1;
            f_clocks <= 16'd0;
        end else if (f_run) begin
            if (\done_flag.q ) f_run <= 1'b0;
            else f_clocks <= f_clocks + 16'd1;
        end
    always @(*)
        if (f_run) controller_done_bound: assert(f_clocks <= BOUND);
    // and a run can end (the check is not vacuous)
    always @(*) controller_run_ends: cover(f_run && \done_flag.q );
