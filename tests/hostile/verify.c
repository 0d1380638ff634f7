/*
 * verify.c -- test helper of tests/hostile/run.sh: "hostile_verify DIR"
 * exits 0 when DIR holds one complete output set (drawbar_outset_verify:
 * the manifest parses, every file it lists has its size and checksum, no
 * commit in progress) and no hidden file other than the lock is left
 * (no staging directory, no ".NAME.XXXXXX" temporary); otherwise it prints
 * the first problem and exits 1.
 */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <stdio.h>
#include <string.h>

#include "drawbar_output.h"

static int leftovers(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d) {
        printf("cannot open '%s'\n", dir);
        return 1;
    }
    int bad = 0;
    struct dirent *e;
    while (!bad && (e = readdir(d)) != NULL) {
        const char *n = e->d_name;
        if (n[0] != '.' || strcmp(n, ".") == 0 || strcmp(n, "..") == 0
            || strcmp(n, DRAWBAR_OUTSET_LOCK) == 0)
            continue;
        printf("'%s/%s' is left behind\n", dir, n);
        bad = 1;
    }
    closedir(d);
    return bad;
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: hostile_verify DIR\n");
        return 2;
    }
    drawbar_error err = DRAWBAR_ERROR_INIT;
    if (drawbar_outset_verify(argv[1], &err) != DRAWBAR_OK) {
        printf("%s\n", err.message);
        return 1;
    }
    return leftovers(argv[1]);
}
