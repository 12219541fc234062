/* Integrators along s.
 *
 * RK4 is the report's classical fixed-step Runge-Kutta, written out here:
 * GSL's gsl_odeiv2_step_rk4 estimates its error by step doubling, which
 * costs three times the evaluations for a step we do not control anyway.
 * The other methods run GSL's evolve loop one step at a time so that the
 * interrupt flag is polled every step, every output point is reached
 * exactly (evolve_apply clamps its last step to the target) and every
 * status is checked.  The right-hand side never raises: it returns a
 * status, which the GSL wrapper turns into GSL_EBADFUNC. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include "model/status.h"
#include "solve/integrate.h"

static const char *const method_names[INTEG_NMETHODS] = {
    [INTEG_RK4] = "rk4", [INTEG_RKF45] = "rkf45", [INTEG_RKCK] = "rkck",
    [INTEG_RK8PD] = "rk8pd", [INTEG_MSBDF] = "msbdf",
    [INTEG_RK4IMP] = "rk4imp", [INTEG_BSIMP] = "bsimp",
};

int integ_method_from_name(const char *name)
{
    for (int m = 0; name && m < INTEG_NMETHODS; m++)
        if (strcmp(name, method_names[m]) == 0)
            return m;
    return -1;
}

const char *integ_method_name(enum integ_method m)
{
    return (unsigned)m < INTEG_NMETHODS ? method_names[m] : "unknown";
}

const char *integ_method_names(void)
{
    return "rk4, rkf45, rkck, rk8pd, msbdf, rk4imp, bsimp";
}

int integ_method_adaptive(enum integ_method m)
{
    return m != INTEG_RK4 && (unsigned)m < INTEG_NMETHODS;
}

void integ_opts_default(integ_opts_t *o)
{
    memset(o, 0, sizeof *o);
    o->method = INTEG_RK4;
    o->step = 1.0;
    o->every = 0;
    o->rtol = INTEG_RTOL_DEFAULT;
    o->atol = INTEG_ATOL_DEFAULT;
}

/* Output points from + k*every (computed, not accumulated, so they are
 * exact multiples), and `to` last.  A point within a hair of `to` is `to`. */
typedef struct sched {
    double from, to, every;
    size_t k;
    double next;
} sched_t;

static void sched_advance(sched_t *p)
{
    if (p->every <= 0) {
        p->next = p->to;
        return;
    }
    p->k++;
    p->next = p->from + (double)p->k * p->every;
    if (p->next >= p->to - 1e-9 * p->every)
        p->next = p->to;
}

static void sched_init(sched_t *p, const integ_opts_t *o)
{
    p->from = o->from;
    p->to = o->to;
    p->every = o->every;
    p->k = 0;
    sched_advance(p);
}

static int all_finite(const double *x, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(x[i]))
            return 0;
    return 1;
}

static int interrupted(const integ_opts_t *o)
{
    return o->interrupt && *o->interrupt;
}

static int validate(size_t dim, const double *x, const integ_opts_t *o)
{
    if (dim == 0 || !x || (unsigned)o->method >= INTEG_NMETHODS)
        return FL_EINVAL;
    if (!isfinite(o->from) || !isfinite(o->to) || !(o->to >= o->from))
        return FL_EINVAL;
    if (!(o->step > 0) || !isfinite(o->step) || !isfinite(o->every))
        return FL_EINVAL;
    /* a fixed step or output spacing that cannot advance s loops forever */
    {
        double least = 64 * DBL_EPSILON * fmax(fabs(o->from), fabs(o->to));
        if (o->step <= least ||
            (o->every > 0 && o->every <= least))
            return FL_EINVAL;
    }
    if (integ_method_adaptive(o->method) &&
        (!(o->rtol >= 0) || !(o->atol >= 0) || !(o->rtol + o->atol > 0) ||
         !isfinite(o->rtol) || !isfinite(o->atol)))
        return FL_EINVAL;
    return FL_OK;
}

static int fail(integ_report_t *rep, int status, double s)
{
    rep->status = status;
    rep->s = s;
    return status;
}

static int emit(integ_out out, void *octx, double s, const double *x,
                integ_report_t *rep)
{
    int st = out ? out(s, x, octx) : FL_OK;
    rep->nout++;
    return st;
}

/* After an accepted step to s: count it, check the state, and deliver the
 * output point if s is one (or every step is one). */
static int accepted(sched_t *p, const integ_opts_t *o, integ_out out,
                    void *octx, double s, const double *x, size_t dim,
                    integ_report_t *rep)
{
    int st;
    rep->nsteps++;
    if (!all_finite(x, dim))
        return fail(rep, FL_ENONFINITE, s);
    if (s == p->next || o->every <= 0) {
        if ((st = emit(out, octx, s, x, rep)) != FL_OK)
            return fail(rep, st, s);
        if (s == p->next)
            sched_advance(p);
    }
    return FL_OK;
}

/* ---- classical RK4 ---- */

static int run_rk4(integ_rhs rhs, void *ctx, size_t dim, double *x,
                   const integ_opts_t *o, integ_out out, void *octx,
                   integ_report_t *rep)
{
    double *w = malloc(5 * dim * sizeof *w);
    double *k1 = w, *k2 = w + dim, *k3 = w + 2 * dim, *k4 = w + 3 * dim;
    double *xt = w + 4 * dim;
    const double h = o->step;
    double s = o->from;
    size_t j = 0;      /* grid points from + j*h passed so far */
    sched_t p;
    int st;

    if (!w)
        return fail(rep, FL_ENOMEM, s);
    sched_init(&p, o);
    if ((st = emit(out, octx, s, x, rep)) != FL_OK)
        goto done;
    while (s < o->to) {
        /* the next stop is the next grid point or output point, whichever
         * comes first; the two merge when they (nearly) coincide */
        double g = o->from + (double)(j + 1) * h, target, hh, hm;
        double tol = fmax(1e-9 * h, 4 * DBL_EPSILON * fabs(g));
        if (g >= p.next - tol) {
            target = p.next;
            if (fabs(g - p.next) <= tol)
                j++;
        } else {
            target = g;
            j++;
        }
        if (interrupted(o)) { st = fail(rep, FL_EINTR, s); goto done; }
        hh = target - s;
        hm = s + 0.5 * hh;
        rep->h = hh;
        if ((st = rhs(s, x, k1, ctx)) != FL_OK) { fail(rep, st, s); goto done; }
        for (size_t i = 0; i < dim; i++) xt[i] = x[i] + 0.5 * hh * k1[i];
        if ((st = rhs(hm, xt, k2, ctx)) != FL_OK) { fail(rep, st, hm); goto done; }
        for (size_t i = 0; i < dim; i++) xt[i] = x[i] + 0.5 * hh * k2[i];
        if ((st = rhs(hm, xt, k3, ctx)) != FL_OK) { fail(rep, st, hm); goto done; }
        for (size_t i = 0; i < dim; i++) xt[i] = x[i] + hh * k3[i];
        if ((st = rhs(target, xt, k4, ctx)) != FL_OK) { fail(rep, st, target); goto done; }
        rep->nevals += 4;
        for (size_t i = 0; i < dim; i++)
            x[i] += hh / 6 * (k1[i] + 2 * (k2[i] + k3[i]) + k4[i]);
        s = target;
        if ((st = accepted(&p, o, out, octx, s, x, dim, rep)) != FL_OK)
            goto done;
    }
    rep->s = s;
done:
    free(w);
    return rep->status = st;
}

/* ---- GSL steppers ---- */

typedef struct gsl_ctx {
    integ_rhs rhs;
    void *ctx;
    size_t dim;
    integ_report_t *rep;
    int status;          /* the right-hand side's status when it failed */
    double s_failed;     /* and where */
    double *f0, *f1, *yt;
} gsl_ctx_t;

static int gsl_fn(double s, const double y[], double dydt[], void *params)
{
    gsl_ctx_t *c = params;
    int st = c->rhs(s, y, dydt, c->ctx);
    c->rep->nevals++;
    if (st != FL_OK) {
        c->status = st;
        c->s_failed = s;
        return GSL_EBADFUNC;
    }
    return GSL_SUCCESS;
}

/* Forward-difference Jacobian for the implicit methods.  The increment is
 * sqrt(eps) relative to the value, with a floor so that a zero component
 * (a centred wheelset) still gets an increment well above the round-off of
 * the creepage solve. */
static int gsl_jac(double s, const double y[], double *dfdy, double dfdt[],
                   void *params)
{
    gsl_ctx_t *c = params;
    const size_t n = c->dim;
    const double r = sqrt(DBL_EPSILON);
    double ds;
    int st;

    if ((st = gsl_fn(s, y, c->f0, c)) != GSL_SUCCESS)
        return st;
    memcpy(c->yt, y, n * sizeof *y);
    for (size_t j = 0; j < n; j++) {
        double d = r * fmax(fabs(y[j]), 1e-3);
        volatile double yj = y[j] + d;   /* the increment actually taken */
        d = yj - y[j];
        c->yt[j] = yj;
        if ((st = gsl_fn(s, c->yt, c->f1, c)) != GSL_SUCCESS)
            return st;
        c->yt[j] = y[j];
        for (size_t i = 0; i < n; i++)
            dfdy[i * n + j] = (c->f1[i] - c->f0[i]) / d;
    }
    {
        volatile double st1 = s + r * fmax(fabs(s), 1.0);
        ds = st1 - s;
        if ((st = gsl_fn(st1, y, c->f1, c)) != GSL_SUCCESS)
            return st;
    }
    for (size_t i = 0; i < n; i++)
        dfdt[i] = (c->f1[i] - c->f0[i]) / ds;
    return GSL_SUCCESS;
}

static const gsl_odeiv2_step_type *gsl_type(enum integ_method m)
{
    switch (m) {
    case INTEG_RKF45: return gsl_odeiv2_step_rkf45;
    case INTEG_RKCK: return gsl_odeiv2_step_rkck;
    case INTEG_RK8PD: return gsl_odeiv2_step_rk8pd;
    case INTEG_MSBDF: return gsl_odeiv2_step_msbdf;
    case INTEG_RK4IMP: return gsl_odeiv2_step_rk4imp;
    case INTEG_BSIMP: return gsl_odeiv2_step_bsimp;
    default: return NULL;
    }
}

/* A right-hand side that fails at a trial point (a too-long trial step that
 * runs off the profile or beyond the yaw guard) is retried with a shorter
 * step; only a failure that persists down to hmin stops the run.  Errors of
 * user code and interrupts stop it at once. */
static int retryable(int status)
{
    return status != FL_ECALLBACK && status != FL_EINTR && status != FL_ENOMEM;
}

static int run_gsl(integ_rhs rhs, void *ctx, size_t dim, double *x,
                   const integ_opts_t *o, integ_out out, void *octx,
                   integ_report_t *rep)
{
    gsl_ctx_t c = { rhs, ctx, dim, rep, FL_OK, 0, NULL, NULL, NULL };
    gsl_odeiv2_system sys = { gsl_fn, gsl_jac, dim, &c };
    gsl_odeiv2_driver *d;
    double *w = malloc(4 * dim * sizeof *w);
    double *x0;
    const double hmin = o->hmin > 0 ? o->hmin
                                    : INTEG_HMIN_REL * fmax(1.0, o->to - o->from);
    double s = o->from, h = o->step;
    sched_t p;
    int st = FL_OK;
    /* statuses are checked here; GSL must not abort whoever the caller is */
    gsl_error_handler_t *handler = gsl_set_error_handler_off();

    if (!w) {
        gsl_set_error_handler(handler);
        return fail(rep, FL_ENOMEM, s);
    }
    c.f0 = w; c.f1 = w + dim; c.yt = w + 2 * dim; x0 = w + 3 * dim;
    d = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_type(o->method), o->step,
                                      o->atol, o->rtol);
    if (!d) {
        free(w);
        gsl_set_error_handler(handler);
        return fail(rep, FL_ENOMEM, s);
    }
    sched_init(&p, o);
    if ((st = emit(out, octx, s, x, rep)) != FL_OK)
        goto done;
    while (s < o->to) {
        double s0 = s, h0 = h;
        size_t failed0 = d->e->failed_steps;
        int gst;

        if (interrupted(o)) { st = fail(rep, FL_EINTR, s); goto done; }
        memcpy(x0, x, dim * sizeof *x);
        c.status = FL_OK;
        gst = gsl_odeiv2_evolve_apply(d->e, d->c, d->s, &sys, &s, p.next, &h, x);
        rep->h = h;
        if (gst == GSL_EBADFUNC && c.status != FL_OK) {
            /* undo the step, reset the stepper's history, halve the step */
            memcpy(x, x0, dim * sizeof *x);
            s = s0;
            h = 0.5 * fmin(h0, p.next - s0);
            if (!retryable(c.status) || h < hmin) {
                st = fail(rep, c.status, c.s_failed);
                goto done;
            }
            if (gsl_odeiv2_evolve_reset(d->e) != GSL_SUCCESS ||
                gsl_odeiv2_step_reset(d->s) != GSL_SUCCESS) {
                st = fail(rep, FL_ESTEP, s);
                goto done;
            }
            continue;
        }
        if (gst != GSL_SUCCESS) {
            /* GSL could not meet the tolerance even at its smallest step */
            st = fail(rep, FL_ESTEP, s0);
            goto done;
        }
        if (s == p.next) {
            /* the last step was clamped to land on the output point: carry
             * on with the step in use before, unless GSL had to shrink it */
            if (d->e->failed_steps == failed0 && h < h0)
                h = h0;
        } else if (d->e->last_step < hmin) {
            st = fail(rep, FL_ESTEP, s);
            rep->h = d->e->last_step;
            goto done;
        }
        if ((st = accepted(&p, o, out, octx, s, x, dim, rep)) != FL_OK)
            goto done;
    }
    rep->s = s;
done:
    gsl_odeiv2_driver_free(d);
    free(w);
    gsl_set_error_handler(handler);
    return rep->status = st;
}

int integ_run(integ_rhs rhs, void *ctx, size_t dim, double *x,
              const integ_opts_t *o, integ_out out, void *octx,
              integ_report_t *rep)
{
    integ_report_t dummy;
    int st;
    if (!rep)
        rep = &dummy;
    memset(rep, 0, sizeof *rep);
    rep->s = o ? o->from : 0;
    if (!rhs || !o || (st = validate(dim, x, o)) != FL_OK)
        return rep->status = FL_EINVAL;
    if (!all_finite(x, dim))
        return fail(rep, FL_ENONFINITE, o->from);
    if (o->method == INTEG_RK4)
        return run_rk4(rhs, ctx, dim, x, o, out, octx, rep);
    return run_gsl(rhs, ctx, dim, x, o, out, octx, rep);
}
