"""The solver kernel: vehicle constants, tyre law, geometry, balances and the Newton solve,
as pure functions over arrays."""
