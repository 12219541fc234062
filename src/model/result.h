/* Result tables: named columns of doubles, grown geometrically, optionally
 * streamed to a file instead of kept in memory.
 *
 * The first column is the key (s for a run, R for a sweep).  Per-column
 * statistics (extremes and where values reach 1, as adhesion use does) are
 * kept for both kinds, so a streamed result can still be summarised. */
#ifndef FLANGE_RESULT_H
#define FLANGE_RESULT_H

#include <stddef.h>

typedef struct result_stat {
    double min, max;         /* over finite values; NAN if there are none */
    double kmin, kmax;       /* key (first column) at those rows */
    size_t imin, imax;       /* their rows, 0-based */
    size_t nge1;             /* rows with value >= 1 */
    double kfirst1, klast1;  /* key at the first and last of those */
} result_stat_t;

typedef struct result {
    size_t ncols, nrows, cap;
    char **names;        /* ncols owned strings */
    double **cols;       /* ncols arrays of cap doubles (none when streaming) */
    void *block;         /* large tables: one allocation holding all columns */
    void *stream;        /* FILE * when streaming, else NULL */
    char *stream_path;   /* final path; rows go to stream_tmp until closed */
    char *stream_tmp;
    int stream_tsv;
    int stream_direct;   /* writing straight to a device or pipe, no rename */
    int stream_errno;    /* errno of the first failed write */
    char *label;         /* who made it, e.g. "rk4, step 1"; may be NULL */
    result_stat_t *stats;
    size_t stat_rows;    /* rows the stats cover */
    double *last;        /* the last row (streamed results keep only this) */
    int key_order;       /* cache of result_key_order */
    size_t key_rows;     /* rows that cache covers */
} result_t;

result_t *result_new(const char *const *names, size_t ncols);
void result_free(result_t *r);
/* FL_OK, FL_ENOMEM, or FL_EIO for a failed streamed write (stream_errno). */
int result_append(result_t *r, const double *row);
/* Make room for at least n rows in all (no-op when streaming or when there
 * is room): a producer that knows its row count avoids the copies and the
 * slack of geometric growth.  FL_OK or FL_ENOMEM (nothing lost). */
int result_reserve(result_t *r, size_t n);
/* Column index, or -1. */
long result_col_index(const result_t *r, const char *name);
/* The column's storage (nrows values), or NULL (also when streamed). */
const double *result_col(const result_t *r, const char *name);
/* Copy a label (NULL clears it).  FL_OK or FL_ENOMEM. */
int result_set_label(result_t *r, const char *label);

/* Per-column statistics (ncols entries), brought up to date. */
const result_stat_t *result_stats(result_t *r);
/* 1 if the key column never decreases, -1 if it never increases (and is
 * not constant), 0 otherwise. */
int result_key_order(result_t *r);

/* Write CSV (TSV if path ends in .tsv) with a header line, %.17g, all
 * columns or the nnames named ones, to a temporary file renamed into place
 * (a device or pipe such as /dev/stdout is written directly).
 * On failure nothing is left behind; errbuf gets a message.  FL_EINVAL for
 * an unknown column or a streamed result, FL_EIO, FL_ENOMEM. */
int result_write(const result_t *r, const char *path,
                 const char *const *names, size_t nnames,
                 char *errbuf, size_t errlen);

/* Streaming: on an empty result, send every later row to a temporary file
 * next to path (header first) instead of memory.  result_stream_close
 * flushes, syncs and renames it into place; result_stream_abort (also done
 * by result_free while open) removes it. */
int result_stream_open(result_t *r, const char *path, char *errbuf, size_t errlen);
int result_stream_close(result_t *r, char *errbuf, size_t errlen);
void result_stream_abort(result_t *r);
/* The file a streamed result went to, or NULL for an in-memory one. */
const char *result_streamed(const result_t *r);

#endif
