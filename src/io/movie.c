/* animation.mp4: the run for slides, pictures drawn by gnuplot from the library's drawing of
 * the vehicle, joined by ffmpeg */
#define _GNU_SOURCE
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/error.h"
#include "core/vecmath.h"
#include "io.h"
#include "radiation/beam.h"

enum { INTERRUPTED = -2 };

/* run a program in dir, its output to dir/log: 0, its exit status, 127 when it is missing, -1
 * when it died, INTERRUPTED when *cancel ended it */
static int run_in(const char *dir, char *const argv[], const char *log,
                  const volatile sig_atomic_t *cancel)
{
    int status, spawn_error;
    enum br_status s = br_child_run(dir, argv, log, cancel, &status, &spawn_error);
    if (s == BR_INTERRUPTED) return INTERRUPTED;
    if (s) return 127;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

static int have_program(const char *name)
{
    const char *path = getenv("PATH");
    if (!path) return 0;
    char buf[2048];
    for (const char *p = path; *p;) {
        size_t n = strcspn(p, ":");
        snprintf(buf, sizeof buf, "%.*s/%s", (int)n, p, name);
        if (access(buf, X_OK) == 0) return 1;
        p += n;
        if (*p) p++;
    }
    return 0;
}

static void remove_work(const char *work, int frames)
{
    char path[1200];
    static const char *const files[] = {"movie.dat", "trail.dat", "ball.dat", "source.dat", "movie.gp",
                                        "gnuplot.log", "ffmpeg.log"};
    for (unsigned i = 0; i < sizeof files / sizeof *files; i++) {
        snprintf(path, sizeof path, "%s/%s", work, files[i]);
        unlink(path);
    }
    for (int k = 0; k < frames; k++) {
        snprintf(path, sizeof path, "%s/frame%05d.png", work, k);
        unlink(path);
    }
    rmdir(work);
}

static void put_point(FILE *fp, vec3 p, int colour)
{
    fprintf(fp, "%.7g %.7g %.7g %d\n", p.x, p.y, p.z, colour);
}

enum { C_SURFACE = 1, C_TUBE = 2, C_RAY = 3, C_AXIS = 4, C_BEAM = 5, C_OFFSET = 6 };

/* the part of the segment a-b inside the box lo-hi (Liang-Barsky): 0 when none is */
static int clip_segment(vec3 *a, vec3 *b, vec3 lo, vec3 hi)
{
    double t0 = 0, t1 = 1, p0[3] = {a->x, a->y, a->z},
           d[3] = {b->x - a->x, b->y - a->y, b->z - a->z};
    double l[3] = {lo.x, lo.y, lo.z}, h[3] = {hi.x, hi.y, hi.z};
    for (int i = 0; i < 3; i++) {
        if (d[i] == 0) {
            if (p0[i] < l[i] || p0[i] > h[i]) return 0;
            continue;
        }
        double ta = (l[i] - p0[i]) / d[i], tb = (h[i] - p0[i]) / d[i];
        t0 = fmax(t0, fmin(ta, tb));
        t1 = fmin(t1, fmax(ta, tb));
        if (t0 > t1) return 0;
    }
    vec3 s = *a, step = v3_sub(*b, *a);
    *a = v3_add(s, v3_scale(step, t0));
    *b = v3_add(s, v3_scale(step, t1));
    return 1;
}

/* a segment, as much of it as the frame's box holds (every point when there is no box) */
static void put_segment(FILE *fp, vec3 a, vec3 b, int colour, const vec3 *box)
{
    if (box && !clip_segment(&a, &b, box[0], box[1])) return;
    put_point(fp, a, colour);
    put_point(fp, b, colour);
    fputc('\n', fp);
}

/* the farthest the vehicle reaches from the reflector CM at a row, m: the half size of the
 * co-moving view in free flight */
static double vehicle_reach(const struct br_model *m, const struct br_drawing *d,
                            const struct br_track_row *r)
{
    struct br_state st;
    br_state_from_pose(m, r->t, r->pos, r->quat, r->hinge, r->slider, &st);
    double p[BR_STATE_MAX][3], q[BR_STATE_MAX][4], reach = 0;
    br_state_frame_poses(m, &st, p, q, d->frames);
    vec3 cm = v3_load(r->pos), origin = v3_load(p[d->surface_frame]);
    mat3 Rs = q_to_m3(q_load(q[d->surface_frame]));
    for (int v = 0; v < d->nvertices; v++) {
        vec3 at = v3_add(origin, m3_mul_v(Rs, v3_load(d->vertices + 3 * v)));
        reach = fmax(reach, v3_norm(v3_sub(at, cm)));
    }
    for (int i = 0; i < d->nparts; i++) {
        const struct br_drawing_part *pt = &d->parts[i];
        mat3 R = q_to_m3(q_load(q[pt->frame]));
        vec3 f = v3_load(p[pt->frame]);
        reach = fmax(reach, v3_norm(v3_sub(v3_add(f, m3_mul_v(R, v3_load(pt->a))), cm)));
        if (pt->kind == BR_PART_TUBE)
            reach = fmax(reach, v3_norm(v3_sub(v3_add(f, m3_mul_v(R, v3_load(pt->b))), cm)));
    }
    return reach;
}

/* free flight: the beam about the sail - its axis through the frame, its 1/e^2 radius as a
 * circle in the sail's plane and four lines along the axis upstream, and the offset line from
 * the axis to the reflector CM - each clipped to the frame's box */
static void put_beam_at_sail(FILE *fp, const struct br_model *m, const struct br_drawing *d,
                             const struct br_track_row *r, const vec3 *box, double *offset,
                             double *width)
{
    double on[3];
    br_model_beam_axis(m, r->t, r->pos, on, offset);
    vec3 axis = v3_load(d->beam_axis), x = fabs(axis.x) < 0.9 ? v3(1, 0, 0) : v3(0, 1, 0);
    vec3 u = v3_sub(x, v3_scale(axis, v3_dot(x, axis)));
    u = v3_scale(u, 1.0 / v3_norm(u));
    vec3 w = v3_cross(axis, u), c = v3_load(on);
    double ua[3];
    v3_store(u, ua);
    const double radius = br_model_beam_width(m, r->t, on, ua, d->span);
    *width = radius;
    double far = 4.0 * v3_norm(v3_sub(box[1], box[0]));
    put_segment(fp, v3_sub(c, v3_scale(axis, far)), v3_add(c, v3_scale(axis, far)), C_AXIS, box);
    enum { ARCS = 64 };
    for (int k = 0; k < ARCS && radius > 0; k++) {
        double a0 = 2 * M_PI * k / ARCS, a1 = 2 * M_PI * (k + 1) / ARCS;
        vec3 p0 = v3_add(c, v3_add(v3_scale(u, radius * cos(a0)), v3_scale(w, radius * sin(a0))));
        vec3 p1 = v3_add(c, v3_add(v3_scale(u, radius * cos(a1)), v3_scale(w, radius * sin(a1))));
        put_segment(fp, p0, p1, C_BEAM, box);
        if (k % (ARCS / 4) == 0) put_segment(fp, p0, v3_sub(p0, v3_scale(axis, far)), C_BEAM, box);
    }
    put_segment(fp, c, v3_load(r->pos), C_OFFSET, box);
}

enum br_status br_write_animation_movie(const char *run_dir, const char *out_dir,
                                        const struct br_model *m,
                                        const struct br_animation_options *opt, int frames,
                                        const struct br_hooks *hooks, struct br_error *err)
{
    const volatile sig_atomic_t *cancel = hooks ? hooks->cancel : NULL;
    if (!have_program("ffmpeg"))
        return br_fail(err, BR_ERR_UNSUPPORTED, NULL,
                       "ffmpeg is not installed (Debian's ffmpeg makes the movie)");
    if (frames < 2) frames = 2;
    struct br_track tr;
    enum br_status s = br_track_read_csv(run_dir, &tr, err);
    if (s) return s;
    struct br_drawing *d = NULL;
    if ((s = br_model_drawing(m, 8, 32, &d, err))) {
        br_track_free(&tr);
        return s;
    }
    char work[1100];
    snprintf(work, sizeof work, "%s/.movie-XXXXXX", out_dir);
    if (!mkdtemp(work)) {
        s = br_fail(err, BR_ERR_IO, NULL, "cannot make a directory in %s: %s", out_dir,
                    strerror(errno));
        goto done_early;
    }
    if (frames > tr.n) frames = (int)tr.n;
    /* free flight: a view that moves with the reflector CM, sized by the vehicle, not by the
     * source (which may be far away) */
    const int free_flight = br_model_params(m)->frame == BR_FRAME_FREE;
    const double half_free = 1.15 * vehicle_reach(m, d, &tr.row[0]);
    char path[1200];
    snprintf(path, sizeof path, "%s/movie.dat", work);
    FILE *dat = fopen(path, "w");
    snprintf(path, sizeof path, "%s/trail.dat", work);
    FILE *trail = fopen(path, "w");
    snprintf(path, sizeof path, "%s/ball.dat", work);
    FILE *ball = fopen(path, "w");
    if (!dat || !trail || !ball) {
        s = br_fail(err, BR_ERR_IO, NULL, "cannot write in %s: %s", work, strerror(errno));
        if (dat) fclose(dat);
        if (trail) fclose(trail);
        if (ball) fclose(ball);
        goto done;
    }
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    double *times = malloc(sizeof(double) * 6 * (size_t)frames);
    double *centre = times + frames, *offset = times + 4 * (size_t)frames,
           *width = times + 5 * (size_t)frames;
    const double t0 = tr.row[0].t, t1 = tr.row[tr.n - 1].t;
    long row = 0;
    for (int k = 0; k < frames && times; k++) {
        /* frames evenly spaced in time, each the last row at or before its time */
        double t = t0 + (t1 - t0) * k / (frames - 1);
        while (row + 1 < tr.n && tr.row[row + 1].t <= t + 1e-9 * (t1 - t0)) row++;
        const struct br_track_row *r = &tr.row[row];
        times[k] = r->t;
        vec3 box[2] = {v3_sub(v3_load(r->pos), v3(half_free, half_free, half_free)),
                       v3_add(v3_load(r->pos), v3(half_free, half_free, half_free))};
        for (int i = 0; i < 3; i++) centre[3 * k + i] = r->pos[i];
        struct br_state st;
        br_state_from_pose(m, r->t, r->pos, r->quat, r->hinge, r->slider, &st);
        double p[BR_STATE_MAX][3], q[BR_STATE_MAX][4];
        br_state_frame_poses(m, &st, p, q, d->frames);
        vec3 at[BR_STATE_MAX];
        mat3 R[BR_STATE_MAX];
        for (int f = 0; f < d->frames; f++) {
            at[f] = v3_load(p[f]);
            R[f] = q_to_m3(q_load(q[f]));
        }
#define PLACE(f, v) v3_add(at[f], m3_mul_v(R[f], v))
        const int sf = d->surface_frame, seg = d->nrim, rings = (d->nvertices - 1) / seg;
        /* the surface: its rings and every fourth spoke */
        for (int ring = 1; ring <= rings; ring++) {
            for (int l = 0; l <= seg; l++) {
                vec3 v = PLACE(sf, v3_load(d->vertices + 3 * (1 + (ring - 1) * seg + l % seg)));
                put_point(dat, v, C_SURFACE);
                double c[3] = {v.x, v.y, v.z};
                for (int i = 0; i < 3; i++) lo[i] = fmin(lo[i], c[i]), hi[i] = fmax(hi[i], c[i]);
            }
            fputc('\n', dat);
        }
        for (int l = 0; l < seg; l += 4) {
            put_point(dat, PLACE(sf, v3_load(d->vertices)), C_SURFACE);
            for (int ring = 1; ring <= rings; ring++)
                put_point(dat, PLACE(sf, v3_load(d->vertices + 3 * (1 + (ring - 1) * seg + l))),
                          C_SURFACE);
            fputc('\n', dat);
        }
        /* tubes, the ball, and the beam's rays to the rim */
        for (int i = 0; i < d->nparts; i++) {
            const struct br_drawing_part *pt = &d->parts[i];
            if (pt->kind == BR_PART_TUBE) {
                put_point(dat, PLACE(pt->frame, v3_load(pt->a)), C_TUBE);
                put_point(dat, PLACE(pt->frame, v3_load(pt->b)), C_TUBE);
                fputc('\n', dat);
            } else if (pt->kind == BR_PART_BALL) {
                vec3 b = PLACE(pt->frame, v3_load(pt->a));
                fprintf(ball, "%.7g %.7g %.7g\n\n\n", b.x, b.y, b.z);
                double c[3] = {b.x, b.y, b.z};
                for (int j = 0; j < 3; j++) lo[j] = fmin(lo[j], c[j]), hi[j] = fmax(hi[j], c[j]);
            }
        }
        for (int l = 0; l < seg; l += seg / 8 ? seg / 8 : 1) {
            vec3 target = PLACE(sf, v3_load(d->vertices + 3 * d->rim[l]));
            double tg[3] = {target.x, target.y, target.z}, o[3], dir[3];
            br_model_beam_ray(m, r->t, tg, o, dir);
            put_segment(dat, v3_load(o), target, C_RAY, free_flight ? box : NULL);
        }
        if (free_flight) put_beam_at_sail(dat, m, d, r, box, &offset[k], &width[k]);
#undef PLACE
        fputs("\n\n", dat);
        fprintf(trail, "%.7g %.7g %.7g\n", r->pos[0], r->pos[1], r->pos[2]);
    }
    for (int i = 0; i < 3 && !free_flight; i++) {
        lo[i] = fmin(lo[i], d->beam_origin[i]);
        hi[i] = fmax(hi[i], d->beam_origin[i]);
    }
    snprintf(path, sizeof path, "%s/source.dat", work);
    FILE *src = fopen(path, "w");
    if (src) {
        fprintf(src, "%.7g %.7g %.7g\n", d->beam_origin[0], d->beam_origin[1], d->beam_origin[2]);
        if (fclose(src) != 0) src = NULL;
    }
    int bad = !times || !src || ferror(dat) || ferror(trail) || ferror(ball);
    bad |= fclose(dat) != 0;
    bad |= fclose(trail) != 0;
    bad |= fclose(ball) != 0;
    if (bad) {
        s = br_fail(err, BR_ERR_IO, NULL, "cannot write the movie's frames in %s", work);
        free(times);
        goto done;
    }

    /* one script draws every frame: fixed axes around everything the run visits */
    snprintf(path, sizeof path, "%s/movie.gp", work);
    FILE *gp = fopen(path, "w");
    if (!gp) {
        s = br_fail(err, BR_ERR_IO, NULL, "cannot write %s: %s", path, strerror(errno));
        free(times);
        goto done;
    }
    double half = 0.5 * fmax(fmax(hi[0] - lo[0], hi[1] - lo[1]), 0.3 * (hi[2] - lo[2]));
    double cx = 0.5 * (lo[0] + hi[0]), cy = 0.5 * (lo[1] + hi[1]);
    char quoted[1400], title[1200];
    snprintf(title, sizeof title, "%s%s%s", opt && opt->title ? opt->title : "",
             opt && opt->outcome && opt->outcome[0] ? ": " : "",
             opt && opt->outcome ? opt->outcome : "");
    fprintf(gp,
            "set terminal pngcairo noenhanced size 960,720 font ',11'\n"
            "set view 78, 35\nset view equal xyz\nset xyplane at %.7g\n"
            "set xrange [%.7g:%.7g]\nset yrange [%.7g:%.7g]\nset zrange [%.7g:%.7g]\n"
            "set xlabel 'X (m)'\nset ylabel 'Y (m)'\nset zlabel 'Z (m)' rotate\n"
            "set ticslevel 0\nunset key\nset border 4095 lc rgb '#999999'\n"
            "set linetype 1 lc rgb '#5078c8' lw 1\nset linetype 2 lc rgb '#404040' lw 2\n"
            "set linetype 3 lc rgb '#e0b000' lw 1\nset linetype 4 lc rgb '#e0b000' dt 2\n"
            "set linetype 5 lc rgb '#c8a000' lw 1.5\nset linetype 6 lc rgb '#1090e0' lw 2\n"
            "array T[%d]\n",
            lo[2], cx - half, cx + half, cy - half, cy + half, lo[2], hi[2] + 0.05 * half,
            frames);
    for (int k = 0; k < frames; k++) fprintf(gp, "T[%d] = %.10g\n", k + 1, times[k]);
    /* free flight: each frame's axes about the reflector CM, and the beam there in the title */
    char moving[600] = "", caption[200] = "";
    if (free_flight) {
        fprintf(gp, "H = %.7g\narray X[%d]\narray Y[%d]\narray Z[%d]\narray OFF[%d]\narray W[%d]\n",
                half_free, frames, frames, frames, frames, frames);
        for (int k = 0; k < frames; k++)
            fprintf(gp,
                    "X[%d] = %.10g; Y[%d] = %.10g; Z[%d] = %.10g; OFF[%d] = %.6g; W[%d] = %.6g\n",
                    k + 1, centre[3 * k], k + 1, centre[3 * k + 1], k + 1, centre[3 * k + 2], k + 1,
                    offset[k] * 1e3, k + 1, width[k] * 1e3);
        snprintf(moving, sizeof moving,
                 "  set xrange [X[k+1]-H:X[k+1]+H]; set yrange [Y[k+1]-H:Y[k+1]+H]\n"
                 "  set zrange [Z[k+1]-H:Z[k+1]+H]; set xyplane at Z[k+1]-H\n");
        snprintf(caption, sizeof caption,
                 ".sprintf(\"   offset from the beam axis %%.4g mm, beam 1/e^2 radius %%.4g mm\", "
                 "OFF[k+1], W[k+1])");
    }
    free(times);
    fprintf(gp,
            "do for [k=0:%d] {\n"
            "  set output sprintf('frame%%05d.png', k)\n%s"
            "  set title sprintf(\"%%s\\nt = %%.2f s\", %s, T[k+1])%s\n"
            "  splot 'movie.dat' index k using 1:2:3:4 with lines lc variable, \\\n"
            "        'trail.dat' every ::0::k with lines lc rgb '#d000d0' lw 1.5, \\\n"
            "        'ball.dat' index k with points pt 7 ps 2 lc rgb '#c07020', \\\n"
            "        'source.dat' with points pt 9 ps 2 lc rgb '#e0b000'\n"
            "}\n",
            frames - 1, moving, br_gnuplot_quote(title, quoted, sizeof quoted), caption);
    if (fclose(gp) != 0) {
        s = br_fail(err, BR_ERR_IO, NULL, "cannot write %s", path);
        goto done;
    }
    char *gargv[] = {"gnuplot", "movie.gp", NULL};
    int rc = run_in(work, gargv, "gnuplot.log", cancel);
    if (rc == INTERRUPTED) {
        s = br_fail(err, BR_INTERRUPTED, NULL, "interrupted while drawing the movie's frames");
        goto done;
    }
    if (rc) {
        s = br_fail(err, BR_ERR_IO, NULL, rc == 127 ? "gnuplot is not installed"
                                                    : "gnuplot failed on the movie's frames");
        goto done;
    }
    /* 25 frames a second; H.264 in yuv420p plays everywhere (even sizes) */
    char out[1200];
    snprintf(out, sizeof out, "../animation.mp4.tmp");
    char *fargv[] = {"ffmpeg", "-y", "-loglevel", "error", "-framerate", "25", "-i",
                     "frame%05d.png", "-c:v", "libx264", "-pix_fmt", "yuv420p", "-f", "mp4",
                     out, NULL};
    rc = run_in(work, fargv, "ffmpeg.log", cancel);
    char tmp[1200], final[1200];
    snprintf(tmp, sizeof tmp, "%s/animation.mp4.tmp", out_dir);
    snprintf(final, sizeof final, "%s/animation.mp4", out_dir);
    if (rc == INTERRUPTED) {
        unlink(tmp);
        s = br_fail(err, BR_INTERRUPTED, NULL, "interrupted while ffmpeg joined the movie");
    } else if (rc) {
        unlink(tmp);
        s = br_fail(err, BR_ERR_IO, NULL, "ffmpeg failed to join the movie's frames");
    } else if (rename(tmp, final) != 0) {
        unlink(tmp);
        s = br_fail(err, BR_ERR_IO, NULL, "cannot write %s: %s", final, strerror(errno));
    }
done:
    remove_work(work, frames);
done_early:
    br_drawing_free(d);
    br_track_free(&tr);
    return s;
}
