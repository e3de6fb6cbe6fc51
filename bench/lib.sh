# Sourced first by the bench scripts whose first argument is [TOOL]: it moves to the repository
# root and sets $tool (the script's $1, default build/tool/shaderbake, as an absolute path) and
# $work (a fresh temporary folder, removed on exit; a script with more to clean sets its own
# EXIT trap).
cd "$(dirname "${BASH_SOURCE[0]}")/.."
tool=$(realpath "${1:-build/tool/shaderbake}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
