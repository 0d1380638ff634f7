"""drawbar.precompression_stress, drawbar.texture_eu_class and
compaction_profile(soil_strength=...) (#17, doc/model.md section 16): the
soil's strength from texture, dry bulk density and water content by the
linear pedotransfer functions of Saffih-Hdadi et al. (2009), Soil & Tillage
Research 105, 96-103 (kPa, BD in g/cm3, w in %).  Expected values are hand
arithmetic from the published coefficients, never the program's output."""
import numpy as np
import pytest

import drawbar


# (texture, BD g/cm3, w %, kPa by hand)
HAND = [
    ("coarse", 1.50, 20.0, -220 + 191 * 1.50 + 2.77 * 20.0),          # = 121.9
    ("medium", 1.40, 18.0, -136 + 155 * 1.40),                        # = 81.0 (no w term)
    ("medium fine", 1.45, 15.0, -223 + 347 * 1.45 - 7.93 * 15.0),     # = 161.2
    ("fine", 1.45, 22.0, 4.19 + 202.54 * 1.45 - 10.92 * 22.0),        # = 57.633
    ("very fine", 1.30, 30.0, 7.71 + 112.21 * 1.30 - 2.81 * 30.0),    # = 69.283
]


@pytest.mark.parametrize("texture,bd,w,kpa", HAND)
def test_hand_arithmetic(texture, bd, w, kpa):
    """Each class's relation, in SI numbers and in unit strings alike."""
    si = drawbar.precompression_stress(texture, bd * 1000, w / 100)
    txt = drawbar.precompression_stress(texture, f"{bd}g/cm3", f"{w}%")
    assert si == pytest.approx(1e3 * kpa, rel=1e-12)
    assert txt == pytest.approx(1e3 * kpa, rel=1e-12)


def test_hand_values_spelled_out():
    """The arithmetic of HAND written out, so a wrong coefficient there
    cannot hide: 121.9, 81.0, 161.2, 57.633, 69.283 kPa."""
    assert [round(k, 6) for *_, k in HAND] == [121.9, 81.0, 161.2, 57.633, 69.283]


def test_medium_has_no_water_term():
    """The medium class's relation has no water content term: the same
    stress at 10 % and 30 %; the fine class's falls with water (-10.92 kPa
    per %, 10 % to 20 %)."""
    a = drawbar.precompression_stress("medium", "1.4g/cm3", "10%")
    b = drawbar.precompression_stress("medium", "1.4g/cm3", "30%")
    assert a == b
    f10 = drawbar.precompression_stress("fine", "1.4g/cm3", "10%")
    f20 = drawbar.precompression_stress("fine", "1.4g/cm3", "20%")
    assert f10 - f20 == pytest.approx(10 * 10.92e3, rel=1e-9)


def test_names_as_the_library_reads_them():
    """The five names, spelled with '-', '_' or capitals alike, and the
    enum's integers."""
    assert drawbar.TEXTURES_EU == ("coarse", "medium", "medium fine", "fine", "very fine")
    want = drawbar.precompression_stress("medium fine", 1450, 0.15)
    for name in ("Medium-Fine", "medium_fine", "MEDIUM FINE", 3):
        assert drawbar.precompression_stress(name, 1450, 0.15) == want


@pytest.mark.parametrize("clay,sand,cls", [
    (0.10, 0.80, "coarse"),        # clay < 18 %, sand > 65 %
    ("10%", "50%", "medium"),      # clay < 18 %, 15 <= sand <= 65 %
    (0.25, 0.40, "medium"),        # 18 <= clay < 35 %, sand >= 15 %
    (0.25, 0.10, "medium fine"),   # clay < 35 %, sand < 15 %
    (0.45, 0.20, "fine"),          # 35 <= clay < 60 %
    ("65%", "5%", "very fine"),    # clay >= 60 %
    (0.35, 0.10, "fine"),          # the 35 % boundary belongs to fine
])
def test_texture_class(clay, sand, cls):
    assert drawbar.texture_eu_class(clay, sand) == cls


def test_class_from_clay_and_sand():
    """Without a texture, clay and sand give it: 10 % clay, 80 % sand is
    coarse, -220 + 191 * 1.5 + 2.77 * 20 = 121.9 kPa."""
    S = drawbar.precompression_stress(bulk_density="1.5g/cm3", water_content="20%",
                                      clay="10%", sand="80%")
    assert S == pytest.approx(121.9e3, rel=1e-12)


@pytest.mark.parametrize("kwargs,key", [
    (dict(texture="loam", bulk_density=1400, water_content=0.2), "texture"),
    (dict(texture=0, bulk_density=1400, water_content=0.2), "texture"),
    (dict(texture=6, bulk_density=1400, water_content=0.2), "texture"),
    (dict(texture=1.5, bulk_density=1400, water_content=0.2), "texture"),
    (dict(bulk_density=1400, water_content=0.2), "texture"),
    (dict(texture="fine", bulk_density=1400, water_content=0.2, clay=0.4, sand=0.2), "texture"),
    (dict(texture="fine", bulk_density="1.9g/cm3", water_content=0.2), "bulk_density"),
    (dict(texture="fine", bulk_density=1.4, water_content=0.2), "bulk_density"),  # g/cm3 as SI
    (dict(texture="fine", bulk_density="1.4 g/cc", water_content=0.2), "bulk_density"),
    (dict(texture="fine", water_content=0.2), "bulk_density"),
    (dict(texture="fine", bulk_density=1400, water_content="55%"), "water_content"),
    (dict(texture="fine", bulk_density=1400, water_content=18), "water_content"),  # % as SI
    (dict(texture="fine", bulk_density=1400), "water_content"),
    (dict(texture="fine", bulk_density=1400, water_content="wet"), "water_content"),
    # medium: -136 + 155 BD <= 0 below 0.877 g/cm3: inside the domain it is
    # positive; medium fine at 1.1 g/cm3 and 40 %: -223 + 381.7 - 317.2 < 0
    (dict(texture="medium fine", bulk_density="1.1g/cm3", water_content="40%"), "bulk_density"),
    (dict(bulk_density=1400, water_content=0.2, clay=0.7, sand=0.5), "sand"),
    (dict(bulk_density=1400, water_content=0.2, clay=-0.1, sand=0.5), "clay"),
    (dict(bulk_density=1400, water_content=0.2, clay="lots", sand=0.5), "clay"),
])
def test_bad_input(kwargs, key):
    """InputError (a ValueError) carrying the library's key and value."""
    with pytest.raises(drawbar.InputError) as e:
        drawbar.precompression_stress(**kwargs)
    assert e.value.key == key and key in str(e.value)
    assert isinstance(e.value, ValueError)


def test_domain_message_is_the_library_s():
    """The library's range, "allowed [lo, hi] unit", and the value given."""
    with pytest.raises(drawbar.InputError) as e:
        drawbar.precompression_stress("fine", "1.9g/cm3", "20%")
    assert "allowed [1100, 1700] kg/m^3" in str(e.value) and e.value.value == "1900"
    with pytest.raises(drawbar.InputError) as e:
        drawbar.precompression_stress("fine", "1.4g/cm3", "45%")
    assert "allowed [0.05, 0.4]" in str(e.value)


def test_profile_with_the_estimate():
    """soil_strength= gives the same profile as the estimate passed as
    precompression_stress: risk = stress / (-136 + 155 * 1.4 kPa)."""
    soil = dict(texture="medium", bulk_density="1.4g/cm3", water_content="18%")
    E = drawbar.compaction_profile("maxxum-115", soil_strength=soil)
    S = drawbar.precompression_stress(**soil)
    G = drawbar.compaction_profile("maxxum-115", precompression_stress=S)
    assert E.precompression_stress == pytest.approx(81e3, rel=1e-12)
    np.testing.assert_allclose(E.risk_rear, E.sigma_rear / 81e3, rtol=1e-12)
    np.testing.assert_array_equal(E.risk_front, G.risk_front)
    np.testing.assert_array_equal(E.risk_rear, G.risk_rear)
    assert E.strength_source.startswith("Saffih-Hdadi et al. (2009)")
    assert G.strength_source == "given" and G.soil_strength is None
    assert drawbar.compaction_profile("maxxum-115").strength_source == ""
    assert E.soil_strength == {"texture": "medium", "bulk_density": pytest.approx(1400, rel=1e-12),
                               "water_content": pytest.approx(0.18, rel=1e-12)}
    C = drawbar.compaction_profile("maxxum-115", soil_strength=dict(
        bulk_density=1500, water_content=0.2, clay=0.1, sand=0.8))
    assert C.soil_strength["texture"] == "coarse"
    assert C.precompression_stress == pytest.approx(121.9e3, rel=1e-12)


@pytest.mark.parametrize("kwargs,key", [
    (dict(soil_strength=dict(texture="medium", bulk_density=1400, water_content=0.18),
          precompression_stress="80kPa"), "soil_strength"),
    (dict(soil_strength="medium"), "soil_strength"),
    (dict(soil_strength=dict(texture="medium", bulk_density=1400, water=0.18)), "soil_strength"),
    (dict(soil_strength=dict(texture="medium", bulk_density=2000, water_content=0.18)),
     "bulk_density"),
    (dict(soil_strength=dict(texture="silt", bulk_density=1400, water_content=0.18)), "texture"),
])
def test_profile_bad_soil(kwargs, key):
    with pytest.raises(drawbar.InputError) as e:
        drawbar.compaction_profile("maxxum-115", **kwargs)
    assert e.value.key == key


@pytest.mark.parametrize("texture,bd,w", [("medium", "1.4g/cm3", "18%"),
                                          ("fine", "1.45g/cm3", "22%")])
def test_profile_equals_the_cli(cli, texture, bd, w):
    """compaction_profile(soil_strength=...) and ``drawbar compaction
    --texture-eu ... --format csv`` give the same risk per depth (the CLI
    prints 6 significant digits): the same estimate of the same soil."""
    from conftest import assert_profile_rows, read_csv
    rows = read_csv(cli("compaction", "--tractor", "maxxum-115", "--texture-eu", texture,
                        "--bulk-density", bd, "--water-content", w, "--format", "csv"))
    C = drawbar.compaction_profile("maxxum-115", soil_strength=dict(
        texture=texture, bulk_density=bd, water_content=w))
    assert_profile_rows(rows, C)
    for i, r in enumerate(rows):
        # the strength behind the CLI's risk: its sigma / risk, to its digits
        S = float(r["sigma_rear_kPa"]) / float(r["risk_rear"]) * 1e3
        assert S == pytest.approx(C.precompression_stress, rel=2e-5)
