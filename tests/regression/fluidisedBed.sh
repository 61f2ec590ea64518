#!/bin/sh
# group: quick
# The bed of tutorials/granuFoam/fluidisedBed (short mode) at four velocities
# below and two above minimum fluidisation: time-averaged pressure drop within
# 3 % of bed weight over area; U_mf off the simulated curve within 15 % of
# Wen & Yu.
here="$(cd "${0%/*}" && pwd)"
command -v granuFoam >/dev/null || { echo "fluidisedBed: granuFoam not found (build it, source etc/bashrc)"; exit 1; }
work="$(mktemp -d)" || exit 1
trap 'rm -rf "$work"' EXIT
cp -r "$GRANU_PROJECT_DIR/tutorials/granuFoam/shared" "$GRANU_PROJECT_DIR/tutorials/granuFoam/fluidisedBed" "$work/" || exit 1
"$work/fluidisedBed/Allrun" -short || exit 1
python3 "$here/lib/checkFluidisedBed.py" "$work/fluidisedBed/run"
