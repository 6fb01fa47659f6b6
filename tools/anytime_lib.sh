# Shared by tools/anytime.sh and tools/anytime_composite.sh (source it).
#   stage_job JOB BUDGET_LINE   writes JOB with its budget replaced by BUDGET_LINE (e.g.
#                               "max_total_seconds: 300") to .anytime-NAME-PID.yaml beside JOB (so its
#                               relative paths stay valid) and prints that file's path; the same
#                               JOB gives the same path within one script run.
stage_job() {
    local job="$1" dir base st
    dir="$(cd "$(dirname "$job")" && pwd)"
    base="$(basename "$job" .yaml)"
    st="$dir/.anytime-$base-$$.yaml"
    grep -v -e '^budget:' -e '^  max_samples:' -e '^  max_seconds:' -e '^  max_total_seconds:' -e '^  max_tiles:' "$job" > "$st"
    printf 'budget:\n  %s\n' "$2" >> "$st"
    echo "$st"
}
