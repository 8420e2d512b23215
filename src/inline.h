/*
** src/inline.h: HD_ALWAYS_INLINE (internal), for the small functions the
** hot loops must inline: a road piece's formula (src/piece.h) and the
** simulator's vector kernels (src/sim_impl.h, HD_KERNEL).
*/
#ifndef HD_INLINE_H
#define HD_INLINE_H

#if defined(__GNUC__)
#define HD_ALWAYS_INLINE __attribute__((always_inline)) inline
#else
#define HD_ALWAYS_INLINE inline
#endif

#endif
