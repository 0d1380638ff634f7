/*
 * plot_compaction.h -- the figure of "drawbar compaction --plot": the
 * vertical stress below one wheel of each axle against depth, depth
 * pointing down as the compaction tools (Terranimo) draw it, with the
 * soil's strength (precompression stress) per horizon as a step line over
 * depth when it is known (doc/model.md section 16, (S.9)).
 */
#ifndef DRAWBAR_CLI_PLOT_COMPACTION_H
#define DRAWBAR_CLI_PLOT_COMPACTION_H

#include <stddef.h>

#include "drawbar.h"

/*
 * Draw sigma[k][0..nz-1] (Pa, axle k = 0 front, 1 rear) at the depths
 * z[0..nz-1] (m, increasing) into path (.svg, .png, .pdf), labels[k] the
 * legend's text of each axle; strength (NULL or no horizon: not known) the
 * step line, each horizon's precompression stress from its top to its
 * bottom (a vertical line for one horizon).  Returns 0, or -1 with a
 * message in err (no file left behind).
 */
int cli_plot_compaction(const char *path, const double *z, int nz,
                        const double *const sigma[2],
                        const char *const labels[2],
                        const drawbar_soil_strength *strength,
                        const char *title, char *err, size_t errlen);

#endif
