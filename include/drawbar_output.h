/*
 * drawbar_output.h -- output files that are all or nothing (libdrawbar).
 *
 * Two writers, POSIX only:
 *
 *  - drawbar_outfile: ONE output file written atomically.  The data goes to
 *    a temporary file in the target's directory, which is flushed, synced,
 *    closed and only then renamed over the target; on any failure the
 *    temporary file is removed and an existing target is left as it was.
 *
 *  - drawbar_outset: an output SET, the several files one run writes into
 *    one folder.  The run takes a lock on the folder, writes every file
 *    into a staging directory inside it and commits the whole set at the
 *    end (manifest, renames, removal of the previous run's files that this
 *    run did not write); an abort or a crash before the commit leaves the
 *    folder exactly as it was.
 *
 * Rules shared by both ("respect existing files"):
 *  - A target the user could not write is not replaced: an existing
 *    regular file must pass access(W_OK), and its directory must pass
 *    access(W_OK | X_OK) (the replacement is a rename in that directory).
 *    Note that for root access(W_OK) succeeds on a 0444 file, exactly as
 *    open(O_WRONLY) would: the rule is "what the user could write anyway".
 *  - A replaced file keeps its permission bits (including setgid / sticky)
 *    and, when the process may (root, or a group the user belongs to), its
 *    owner and group; EPERM on the ownership is ignored (as cp -p does,
 *    which also drops a set-user-id / set-group-id bit whose owner / group
 *    could not be kept).  A new
 *    file gets 0666 & ~umask, as fopen() would give it (the mode is given
 *    to open(2) and the kernel applies the umask and any default ACL; the
 *    library never calls umask(2)).
 *  - Replacing is a rename: hard links to the old file keep the old data.
 *  - The functions never print, never exit and keep no global state; every
 *    failure fills the caller's drawbar_error (may be NULL) with a complete
 *    message such as
 *        cannot write 'out/sweep.csv': No space left on device
 *    and err->file set to the path concerned.
 */
#ifndef DRAWBAR_OUTPUT_H
#define DRAWBAR_OUTPUT_H

#include <stddef.h>
#include <stdio.h>

#include "drawbar.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The writers return DRAWBAR_OK, DRAWBAR_EINVAL, DRAWBAR_ENOMEM, DRAWBAR_EIO
 * or DRAWBAR_EBUSY (enum drawbar_status, drawbar.h). */

#define DRAWBAR_OUTPUT_PATH_MAX 4096

/* ======================================================================== */
/* One output file                                                          */
/* ======================================================================== */

enum drawbar_outfile_mode {
    DRAWBAR_OUTFILE_STREAM = 0, /* open a FILE * (o.f) for the caller         */
    DRAWBAR_OUTFILE_NAME = 1    /* only reserve o.write_path: another writer
                                   (PLplot) creates and writes that file     */
};

/*
 * The state of one output file between open and commit/abort.  The caller
 * owns it (it may live on the stack); read f and write_path, treat the rest
 * as private.
 */
typedef struct {
    char path[DRAWBAR_OUTPUT_PATH_MAX];       /* the target as given          */
    char target[DRAWBAR_OUTPUT_PATH_MAX];     /* the file replaced: path, or
                                                 where its symlinks lead      */
    char write_path[DRAWBAR_OUTPUT_PATH_MAX]; /* where the data goes: the
                                                 temporary file, or target
                                                 itself when direct           */
    FILE *f;       /* the stream (STREAM mode), NULL otherwise               */
    int mode;      /* enum drawbar_outfile_mode                              */
    int direct;    /* 1: writing to target itself (not a regular file)       */
    int is_stdout; /* 1: path was "-" in STREAM mode (f == stdout)           */
    int active;    /* 1 between a successful open and commit/abort           */
} drawbar_outfile;

/*
 * Prepare to write path.
 *  - "-" in STREAM mode is standard output (written and flushed, never
 *    closed; in NAME mode "-" is an ordinary file name).
 *  - A symbolic link is FOLLOWED: the file it points to (through up to 40
 *    links, relative links resolved from the link's directory) is replaced
 *    and the link itself stays a link.  A dangling link creates the file it
 *    points to, as fopen() would.  The temporary file is made in the
 *    directory of that final target, so the rename never crosses a file
 *    system.
 *  - An existing target that is not a regular file (a character device such
 *    as /dev/stdout or /dev/full, a FIFO, a socket) is written directly: it
 *    cannot be replaced by a rename.  Every write error is still reported
 *    (by drawbar_outfile_commit), but data written before it is out.
 *  - A directory, a regular file failing access(W_OK), or a directory
 *    failing access(W_OK | X_OK) is refused (DRAWBAR_EIO, "Permission
 *    denied" / "Is a directory").
 *  - A regular target is written through ".NAME.XXXXXX" beside it, created
 *    0600 and given the old file's mode and owner (see the file comment),
 *    or 0666 & ~umask for a new file.
 * Returns DRAWBAR_OK, DRAWBAR_EINVAL (NULL or empty path, path longer than
 * DRAWBAR_OUTPUT_PATH_MAX - 1 or a symlink chain too long) or DRAWBAR_EIO;
 * on failure nothing is left on disk and *o is inactive.
 */
DRAWBAR_API int drawbar_outfile_open(drawbar_outfile *o, const char *path,
                                     int mode, drawbar_error *err);

/*
 * Finish: check the stream for an earlier write error, fflush, fsync (not
 * for devices and FIFOs), fclose, then rename the temporary file over the
 * target and sync its directory.  In NAME mode the file the other writer
 * made must exist and be non-empty.  Returns DRAWBAR_OK, or DRAWBAR_EIO
 * after removing the temporary file (the target is unchanged; a direct
 * target may hold what was written before the error, e.g. ENOSPC on
 * /dev/full).  *o is inactive afterwards in every case.
 */
DRAWBAR_API int drawbar_outfile_commit(drawbar_outfile *o, drawbar_error *err);

/* Give up: close the stream (never stdout) and remove the temporary file.
 * Safe on an inactive or zeroed drawbar_outfile. */
DRAWBAR_API void drawbar_outfile_abort(drawbar_outfile *o);

/* ======================================================================== */
/* An output set: several files of one run in one folder                    */
/* ======================================================================== */

/*
 * Layout of an output folder DIR:
 *   DIR/manifest.txt            the manifest of the last committed run
 *   DIR/<the run's files>       every file the manifest lists
 *   DIR/.drawbar.lock           the lock file (kept; holds the pid of the
 *                               run that has the lock, or nothing)
 *   DIR/.drawbar-staging.XXXXXX while a run is going on (mode 0700): the
 *                               run's files until the commit
 * Other files in DIR are never touched.
 *
 * manifest.txt is text, one "key = value" per line, values escaped (\\,
 * \n, \r), in this order:
 *   # drawbar output set -- written by drawbar_outset_commit()
 *   format = 1
 *   drawbar_version = 0.1.0
 *   created = 2026-12-17T06:30:00Z
 *   <the caller's notes, drawbar_outset_note(), in the order given>
 *   file = SIZE fnv1a64:XXXXXXXXXXXXXXXX NAME     (one per file, in the
 *                                                order handed out)
 * SIZE is in bytes, the checksum is the 64-bit FNV-1a of the file's bytes
 * (a check against truncation and mixing, not a cryptographic hash).
 *
 * File names of a set are plain names: no '/', no control characters, not
 * starting with '.', not "manifest.txt", at most 255 bytes, unique within
 * the run; at most DRAWBAR_OUTSET_FILES_MAX per run.
 */
#define DRAWBAR_OUTSET_FILES_MAX 1024
#define DRAWBAR_OUTSET_NAME_MAX 255
#define DRAWBAR_OUTSET_MANIFEST "manifest.txt"
#define DRAWBAR_OUTSET_LOCK ".drawbar.lock"
#define DRAWBAR_OUTSET_STAGING_PREFIX ".drawbar-staging."

typedef struct drawbar_outset drawbar_outset; /* opaque */

enum drawbar_outset_flags {
    DRAWBAR_OUTSET_WAIT = 1 /* wait for another run's lock instead of
                               failing with DRAWBAR_EBUSY at once */
};

/*
 * Start a run into dir.
 *  1. dir is created (mkdir 0777 & ~umask, the last component only) when
 *     it does not exist; it must then be a directory (a symlink to one is
 *     fine) passing access(W_OK | X_OK).
 *  2. The lock: DIR/.drawbar.lock is opened (created 0666 & ~umask) and
 *     locked with flock(LOCK_EX).  Without DRAWBAR_OUTSET_WAIT a lock held
 *     by another run fails at once with DRAWBAR_EBUSY and the message
 *       'DIR' is in use by another drawbar run (pid N); wait for it to
 *       finish or write to another folder
 *     With it, the call blocks until the other run ends (commit, abort,
 *     exit or kill all release the lock).  The lock is advisory (other
 *     programs are not stopped) and belongs to this process's open file:
 *     a child made by fork() shares it, exec() does not (O_CLOEXEC).
 *  3. With the lock held, leftovers of runs that were killed (SIGKILL,
 *     power loss) are settled: a staging directory without a staged
 *     manifest (killed before its commit) is removed with everything in
 *     it; one with a staged manifest (killed during its commit) is rolled
 *     FORWARD -- its commit is completed -- so DIR again holds one whole
 *     set.
 *  4. A new staging directory DIR/.drawbar-staging.XXXXXX (0700) is made.
 * On success *set is the new run; on failure *set is NULL, the lock is
 * released and DIR is as it was (a dir created by step 1 stays).
 * Returns DRAWBAR_OK, DRAWBAR_EINVAL (NULL or too long a dir),
 * DRAWBAR_ENOMEM, DRAWBAR_EBUSY or DRAWBAR_EIO.
 */
DRAWBAR_API int drawbar_outset_begin(drawbar_outset **set, const char *dir,
                                     int flags, drawbar_error *err);

/* The folder of the set as given to drawbar_outset_begin() ("" for NULL). */
DRAWBAR_API const char *drawbar_outset_dir(const drawbar_outset *set);

/*
 * Hand out the file name of the run (see the name rules above) and write
 * into path (size pathlen) where to write it: its staging path
 * "DIR/.drawbar-staging.XXXXXX/NAME", for a writer that creates the file
 * itself (PLplot).  The name is checked against DIR at once, so a run
 * fails before its work rather than at the commit: DIR/NAME must not exist
 * or be a regular file passing access(W_OK); a symbolic link, a directory
 * or a special file of that name is REFUSED (a set's files are renamed
 * within DIR, so a link is neither followed nor replaced).  The file must
 * exist and be non-empty at the commit.
 * Returns DRAWBAR_OK, DRAWBAR_EINVAL (bad or repeated name, path too small,
 * more than DRAWBAR_OUTSET_FILES_MAX files, set not active) or DRAWBAR_EIO.
 */
DRAWBAR_API int drawbar_outset_path(drawbar_outset *set, const char *name,
                                    char *path, size_t pathlen,
                                    drawbar_error *err);

/*
 * Hand out name (as drawbar_outset_path) and open it for writing in the
 * staging directory; *f is the stream (0666 & ~umask).  Do NOT fclose it:
 * drawbar_outset_fclose() or the commit closes it, checking every error
 * (an empty file is fine).  Returns as drawbar_outset_path(); *f is NULL on
 * failure.
 */
DRAWBAR_API int drawbar_outset_fopen(drawbar_outset *set, const char *name,
                                     FILE **f, drawbar_error *err);

/* Close a stream from drawbar_outset_fopen() early (to free the descriptor
 * or to see a write error at once): ferror, fflush, fsync, fclose.  Returns
 * DRAWBAR_OK, DRAWBAR_EINVAL (not a stream of this set) or DRAWBAR_EIO (the
 * run should then be aborted; the stream is closed all the same). */
DRAWBAR_API int drawbar_outset_fclose(drawbar_outset *set, FILE *f,
                                      drawbar_error *err);

/*
 * Add "key = value" to the run's manifest (the command, its inputs, its
 * options: whatever lets a reader tell which run made the folder).  key:
 * 1..63 characters of [A-Za-z0-9_.-], not one of the manifest's own keys
 * (format, drawbar_version, created, file); value: any text (NULL = ""),
 * escaped in the file.  Notes appear in the order given; a key may repeat.
 * Returns DRAWBAR_OK, DRAWBAR_EINVAL or DRAWBAR_ENOMEM.
 */
DRAWBAR_API int drawbar_outset_note(drawbar_outset *set, const char *key,
                                    const char *value, drawbar_error *err);

/*
 * Commit the run; the set is freed and the lock released in every case.
 * The steps, and what a reader of DIR sees after each:
 *  1. Prepare: every stream still open is closed with full error checking;
 *     every handed-out file must exist in staging (a drawbar_outset_path
 *     file non-empty); DIR/NAME is checked again as in drawbar_outset_path
 *     and a file it replaces lends its mode and owner; every staged file is
 *     fsynced and its size and checksum taken; the list of the previous
 *     run's files that this run does not write (from DIR/manifest.txt) is
 *     saved in staging; the new manifest is written and synced in staging
 *     as ".manifest.new".            DIR: unchanged, the old set.
 *     Any failure here aborts the run: DIR stays as it was.
 *  2. COMMIT POINT: staging/.manifest.new is renamed to
 *     staging/manifest.txt.  From here the new set is decided; a crash
 *     from here on is completed by the next drawbar_outset_begin().
 *  3. DIR/manifest.txt is removed.   DIR: no manifest.txt, and a staging
 *     directory holding one = a commit in progress (not a complete set:
 *     drawbar_outset_verify() says so).
 *  4. Every staged file is renamed into DIR; the previous run's files that
 *     this run did not write are removed.   DIR: still no manifest.txt.
 *  5. staging/manifest.txt is renamed to DIR/manifest.txt; DIR is synced.
 *                                     DIR: the whole new set.
 *  6. The staging directory is removed and the lock released.
 * SIGINT, SIGTERM, SIGHUP and SIGQUIT are blocked in the calling thread
 * from step 2 to 5 (the mask is restored afterwards, so a pending signal
 * is delivered when the set is whole); a signal handled on another thread
 * meanwhile sees drawbar_outset_abort_signal_safe() return
 * DRAWBAR_OUTSET_COMMITTING.
 * Returns DRAWBAR_OK; DRAWBAR_EIO, DRAWBAR_EINVAL or DRAWBAR_ENOMEM from
 * step 1 (DIR unchanged); DRAWBAR_EIO from steps 3-5 with a message saying
 * the commit is incomplete and that the next run into DIR completes it (the
 * staging directory is kept for that); DRAWBAR_EINVAL when the set was
 * aborted by drawbar_outset_abort_signal_safe().
 */
DRAWBAR_API int drawbar_outset_commit(drawbar_outset *set, drawbar_error *err);

/*
 * Give up the run: close its streams, remove the staging directory and
 * everything in it, release the lock and free the set.  DIR is left
 * exactly as it was.  Accepts NULL, and a set already aborted by
 * drawbar_outset_abort_signal_safe() (then it only frees).
 */
DRAWBAR_API void drawbar_outset_abort(drawbar_outset *set);

/* Return values of drawbar_outset_abort_signal_safe(). */
enum drawbar_outset_signal_result {
    DRAWBAR_OUTSET_ABORTED = 0,    /* staging removed, lock released        */
    DRAWBAR_OUTSET_COMMITTING = 1, /* a commit is under way: nothing done   */
    DRAWBAR_OUTSET_INACTIVE = 2    /* NULL, or already aborted/committed    */
};

/*
 * The abort for a signal handler: async-signal-safe (only unlinkat,
 * ftruncate, close and a lock-free atomic compare-and-swap on data the
 * other calls prepared; no malloc, no stdio, no locks).  It removes every handed-out file and the
 * staging directory, and releases the lock by closing its descriptor.
 * Files a writer made in staging under other names (a PLplot temporary)
 * keep the staging directory alive; the next drawbar_outset_begin()
 * removes it.  Streams are not closed (the process is expected to end);
 * after a handler returns, the caller must still call
 * drawbar_outset_abort() or drawbar_outset_commit() (which then fails) to
 * free the set.  The library installs no handlers; the pattern is:
 *
 *   static drawbar_outset *volatile out_set;   (set after begin, NULL
 *   static volatile sig_atomic_t pending;       after commit/abort)
 *   static void on_signal(int sig)
 *   {
 *       if (drawbar_outset_abort_signal_safe(out_set)
 *           == DRAWBAR_OUTSET_COMMITTING) {
 *           pending = sig;          (let the commit finish; the main code
 *           return;                  re-raises pending after it)
 *       }
 *       signal(sig, SIG_DFL);       (then die by the signal, so that the
 *       raise(sig);                  shell sees 130 / 143)
 *   }
 *   ... sigaction(SIGINT, ...), sigaction(SIGTERM, ...) with on_signal.
 *
 * Keep out_set pointing at the set while drawbar_outset_commit() or
 * drawbar_outset_abort() runs and set it to NULL as soon as either
 * returns (both free the set): a signal during the commit then only marks
 * pending, and the main code re-raises it once the set is whole:
 *   rc = drawbar_outset_commit(set, &err);
 *   out_set = NULL;
 *   if (pending) { signal(pending, SIG_DFL); raise(pending); }
 * (In a program with several threads a handler running on another thread
 * at the very moment the set is freed is not covered; such a program
 * should block the signals in its worker threads.)
 */
DRAWBAR_API int drawbar_outset_abort_signal_safe(drawbar_outset *set);

/*
 * Check that dir holds one complete set: DIR/manifest.txt exists and
 * parses, every file it lists exists with the listed size and checksum,
 * and no staging directory holds a staged manifest (a commit in progress
 * or interrupted).  Takes no lock.  Returns DRAWBAR_OK, or DRAWBAR_EIO with
 * a message naming the first problem (e.g. "'out/sweep.csv' does not match
 * the manifest (size 120, listed 240)"), or DRAWBAR_EINVAL for a NULL dir.
 */
DRAWBAR_API int drawbar_outset_verify(const char *dir, drawbar_error *err);

#ifdef __cplusplus
}
#endif

#endif
