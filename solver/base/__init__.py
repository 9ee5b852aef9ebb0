"""Base layer: errors, rotations, grids and process settings; no physics, no vehicle."""
