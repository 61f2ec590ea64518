#!/usr/bin/env bash
# group: quick
# ./Allwmake refuses OpenFOAM headers whose version differs from the
# installed libopenfoam: a dependency cache holding a source tree of another
# Debian revision stops the build with a message naming both versions.
set -euo pipefail
. "$GRANU_PROJECT_DIR/tests/env/lib/check.sh"

installed=$(dpkg-query -W -f='${Version}' libopenfoam)
source_version=${installed%+b[0-9]*}
upstream=${source_version%-*}
fake="$PWD/deps/openfoam/openfoam-$upstream"
mkdir -p "$fake/debian" "$fake/META-INFO"
echo "openfoam ($upstream-99) unstable; urgency=medium" > "$fake/debian/changelog"
printf 'api=%s\npatch=%s\n' "${upstream%.*}" "${upstream#*.}" > "$fake/META-INFO/api-info"

set +e
out=$(GRANU_DEPS_DIR="$PWD/deps" "$GRANU_PROJECT_DIR/Allwmake" 2>&1)
status=$?
set -e
echo "$out" | tail -3
[ $status -ne 0 ] || { echo "FAIL: Allwmake accepted mismatched headers"; exit 1; }
check_contains "message" "$out" "are version $upstream-99"
check_contains "message" "$out" "installed libopenfoam is $installed"
