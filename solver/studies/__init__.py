"""Studies over solved states: metrics, sensitivity, placement, calibration, fitting, the
thesis-program reproduction, air and braking, checks against exact limits."""
