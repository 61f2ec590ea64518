# Sourced by the bad-input regression scripts. The script sets
#   label     its name, for the messages
#   work      the scratch folder holding one case folder per refusal
#   leftover  path, relative to a case, that a refused run must not leave
# and failures=0; expect_refusal counts failed refusals in it.

# expect_refusal <name> <pattern>...: granuFoam fails in $work/<name> and
# every pattern is in its output, and nothing is left at $leftover
expect_refusal() {
    name="$1"; shift
    (cd "$work/$name" && granuFoam > log.granuFoam 2>&1)
    rc=$?
    ok=1
    [ "$rc" -ne 0 ] || ok=0
    for pattern in "$@"
    do
        grep -q -- "$pattern" "$work/$name/log.granuFoam" || { ok=0; echo "$label: $name: message lacks '$pattern'"; }
    done
    [ ! -e "$work/$name/$leftover" ] || { ok=0; echo "$label: $name: left $leftover"; }
    if [ "$ok" -eq 1 ]
    then
        echo "$label: $name: exit $rc, message: $(grep -m1 -A3 'FATAL' "$work/$name/log.granuFoam" | tail -n +2 | tr -s '\n ' ' ' | cut -c1-220) PASS"
    else
        echo "$label: $name: exit $rc FAIL"; failures=$((failures + 1))
        tail -15 "$work/$name/log.granuFoam"
    fi
}
