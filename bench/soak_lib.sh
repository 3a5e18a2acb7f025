# The preamble bench/soak.sh and bench/mission_soak.sh share: the tree's
# root, the swarmrl binary, the network-namespace helpers, and usage() and
# die() named for the script that sources it.
#   source "$(dirname "$0")/soak_lib.sh" LAST   (LAST: the usage text's last line)
# shellcheck shell=bash
soak_script="$0"
soak_usage_last=$1
here="$(cd "$(dirname "$soak_script")" && pwd)"
root="$(dirname "$here")"
swarmrl="${SWARMRL:-$root/build/release/bin/swarmrl}"
# shellcheck source=../tests/system/netns.sh
source "$root/tests/system/netns.sh"

usage() { sed -n "2,${soak_usage_last}p" "$soak_script" | sed 's/^# \{0,1\}//' >&2; exit 2; }
die() { echo "$(basename "$soak_script"): $*" >&2; exit 2; }
