"""The one exception type users see: a clear, one-line message about bad input."""


class InputError(ValueError):
    """Bad input: the message names the file, the key, the value and what was expected."""
