# Sourced by topSprayGranulatorTrends*.sh. run_trends OPTIONS... runs
# tutorials/study/topSprayDOE/designPoints/Allrun with OPTIONS into this
# scratch folder (not the source tree) and checks its results with
# checkTopSprayTrends.py (what it checks: that file's docstring).
run_trends() {
    command -v granuFoam > /dev/null || { echo "topSprayGranulatorTrends: granuFoam not found (build it, source etc/bashrc)"; exit 1; }
    "$GRANU_PROJECT_DIR/tutorials/study/topSprayDOE/designPoints/Allrun" -work "$(pwd)/runs" \
        -results "$(pwd)/results" -schedule "$(pwd)/mechanisticSchedule" "$@" > log.designPoints 2>&1 \
        || { tail -20 log.designPoints; echo "topSprayGranulatorTrends: FAIL (designPoints/Allrun)"; exit 1; }
    cat log.designPoints
    python3 "$GRANU_PROJECT_DIR/tests/regression/lib/checkTopSprayTrends.py" results
}
