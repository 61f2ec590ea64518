# Sourced by the restart tests. restart_case <dir> <endTime>: the bed of
# tutorials/granuFoam/shared/bed with tests/restart's parameters and
# statistics in <dir>, fields in binary (exact at a restart point),
# startFrom latestTime, meshed.
restart_case() {
    cp -r "$GRANU_PROJECT_DIR/tutorials/granuFoam/shared/bed" "$1" || return 1
    cp "$GRANU_PROJECT_DIR/tests/restart/caseParameters" "$1/caseParameters"
    sed -i "s/^endTime .*/endTime $2;/" "$1/caseParameters"
    cp "$GRANU_PROJECT_DIR/tests/restart/granulationStatisticsProperties" "$1/constant/"
    sed -i 's/^writeFormat .*/writeFormat     binary;/; s/^startFrom .*/startFrom       latestTime;/' "$1/system/controlDict"
    mkdir -p "$1/DEM/post"
    (cd "$1" && blockMesh > log.blockMesh 2>&1)
}
