"""The one exception type for a user's mistake: the CLI prints its message and exits 2.

Raise it (or a subclass) for bad input only, with a message that names the field, the bad value
and what is allowed. Anything else that escapes is a bug and keeps its traceback.
"""


class UserError(Exception):
    pass


class ProblemsError(UserError):
    """Input rejected for one or more reasons, every one listed (nothing of it is used).

    ``what`` names the input ("AutoIR", "rule base"); ``source`` where it came from.
    """

    what = "input"
    note = ""  # added to the heading when there are several problems

    def __init__(self, problems, source: str = "") -> None:
        self.problems = tuple(problems)
        self.source = source
        # a located problem already starts with its file: do not say the file twice
        located = bool(source) and all(p.startswith(source) for p in self.problems)
        where = f"{source}: " if source and not located else ""
        if len(self.problems) == 1:
            text = f"{where}invalid {self.what}: {self.problems[0]}"
        else:
            text = (
                f"{where}invalid {self.what} ({len(self.problems)} problems{self.note}):\n"
                + "\n".join(f"  - {p}" for p in self.problems)
            )
        super().__init__(text)
