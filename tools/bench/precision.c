/*
 * precision.c: the precision study: max |noise error| against coordinate
 * magnitude 1..1e9 for float and double (errors against the re-centred
 * double evaluation: the noise is periodic, TA_NOISE_PERIOD).
 */
#include <math.h>
#include <stdio.h>

#include "bench.h"

/* xorshift64*: deterministic random numbers in [0,1). */
static double rnd(struct bench *ctx)
{
    ctx->rng ^= ctx->rng >> 12;
    ctx->rng ^= ctx->rng << 25;
    ctx->rng ^= ctx->rng >> 27;
    return (double)((ctx->rng * 2685821657736338717ULL) >> 11) * (1.0 / 9007199254740992.0);
}

/* One coordinate at magnitude m: the true value is P k + r (P the period) (exactly, as a
 * real number); `c` is the re-centred coordinate the reference uses. */
static void prec_coord(struct bench *ctx, double m, double *xd, float *xf, double *c)
{
    double sgn = rnd(ctx) < 0.5 ? -1.0 : 1.0;
    if (m < (double)TA_NOISE_PERIOD) {
        double x = sgn * m * (1.0 + rnd(ctx));
        *xd = x;
        *c = x;
    } else {
        double k = floor(m * (1.0 + rnd(ctx)) / TA_NOISE_PERIOD);
        double r = (double)TA_NOISE_PERIOD * rnd(ctx);
        *xd = sgn * (double)TA_NOISE_PERIOD * k + r; /* one rounding */
        *c = r;
    }
    *xf = (float)*xd;
}

void bench_precision(struct bench *ctx)
{
    const int ns = ctx->quick ? 500 : 100000;
    for (int k = 0; k < NMAG; k++) {
        struct prec *p = &ctx->precision[k];
        p->mag = pow(10.0, 0.5 * k);
        p->samples = ns;
        p->fmax = p->fevmax = p->dmax = 0.0;
        for (int s = 0; s < ns; s++) {
            double xd, yd, zd, cx, cy, cz, ref, vd, vf, vfd;
            float xf, yf, zf;
            prec_coord(ctx, p->mag, &xd, &xf, &cx);
            prec_coord(ctx, p->mag, &yd, &yf, &cy);
            prec_coord(ctx, p->mag, &zd, &zf, &cz);
            ref = ta_noise3(cx, cy, cz, 0);
            vd = ta_noise3(xd, yd, zd, 0);
            vf = (double)ta_noise3f(xf, yf, zf, 0);
            vfd = ta_noise3((double)xf, (double)yf, (double)zf, 0);
            if (fabs(vd - ref) > p->dmax)
                p->dmax = fabs(vd - ref);
            if (fabs(vf - ref) > p->fmax)
                p->fmax = fabs(vf - ref);
            if (fabs(vf - vfd) > p->fevmax)
                p->fevmax = fabs(vf - vfd);
        }
    }
    printf("== precision: max |noise error| at coordinate magnitude M (%d random points each;\n"
           "   reference: the double noise at the point re-centred by whole periods of %d)\n",
           ns, TA_NOISE_PERIOD);
    printf("   %10s %14s %14s %14s\n", "M", "float", "float (eval)", "double");
    for (int k = 0; k < NMAG; k += 2)
        printf("   %10.0e %14.3g %14.3g %14.3g\n", ctx->precision[k].mag, ctx->precision[k].fmax,
               ctx->precision[k].fevmax, ctx->precision[k].dmax);
    printf("   float: ta_noise3f at the point rounded to float; float (eval): against ta_noise3 "
           "at that\n   same float point; double: ta_noise3 at the point rounded to double "
           "(0 below M = %d:\n   the point is its own reference there)\n\n", TA_NOISE_PERIOD);
}

