"""The one exception type users see: a clear, one-line message about bad input."""


class InputError(ValueError):
    """Bad input: the message names the file, the key, the value and what was expected.

    `code` (a short identifier such as "missing_key" or "rear_com_behind_rear_contact") and
    `keys` (the keys concerned) say the same for programs, so that nothing has to parse the
    message; both are optional (None and ())."""

    def __init__(self, message, *, code=None, keys=()):
        super().__init__(message)
        self.code = code
        self.keys = tuple(keys)
