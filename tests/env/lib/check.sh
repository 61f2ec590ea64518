# Small assertions for the env tests (sourced). Each prints what it compared.
check_command() {
    # check_command NAME: NAME is on PATH
    local path
    path=$(command -v "$1") || { echo "FAIL: command '$1' not found on PATH"; exit 1; }
    echo "ok: $1 -> $path"
}
check_equal() {
    # check_equal WHAT MEASURED EXPECTED
    [ "$2" = "$3" ] || { echo "FAIL: $1: got '$2', expected '$3'"; exit 1; }
    echo "ok: $1 = $2"
}
check_contains() {
    # check_contains WHAT TEXT WORD
    [[ $2 == *"$3"* ]] || { echo "FAIL: $1: '$3' not in: $2"; exit 1; }
    echo "ok: $1 contains '$3'"
}
