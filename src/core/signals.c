/* SIGINT as a cancel flag, for a caller whose own handlers cannot run while the library
 * computes. A signal handler takes no context, so the flag and the handler it replaced live
 * here: the process has one SIGINT, and one catch at a time. */
#include <signal.h>
#include <stddef.h>

#include "beamrider.h"

static volatile sig_atomic_t *raised;
static struct sigaction replaced;

static void raise_flag(int sig)
{
    if (raised) *raised = sig;
}

int br_cancel_on_sigint(volatile sig_atomic_t *flag)
{
    if (raised || !flag) return -1;
    struct sigaction sa = {0};
    sa.sa_handler = raise_flag;
    sigemptyset(&sa.sa_mask);
    raised = flag;
    if (sigaction(SIGINT, &sa, &replaced)) {
        raised = NULL;
        return -1;
    }
    return 0;
}

void br_cancel_on_sigint_end(void)
{
    if (!raised) return;
    sigaction(SIGINT, &replaced, NULL);
    raised = NULL;
}
