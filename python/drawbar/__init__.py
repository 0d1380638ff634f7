"""drawbar: the power delivery efficiency of an MFWD tractor on soft soil.

A Python binding of libdrawbar (the C library of the ``drawbar`` command):
the same model, inputs and results, with NumPy arrays.  Nothing is computed
or parsed in Python: every function calls the library.

>>> import drawbar
>>> t = drawbar.Tractor.preset("standard")
>>> p = drawbar.solve(t, "lete-sand", "27.5kN")
>>> round(p.eta_T, 4)
0.5957
"""
from ._core import (Error, FileError, InputError, NoConvergenceError,
                    NoEquilibriumError, Options, OutOfRangeError, PhysicsError)
from ._ffi import ffi as _ffi, lib as _lib
from .api import Curve, curve, parse_quantity, solve, traction_limit
from .model import Param, Point, Soil, Tractor
from .study import Study, study
from .calibration import Calibration, calibrate, validate
from .more import Ballast, BallastMove, Field, ballast, compare, field, wheel
from .fuel import Fuel
from .tradeoff import Tradeoff, ballast_tradeoff
from .pressure import TyrePressure, TyrePressureAxle, tyre_pressure
from .compaction import (TEXTURES_EU, CompactionAxle, CompactionProfile, Horizon, SoilHorizons,
                         compaction_profile, precompression_stress, soil_horizons,
                         texture_eu_class)
from .sobol import SobolStudy, sobol, sobol_design, sobol_indices, study_sobol
from .uncertainty import Uncertainty, uncertainty

__version__: str = _ffi.string(_lib.drawbar_version()).decode()

__all__ = ["Tractor", "Soil", "Point", "Param", "Options", "Curve",
           "solve", "traction_limit", "curve", "parse_quantity", "study", "Study", "calibrate", "validate", "Calibration",
           "wheel", "ballast", "Ballast", "BallastMove", "compare", "field", "Field", "Fuel",
           "ballast_tradeoff", "Tradeoff", "tyre_pressure", "TyrePressure", "TyrePressureAxle",
           "compaction_profile", "CompactionProfile", "CompactionAxle",
           "precompression_stress", "texture_eu_class", "TEXTURES_EU",
           "soil_horizons", "SoilHorizons", "Horizon",
           "sobol", "sobol_design", "sobol_indices", "study_sobol", "SobolStudy",
           "uncertainty", "Uncertainty",
           "Error", "InputError", "NoEquilibriumError", "NoConvergenceError",
           "PhysicsError", "OutOfRangeError", "FileError", "__version__"]
