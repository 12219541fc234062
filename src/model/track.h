/* Track schedules (MODEL.md sec. 6): piecewise-linear curvature and cant
 * along s, exact heading, and the frame force from speed and cant. */
#ifndef FLANGE_TRACK_H
#define FLANGE_TRACK_H

#include <stddef.h>

enum track_seg_kind { TRACK_TANGENT, TRACK_SPIRAL, TRACK_CURVE };

typedef struct track_seg {
    enum track_seg_kind kind;
    double s0, len;       /* start and length */
    double k0, k1;        /* curvature at start and end (equal unless spiral) */
    double c0, c1;        /* cant at start and end */
    double h0;            /* heading at s0 (integral of curvature from 0) */
} track_seg_t;

enum track_force_mode {
    TRACK_FORCE_NONE,     /* P = 0 */
    TRACK_FORCE_CONST,    /* P = constant */
    TRACK_FORCE_SPEED,    /* P = Wb*(V^2 kappa/g - cant/G) */
    TRACK_FORCE_FN        /* P = user function of s */
};

/* A user frame force: set *P, return FL_OK or a status code. */
typedef int (*track_force_fn)(void *ctx, double s, double *P);

typedef struct track {
    size_t nseg;
    track_seg_t *seg;
    double length;
    enum track_force_mode force_mode;
    double P;                               /* TRACK_FORCE_CONST */
    double speed, body_weight, gauge, gravity; /* TRACK_FORCE_SPEED */
    track_force_fn force_fn;                /* TRACK_FORCE_FN */
    void *force_ctx;
} track_t;

/* Build from segment kinds, lengths, curvatures and cants as the user gave
 * them (track.c resolves spirals and headings).  Copies segs. */
track_t *track_new(const track_seg_t *segs, size_t n, int *status);
/* One constant curve of curvature 1/R (R may be negative; R = HUGE_VAL or 0
 * curvature for tangent) and the given length. */
track_t *track_constant(double kappa, double length);
void track_free(track_t *t);

double track_length(const track_t *t);
/* Beyond either end the track continues with its end curvature and cant. */
double track_curvature(const track_t *t, double s);
double track_heading(const track_t *t, double s);
double track_cant(const track_t *t, double s);
int track_force(const track_t *t, double s, double *P);

/* Everything a two-axle vehicle centred at s with half wheelbase a needs:
 * curvature at s+a and s-a, th1 = heading(s+a)-heading(s),
 * th2 = heading(s)-heading(s-a). */
void track_axles(const track_t *t, double s, double a,
                 double *k1, double *k2, double *th1, double *th2);

#endif
