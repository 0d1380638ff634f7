/*
 * test_outset.c -- include/drawbar_output.h: the atomic single-file writer
 * (modes kept, read-only files refused for an unprivileged user, symlinks
 * followed, /dev/full reported) and the output set (commit replaces the
 * set and removes the previous run's files, abort and SIGINT leave the
 * folder byte-identical, the lock refuses a second run naming the folder
 * and the pid, killed runs are cleaned up or rolled forward).  Every test
 * works in its own mkdtemp folder.
 */
#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE
#include <dirent.h>
#include <grp.h>
#include <errno.h>
#include <fcntl.h>
#include <setjmp.h>
#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cmocka.h>

#include "drawbar_output.h"

#define NOBODY 65534

/* ---- helpers --------------------------------------------------------- */

static char *make_tmpdir(char *buf, size_t n)
{
    snprintf(buf, n, "/tmp/drawbar_test_outset_XXXXXX");
    assert_non_null(mkdtemp(buf));
    return buf;
}

static void put(const char *dir, const char *name, const char *text)
{
    char p[1024];
    snprintf(p, sizeof p, "%s/%s", dir, name);
    FILE *f = fopen(p, "w");
    assert_non_null(f);
    fputs(text, f);
    assert_int_equal(fclose(f), 0);
}

/* The content of dir/name into a static buffer ("" when missing). */
static const char *slurp(const char *dir, const char *name)
{
    static char buf[8192];
    char p[1024];
    snprintf(p, sizeof p, "%s/%s", dir, name);
    FILE *f = fopen(p, "r");
    buf[0] = '\0';
    if (f) {
        size_t k = fread(buf, 1, sizeof buf - 1, f);
        buf[k] = '\0';
        fclose(f);
    }
    return buf;
}

static int exists(const char *dir, const char *name)
{
    char p[1024];
    struct stat st;
    snprintf(p, sizeof p, "%s/%s", dir, name);
    return lstat(p, &st) == 0;
}

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Everything in dir (one level, sorted): "name mode size content\n" into
 * out; directories as "name/ mode".  Returns out. */
static char *snapshot(const char *dir, char *out, size_t n)
{
    DIR *d = opendir(dir);
    assert_non_null(d);
    char *names[256];
    int k = 0;
    struct dirent *e;
    while ((e = readdir(d)) != NULL)
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..") && k < 256)
            names[k++] = strdup(e->d_name);
    closedir(d);
    qsort(names, (size_t)k, sizeof names[0], cmp_str);
    size_t used = 0;
    out[0] = '\0';
    for (int i = 0; i < k; i++) {
        char p[1024];
        struct stat st;
        snprintf(p, sizeof p, "%s/%s", dir, names[i]);
        assert_int_equal(lstat(p, &st), 0);
        int w = S_ISDIR(st.st_mode)
                    ? snprintf(out + used, n - used, "%s/ %o\n", names[i],
                               (unsigned)st.st_mode)
                    : snprintf(out + used, n - used, "%s %o %lld %s\n",
                               names[i], (unsigned)st.st_mode,
                               (long long)st.st_size, slurp(dir, names[i]));
        assert_true(w > 0 && (size_t)w < n - used);
        used += (size_t)w;
        free(names[i]);
    }
    return out;
}

/* Names in dir that start with '.' other than the lock file: temporary
 * files and staging directories. */
static int hidden_leftovers(const char *dir)
{
    DIR *d = opendir(dir);
    assert_non_null(d);
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d)) != NULL)
        if (e->d_name[0] == '.' && strcmp(e->d_name, ".")
            && strcmp(e->d_name, "..")
            && strcmp(e->d_name, DRAWBAR_OUTSET_LOCK))
            n++;
    closedir(d);
    return n;
}

static void rm_rf(const char *dir)
{
    char cmd[1200];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    assert_int_equal(system(cmd), 0);
}

/* Write one whole set: names[i] gets "tag:name\n". */
static void write_set(const char *dir, const char *tag,
                      const char *const *names, int n)
{
    drawbar_error err = DRAWBAR_ERROR_INIT;
    drawbar_outset *s;
    assert_int_equal(drawbar_outset_begin(&s, dir, 0, &err), DRAWBAR_OK);
    assert_int_equal(drawbar_outset_note(s, "command", tag, &err), DRAWBAR_OK);
    for (int i = 0; i < n; i++) {
        FILE *f;
        assert_int_equal(drawbar_outset_fopen(s, names[i], &f, &err),
                         DRAWBAR_OK);
        fprintf(f, "%s:%s\n", tag, names[i]);
    }
    if (drawbar_outset_commit(s, &err) != DRAWBAR_OK)
        fail_msg("%s", err.message);
}

/* Run fn(arg) in a child as the user nobody; returns its exit status. */
static int as_nobody(int (*fn)(const char *), const char *arg)
{
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        if (geteuid() == 0 && (setgroups(0, NULL) != 0 || setgid(NOBODY) != 0
                               || setuid(NOBODY) != 0))
            _exit(99);
        _exit(fn(arg));
    }
    int st;
    assert_int_equal(waitpid(pid, &st, 0), pid);
    assert_true(WIFEXITED(st));
    return WEXITSTATUS(st);
}

/* ---- one file -------------------------------------------------------- */

static void test_outfile_new_and_replace(void **state)
{
    (void)state;
    char dir[64], path[128];
    drawbar_error err = DRAWBAR_ERROR_INIT;
    drawbar_outfile o;
    make_tmpdir(dir, sizeof dir);
    snprintf(path, sizeof path, "%s/out.csv", dir);
    mode_t mask = umask(022);
    assert_int_equal(drawbar_outfile_open(&o, path, DRAWBAR_OUTFILE_STREAM, &err),
                     DRAWBAR_OK);
    fputs("one\n", o.f);
    /* the data is not visible under the target before the commit */
    assert_false(exists(dir, "out.csv"));
    assert_int_equal(drawbar_outfile_commit(&o, &err), DRAWBAR_OK);
    assert_string_equal(slurp(dir, "out.csv"), "one\n");
    struct stat st;
    assert_int_equal(stat(path, &st), 0);
    assert_int_equal(st.st_mode & 07777, 0644); /* 0666 & ~022 */
    /* a 0600 file keeps 0600 */
    assert_int_equal(chmod(path, 0600), 0);
    assert_int_equal(drawbar_outfile_open(&o, path, DRAWBAR_OUTFILE_STREAM, &err),
                     DRAWBAR_OK);
    fputs("two\n", o.f);
    assert_int_equal(drawbar_outfile_commit(&o, &err), DRAWBAR_OK);
    assert_int_equal(stat(path, &st), 0);
    assert_int_equal(st.st_mode & 07777, 0600);
    assert_string_equal(slurp(dir, "out.csv"), "two\n");
    /* abort: the old file stays, no temporary file */
    assert_int_equal(drawbar_outfile_open(&o, path, DRAWBAR_OUTFILE_STREAM, &err),
                     DRAWBAR_OK);
    fputs("three\n", o.f);
    drawbar_outfile_abort(&o);
    assert_string_equal(slurp(dir, "out.csv"), "two\n");
    /* NAME mode: a writer that wrote nothing is an error */
    assert_int_equal(drawbar_outfile_open(&o, path, DRAWBAR_OUTFILE_NAME, &err),
                     DRAWBAR_OK);
    assert_int_equal(drawbar_outfile_commit(&o, &err), DRAWBAR_EIO);
    assert_non_null(strstr(err.message, "nothing was written"));
    assert_string_equal(slurp(dir, "out.csv"), "two\n");
    assert_int_equal(hidden_leftovers(dir), 0);
    /* a missing directory */
    snprintf(path, sizeof path, "%s/no/such.csv", dir);
    assert_int_equal(drawbar_outfile_open(&o, path, DRAWBAR_OUTFILE_STREAM, &err),
                     DRAWBAR_EIO);
    assert_non_null(strstr(err.message, "No such file or directory"));
    assert_string_equal(err.file, path);
    umask(mask);
    rm_rf(dir);
}

static void test_outfile_symlink_followed(void **state)
{
    (void)state;
    char dir[64], link[128], sub[128];
    drawbar_error err = DRAWBAR_ERROR_INIT;
    drawbar_outfile o;
    make_tmpdir(dir, sizeof dir);
    snprintf(sub, sizeof sub, "%s/real", dir);
    assert_int_equal(mkdir(sub, 0755), 0);
    put(sub, "data.csv", "old\n");
    snprintf(link, sizeof link, "%s/link.csv", dir);
    assert_int_equal(symlink("real/data.csv", link), 0); /* relative */
    assert_int_equal(drawbar_outfile_open(&o, link, DRAWBAR_OUTFILE_STREAM, &err),
                     DRAWBAR_OK);
    fputs("new\n", o.f);
    assert_int_equal(drawbar_outfile_commit(&o, &err), DRAWBAR_OK);
    struct stat st;
    assert_int_equal(lstat(link, &st), 0);
    assert_true(S_ISLNK(st.st_mode)); /* the link stays a link */
    assert_string_equal(slurp(sub, "data.csv"), "new\n");
    assert_int_equal(hidden_leftovers(dir), 0);
    assert_int_equal(hidden_leftovers(sub), 0);
    /* a dangling link creates its target, as fopen would */
    char dangling[128];
    snprintf(dangling, sizeof dangling, "%s/dangling.csv", dir);
    assert_int_equal(symlink("real/made.csv", dangling), 0);
    assert_int_equal(drawbar_outfile_open(&o, dangling, DRAWBAR_OUTFILE_STREAM,
                                          &err), DRAWBAR_OK);
    fputs("made\n", o.f);
    assert_int_equal(drawbar_outfile_commit(&o, &err), DRAWBAR_OK);
    assert_string_equal(slurp(sub, "made.csv"), "made\n");
    assert_int_equal(lstat(dangling, &st), 0);
    assert_true(S_ISLNK(st.st_mode));
    /* a loop of links is refused */
    char a[128], b[128];
    snprintf(a, sizeof a, "%s/loop_a", dir);
    snprintf(b, sizeof b, "%s/loop_b", dir);
    assert_int_equal(symlink("loop_b", a), 0);
    assert_int_equal(symlink("loop_a", b), 0);
    assert_int_equal(drawbar_outfile_open(&o, a, DRAWBAR_OUTFILE_STREAM, &err),
                     DRAWBAR_EINVAL);
    assert_non_null(strstr(err.message, "symbolic links"));
    rm_rf(dir);
}

static void test_outfile_dev_full(void **state)
{
    (void)state;
    drawbar_error err = DRAWBAR_ERROR_INIT;
    drawbar_outfile o;
    if (access("/dev/full", W_OK) != 0)
        skip();
    assert_int_equal(drawbar_outfile_open(&o, "/dev/full",
                                          DRAWBAR_OUTFILE_STREAM, &err),
                     DRAWBAR_OK);
    assert_true(o.direct);
    for (int i = 0; i < 10000; i++)
        fputs("a line of output that does not fit\n", o.f);
    assert_int_equal(drawbar_outfile_commit(&o, &err), DRAWBAR_EIO);
    assert_non_null(strstr(err.message, "/dev/full"));
    assert_non_null(strstr(err.message, strerror(ENOSPC)));
    assert_false(o.active);
    /* no temporary file beside it */
    DIR *d = opendir("/dev");
    assert_non_null(d);
    struct dirent *e;
    while ((e = readdir(d)) != NULL)
        assert_true(strncmp(e->d_name, ".full.", 6) != 0);
    closedir(d);
}

/* A FIFO is written directly (a rename would replace it), "-" is stdout. */
static void test_outfile_fifo_and_stdout(void **state)
{
    (void)state;
    char dir[64], fifo[128], out[128];
    make_tmpdir(dir, sizeof dir);
    snprintf(fifo, sizeof fifo, "%s/pipe", dir);
    snprintf(out, sizeof out, "%s/stdout.txt", dir);
    assert_int_equal(mkfifo(fifo, 0600), 0);
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) { /* the reader */
        char buf[64] = "";
        FILE *f = fopen(fifo, "r");
        size_t k = f ? fread(buf, 1, sizeof buf - 1, f) : 0;
        buf[k] = '\0';
        _exit(strcmp(buf, "through the pipe\n") == 0 ? 0 : 1);
    }
    drawbar_error err = DRAWBAR_ERROR_INIT;
    drawbar_outfile o;
    assert_int_equal(drawbar_outfile_open(&o, fifo, DRAWBAR_OUTFILE_STREAM, &err),
                     DRAWBAR_OK);
    assert_true(o.direct);
    fputs("through the pipe\n", o.f);
    assert_int_equal(drawbar_outfile_commit(&o, &err), DRAWBAR_OK);
    int st;
    assert_int_equal(waitpid(pid, &st, 0), pid);
    assert_true(WIFEXITED(st) && WEXITSTATUS(st) == 0);
    struct stat sb;
    assert_int_equal(lstat(fifo, &sb), 0);
    assert_true(S_ISFIFO(sb.st_mode));
    pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) { /* stdout redirected to a file */
        int fd = open(out, O_WRONLY | O_CREAT | O_TRUNC, 0600);
        if (fd < 0 || dup2(fd, 1) < 0)
            _exit(2);
        if (drawbar_outfile_open(&o, "-", DRAWBAR_OUTFILE_STREAM, NULL)
            || o.f != stdout)
            _exit(3);
        fputs("to stdout\n", o.f);
        _exit(drawbar_outfile_commit(&o, NULL) == DRAWBAR_OK ? 0 : 4);
    }
    assert_int_equal(waitpid(pid, &st, 0), pid);
    assert_true(WIFEXITED(st) && WEXITSTATUS(st) == 0);
    assert_string_equal(slurp(dir, "stdout.txt"), "to stdout\n");
    assert_int_equal(hidden_leftovers(dir), 0);
    rm_rf(dir);
}

/* As nobody: replacing the 0444 file owned by root in a world-writable
 * folder must be refused, the file unchanged, nothing left behind. */
static int try_replace_readonly(const char *dir)
{
    char path[128];
    drawbar_error err = DRAWBAR_ERROR_INIT;
    drawbar_outfile o;
    snprintf(path, sizeof path, "%s/ro.csv", dir);
    int rc = drawbar_outfile_open(&o, path, DRAWBAR_OUTFILE_STREAM, &err);
    if (rc == DRAWBAR_OK) {
        fputs("replaced\n", o.f);
        drawbar_outfile_commit(&o, &err);
        return 1;
    }
    if (rc != DRAWBAR_EIO || !strstr(err.message, "cannot replace")
        || !strstr(err.message, "ro.csv")
        || !strstr(err.message, strerror(EACCES)))
        return 2;
    /* the same file in an output set */
    drawbar_outset *s;
    if (drawbar_outset_begin(&s, dir, 0, &err) != DRAWBAR_OK)
        return 3;
    char p[512];
    rc = drawbar_outset_path(s, "ro.csv", p, sizeof p, &err);
    drawbar_outset_abort(s);
    if (rc != DRAWBAR_EIO || !strstr(err.message, "ro.csv"))
        return 4;
    return 0;
}

static void test_readonly_refused(void **state)
{
    (void)state;
    char dir[64];
    make_tmpdir(dir, sizeof dir);
    put(dir, "ro.csv", "precious\n");
    char path[128];
    snprintf(path, sizeof path, "%s/ro.csv", dir);
    assert_int_equal(chmod(path, 0444), 0);
    if (geteuid() == 0)
        assert_int_equal(chmod(dir, 0777), 0); /* nobody may create files */
    int rc = as_nobody(try_replace_readonly, dir);
    if (rc == 99)
        skip();
    assert_int_equal(rc, 0);
    assert_string_equal(slurp(dir, "ro.csv"), "precious\n");
    assert_int_equal(hidden_leftovers(dir), 0);
    rm_rf(dir);
}

/* A write error on a regular file (the file-size limit stands in for a
 * full disk: the same failed write): error, old file kept, no temporary
 * file; the same inside an output set, whose folder stays as it was. */
static int write_too_much(const char *dir)
{
    struct rlimit rl = {4096, 4096};
    signal(SIGXFSZ, SIG_IGN);
    if (setrlimit(RLIMIT_FSIZE, &rl) != 0)
        return 10;
    char path[128];
    drawbar_error err = DRAWBAR_ERROR_INIT;
    drawbar_outfile o;
    snprintf(path, sizeof path, "%s/big.csv", dir);
    if (drawbar_outfile_open(&o, path, DRAWBAR_OUTFILE_STREAM, &err))
        return 11;
    for (int i = 0; i < 5000; i++)
        fputs("0123456789012345678901234567890123456789\n", o.f);
    if (drawbar_outfile_commit(&o, &err) != DRAWBAR_EIO
        || !strstr(err.message, "big.csv")
        || !strstr(err.message, strerror(EFBIG)))
        return 12;
    drawbar_outset *s;
    FILE *f;
    if (drawbar_outset_begin(&s, dir, 0, &err)
        || drawbar_outset_fopen(s, "big.csv", &f, &err))
        return 13;
    for (int i = 0; i < 5000; i++)
        fputs("0123456789012345678901234567890123456789\n", f);
    if (drawbar_outset_commit(s, &err) != DRAWBAR_EIO
        || !strstr(err.message, "big.csv"))
        return 14;
    return 0;
}

static void test_write_error_leaves_nothing(void **state)
{
    (void)state;
    char dir[64];
    static char before[65536], after[65536];
    make_tmpdir(dir, sizeof dir);
    static const char *const run[] = {"big.csv"};
    write_set(dir, "old", run, 1);
    snapshot(dir, before, sizeof before);
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0)
        _exit(write_too_much(dir));
    int st;
    assert_int_equal(waitpid(pid, &st, 0), pid);
    assert_true(WIFEXITED(st));
    assert_int_equal(WEXITSTATUS(st), 0);
    snapshot(dir, after, sizeof after);
    assert_string_equal(before, after);
    assert_int_equal(hidden_leftovers(dir), 0);
    rm_rf(dir);
}

/* As root, a replaced file keeps its owner and group. */
static void test_owner_kept(void **state)
{
    (void)state;
    if (geteuid() != 0)
        skip();
    char dir[64], path[128];
    make_tmpdir(dir, sizeof dir);
    put(dir, "theirs.csv", "old\n");
    snprintf(path, sizeof path, "%s/theirs.csv", dir);
    assert_int_equal(chown(path, NOBODY, NOBODY), 0);
    assert_int_equal(chmod(path, 0640), 0);
    drawbar_error err = DRAWBAR_ERROR_INIT;
    drawbar_outfile o;
    assert_int_equal(drawbar_outfile_open(&o, path, DRAWBAR_OUTFILE_STREAM, &err),
                     DRAWBAR_OK);
    fputs("new\n", o.f);
    assert_int_equal(drawbar_outfile_commit(&o, &err), DRAWBAR_OK);
    struct stat st;
    assert_int_equal(stat(path, &st), 0);
    assert_int_equal(st.st_uid, NOBODY);
    assert_int_equal(st.st_gid, NOBODY);
    assert_int_equal(st.st_mode & 07777, 0640);
    /* and through an output set */
    drawbar_outset *s;
    FILE *f;
    assert_int_equal(drawbar_outset_begin(&s, dir, 0, &err), DRAWBAR_OK);
    assert_int_equal(drawbar_outset_fopen(s, "theirs.csv", &f, &err),
                     DRAWBAR_OK);
    fputs("newer\n", f);
    assert_int_equal(drawbar_outset_commit(s, &err), DRAWBAR_OK);
    assert_int_equal(stat(path, &st), 0);
    assert_int_equal(st.st_uid, NOBODY);
    assert_int_equal(st.st_gid, NOBODY);
    assert_int_equal(st.st_mode & 07777, 0640);
    assert_string_equal(slurp(dir, "theirs.csv"), "newer\n");
    rm_rf(dir);
}

/* ---- output sets ----------------------------------------------------- */

static void test_set_commit_replaces(void **state)
{
    (void)state;
    char dir[64], sub[128];
    make_tmpdir(dir, sizeof dir);
    snprintf(sub, sizeof sub, "%s/study", dir); /* begin creates it */
    put(dir, "unrelated.txt", "mine\n");
    static const char *const run1[] = {"sweep.csv", "sens.csv", "kmopt.csv"};
    static const char *const run2[] = {"sweep.csv", "sens.csv"};
    write_set(sub, "first", run1, 3);
    put(sub, "notes.txt", "the user's own file\n");
    assert_string_equal(slurp(sub, "kmopt.csv"), "first:kmopt.csv\n");
    drawbar_error err = DRAWBAR_ERROR_INIT;
    assert_int_equal(drawbar_outset_verify(sub, &err), DRAWBAR_OK);
    write_set(sub, "second", run2, 2);
    assert_string_equal(slurp(sub, "sweep.csv"), "second:sweep.csv\n");
    assert_string_equal(slurp(sub, "sens.csv"), "second:sens.csv\n");
    assert_false(exists(sub, "kmopt.csv")); /* stale file of run 1 removed */
    assert_string_equal(slurp(sub, "notes.txt"), "the user's own file\n");
    assert_string_equal(slurp(dir, "unrelated.txt"), "mine\n");
    assert_int_equal(hidden_leftovers(sub), 0);
    assert_int_equal(drawbar_outset_verify(sub, &err), DRAWBAR_OK);
    /* the manifest: version, the caller's note, this run's files only */
    const char *m = slurp(sub, DRAWBAR_OUTSET_MANIFEST);
    assert_non_null(strstr(m, "format = 1\n"));
    char v[64];
    snprintf(v, sizeof v, "drawbar_version = %s\n", drawbar_version());
    assert_non_null(strstr(m, v));
    assert_non_null(strstr(m, "command = second\n"));
    assert_non_null(strstr(m, " sweep.csv\n"));
    assert_non_null(strstr(m, "file = 16 ")); /* "second:sens.csv\n" */
    assert_null(strstr(m, "kmopt.csv"));
    /* verify notices a changed file */
    put(sub, "sens.csv", "edited\n");
    assert_int_equal(drawbar_outset_verify(sub, &err), DRAWBAR_EIO);
    assert_non_null(strstr(err.message, "sens.csv"));
    assert_non_null(strstr(err.message, "does not match"));
    rm_rf(dir);
}

static void test_set_notes_and_names(void **state)
{
    (void)state;
    char dir[64], p[512];
    drawbar_error err = DRAWBAR_ERROR_INIT;
    drawbar_outset *s;
    make_tmpdir(dir, sizeof dir);
    assert_int_equal(drawbar_outset_begin(&s, dir, 0, &err), DRAWBAR_OK);
    assert_string_equal(drawbar_outset_dir(s), dir);
    static const char *const bad[] = {"", ".hidden", "a/b", "manifest.txt",
                                      "tab\there", ".."};
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
        assert_int_equal(drawbar_outset_path(s, bad[i], p, sizeof p, &err),
                         DRAWBAR_EINVAL);
    assert_int_equal(drawbar_outset_path(s, "fig.png", p, sizeof p, &err),
                     DRAWBAR_OK);
    assert_non_null(strstr(p, DRAWBAR_OUTSET_STAGING_PREFIX));
    assert_int_equal(drawbar_outset_path(s, "fig.png", p, sizeof p, &err),
                     DRAWBAR_EINVAL); /* twice */
    assert_non_null(strstr(err.message, "twice"));
    assert_int_equal(drawbar_outset_note(s, "file", "x", &err), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_outset_note(s, "bad key", "x", &err),
                     DRAWBAR_EINVAL);
    assert_int_equal(drawbar_outset_note(s, "input", "a\nb\\c", &err),
                     DRAWBAR_OK);
    /* a drawbar_outset_path file that was never written fails the commit
     * and the folder is unchanged */
    assert_int_equal(drawbar_outset_commit(s, &err), DRAWBAR_EIO);
    assert_non_null(strstr(err.message, "fig.png"));
    assert_false(exists(dir, DRAWBAR_OUTSET_MANIFEST));
    assert_int_equal(hidden_leftovers(dir), 0);
    /* written by another writer through the path: committed */
    assert_int_equal(drawbar_outset_begin(&s, dir, 0, &err), DRAWBAR_OK);
    assert_int_equal(drawbar_outset_note(s, "input", "a\nb\\c", &err),
                     DRAWBAR_OK);
    assert_int_equal(drawbar_outset_path(s, "fig.png", p, sizeof p, &err),
                     DRAWBAR_OK);
    FILE *f = fopen(p, "w");
    assert_non_null(f);
    fputs("PNG", f);
    fclose(f);
    FILE *g;
    assert_int_equal(drawbar_outset_fopen(s, "empty.csv", &g, &err), DRAWBAR_OK);
    assert_int_equal(drawbar_outset_fclose(s, g, &err), DRAWBAR_OK);
    assert_int_equal(drawbar_outset_commit(s, &err), DRAWBAR_OK);
    assert_string_equal(slurp(dir, "fig.png"), "PNG");
    assert_true(exists(dir, "empty.csv"));
    assert_non_null(strstr(slurp(dir, DRAWBAR_OUTSET_MANIFEST),
                           "input = a\\nb\\\\c\n"));
    assert_int_equal(drawbar_outset_verify(dir, &err), DRAWBAR_OK);
    rm_rf(dir);
}

static void test_set_abort_leaves_old(void **state)
{
    (void)state;
    char dir[64];
    static char before[65536], after[65536];
    make_tmpdir(dir, sizeof dir);
    static const char *const run[] = {"a.csv", "b.csv"};
    write_set(dir, "old", run, 2);
    snapshot(dir, before, sizeof before);
    drawbar_error err = DRAWBAR_ERROR_INIT;
    drawbar_outset *s;
    assert_int_equal(drawbar_outset_begin(&s, dir, 0, &err), DRAWBAR_OK);
    FILE *f;
    assert_int_equal(drawbar_outset_fopen(s, "a.csv", &f, &err), DRAWBAR_OK);
    fputs("new a\n", f);
    assert_int_equal(drawbar_outset_fopen(s, "c.csv", &f, &err), DRAWBAR_OK);
    fputs("new c\n", f);
    assert_int_equal(hidden_leftovers(dir), 1); /* the staging directory */
    drawbar_outset_abort(s);
    snapshot(dir, after, sizeof after);
    assert_string_equal(before, after);
    assert_int_equal(hidden_leftovers(dir), 0);
    assert_int_equal(drawbar_outset_verify(dir, &err), DRAWBAR_OK);
    drawbar_outset_abort(NULL);
    rm_rf(dir);
}

static void test_set_keeps_mode_refuses_symlink(void **state)
{
    (void)state;
    char dir[64], p[512];
    make_tmpdir(dir, sizeof dir);
    static const char *const run[] = {"secret.csv"};
    write_set(dir, "old", run, 1);
    snprintf(p, sizeof p, "%s/secret.csv", dir);
    assert_int_equal(chmod(p, 0600), 0);
    write_set(dir, "new", run, 1);
    struct stat st;
    assert_int_equal(stat(p, &st), 0);
    assert_int_equal(st.st_mode & 07777, 0600);
    assert_string_equal(slurp(dir, "secret.csv"), "new:secret.csv\n");
    /* a symlink in the folder is refused, not followed or replaced */
    char link[128];
    snprintf(link, sizeof link, "%s/linked.csv", dir);
    assert_int_equal(symlink("secret.csv", link), 0);
    drawbar_error err = DRAWBAR_ERROR_INIT;
    drawbar_outset *s;
    assert_int_equal(drawbar_outset_begin(&s, dir, 0, &err), DRAWBAR_OK);
    assert_int_equal(drawbar_outset_path(s, "linked.csv", p, sizeof p, &err),
                     DRAWBAR_EIO);
    assert_non_null(strstr(err.message, "symbolic link"));
    assert_non_null(strstr(err.message, "linked.csv"));
    drawbar_outset_abort(s);
    assert_int_equal(lstat(link, &st), 0);
    assert_true(S_ISLNK(st.st_mode));
    /* the folder itself may not be a file */
    char file[128];
    snprintf(file, sizeof file, "%s/secret.csv", dir);
    assert_int_equal(drawbar_outset_begin(&s, file, 0, &err), DRAWBAR_EIO);
    assert_null(s);
    assert_non_null(strstr(err.message, "not a directory"));
    rm_rf(dir);
}

/* ---- the lock -------------------------------------------------------- */

static void test_set_lock(void **state)
{
    (void)state;
    char dir[64];
    make_tmpdir(dir, sizeof dir);
    int ready[2], go[2];
    assert_int_equal(pipe(ready), 0);
    assert_int_equal(pipe(go), 0);
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        drawbar_outset *s;
        char c;
        if (drawbar_outset_begin(&s, dir, 0, NULL) != DRAWBAR_OK)
            _exit(1);
        FILE *f;
        if (drawbar_outset_fopen(s, "child.csv", &f, NULL) != DRAWBAR_OK)
            _exit(2);
        fputs("child\n", f);
        (void)!write(ready[1], "r", 1);
        (void)!read(go[0], &c, 1);
        usleep(200000); /* the parent is waiting for the lock by now */
        _exit(drawbar_outset_commit(s, NULL) == DRAWBAR_OK ? 0 : 3);
    }
    char c;
    assert_int_equal(read(ready[0], &c, 1), 1);
    drawbar_error err = DRAWBAR_ERROR_INIT;
    drawbar_outset *s;
    assert_int_equal(drawbar_outset_begin(&s, dir, 0, &err), DRAWBAR_EBUSY);
    assert_null(s);
    char want[64];
    snprintf(want, sizeof want, "(pid %ld)", (long)pid);
    assert_non_null(strstr(err.message, dir));
    assert_non_null(strstr(err.message, want));
    assert_string_equal(err.file, dir);
    /* waiting: begins once the other run has committed */
    assert_int_equal(write(go[1], "g", 1), 1);
    assert_int_equal(drawbar_outset_begin(&s, dir, DRAWBAR_OUTSET_WAIT, &err),
                     DRAWBAR_OK);
    assert_string_equal(slurp(dir, "child.csv"), "child\n");
    drawbar_outset_abort(s);
    int st;
    assert_int_equal(waitpid(pid, &st, 0), pid);
    assert_true(WIFEXITED(st) && WEXITSTATUS(st) == 0);
    assert_int_equal(drawbar_outset_verify(dir, &err), DRAWBAR_OK);
    close(ready[0]);
    close(ready[1]);
    close(go[0]);
    close(go[1]);
    rm_rf(dir);
}

/* ---- signals and killed runs ----------------------------------------- */

static drawbar_outset *volatile child_set;
static volatile sig_atomic_t child_pending;

static void on_signal(int sig)
{
    if (drawbar_outset_abort_signal_safe(child_set)
        == DRAWBAR_OUTSET_COMMITTING) {
        child_pending = sig;
        return;
    }
    signal(sig, SIG_DFL);
    raise(sig);
}

static void install_handler(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
}

/* The child of the signal tests: runs into dir, forever when loop (each
 * run writes a.csv, b.csv, c.csv with the run's number), else once up to
 * the middle of the run, where it reports on ready and waits. */
static void child_runs(const char *dir, int loop, int ready)
{
    install_handler();
    for (long run = 1;; run++) {
        drawbar_outset *s;
        if (drawbar_outset_begin(&s, dir, DRAWBAR_OUTSET_WAIT, NULL))
            _exit(1);
        child_set = s;
        static const char *const names[] = {"a.csv", "b.csv", "c.csv"};
        for (int i = 0; i < 3; i++) {
            FILE *f;
            if (drawbar_outset_fopen(s, names[i], &f, NULL))
                _exit(2);
            for (int k = 0; k < 200; k++)
                fprintf(f, "run %ld line %d\n", run, k);
        }
        if (!loop) {
            (void)!write(ready, "r", 1);
            for (;;)
                pause();
        }
        int rc = drawbar_outset_commit(s, NULL);
        child_set = NULL;
        if (child_pending) {
            signal(child_pending, SIG_DFL);
            raise(child_pending);
        }
        if (rc)
            _exit(3);
    }
}

static void test_sigint_mid_run(void **state)
{
    (void)state;
    char dir[64];
    static char before[65536], after[65536];
    make_tmpdir(dir, sizeof dir);
    static const char *const run[] = {"a.csv", "b.csv", "kmopt.csv"};
    write_set(dir, "old", run, 3);
    snapshot(dir, before, sizeof before);
    int ready[2];
    assert_int_equal(pipe(ready), 0);
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0)
        child_runs(dir, 0, ready[1]);
    char c;
    assert_int_equal(read(ready[0], &c, 1), 1);
    assert_int_equal(kill(pid, SIGINT), 0);
    int st;
    assert_int_equal(waitpid(pid, &st, 0), pid);
    assert_true(WIFSIGNALED(st) && WTERMSIG(st) == SIGINT);
    snapshot(dir, after, sizeof after);
    /* the lock file may keep the child's pid: compare the rest */
    assert_string_equal(before, after);
    assert_int_equal(hidden_leftovers(dir), 0);
    close(ready[0]);
    close(ready[1]);
    rm_rf(dir);
}

/* a.csv, b.csv, c.csv are one run's files (same run number). */
static void assert_one_run(const char *dir)
{
    char first[64], line[64];
    static const char *const names[] = {"a.csv", "b.csv", "c.csv"};
    for (int i = 0; i < 3; i++) {
        const char *t = slurp(dir, names[i]);
        const char *nl = strchr(t, '\n');
        assert_non_null(nl);
        snprintf(line, sizeof line, "%.*s", (int)(nl - t), t);
        if (i == 0)
            strcpy(first, line);
        assert_string_equal(first, line);
    }
}

static void test_sigint_at_many_points(void **state)
{
    (void)state;
    char dir[64];
    make_tmpdir(dir, sizeof dir);
    static const char *const run[] = {"a.csv", "b.csv", "c.csv"};
    write_set(dir, "run 0 line 0\nold", run, 3);
    for (int k = 0; k < 24; k++) {
        pid_t pid = fork();
        assert_true(pid >= 0);
        if (pid == 0)
            child_runs(dir, 1, -1);
        struct timespec ts = {0, (long)k * 9000000L + (k % 3) * 777000L};
        nanosleep(&ts, NULL);
        assert_int_equal(kill(pid, k % 2 ? SIGTERM : SIGINT), 0);
        int st;
        assert_int_equal(waitpid(pid, &st, 0), pid);
        assert_true(WIFSIGNALED(st));
        drawbar_error err = DRAWBAR_ERROR_INIT;
        if (drawbar_outset_verify(dir, &err) != DRAWBAR_OK)
            fail_msg("after a signal at %d: %s", k, err.message);
        assert_one_run(dir);
    }
    /* whatever a signal during begin left is cleaned by the next begin */
    drawbar_error err = DRAWBAR_ERROR_INIT;
    drawbar_outset *s;
    assert_int_equal(drawbar_outset_begin(&s, dir, 0, &err), DRAWBAR_OK);
    drawbar_outset_abort(s);
    assert_int_equal(hidden_leftovers(dir), 0);
    rm_rf(dir);
}

static void test_killed_run_cleaned(void **state)
{
    (void)state;
    char dir[64];
    static char before[65536], after[65536];
    make_tmpdir(dir, sizeof dir);
    static const char *const run[] = {"a.csv", "b.csv"};
    write_set(dir, "old", run, 2);
    snapshot(dir, before, sizeof before);
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        drawbar_outset *s;
        FILE *f;
        if (drawbar_outset_begin(&s, dir, 0, NULL)
            || drawbar_outset_fopen(s, "a.csv", &f, NULL))
            _exit(1);
        fputs("half", f);
        fflush(f);
        raise(SIGKILL);
    }
    int st;
    assert_int_equal(waitpid(pid, &st, 0), pid);
    assert_true(WIFSIGNALED(st) && WTERMSIG(st) == SIGKILL);
    assert_int_equal(hidden_leftovers(dir), 1); /* its staging directory */
    drawbar_error err = DRAWBAR_ERROR_INIT;
    assert_int_equal(drawbar_outset_verify(dir, &err), DRAWBAR_OK);
    drawbar_outset *s;
    assert_int_equal(drawbar_outset_begin(&s, dir, 0, &err), DRAWBAR_OK);
    assert_int_equal(hidden_leftovers(dir), 1); /* only the new one */
    drawbar_outset_abort(s);
    assert_int_equal(hidden_leftovers(dir), 0);
    snapshot(dir, after, sizeof after);
    assert_string_equal(before, after);
    rm_rf(dir);
}

static uint64_t fnv1a(const char *s)
{
    uint64_t h = 1469598103934665603ULL;
    for (; *s; s++) {
        h ^= (unsigned char)*s;
        h *= 1099511628211ULL;
    }
    return h;
}

/* A commit killed after its commit point (old manifest removed, files not
 * yet moved) is completed by the next begin. */
static void test_interrupted_commit_rolled_forward(void **state)
{
    (void)state;
    char dir[64], stage[128], p[128];
    make_tmpdir(dir, sizeof dir);
    static const char *const run[] = {"a.csv", "stale.csv"};
    write_set(dir, "old", run, 2);
    snprintf(stage, sizeof stage, "%s/%scrashd", dir,
             DRAWBAR_OUTSET_STAGING_PREFIX);
    assert_int_equal(mkdir(stage, 0700), 0);
    put(stage, "a.csv", "new a\n");
    char m[256];
    snprintf(m, sizeof m, "format = 1\nfile = 6 fnv1a64:%016llx a.csv\n",
             (unsigned long long)fnv1a("new a\n"));
    put(stage, DRAWBAR_OUTSET_MANIFEST, m);
    put(stage, ".drawbar-remove", "stale.csv\n");
    snprintf(p, sizeof p, "%s/%s", dir, DRAWBAR_OUTSET_MANIFEST);
    assert_int_equal(unlink(p), 0);
    drawbar_error err = DRAWBAR_ERROR_INIT;
    assert_int_equal(drawbar_outset_verify(dir, &err), DRAWBAR_EIO);
    assert_non_null(strstr(err.message, "commit is in progress"));
    drawbar_outset *s;
    assert_int_equal(drawbar_outset_begin(&s, dir, 0, &err), DRAWBAR_OK);
    drawbar_outset_abort(s);
    assert_string_equal(slurp(dir, "a.csv"), "new a\n");
    assert_false(exists(dir, "stale.csv"));
    assert_int_equal(hidden_leftovers(dir), 0);
    assert_int_equal(drawbar_outset_verify(dir, &err), DRAWBAR_OK);
    rm_rf(dir);
}

/* Argument and state errors: each fails with its own status and message,
 * and leaves nothing behind. */
static void test_error_paths(void **state)
{
    (void)state;
    char dir[64], p[512], big[5000];
    drawbar_error err = DRAWBAR_ERROR_INIT;
    drawbar_outfile o;
    drawbar_outset *s = NULL;
    FILE *f;
    make_tmpdir(dir, sizeof dir);
    /* one file */
    assert_int_equal(drawbar_outfile_open(&o, "", 0, &err), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_outfile_open(&o, NULL, 0, &err), DRAWBAR_EINVAL);
    memset(big, 'x', sizeof big - 1);
    big[sizeof big - 1] = '\0';
    assert_int_equal(drawbar_outfile_open(&o, big, 0, &err), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_outfile_open(&o, dir, 0, &err), DRAWBAR_EIO);
    assert_non_null(strstr(err.message, strerror(EISDIR)));
    memset(&o, 0, sizeof o);
    assert_int_equal(drawbar_outfile_commit(&o, &err), DRAWBAR_EINVAL);
    drawbar_outfile_abort(&o);
    drawbar_outfile_abort(NULL);
    /* sets: bad arguments */
    assert_int_equal(drawbar_outset_begin(NULL, dir, 0, &err), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_outset_begin(&s, "", 0, &err), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_outset_begin(&s, big, 0, &err), DRAWBAR_EINVAL);
    snprintf(p, sizeof p, "%s/no/such", dir);
    assert_int_equal(drawbar_outset_begin(&s, p, 0, &err), DRAWBAR_EIO);
    assert_non_null(strstr(err.message, "cannot create the directory"));
    assert_int_equal(drawbar_outset_commit(NULL, &err), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_outset_abort_signal_safe(NULL),
                     DRAWBAR_OUTSET_INACTIVE);
    assert_int_equal(drawbar_outset_note(NULL, "k", "v", &err), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_outset_path(NULL, "a", p, sizeof p, &err),
                     DRAWBAR_EINVAL);
    assert_string_equal(drawbar_outset_dir(NULL), "");
    assert_int_equal(drawbar_outset_verify(NULL, &err), DRAWBAR_EINVAL);
    snprintf(p, sizeof p, "%s/no/such", dir);
    assert_int_equal(drawbar_outset_verify(p, &err), DRAWBAR_EIO);
    assert_int_equal(drawbar_outset_verify(dir, &err), DRAWBAR_EIO);
    assert_non_null(strstr(err.message, "no manifest.txt"));
    put(dir, DRAWBAR_OUTSET_MANIFEST, "format = 2\n");
    assert_int_equal(drawbar_outset_verify(dir, &err), DRAWBAR_EIO);
    assert_non_null(strstr(err.message, "not a drawbar manifest"));
    put(dir, DRAWBAR_OUTSET_MANIFEST,
        "format = 1\nfile = 3 fnv1a64:0000000000000000 gone.csv\n");
    assert_int_equal(drawbar_outset_verify(dir, &err), DRAWBAR_EIO);
    assert_non_null(strstr(err.message, "gone.csv"));
    /* an active set */
    assert_int_equal(drawbar_outset_begin(&s, dir, 0, &err), DRAWBAR_OK);
    assert_int_equal(drawbar_outset_path(s, "a.csv", p, 8, &err),
                     DRAWBAR_EINVAL); /* no room for the path */
    assert_int_equal(drawbar_outset_path(s, "a.csv", NULL, 0, &err),
                     DRAWBAR_EINVAL);
    assert_int_equal(drawbar_outset_fopen(s, "a.csv", NULL, &err),
                     DRAWBAR_EINVAL);
    assert_int_equal(drawbar_outset_fclose(s, stderr, &err), DRAWBAR_EINVAL);
    snprintf(p, sizeof p, "%s/sub", dir);
    assert_int_equal(mkdir(p, 0755), 0);
    assert_int_equal(drawbar_outset_fopen(s, "sub", &f, &err), DRAWBAR_EIO);
    assert_non_null(strstr(err.message, "is a directory"));
    assert_null(f);
    for (int i = 0; i < DRAWBAR_OUTSET_FILES_MAX; i++) {
        char name[32];
        snprintf(name, sizeof name, "f%d", i);
        assert_int_equal(drawbar_outset_path(s, name, p, sizeof p, &err),
                         DRAWBAR_OK);
    }
    assert_int_equal(drawbar_outset_path(s, "one-more", p, sizeof p, &err),
                     DRAWBAR_EINVAL);
    assert_non_null(strstr(err.message, "too many files"));
    /* aborted by the signal-safe call: later calls fail, commit frees */
    assert_int_equal(drawbar_outset_abort_signal_safe(s), DRAWBAR_OUTSET_ABORTED);
    assert_int_equal(drawbar_outset_abort_signal_safe(s), DRAWBAR_OUTSET_INACTIVE);
    assert_int_equal(drawbar_outset_note(s, "k", "v", &err), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_outset_commit(s, &err), DRAWBAR_EINVAL);
    assert_non_null(strstr(err.message, "interrupted"));
    assert_int_equal(hidden_leftovers(dir), 0);
    /* the same, freed by abort instead */
    assert_int_equal(drawbar_outset_begin(&s, dir, 0, &err), DRAWBAR_OK);
    assert_int_equal(drawbar_outset_fopen(s, "x.csv", &f, &err), DRAWBAR_OK);
    fputs("x\n", f);
    assert_int_equal(drawbar_outset_abort_signal_safe(s), DRAWBAR_OUTSET_ABORTED);
    drawbar_outset_abort(s);
    assert_int_equal(hidden_leftovers(dir), 0);
    assert_false(exists(dir, "x.csv"));
    rm_rf(dir);
}

/* As nobody: a folder the user cannot write is refused by begin. */
static int begin_in_readonly(const char *dir)
{
    drawbar_error err = DRAWBAR_ERROR_INIT;
    drawbar_outset *s;
    drawbar_outfile o;
    char path[128];
    int rc = drawbar_outset_begin(&s, dir, 0, &err);
    if (rc == DRAWBAR_OK) {
        drawbar_outset_abort(s);
        return 1;
    }
    if (rc != DRAWBAR_EIO || !strstr(err.message, dir))
        return 2;
    snprintf(path, sizeof path, "%s/new.csv", dir);
    rc = drawbar_outfile_open(&o, path, DRAWBAR_OUTFILE_STREAM, &err);
    if (rc != DRAWBAR_EIO || !strstr(err.message, "is not writable"))
        return 3;
    return 0;
}

static void test_readonly_folder_refused(void **state)
{
    (void)state;
    char dir[64];
    make_tmpdir(dir, sizeof dir);
    assert_int_equal(chmod(dir, 0555), 0);
    int rc = as_nobody(begin_in_readonly, dir);
    if (rc == 99)
        skip();
    assert_int_equal(rc, 0);
    assert_int_equal(hidden_leftovers(dir), 0);
    assert_int_equal(chmod(dir, 0700), 0);
    rm_rf(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_outfile_new_and_replace),
        cmocka_unit_test(test_outfile_symlink_followed),
        cmocka_unit_test(test_outfile_dev_full),
        cmocka_unit_test(test_outfile_fifo_and_stdout),
        cmocka_unit_test(test_readonly_refused),
        cmocka_unit_test(test_write_error_leaves_nothing),
        cmocka_unit_test(test_owner_kept),
        cmocka_unit_test(test_set_commit_replaces),
        cmocka_unit_test(test_set_notes_and_names),
        cmocka_unit_test(test_set_abort_leaves_old),
        cmocka_unit_test(test_set_keeps_mode_refuses_symlink),
        cmocka_unit_test(test_set_lock),
        cmocka_unit_test(test_sigint_mid_run),
        cmocka_unit_test(test_sigint_at_many_points),
        cmocka_unit_test(test_killed_run_cleaned),
        cmocka_unit_test(test_interrupted_commit_rolled_forward),
        cmocka_unit_test(test_error_paths),
        cmocka_unit_test(test_readonly_folder_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
