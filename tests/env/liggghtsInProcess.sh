#!/usr/bin/env bash
# group: quick
# LIGGGHTS runs inside a compiled project application (Test-liggghtsInProcess)
# on 1 and on 2 MPI ranks, and the positions it returns through the CFD
# coupling API match exact free fall, z0 - g t^2/2, to 1e-10 m.
set -euo pipefail
. "$GRANU_PROJECT_DIR/tests/env/lib/check.sh"

cp -r "$GRANU_PROJECT_DIR/tests/env/cases/freeFall" freeFall
cd freeFall
check_command Test-liggghtsInProcess

Test-liggghtsInProcess in.liggghts -steps 1000 -dt 1e-5 -g 9.81 -tolerance 1e-10 > log.serial 2>&1 \
    || { tail -20 log.serial; echo "FAIL: serial run"; exit 1; }
grep '^ranks' log.serial

mpirun -np 2 Test-liggghtsInProcess in.liggghts -parallel -steps 1000 -dt 1e-5 -g 9.81 -tolerance 1e-10 > log.parallel 2>&1 \
    || { tail -20 log.parallel; echo "FAIL: parallel run"; exit 1; }
grep '^ranks' log.parallel

check_equal "particles seen in serial" "$(sed -n 's/^ranks 1 particles \([0-9]*\).*/\1/p' log.serial)" 2
check_equal "particles seen on 2 ranks" "$(sed -n 's/^ranks 2 particles \([0-9]*\).*/\1/p' log.parallel)" 2
