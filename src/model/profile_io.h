/* Reading measured profile points from text files: columns (CSV, or
 * whitespace-separated, with # or ! comments and an optional header line)
 * and SIMPACK .prw/.prr profile files (point.begin/point.end blocks with
 * the spline block's shift, bound, mirror and inversion settings).
 * The reader only collects points; profile_table() makes the profile. */
#ifndef FLANGE_PROFILE_IO_H
#define FLANGE_PROFILE_IO_H

#include <stddef.h>
#include <stdio.h>

enum profile_file_format {
    PROFILE_FILE_AUTO = 0,   /* SIMPACK if a line starts with point.begin */
    PROFILE_FILE_COLUMNS,
    PROFILE_FILE_SIMPACK
};

typedef struct profile_read_opts {
    int ucol, gcol;             /* 1-based column numbers (default 1, 2) */
    const char *uname, *gname;  /* or header names (case-insensitive); used when set */
    double scale;               /* multiplies u and g (unit conversion), != 0 */
    int flip;                   /* u = -u after scaling */
    double from, to;            /* keep from <= u <= to, in final units */
} profile_read_opts_t;

/* Defaults: columns 1 and 2, scale 1, no flip, the whole range. */
void profile_read_defaults(profile_read_opts_t *o);

typedef struct profile_data {
    double *u, *g;       /* the points, in file order (malloc'd) */
    size_t n, cap;
    int format;          /* the format that was read */
    int simpack_type;    /* SIMPACK header type: 0 rail, 1 wheel; -1 if none */
    double units_len_f;  /* SIMPACK units.len.f (length units per metre), 0 if none */
    long line;           /* line of the error, 0 if it has none */
    char msg[256];       /* what went wrong, on failure */
} profile_data_t;

/* Read the points of path (or of an open stream f, whose name is used in
 * nothing but is kept for symmetry).  Returns FL_OK, FL_EIO (cannot open
 * or read; d->msg has the system's reason), FL_EINVAL (a syntax error or
 * a missing column: d->msg and d->line say where) or FL_ENOMEM.  On
 * success d->u, d->g hold d->n points (possibly fewer than a table needs:
 * the caller checks).  d is always left safe to profile_data_free(). */
int profile_read(const char *path, int format, const profile_read_opts_t *o,
                 profile_data_t *d);
int profile_read_stream(FILE *f, int format, const profile_read_opts_t *o,
                        profile_data_t *d);
void profile_data_free(profile_data_t *d);

#endif
