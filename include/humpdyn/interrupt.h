/*
** include/humpdyn/interrupt.h: SIGINT and SIGTERM as a request to stop.
**
** While caught, the first SIGINT or SIGTERM only sets a flag (the signal
** number), which long computations poll between units of work (the pool
** between cases, a script's guard at its next count hook) and starts a
** grace period (hd_interrupt_set_grace, HD_INTERRUPT_GRACE seconds by
** default) after which the process ends at once with 128 + the signal;
** a second one takes the default action (SA_RESETHAND: it terminates).
** A signal
** that was ignored when humpdyn started (a background job of a shell)
** stays ignored; one that was blocked is unblocked (a pending one is
** taken then).  Catching nests: the handlers are installed by the first
** hd_interrupt_catch and restored by the matching last release; main.c
** makes the first call before anything else, so no signal finds humpdyn
** without its handler (src/lua/cli.lua releases it for the commands
** that do not stop on signals).
*/
#ifndef HUMPDYN_INTERRUPT_H
#define HUMPDYN_INTERRUPT_H

#include <stdatomic.h>

#define HD_INTERRUPT_GRACE 10

void hd_interrupt_catch(void);
void hd_interrupt_release(void);

/* Seconds between the first signal and the end (0: no deadline). */
void hd_interrupt_set_grace(unsigned seconds);

/* The flag: 0, or the number of the signal that asked to stop.  A
   lock-free atomic, so both the handler and the worker threads may touch
   it. */
atomic_int *hd_interrupt_flag(void);

#endif
