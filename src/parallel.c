/*
 * parallel.c -- a parallel loop over independent tasks for callers of the
 * library (OpenMP), so that the command-line tool needs no OpenMP itself.
 */
#ifdef _OPENMP
#include <omp.h>
#endif

#include "internal.h"

int drawbar_parallel_tasks(int ntasks, int threads, drawbar_task_fn fn,
                           void *user)
{
    if (ntasks < 0 || threads < 0 || !fn)
        return DRAWBAR_EINVAL;
    int nt = threads;
#ifdef _OPENMP
    if (nt <= 0)
        nt = omp_get_max_threads();
#else
    nt = 1;
#endif
    if (nt < 1)
        nt = 1;
#ifdef _OPENMP
#pragma omp parallel for schedule(static) num_threads(nt)
#endif
    for (int i = 0; i < ntasks; i++)
        fn(user, i);
    return DRAWBAR_OK;
}
