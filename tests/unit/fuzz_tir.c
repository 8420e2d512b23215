/*
** tests/unit/fuzz_tir.c: the tyre property file fuzz target's regression
** inputs (tests/fuzz/tir/) and seeds (tools/fuzz/seeds/tir/),
** replayed through the target itself (tools/fuzz/fuzz_tir.c), which
** aborts when the parser breaks a promise of tir.h (an unterminated
** message, a line outside the text, an accepted value out of range).
** The name of each input is printed before it runs, so a crash names it.
*/
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../tools/fuzz/fuzz_tir.c"

/* Replay every file of dir; returns the number replayed, -1 if dir is missing. */
static int replay(const char *dir, int *n)
{
  DIR *d = opendir(dir);
  if (d == NULL)
    return -1;
  int count = 0;
  struct dirent *e;
  while ((e = readdir(d)) != NULL) {
    if (e->d_name[0] == '.')
      continue;
    char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
    FILE *f = fopen(path, "rb");
    if (f == NULL) {
      printf("not ok %d - %s cannot be read\n", ++*n, path);
      continue;
    }
    unsigned char buf[8192];
    size_t len = fread(buf, 1, sizeof buf, f);
    fclose(f);
    printf("# replaying %s\n", path);
    fflush(stdout);
    LLVMFuzzerTestOneInput(buf, len);
    printf("ok %d - %s replays cleanly\n", ++*n, path);
    count++;
  }
  closedir(d);
  return count;
}

int main(void)
{
  int n = 0;
  const char *dirs[] = {"tests/fuzz/tir", "tools/fuzz/seeds/tir"};
  for (int i = 0; i < 2; i++)
    if (replay(dirs[i], &n) <= 0)
      printf("not ok %d - no inputs in %s\n", ++n, dirs[i]);
  return 0;
}
