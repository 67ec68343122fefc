"""The one exception type for a user's mistake: the CLI prints its message and exits 2.

Raise it (or a subclass) for bad input only, with a message that names the field, the bad value
and what is allowed. Anything else that escapes is a bug and keeps its traceback.
"""


class UserError(Exception):
    pass
