/* the animated 3-D view of a run: one self-contained HTML page with three.js inlined, the
 * vehicle drawn from the library's own geometry and moved by the library's poses */
#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/error.h"
#include "core/file.h"
#include "core/vecmath.h"
#include "io.h"
#include "model.h"
#include "radiation/beam.h"
#include "radiation/optics.h"
#include "page_animation.h"
#include "page_viewer.h"

#ifndef BR_THREE_DIR
#define BR_THREE_DIR "/usr/share/javascript/three"
#endif

enum { RAY_SEGMENTS = 8, MAX_FRAMES_DEFAULT = 2000, FRAMES_MAX = 100000, IRRADIANCE_FRAMES = 600 };

void br_track_free(struct br_track *tr)
{
    free(tr->row);
    memset(tr, 0, sizeof *tr);
}

int br_track_push(struct br_track *tr, const struct br_track_row *r)
{
    if (tr->n == tr->cap) {
        long cap = tr->cap ? 2 * tr->cap : 1024;
        struct br_track_row *row = realloc(tr->row, sizeof *row * (size_t)cap);
        if (!row) return -1;
        tr->row = row;
        tr->cap = cap;
    }
    tr->row[tr->n++] = *r;
    return 0;
}

int br_track_sample(void *ctx, const struct br_model *m, const struct br_sample *s)
{
    (void)m;
    const double *x = s->state->x;
    struct br_track_row r = {s->t, {x[BR_X_POS], x[BR_X_POS + 1], x[BR_X_POS + 2]},
                             {x[BR_X_QUAT], x[BR_X_QUAT + 1], x[BR_X_QUAT + 2], x[BR_X_QUAT + 3]},
                             {s->hinge[0], s->hinge[1]}, s->slider, s->flux, s->tilt * 180.0 / M_PI};
    return br_track_push(ctx, &r);
}

/* the columns of simulation.csv a track needs, found by name */
static const char *const track_columns[] = {"time_s", "refl_x_m", "refl_y_m", "refl_z_m", "q1",
                                            "q2", "q3", "q4", "hinge1_rad", "hinge2_rad",
                                            "slider_m", "flux_W_m2", "tilt_deg"};
enum { NCOL = sizeof track_columns / sizeof *track_columns, MAX_CSV_COLUMNS = 64 };

static enum br_status bad_row(struct br_error *err, const char *path, long line,
                              const char *field, const char *what)
{
    br_fail(err, BR_ERR_INPUT, field, "%s", what);
    if (err) {
        snprintf(err->file, sizeof err->file, "%.1023s", path);
        err->line = (int)line;
    }
    return BR_ERR_INPUT;
}

enum br_status br_track_read_csv(const char *dir, struct br_track *tr, struct br_error *err)
{
    memset(tr, 0, sizeof *tr);
    char path[1100];
    snprintf(path, sizeof path, "%s/simulation.csv", dir);
    char *text;
    size_t size;
    enum br_status s = br_file_read(path, "simulation.csv", BR_TRACK_MAX_BYTES, &text, &size, err);
    if (s) return s;
    int where[NCOL];
    for (int k = 0; k < NCOL; k++) where[k] = -1;
    const char *const end = text + size;
    char *line = text, *next;
    long lineno = 0;
    char what[200];
    for (; !s && line < end; line = next) {
        char *nl = memchr(line, '\n', (size_t)(end - line));
        next = nl ? nl + 1 : (char *)end;
        size_t len = (size_t)((nl ? nl : end) - line);
        lineno++;
        /* written by simulate: text, no byte a message could not show */
        long bad = br_text_bad_byte(line, len);
        if (bad >= 0) {
            snprintf(what, sizeof what, "a control byte 0x%02x at column %ld: not the CSV that "
                     "simulate writes", (unsigned char)line[bad], bad + 1);
            s = bad_row(err, path, lineno, "simulation.csv", what);
            break;
        }
        if (nl) *nl = '\0';
        if (lineno == 1) { /* the header: the columns by name */
            int col = 0;
            for (char *c = line; col < MAX_CSV_COLUMNS; col++) {
                size_t n = strcspn(c, ",\r");
                for (int k = 0; k < NCOL; k++)
                    if (where[k] < 0 && strlen(track_columns[k]) == n &&
                        !strncmp(c, track_columns[k], n))
                        where[k] = col;
                if (c[n] != ',') break;
                c += n + 1;
            }
            for (int k = 0; k < NCOL && !s; k++)
                if (where[k] < 0)
                    s = bad_row(err, path, 1, track_columns[k], "no such column in the header");
            continue;
        }
        double v[MAX_CSV_COLUMNS];
        int col = 0;
        char *c = line, *stop;
        while (col < MAX_CSV_COLUMNS) {
            v[col] = strtod(c, &stop);
            if (stop == c) break;
            col++;
            c = stop;
            if (*c != ',') break;
            c++;
        }
        for (int k = 0; k < NCOL && !s; k++)
            if (where[k] >= col || !isfinite(v[where[k]]))
                s = bad_row(err, path, lineno, track_columns[k], "no finite number in this column");
        if (s) break;
        struct br_track_row r;
        double *dst[NCOL] = {&r.t, &r.pos[0], &r.pos[1], &r.pos[2], &r.quat[0], &r.quat[1],
                             &r.quat[2], &r.quat[3], &r.hinge[0], &r.hinge[1], &r.slider,
                             &r.flux, &r.tilt_deg};
        for (int k = 0; k < NCOL; k++) *dst[k] = v[where[k]];
        if (tr->n && !(r.t > tr->row[tr->n - 1].t)) {
            snprintf(what, sizeof what, "the time does not increase: %.17g after %.17g", r.t,
                     tr->row[tr->n - 1].t);
            s = bad_row(err, path, lineno, "time_s", what);
        } else if (br_track_push(tr, &r))
            s = br_fail(err, BR_ERR_NOMEM, NULL, "no memory for %ld rows", tr->n);
    }
    free(text);
    if (!s && lineno == 0) s = bad_row(err, path, 0, "simulation.csv", "an empty file: no header");
    else if (!s && tr->n == 0) s = bad_row(err, path, lineno, "simulation.csv", "no rows");
    if (s) br_track_free(tr);
    return s;
}

void br_page_string(FILE *fp, const char *s)
{
    fputc('"', fp);
    for (; s && *s; s++) {
        unsigned char c = (unsigned char)*s;
        if (c == '"' || c == '\\') fprintf(fp, "\\%c", c);
        else if (c < 0x20 || c == '<' || c == '>' || c == '&') fprintf(fp, "\\u%04x", c);
        else fputc(c, fp);
    }
    fputc('"', fp);
}

void br_page_numbers(FILE *fp, const double *v, long n, int prec)
{
    char buf[40];
    fputc('[', fp);
    for (long i = 0; i < n; i++) {
        br_format_g(buf, isfinite(v[i]) ? v[i] : 0.0, prec);
        if (i) fputc(',', fp);
        fputs(buf, fp);
    }
    fputc(']', fp);
}

static void json_vec(FILE *fp, const char *name, const double *v)
{
    fprintf(fp, "\"%s\":", name);
    br_page_numbers(fp, v, 3, 10);
}

static void base64(FILE *fp, const unsigned char *b, size_t n)
{
    static const char abc[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    fputc('"', fp);
    for (size_t i = 0; i < n; i += 3) {
        unsigned v = (unsigned)b[i] << 16 | (i + 1 < n ? (unsigned)b[i + 1] << 8 : 0) |
                     (i + 2 < n ? b[i + 2] : 0);
        fputc(abc[v >> 18 & 63], fp);
        fputc(abc[v >> 12 & 63], fp);
        fputc(i + 1 < n ? abc[v >> 6 & 63] : '=', fp);
        fputc(i + 2 < n ? abc[v & 63] : '=', fp);
    }
    fputc('"', fp);
}

static const char *part_kind(enum br_part_kind k)
{
    static const char *const names[] = {"surface", "tube", "ball", "hinge", "slider"};
    return (unsigned)k < sizeof names / sizeof *names ? names[k] : "?";
}

/* the optics region of each vertex of the surface (optics_regions), for the page to tint them:
 * nothing for a sail of one region */
static void put_regions(FILE *fp, const struct br_model *m, const struct br_drawing *d)
{
    if (!m->optics.regions) return;
    fputs(",\"region\":[", fp);
    for (int v = 0; v < d->nvertices; v++)
        fprintf(fp, "%s%d", v ? "," : "", br_optics_region(&m->optics, v3_load(d->vertices + 3 * v)));
    fputc(']', fp);
}

static void put_geometry(FILE *fp, const struct br_model *m, const struct br_drawing *d)
{
    fprintf(fp, "{\"frames\":%d,\"surface_frame\":%d,\"span\":", d->frames, d->surface_frame);
    br_page_numbers(fp, &d->span, 1, 8);
    fputs(",\"parts\":[", fp);
    for (int i = 0; i < d->nparts; i++) {
        const struct br_drawing_part *p = &d->parts[i];
        fprintf(fp, "%s{\"kind\":\"%s\",\"name\":", i ? "," : "", part_kind(p->kind));
        br_page_string(fp, p->name);
        fprintf(fp, ",\"frame\":%d,", p->frame);
        json_vec(fp, "a", p->a);
        fputc(',', fp);
        json_vec(fp, "b", p->b);
        fputs(",\"radius\":", fp);
        br_page_numbers(fp, &p->radius, 1, 8);
        fprintf(fp, ",\"locked\":%d}", p->locked);
    }
    fputs("],\"vertices\":", fp);
    br_page_numbers(fp, d->vertices, 3L * d->nvertices, 7);
    fputs(",\"triangles\":[", fp);
    for (long i = 0; i < 3L * d->ntriangles; i++) fprintf(fp, "%s%d", i ? "," : "", d->triangles[i]);
    fputs("],\"rim\":[", fp);
    for (int i = 0; i < d->nrim; i++) fprintf(fp, "%s%d", i ? "," : "", d->rim[i]);
    fputs("],", fp);
    json_vec(fp, "beam_axis", d->beam_axis);
    fputc(',', fp);
    json_vec(fp, "beam_origin", d->beam_origin);
    put_regions(fp, m, d);
    fputc('}', fp);
}

/* the rows shown: every k-th, and the last */
static long shown_rows(long n, int max_frames, long *every)
{
    long k = 1;
    if (n > max_frames) k = (n - 1 + (max_frames - 2)) / (max_frames - 1);
    *every = k;
    return (n - 1) / k + 1 + ((n - 1) % k != 0);
}

static long shown_index(long n, long every, long j)
{
    long i = j * every;
    return i < n ? i : n - 1;
}

/* in free flight, the beam where the sail is, per shown frame: the point of the beam's axis
 * nearest the reflector CM, the CM's offset from it and the beam's 1/e^2 radius there */
static void put_beam_at_sail(FILE *fp, const struct br_model *m, const struct br_drawing *d,
                             const struct br_track *tr, long every, long shown, double *work)
{
    double *on = work, *offset = work + 3 * shown, *width = work + 4 * shown;
    /* across the axis: inertial X made square to it (Y when the axis lies along X) */
    vec3 axis = v3_load(d->beam_axis), x = fabs(axis.x) < 0.9 ? v3(1, 0, 0) : v3(0, 1, 0);
    vec3 across = v3_sub(x, v3_scale(axis, v3_dot(x, axis)));
    double a[3];
    v3_store(v3_scale(across, 1.0 / v3_norm(across)), a);
    for (long j = 0; j < shown; j++) {
        const struct br_track_row *r = &tr->row[shown_index(tr->n, every, j)];
        br_model_beam_axis(m, r->t, r->pos, on + 3 * j, &offset[j]);
        width[j] = br_model_beam_width(m, r->t, on + 3 * j, a, d->span);
    }
    fputs(",\"beam\":{\"across\":", fp);
    br_page_numbers(fp, a, 3, 8);
    fputs(",\"axis_at\":", fp);
    br_page_numbers(fp, on, 3 * shown, 8);
    fputs(",\"offset\":", fp);
    br_page_numbers(fp, offset, shown, 6);
    fputs(",\"width\":", fp);
    br_page_numbers(fp, width, shown, 6);
    fputc('}', fp);
}

enum br_status br_track_put_json(FILE *fp, const struct br_model *m, const struct br_track *tr,
                                 const char *title, const char *outcome, int max_frames,
                                 struct br_error *err)
{
    if (max_frames <= 0) max_frames = MAX_FRAMES_DEFAULT;
    if (max_frames < 2) max_frames = 2;
    if (max_frames > FRAMES_MAX) max_frames = FRAMES_MAX;
    struct br_drawing *d;
    enum br_status s = br_model_drawing(m, 16, 48, &d, err);
    if (s) return s;
    long every, shown = shown_rows(tr->n, max_frames, &every);
    const int F = d->frames;
    /* ray targets: the apex and RAY_SEGMENTS points round the rim */
    int targets[RAY_SEGMENTS + 1], nt = 0;
    targets[nt++] = 0;
    for (int k = 0; k < RAY_SEGMENTS; k++) targets[nt++] = d->rim[k * d->nrim / RAY_SEGMENTS];
    double *pose = malloc(sizeof(double) * 7 * (size_t)F * (size_t)shown);
    double *t = malloc(sizeof(double) * (size_t)shown), *tilt = malloc(sizeof(double) * (size_t)shown);
    double *flux = malloc(sizeof(double) * (size_t)shown);
    double *origins = malloc(sizeof(double) * 3 * (size_t)nt * (size_t)shown);
    /* the irradiance on the surface (flux times the cosine of incidence) at every vertex, at
     * up to IRRADIANCE_FRAMES of the shown frames */
    long irr_every = (shown + IRRADIANCE_FRAMES - 1) / IRRADIANCE_FRAMES;
    long nirr = (shown + irr_every - 1) / irr_every;
    double *irr = malloc(sizeof(double) * (size_t)d->nvertices * (size_t)nirr);
    unsigned char *irr8 = malloc((size_t)d->nvertices * (size_t)nirr);
    double irr_max = 0;
    const int free_flight = br_model_params(m)->frame == BR_FRAME_FREE;
    double *beam = free_flight ? malloc(sizeof(double) * 5 * (size_t)shown) : NULL;
    if (!pose || !t || !tilt || !flux || !origins || !irr || !irr8 || (free_flight && !beam)) {
        s = br_fail(err, BR_ERR_NOMEM, NULL, "no memory for %ld frames", shown);
        goto done;
    }
    int origins_move = 0;
    for (long j = 0; j < shown; j++) {
        const struct br_track_row *r = &tr->row[shown_index(tr->n, every, j)];
        struct br_state st;
        br_state_from_pose(m, r->t, r->pos, r->quat, r->hinge, r->slider, &st);
        double p[BR_STATE_MAX][3], q[BR_STATE_MAX][4];
        br_state_frame_poses(m, &st, p, q, F);
        for (int f = 0; f < F; f++) {
            double *o = pose + 7 * ((size_t)j * F + f);
            for (int k = 0; k < 3; k++) o[k] = p[f][k];
            for (int k = 0; k < 4; k++) o[3 + k] = q[f][k];
        }
        t[j] = r->t;
        tilt[j] = r->tilt_deg;
        flux[j] = r->flux;
        /* where the beam's rays to the targets start (the library's beam, not the page's) */
        mat3 R = q_to_m3(q_load(q[d->surface_frame]));
        for (int k = 0; k < nt; k++) {
            const double *v = d->vertices + 3 * targets[k];
            double target[3], dir[3], *o = origins + 3 * ((size_t)j * nt + k);
            v3_store(v3_add(v3_load(p[d->surface_frame]), m3_mul_v(R, v3_load(v))), target);
            br_model_beam_ray(m, r->t, target, o, dir);
            for (int i = 0; i < 3; i++) origins_move |= o[i] != d->beam_origin[i];
        }
        if (j % irr_every == 0)
            for (int v = 0; v < d->nvertices; v++) {
                double target[3], dir[3];
                vec3 at = v3_add(v3_load(p[d->surface_frame]), m3_mul_v(R, v3_load(d->vertices + 3 * v)));
                vec3 n = m3_mul_v(R, v3_load(d->normals + 3 * v));
                v3_store(at, target);
                double e = br_model_intensity(m, r->t, target, dir);
                e *= fmax(0.0, v3_dot(v3_load(dir), n));
                irr[(size_t)(j / irr_every) * d->nvertices + v] = e;
                irr_max = fmax(irr_max, e);
            }
    }
    for (size_t i = 0; i < (size_t)d->nvertices * (size_t)nirr; i++)
        irr8[i] = irr_max > 0 ? (unsigned char)lround(255.0 * irr[i] / irr_max) : 0;
    const struct br_params *par = br_model_params(m);
    char note[512];
    double dt = tr->n > 1 ? (tr->row[tr->n - 1].t - tr->row[0].t) / (double)(tr->n - 1) : 0;
    if (every > 1)
        snprintf(note, sizeof note,
                 "showing %ld of the run's %ld rows (every %ld%s, %.3g s apart; poses between "
                 "them interpolated for playback; motions faster than %.3g Hz alias at this "
                 "spacing: animate --frames shows more)",
                 shown, tr->n, every, every == 2 ? "nd" : every == 3 ? "rd" : "th", dt * every,
                 0.5 / (dt * every));
    else
        snprintf(note, sizeof note, "every one of the run's %ld rows, %.3g s apart", tr->n, dt);
    size_t nn = strlen(note);
    double thin = d->span * 0.004;
    if (par->tube_radius < thin && par->mast != BR_MAST_NONE)
        snprintf(note + nn, sizeof note - nn, "; the mast tube (radius %.3g mm) drawn thicker",
                 par->tube_radius * 1e3);

    fputs("{\"title\":", fp);
    br_page_string(fp, title);
    fputs(",\"outcome\":", fp);
    br_page_string(fp, outcome);
    fputs(",\"note\":", fp);
    br_page_string(fp, note);
    fprintf(fp, ",\"rows\":%ld,\"shown\":%ld,\"every\":%ld,\"t\":", tr->n, shown, every);
    br_page_numbers(fp, t, shown, 10);
    fputs(",\"pose\":", fp);
    br_page_numbers(fp, pose, 7L * F * shown, 7);
    fputs(",\"tilt\":", fp);
    br_page_numbers(fp, tilt, shown, 5);
    fputs(",\"flux\":", fp);
    br_page_numbers(fp, flux, shown, 5);
    fputs(",\"ray_targets\":[", fp);
    for (int k = 0; k < nt; k++) fprintf(fp, "%s%d", k ? "," : "", targets[k]);
    fputc(']', fp);
    if (origins_move) {
        fputs(",\"ray_origins\":", fp);
        br_page_numbers(fp, origins, 3L * nt * shown, 7);
    }
    fprintf(fp, ",\"irradiance\":{\"every\":%ld,\"max\":", irr_every);
    br_page_numbers(fp, &irr_max, 1, 6);
    fputs(",\"bytes\":", fp);
    base64(fp, irr8, (size_t)d->nvertices * (size_t)nirr);
    fputc('}', fp);
    double centre[2] = {par->source[0], par->source[1]}, bound[2];
    br_model_bounds(m, &bound[0], &bound[1], NULL);
    fputs(",\"bounds\":{\"radius\":", fp);
    br_page_numbers(fp, &bound[0], 1, 8);
    fputs(",\"height\":", fp);
    br_page_numbers(fp, &bound[1], 1, 8);
    fputs(",\"z0\":", fp);
    br_page_numbers(fp, &tr->row[0].pos[2], 1, 10);
    fputs(",\"centre\":", fp);
    br_page_numbers(fp, centre, 2, 10);
    fputc('}', fp);
    if (par->frame == BR_FRAME_FREE) {
        fputs(",\"frame\":\"free\"", fp);
        put_beam_at_sail(fp, m, d, tr, every, shown, beam);
    }
    fputs(",\"geometry\":", fp);
    put_geometry(fp, m, d);
    fputc('}', fp);
done:
    free(pose);
    free(t);
    free(tilt);
    free(flux);
    free(origins);
    free(irr);
    free(irr8);
    free(beam);
    br_drawing_free(d);
    return s;
}

/* copy a script file into the page; "</script" inside would close the element early */
static enum br_status copy_script(FILE *out, const char *path, struct br_error *err)
{
    FILE *in = fopen(path, "rb");
    if (!in)
        return br_fail(err, BR_ERR_UNSUPPORTED, NULL,
                       "cannot read %s: the animated view inlines three.js (Debian's libjs-three)",
                       path);
    static const char close_tag[] = "</script";
    size_t match = 0;
    int c;
    while ((c = fgetc(in)) != EOF) {
        if (tolower(c) == close_tag[match]) {
            if (++match == sizeof close_tag - 1) {
                fputs("<\\/script", out);
                match = 0;
            }
            continue;
        }
        if (match) fwrite(close_tag, 1, match, out);
        match = 0;
        if (c == close_tag[0]) match = 1;
        else fputc(c, out);
    }
    if (match) fwrite(close_tag, 1, match, out);
    int bad = ferror(in);
    fclose(in);
    return bad ? br_fail(err, BR_ERR_IO, NULL, "cannot read %s", path) : BR_OK;
}

enum br_status br_page_write(FILE *fp, const char *page, const char *three_dir,
                             enum br_status (*data)(void *ctx, FILE *fp, struct br_error *err),
                             void *ctx, struct br_error *err)
{
    if (!three_dir) three_dir = getenv("BEAMRIDER_THREE_DIR");
    if (!three_dir || !*three_dir) three_dir = BR_THREE_DIR;
    char three[1100], orbit[1100];
    snprintf(three, sizeof three, "%s/three.min.js", three_dir);
    snprintf(orbit, sizeof orbit, "%s/examples/js/controls/OrbitControls.js", three_dir);
    const char *c = page;
    while (*c) {
        const char *at = strstr(c, "@@");
        if (!at) {
            fputs(c, fp);
            break;
        }
        fwrite(c, 1, (size_t)(at - c), fp);
        enum br_status s = BR_OK;
        if (!strncmp(at, "@@THREE@@", 9)) s = copy_script(fp, three, err);
        else if (!strncmp(at, "@@ORBIT@@", 9)) {
            /* the page orbits with the controls three.js ships; without them it keeps still */
            FILE *probe = fopen(orbit, "rb");
            if (probe) {
                fclose(probe);
                s = copy_script(fp, orbit, err);
            }
        } else if (!strncmp(at, "@@VIEWER@@", 10)) fputs(br_page_viewer, fp);
        else if (!strncmp(at, "@@DATA@@", 8)) s = data(ctx, fp, err);
        else {
            fputs("@@", fp);
            c = at + 2;
            continue;
        }
        if (s) return s;
        c = strchr(at + 2, '@') + 2;
    }
    return ferror(fp) ? br_fail(err, BR_ERR_IO, NULL, "cannot write the page") : BR_OK;
}

struct run_page {
    const struct br_model *m;
    const struct br_track *tr;
    const struct br_animation_options *opt;
    const char *title;
};

static enum br_status run_data(void *ctx, FILE *fp, struct br_error *err)
{
    const struct run_page *rp = ctx;
    return br_track_put_json(fp, rp->m, rp->tr, rp->title, rp->opt->outcome ? rp->opt->outcome : "",
                             rp->opt->max_frames, err);
}

enum br_status br_write_animation(const char *run_dir, const char *out_dir,
                                  const struct br_model *m,
                                  const struct br_animation_options *opt, struct br_error *err)
{
    struct br_animation_options none = {0};
    if (!opt) opt = &none;
    const char *dir = run_dir;
    struct br_track tr;
    enum br_status s = br_track_read_csv(dir, &tr, err);
    if (s) return s;
    const char *title = opt->title;
    if (!title) {
        title = strrchr(dir, '/');
        title = title && title[1] ? title + 1 : dir;
    }
    struct run_page rp = {m, &tr, opt, title};
    struct br_atomic_file f;
    s = br_atomic_open(&f, out_dir, "animation.html", err);
    if (!s) {
        s = br_page_write(f.fp, br_page_animation, opt->three_dir, run_data, &rp, err);
        if (s) br_atomic_abort(&f);
        else s = br_atomic_commit(&f, err);
    }
    br_track_free(&tr);
    return s;
}

