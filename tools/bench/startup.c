/*
 * startup.c: texanim-startup, the start-up benchmark of the CLI (issue 18).
 *
 * Runs each command of the table below ROUNDS times (21 by default), the
 * commands taking turns within a round so that a change of machine load
 * falls on all of them alike, and prints for each the median wall time and
 * the median CPU time (user + system, which machine load disturbs less)
 * and the median peak resident size (getrusage's ru_maxrss of the child),
 * and each as a ratio to `texanim render` of one 16x16 frame measured in the
 * same run. The targets: list, show, check, emit, --help and --version
 * under 10 ms and under 10 MB each. The last row, this program started
 * to do nothing, is what the machine's process creation costs alone (on a
 * loaded machine it is most of the wall time); the column CPU-floor is
 * each command's CPU time above it, in ms; the column faults the median of
 * the child's page faults (minor and major), and the row before the floor,
 * this program touching 1024 pages it has not used, gives what one such
 * page costs the machine. Figures are printed, not asserted
 * (exit 1 only when a command fails or cannot be run).
 *
 * Usage: texanim-startup TEXANIM [--runs N]
 */
#define _XOPEN_SOURCE 700
#define _DEFAULT_SOURCE /* wait4 */

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <sys/resource.h>
#include <sys/time.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#define MAX_RUNS 1001

/* This program's path (the floor row runs it). */
static char self[4096];
#define TARGET_MS 10.0
#define TARGET_MB 10.0

/* The work directory's place holder in the argument lists. */
#define WD "@WD@"
/* The run's number, in an argument (a new directory each run). */
#define RUN "@RUN@"
/* Makes this program exit at once (the floor row). */
#define FLOOR_ARG "--exit-at-once"
/* Makes this program touch PAGES fresh pages and exit (the cost of a page
 * the process has not used before, which most of a short run is made of). */
#define PAGES_ARG "--touch-fresh-pages"
#define PAGES 1024

struct cmd {
    const char *label;
    const char *args[12];
    int target; /* a start-up target applies */
    int floor;  /* this program, doing nothing: the machine's floor */
};

static const struct cmd cmds[] = {
    { "render 16x16 (reference)",
      { "render", "flame", "--frames", "1", "--size", "16x16", "--force", "--quiet", "-o",
        WD "/r-%04d.png", NULL },
      0, 0 },
    { "list", { "list", NULL }, 1, 0 },
    { "show flame", { "show", "flame", NULL }, 1, 0 },
    { "check flame", { "check", "flame", NULL }, 1, 0 },
    { "emit rsl flame", { "emit", "--backend", "rsl", "--force", "flame", "-o", WD "/rsl", NULL }, 1, 0 },
    { "emit pov flame", { "emit", "--backend", "pov", "--force", "flame", "-o", WD "/pov", NULL }, 1, 0 },
    { "emit pov flame, 1 thread",
      { "emit", "--backend", "pov", "--threads", "1", "--force", "flame", "-o", WD "/pov1", NULL },
      1, 0 },
    /* the same files made anew, none replaced (the rows above replace 17
     * files each run, which on a journalling file system costs more than
     * writing them) */
    { "emit pov flame, new dir",
      { "emit", "--backend", "pov", "flame", "-o", WD "/new-" RUN, NULL }, 0, 0 },
    { "--help", { "--help", NULL }, 1, 0 },
    { "--version", { "--version", NULL }, 1, 0 },
    { "floor + 1024 fresh pages", { PAGES_ARG, NULL }, 0, 1 },
    { "floor: an empty C program", { FLOOR_ARG, NULL }, 0, 1 }, /* last */
};
#define NCMD (sizeof(cmds) / sizeof(cmds[0]))

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* One run: wall and CPU (user + system) seconds and peak resident
 * kilobytes; 0 or -1. */
static int run_once(const char *exe, const struct cmd *c, const char *wd, int run, double *wall,
                    double *cpu, long *kb, long *faults)
{
    char store[12][4096], *argv[14];
    struct rusage ru;
    double t0;
    pid_t pid;
    int st, n;
    if (c->floor)
        exe = self;
    argv[0] = (char *)exe;
    for (n = 0; c->args[n]; n++) {
        const char *a = c->args[n];
        const char *r = strstr(a, RUN);
        if (!strncmp(a, WD, strlen(WD)))
            snprintf(store[n], sizeof(store[n]), "%s%.*s", wd,
                     (int)((r ? (size_t)(r - a) : strlen(a)) - strlen(WD)), a + strlen(WD));
        else
            snprintf(store[n], sizeof(store[n]), "%.*s", (int)(r ? (size_t)(r - a) : strlen(a)), a);
        if (r)
            snprintf(store[n] + strlen(store[n]), sizeof(store[n]) - strlen(store[n]), "%d%s",
                     run, r + strlen(RUN));
        argv[n + 1] = store[n];
    }
    argv[n + 1] = NULL;
    t0 = now_s();
    pid = fork();
    if (pid < 0) {
        fprintf(stderr, "texanim-startup: fork: %s\n", strerror(errno));
        return -1;
    }
    if (pid == 0) {
        int fd = open("/dev/null", O_WRONLY);
        if (fd >= 0) {
            dup2(fd, 1);
            dup2(fd, 2);
        }
        execv(exe, argv);
        _exit(127);
    }
    if (wait4(pid, &st, 0, &ru) != pid) {
        fprintf(stderr, "texanim-startup: wait4: %s\n", strerror(errno));
        return -1;
    }
    *wall = now_s() - t0;
    *cpu = (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec +
           (double)ru.ru_stime.tv_sec + 1e-6 * (double)ru.ru_stime.tv_usec;
    *kb = ru.ru_maxrss;
    *faults = ru.ru_minflt + ru.ru_majflt;
    if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) {
        fprintf(stderr, "texanim-startup: '%s %s' failed (status %d)\n", exe, c->label,
                WIFEXITED(st) ? WEXITSTATUS(st) : -1);
        return -1;
    }
    return 0;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof(*v), cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

int main(int argc, char **argv)
{
    static double wall[NCMD][MAX_RUNS], cpu[NCMD][MAX_RUNS], mb[NCMD][MAX_RUNS],
        flt[NCMD][MAX_RUNS];
    double mw[NCMD], mc[NCMD], mm[NCMD], mf[NCMD];
    char wd[] = "/tmp/texanim-startup.XXXXXX", cmdline[8192];
    const char *exe;
    long runs = 21;
    int r, ret = 0, over = 0;
    size_t k;
    if (argc != 2 && !(argc == 4 && !strcmp(argv[2], "--runs"))) {
        fprintf(stderr, "usage: texanim-startup TEXANIM [--runs N]\n");
        return 2;
    }
    if (argc == 2 && !strcmp(argv[1], FLOOR_ARG))
        return 0;
    if (argc == 2 && !strcmp(argv[1], PAGES_ARG)) {
        volatile char *m = malloc((size_t)PAGES * 4096 + 4096);
        size_t i;
        if (!m)
            return 1;
        for (i = 0; i < (size_t)PAGES; i++)
            m[i * 4096] = 1;
        free((void *)m);
        return 0;
    }
    exe = argv[1];
    {
        ssize_t n = readlink("/proc/self/exe", self, sizeof(self) - 1);
        if (n <= 0 || (size_t)n >= sizeof(self) - 1) {
            fprintf(stderr, "texanim-startup: cannot read /proc/self/exe\n");
            return 1;
        }
        self[n] = 0;
    }
    if (argc == 4) {
        char *end;
        runs = strtol(argv[3], &end, 10);
        if (*end || runs < 1 || runs > MAX_RUNS) {
            fprintf(stderr, "texanim-startup: --runs takes 1..%d\n", MAX_RUNS);
            return 2;
        }
    }
    if (!mkdtemp(wd)) {
        fprintf(stderr, "texanim-startup: mkdtemp: %s\n", strerror(errno));
        return 1;
    }
    /* one untimed round: the page cache holds the executable, the library
     * and the image module afterwards, as it does for a user's second call */
    for (k = 0; k < NCMD && !ret; k++) {
        double w, c;
        long kb;
        long f;
        ret = run_once(exe, &cmds[k], wd, -1, &w, &c, &kb, &f) < 0;
    }
    for (r = 0; r < runs && !ret; r++)
        for (k = 0; k < NCMD && !ret; k++) {
            long kb;
            long f;
            ret = run_once(exe, &cmds[k], wd, (int)r, &wall[k][r], &cpu[k][r], &kb, &f) < 0;
            flt[k][r] = (double)f;
            mb[k][r] = (double)kb / 1024.0;
        }
    snprintf(cmdline, sizeof(cmdline), "rm -rf '%s'", wd);
    if (system(cmdline) != 0)
        fprintf(stderr, "texanim-startup: could not remove %s\n", wd);
    if (ret)
        return 1;
    for (k = 0; k < NCMD; k++) {
        mw[k] = median(wall[k], (int)runs);
        mc[k] = median(cpu[k], (int)runs);
        mm[k] = median(mb[k], (int)runs);
        mf[k] = median(flt[k], (int)runs);
    }
    printf("texanim start-up: medians of %ld runs (%s)\n", runs, exe);
    printf("  %-26s %8s %8s %7s %7s %11s %10s %10s %10s  %s\n", "command", "wall ms", "CPU ms",
           "RSS MB", "faults", "wall/render", "CPU/render", "RSS/render", "CPU-floor",
           "target (<10 ms wall, <10 MB)");
    for (k = 0; k < NCMD; k++) {
        const char *verdict = "";
        if (cmds[k].target) {
            int ok = mw[k] * 1e3 < TARGET_MS && mm[k] < TARGET_MB;
            verdict = ok ? "met" : "NOT met";
            over += !ok;
        }
        printf("  %-26s %8.2f %8.2f %7.2f %7.0f %11.4f %10.4f %10.4f %10.2f  %s\n",
               cmds[k].label, mw[k] * 1e3, mc[k] * 1e3, mm[k], mf[k], mw[k] / mw[0],
               mc[k] / mc[0], mm[k] / mm[0], (mc[k] - mc[NCMD - 1]) * 1e3, verdict);
    }
    /* the fresh-pages row against the floor: a page's cost on this machine */
    printf("a fresh page: %.2f us of CPU (the page row's CPU time above the floor's, / %d)\n",
           (mc[NCMD - 2] - mc[NCMD - 1]) * 1e6 / PAGES, PAGES);
    printf("targets: %s\n", over ? "some NOT met" : "all met");
    return 0;
}
