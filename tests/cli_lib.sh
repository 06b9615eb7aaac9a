# Shared by the command-line tests (source it): a private temporary folder
# removed on exit, counted checks, and the summary that is the exit status.
#   check NAME COMMAND...   passes when COMMAND succeeds
#   finish                  prints the counts; exit 0 iff nothing failed
# CLI_LIB_ON_EXIT: extra commands for the EXIT trap (e.g. killing jobs).
TMP=$(mktemp -d)
trap "${CLI_LIB_ON_EXIT:-}"' rm -rf "$TMP"' EXIT
fails=0
pass=0
check() {  # check NAME CONDITION...
  local name="$1"; shift
  if "$@"; then pass=$((pass + 1)); else echo "FAIL: $name"; fails=$((fails + 1)); fi
}
finish() {
  echo "$pass passed, $fails failed"
  [ "$fails" -eq 0 ]
}
