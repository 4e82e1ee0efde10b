#!/usr/bin/env bash
# Emulated hosts: one network namespace per process, each joined by a veth pair to a bridge
# that lives in a namespace of its own, addresses 10.77.0.0/24 inside those namespaces only
# (the root namespace gains nothing). Names carry the launcher's pid, "tcf-<pid>-<label>",
# so that whatever a killed launcher left behind is found and removed: by the watchdog it
# starts (which outlives a SIGKILL), and by the next launcher or test (netns_reap_stale).
#
# Sourced by scripts/launch.sh; also a command for tests and by hand:
#   netns.sh --check            exit 0 when namespaces can be made here, else 2 and why
#   netns.sh --reap-stale       remove namespaces of launchers that are no longer running
#   netns.sh --teardown PREFIX  remove PREFIX-* namespaces (and stop the processes in them)
#   netns.sh --watch PID PREFIX wait for PID to end, then --teardown PREFIX
#   netns.sh --list PREFIX      print the PREFIX-* namespaces

NETNS_SUBNET="10.77.0"

# Why namespaces cannot be used here (empty when they can).
netns_unavailable_reason() {
  [ "$(id -u)" -eq 0 ] || { echo "--hosts needs root (network namespaces); run as root"; return; }
  command -v ip >/dev/null || { echo "--hosts needs 'ip' (Debian package iproute2)"; return; }
  ip netns list >/dev/null 2>&1 || { echo "--hosts: 'ip netns' does not work here"; return; }
  local probe="tcf-$$-probe"
  if ! ip netns add "$probe" 2>/dev/null; then
    echo "--hosts: cannot create a network namespace (ip netns add failed)"
    return
  fi
  if ! ip -n "$probe" link add br0 type bridge 2>/dev/null; then
    ip netns del "$probe" 2>/dev/null
    echo "--hosts: cannot create a bridge inside a namespace (kernel without bridge support)"
    return
  fi
  ip netns del "$probe"
}

netns_list() {  # prefix
  ip netns list 2>/dev/null | awk '{print $1}' | grep -E "^$1-" || true
}

# Stops the processes still inside (by pid: TERM, then KILL) and deletes every PREFIX-*.
netns_teardown() {  # prefix
  local names pids ns
  names="$(netns_list "$1")"
  [ -n "$names" ] || return 0
  netns_pids() { local ns; for ns in $names; do ip netns pids "$ns" 2>/dev/null; done; }
  pids="$(netns_pids)"
  if [ -n "$pids" ]; then
    kill -TERM $pids 2>/dev/null
    for _ in $(seq 20); do
      pids="$(netns_pids)"
      [ -z "$pids" ] && break
      sleep 0.1
    done
    [ -n "$pids" ] && kill -KILL $pids 2>/dev/null
  fi
  for ns in $names; do echo "netns del $ns"; done | ip -force -batch - 2>/dev/null || true
}

# Namespaces "tcf-<pid>-*" whose launcher pid no longer runs belong to nobody.
netns_reap_stale() {
  local pid
  for pid in $(ip netns list 2>/dev/null | sed -n 's/^tcf-\([0-9][0-9]*\)-.*/\1/p' | sort -u); do
    kill -0 "$pid" 2>/dev/null || netns_teardown "tcf-$pid"
  done
}

netns_address() {  # index (1..254)
  echo "$NETNS_SUBNET.$1"
}

# Creates PREFIX-br with bridge br0, then one namespace per "label:index" with eth0 at
# 10.77.0.<index>/24 on the bridge. LOSS (percent, 0 = none) of the UDP datagrams each
# namespace receives on eth0 is dropped by nftables: on input, because a drop on output
# fails the sender's sendmsg (EPERM), which the sender notices: no silent loss (measured:
# 10 % "lost" on output ran as fast as no loss at all). NETEM (tc netem arguments)
# is applied to eth0 where the kernel has netem.
netns_create() {  # prefix loss netem label:index...
  local prefix="$1" loss="$2" netem="$3"
  shift 3
  local br="$prefix-br" entry label index ns
  # Batches of `ip` commands: one process per namespace rather than one per command (each
  # costs tens of ms on a loaded machine).
  {
    echo "netns add $br"
    for entry in "$@"; do echo "netns add $prefix-${entry%%:*}"; done
  } | ip -batch - || return 1
  printf '%s\n' "link set lo up" "link add br0 type bridge" "link set br0 up" |
    ip -n "$br" -batch - || return 1
  for entry in "$@"; do
    label="${entry%%:*}"
    index="${entry##*:}"
    # eth0 is made inside the process's namespace, its peer moved straight into the
    # bridge's: the root namespace never sees either end.
    printf '%s\n' "link set lo up" "link add eth0 type veth peer name v-$label netns $br" \
      "addr add $(netns_address "$index")/24 dev eth0" "link set eth0 up" |
      ip -n "$prefix-$label" -batch - || return 1
  done
  for entry in "$@"; do
    printf '%s\n' "link set v-${entry%%:*} master br0" "link set v-${entry%%:*} up"
  done | ip -n "$br" -batch - || return 1
  for entry in "$@"; do
    label="${entry%%:*}"
    ns="$prefix-$label"
    if [ "$loss" != 0 ]; then
      ip netns exec "$ns" nft -f - <<EOF || return 1
table inet tcf_loss {
  chain in {
    type filter hook input priority 0; policy accept;
    iifname "eth0" meta l4proto udp counter
    iifname "eth0" meta l4proto udp numgen random mod 100 < $loss counter drop
  }
}
EOF
    fi
    if [ -n "$netem" ]; then
      local err
      # shellcheck disable=SC2086  # netem arguments are words: "delay 20ms 5ms"
      if ! err="$(ip netns exec "$ns" tc qdisc add dev eth0 root netem $netem 2>&1)"; then
        echo "--netem: tc netem failed ($err): this kernel has no netem qdisc (sch_netem);" \
          "--loss works without it, through nftables" >&2
        return 2
      fi
    fi
  done
}

# "sent N dropped M" UDP datagrams of the PREFIX-* hosts with a loss rule, summed.
netns_loss_counts() {  # prefix
  local ns sent=0 dropped=0 counts
  for ns in $(netns_list "$1"); do
    counts="$(ip netns exec "$ns" nft list table inet tcf_loss 2>/dev/null |
      sed -n 's/.*counter packets \([0-9]*\).*/\1/p' | tr '\n' ' ')"
    [ -n "$counts" ] || continue
    set -- "$1" $counts
    sent=$((sent + $2))
    dropped=$((dropped + $3))
  done
  echo "sent $sent dropped $dropped"
}

# Starts a watchdog in its own session: when PID ends (even by SIGKILL) it tears PREFIX down.
# Not a child of the caller (a subshell forks it and exits), so that the caller's `wait`
# does not wait for it.
netns_watchdog() {  # pid prefix log
  (setsid bash "${BASH_SOURCE[0]}" --watch "$1" "$2" >>"$3" 2>&1 </dev/null &)
}

if [ "${BASH_SOURCE[0]}" = "$0" ]; then
  set -uo pipefail
  case "${1:-}" in
    --check)
      reason="$(netns_unavailable_reason)"
      [ -z "$reason" ] && exit 0
      echo "$reason" >&2
      exit 2
      ;;
    --reap-stale) netns_reap_stale ;;
    --teardown) netns_teardown "${2:?--teardown needs a prefix}" ;;
    --list) netns_list "${2:?--list needs a prefix}" ;;
    --watch)
      pid="${2:?--watch needs a pid}"
      prefix="${3:?--watch needs a prefix}"
      while kill -0 "$pid" 2>/dev/null; do sleep 0.2; done
      if [ -n "$(netns_list "$prefix")" ]; then
        echo "netns watchdog: launcher $pid is gone, removing $prefix-*"
        netns_teardown "$prefix"
      fi
      ;;
    -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//' ;;
    *) echo "netns.sh: unknown command '${1:-}' (see --help)" >&2; exit 2 ;;
  esac
fi
