"""drawbar.soil_horizons and compaction_profile(soil_strength=<horizons>)
(#17, doc/model.md (S.16)): the soil's strength per horizon (a topsoil
and a subsoil), each depth's risk its stress over its own horizon's
strength (S.9), a depth on a boundary in the horizon above.  Expected
strengths are hand arithmetic (given values, or Saffih-Hdadi et al. 2009's
relations); the stress is the library's own, the same whatever the
strength (drawbar_axle_compaction_profile)."""
import math

import numpy as np
import pytest

import drawbar

TOP, SUB = 40e3, 90e3
# 0.2, 0.3, ... 0.8 m, each the double nearest its tenth, as a boundary
# "0.3m" is read
DEPTHS = np.arange(2, 9) / 10


def test_two_horizons_by_hand():
    """A topsoil of 40 kPa down to 0.3 m on a subsoil of 90 kPa: the
    depths 0.2, 0.3 are the topsoil's, 0.4 .. 0.8 m the subsoil's, risk =
    stress / that strength."""
    C = drawbar.compaction_profile("maxxum-115", DEPTHS, soil_strength="0.3m:40kPa,90kPa")
    want = np.array([TOP, TOP, SUB, SUB, SUB, SUB, SUB])
    np.testing.assert_array_equal(C.strength, want)
    np.testing.assert_allclose(C.risk_front, C.sigma_front / want, rtol=1e-15)
    np.testing.assert_allclose(C.risk_rear, C.sigma_rear / want, rtol=1e-15)
    # the stress does not depend on the strength: that of no strength at all
    N = drawbar.compaction_profile("maxxum-115", DEPTHS)
    np.testing.assert_array_equal(C.sigma_rear, N.sigma_rear)
    assert math.isnan(C.precompression_stress) and C.strength_source == "horizons"
    assert [(h.top, h.bottom, h.strength, h.source) for h in C.horizons] == \
        [(0.0, 0.3, TOP, "given"), (0.3, math.inf, SUB, "given")]
    # the same as one strength per depth: 0.4 m against 90 kPa alone
    G = drawbar.compaction_profile("maxxum-115", depths=0.4, precompression_stress=SUB)
    assert C.risk_rear[2] == G.risk_rear[0]


def test_default_depths_on_a_boundary():
    """With a topsoil to 0.3 m the default 0.3 m row is the topsoil's, as
    the page shows it: the library's default depth 0.2 + 0.1 * 1 is
    0.30000000000000004, within its boundary tolerance of 0.3 m."""
    C = drawbar.compaction_profile("maxxum-115", soil_strength="0.3m:40kPa,90kPa")
    np.testing.assert_allclose(C.z, DEPTHS, rtol=0, atol=1e-12)
    assert C.strength.tolist() == [TOP, TOP, SUB, SUB, SUB, SUB, SUB]


def test_estimated_subsoil_by_hand():
    """(bottom, strength) pairs, the subsoil estimated: medium, 1.5 g/cm3:
    -136 + 155 * 1.5 = 96.5 kPa (no water term); a topsoil in cm."""
    sub = dict(texture="medium", bulk_density="1.5g/cm3", water_content="20%")
    C = drawbar.compaction_profile("maxxum-115", DEPTHS, soil_strength=[("35cm", "45kPa"), (None, sub)])
    assert C.strength[:2].tolist() == [45e3, 45e3]
    assert C.strength[2:] == pytest.approx(96.5e3, rel=1e-12)
    np.testing.assert_allclose(C.risk_rear[2:], C.sigma_rear[2:] / 96.5e3, rtol=1e-12)
    h = C.horizons[1]
    assert h.texture == "medium" and h.source.startswith("Saffih-Hdadi et al. (2009)")
    assert h.bulk_density == pytest.approx(1500, rel=1e-12)
    assert h.water_content == pytest.approx(0.2, rel=1e-12)
    assert C.horizons[0].texture is None and math.isnan(C.horizons[0].bulk_density)
    assert C.soil_strength is None


def test_boundary_belongs_to_the_horizon_above():
    """0.3 m on the boundary: the topsoil's 40 kPa; 1 um below it the
    subsoil's 90 kPa."""
    C = drawbar.compaction_profile("maxxum-115", depths=[0.3, 0.300001],
                                   soil_strength=[(0.3, TOP), (None, SUB)])
    assert C.strength.tolist() == [TOP, SUB]
    assert C.risk_rear[0] == C.sigma_rear[0] / TOP
    assert C.risk_rear[1] == C.sigma_rear[1] / SUB
    H = drawbar.soil_horizons("0.3m:40kPa,90kPa")
    assert H.strength_at([0.3, 0.300001]).tolist() == [TOP, SUB]


def test_text_pairs_and_format_agree():
    """The text form and the pairs give the same horizons, bit for bit, and
    the library's text of them reads back to the same."""
    a = drawbar.soil_horizons("0.3m:40kPa,medium:1.5g/cm3:20%")
    b = drawbar.soil_horizons([(0.3, 40e3), (None, dict(texture="medium", bulk_density=1500,
                                                          water_content=0.2))])
    assert tuple(a) == tuple(b)
    assert tuple(drawbar.soil_horizons(a.text)) == tuple(a)
    # one strength, one horizon to any depth: the old scalar profile
    one = drawbar.compaction_profile("maxxum-115", soil_strength="80kPa")
    old = drawbar.compaction_profile("maxxum-115", precompression_stress="80kPa")
    np.testing.assert_array_equal(one.risk_rear, old.risk_rear)
    assert one.precompression_stress == 80e3 and one.strength_source == "given"


@pytest.mark.parametrize("spec,key", [
    ([(0.3, "40kPa"), (0.2, "90kPa")], "bottom"),        # not below the one above
    ([(None, "40kPa"), (None, "90kPa")], "bottom"),      # below one without a bottom
    ([(0.3, -5e3), (None, SUB)], "sigma_pc"),            # not a strength
    ([(0.3, "40kPa"), (None, dict(texture="fine", bulk_density=1900, water_content=0.2))],
     "bulk_density"),                                    # out of the relation's domain
    ([(0, "40kPa"), (None, SUB)], "bottom"),             # the surface is no bottom
])
def test_bad_horizons_carry_the_key(spec, key):
    """InputError with the key of the field at fault (the library's,
    drawbar_soil_strength_add / _add_estimate)."""
    with pytest.raises(drawbar.InputError) as e:
        drawbar.compaction_profile("maxxum-115", soil_strength=spec)
    assert e.value.key == key


def test_horizons_ending_above_a_depth():
    """A strength known only down to 0.5 m: the library's "z" error at
    0.6 m; depths within it are fine."""
    with pytest.raises(drawbar.InputError) as e:
        drawbar.compaction_profile("maxxum-115", soil_strength=[(0.5, TOP)])
    assert e.value.key == "z"
    C = drawbar.compaction_profile("maxxum-115", depths=[0.2, 0.5], soil_strength=[(0.5, TOP)])
    assert C.strength.tolist() == [TOP, TOP]


def test_bad_text_is_the_library_s():
    """A text the parser refuses: its message names the horizon."""
    with pytest.raises(drawbar.InputError) as e:
        drawbar.soil_horizons("0.3m:40kPa,fine:1.9g/cm3:20%")
    assert "horizon 2" in str(e.value)


@pytest.mark.parametrize("spec", ["0.3m:40kPa,90kPa", "0.4m:40kPa,medium:1.5g/cm3:20%"])
def test_equals_the_cli(cli, spec):
    """compaction_profile(soil_strength=TEXT) and ``drawbar compaction
    --soil-strength TEXT --format csv`` give the same risk per depth (the
    CLI prints 6 significant digits), at depths on and off the boundary."""
    from conftest import assert_profile_rows, read_csv
    depths = "0.2,0.3,0.4,0.5,0.6"
    rows = read_csv(cli("compaction", "--tractor", "maxxum-115", "--soil-strength", spec,
                        "--depths", depths, "--format", "csv"))
    C = drawbar.compaction_profile("maxxum-115", [0.2, 0.3, 0.4, 0.5, 0.6], soil_strength=spec)
    assert_profile_rows(rows, C)
    for i, r in enumerate(rows):
        # the strength behind the CLI's risk: its sigma / risk, to its digits
        S = float(r["sigma_rear_kPa"]) / float(r["risk_rear"]) * 1e3
        assert S == pytest.approx(C.strength[i], rel=2e-5)
        assert float(r["strength_kPa"]) * 1e3 == pytest.approx(C.strength[i], rel=6e-6)
