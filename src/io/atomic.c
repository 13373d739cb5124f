/* whole-or-nothing files: write a temporary beside the target, then rename */
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/error.h"
#include "io.h"

enum br_status br_atomic_open(struct br_atomic_file *f, const char *dir, const char *name,
                              struct br_error *err)
{
    memset(f, 0, sizeof *f);
    if ((size_t)snprintf(f->path, sizeof f->path, "%s/%s", dir, name) >= sizeof f->path)
        return br_fail(err, BR_ERR_IO, NULL, "path too long: %s/%s", dir, name);
    snprintf(f->tmp, sizeof f->tmp, "%s.tmpXXXXXX", f->path);
    int fd = mkstemp(f->tmp);
    if (fd < 0) {
        f->tmp[0] = '\0';
        return br_fail(err, BR_ERR_IO, NULL, "cannot create %s: %s", f->path, strerror(errno));
    }
    fchmod(fd, 0644); /* mkstemp makes 0600; results are for reading */
    f->fp = fdopen(fd, "w");
    if (!f->fp) {
        close(fd);
        br_atomic_abort(f);
        return br_fail(err, BR_ERR_IO, NULL, "cannot open %s: %s", f->tmp, strerror(errno));
    }
    return BR_OK;
}

enum br_status br_atomic_finish(struct br_atomic_file *f, struct br_error *err)
{
    int bad = ferror(f->fp);
    bad |= fflush(f->fp) != 0;
    bad |= fsync(fileno(f->fp)) != 0;
    bad |= fclose(f->fp) != 0;
    f->fp = NULL;
    if (bad) {
        int e = errno;
        br_atomic_abort(f);
        return br_fail(err, BR_ERR_IO, NULL, "cannot write %s: %s", f->path, strerror(e));
    }
    return BR_OK;
}

enum br_status br_atomic_publish(struct br_atomic_file *f, struct br_error *err)
{
    if (rename(f->tmp, f->path) != 0) {
        int e = errno;
        br_atomic_abort(f);
        return br_fail(err, BR_ERR_IO, NULL, "cannot write %s: %s", f->path, strerror(e));
    }
    f->tmp[0] = '\0';
    return BR_OK;
}

enum br_status br_atomic_commit(struct br_atomic_file *f, struct br_error *err)
{
    enum br_status s = br_atomic_finish(f, err);
    return s ? s : br_atomic_publish(f, err);
}

void br_atomic_abort(struct br_atomic_file *f)
{
    if (f->fp) fclose(f->fp);
    f->fp = NULL;
    if (f->tmp[0]) unlink(f->tmp);
    f->tmp[0] = '\0';
}

void br_format_exact(double x, char *buf, size_t size)
{
    for (int prec = 1; prec <= 17; prec++) {
        snprintf(buf, size, "%.*g", prec, x);
        if (strtod(buf, NULL) == x) return;
    }
}
