/* Shared by the engine's cmocka tests: includes, a tolerance assertion,
 * a small deterministic random generator and the report's wheelset. */
#ifndef FLANGE_TESTS_ENGINE_COMMON_H
#define FLANGE_TESTS_ENGINE_COMMON_H

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>

#include "model/status.h"
#include "model/profile.h"
#include "model/creep.h"
#include "model/wheelset.h"
#include "model/vehicle.h"
#include "model/track.h"

/* |a - b| <= tol, else fail with both values and what was compared. */
#define NEAR(a, b, tol, what) near_((a), (b), (tol), (what), __FILE__, __LINE__)
static inline void near_(double a, double b, double tol, const char *what,
                         const char *file, int line)
{
    if (!(fabs(a - b) <= tol)) {
        print_error("%s: got %.17g, expected %.17g within %g\n", what, a, b, tol);
        _fail(file, line);
    }
}
/* relative: |a - b| <= rtol*|b| (+ a floor for b = 0) */
#define RNEAR(a, b, rtol, what) NEAR(a, b, (rtol) * fabs(b) + 1e-300, what)

/* xorshift64*: reproducible random numbers in [0, 1) */
static inline double rnd(uint64_t *s)
{
    *s ^= *s >> 12;
    *s ^= *s << 25;
    *s ^= *s >> 27;
    return (double)((*s * 2685821657736338717ULL) >> 11) * 0x1.0p-53;
}
static inline double rnd_in(uint64_t *s, double lo, double hi)
{
    return lo + (hi - lo) * rnd(s);
}

/* The report's wheelset (r = 15 in, 2l = 60 in) with a typical load and
 * creep coefficient: W = 20000 lbf, f = 1e6 lbf. */
#define WS_R 15.0
#define WS_L 30.0
#define WS_W 20000.0
#define WS_F 1e6

static inline creep_t *law_make(enum creep_kind kind, double fx, double fy, double mu)
{
    creep_t *law = creep_new(kind);
    assert_non_null(law);
    law->fx = fx;
    law->fy = fy;
    law->mu = mu;
    return law;
}

/* A flanged tread: slope 0.05 near the centre rising steeply toward the
 * flange, g(u) = 0.05 u + 2 u^8 (+ a small odd term so t1 != t2 matters). */
static inline profile_t *flanged_poly(void)
{
    static const double c[9] = { 0, 0.05, 0.01, 0.02, 0, 0, 0, 0, 2 };
    profile_t *p = profile_poly(c, 9);
    assert_non_null(p);
    return p;
}

static inline wheelset_t ws_make(const profile_t *p, const creep_t *law)
{
    wheelset_t ws = { .r = WS_R, .l = WS_L, .W = WS_W, .delta0 = 0.0, .profile = p, .creep = law };
    return ws;
}

#endif
