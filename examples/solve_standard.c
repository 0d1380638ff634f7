/*
 * solve_standard.c -- the smallest complete libdrawbar program.
 *
 * The thesis's standard MFWD tractor (Regazzi 2019, Table 2.2) pulls
 * 27.5 kN on LETE sand (Table 2.1): solve the equilibrium of the chassis
 * and print the slips of both axles and the efficiencies.  The same point
 * as `drawbar solve --pull 27.5kN`.  The library reads the inputs as the
 * command does: a preset name or an INI file, and a pull with its unit:
 *
 *   ./solve_standard [TRACTOR [SOIL [PULL]]]     e.g. maxxum-115.ini tilled-loam 0.3W
 *
 * Build (after cmake --install of drawbar):
 *   cc solve_standard.c $(pkg-config --cflags --libs drawbar) -o solve_standard
 * or with CMake: the CMakeLists.txt beside this file.
 */
#include <stdio.h>

#include <drawbar.h>
#include <drawbar_io.h>

int main(int argc, char **argv)
{
    const char *tractor_arg = argc > 1 ? argv[1] : "standard";
    const char *soil_arg = argc > 2 ? argv[2] : "lete-sand";
    const char *pull_arg = argc > 3 ? argv[3] : "27.5kN";
    drawbar_error err = DRAWBAR_ERROR_INIT; /* file, line, key, value, message */
    drawbar_tractor_file tf;                /* [tractor], tyres, engine, ... */
    drawbar_soil soil;
    drawbar_point point;
    drawbar_solver *solver;
    double pull;
    int status;

    /* Inputs are plain structs in SI units; the readers fill them from a
     * preset name or a file and apply the model's defaults. */
    drawbar_tractor_file_init(&tf);
    if (drawbar_tractor_file_load(tractor_arg, &tf, &err) != DRAWBAR_OK ||
        drawbar_soil_load(soil_arg, &soil, &err) != DRAWBAR_OK ||
        drawbar_pull_parse(pull_arg, tf.tractor.W, &pull, &err) != DRAWBAR_OK) {
        fprintf(stderr, "solve_standard: %s\n", err.message);
        return 2;
    }

    /* A solver workspace holds the quadrature nodes: one per thread.
     * NULL options: the defaults (drawbar_options_default). */
    solver = drawbar_solver_alloc(NULL);
    if (solver == NULL) {
        fprintf(stderr, "solve_standard: out of memory\n");
        return 1;
    }

    /* The pull is in newtons.  Both axles run on the same soil; NULL guess:
     * a cold start.  Every function returns a status (DRAWBAR_OK == 0); a
     * failed call leaves its report in the solver. */
    status = drawbar_solve(solver, &tf.tractor, &soil, &soil, pull, NULL, &point);
    if (status != DRAWBAR_OK) {
        fprintf(stderr, "solve_standard: %s\n", drawbar_solver_error(solver)->message);
        drawbar_solver_free(solver);
        return 1;
    }
    drawbar_solver_free(solver);

    /* Slips and efficiencies are fractions; print them in per cent. */
    printf("libdrawbar %s\n", drawbar_version());
    printf("slip s_f  %7.3f %%\n", 100.0 * point.s_f);
    printf("slip s_r  %7.3f %%\n", 100.0 * point.s_r);
    printf("eta_S     %7.2f %%\n", 100.0 * point.eta_S);
    printf("eta_M     %7.2f %%\n", 100.0 * point.eta_M);
    printf("eta_T     %7.2f %%\n", 100.0 * point.eta_T);
    return 0;
}
