/*
** src/vector.c: which of the simulator's vector kernels run (sim_impl.h):
** the AVX2 ones where the CPU has AVX2 (and the system saves its
** registers), else the baseline ones; a test may force either.  Both give
** the same bits, so the choice changes the time a case takes, never its
** numbers.
*/
#include "sim_impl.h"

/* -1: not decided yet; 0 baseline; 1 AVX2 (atomic: cases run on threads) */
static int chosen = -1;

/* The CPU's answer (the compiler's model of the CPU: its instruction set
   and whether the system saves the AVX registers). */
static int cpu_has_avx2(void)
{
#if HD_HAVE_AVX2
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") ? 1 : 0;
#else
  return 0;
#endif
}

/* Whether the AVX2 kernels run: decided at the first call, unless a test
   forced it. */
int sim_vector_avx2(void)
{
  int v = __atomic_load_n(&chosen, __ATOMIC_RELAXED);
  if (v < 0) {
    v = cpu_has_avx2();
    __atomic_store_n(&chosen, v, __ATOMIC_RELAXED);
  }
  return v;
}

/* A test's choice: 1 the AVX2 kernels (where the CPU has AVX2), 0 the
   baseline ones, -1 the CPU's answer again. */
void sim_vector_force(int avx2)
{
  __atomic_store_n(&chosen, avx2 < 0 ? -1 : (avx2 && cpu_has_avx2()), __ATOMIC_RELAXED);
}
