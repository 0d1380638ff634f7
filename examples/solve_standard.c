/*
 * solve_standard.c -- the smallest complete libdrawbar program.
 *
 * The thesis's standard MFWD tractor (Regazzi 2019, Table 2.2) pulls
 * 27.5 kN on LETE sand (Table 2.1): solve the equilibrium of the chassis
 * and print the slips of both axles and the efficiencies.  The same point
 * as `drawbar solve --pull 27.5kN`.
 *
 * Build (after cmake --install of drawbar):
 *   cc solve_standard.c $(pkg-config --cflags --libs drawbar) -o solve_standard
 * or with CMake: the CMakeLists.txt beside this file.
 */
#include <stdio.h>

#include <drawbar.h>

int main(void)
{
    drawbar_tractor tractor;
    drawbar_soil soil;
    drawbar_point point;
    drawbar_solver *solver;
    int status;

    /* Inputs are plain structs in SI units; the presets fill them. */
    if (drawbar_tractor_preset_get("standard", &tractor) != DRAWBAR_OK ||
        drawbar_soil_preset_get("lete-sand", &soil) != DRAWBAR_OK) {
        fprintf(stderr, "solve_standard: preset missing\n");
        return 1;
    }

    /* A solver workspace holds the quadrature nodes: one per thread.
     * NULL options: the defaults (drawbar_options_default). */
    solver = drawbar_solver_alloc(NULL);
    if (solver == NULL) {
        fprintf(stderr, "solve_standard: out of memory\n");
        return 1;
    }

    /* The pull is in newtons.  Both axles run on the same soil; NULL guess:
     * a cold start.  Every function returns a status (DRAWBAR_OK == 0). */
    status = drawbar_solve(solver, &tractor, &soil, &soil, 27.5e3, NULL, &point);
    drawbar_solver_free(solver);
    if (status != DRAWBAR_OK) {
        fprintf(stderr, "solve_standard: %s\n", drawbar_strerror(status));
        return 1;
    }

    /* Slips and efficiencies are fractions; print them in per cent. */
    printf("libdrawbar %s\n", drawbar_version());
    printf("slip s_f  %7.3f %%\n", 100.0 * point.s_f);
    printf("slip s_r  %7.3f %%\n", 100.0 * point.s_r);
    printf("eta_S     %7.2f %%\n", 100.0 * point.eta_S);
    printf("eta_M     %7.2f %%\n", 100.0 * point.eta_M);
    printf("eta_T     %7.2f %%\n", 100.0 * point.eta_T);
    return 0;
}
