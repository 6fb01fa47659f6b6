# Shared by the CLI end-to-end scripts (source it after setting BOLT): pass/fail counters, the
# check helpers and the closing line.
#   ok                     count a passed check
#   bad MESSAGE...         count a failed one and print it
#   hash_of FILE           content hash of a roadmap file (bolt info --json)
#   finish NAME            print "NAME: P passed, F failed"; status 0 when nothing failed
pass=0
fail=0
ok() { pass=$((pass + 1)); }
bad() {
    echo "FAIL: $*"
    fail=$((fail + 1))
}
hash_of() { "$BOLT" info "$1" --json 2>/dev/null | python3 -c 'import json,sys; print(json.load(sys.stdin)["content_hash"])'; }
finish() {
    echo "$1: $pass passed, $fail failed"
    [ "$fail" -eq 0 ]
}
