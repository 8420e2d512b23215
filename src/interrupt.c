/*
** src/interrupt.c: SIGINT and SIGTERM as a request to stop
** (include/humpdyn/interrupt.h).  The flag is the one piece of process
** state a signal handler may touch; everything else stays per call.
*/
#include <pthread.h>
#include <signal.h>
#include <string.h>
#include <unistd.h>

#include "humpdyn/interrupt.h"

static atomic_int stop_signal;
static int depth;
static unsigned grace = HD_INTERRUPT_GRACE;
static struct sigaction saved[2], saved_alarm;
static const int signals[2] = {SIGINT, SIGTERM};

/* The first signal asks to stop and starts the grace period; the second
   takes the default action (SA_RESETHAND). */
static void on_signal(int sig)
{
  int expected = 0;
  if (atomic_compare_exchange_strong(&stop_signal, &expected, sig) && grace > 0)
    alarm(grace);
}

/* The grace period is over: end at once, with the status of the signal
   that asked to stop (the journal holds every chunk that finished; a
   record cut short is detected by its checksum). */
static void on_alarm(int sig)
{
  (void)sig;
  int s = atomic_load(&stop_signal);
  _exit(128 + (s > 0 ? s : SIGTERM));
}

void hd_interrupt_set_grace(unsigned seconds)
{
  grace = seconds;
}

/* Install the handlers (outermost call only), leaving ignored signals
   ignored, and clear the flag; then unblock the two signals (a process
   started with them blocked could not be stopped), so one already
   pending is taken now, by the handler. */
void hd_interrupt_catch(void)
{
  if (depth++ > 0)
    return;
  atomic_store(&stop_signal, 0);
  struct sigaction al;
  memset(&al, 0, sizeof al);
  al.sa_handler = on_alarm;
  sigemptyset(&al.sa_mask);
  sigaction(SIGALRM, &al, &saved_alarm);
  for (int i = 0; i < 2; i++) {
    sigaction(signals[i], NULL, &saved[i]);
    if (saved[i].sa_handler == SIG_IGN)
      continue;
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sa.sa_flags = SA_RESETHAND;
    sigemptyset(&sa.sa_mask);
    sigaction(signals[i], &sa, NULL);
  }
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_UNBLOCK, &set, NULL);
}

void hd_interrupt_release(void)
{
  if (depth == 0 || --depth > 0)
    return;
  for (int i = 0; i < 2; i++)
    sigaction(signals[i], &saved[i], NULL);
  alarm(0);
  sigaction(SIGALRM, &saved_alarm, NULL);
}

atomic_int *hd_interrupt_flag(void)
{
  return &stop_signal;
}
