/* shared helpers of the io layer */
#ifndef BR_IO_H
#define BR_IO_H

#include <signal.h>
#include <stdio.h>

#include "beamrider.h"

/* A file written under a temporary name in its final directory and renamed on commit. */
struct br_atomic_file {
    FILE *fp;
    char path[1024];
    char tmp[1040];
};

enum br_status br_atomic_open(struct br_atomic_file *f, const char *dir, const char *name,
                              struct br_error *err);
/* flush, close and rename; on any failure the temporary is removed */
enum br_status br_atomic_commit(struct br_atomic_file *f, struct br_error *err);
/* the two halves, for sets of files that appear together: write out and close (every file of
 * the set), then rename (every file) */
enum br_status br_atomic_finish(struct br_atomic_file *f, struct br_error *err);
enum br_status br_atomic_publish(struct br_atomic_file *f, struct br_error *err);
void br_atomic_abort(struct br_atomic_file *f);

/* Run argv (argv[0] found on PATH) in `dir`: stdin and stdout /dev/null, stderr to `log`
 * (relative to dir; NULL: /dev/null); in a process group of its own, with SIGINT and SIGTERM at
 * their default actions and no signal blocked, so that a terminal's Ctrl-C reaches the caller
 * alone. Waits for it, watching *cancel (NULL: never): once set, the child's group gets
 * SIGTERM, then SIGKILL after 2 s, the child is reaped, and BR_INTERRUPTED. Otherwise BR_OK
 * and its wait status in *status (-1 when it could not be waited for), or BR_ERR_IO with the
 * error of posix_spawnp in *spawn_error when it cannot be started. Whatever is left of the
 * child's group when it ends is killed. */
enum br_status br_child_run(const char *dir, char *const argv[], const char *log,
                            const volatile sig_atomic_t *cancel, int *status, int *spawn_error);

/* run `gnuplot script` in dir; the script writes `png`.tmp, renamed on success; *cancel set
 * while it runs ends gnuplot: BR_INTERRUPTED and no figure */
enum br_status br_run_gnuplot(const char *dir, const char *script, const char *png,
                              const volatile sig_atomic_t *cancel, struct br_error *err);

/* x as printf's "%.<prec>e" (with the ' ' flag when `space`) and "%.<prec>g" would write it,
 * byte for byte, only faster; buf holds at least 32 characters. Return the length. */
int br_format_e(char *buf, double x, int prec, int space);
int br_format_g(char *buf, double x, int prec);

/* s as a JSON string for a page's script: '<', '>' and '&' escaped too, so that no text can
 * close the script element (animation.c) */
void br_page_string(FILE *fp, const char *s);
/* v[0 .. n-1] as a JSON array at `prec` significant digits (a non-finite value as 0) */
void br_page_numbers(FILE *fp, const double *v, long n, int prec);

/* the shortest decimal text that reads back as exactly x */
void br_format_exact(double x, char *buf, size_t size);

/* a run's rows as the animated views need them */
struct br_track_row {
    double t, pos[3], quat[4], hinge[2], slider, flux, tilt_deg;
};
struct br_track {
    long n, cap;
    struct br_track_row *row;
};
/* the largest simulation.csv read back: BR_MAX_ROWS rows of 26 columns, each at most 22
 * characters and its comma ("%.15g": at most 598 bytes a row), with room to spare */
#define BR_TRACK_MAX_BYTES ((size_t)(BR_MAX_ROWS + 2) * 640)
/* read dir/simulation.csv (columns found by name): a regular file of at most
 * BR_TRACK_MAX_BYTES; a row without a finite number in a column the track needs, or whose time
 * does not increase, is refused (BR_ERR_INPUT) naming the file, the line and the column */
enum br_status br_track_read_csv(const char *dir, struct br_track *tr, struct br_error *err);
/* append a row; -1 without memory */
int br_track_push(struct br_track *tr, const struct br_track_row *r);
/* an observer's sample callback that appends to the track ctx */
int br_track_sample(void *ctx, const struct br_model *m, const struct br_sample *s);
void br_track_free(struct br_track *tr);
/* one run as the pages' JSON: decimated to max_frames, poses of every frame, the drawing */
enum br_status br_track_put_json(FILE *fp, const struct br_model *m, const struct br_track *tr,
                                 const char *title, const char *outcome, int max_frames,
                                 struct br_error *err);
/* a page from its template: @@THREE@@ and @@ORBIT@@ become three.js and its orbit controls
 * (from three_dir, NULL: $BEAMRIDER_THREE_DIR or BR_THREE_DIR), @@VIEWER@@ the run viewer,
 * @@DATA@@ what `data` writes */
enum br_status br_page_write(FILE *fp, const char *page, const char *three_dir,
                             enum br_status (*data)(void *ctx, FILE *fp, struct br_error *err),
                             void *ctx, struct br_error *err);

/* the case files' lines as the parameter table's names (the schema of src/io/case.c): line
 * `index` (0 to br_case_line_count() - 1), in `group` (NULL in param_sim), holds the values of
 * names[0 .. count - 1]; its label as written, NULL past the end */
int br_case_line_count(void);
const char *br_case_line(int index, const char **group, const char *const **names, int *count);

/* Checkpoints of other records than a map's points (domain_out.c): each record a line of text
 * sealed with its CRC-32. `take` gets each record's text (without the checksum) of every file a
 * resume reads and returns NULL, or why the text is not a record (the file and line are named
 * in the error). */
typedef const char *(*br_checkpoint_take)(void *ctx, const char *text, size_t n);
enum br_status br_checkpoint_open_records(const char *dir, const char *name, int rank,
                                          const char *key, int resume, br_checkpoint_take take,
                                          void *ctx, int *loaded, struct br_checkpoint **out,
                                          struct br_error *err);
/* append one record of text (no newline in it) */
enum br_status br_checkpoint_append_text(struct br_checkpoint *c, const char *text,
                                         struct br_error *err);

#endif
