/* Whole-or-nothing output files and directory creation. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "model/status.h"
#include "outfile.h"

/* An existing path that is not a regular file (/dev/null, /dev/full, a
 * FIFO, /dev/stdout) is written in place: a temporary renamed over it
 * would replace the device, and as root that succeeds. */
static int is_special(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && !S_ISREG(st.st_mode);
}

int outfile_temp(const char *path, char *tmp)
{
    struct stat st;
    int fd;
    strcpy(tmp, path);
    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
        errno = EISDIR;
        return FL_EIO;
    }
    if (is_special(path)) return FL_OK;
    /* a read-only file stays: the rename would replace it (even as root,
     * who passes access(), so the mode bits are asked too) */
    if (stat(path, &st) == 0 && (access(path, W_OK) != 0 || !(st.st_mode & 0222))) {
        errno = EACCES;
        return FL_EIO;
    }
    strcat(tmp, ".XXXXXX");
    fd = mkstemp(tmp);
    if (fd < 0) return FL_EIO;
    close(fd);
    return FL_OK;
}

int outfile_commit(const char *tmp, const char *path)
{
    mode_t mask;
    if (strcmp(tmp, path) == 0) return FL_OK;
    mask = umask(0);
    umask(mask);
    if (chmod(tmp, 0666 & ~mask) < 0 || rename(tmp, path) < 0) {
        int e = errno;
        unlink(tmp);
        errno = e;
        return FL_EIO;
    }
    return FL_OK;
}

void outfile_discard(const char *tmp, const char *path)
{
    int e = errno;
    if (strcmp(tmp, path) != 0) unlink(tmp);
    errno = e;
}

int outfile_write(const char *path, const char *data, size_t len)
{
    char *tmp = malloc(strlen(path) + 8);
    FILE *f;
    int e;
    if (!tmp) { errno = ENOMEM; return FL_EIO; }
    if (outfile_temp(path, tmp) != FL_OK) { e = errno; free(tmp); errno = e; return FL_EIO; }
    f = fopen(tmp, "wb");
    /* fsync only a regular file: a device or pipe may refuse it */
    if (!f || fwrite(data, 1, len, f) != len || fflush(f) != 0 ||
        (strcmp(tmp, path) != 0 && fsync(fileno(f)) != 0)) {
        e = errno;
        if (f) fclose(f);
        goto fail;
    }
    if (fclose(f) != 0) { e = errno; goto fail; }
    if (outfile_commit(tmp, path) != FL_OK) { e = errno; free(tmp); errno = e; return FL_EIO; }
    free(tmp);
    return FL_OK;
fail:
    outfile_discard(tmp, path);
    free(tmp);
    errno = e;
    return FL_EIO;
}

int outfile_mkdirs(const char *dir)
{
    char *p = strdup(dir), *q;
    struct stat st;
    int e = 0;
    if (!p) { errno = ENOMEM; return FL_EIO; }
    for (q = p; *q; q++) {
        if (q == p) continue;   /* a leading / is the root */
        if (*q == '/') {
            *q = '\0';
            if (mkdir(p, 0777) < 0 && errno != EEXIST) { e = errno; break; }
            *q = '/';
        }
    }
    if (!e && *p && mkdir(p, 0777) < 0 && errno != EEXIST) e = errno;
    if (!e && *p) {
        if (stat(p, &st) < 0) e = errno;
        else if (!S_ISDIR(st.st_mode)) e = ENOTDIR;
    }
    free(p);
    if (e) { errno = e; return FL_EIO; }
    return FL_OK;
}
