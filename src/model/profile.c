/* Wheel profiles: conical, polynomial (Horner's rule, optionally in a
 * scaled variable) and user callbacks.  Tables live in profile_table.c. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "model/profile.h"
#include "model/status.h"

static profile_t *profile_alloc(enum profile_kind kind)
{
    profile_t *p = calloc(1, sizeof *p);
    if (!p) return NULL;
    p->kind = kind;
    p->umin = -HUGE_VAL;
    p->umax = HUGE_VAL;
    p->uscale = 1;
    return p;
}

profile_t *profile_conical(double alpha)
{
    profile_t *p = profile_alloc(PROFILE_CONICAL);
    if (p) p->alpha = alpha;
    return p;
}

profile_t *profile_poly_scaled(const double *c, size_t n, double u0, double uscale)
{
    profile_t *p;
    if (!c || n < 1 || !(uscale > 0) || !isfinite(u0) || !isfinite(uscale))
        return NULL;
    p = profile_alloc(PROFILE_POLY);
    if (!p) return NULL;
    p->c = malloc(n * sizeof *p->c);
    if (!p->c) { free(p); return NULL; }
    memcpy(p->c, c, n * sizeof *p->c);
    p->n = n;
    p->u0 = u0;
    p->uscale = uscale;
    return p;
}

profile_t *profile_poly(const double *c, size_t n)
{
    return profile_poly_scaled(c, n, 0.0, 1.0);
}

profile_t *profile_callback(profile_fn fn, void *ctx)
{
    profile_t *p;
    if (!fn) return NULL;
    p = profile_alloc(PROFILE_CALLBACK);
    if (!p) return NULL;
    p->fn = fn;
    p->ctx = ctx;
    return p;
}

void profile_free(profile_t *p)
{
    if (!p) return;
    if (p->kind == PROFILE_TABLE)
        profile_table_release(p);
    free(p->c);
    free(p->u);
    free(p->g);
    free(p);
}

/* g and g' in one pass: the derivative's Horner sum trails the value's. */
static void poly_eval(const profile_t *p, double u, double *g, double *dg)
{
    double x = (u - p->u0) / p->uscale;
    double v = p->c[p->n - 1], d = 0.0;
    for (size_t k = p->n - 1; k-- > 0;) {
        d = d * x + v;
        v = v * x + p->c[k];
    }
    *g = v;
    *dg = d / p->uscale;
}

int profile_eval(const profile_t *p, double u, double *g, double *dg)
{
    int st;
    if (isnan(u)) return FL_ENONFINITE;
    if (u < p->umin || u > p->umax) return FL_EOFFPROFILE;
    switch (p->kind) {
    case PROFILE_CONICAL:
        *g = p->alpha * u;
        *dg = p->alpha;
        break;
    case PROFILE_POLY:
        poly_eval(p, u, g, dg);
        break;
    case PROFILE_TABLE:
        return profile_table_eval(p, u, g, dg);
    case PROFILE_CALLBACK:
        st = p->fn(p->ctx, u, g, dg);
        if (st != FL_OK) return st;
        break;
    default:
        return FL_EINVAL;
    }
    return isfinite(*g) && isfinite(*dg) ? FL_OK : FL_ENONFINITE;
}
