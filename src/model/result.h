/* Result tables: named columns of doubles, grown geometrically, optionally
 * streamed to a file instead of kept in memory. */
#ifndef FLANGE_RESULT_H
#define FLANGE_RESULT_H

#include <stddef.h>

typedef struct result {
    size_t ncols, nrows, cap;
    char **names;        /* ncols owned strings */
    double **cols;       /* ncols arrays of cap doubles */
    void *stream;        /* FILE * when streaming, else NULL */
    char *stream_path;   /* final path; rows go to stream_tmp until closed */
    char *stream_tmp;
    int stream_tsv;
} result_t;

result_t *result_new(const char *const *names, size_t ncols);
void result_free(result_t *r);
int result_append(result_t *r, const double *row);
/* Column index, or -1. */
long result_col_index(const result_t *r, const char *name);
/* The column's storage (nrows values), or NULL. */
const double *result_col(const result_t *r, const char *name);

/* Write CSV (TSV if path ends in .tsv) with a header line, %.17g, all
 * columns or the nnames named ones, to a temporary file renamed into place.
 * On failure nothing is left behind; errbuf gets a message. */
int result_write(const result_t *r, const char *path,
                 const char *const *names, size_t nnames,
                 char *errbuf, size_t errlen);

#endif
