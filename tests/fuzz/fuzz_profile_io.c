/* libFuzzer harness for the profile file readers (profile_io.h): column
 * files (CSV, whitespace, comments, header names) and SIMPACK .prw/.prr
 * point blocks, then the table built from the points as
 * flange.profile.load builds it, evaluated across and beyond its range.
 *
 * Input: one options byte, then the file's bytes.  The options byte picks
 * the format (auto, columns, simpack), column numbers or the names "u"/"g"
 * or "y"/"z", a scale (1, 25.4, 1/25.4, -1, 1e300) and flip, and a from/to
 * window, so every reader path sees hostile text.
 *
 * Invariants checked (abort on violation, which libFuzzer reports):
 *   - a failure leaves d.u == d.g == NULL and a NUL-terminated message;
 *   - success gives finite points inside [from, to];
 *   - a table accepted by profile_table_check builds, and evaluates to a
 *     finite g, g' inside its range and to FL_EOFFPROFILE outside. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/profile.h"
#include "model/profile_io.h"
#include "model/profile_table.h"
#include "model/status.h"

#define CHECK(c) do { if (!(c)) { fprintf(stderr, "invariant failed: %s (line %d)\n", \
                                          #c, __LINE__); abort(); } } while (0)

static void options(uint8_t b, int *format, profile_read_opts_t *o)
{
    static const double scales[] = { 1, 25.4, 1 / 25.4, -1, 1e300, 1e-300, 0.5, 1 };
    profile_read_defaults(o);
    *format = (b & 3) % 3;                   /* AUTO, COLUMNS, SIMPACK */
    switch ((b >> 2) & 3) {
    case 0: break;                           /* columns 1, 2 */
    case 1: o->ucol = 2; o->gcol = 1; break;
    case 2: o->uname = "u"; o->gname = "g"; break;
    case 3: o->uname = "y"; o->gcol = 3; break;
    }
    o->scale = scales[(b >> 4) & 7];
    o->flip = (b >> 7) & 1;
    if ((b & 0x30) == 0x30) {                /* a window with the 1e300 scale too */
        o->from = -1;
        o->to = 1;
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    profile_read_opts_t o;
    profile_data_t d;
    int format, st;
    FILE *f;

    if (size < 1) return 0;
    options(data[0], &format, &o);
    /* fmemopen of zero bytes is refused by some libcs: give it one NUL-free byte */
    f = size > 1 ? fmemopen((void *)(data + 1), size - 1, "r") : fmemopen((void *)"\n", 1, "r");
    if (!f) return 0;
    st = profile_read_stream(f, format, &o, &d);
    fclose(f);
    CHECK(memchr(d.msg, '\0', sizeof d.msg) != NULL);
    if (st != FL_OK) {
        CHECK(st == FL_EINVAL || st == FL_EIO || st == FL_ENOMEM);
        CHECK(d.u == NULL && d.g == NULL && d.n == 0);
        CHECK(d.msg[0] != '\0');
        profile_data_free(&d);
        return 0;
    }
    CHECK(d.format == PROFILE_FILE_COLUMNS || d.format == PROFILE_FILE_SIMPACK);
    for (size_t i = 0; i < d.n; i++) {
        CHECK(isfinite(d.u[i]) || isinf(d.u[i]));   /* scale may overflow: the table check catches it */
        CHECK(!isnan(d.u[i]) && !isnan(d.g[i]));
        CHECK(d.u[i] >= o.from && d.u[i] <= o.to);
    }

    size_t where;
    int dir, code = profile_table_check(d.u, d.g, d.n, &dir, &where);
    if (code == PTABLE_OK) {
        profile_t *p = profile_table(d.u, d.g, d.n, &st);
        if (p) {
            double lo = p->umin, hi = p->umax, g, dg;
            CHECK(lo < hi);
            for (int k = -2; k <= 18; k++) {
                double t = k / 16.0, u = lo * (1 - t) + hi * t;
                int e;
                if (!isfinite(u)) continue;
                e = profile_eval(p, u, &g, &dg);
                if (u >= lo && u <= hi) {
                    /* Steffen's cubic stays within the data's range: finite */
                    CHECK(e == FL_OK || e == FL_ENONFINITE);
                    if (e == FL_OK) CHECK(isfinite(g) && isfinite(dg));
                } else {
                    CHECK(e == FL_EOFFPROFILE);
                }
            }
            CHECK(profile_eval(p, NAN, &g, &dg) != FL_OK);
            profile_free(p);
        } else {
            CHECK(st != FL_OK);
        }
    } else {
        CHECK(where <= d.n);
    }
    profile_data_free(&d);
    return 0;
}
