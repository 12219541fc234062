/* Files that appear whole or not at all: written under a temporary name
 * in the same directory, renamed into place on success. */
#ifndef FLANGE_OUTFILE_H
#define FLANGE_OUTFILE_H

#include <stddef.h>

/* Create an empty file "<path>.XXXXXX" (mkstemp) and put its name in tmp
 * (room for strlen(path) + 8).  FL_OK, or FL_EIO with errno set. */
int outfile_temp(const char *path, char *tmp);
/* Give tmp the usual permissions (0666 less the umask) and rename it to
 * path; on failure tmp is removed.  FL_OK, or FL_EIO with errno set. */
int outfile_commit(const char *tmp, const char *path);
/* Write len bytes to path through a temporary file.  FL_OK, or FL_EIO with
 * errno set and nothing left behind. */
int outfile_write(const char *path, const char *data, size_t len);
/* mkdir -p: create dir and its missing parents (0777 less the umask).
 * FL_OK, or FL_EIO with errno set. */
int outfile_mkdirs(const char *dir);

#endif
