/* signal_probe: the MPI program behind the findings in tools/slurm/README.md.
 *
 *   mpicc -O1 -o /tmp/signal_probe tools/slurm/signal_probe.c
 *   srun --mpi=pmix -n 2 /tmp/signal_probe [EXIT_CODE [DIE_RANK DIE_AFTER_S]]
 *
 * Every rank prints "rank R pid P start", then one line per signal it receives (SIGUSR1,
 * SIGUSR2, SIGTERM, SIGCONT, SIGINT, SIGHUP are caught), with the wall-clock time in seconds:
 *   rank 0 t=1797590953.794 got User defined signal 1
 * SIGKILL cannot be caught: its time is when srun reports the task "Killed".
 * EXIT_CODE 0 (default): keep running whatever arrives. EXIT_CODE > 0: on SIGUSR1 or SIGTERM,
 * "checkpoint" for CKPT seconds (env, default 0; env CKPT0 overrides it on rank 0), call
 * MPI_Finalize (unless env NOFIN is set) and exit EXIT_CODE, as a Bolt rank does with 75.
 * DIE_RANK / DIE_AFTER_S: that rank kills itself with SIGKILL after DIE_AFTER_S seconds. */
#include <mpi.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static volatile sig_atomic_t pending[65];

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_REALTIME, &t);
    return t.tv_sec + t.tv_nsec * 1e-9;
}

static void on_signal(int s) { pending[s]++; }

int main(int argc, char **argv) {
    MPI_Init(&argc, &argv);
    double start = now();
    int rank;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    int code = argc > 1 ? atoi(argv[1]) : 0;
    int die_rank = argc > 2 ? atoi(argv[2]) : -1;
    double die_after = argc > 3 ? atof(argv[3]) : 1e9;
    const int caught[] = {SIGUSR1, SIGUSR2, SIGTERM, SIGCONT, SIGINT, SIGHUP};
    for (unsigned i = 0; i < sizeof caught / sizeof *caught; i++) {
        struct sigaction sa;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_signal;
        sigaction(caught[i], &sa, 0);
    }
    printf("rank %d pid %d start\n", rank, getpid());
    fflush(stdout);
    for (;;) {
        usleep(10000);
        for (int s = 1; s < 65; s++) {
            while (pending[s] > 0) {
                pending[s]--;
                printf("rank %d t=%.3f got %s\n", rank, now(), strsignal(s));
                fflush(stdout);
                if (code && (s == SIGUSR1 || s == SIGTERM)) {
                    double d = getenv("CKPT") ? atof(getenv("CKPT")) : 0;
                    if (rank == 0 && getenv("CKPT0")) d = atof(getenv("CKPT0"));
                    printf("rank %d t=%.3f checkpoint %.1f s\n", rank, now(), d);
                    fflush(stdout);
                    usleep((useconds_t)(d * 1e6)); /* a further signal cuts this short */
                    printf("rank %d t=%.3f exit %d\n", rank, now(), code);
                    fflush(stdout);
                    if (!getenv("NOFIN")) MPI_Finalize();
                    _exit(code);
                }
            }
        }
        if (rank == die_rank && now() - start > die_after) {
            printf("rank %d kill -9 self\n", rank);
            fflush(stdout);
            kill(getpid(), SIGKILL);
        }
    }
}
