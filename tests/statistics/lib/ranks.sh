# Sourced by the statistics regression scripts: run_on_1_and_2_ranks CASE
# copies tests/statistics/CASE to ranks1/ and ranks2/, runs granuDEM serial
# and on 2 MPI ranks, and checks that LIGGGHTS really split the domain.
run_on_1_and_2_ranks() {
    local case=$1 ranks
    command -v granuDEM > /dev/null || { echo "FAIL: granuDEM not found"; exit 1; }
    for ranks in 1 2; do
        cp -r "$GRANU_PROJECT_DIR/tests/statistics/$case" "ranks$ranks"
        ( cd "ranks$ranks"
          if [ $ranks = 1 ]; then granuDEM; else mpirun -np 2 granuDEM -parallel; fi > log.granuDEM 2>&1 ) \
            || { tail -20 "ranks$ranks/log.granuDEM"; echo "FAIL: granuDEM on $ranks rank(s)"; exit 1; }
    done
    grep -q "2 by 1 by 1 MPI processor grid" ranks2/log.liggghts || { echo "FAIL: LIGGGHTS did not run on 2 ranks"; exit 1; }
}
