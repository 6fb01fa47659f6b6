#!/usr/bin/env bash
# MPI ranks end cleanly with messages still unread between them (tests/mpi/session_end.cpp):
# both ranks exit 0 within 60 s. Prints SKIP and exits 77 without mpirun, unless CI=true.
set -u
PROG="$1"
if ! command -v mpirun >/dev/null; then
    [ "${CI:-}" = true ] && { echo "FAIL: mpirun not found (CI installs openmpi-bin)"; exit 1; }
    echo "SKIP: mpirun not found (Debian openmpi-bin)"
    exit 77
fi
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=$(timeout -s KILL 60 mpirun -np 2 --oversubscribe "$PROG" 2>&1)
rc=$?
echo "$out"
if [ "$rc" -ne 0 ]; then
    [ "$rc" -eq 137 ] && echo "FAIL: the ranks did not end within 60 s (a hang at MPI_Finalize)" ||
        echo "FAIL: mpirun exited $rc"
    exit 1
fi
n=$(grep -c "ended" <<<"$out")
[ "$n" -eq 2 ] || { echo "FAIL: $n of 2 ranks ended"; exit 1; }
echo "PASS: both ranks ended with messages unread"
