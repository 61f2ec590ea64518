#!/usr/bin/env bash
# group: quick
# decomposePar with the simple, hierarchical and scotch methods on a
# 20 x 20 x 10 box: every method gives 2 non-empty processors whose cells add
# up to the 4000 of the mesh; simple and hierarchical split it exactly in
# half; scotch (the library built by ./Allwmake, not Debian's dummy) balances
# within 2 %. A parallel checkMesh on 2 ranks then counts 4000 cells.
set -euo pipefail
. "$GRANU_PROJECT_DIR/tests/env/lib/check.sh"

cp -r "$GRANU_PROJECT_DIR/tests/env/cases/box" box
cd box
blockMesh > log.blockMesh 2>&1

cells_of() { sed -n 's/^ *cells: *\([0-9]*\).*/\1/p' "$1" | head -1; }

for method in simple hierarchical scotch; do
    cp "system/decomposeParDict.$method" system/decomposeParDict
    decomposePar -force > "log.decomposePar.$method" 2>&1 \
        || { tail -20 "log.decomposePar.$method"; echo "FAIL: decomposePar ($method)"; exit 1; }
    n0=$(sed -n '/^Processor 0/,/^Processor 1/s/^ *Number of cells = //p' "log.decomposePar.$method")
    n1=$(sed -n '/^Processor 1/,$s/^ *Number of cells = //p' "log.decomposePar.$method" | head -1)
    check_equal "$method: total cells" "$((n0 + n1))" 4000
    [ "$n0" -gt 0 ] && [ "$n1" -gt 0 ] || { echo "FAIL: $method: empty processor ($n0, $n1)"; exit 1; }
    imbalance=$(( (n0 > n1 ? n0 - n1 : n1 - n0) * 1000 / 4000 ))   # per mille
    case $method in
    scotch) [ $imbalance -le 20 ] || { echo "FAIL: scotch imbalance $imbalance per mille > 20"; exit 1; }
            echo "ok: scotch: $n0 + $n1 cells, imbalance $imbalance per mille (limit 20)" ;;
    *)      check_equal "$method: cells on processor 0" "$n0" 2000 ;;
    esac
done

# The last decomposition (scotch) runs in parallel with Debian's Open MPI Pstream.
mpirun -np 2 checkMesh -parallel > log.checkMesh 2>&1 || { tail -20 log.checkMesh; echo "FAIL: parallel checkMesh"; exit 1; }
check_equal "cells counted by checkMesh -parallel on 2 ranks" "$(cells_of log.checkMesh)" 4000
