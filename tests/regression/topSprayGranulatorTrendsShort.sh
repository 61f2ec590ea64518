#!/bin/sh
# group: quick
# The short mode of topSprayGranulatorTrends.sh (issue 7's checks in the
# quick set): three design points, 80 and 130 m3/h at 303 K and 80 m3/h at
# 323 K, 0.5 s of air each with the statistics from 0.25 s (the full test:
# six points, 1 s, from 0.5 s). Checks the same: bed expansion grows and the
# Bottom/Top ratio falls from 80 to 130 m3/h; R_Tp(323 K)/R_Tp(303 K) at 80
# m3/h equals the (T_in - T_0) ratio 3.03 within 1e-5, with the same
# particle numbers at both temperatures. Measured: expansion 1.876 and
# 2.972, Bottom/Top 1.19 and 0.61, ratio 3.03046 against 3.03046 (1.6e-8);
# 249, 251 and 117 s of wall time for the points (two at a time, with a
# CFD-DEM run on the same 2 cores).
. "$GRANU_PROJECT_DIR/tests/regression/lib/topSprayTrends.sh"
run_trends -points "80 303 130 303 80 323" -endTime 0.5 -averagingStart 0.25
