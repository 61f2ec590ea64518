#!/bin/sh
# group: full
# The trends of the top-spray granulator over Table 6.3's design points
# (issue 7): tutorials/study/topSprayDOE/designPoints/Allrun runs the scene
# (5000 scaled particles, 1 s of air, statistics from 0.5 s) at all six
# points, two at a time, into this scratch folder (not the source tree), and
# lib/checkTopSprayTrends.py checks: bed expansion grows and the Bottom/Top
# ratio falls with the air flow at 303 and at 323 K; R_Tp(323 K)/R_Tp(303 K)
# = (T_in - T_0) ratio 3.03 within 1e-5 (same flow at both temperatures:
# the heat equations are linear in T - T_0), with the same particle
# numbers. topSprayGranulatorTrendsShort.sh is the quick set's short mode.
# Full group: about 12 min alone on 2 cores (245 s of CPU a
# point); 56 min on the shared machine (the designPoints README).
. "$GRANU_PROJECT_DIR/tests/regression/lib/topSprayTrends.sh"
run_trends
