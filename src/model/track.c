/* Track geometry: piecewise-linear curvature and cant, exact heading. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "model/status.h"
#include "model/track.h"

/* PLACEHOLDER for the schedule issue: only constant curves so far. */
track_t *track_new(const track_seg_t *segs, size_t n, int *status)
{
    (void)segs; (void)n;
    if (status) *status = FL_EINVAL;
    return NULL;
}

track_t *track_constant(double kappa, double length)
{
    track_t *t = calloc(1, sizeof *t);
    if (!t) return NULL;
    t->seg = calloc(1, sizeof *t->seg);
    if (!t->seg) { free(t); return NULL; }
    t->nseg = 1;
    t->seg[0] = (track_seg_t){ TRACK_CURVE, 0, length, kappa, kappa, 0, 0, 0 };
    t->length = length;
    t->force_mode = TRACK_FORCE_NONE;
    return t;
}

void track_free(track_t *t)
{
    if (!t) return;
    free(t->seg);
    free(t);
}

double track_length(const track_t *t) { return t->length; }

/* The segment that holds s; the first or last one beyond the ends. */
static const track_seg_t *seg_at(const track_t *t, double s)
{
    size_t lo = 0, hi = t->nseg;
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (s < t->seg[mid].s0) hi = mid; else lo = mid;
    }
    return &t->seg[lo];
}

double track_curvature(const track_t *t, double s)
{
    const track_seg_t *g = seg_at(t, s);
    double x = s - g->s0;
    if (x <= 0) return g->k0;
    if (x >= g->len) return g->k1;
    return g->k0 + (g->k1 - g->k0) * x / g->len;
}

double track_heading(const track_t *t, double s)
{
    const track_seg_t *g = seg_at(t, s);
    double x = s - g->s0;
    if (x <= 0) return g->h0 + g->k0 * x;
    if (x >= g->len)
        return g->h0 + 0.5 * (g->k0 + g->k1) * g->len + g->k1 * (x - g->len);
    return g->h0 + g->k0 * x + 0.5 * (g->k1 - g->k0) * x * x / g->len;
}

double track_cant(const track_t *t, double s)
{
    const track_seg_t *g = seg_at(t, s);
    double x = s - g->s0;
    if (x <= 0) return g->c0;
    if (x >= g->len) return g->c1;
    return g->c0 + (g->c1 - g->c0) * x / g->len;
}

int track_force(const track_t *t, double s, double *P)
{
    switch (t->force_mode) {
    case TRACK_FORCE_NONE: *P = 0; return FL_OK;
    case TRACK_FORCE_CONST: *P = t->P; return FL_OK;
    case TRACK_FORCE_SPEED:
        *P = t->body_weight * (t->speed * t->speed * track_curvature(t, s) / t->gravity
                               - track_cant(t, s) / t->gauge);
        return FL_OK;
    case TRACK_FORCE_FN:
        return t->force_fn(t->force_ctx, s, P);
    }
    return FL_EINVAL;
}

void track_axles(const track_t *t, double s, double a,
                 double *k1, double *k2, double *th1, double *th2)
{
    double h = track_heading(t, s);
    *k1 = track_curvature(t, s + a);
    *k2 = track_curvature(t, s - a);
    *th1 = track_heading(t, s + a) - h;
    *th2 = h - track_heading(t, s - a);
}
