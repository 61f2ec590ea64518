#!/bin/sh
# group: quick
# One particle held in a hot air stream (tutorials/granuFoam/heatedParticle)
# against the lumped-capacitance solution with h from the selected Nusselt
# correlation, Ranz-Marshall and Gunn: fitted time constant within 1 %,
# temperature within 1 % of the initial difference over five time
# constants; a coupling interval twice the particle time constant stays
# stable and exact at the coupling times; walls at a fixed temperature
# enter the energy balance.
here="$(cd "${0%/*}" && pwd)"
command -v granuFoam >/dev/null || { echo "heatedParticle: granuFoam not found (build it, source etc/bashrc)"; exit 1; }
work="$(mktemp -d)" || exit 1
trap 'rm -rf "$work"' EXIT
cp -r "$GRANU_PROJECT_DIR/tutorials/granuFoam/heatedParticle" "$work/" || exit 1
cd "$work/heatedParticle" || exit 1
./Allrun RanzMarshall Gunn longInterval heatedWalls || exit 1
python3 "$here/lib/checkHeatedParticle.py" run-RanzMarshall run-Gunn run-longInterval run-heatedWalls
