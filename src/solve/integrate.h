/* Integrators along s: the report's fixed-step classical RK4 and GSL's
 * adaptive and implicit steppers behind one small interface. */
#ifndef FLANGE_INTEGRATE_H
#define FLANGE_INTEGRATE_H

#include <signal.h>
#include <stddef.h>

/* Right-hand side: dx/ds at (s, x).  Returns FL_OK or a status code; a
 * non-OK status stops the run and is reported with s. */
typedef int (*integ_rhs)(double s, const double *x, double *dxds, void *ctx);

/* Called at s = from, then every `every` (and at `to`).  Non-OK stops. */
typedef int (*integ_out)(double s, const double *x, void *ctx);

enum integ_method {
    INTEG_RK4,       /* classical fixed step (default) */
    INTEG_RKF45, INTEG_RKCK, INTEG_RK8PD,      /* GSL adaptive explicit */
    INTEG_MSBDF, INTEG_RK4IMP, INTEG_BSIMP,    /* GSL implicit, FD Jacobian */
    INTEG_NMETHODS
};

typedef struct integ_opts {
    enum integ_method method;
    double from, to;
    double step;         /* RK4 step; initial step for adaptive methods */
    double every;        /* output spacing; <= 0 means every step */
    double rtol, atol;   /* adaptive methods */
    double hmin;         /* smallest step before FL_ESTEP; <= 0: automatic,
                            INTEG_HMIN_REL * max(1, to - from) */
    volatile sig_atomic_t *interrupt;  /* checked every step; FL_EINTR */
} integ_opts_t;

#define INTEG_RTOL_DEFAULT 1e-6
#define INTEG_ATOL_DEFAULT 1e-9
#define INTEG_HMIN_REL     1e-10

typedef struct integ_report {
    double s;            /* where the run stopped (the end on success); for a
                            failed right-hand side, the s it was evaluated at */
    double h;            /* the last step size tried */
    size_t nsteps;       /* accepted steps */
    size_t nevals;       /* right-hand-side evaluations (Jacobians included) */
    size_t nout;         /* output points delivered */
    int status;
} integ_report_t;

/* Parse a method name ("rk4", "rkf45", ...); -1 if unknown. */
int integ_method_from_name(const char *name);
const char *integ_method_name(enum integ_method m);
/* The names, space-separated, for error messages. */
const char *integ_method_names(void);
/* 1 for the methods that use rtol/atol. */
int integ_method_adaptive(enum integ_method m);
void integ_opts_default(integ_opts_t *o);

/* Integrate x (dim values, updated in place) from o->from to o->to
 * (to >= from).  Returns FL_OK or the status that stopped the run (also in
 * rep->status, with rep->s); FL_EINVAL for bad options, FL_ENOMEM. */
int integ_run(integ_rhs rhs, void *ctx, size_t dim, double *x,
              const integ_opts_t *o, integ_out out, void *octx,
              integ_report_t *rep);

#endif
