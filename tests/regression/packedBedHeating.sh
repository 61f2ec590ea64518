#!/bin/sh
# group: quick
# A fixed bed heated by hot air (tutorials/granuFoam/packedBedHeating)
# against the Schumann two-temperature plug-flow model with the Gunn heat
# transfer coefficient: outlet air temperature history within 0.10 of the
# inlet-to-bed difference, bed Nusselt number fitted to it within 10 % of
# Gunn's; energy balance within 1 % of the enthalpy in.
here="$(cd "${0%/*}" && pwd)"
command -v granuFoam >/dev/null || { echo "packedBedHeating: granuFoam not found (build it, source etc/bashrc)"; exit 1; }
work="$(mktemp -d)" || exit 1
trap 'rm -rf "$work"' EXIT
cp -r "$GRANU_PROJECT_DIR/tutorials/granuFoam/packedBedHeating" "$work/" || exit 1
cd "$work/packedBedHeating" || exit 1
./Allrun || exit 1
python3 "$here/lib/checkPackedBedHeating.py" run
