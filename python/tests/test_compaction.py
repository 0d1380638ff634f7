"""drawbar.compaction_profile (#17, doc/model.md section 16, (S.9)): the
stress and the compaction risk per depth below each axle's wheel.  The
expected values come from the model's relations and from the package's
other calls (ballast, tyre_pressure), never from a printed profile."""
import doctest

import numpy as np
import pytest

import drawbar
import drawbar.compaction

PRESETS = ["maxxum-115", "standard", "t7-260"]
# Section 13's rule without a tyre table: p_min = p_ref (V0 / L_ref)^1.25 with
# L_ref = 1.5 V0 of the tractor as given (the reference), p_ref 1.6 bar.
P_MIN_RULE = 1.6e5 * 1.5 ** -1.25


def _wheel_loads(t):
    """Static load of one front and one rear wheel, N (K_M the rear share)."""
    return 0.5 * (1.0 - t.K_M) * t.W, 0.5 * t.K_M * t.W


def _at(C, depth):
    """Index of ``depth`` in C.z."""
    j = np.flatnonzero(np.isclose(C.z, depth, rtol=0, atol=1e-12))
    assert len(j) == 1
    return int(j[0])


def test_default_depths():
    """0.2, 0.3, ... 0.8 m, the range the compaction tools show."""
    C = drawbar.compaction_profile("maxxum-115")
    np.testing.assert_allclose(C.z, np.arange(2, 9) / 10, rtol=0, atol=1e-12)
    assert len(C) == 7 and C.concentration == 4.5


@pytest.mark.parametrize("tractor", PRESETS)
def test_half_metre_is_the_advice_stress(tractor):
    """At 0.5 m with the default factor 4.5 the profile is the subsoil
    stress of drawbar.ballast for the same tractor (its current_sigma), on
    the default depths and on a depth given alone."""
    t = drawbar.Tractor.preset(tractor)
    b = drawbar.ballast(t, pull="0.3W")
    C = drawbar.compaction_profile(t)
    j = _at(C, 0.5)
    assert C.sigma_front[j] == pytest.approx(b.current_sigma[0], rel=1e-12)
    assert C.sigma_rear[j] == pytest.approx(b.current_sigma[1], rel=1e-12)
    one = drawbar.compaction_profile(t, depths=0.5)
    assert one.z.tolist() == [0.5]
    assert one.sigma_front[0] == pytest.approx(b.current_sigma[0], rel=1e-12)
    assert one.sigma_rear[0] == pytest.approx(b.current_sigma[1], rel=1e-12)


@pytest.mark.parametrize("tractor", PRESETS)
def test_risk_is_stress_over_strength(tractor):
    """risk = sigma / S (S.9), in Pa or as a text with a unit; the depths at
    risk are those whose risk exceeds 1."""
    S = 55e3
    C = drawbar.compaction_profile(tractor, precompression_stress=S)
    Ct = drawbar.compaction_profile(tractor, precompression_stress="55 kPa")
    for c in (C, Ct):
        assert c.precompression_stress == S
        np.testing.assert_allclose(c.risk_front, c.sigma_front / S, rtol=1e-12)
        np.testing.assert_allclose(c.risk_rear, c.sigma_rear / S, rtol=1e-12)
    over = (C.sigma_front > S) | (C.sigma_rear > S)
    np.testing.assert_array_equal(C.at_risk(), C.z[over])
    assert over.any() and not over.all()  # this S splits the 0.2-0.8 m profile


@pytest.mark.parametrize("tractor", PRESETS)
def test_decreasing_with_depth(tractor):
    """Below the contact's centre the stress falls with depth (S.7), and a
    larger concentration factor keeps more of the load below the centre."""
    z = np.linspace(0.1, 1.5, 15)
    C = drawbar.compaction_profile(tractor, depths=z)
    for s in (C.sigma_front, C.sigma_rear):
        assert np.all(s > 0) and np.all(np.diff(s) < 0)
    C6 = drawbar.compaction_profile(tractor, depths=z, concentration=6)
    assert np.all(C6.sigma_front[3:] > C.sigma_front[3:])
    assert np.all(C6.sigma_rear[3:] > C.sigma_rear[3:])


def test_unsorted_depths_kept_in_order():
    """The depths are the caller's, in the caller's order."""
    C = drawbar.compaction_profile("maxxum-115", depths=[0.6, 0.2, 0.4])
    D = drawbar.compaction_profile("maxxum-115")
    assert C.z.tolist() == [0.6, 0.2, 0.4]
    for k, z in enumerate(C.z):
        assert C.sigma_rear[k] == pytest.approx(D.sigma_rear[_at(D, z)], rel=1e-12)


def test_nan_risk_without_strength():
    """Without a precompression stress the risk is NaN, the stresses still
    computed, no depth at risk."""
    C = drawbar.compaction_profile("maxxum-115")
    assert np.isnan(C.precompression_stress)
    assert np.all(np.isnan(C.risk_front)) and np.all(np.isnan(C.risk_rear))
    assert np.all(np.isfinite(C.sigma_front)) and np.all(np.isfinite(C.sigma_rear))
    assert len(C.at_risk()) == 0


def test_contact_input_of_the_tractor():
    """The contact input is the static load of one wheel, the tyre's width
    and diameter; p_i the operating pressure of a rigid-wheel preset, the
    recommended pressure (the rule) when it has none."""
    t = drawbar.Tractor.preset("maxxum-115")
    C = drawbar.compaction_profile(t)
    for ax, V0, b, d, p_op in zip(C.axles, _wheel_loads(t), (t.b_f, t.b_r), (t.d_f, t.d_r),
                                  (t.operating_pressure_front, t.operating_pressure_rear)):
        assert ax.F == pytest.approx(V0, rel=1e-12)
        assert (ax.b, ax.d) == (b, d)
        assert ax.p_i == p_op and ax.p_i_source == "operating pressure"
        assert ax.p_r == pytest.approx(P_MIN_RULE, rel=1e-9) and ax.p_r_source == "rule"
        assert not ax.overloaded
    bare = t.with_(operating_pressure_front=0, operating_pressure_rear=0)
    for ax in drawbar.compaction_profile(bare).axles:
        assert ax.p_i_source == "recommended" and ax.p_i == ax.p_r


def test_tyre_pressure_is_used():
    """A tractor with tyre_pressure_front/rear set: p_i is that pressure;
    at a fixed load the stress grows with p_i ((S.2), (S.4))."""
    t = drawbar.Tractor.preset("maxxum-115")
    lo = drawbar.compaction_profile(t.with_(tyre_pressure_front=0.8e5, tyre_pressure_rear=1.1e5))
    hi = drawbar.compaction_profile(t.with_(tyre_pressure_front=1.6e5, tyre_pressure_rear=2.0e5))
    assert (lo.front.p_i, lo.rear.p_i) == (0.8e5, 1.1e5)
    assert (hi.front.p_i, hi.rear.p_i) == (1.6e5, 2.0e5)
    for C in (lo, hi):
        assert all(a.p_i_source == "tyre pressure" for a in C.axles)
    assert np.all(hi.sigma_front > lo.sigma_front) and np.all(hi.sigma_rear > lo.sigma_rear)


def test_tyre_tables_give_p_r():
    """With the tyres' load/inflation tables p_r is the least pressure whose
    load (linear between the rows) carries the static wheel load, derived
    here from the rows by hand; the same tables give ballast's stress."""
    t = drawbar.Tractor.preset("maxxum-115")
    tables = {"tyre_table_front": "0.8bar:1400kg, 1.6bar:2200kg, 2.0bar:2500kg",
              "tyre_table_rear": "0.8bar:1800kg, 1.6bar:2600kg"}
    V0 = (0.5 * (1 - t.K_M) * t.mass, 0.5 * t.K_M * t.mass)  # kg per wheel
    assert 1400 < V0[0] < 2200 and 1800 < V0[1] < 2600
    expect = [0.8e5 + 0.8e5 * (V0[0] - 1400) / 800, 0.8e5 + 0.8e5 * (V0[1] - 1800) / 800]
    C = drawbar.compaction_profile(t, **tables)
    for ax, p in zip(C.axles, expect):
        assert ax.p_r == pytest.approx(p, rel=1e-9) and ax.p_r_source == "tyre table"
        assert not ax.overloaded
    plain = drawbar.compaction_profile(t)
    assert not np.allclose(C.sigma_front, plain.sigma_front, rtol=1e-6)
    b = drawbar.ballast(t, "tilled-loam", "0.35W", **tables)
    j = _at(C, 0.5)
    np.testing.assert_allclose([C.sigma_front[j], C.sigma_rear[j]], b.current_sigma, rtol=1e-12)


def test_overloaded_tyre_flagged():
    """A table whose largest load is below the wheel load: p_r is the
    table's largest pressure and the axle is flagged, the stress that of the
    load (as ballast reports it)."""
    t = drawbar.Tractor.preset("maxxum-115")
    C = drawbar.compaction_profile(t, tyre_table_rear="0.8bar:1000kg, 1.6bar:1500kg")
    assert C.rear.overloaded and not C.front.overloaded
    assert C.rear.p_r == pytest.approx(1.6e5, rel=1e-12)
    assert np.all(np.isfinite(C.sigma_rear))


def test_option_tractors():
    """The options of the advice: the advised tractor of tyre_pressure at
    its pressures (its sigma_best), the ballasted tractors of ballast with
    the tractor as given as the reference (their sigma)."""
    args = ("maxxum-115", "tilled-loam", "0.35W")
    P = drawbar.tyre_pressure(*args)
    A = drawbar.compaction_profile(P.best_tractor)
    j = _at(A, 0.5)
    for ax, adv in zip(A.axles, P.axles):
        assert ax.p_i == pytest.approx(adv.p_best, rel=1e-12)
        assert ax.p_i_source == "tyre pressure"
    assert A.sigma_front[j] == pytest.approx(P.front.sigma_best, rel=1e-12)
    assert A.sigma_rear[j] == pytest.approx(P.rear.sigma_best, rel=1e-12)
    B = drawbar.ballast(*args)
    assert B.rear.useful and B.rear.mass > 0
    for mv in (B.front, B.rear):
        R = drawbar.compaction_profile(mv.tractor, reference=args[0])
        np.testing.assert_allclose([R.sigma_front[j], R.sigma_rear[j]], mv.sigma, rtol=1e-12)
    # the reference matters: the ballasted rear wheel's p_r by the rule is
    # found for its heavier load on the tyres of the tractor as given
    own = drawbar.compaction_profile(B.rear.tractor)
    ref = drawbar.compaction_profile(B.rear.tractor, reference=args[0])
    assert ref.rear.p_r > own.rear.p_r


@pytest.mark.parametrize("kwargs,key", [
    ({"depths": [0.3, -0.1]}, "depths"),
    ({"depths": [0.3, float("nan")]}, "depths"),
    ({"depths": []}, "depths"),
    ({"depths": [[0.2, 0.3]]}, "depths"),
    ({"depths": "deep"}, "depths"),
    ({"precompression_stress": 0}, "precompression_stress"),
    ({"precompression_stress": -50e3}, "precompression_stress"),
    ({"precompression_stress": "80 foo"}, "precompression_stress"),
    ({"concentration": 1.0}, "concentration"),
    ({"concentration": 25}, "concentration"),
    ({"concentration": "4.5"}, "concentration"),
    ({"tyre_table_front": "0.8bar"}, "tyre_table_front"),
    ({"tyre_table_rear": "0.8bar:1000kg, 0.6bar:1200kg"}, "tyre_table_rear"),
])
def test_bad_input(kwargs, key):
    """Bad input raises InputError (a ValueError) naming the argument."""
    with pytest.raises(drawbar.InputError) as e:
        drawbar.compaction_profile("maxxum-115", **kwargs)
    assert e.value.key == key and key in str(e.value)
    assert isinstance(e.value, ValueError)


def test_tyre_the_model_refuses():
    """A section width of 1.27 m or more is beyond Keller's regression
    (doc/model.md section 16): the library's InputError names b."""
    t = drawbar.Tractor.preset("maxxum-115").with_(b_r=1.3)
    with pytest.raises(drawbar.InputError) as e:
        drawbar.compaction_profile(t)
    assert e.value.key == "b"


def test_doctest():
    r = doctest.testmod(drawbar.compaction)
    assert r.attempted > 0 and r.failed == 0


@pytest.mark.parametrize("tractor,sets", [("maxxum-115", ()),
                                          ("t7-260", ("tyre_pressure_rear=0.9bar",))])
def test_equals_the_cli(cli, tractor, sets):
    """The package and ``drawbar compaction --format csv`` give the same
    profile (the CLI prints 6 significant digits), with a pressure set by
    the CLI's --set and by Tractor.with_ alike."""
    from conftest import assert_profile_rows, read_csv
    args = ["compaction", "--tractor", tractor, "--precompression-stress", "80kPa",
            "--format", "csv"]
    t = drawbar.Tractor.preset(tractor)
    for s in sets:
        args += ["--set", s]
        t = t.with_(tyre_pressure_rear=0.9e5)
    rows = read_csv(cli(*args))
    C = drawbar.compaction_profile(t, precompression_stress="80kPa")
    assert_profile_rows(rows, C)
