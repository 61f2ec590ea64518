# Sourced by the restart tests.
# restart_case <dir> <endTime> [<case> <parameters> <statistics>]: a case
# folder (default tutorials/granuFoam/shared/bed with tests/restart's
# caseParameters and granulationStatisticsProperties) copied to <dir> with
# those parameters and statistics, ending at <endTime>, fields in binary
# (exact at a restart point), startFrom latestTime, meshed.
restart_case() {
    local here="$GRANU_PROJECT_DIR/tests/restart"
    local case="${3:-$GRANU_PROJECT_DIR/tutorials/granuFoam/shared/bed}"
    local parameters="${4:-$here/caseParameters}"
    local statistics="${5:-$here/granulationStatisticsProperties}"
    cp -r "$case" "$1" || return 1
    cp "$parameters" "$1/caseParameters"
    sed -i "s/^endTime .*/endTime $2;/" "$1/caseParameters"
    cp "$statistics" "$1/constant/granulationStatisticsProperties"
    sed -i 's/^writeFormat .*/writeFormat     binary;/; s/^startFrom .*/startFrom       latestTime;/' "$1/system/controlDict"
    mkdir -p "$1/DEM/post"
    (cd "$1" && blockMesh > log.blockMesh 2>&1)
}
