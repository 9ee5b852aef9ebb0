"""Steady-cornering model of two-wheeled vehicles (Lin 2009, after Cossalter, Doria & Lot 1999).

Geometry -> kinematics -> tyre -> equilibrium -> steering torque, as pure functions over arrays.
"""

from .base.errors import InputError
from .states import SCALAR_FIELDS, States, phi10, solve
from .vehicle import Vehicle, load_vehicle, vehicle_from_mapping

__all__ = ["InputError", "SCALAR_FIELDS", "States", "Vehicle", "load_vehicle", "phi10", "solve",
           "vehicle_from_mapping"]
