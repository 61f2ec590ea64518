#!/bin/sh
# group: quick
# A fluidised bed heated by its air (tutorials/granuFoam/heatedFluidisedBed):
# energy balance within 1 % of the enthalpy in at every step; particle
# heating rate at 323 K inlet three times that at 303 K (5 %), and higher
# with more air, in proportion to the air flow (10 %); with conduction
# between touching particles the balance still closes and the bed heats at
# the same rate (5 %).
here="$(cd "${0%/*}" && pwd)"
command -v granuFoam >/dev/null || { echo "heatedFluidisedBed: granuFoam not found (build it, source etc/bashrc)"; exit 1; }
work="$(mktemp -d)" || exit 1
trap 'rm -rf "$work"' EXIT
cp -r "$GRANU_PROJECT_DIR/tutorials/granuFoam/heatedFluidisedBed" "$work/" || exit 1
cd "$work/heatedFluidisedBed" || exit 1
./Allrun base cool fast conduction || exit 1
python3 "$here/lib/checkHeatedFluidisedBed.py" run-base run-cool run-fast run-conduction
