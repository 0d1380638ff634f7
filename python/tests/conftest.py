"""Fixtures of the package's tests: the drawbar CLI of the same build
(DRAWBAR_EXE, set by ctest; default build/drawbar) and its CSV output."""
import csv
import io
import math
import os
import subprocess
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("DRAWBAR_SOURCE_DIR", Path(__file__).resolve().parents[2]))
EXE = os.environ.get("DRAWBAR_EXE", str(SOURCE / "build" / "drawbar"))
DATA = Path(__file__).resolve().parent / "data"


def run_cli(*args, cwd=None) -> str:
    """Run the drawbar CLI; its standard output (fails the test on an error)."""
    r = subprocess.run([EXE, *map(str, args)], capture_output=True, text=True, cwd=cwd)
    assert r.returncode == 0, f"drawbar {' '.join(map(str, args))}: {r.stderr}"
    return r.stdout


def read_csv(text: str):
    """Rows of a CSV text (comment lines '#' skipped) as dicts of strings."""
    lines = [l for l in text.splitlines() if l and not l.startswith("#")]
    return list(csv.DictReader(io.StringIO("\n".join(lines))))


def same_as_printed(value: float, cell: str, rel: float = 1e-12) -> bool:
    """The package's value against a CLI CSV cell.

    The CLI prints "%.10g" (10 significant digits, "%.12g" for the
    regression coefficients); an empty cell means undefined.  The value
    rounded by the same printf format must equal the printed number to
    ``rel`` relative: i.e. the two programs produce the same number to the
    last printed digit (a difference in the 11th digit or beyond that
    changes the rounding fails the test)."""
    if cell in ("", "-"):
        return value is None or (isinstance(value, float) and math.isnan(value))
    if cell == "inf":
        return math.isinf(value)
    digits = len(cell.split("e")[0].replace("-", "").replace(".", "").lstrip("0")) or 1
    fmt = "%.12g" if digits > 10 else "%.10g"
    a, b = float(fmt % value), float(cell)
    return abs(a - b) <= rel * abs(b)


def assert_profile_rows(rows, C, rel: float = 6e-6) -> None:
    """`drawbar compaction --format csv` rows against a CompactionProfile C,
    to the CLI's 6 printed digits: the depths, both wheels' stresses and
    risks (a strength given)."""
    assert len(rows) == len(C.z)
    for i, r in enumerate(rows):
        assert float(r["z_m"]) == pytest.approx(C.z[i], rel=1e-12)
        for key, val in (("sigma_front_kPa", C.sigma_front[i] * 1e-3),
                         ("sigma_rear_kPa", C.sigma_rear[i] * 1e-3),
                         ("risk_front", C.risk_front[i]), ("risk_rear", C.risk_rear[i])):
            assert float(r[key]) == pytest.approx(val, rel=rel)

@pytest.fixture(scope="session")
def cli():
    if not os.access(EXE, os.X_OK):
        pytest.fail(f"no drawbar executable at {EXE} (set DRAWBAR_EXE)")
    return run_cli
