#!/usr/bin/env bash
# group: quick
# The environment of etc/bashrc finds OpenFOAM's and Open MPI's commands, the
# project's compiled binaries, and LIGGGHTS' shared library; Debian's
# OpenFOAM binaries find their etc/ files (FOAM_ETC).
set -euo pipefail
. "$GRANU_PROJECT_DIR/tests/env/lib/check.sh"

for cmd in blockMesh decomposePar reconstructPar checkMesh foamDictionary mpirun Test-liggghtsInProcess; do
    check_command "$cmd"
done
check_equal "project binary folder" "$(dirname "$(command -v Test-liggghtsInProcess)")" "$FOAM_USER_APPBIN"

# The LIGGGHTS library resolves for the project's binary.
lib=$(ldd "$(command -v Test-liggghtsInProcess)" | awk '$1 ~ /^libliggghts/ {print $3}')
[ -n "$lib" ] && [ -f "$lib" ] || { echo "FAIL: libliggghts not resolved"; ldd "$(command -v Test-liggghtsInProcess)"; exit 1; }
echo "ok: libliggghts -> $lib"

# The real scotch decomposition library comes before Debian's dummy.
scotch=$(ldd "$(command -v decomposePar)" | awk '$1 == "libscotchDecomp.so" {print $3}')
check_equal "libscotchDecomp used by decomposePar" "$scotch" "$GRANU_DEPS_DIR/openfoam/lib/libscotchDecomp.so"

# Debian's binaries read the global controlDict from FOAM_ETC.
version=$(foamDictionary -expand -entry writeFormat "$FOAM_ETC/controlDict" 2>&1 || true)
check_contains "foamDictionary on \$FOAM_ETC/controlDict" "$version" "ascii"

# Sourcing etc/bashrc twice leaves the paths as they were.
before="$PATH|$LD_LIBRARY_PATH"
. "$GRANU_PROJECT_DIR/etc/bashrc"
check_equal "paths after a second source of etc/bashrc" "$PATH|$LD_LIBRARY_PATH" "$before"
