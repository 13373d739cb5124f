/* beamrider animate: the animated 3-D view of a finished simulate run */
#include <getopt.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"
#include "commands.h"

static const char help[] =
    "usage: beamrider animate RUN_DIR [--frames N] [--movie | --no-movie] [--quiet]\n"
    "\n"
    "Writes, into RUN_DIR (the output directory of a 'beamrider simulate' run):\n"
    "  animation.html  one self-contained page (three.js inlined; works offline from a file):\n"
    "                  the vehicle as the model draws it - reflector surface, mast, ball,\n"
    "                  hinge and slider - moving as the run went, the beam's source, axis\n"
    "                  and rays, the reflector CM's trail, a time slider, play/pause, speed,\n"
    "                  an orbiting camera (drag, scroll), the title, outcome and time\n"
    "  animation.mp4   the same run for slides, from gnuplot frames joined by ffmpeg (skipped\n"
    "                  with a note when ffmpeg is not installed)\n"
    "A run in free flight (frame=free) is framed by the sail and followed (its bounds hidden\n"
    "at first), with the beam drawn where the sail is: its 1/e^2 radius there, its axis and\n"
    "the sail's offset from it.\n"
    "The model is rebuilt from the run's record (run.json: its command line and parameters);\n"
    "a case whose files changed since the run is refused.\n"
    "\n"
    "options:\n"
    "  --frames N         the most frames the page shows (default 2000); longer runs are\n"
    "                     decimated, as the page says\n"
    "  --movie-frames N   frames of the movie (default 250, 10 s at 25 frames/s)\n"
    "  --no-movie         the page only\n"
    "  --quiet, -q        no summary\n"
    "\n"
    "'beamrider simulate --animate' writes the same files with the run.\n"
    "Exit status: 0 done, 1 a file could not be written (or three.js is not installed),\n"
    "2 bad usage, no simulate run in RUN_DIR, or a run.json or simulation.csv that is\n"
    "damaged, cut short or not a regular file, 130 interrupted (SIGINT or SIGTERM: gnuplot\n"
    "or ffmpeg ended, nothing written).\n";

static volatile sig_atomic_t interrupted;
static void on_signal(int sig)
{
    (void)sig;
    interrupted = 1;
}

/* rebuild the case of a simulate command line: its CASE_DIR, --case, --set, --memo-numerics
 * and --stop-on-bounce */
static int recorded_case(int argc, char **argv, const char *run_dir, struct cli_case *c,
                         int *stop_bounce)
{
    static const struct option opts[] = {
        {"out", required_argument, 0, 'o'},  {"set", required_argument, 0, 's'},
        {"case", required_argument, 0, 'c'}, {"memo-numerics", no_argument, 0, 'M'},
        {"quiet", no_argument, 0, 'q'},      {"no-plot", no_argument, 0, 'P'},
        {"stop-on-bounce", no_argument, 0, 'B'}, {"animate", no_argument, 0, 'A'},
        {0, 0, 0, 0}};
    int opt;
    optind = 1;
    opterr = 0;
    while ((opt = getopt_long(argc, argv, "o:s:c:q", opts, NULL)) != -1) {
        if (cli_common_option(c, opt, optarg) < 0) return -1;
        if (opt == 'B') *stop_bounce = 1;
    }
    opterr = 1;
    if (optind < argc) {
        c->dir = argv[optind];
        /* a relative case directory was relative to where the run was started: the run's own
         * directory is the case directory unless --out said otherwise */
        char path[1100];
        snprintf(path, sizeof path, "%s/param_inputs", c->dir);
        if (access(path, R_OK) != 0) c->dir = run_dir;
    }
    return 0;
}

int cmd_animate(int argc, char **argv)
{
    static const struct option opts[] = {
        {"frames", required_argument, 0, 'f'}, {"movie-frames", required_argument, 0, 'm'},
        {"no-movie", no_argument, 0, 'N'},     {"movie", no_argument, 0, 'V'},
        {"quiet", no_argument, 0, 'q'},        {"help", no_argument, 0, 'h'},
        {0, 0, 0, 0}};
    int frames = 0, movie_frames = 250, movie = 1, quiet = 0, opt;
    optind = 1;
    while ((opt = getopt_long(argc, argv, "qh", opts, NULL)) != -1) {
        switch (opt) {
        case 'f':
            if (cli_parse_count("animate", "--frames", optarg, 2, 100000, &frames)) return EXIT_BAD_INPUT;
            break;
        case 'm':
            if (cli_parse_count("animate", "--movie-frames", optarg, 2, 10000, &movie_frames))
                return EXIT_BAD_INPUT;
            break;
        case 'N': movie = 0; break;
        case 'V': movie = 1; break;
        case 'q': quiet = 1; break;
        case 'h': fputs(help, stdout); return EXIT_OK;
        default: fputs(help, stderr); return EXIT_BAD_INPUT;
        }
    }
    if (optind + 1 != argc) {
        fprintf(stderr, "beamrider animate: give one RUN_DIR (the output directory of a "
                        "simulate run)\n");
        return EXIT_BAD_INPUT;
    }
    const char *run_dir = argv[optind];
    char record[1100];
    snprintf(record, sizeof record, "%s/run.json", run_dir);
    struct stat st;
    if (lstat(record, &st) != 0) {
        fprintf(stderr, "beamrider animate: %s/run.json records no simulate run: run 'beamrider "
                        "simulate --out %s' first\n", run_dir, run_dir);
        return EXIT_BAD_INPUT;
    }
    struct br_error err = {0};
    struct br_run_entry entry;
    if (br_run_record_read(run_dir, "simulate", &entry, &err)) {
        cli_report(&err);
        if (!strcmp(err.field, "command"))
            fprintf(stderr, "beamrider animate: run 'beamrider simulate --out %s' first\n",
                    run_dir);
        return EXIT_BAD_INPUT;
    }
    struct cli_case c = {0};
    struct cli_run run = {0};
    struct br_model *m = NULL;
    int stop_bounce = 0, rc = EXIT_BAD_INPUT;
    if (entry.argc < 2 || strcmp(entry.argv[1], "simulate")) {
        fprintf(stderr, "beamrider animate: %s/run.json: the simulate entry has no simulate "
                        "command line\n", run_dir);
        goto done;
    }
    if (entry.nparams == 0) {
        fprintf(stderr, "beamrider animate: %s/run.json: parameters: the simulate entry records "
                        "none, so its case cannot be checked\n", run_dir);
        goto done;
    }
    if (recorded_case(entry.argc - 1, entry.argv + 1, run_dir, &c, &stop_bounce)) goto done;
    if ((rc = cli_load(&c))) goto done;
    if (stop_bounce) c.p.stop_on_multiple_reflection = 1;
    if ((rc = cli_model(&c, &m))) goto done;
    char why[600];
    struct br_params now_used; /* as the run record holds them: the bounds resolved */
    if (br_run_entry_changed(&entry, cli_used(m, &now_used), why, sizeof why)) {
        fprintf(stderr, "beamrider animate: the case changed since the run: %s; run simulate "
                        "again\n", why);
        rc = EXIT_BAD_INPUT;
        goto done;
    }
    char title[1200];
    snprintf(title, sizeof title, "%s", cli_title(&c));

    cli_run_init(&run, "animate", argc, argv, &c, run_dir);
    /* from the stage on, a signal ends gnuplot or ffmpeg and the command, with nothing written */
    struct cli_signals old_signals;
    cli_signals_catch(&old_signals, on_signal);
    struct br_hooks hooks = {NULL, NULL, NULL, &interrupted};
    rc = EXIT_FAILURE_IO;
    if (cli_run_start(&run)) goto restore;
    struct br_animation_options ao = {title, entry.status, frames, NULL};
    enum br_status s = br_write_animation(run_dir, run.out, m, &ao, &err);
    if (s) {
        /* a damaged simulation.csv is bad input, as a damaged record is */
        cli_report(&err);
        rc = cli_exit_code(s);
        goto restore;
    }
    if (movie) {
        enum br_status ms =
            br_write_animation_movie(run_dir, run.out, m, &ao, movie_frames, &hooks, &err);
        if (ms == BR_ERR_UNSUPPORTED)
            fprintf(stderr, "beamrider animate: note: no animation.mp4: %s\n", err.message);
        else if (ms && ms != BR_INTERRUPTED)
            fprintf(stderr, "beamrider: warning: no animation.mp4: %s\n", err.message);
    }
    if (interrupted) {
        fprintf(stderr, "beamrider animate: interrupted; nothing written\n");
        rc = EXIT_INTERRUPTED;
        goto restore;
    }
    struct br_params used;
    rc = cli_run_finish(&run, &c, cli_used(m, &used), "written", EXIT_OK);
    if (!rc && !quiet) printf("animate: %s/animation.html (open it in a browser)\n", run.dir);
restore:
    rc = cli_run_finish(&run, &c, NULL, NULL, rc); /* (unpublished: the stage goes) */
    cli_signals_restore(&old_signals);
done:
    rc = cli_run_finish(&run, &c, NULL, NULL, rc);
    br_model_free(m);
    cli_case_free(&c);
    br_run_entry_free(&entry);
    return rc;
}
