/*
 * report.c: the end of a run: the table of every result, the chart points
 * (methods aggregated over scenes, with their Pareto fronts), the targets
 * (each study prints its own), and the files: CSV, the chart data read by
 * tools/bench-chart.gp, the precision table and, through gnuplot, the
 * charts.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "bench.h"

const char *bench_verdict(int ok)
{
    return ok ? "holds" : "MISSED";
}

/* One renderer's exact/native per-pixel ratios for the targets: per scene
 * and the geometric mean, also beyond the constant pigment or shader
 * (target <= 0: none set, reported as measured). */
void bench_print_exact_native(const char *num, const char *renderer, const char *constant,
                              const struct ratio_in *r, int nscenes, double target)
{
    double lr = 0, lb = 0;
    int n = 0, nb = 0;
    char tg[48];
    if (target > 0)
        snprintf(tg, sizeof(tg), "<= %g", target);
    else
        snprintf(tg, sizeof(tg), "no target");
    for (int si = 0; si < nscenes; si++) {
        const struct ratio_in *p = &r[si];
        double rb = -1, q;
        if (!p->ok)
            continue;
        if (p->ns_const >= 0 && p->ns_native > p->ns_const)
            rb = (p->ns_exact - p->ns_const) / (p->ns_native - p->ns_const);
        q = p->ns_exact / p->ns_native;
        lr += log(q);
        n++;
        if (rb > 0) {
            lb += log(rb);
            nb++;
        }
        printf("   (%s) %-10s %s exact/native per pixel %.1fx (beyond a constant %s %.1fx) "
               "[%s]: %s\n",
               num, bench_scene_names[si], renderer, q, constant, rb, tg,
               target > 0 ? bench_verdict(q <= target) : "as measured");
    }
    if (n)
        printf("   (%s) overall (geometric mean) %.1fx (beyond constant %.1fx) [%s]: %s\n", num,
               exp(lr / n), nb ? exp(lb / nb) : -1.0, tg,
               target > 0 ? bench_verdict(exp(lr / n) <= target) : "as measured");
    else
        printf("   (%s) %s: not measured\n", num, renderer);
}

/* A CSV number: empty when there is none (negative or NaN). `prec` digits,
 * %g style, or %f style when `fixed`. */
static void fmt_num(char *buf, size_t n, double v, int prec, int fixed)
{
    if (v < 0 || v != v)
        buf[0] = 0;
    else if (isinf(v))
        snprintf(buf, n, "inf");
    else if (fixed)
        snprintf(buf, n, "%.*f", prec, v);
    else
        snprintf(buf, n, "%.*g", prec, v);
}

static double row_psnr(const struct row *r)
{
    double rms = bench_err_rms(&r->e);
    return rms > 0 ? 20.0 * log10(1.0 / rms) : (double)INFINITY;
}

/* A report file is made in memory, then written whole by cli_write_text
 * (at a temporary name, renamed over the old file): no file is left half
 * written. */
struct report {
    char *buf;
    size_t len;
};

static FILE *report_open(struct report *r, const char *path)
{
    FILE *f;
    r->buf = NULL;
    r->len = 0;
    if (!(f = open_memstream(&r->buf, &r->len)))
        fprintf(stderr, PROG ": cannot write %s: %s\n", path, strerror(errno));
    return f;
}

static int report_close(struct report *r, FILE *f, const char *path)
{
    char err[1200];
    int bad = ferror(f), rc = -1;
    if (fclose(f) != 0)
        bad = 1;
    if (bad)
        fprintf(stderr, PROG ": cannot write %s: %s\n", path, strerror(ENOMEM));
    else if ((rc = cli_write_text(path, r->buf, r->len, err, sizeof(err))) < 0)
        fprintf(stderr, PROG ": cannot write %s\n", err);
    free(r->buf);
    return rc;
}

static int write_csv(const struct bench *ctx, const char *path)
{
    struct report rep;
    FILE *f = report_open(&rep, path);
    if (!f)
        return -1;
    fprintf(f, "method,scene,seconds_per_frame,ns_per_sample,max_error,rms_error,psnr,"
               "time_ratio,study,width,height,frames,error_vs,note\n");
    for (size_t i = 0; i < ctx->nrows; i++) {
        const struct row *r = &ctx->rows[i];
        char spf[32], ns[32], mx[32], rms[32], ps[32], ra[32];
        fmt_num(spf, sizeof(spf), r->spf, 6, 0);
        fmt_num(ns, sizeof(ns), r->nsps, 4, 0);
        fmt_num(ra, sizeof(ra), r->ratio, 4, 1);
        mx[0] = rms[0] = ps[0] = 0;
        if (r->has_err) {
            fmt_num(mx, sizeof(mx), r->e.max, 4, 0);
            fmt_num(rms, sizeof(rms), bench_err_rms(&r->e), 4, 0);
            fmt_num(ps, sizeof(ps), row_psnr(r), 2, 1);
        }
        fprintf(f, "%s,%s,%s,%s,%s,%s,%s,%s,%s,%d,%d,%d,%s,\"%s\"\n", r->method, r->scene, spf,
                ns, mx, rms, ps, ra, r->study, r->w, r->h, r->frames, r->errvs, r->note);
    }
    return report_close(&rep, f, path);
}

/* One chart point: a method aggregated over the scenes it ran on. */
struct agg {
    char study[16], method[40];
    enum panel panel;
    double ratio;   /* geometric mean of the time ratios */
    double rms;     /* sqrt of the mean of the scenes' mean squared errors */
    double max;
    int nscenes, pareto;
};

static size_t aggregate(const struct bench *ctx, struct agg *a, size_t cap)
{
    size_t na = 0;
    for (size_t i = 0; i < ctx->nrows; i++) {
        const struct row *r = &ctx->rows[i];
        size_t k;
        if (r->panel == PANEL_NONE || r->ratio <= 0)
            continue;
        for (k = 0; k < na; k++)
            if (!strcmp(a[k].study, r->study) && !strcmp(a[k].method, r->method))
                break;
        if (k == na) {
            if (na == cap)
                continue;
            memset(&a[na], 0, sizeof(a[na]));
            snprintf(a[na].study, sizeof(a[na].study), "%s", r->study);
            snprintf(a[na].method, sizeof(a[na].method), "%s", r->method);
            a[na].panel = r->panel;
            na++;
        }
        a[k].ratio += log(r->ratio);
        a[k].rms += bench_err_rms(&r->e) * bench_err_rms(&r->e);
        if (r->e.max > a[k].max)
            a[k].max = r->e.max;
        a[k].nscenes++;
    }
    for (size_t k = 0; k < na; k++) {
        a[k].ratio = exp(a[k].ratio / a[k].nscenes);
        a[k].rms = sqrt(a[k].rms / a[k].nscenes);
    }
    return na;
}

#define ERR_FLOOR 1e-9

static double plot_err(const struct agg *a)
{
    return a->rms > ERR_FLOOR ? a->rms : ERR_FLOOR;
}

static void mark_pareto(struct agg *a, size_t na, enum panel panel)
{
    size_t idx[64], n = 0;
    double best = INFINITY;
    for (size_t k = 0; k < na && n < 64; k++)
        if (a[k].panel == panel)
            idx[n++] = k;
    for (size_t i = 1; i < n; i++)
        for (size_t j = i; j > 0 && a[idx[j]].ratio < a[idx[j - 1]].ratio; j--) {
            size_t t = idx[j];
            idx[j] = idx[j - 1];
            idx[j - 1] = t;
        }
    for (size_t i = 0; i < n; i++) {
        double e = plot_err(&a[idx[i]]);
        if (e < best) {
            a[idx[i]].pareto = 1;
            best = e;
        }
    }
}

static const char *chart_label(const char *method, char *buf, size_t n)
{
    if (!strncmp(method, "octaves-", 8))
        snprintf(buf, n, "%d", atoi(method + 8));
    else if (!strcmp(method, "full"))
        snprintf(buf, n, "own count");
    else
        snprintf(buf, n, "%s", method);
    return buf;
}

static int close_points(const struct agg *p, const struct agg *q)
{
    double rx = p->ratio / q->ratio, ry = plot_err(p) / plot_err(q);
    return rx > 1 / 1.1 && rx < 1.1 && ry > 1 / 1.1 && ry < 1.1;
}

/* A label's box in decades of its panel's log axes. A panel of the chart
 * (tools/bench-chart.gp, 1200x560) plots about 500 x 430 pixels, a 9-point
 * character is about 6 x 12 pixels, and the script draws a label 0.8
 * character right of and 0.6 above its point: with the panel's spans in
 * decades (x: 0.5..1000 and y: 5e-10..1 for the implementation panel; the
 * points' range widened as the script does for the detail panel) that
 * gives the box. */
struct label_scale {
    double char_w, line_h; /* decades */
};

struct label_box {
    double x0, x1, y0, y1;
};

static struct label_scale label_scale_of(double xdecades, double ydecades)
{
    struct label_scale sc;
    sc.char_w = xdecades * 6.0 / 500.0;
    sc.line_h = ydecades * 12.0 / 430.0;
    return sc;
}

static struct label_box label_box_at(const struct agg *p, double ly, size_t nchar,
                                     const struct label_scale *sc)
{
    struct label_box b;
    double y = log10(plot_err(p) * ly) + 0.6 * sc->line_h;
    b.x0 = log10(p->ratio) + 0.8 * sc->char_w;
    b.x1 = b.x0 + sc->char_w * (double)nchar;
    b.y0 = y - 0.5 * sc->line_h;
    b.y1 = y + 0.5 * sc->line_h;
    return b;
}

static int boxes_meet(const struct label_box *a, const struct label_box *b)
{
    return a->x0 < b->x1 && b->x0 < a->x1 && a->y0 < b->y1 && b->y0 < a->y1;
}

static int write_chart_data(const char *dir, struct agg *a, size_t na)
{
    char path[1024], lab[128];
    struct report rep;
    FILE *f;
    if (cli_fmt(path, sizeof(path), "%s/bench-chart.dat", dir) < 0 || !(f = report_open(&rep, path)))
        return -1;
    mark_pareto(a, na, PANEL_IMPL);
    mark_pareto(a, na, PANEL_DETAIL);
    fprintf(f, "# texanim-bench chart data (read by tools/bench-chart.gp), comma-separated.\n"
               "# Blocks (gnuplot index): 0 implementation points, 1 octave-count points,\n"
               "# 2 and 3 the Pareto fronts of the two panels, 4 the preset's own octave\n"
               "# count (full detail), 5 the footprint cut.\n"
               "# label,time_ratio,plot_error,rms_error,max_error,scenes,label_y\n"
               "# label_y: the factor on plot_error where the label is drawn (1, or above or\n"
               "# below the point when an earlier label of the block would overprint it).\n"
               "# plot_error is rms_error with a floor of %g (exact methods).\n",
            ERR_FLOOR);
    for (int blk = 0; blk < 6; blk++) {
        size_t idx[64], n = 0, nshown = 0;
        struct label_box boxes[64];
        struct label_scale sc = label_scale_of(log10(1000 / 0.5), log10(1 / 5e-10));
        for (size_t k = 0; k < na && n < 64; k++) {
            const struct agg *p = &a[k];
            int in;
            switch (blk) {
            case 0: in = p->panel == PANEL_IMPL; break;
            case 1: in = p->panel == PANEL_DETAIL && !strncmp(p->method, "octaves-", 8); break;
            case 2: in = p->panel == PANEL_IMPL && p->pareto; break;
            case 3: in = p->panel == PANEL_DETAIL && p->pareto; break;
            case 4: in = p->panel == PANEL_DETAIL && !strcmp(p->method, "full"); break;
            default: in = p->panel == PANEL_DETAIL && !strcmp(p->method, "footprint"); break;
            }
            if (in)
                idx[n++] = k;
        }
        for (size_t i = 1; i < n; i++)
            for (size_t j = i; j > 0 && a[idx[j]].ratio < a[idx[j - 1]].ratio; j--) {
                size_t t = idx[j];
                idx[j] = idx[j - 1];
                idx[j - 1] = t;
            }
        if (blk == 1 && n) {
            /* the detail panel's ranges, as the script sets them */
            double x0 = INFINITY, x1 = 0, y0 = INFINITY, y1 = 0;
            for (size_t i = 0; i < n; i++) {
                x0 = fmin(x0, a[idx[i]].ratio);
                x1 = fmax(x1, a[idx[i]].ratio);
                y0 = fmin(y0, plot_err(&a[idx[i]]));
                y1 = fmax(y1, plot_err(&a[idx[i]]));
            }
            sc = label_scale_of(log10(x1 * 1.25 / (x0 / 1.25)), log10(y1 * 1.4 / (y0 / 1.4)));
        }
        if (blk)
            fprintf(f, "\n\n");
        fprintf(f, "# block %d\n", blk);
        for (size_t i = 0; i < n; i++) {
            const struct agg *p = &a[idx[i]];
            int dup = 0;
            /* points within 10% of an earlier one in both axes share its
             * entry, labelled "a = b", so that labels do not overprint */
            for (size_t j = 0; j < i && !dup; j++)
                dup = blk == 0 && close_points(&a[idx[j]], p);
            if (dup)
                continue;
            chart_label(p->method, lab, sizeof(lab));
            for (size_t j = i + 1; j < n; j++) {
                char l2[64];
                if (blk == 0 && close_points(p, &a[idx[j]]) &&
                    strlen(lab) + 3 + strlen(chart_label(a[idx[j]].method, l2, sizeof(l2))) <
                        sizeof(lab)) {
                    strcat(lab, " = ");
                    strcat(lab, l2);
                }
            }
            {
                /* the label starts right of its point (gnuplot's offset) and
                 * is placed at the first of a few heights (factors on the
                 * point's error) where its box meets no earlier label's box
                 * of the block, or where it meets the fewest */
                static const double ly_try[] = { 1, 2.5, 0.3, 6, 0.12 };
                double ly = 1;
                int best_hits = -1;
                for (size_t c = 0; c < sizeof(ly_try) / sizeof(ly_try[0]); c++) {
                    struct label_box bx = label_box_at(p, ly_try[c], strlen(lab), &sc);
                    int hits = 0;
                    for (size_t j = 0; j < nshown; j++)
                        hits += boxes_meet(&bx, &boxes[j]);
                    if (best_hits < 0 || hits < best_hits) {
                        best_hits = hits;
                        ly = ly_try[c];
                    }
                    if (!hits)
                        break;
                }
                boxes[nshown] = label_box_at(p, ly, strlen(lab), &sc);
                nshown++;
                fprintf(f, "%s,%.6g,%.6g,%.6g,%.6g,%d,%g\n", lab, p->ratio, plot_err(p), p->rms,
                        p->max, p->nscenes, ly);
            }
        }
    }
    return report_close(&rep, f, path);
}

static int write_precision_csv(const struct bench *ctx, const char *dir)
{
    char path[1024];
    struct report rep;
    FILE *f;
    if (cli_fmt(path, sizeof(path), "%s/precision.csv", dir) < 0 || !(f = report_open(&rep, path)))
        return -1;
    fprintf(f, "magnitude,float_max_error,float_eval_max_error,double_max_error,samples\n");
    for (int k = 0; k < NMAG; k++)
        fprintf(f, "%.6g,%.4g,%.4g,%.4g,%d\n", ctx->precision[k].mag, ctx->precision[k].fmax,
                ctx->precision[k].fevmax, ctx->precision[k].dmax, ctx->precision[k].samples);
    return report_close(&rep, f, path);
}

/* The gnuplot script: $TEXANIM_BENCH_CHART_GP, TA_BENCH_CHART_GP (a path
 * the build may define), or tools/bench-chart.gp found from the executable
 * (build/tools/ -> ../../tools/) or the working directory. */
static int find_chart_script(char *out, size_t n)
{
    const char *env = getenv("TEXANIM_BENCH_CHART_GP");
    char exe[1024];
    ssize_t len;
    if (env && *env && access(env, R_OK) == 0)
        return cli_fmt(out, n, "%s", env);
#ifdef TA_BENCH_CHART_GP
    if (access(TA_BENCH_CHART_GP, R_OK) == 0)
        return cli_fmt(out, n, "%s", TA_BENCH_CHART_GP);
#endif
    len = readlink("/proc/self/exe", exe, sizeof(exe) - 1);
    if (len > 0) {
        static const char *const rel[] = { "/../../tools/bench-chart.gp", "/../tools/bench-chart.gp",
                                           "/bench-chart.gp" };
        char *slash;
        exe[len] = 0;
        slash = strrchr(exe, '/');
        if (slash) {
            *slash = 0;
            for (size_t i = 0; i < sizeof(rel) / sizeof(rel[0]); i++) {
                if (cli_fmt(out, n, "%s%s", exe, rel[i]) == 0 && access(out, R_OK) == 0)
                    return 0;
            }
        }
    }
    if (cli_fmt(out, n, "tools/bench-chart.gp") == 0 && access(out, R_OK) == 0)
        return 0;
    return -1;
}

static int run_gnuplot(struct bench *ctx, const char *dir)
{
    char script[1100], var[1200];
    pid_t pid;
    int status;
    if (strchr(dir, '\'') || strchr(dir, '\\')) {
        bench_note(ctx, "chart: the directory name has a quote or backslash: gnuplot not run");
        return -1;
    }
    if (find_chart_script(script, sizeof(script)) < 0) {
        bench_note(ctx, "chart: tools/bench-chart.gp not found (set TEXANIM_BENCH_CHART_GP): "
                        "no SVG/PNG");
        return -1;
    }
    if (cli_fmt(var, sizeof(var), "dir='%s'", dir) < 0) {
        bench_note(ctx, "chart: the directory name is too long: gnuplot not run");
        return -1;
    }
    pid = fork();
    if (pid < 0)
        return -1;
    if (pid == 0) {
        execlp("gnuplot", "gnuplot", "-e", var, script, (char *)NULL);
        _exit(127);
    }
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR)
            return -1;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        bench_note(ctx, "chart: gnuplot %s (status %d)",
                   WIFEXITED(status) && WEXITSTATUS(status) == 127 ? "is not installed" : "failed",
                   status);
        return -1;
    }
    return 0;
}

/* ------------------------------------------------------------------------
 * Summary and targets
 * ------------------------------------------------------------------------ */

static void print_table(const struct bench *ctx)
{
    printf("== results by method and scene (time ratio against the study's baseline; errors "
           "in linear RGB)\n");
    printf("   %-8s %-22s %-10s %11s %9s %8s %10s %10s %8s\n", "study", "method", "scene",
           "s/frame", "ns/sample", "ratio", "max err", "rms err", "psnr");
    for (size_t i = 0; i < ctx->nrows; i++) {
        const struct row *r = &ctx->rows[i];
        char mx[24] = "", rms[24] = "", ps[24] = "";
        if (!strcmp(r->study, "noise"))
            continue;
        if (r->has_err) {
            snprintf(mx, sizeof(mx), "%.3g", r->e.max);
            snprintf(rms, sizeof(rms), "%.3g", bench_err_rms(&r->e));
            if (isinf(row_psnr(r)))
                snprintf(ps, sizeof(ps), "inf");
            else
                snprintf(ps, sizeof(ps), "%.1f", row_psnr(r));
        }
        printf("   %-8s %-22s %-10s %11.4g %9.0f %8.3f %10s %10s %8s\n", r->study, r->method,
               r->scene, r->spf, r->nsps, r->ratio, mx, rms, ps);
    }
    printf("\n");
}

static void print_aggregates(const struct agg *a, size_t na)
{
    printf("== chart points (aggregated over scenes: geometric-mean time ratio, rms of rms)\n");
    printf("   %-8s %-18s %8s %10s %10s %7s\n", "study", "method", "ratio", "rms err", "max err",
           "scenes");
    for (size_t k = 0; k < na; k++)
        printf("   %-8s %-18s %8.3f %10.3g %10.3g %7d%s\n", a[k].study, a[k].method, a[k].ratio,
               a[k].rms, a[k].max, a[k].nscenes, a[k].pareto ? "  (Pareto)" : "");
    printf("\n");
}

/* The targets: each study's lines, in the order of the issue. */
static void print_targets(const struct bench *ctx)
{
    printf("== targets\n");
    bench_noise_targets(ctx);
    bench_main_targets(ctx);
    bench_pov_targets(ctx);
    bench_rsl_targets(ctx);
    bench_glsl_summary(ctx);
    printf("\n");
}

#define MAX_AGGS 64

void bench_report(struct bench *ctx, int only)
{
    struct agg aggs[MAX_AGGS];
    size_t na;
    print_table(ctx);
    na = aggregate(ctx, aggs, MAX_AGGS);
    mark_pareto(aggs, na, PANEL_IMPL);
    mark_pareto(aggs, na, PANEL_DETAIL);
    print_aggregates(aggs, na);
    if (!only)
        print_targets(ctx);
}

int bench_write_outputs(struct bench *ctx, const char *csv, const char *chart)
{
    int fails = 0;
    if (csv && write_csv(ctx, csv) != 0)
        fails++;
    if (chart) {
        struct agg aggs[MAX_AGGS];
        size_t na = aggregate(ctx, aggs, MAX_AGGS);
        char path[1024];
        snprintf(path, sizeof(path), "%s/bench.csv", chart);
        if (write_csv(ctx, path) != 0 || write_chart_data(chart, aggs, na) != 0 ||
            write_precision_csv(ctx, chart) != 0)
            fails++;
        else if (run_gnuplot(ctx, chart) == 0)
            printf("charts: %s/bench.svg, bench.png, precision.svg, precision.png\n", chart);
        else
            printf("charts: data in %s, gnuplot not run (%s)\n", chart,
                   ctx->nnotes ? ctx->notes[ctx->nnotes - 1] : "see notes");
    }
    return fails;
}
