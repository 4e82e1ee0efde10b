# The fleet beyond one loopback, for scripts/launch.sh (sourced): every process on an
# emulated host of its own (--hosts, --loss, --netem), Cyclone's own packet loss on loopback
# (--dds-loss), DDS Security (--secure). launch.sh calls hosts_parse_option for these
# options, hosts_setup once before it starts processes, process_prefix LABEL for the
# command prefix of each process (fills PROCESS_PREFIX) and hosts_cleanup when it ends.
# shellcheck source=scripts/lib/netns.sh
source "$(dirname "${BASH_SOURCE[0]}")/netns.sh"

hosts=0
hosts_loss=0
hosts_netem=""
hosts_dds_loss=""
hosts_secure=""
hosts_prefix=""
hosts_config_dir=""
PROCESS_PREFIX=()

hosts_die() { echo "launch: $*" >&2; exit 2; }

# Parses one option at "$1" (value at "$2"); sets HOSTS_SHIFT to the words it used.
hosts_parse_option() {
  case "$1" in
    --hosts) hosts=1; HOSTS_SHIFT=1 ;;
    --loss) hosts_loss="${2:?--loss needs a percentage}"; HOSTS_SHIFT=2 ;;
    --netem) hosts_netem="${2:?--netem needs tc netem arguments}"; HOSTS_SHIFT=2 ;;
    --dds-loss) hosts_dds_loss="${2:?--dds-loss needs a percentage}"; HOSTS_SHIFT=2 ;;
    --secure) hosts_secure="${2:?--secure needs the folder of scripts/make-certs.sh}"; HOSTS_SHIFT=2 ;;
  esac
}

# Labels of the processes and their host index on 10.77.0.0/24.
hosts_index() {  # label
  case "$1" in
    sim) echo 1 ;;
    coordinator) echo 2 ;;
    r*) echo $((20 + ${1#r})) ;;
  esac
}

hosts_setup() {  # out robot_id...
  local out="$1"
  shift
  rm -f "$out/netns"
  local labels=(sim coordinator) id
  for id in "$@"; do labels+=("r$id"); done
  [[ "$hosts_loss" =~ ^[0-9]+$ ]] && [ "$hosts_loss" -le 100 ] ||
    hosts_die "--loss: $hosts_loss is not a percentage in 0..100"
  if [ -n "$hosts_dds_loss" ]; then
    [[ "$hosts_dds_loss" =~ ^[0-9]+$ ]] && [ "$hosts_dds_loss" -le 100 ] ||
      hosts_die "--dds-loss: $hosts_dds_loss is not a percentage in 0..100"
  fi
  if [ "$hosts" -eq 0 ] && { [ "$hosts_loss" != 0 ] || [ -n "$hosts_netem" ]; }; then
    hosts_die "--loss and --netem act on emulated hosts: add --hosts (or use --dds-loss on loopback)"
  fi
  if [ -n "$hosts_secure" ]; then
    [ -f "$hosts_secure/governance.p7s" ] ||
      hosts_die "--secure: $hosts_secure/governance.p7s not found (make it with scripts/make-certs.sh $hosts_secure)"
    for id in "${labels[@]}"; do
      [ -f "$hosts_secure/$id/permissions.p7s" ] ||
        hosts_die "--secure: $hosts_secure/$id/permissions.p7s not found: no identity for $id (scripts/make-certs.sh $hosts_secure --robots ...)"
    done
  fi
  [ "$hosts" -eq 0 ] && [ -z "$hosts_secure" ] && [ -z "$hosts_dds_loss" ] && return 0

  hosts_config_dir="$out/dds"
  rm -rf "$hosts_config_dir"
  mkdir -p "$hosts_config_dir"
  local gen="$(dirname "${BASH_SOURCE[0]}")/dds_config.sh" base="" peers="" label
  if [ "$hosts" -eq 1 ]; then
    local reason
    reason="$(netns_unavailable_reason)"
    [ -z "$reason" ] || hosts_die "$reason"
    netns_reap_stale
    hosts_prefix="tcf-$$"
    local entries=()
    for label in "${labels[@]}"; do
      entries+=("$label:$(hosts_index "$label")")
      peers+="${peers:+,}$(netns_address "$(hosts_index "$label")")"
    done
    # Their names for tests and tools, then the watchdog: it removes the namespaces even if
    # this script is killed while making them.
    printf '%s\n' "$hosts_prefix-br" "${labels[@]/#/$hosts_prefix-}" >"$out/netns"
    netns_watchdog "$$" "$hosts_prefix" "$out/logs/netns-watchdog.log"
    netns_create "$hosts_prefix" "$hosts_loss" "$hosts_netem" "${entries[@]}" || exit 2
    echo "launch: emulated hosts ${hosts_prefix}-{$(IFS=,; echo "${labels[*]}")} on $NETNS_SUBNET.0/24," \
      "UDP loss ${hosts_loss} %${hosts_netem:+, netem $hosts_netem}"
  else
    base="${CYCLONEDDS_URI#file://}"
    [ -f "$base" ] || hosts_die "--secure/--dds-loss need CYCLONEDDS_URI to name a file ($CYCLONEDDS_URI)"
  fi
  local args=()
  [ -n "$base" ] && args+=(--base "$base")
  [ -n "$peers" ] && args+=(--interface eth0 --peers "$peers")
  [ -n "$hosts_dds_loss" ] && args+=(--xmit-loss-percent "$hosts_dds_loss")
  for label in "${labels[@]}"; do
    local identity=()
    [ -n "$hosts_secure" ] && identity=(--secure "$hosts_secure" --identity "$label")
    bash "$gen" "${args[@]}" "${identity[@]}" >"$hosts_config_dir/$label.xml" || exit 2
  done
}

# The command prefix of process LABEL: its namespace and its DDS configuration.
process_prefix() {  # label
  PROCESS_PREFIX=()
  [ -n "$hosts_prefix" ] && PROCESS_PREFIX=(ip netns exec "$hosts_prefix-$1")
  [ -n "$hosts_config_dir" ] &&
    PROCESS_PREFIX+=(env "CYCLONEDDS_URI=file://$hosts_config_dir/$1.xml")
  return 0
}

hosts_cleanup() {
  [ -z "$hosts_prefix" ] && return 0
  if [ "$hosts_loss" != 0 ]; then
    echo "launch: emulated hosts $(netns_loss_counts "$hosts_prefix") UDP datagrams" \
      "(--loss $hosts_loss %)"
  fi
  netns_teardown "$hosts_prefix"
  return 0
}
