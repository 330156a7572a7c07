"""DesignError: the core refused a design, a value or an option (stewart-cli prints the same problems)."""

from typing import NamedTuple


class Problem(NamedTuple):
    """One problem: where (a JSON path, a parameter or option name) and what is wrong, with the value."""

    path: str
    message: str
    file: str = ""
    line: int = 0
    column: int = 0

    def __str__(self) -> str:
        # The core's formatProblem, as stewart-cli prints it: "file:line 2, column 16: path: message".
        out = self.file
        if self.line > 0:
            out += (":" if out else "") + f"line {self.line}"
            if self.column > 0:
                out += f", column {self.column}"
        if self.path:
            out += (": " if out else "") + self.path
        return (out + ": " if out else "") + self.message


class DesignError(ValueError):
    """Raised for a bad design file, parameter value or option; `problems` lists every Problem found."""

    def __init__(self, problems):
        self.problems = [p if isinstance(p, Problem) else Problem(*p) for p in problems]
        super().__init__("\n".join(str(p) for p in self.problems))
