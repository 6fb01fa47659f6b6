# Shared by tools/anytime.sh and tools/anytime_composite.sh (source it).
#   stage_job JOB BUDGET_LINE [LABEL [THREADS]]
#       writes JOB with its budget replaced by BUDGET_LINE (e.g. "max_total_seconds: 300"), and with
#       THREADS its parallel.threads, to .LABEL-NAME-PID.yaml beside JOB (so its relative paths stay
#       valid; LABEL defaults to "anytime") and prints that file's path; the same JOB and LABEL give
#       the same path within one script run, so two runs of one job at once need two labels. JOB's
#       parallel section, if it has one, may hold nothing but threads when THREADS is given.
stage_job() {
    local job="$1" dir base st label="${3:-anytime}" threads="${4:-}"
    dir="$(cd "$(dirname "$job")" && pwd)"
    base="$(basename "$job" .yaml)"
    st="$dir/.$label-$base-$$.yaml"
    local drop=(-e '^budget:' -e '^  max_samples:' -e '^  max_seconds:' -e '^  max_total_seconds:' -e '^  max_tiles:')
    [ -n "$threads" ] && drop+=(-e '^parallel:' -e '^  threads:')
    grep -v "${drop[@]}" "$job" > "$st"
    printf 'budget:\n  %s\n' "$2" >> "$st"
    [ -n "$threads" ] && printf 'parallel:\n  threads: %s\n' "$threads" >> "$st"
    echo "$st"
}
