/*
** src/zip.c: ZIP archives of stored entries (include/humpdyn/zip.h).
**
** The layout is PKWARE's APPNOTE: per entry a local header and the data,
** then the central directory and its end record; sizes and offsets are
** 32-bit (no ZIP64: an FMU is far below 4 GiB, and larger archives are
** refused).
*/
#define _XOPEN_SOURCE 700
#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "humpdyn/file.h"
#include "humpdyn/zip.h"
#include "grow.h"

unsigned long hd_crc32(const void *data, size_t len)
{
  /* bit by bit: no table, no shared state (an FMU is some 100 kB) */
  const unsigned char *p = data;
  uint32_t c = 0xFFFFFFFFu;
  for (size_t i = 0; i < len; i++) {
    c ^= p[i];
    for (int k = 0; k < 8; k++)
      c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
  }
  return (unsigned long)(c ^ 0xFFFFFFFFu);
}

/* A growing byte buffer of little-endian records. */
typedef struct buf {
  unsigned char *b;
  size_t n, cap;
  int oom;
} buf;

/* Append len bytes to the archive's buffer; on out of memory it stops
   growing and remembers (oom) for the writer to report. */
static void put(buf *o, const void *p, size_t len)
{
  if (o->oom)
    return;
  unsigned char *nb = hd_grow(o->b, &o->cap, o->n + len, 1);
  if (nb == NULL) {
    o->oom = 1;
    return;
  }
  o->b = nb;
  memcpy(o->b + o->n, p, len);
  o->n += len;
}

static void u16(buf *o, unsigned v)
{
  unsigned char b[2] = { (unsigned char)(v & 0xFF), (unsigned char)((v >> 8) & 0xFF) };
  put(o, b, 2);
}

static void u32(buf *o, unsigned long v)
{
  unsigned char b[4] = { (unsigned char)(v & 0xFF), (unsigned char)((v >> 8) & 0xFF), (unsigned char)((v >> 16) & 0xFF),
                         (unsigned char)((v >> 24) & 0xFF) };
  put(o, b, 4);
}

static void fail(char *err, size_t n, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(err, n, fmt, ap);
  va_end(ap);
}

#define DOS_TIME 0u
#define DOS_DATE ((0u << 9) | (1u << 5) | 1u) /* 1980-01-01 */

/* The archive's bytes in one buffer. */
static hd_status build(buf *o, const hd_zip_entry *e, size_t n)
{
  unsigned long *crc = calloc(n + 1, sizeof *crc), *off = calloc(n + 1, sizeof *off);
  if (crc == NULL || off == NULL) {
    free(crc);
    free(off);
    return HD_ENOMEM;
  }
  for (size_t i = 0; i < n; i++) {
    size_t nl = strlen(e[i].name);
    crc[i] = hd_crc32(e[i].data, e[i].len);
    off[i] = (unsigned long)o->n;
    u32(o, 0x04034b50ul);
    u16(o, 10); /* version needed: 1.0, stored */
    u16(o, 0);  /* flags */
    u16(o, 0);  /* stored */
    u16(o, DOS_TIME);
    u16(o, DOS_DATE);
    u32(o, crc[i]);
    u32(o, (unsigned long)e[i].len);
    u32(o, (unsigned long)e[i].len);
    u16(o, (unsigned)nl);
    u16(o, 0);
    put(o, e[i].name, nl);
    put(o, e[i].data, e[i].len);
  }
  size_t cd = o->n;
  for (size_t i = 0; i < n; i++) {
    size_t nl = strlen(e[i].name);
    u32(o, 0x02014b50ul);
    u16(o, (3u << 8) | 20u); /* made by: Unix, 2.0 */
    u16(o, 10);
    u16(o, 0);
    u16(o, 0);
    u16(o, DOS_TIME);
    u16(o, DOS_DATE);
    u32(o, crc[i]);
    u32(o, (unsigned long)e[i].len);
    u32(o, (unsigned long)e[i].len);
    u16(o, (unsigned)nl);
    u16(o, 0); /* extra */
    u16(o, 0); /* comment */
    u16(o, 0); /* disk */
    u16(o, 0); /* internal attributes */
    u32(o, (unsigned long)(0100000u | (e[i].mode & 0777u)) << 16); /* a regular file and its mode */
    u32(o, off[i]);
    put(o, e[i].name, nl);
  }
  size_t cd_len = o->n - cd;
  u32(o, 0x06054b50ul);
  u16(o, 0);
  u16(o, 0);
  u16(o, (unsigned)n);
  u16(o, (unsigned)n);
  u32(o, (unsigned long)cd_len);
  u32(o, (unsigned long)cd);
  u16(o, 0);
  free(crc);
  free(off);
  return o->oom ? HD_ENOMEM : HD_OK;
}

hd_status hd_zip_write(const char *path, const hd_zip_entry *entries, size_t n, char *err, size_t errlen)
{
  buf o = { NULL, 0, 0, 0 };
  size_t total = 0;
  for (size_t i = 0; i < n; i++) {
    size_t nl = strlen(entries[i].name);
    if (nl == 0 || nl > 0xFFFF || entries[i].name[0] == '/' || strstr(entries[i].name, "..") != NULL) {
      fail(err, errlen, "cannot write %s: bad entry name '%s'", path, entries[i].name);
      return HD_EINPUT;
    }
    total += entries[i].len + 2 * nl + 128;
  }
  if (n > 0xFFFF || total > 0xFFFFFFF0ul) {
    fail(err, errlen, "cannot write %s: too large for a ZIP archive without ZIP64", path);
    return HD_EINPUT;
  }
  if (build(&o, entries, n) != HD_OK) {
    free(o.b);
    fail(err, errlen, "cannot write %s: out of memory", path);
    return HD_ENOMEM;
  }
  /* replaced by rename, never in place (the safe file layer) */
  int rc = hd_file_replace(path, o.b, o.n);
  free(o.b);
  if (rc != 0) {
    fail(err, errlen, "cannot write %s: %s", path, hd_file_strerror(rc));
    return HD_EINPUT;
  }
  return HD_OK;
}
