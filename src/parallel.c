/*
 * parallel.c -- the one place that picks the thread count of a parallel
 * loop (design study, calibration starts, the CLI's output formatting).
 * An environment asking for more threads than drawbar can use (say
 * OMP_NUM_THREADS=100000) must not reach the OpenMP runtime, which cannot
 * start that many: the count is capped at DRAWBAR_MAX_THREADS and at the
 * number of work items.
 */
#ifdef _OPENMP
#include <omp.h>
#endif

#include "drawbar.h"

int drawbar_thread_count(int requested, size_t work_items)
{
    int nt = requested;
#ifdef _OPENMP
    if (nt <= 0)
        nt = omp_get_max_threads();
#else
    nt = 1;
#endif
    if (nt > DRAWBAR_MAX_THREADS)
        nt = DRAWBAR_MAX_THREADS;
    if (work_items < (size_t)nt)
        nt = (int)work_items;
    return nt < 1 ? 1 : nt;
}
