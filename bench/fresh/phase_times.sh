# Sourced through BASH_ENV by every bash the newcomer's command starts (bench/fresh/
# fresh_machine.sh sets it): scripts/setup.sh and scripts/build.sh each append one JSON
# line with their wall time, the user+sys CPU time of everything they ran (bash's `times`
# counts every waited-for descendant: apt, dpkg, cmake, make, the compilers) and the load
# average at start and end, to $TCF_PHASE_LOG. The scripts themselves are not changed.
case "${0##*/}" in
  setup.sh | build.sh)
    if [ -n "${TCF_PHASE_LOG:-}" ]; then
      tcf_phase_start_s=$EPOCHREALTIME
      tcf_phase_load_start=$(cut -d' ' -f1 /proc/loadavg)
      tcf_phase_seconds() {  # "1m2.500s" -> 62.500
        awk -v t="$1" 'BEGIN { split(t, a, "m"); sub("s", "", a[2]); printf "%.3f", a[1] * 60 + a[2] }'
      }
      tcf_phase_end() {
        local status=$? own children
        # Not $(times): that would time the command substitution's subshell.
        times >"$TCF_PHASE_LOG.times"
        { read -r own; read -r children; } <"$TCF_PHASE_LOG.times"
        rm -f "$TCF_PHASE_LOG.times"
        local cpu
        cpu=$(awk -v a="$(tcf_phase_seconds "${own% *}")" -v b="$(tcf_phase_seconds "${own#* }")" \
          -v c="$(tcf_phase_seconds "${children% *}")" -v d="$(tcf_phase_seconds "${children#* }")" \
          'BEGIN { printf "%.1f", a + b + c + d }')
        printf '{"phase": "%s", "wall_s": %.1f, "cpu_s": %s, "load_start": %s, "load_end": %s, "exit": %d}\n' \
          "${0##*/}" "$(awk -v s="$tcf_phase_start_s" -v e="$EPOCHREALTIME" 'BEGIN { print e - s }')" \
          "$cpu" "$tcf_phase_load_start" "$(cut -d' ' -f1 /proc/loadavg)" "$status" >>"$TCF_PHASE_LOG"
      }
      trap tcf_phase_end EXIT
    fi
    ;;
esac
