/* Integrators against closed-form solutions: RK4's fourth order, the
 * adaptive methods' tolerance, exact output points, and every guard. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "model/status.h"
#include "solve/integrate.h"

/* ---- test problems ---- */

static int decay(double s, const double *x, double *dx, void *ctx)
{
    (void)s; (void)ctx;
    dx[0] = -x[0];
    return FL_OK;
}

static int oscillator(double s, const double *x, double *dx, void *ctx)
{
    (void)s; (void)ctx;
    dx[0] = x[1];
    dx[1] = -x[0];
    return FL_OK;
}

/* y' = -1000 (y - cos s) - sin s, y(0) = 1: the solution is cos s, but an
 * explicit method needs h < 2.8/1000 to stay stable. */
static int stiff(double s, const double *x, double *dx, void *ctx)
{
    (void)ctx;
    dx[0] = -1000 * (x[0] - cos(s)) - sin(s);
    return FL_OK;
}

/* y' = y^2, y(0) = 1: y = 1/(1 - s), singular at s = 1. */
static int blowup(double s, const double *x, double *dx, void *ctx)
{
    (void)s; (void)ctx;
    dx[0] = x[0] * x[0];
    return FL_OK;
}

/* Fails with the status in *ctx beyond s = 0.55, like a contact running
 * off its profile. */
struct failing { int status; double at; };
static int failing(double s, const double *x, double *dx, void *ctx)
{
    const struct failing *f = ctx;
    (void)x;
    if (s > f->at) return f->status;
    dx[0] = 1;
    return FL_OK;
}

/* Fails on the state: |y| beyond 0.5 (a yaw guard); y' = 1. */
static int guarded(double s, const double *x, double *dx, void *ctx)
{
    (void)s; (void)ctx;
    if (fabs(x[0]) > 0.5) return FL_EYAW;
    dx[0] = 1;
    return FL_OK;
}

static volatile sig_atomic_t flag;
struct counter { size_t n, limit; };
/* Sets the interrupt flag after `limit` evaluations, as Ctrl-C would. */
static int interrupting(double s, const double *x, double *dx, void *ctx)
{
    struct counter *c = ctx;
    if (++c->n == c->limit) flag = 1;
    return decay(s, x, dx, NULL);
}

/* ---- output recording ---- */

#define MAXOUT 64
struct outs { size_t n; double s[MAXOUT], x[MAXOUT]; double stop_at; };
static int record(double s, const double *x, void *ctx)
{
    struct outs *o = ctx;
    if (o->n < MAXOUT) { o->s[o->n] = s; o->x[o->n] = x[0]; }
    o->n++;
    if (o->stop_at > 0 && s >= o->stop_at) return FL_EIO;
    return FL_OK;
}

static integ_opts_t opts(enum integ_method m, double from, double to, double step)
{
    integ_opts_t o;
    integ_opts_default(&o);
    o.method = m;
    o.from = from;
    o.to = to;
    o.step = step;
    return o;
}

static double rk4_decay_error(double h)
{
    integ_opts_t o = opts(INTEG_RK4, 0, 2, h);
    double x[1] = { 1 };
    assert_int_equal(integ_run(decay, NULL, 1, x, &o, NULL, NULL, NULL), FL_OK);
    return fabs(x[0] - exp(-2.0));
}

static double rk4_osc_error(double h)
{
    integ_opts_t o = opts(INTEG_RK4, 0, 10, h);
    double x[2] = { 1, 0 };
    assert_int_equal(integ_run(oscillator, NULL, 2, x, &o, NULL, NULL, NULL), FL_OK);
    return hypot(x[0] - cos(10.0), x[1] + sin(10.0));
}

/* Fourth order: halving h divides the global error by 2^4 = 16; the
 * next-order term leaves the ratio within [14, 18] at these steps. */
static void rk4_order_decay(void **state)
{
    (void)state;
    for (double h = 0.2; h > 0.02; h /= 2) {
        double ratio = rk4_decay_error(h) / rk4_decay_error(h / 2);
        assert_true(ratio > 14 && ratio < 18);
    }
}

static void rk4_order_oscillator(void **state)
{
    (void)state;
    for (double h = 0.2; h > 0.02; h /= 2) {
        double ratio = rk4_osc_error(h) / rk4_osc_error(h / 2);
        assert_true(ratio > 14 && ratio < 18);
    }
}

/* Output points are from + k*every exactly, plus `to`; the steps break at
 * them and the last one is shortened to land on `to`.  The trajectory stays
 * RK4-accurate (h = 0.1 on y' = -y: error below 1e-6). */
static void rk4_output_points(void **state)
{
    integ_opts_t o = opts(INTEG_RK4, 0, 1.05, 0.1);
    integ_report_t rep;
    struct outs out = { 0 };
    double x[1] = { 1 };
    const double want[] = { 0, 0.25, 0.5, 0.75, 1.0, 1.05 };
    (void)state;
    o.every = 0.25;
    assert_int_equal(integ_run(decay, NULL, 1, x, &o, record, &out, &rep), FL_OK);
    assert_int_equal(out.n, 6);
    for (size_t i = 0; i < 6; i++) {
        assert_true(out.s[i] == want[i]);
        assert_true(fabs(out.x[i] - exp(-want[i])) < 1e-6);
    }
    /* grid 0.1 .. 1.0 (ten steps), plus stops at 0.25, 0.75 and 1.05 */
    assert_int_equal(rep.nsteps, 13);
    assert_int_equal(rep.nevals, 4 * rep.nsteps);
    assert_int_equal(rep.nout, 6);
    assert_true(rep.s == 1.05);
    assert_true(fabs(rep.h - 0.05) < 1e-12);
}

static void rk4_every_step(void **state)
{
    integ_opts_t o = opts(INTEG_RK4, 2, 3.05, 0.1);
    struct outs out = { 0 };
    double x[1] = { 1 };
    (void)state;
    o.every = 0;
    assert_int_equal(integ_run(decay, NULL, 1, x, &o, record, &out, NULL), FL_OK);
    assert_int_equal(out.n, 12);   /* from, ten full steps, the short last one */
    for (size_t i = 0; i + 1 < out.n; i++)
        assert_true(fabs(out.s[i] - (2 + 0.1 * (double)i)) < 1e-12);
    assert_true(out.s[11] == 3.05);
    assert_true(fabs(x[0] - exp(-1.05)) < 1e-6);
}

/* from == to: one output, no step. */
static void empty_interval(void **state)
{
    integ_opts_t o = opts(INTEG_RK4, 5, 5, 1);
    struct outs out = { 0 };
    integ_report_t rep;
    double x[1] = { 3 };
    (void)state;
    assert_int_equal(integ_run(decay, NULL, 1, x, &o, record, &out, &rep), FL_OK);
    assert_int_equal(out.n, 1);
    assert_int_equal(rep.nsteps, 0);
    assert_true(x[0] == 3);
}

/* The adaptive methods control the local error; on these problems (the
 * decay does not amplify it, the oscillator over 10 rad only mildly) the
 * one-step methods keep the global error within 20 rtol.  msbdf's
 * variable-order BDF controls a looser estimate and its local errors add
 * up over its more numerous steps (and it damps the oscillation): within
 * 1000 rtol, so for msbdf we also check that tightening rtol 100-fold cuts
 * the error at least 20-fold.  All land on every output point exactly. */
static double rtol_factor(int m)
{
    return m == INTEG_MSBDF ? 1000 : 20;
}

static double osc_error(int m, double rtol)
{
    integ_opts_t o = opts((enum integ_method)m, 0, 10, 0.01);
    double x[2] = { 1, 0 };
    o.rtol = rtol;
    o.atol = rtol;
    assert_int_equal(integ_run(oscillator, NULL, 2, x, &o, NULL, NULL, NULL), FL_OK);
    return hypot(x[0] - cos(10.0), x[1] + sin(10.0));
}

static void adaptive_meet_rtol(void **state)
{
    (void)state;
    for (int m = INTEG_RKF45; m < INTEG_NMETHODS; m++) {
        const double rtol = 1e-8;
        integ_opts_t o = opts((enum integ_method)m, 0, 5, 0.01);
        struct outs out = { 0 };
        double x[2] = { 1, 0 };
        o.rtol = rtol;
        o.atol = 0;
        o.every = 0.5;
        assert_int_equal(integ_run(decay, NULL, 1, x, &o, record, &out, NULL), FL_OK);
        assert_int_equal(out.n, 11);
        for (size_t i = 0; i < out.n; i++) {
            double s = 0.5 * (double)i;
            assert_true(out.s[i] == s);
            if (fabs(out.x[i] - exp(-s)) > rtol_factor(m) * rtol * exp(-s))
                fail_msg("%s: y(%g) = %.17g, error %.3g rtol", integ_method_name(m),
                         s, out.x[i], fabs(out.x[i] - exp(-s)) / exp(-s) / rtol);
        }
        if (osc_error(m, rtol) > rtol_factor(m) * rtol)
            fail_msg("%s: oscillator error %.3g", integ_method_name(m), osc_error(m, rtol));
        if (m == INTEG_MSBDF && !(osc_error(m, rtol) * 20 < osc_error(m, 100 * rtol)))
            fail_msg("%s: error %.3g at rtol %g, %.3g at %g", integ_method_name(m),
                     osc_error(m, rtol), rtol, osc_error(m, 100 * rtol), 100 * rtol);
    }
}

/* Stiff: RK4 at h = 0.01 (lambda h = -10, outside its stability region,
 * |R| = 291 per step) blows up; the implicit methods follow cos s to 1e-5
 * in a tenth of the steps an explicit adaptive method needs (its step is
 * held near its stability limit 3.3/1000 for the whole run). */
static void stiff_problem(void **state)
{
    integ_opts_t o = opts(INTEG_RK4, 0, 10, 0.01);
    integ_report_t rep, rep_rkf;
    double x[1] = { 1 };
    (void)state;
    assert_int_equal(integ_run(stiff, NULL, 1, x, &o, NULL, NULL, &rep), FL_ENONFINITE);
    assert_true(rep.s > 0 && rep.s < 10);

    o = opts(INTEG_RKF45, 0, 10, 0.01);
    o.rtol = 1e-6; o.atol = 1e-8;
    x[0] = 1;
    assert_int_equal(integ_run(stiff, NULL, 1, x, &o, NULL, NULL, &rep_rkf), FL_OK);
    for (int m = INTEG_MSBDF; m <= INTEG_BSIMP; m++) {
        o = opts((enum integ_method)m, 0, 10, 0.01);
        o.rtol = 1e-6; o.atol = 1e-8;
        x[0] = 1;
        assert_int_equal(integ_run(stiff, NULL, 1, x, &o, NULL, NULL, &rep), FL_OK);
        if (fabs(x[0] - cos(10.0)) > 1e-5)
            fail_msg("%s: error %g", integ_method_name(m), fabs(x[0] - cos(10.0)));
        if (!(rep.nsteps * 10 < rep_rkf.nsteps))
            fail_msg("%s: %zu steps against rkf45's %zu", integ_method_name(m),
                     rep.nsteps, rep_rkf.nsteps);
    }
}

/* A failing right-hand side stops the run where it was evaluated.  RK4
 * (h = 0.1) evaluates at 0.5, 0.55, 0.55, 0.6: the first beyond 0.55 is 0.6.
 * The adaptive methods retry shorter steps, so they pin the failure down
 * to within hmin (1e-9 here) of 0.55. */
static void rhs_failure(void **state)
{
    struct failing f = { FL_EOFFPROFILE, 0.55 };
    integ_opts_t o = opts(INTEG_RK4, 0, 1, 0.1);
    integ_report_t rep;
    double x[1] = { 0 };
    (void)state;
    assert_int_equal(integ_run(failing, &f, 1, x, &o, NULL, NULL, &rep), FL_EOFFPROFILE);
    assert_int_equal(rep.status, FL_EOFFPROFILE);
    assert_true(fabs(rep.s - 0.6) < 1e-12);
    for (int m = INTEG_RKF45; m < INTEG_NMETHODS; m++) {
        o = opts((enum integ_method)m, 0, 1, 0.1);
        o.hmin = 1e-9;
        x[0] = 0;
        assert_int_equal(integ_run(failing, &f, 1, x, &o, NULL, NULL, &rep), FL_EOFFPROFILE);
        if (!(rep.s > 0.55 && rep.s < 0.55 + 1e-8))
            fail_msg("%s: failure reported at s = %.17g", integ_method_name(m), rep.s);
    }
    /* a user callback's error is not retried */
    f.status = FL_ECALLBACK;
    o = opts(INTEG_RKF45, 0, 1, 0.1);
    x[0] = 0;
    assert_int_equal(integ_run(failing, &f, 1, x, &o, NULL, NULL, &rep), FL_ECALLBACK);
    assert_true(rep.s > 0.55 && rep.s <= 0.75);
    assert_true(rep.nevals < 60);
}

/* y = s reaches the guard |y| = 0.5: RK4 at h = 0.1 first evaluates a state
 * beyond it in the step from 0.5 (stage 2, y = 0.55 at s = 0.55); rkf45
 * narrows it down to the crossing. */
static void state_guard(void **state)
{
    integ_opts_t o = opts(INTEG_RK4, 0, 1, 0.1);
    integ_report_t rep;
    double x[1] = { 0 };
    (void)state;
    assert_int_equal(integ_run(guarded, NULL, 1, x, &o, NULL, NULL, &rep), FL_EYAW);
    assert_true(fabs(rep.s - 0.55) < 1e-12);
    o = opts(INTEG_RKF45, 0, 1, 0.1);
    o.hmin = 1e-9;
    x[0] = 0;
    assert_int_equal(integ_run(guarded, NULL, 1, x, &o, NULL, NULL, &rep), FL_EYAW);
    assert_true(rep.s > 0.5 && rep.s < 0.5 + 1e-8);
}

/* y' = y^2 is singular at s = 1.  RK4 at h = 0.1 steps past it and the
 * state overflows: FL_ENONFINITE.  rkf45 follows 1/(1 - s) with ever
 * shorter steps until they fall below hmin = 1e-6, just before s = 1. */
static void nonfinite_and_collapse(void **state)
{
    integ_opts_t o = opts(INTEG_RK4, 0, 2, 0.1);
    integ_report_t rep;
    double x[1] = { 1 };
    (void)state;
    assert_int_equal(integ_run(blowup, NULL, 1, x, &o, NULL, NULL, &rep), FL_ENONFINITE);
    assert_true(rep.s > 1 && rep.s <= 2);

    o = opts(INTEG_RKF45, 0, 2, 0.01);
    o.hmin = 1e-6;
    x[0] = 1;
    assert_int_equal(integ_run(blowup, NULL, 1, x, &o, NULL, NULL, &rep), FL_ESTEP);
    assert_true(rep.s > 0.99 && rep.s < 1);
    assert_true(rep.h < 1e-6);
}

/* The interrupt flag is polled every step: set during the tenth step's
 * evaluations, RK4 (h = 0.1) stops at the start of the next, s = 1. */
static void interrupt_flag(void **state)
{
    struct counter c = { 0, 38 };
    integ_opts_t o = opts(INTEG_RK4, 0, 100, 0.1);
    integ_report_t rep;
    double x[1] = { 1 };
    (void)state;
    flag = 0;
    o.interrupt = &flag;
    assert_int_equal(integ_run(interrupting, &c, 1, x, &o, NULL, NULL, &rep), FL_EINTR);
    assert_true(fabs(rep.s - 1.0) < 1e-12);
    assert_int_equal(rep.nsteps, 10);

    for (int m = INTEG_RKF45; m < INTEG_NMETHODS; m++) {
        c.n = 0; c.limit = 100;
        flag = 0;
        o = opts((enum integ_method)m, 0, 100, 0.1);
        o.interrupt = &flag;
        x[0] = 1;
        assert_int_equal(integ_run(interrupting, &c, 1, x, &o, NULL, NULL, &rep), FL_EINTR);
        assert_true(rep.s > 0 && rep.s < 100);
    }
    flag = 0;
}

/* The output callback's status stops the run there. */
static void output_stops(void **state)
{
    integ_opts_t o = opts(INTEG_RK4, 0, 10, 0.1);
    integ_report_t rep;
    struct outs out = { 0 };
    double x[1] = { 1 };
    (void)state;
    o.every = 0.5;
    out.stop_at = 1.5;
    assert_int_equal(integ_run(decay, NULL, 1, x, &o, record, &out, &rep), FL_EIO);
    assert_true(rep.s == 1.5);
    assert_int_equal(out.n, 4);
    o.method = INTEG_RK8PD;
    out.n = 0;
    x[0] = 1;
    assert_int_equal(integ_run(decay, NULL, 1, x, &o, record, &out, &rep), FL_EIO);
    assert_true(rep.s == 1.5);
}

static void bad_options(void **state)
{
    integ_opts_t o = opts(INTEG_RK4, 1, 0, 0.1);
    double x[1] = { 1 };
    (void)state;
    assert_int_equal(integ_run(decay, NULL, 1, x, &o, NULL, NULL, NULL), FL_EINVAL);
    o = opts(INTEG_RK4, 0, 1, 0);
    assert_int_equal(integ_run(decay, NULL, 1, x, &o, NULL, NULL, NULL), FL_EINVAL);
    o = opts(INTEG_RK4, 0, INFINITY, 0.1);
    assert_int_equal(integ_run(decay, NULL, 1, x, &o, NULL, NULL, NULL), FL_EINVAL);
    o = opts((enum integ_method)99, 0, 1, 0.1);
    assert_int_equal(integ_run(decay, NULL, 1, x, &o, NULL, NULL, NULL), FL_EINVAL);
    o = opts(INTEG_RKF45, 0, 1, 0.1);
    o.rtol = o.atol = 0;
    assert_int_equal(integ_run(decay, NULL, 1, x, &o, NULL, NULL, NULL), FL_EINVAL);
    o = opts(INTEG_RK4, 0, 1, 0.1);
    assert_int_equal(integ_run(decay, NULL, 0, x, &o, NULL, NULL, NULL), FL_EINVAL);
    /* a step or output spacing that cannot advance s (from + h == from)
     * looped forever, adding rows (found by fuzz_lua_api) */
    o = opts(INTEG_RK4, 1e6, 1e6 + 1, 1e-300);
    assert_int_equal(integ_run(decay, NULL, 1, x, &o, NULL, NULL, NULL), FL_EINVAL);
    o = opts(INTEG_RKF45, 0, 1, 1e-300);
    assert_int_equal(integ_run(decay, NULL, 1, x, &o, NULL, NULL, NULL), FL_EINVAL);
    o = opts(INTEG_RK4, 1e6, 1e6 + 1, 0.1);
    o.every = 1e-300;
    assert_int_equal(integ_run(decay, NULL, 1, x, &o, NULL, NULL, NULL), FL_EINVAL);
    o = opts(INTEG_RK4, 0, 1, 0.1);
    x[0] = NAN;
    assert_int_equal(integ_run(decay, NULL, 1, x, &o, NULL, NULL, NULL), FL_ENONFINITE);
}

static void method_names(void **state)
{
    (void)state;
    for (int m = 0; m < INTEG_NMETHODS; m++) {
        assert_int_equal(integ_method_from_name(integ_method_name(m)), m);
        assert_non_null(strstr(integ_method_names(), integ_method_name(m)));
        assert_int_equal(integ_method_adaptive(m), m != INTEG_RK4);
    }
    assert_int_equal(integ_method_from_name("rk45"), -1);
    assert_int_equal(integ_method_from_name(NULL), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(rk4_order_decay),
        cmocka_unit_test(rk4_order_oscillator),
        cmocka_unit_test(rk4_output_points),
        cmocka_unit_test(rk4_every_step),
        cmocka_unit_test(empty_interval),
        cmocka_unit_test(adaptive_meet_rtol),
        cmocka_unit_test(stiff_problem),
        cmocka_unit_test(rhs_failure),
        cmocka_unit_test(state_guard),
        cmocka_unit_test(nonfinite_and_collapse),
        cmocka_unit_test(interrupt_flag),
        cmocka_unit_test(output_stops),
        cmocka_unit_test(bad_options),
        cmocka_unit_test(method_names),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
