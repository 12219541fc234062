/* Whole-or-nothing output files and directory creation. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "model/status.h"
#include "outfile.h"

int outfile_temp(const char *path, char *tmp)
{
    int fd;
    strcpy(tmp, path);
    strcat(tmp, ".XXXXXX");
    fd = mkstemp(tmp);
    if (fd < 0) return FL_EIO;
    close(fd);
    return FL_OK;
}

int outfile_commit(const char *tmp, const char *path)
{
    mode_t mask = umask(0);
    umask(mask);
    if (chmod(tmp, 0666 & ~mask) < 0 || rename(tmp, path) < 0) {
        int e = errno;
        unlink(tmp);
        errno = e;
        return FL_EIO;
    }
    return FL_OK;
}

int outfile_write(const char *path, const char *data, size_t len)
{
    char *tmp = malloc(strlen(path) + 8);
    FILE *f;
    int e;
    if (!tmp) { errno = ENOMEM; return FL_EIO; }
    if (outfile_temp(path, tmp) != FL_OK) { e = errno; free(tmp); errno = e; return FL_EIO; }
    f = fopen(tmp, "wb");
    if (!f || fwrite(data, 1, len, f) != len || fflush(f) != 0 ||
        fsync(fileno(f)) != 0) {
        e = errno;
        if (f) fclose(f);
        goto fail;
    }
    if (fclose(f) != 0) { e = errno; goto fail; }
    if (outfile_commit(tmp, path) != FL_OK) { e = errno; free(tmp); errno = e; return FL_EIO; }
    free(tmp);
    return FL_OK;
fail:
    unlink(tmp);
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
