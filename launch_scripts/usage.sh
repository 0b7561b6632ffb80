# Sourced by the entry points for the command-line conventions: -h/--help prints the script's
# header comment (its usage) to stdout and exits 0; an argument the script does not take prints
# what was wrong and the usage to stderr and exits 2.
#   . "$here/usage.sh"; mapnbv_help "$0" "$@"; ... mapnbv_reject "$0" "unknown option $a"

# The comment block under the shebang, without the leading '# '.
mapnbv_print_usage() { awk 'NR == 1 { next } /^#/ { sub(/^# ?/, ""); print; next } { exit }' "$1"; }

mapnbv_help() {
  local script="$1"
  shift
  for a in "$@"; do
    case "$a" in -h | --help) mapnbv_print_usage "$script"; exit 0 ;; esac
  done
}

mapnbv_reject() {
  echo "$(basename "$1"): $2" >&2
  mapnbv_print_usage "$1" >&2
  exit 2
}

# For scripts that take no arguments at all.
mapnbv_no_args() {
  local script="$1"
  shift
  mapnbv_help "$script" "$@"
  [ "$#" -eq 0 ] || mapnbv_reject "$script" "takes no arguments (got: $*)"
}
