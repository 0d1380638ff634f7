/*
 * tyre_flexible.c -- the flexible tyre: inflation pressure p_i and carcass
 * stiffness p_c, Bekker's criterion for when a tyre deflects, and the
 * equivalent rigid wheel that replaces a deflected tyre in the Wong-Reece
 * integrals.
 *
 * Criterion (Bekker 1969, "Introduction to Terrain-Vehicle Systems", ch. 6;
 * J. Y. Wong, "Theory of Ground Vehicles", 4th ed. 2008, section 2.4.2;
 * thesis (1.48)-(1.50)).  A rigid wheel of diameter D under the load W
 * sinks by
 *     z_0 = [3 W / ((3 - n) k b sqrt(D))]^(2/(2n+1))                (1.48)
 * and the ground pressure at its bottom is the critical pressure
 *     p_gcr = k z_0^n.                                              (1.50)
 * A tyre whose ground pressure p_g = p_i + p_c is at or above p_gcr stays
 * round: it is the rigid wheel, and the thesis's model applies unchanged
 * (bit for bit: the same code runs).  Below p_gcr part of the tread
 * flattens and carries the load at the pressure p_g, where the soil sinks
 * by the flat-plate sinkage z_p = (p_g / k)^(1/n) < z_0.
 *
 * Model chosen: the equivalent rigid wheel.  The literature the thesis
 * reviews offers two ways to treat the deflected tyre: Bekker's flat
 * contact section (a flat plate at p_g, compaction resistance
 * b k z^(n+1)/(n+1), plus flexing losses), and the equivalent rigid wheel,
 * a rigid rim larger than the tyre (Wong's NTVPM: J. Y. Wong,
 * "Terramechanics and Off-Road Vehicles", Elsevier 1989, ch. 5, and
 * "Terramechanics and Off-Road Vehicle Engineering", 2nd ed. 2010,
 * section 9.1).  drawbar uses the equivalent rigid wheel because it keeps
 * everything else of the thesis's model: the normal and shear stresses
 * over the contact arc, the slip dependence of theta_m, the Janosi-Hanamoto
 * shear, the torque and the analytic Jacobian -- the flat-section model
 * gives the motion resistance but no traction-slip relation of the same
 * kind, so the tractor's efficiencies would mix two different models.
 *
 * Its diameter D_e is the one at which Bekker's rigid wheel (1.48), under
 * the same static wheel load, sinks exactly by the flat-plate sinkage z_p:
 *     sqrt(D_e) = 3 W / ((3 - n) k b z_p^((2n+1)/2)).
 * At p_g = p_gcr this gives z_p = z_0 and D_e = D: the model is continuous
 * at the switch, and lowering the pressure enlarges the equivalent wheel,
 * which then sinks less and meets less motion resistance.  The wheel load
 * is the static one (the split K_M of W), so that D_e is fixed for a
 * solve; the load transfer of the pull changes the sinkage through the
 * integrals of that wheel as for a rigid one.
 *
 * Torque: the tread shear acts at the tyre's own rolling radius r, so the
 * torque of the equivalent wheel, b r_e^2 Int(tau), is scaled by r / r_e
 * (M = r b r_e Int(tau)); otherwise a larger equivalent wheel would count
 * a longer lever arm that the tyre does not have.
 *
 * Deflection and flexing losses.  The tyre deflection delta follows from
 * Bekker's flat section: it carries the static load at the pressure p_g,
 * so its length is L = W / (b p_g), and a chord of length L of the tyre's
 * circle lies at the depth
 *     delta = r - sqrt(r^2 - (L/2)^2)
 * below the undeflected rim.  It vanishes in the rigid case only in the
 * limit of a point contact, so the flexing loss below is counted only while
 * the tyre is flexible (p_g < p_gcr), where the flat section exists.
 * Flexing the carcass dissipates energy: a resistance R_f = f (delta/h_s) V
 * acting between the torque and the pull (H is reduced, M is not), with
 * f = 0.2 so that at the typical deflection delta/h_s = 0.2 of the
 * ASAE D497 data R_f/V = 0.04, the soil-independent term of the Brixius
 * motion resistance ratio (1.17) that Brixius attributes to the tyre on a
 * hard surface.  A rigid wheel (delta = 0) has no flexing loss, as in the
 * thesis.
 */
#include <math.h>
#include <string.h>

#include "internal.h"

#define FLEX_COEFF 0.2 /* R_f / V per unit delta / h_s, see above */

int dbi_tyre_flexible_setup(wheel_spec *w, const drawbar_tractor *t,
                        const drawbar_soil *soil, int axle,
                        drawbar_flexible_tyre *info)
{
    double r = axle == 0 ? t->r_f : t->r_r;
    double b = axle == 0 ? t->b_f : t->b_r;
    double p_i = axle == 0 ? t->tyre_pressure_front : t->tyre_pressure_rear;
    double p_c = axle == 0 ? t->carcass_stiffness_front : t->carcass_stiffness_rear;
    double d, h_s, delta0;
    dbi_tyre_geometry(t, axle, &d, &h_s, &delta0);
    w->flexible = 0;
    w->r_e = r;
    w->m_scale = 1.0;
    w->flex_ratio = 0.0;
    drawbar_flexible_tyre fi;
    memset(&fi, 0, sizeof fi);
    fi.V0 = dbi_tyre_static_load(t, axle);
    fi.r_e = r;
    double k = dbi_bekker_modulus(soil, b), n = soil->n;
    if (k > 0.0 && fi.V0 > 0.0) {
        double z0 = dbi_bekker_sinkage(soil, b, 2.0 * r, fi.V0); /* (1.48) */
        fi.p_gcr = k * pow(z0, n);                             /* (1.50) */
    }
    if (p_i > 0.0) {
        fi.p_g = p_i + p_c;
        if (fi.p_g < fi.p_gcr) {
            double zp = pow(fi.p_g / k, 1.0 / n);
            double sD = 3.0 * fi.V0 / ((3.0 - n) * k * b * pow(zp, n + 0.5));
            double r_e = 0.5 * sD * sD;
            double half = 0.5 * fi.V0 / (b * fi.p_g); /* half the flat length */
            double dl = (half < r) ? r - sqrt(r * r - half * half) : r;
            if (dl > h_s)
                dl = h_s; /* the rim touches: at most the section height */
            if (r_e > r && isfinite(r_e)) {
                fi.flexible = 1;
                fi.r_e = r_e;
                fi.z_flat = zp;
                fi.deflection = dl;
                fi.flex_ratio = FLEX_COEFF * dl / h_s;
                w->flexible = 1;
                w->r_e = r_e;
                w->m_scale = r / r_e;
                w->flex_ratio = fi.flex_ratio;
            }
        }
    }
    if (info)
        *info = fi;
    return DRAWBAR_OK;
}

int drawbar_flexible_tyre_info(const drawbar_tractor *t, const drawbar_soil *soil,
                               int axle, drawbar_flexible_tyre *out)
{
    if (!t || !soil || !out || (axle != 0 && axle != 1))
        return DRAWBAR_EINVAL;
    if (drawbar_tractor_check(t, NULL) || drawbar_soil_check(soil, NULL))
        return DRAWBAR_EINVAL;
    double b = axle == 0 ? t->b_f : t->b_r;
    if (!(dbi_bekker_modulus(soil, b) > 0.0))
        return DRAWBAR_EINVAL;
    wheel_spec w;
    memset(&w, 0, sizeof w);
    return dbi_tyre_flexible_setup(&w, t, soil, axle, out);
}
