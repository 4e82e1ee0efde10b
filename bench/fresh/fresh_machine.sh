#!/usr/bin/env bash
# The newcomer's path, measured: a fresh Debian 12 (debootstrap --variant=minbase bookworm)
# root with git and a clean clone of this repo's current branch, then, inside it,
# `bash scripts/launch.sh` exactly as the README prints it (package install, build, the
# 16T-3R mission). Prints one JSON object: wall and CPU time of the package install
# (scripts/setup.sh), the build (scripts/build.sh), the mission, the total, and the load
# average around each phase. Manual benchmark: needs root, debootstrap and the Debian mirror.
# Removes the root (unmounting /proc, /dev, /dev/shm first) on exit, also on failure.
#
#   bench/fresh/fresh_machine.sh [--root DIR] [--mirror URL] [--domain N] [--keep] [--log FILE]
#                                [--base-tar FILE]
#
# --root DIR     where the fresh system goes; must not exist (default /work/fresh)
# --mirror URL   Debian mirror (default: the first URI of /etc/apt/sources.list*)
# --domain N     DDS domain id of the mission (default 0)
# --base-tar F   unpack this tar of an untouched debootstrap root instead of running
#                debootstrap (repeat runs; make it with tar -C ROOT -cf F .)
# --keep         keep the root afterwards (unmounted) instead of removing it
# --log FILE     the newcomer's terminal, each line with its time since the start
#                (default: <root>.log)
set -euo pipefail

repo="$(cd "$(dirname "$0")/../.." && pwd)"
root=/work/fresh
mirror=""
domain=0
keep=0
log=""
base_tar=""
usage() { awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; }
die() { echo "fresh_machine: $*" >&2; exit 2; }
while [ $# -gt 0 ]; do
  case "$1" in
    -h | --help) usage; exit 0 ;;
    --root) root="${2:?--root needs a value}"; shift 2 ;;
    --mirror) mirror="${2:?--mirror needs a value}"; shift 2 ;;
    --domain) domain="${2:?--domain needs a value}"; shift 2 ;;
    --keep) keep=1; shift ;;
    --base-tar) base_tar="${2:?--base-tar needs a value}"; shift 2 ;;
    --log) log="${2:?--log needs a value}"; shift 2 ;;
    *) die "unknown option $1 (see --help)" ;;
  esac
done
[ "$(id -u)" -eq 0 ] || die "needs root (debootstrap, chroot, mount)"
command -v debootstrap >/dev/null || die "debootstrap missing: apt-get install debootstrap"
[ -e "$root" ] && die "--root: $root exists; remove it or give another"
[[ "$domain" =~ ^[0-9]+$ ]] && [ "$domain" -le 230 ] || die "--domain: $domain is not in 0..230"
if [ -z "$mirror" ]; then
  mirror="$(cat /etc/apt/sources.list /etc/apt/sources.list.d/*.sources /etc/apt/sources.list.d/*.list 2>/dev/null |
    awk '/^URIs:/ { print $2; exit } /^deb / { for (i = 2; i <= NF; i++) if ($i ~ /^http/) { print $i; exit } }' || true)"
  [ -n "$mirror" ] || die "no Debian mirror in /etc/apt/sources.list*; give --mirror"
fi
[ -n "$log" ] || log="$root.log"
branch="$(git -C "$repo" rev-parse --abbrev-ref HEAD)"
commit="$(git -C "$repo" rev-parse HEAD)"
git_dir="$(git -C "$repo" rev-parse --path-format=absolute --git-common-dir)"

mounted=()
cleanup() {
  local status=$? i
  trap - EXIT INT TERM
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do umount "${mounted[$i]}" || umount -l "${mounted[$i]}"; done
  if [ "$keep" -eq 0 ] && [ -d "$root" ]; then
    # Never remove through a mount that is still there.
    if grep -q " $root/" /proc/mounts; then
      echo "fresh_machine: $root still has mounts, not removed" >&2
    else
      rm -rf --one-file-system "$root"
    fi
  fi
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT TERM
say() { echo "fresh_machine: $*" >&2; }
seconds_since() { awk -v s="$1" -v e="$EPOCHREALTIME" 'BEGIN { printf "%.1f", e - s }'; }

t=$EPOCHREALTIME
if [ -n "$base_tar" ]; then
  say "unpacking $base_tar into $root (not counted)"
  mkdir -p "$root"
  tar -C "$root" -xf "$base_tar" || die "--base-tar: $base_tar: cannot unpack"
else
  say "debootstrap bookworm from $mirror into $root (not counted)"
  debootstrap --variant=minbase bookworm "$root" "$mirror" >"$root.debootstrap.log" 2>&1 ||
    die "debootstrap failed (see $root.debootstrap.log)"
  rm -f "$root.debootstrap.log"
fi
debootstrap_s=$(seconds_since "$t")
for m in proc dev dev/shm; do
  case "$m" in
    proc) mount -t proc proc "$root/proc" ;;
    dev) mount --bind /dev "$root/dev" ;;
    dev/shm) mount -t tmpfs -o mode=1777 shm "$root/dev/shm" ;;  # POSIX shared memory, not the host's
  esac
  mounted+=("$root/$m")
done
cr() { chroot "$root" /usr/bin/env -i HOME=/root PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
  LANG=C.UTF-8 "$@"; }

say "git inside, a clean clone of $branch ($commit) in /root/tcf (not counted: the newcomer has both)"
cr bash -c 'DEBIAN_FRONTEND=noninteractive apt-get update -qq &&
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends git ca-certificates >/dev/null &&
  apt-get clean && rm -rf /var/lib/apt/lists/*' || die "installing git in the root failed"
git clone -q --branch "$branch" "$git_dir" "$root/root/tcf"
cp "$repo/bench/fresh/phase_times.sh" "$root/tmp/phase_times.sh"

say "timed: bash scripts/launch.sh --domain $domain (terminal in $log)"
load_before=$(cut -d' ' -f1 /proc/loadavg)
t0=$EPOCHREALTIME
status=0
cr BASH_ENV=/tmp/phase_times.sh TCF_PHASE_LOG=/tmp/phases.jsonl \
  CYCLONEDDS_URI=file:///root/tcf/configs/dds/loopback.xml \
  bash -c 'cd /root/tcf && TIMEFORMAT="TOTAL %R %U %S" && time bash scripts/launch.sh --domain '"$domain" 2>&1 |
  while IFS= read -r line; do printf '%7.1f %s\n' "$(seconds_since "$t0")" "$line"; done >"$log" || status=$?
total_s=$(seconds_since "$t0")
load_after=$(cut -d' ' -f1 /proc/loadavg)
[ "$status" -eq 0 ] || { tail -n 20 "$log" >&2; die "the newcomer's launch.sh failed (exit $status); see $log"; }

phase() { grep "\"phase\": \"$1\"" "$root/tmp/phases.jsonl" | tail -n 1; }
setup_json="$(phase setup.sh)"
build_json="$(phase build.sh)"
[ -n "$setup_json" ] && [ -n "$build_json" ] || die "no phase times in $root/tmp/phases.jsonl"
field() { sed -n "s/.*\"$2\": \([0-9.]*\).*/\1/p" <<<"$1"; }
read -r _ total_wall total_user total_sys < <(awk '$2 == "TOTAL"' "$log" | cut -c9-)
mission_start=$(awk '/launch: .*robots \[/ { print $1; exit }' "$log")
report="$root/root/tcf/out/16T-3R/report.json"
objects=$(grep -c 'Building C' "$log" || true)
cpu_total=$(awk -v u="$total_user" -v s="$total_sys" 'BEGIN { printf "%.1f", u + s }')
mission_cpu=$(awk -v t="$cpu_total" -v a="$(field "$setup_json" cpu_s)" -v b="$(field "$build_json" cpu_s)" \
  'BEGIN { printf "%.1f", t - a - b }')
cat <<EOF
{
  "benchmark": "fresh_machine",
  "commit": "$commit",
  "branch": "$branch",
  "mirror": "$mirror",
  "cores": $(nproc),
  "prepare_s_not_counted": $debootstrap_s,
  "command": "bash scripts/launch.sh --domain $domain",
  "setup": $setup_json,
  "build": $build_json,
  "build_objects": $objects,
  "build_wall_on_2_idle_cores_s": $(awk -v c="$(field "$build_json" cpu_s)" 'BEGIN { printf "%.0f", c / 2 }'),
  "mission_wall_s": $(awk -v s="$mission_start" -v e="$total_wall" 'BEGIN { printf "%.1f", e - s }'),
  "mission_cpu_s": $mission_cpu,
  "mission_report_wall_time_s": $(sed -n 's/^  "wall_time_s": \([0-9.eE+-]*\),*$/\1/p' "$report"),
  "mission_completed": $(grep -q '^  "completed": true' "$report" && echo true || echo false),
  "total_wall_s": $total_wall,
  "total_cpu_s": $cpu_total,
  "load_before": $load_before,
  "load_after": $load_after
}
EOF
